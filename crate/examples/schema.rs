//! Writes the page's schema (crate/src/schema.rs) as JSON:
//! `cargo run -p xform3d --example schema > web/src/schema.json` (web/build does).

fn main() {
    match xform3d::schema::json() {
        Ok(text) => print!("{text}"),
        Err(e) => {
            eprintln!("the schema could not be written: {e}");
            std::process::exit(1);
        }
    }
}
