//! Writes the page's schema (crate/src/schema.rs) as JSON:
//! `cargo run -p xform3d --example schema > web/src/schema.json` (web/build does). Native only
//! (under `wasm-pack test` the examples are built for wasm too, and there it does nothing).

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    match xform3d::schema::json() {
        Ok(text) => print!("{text}"),
        Err(e) => {
            eprintln!("the schema could not be written: {e}");
            std::process::exit(1);
        }
    }
}

#[cfg(target_arch = "wasm32")]
fn main() {}
