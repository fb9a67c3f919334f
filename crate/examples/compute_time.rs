//! The time of one 7-matrix edit in the core, natively: reading the request, `compute`, `draw`
//! (the MathML) and writing the answer as JSON, for the lecture example with a new angle each
//! time (so the exact-value cache never answers), with and without exact forms.
//! `cargo run --release --example compute_time [exact]`. The page's own figure, in wasm, is the
//! core call printed by tests/e2e/speed.spec.js (and `node tests/bench/core-call.mjs`).
use std::time::{Duration, Instant};
use xform3d::base::json::ToJson;
fn text(angle: f64, exact: bool) -> String {
    format!(
        r#"{{"operation":{{"op":"arbitrary_axis","p1":["1","2","3"],"p2":["2","4","5"],"angle":"{angle}"}},"options":{{"angle_unit":"deg","precision":6,"exact":{exact}}},"points":[["1","1","1"]]}}"#
    )
}
fn main() {
    let n = 3000;
    let exact = std::env::args().nth(1).as_deref() == Some("exact");
    let texts: Vec<_> = (0..n)
        .map(|i| text(10.0 + i as f64 * 0.731, exact))
        .collect();
    let mut spent = [Duration::ZERO; 4];
    let mut bytes = 0;
    for t in &texts {
        let t0 = Instant::now();
        let r: xform3d::operation::Request = xform3d::messages::errors::read(t).unwrap();
        let t1 = Instant::now();
        let d = xform3d::operation::compute(&r).unwrap();
        let t2 = Instant::now();
        let d = d.draw();
        let t3 = Instant::now();
        let json = d.to_json();
        let t4 = Instant::now();
        bytes = json.len();
        std::hint::black_box(json);
        for (k, (a, b)) in [(t0, t1), (t1, t2), (t2, t3), (t3, t4)]
            .into_iter()
            .enumerate()
        {
            spent[k] += b - a;
        }
    }
    let ms = |d: Duration| d.as_secs_f64() / n as f64 * 1e3;
    println!(
        "exact={exact}: read {:.3} + compute {:.3} + draw {:.3} + write {:.3} = {:.3} ms per edit ({bytes} bytes of JSON)",
        ms(spent[0]),
        ms(spent[1]),
        ms(spent[2]),
        ms(spent[3]),
        ms(spent.iter().sum())
    );
}
