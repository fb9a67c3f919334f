//! The time of one 7-matrix edit in the core, natively: `compute` and `draw` (the MathML) of the
//! lecture example with a new angle each time (so the exact-value cache never answers), with
//! and without exact forms. `cargo run --release --example compute_time [exact]`. The page's own
//! figure, in wasm, is the core call printed by tests/e2e/speed.spec.js.
use std::time::Instant;
fn req(angle: f64, exact: bool) -> xform3d::operation::Request {
    xform3d::text::json::read(&format!(r#"{{"operation":{{"op":"arbitrary_axis","p1":["1","2","3"],"p2":["2","4","5"],"angle":"{angle}"}},"options":{{"angle_unit":"deg","precision":6,"exact":{exact}}},"points":[["1","1","1"]]}}"#)).unwrap()
}
fn main() {
    let n = 3000;
    let exact = std::env::args().nth(1).as_deref() == Some("exact");
    let reqs: Vec<_> = (0..n)
        .map(|i| req(10.0 + i as f64 * 0.731, exact))
        .collect();
    let t = Instant::now();
    for r in &reqs {
        std::hint::black_box(xform3d::operation::compute(r).unwrap().draw());
    }
    println!(
        "exact={exact}: compute+draw {:.3} ms",
        t.elapsed().as_secs_f64() / n as f64 * 1e3
    );
}
