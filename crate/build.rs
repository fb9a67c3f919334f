//! One thing only: makes `wasm-pack test --headless --chrome crate`, typed as is, run every wasm
//! test file in the browser.
//!
//! wasm-bindgen-test runs a test file in Node unless the file says
//! `wasm_bindgen_test_configure!(run_in_browser)`, and under `--chrome` it skips (silently, with
//! 0 tests run) every file configured for Node. `wasm-pack test` sets
//! `WASM_BINDGEN_TEST_ONLY_WEB=1` for a browser run and `WASM_BINDGEN_TEST_ONLY_NODE=1` for
//! `--node`; on the first, this sets the cfg `wasm_browser_tests`, under which every test file
//! configures itself for the browser (tests/support/mod.rs and tests/bindings.rs). So
//! `wasm-pack test --node crate` runs every file in Node and `wasm-pack test --headless --chrome
//! crate` every file in Chrome, with no extra variable to remember.
fn main() {
    println!("cargo::rustc-check-cfg=cfg(wasm_browser_tests)");
    println!("cargo::rerun-if-env-changed=WASM_BINDGEN_TEST_ONLY_WEB");
    println!("cargo::rerun-if-changed=build.rs");
    if std::env::var_os("WASM_BINDGEN_TEST_ONLY_WEB").is_some() {
        println!("cargo::rustc-cfg=wasm_browser_tests");
    }
}
