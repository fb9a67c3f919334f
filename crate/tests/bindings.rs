//! The wasm boundary itself (wasm only: `JsValue` exists only there). Counted by the test runner
//! through the `#[wasm_bindgen_test]` attribute on each test.
#![cfg(target_arch = "wasm32")]

// Under `wasm-pack test --chrome` this file runs in the browser too: see crate/build.rs.
#[cfg(wasm_browser_tests)]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

use serde::{Deserialize, Serialize};
use serde_json::json;
use wasm_bindgen_test::wasm_bindgen_test;
use xform3d::bindings::compute;

#[derive(Deserialize, Debug)]
struct Error {
    field: String,
    message: String,
}

#[derive(Deserialize, Debug)]
struct Named {
    label: String,
    value: serde_json::Value,
}

#[derive(Deserialize, Debug)]
struct Derivation {
    steps: Vec<serde_json::Value>,
    results: Vec<Named>,
}

fn call_json(v: serde_json::Value) -> Result<Derivation, Error> {
    let req = v
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .unwrap();
    match compute(req) {
        Ok(v) => Ok(serde_wasm_bindgen::from_value(v).unwrap()),
        Err(e) => Err(serde_wasm_bindgen::from_value(e).unwrap()),
    }
}

fn call(axis: &str, angle: &str, point: [&str; 3]) -> Result<Derivation, Error> {
    call_json(
        json!({ "operation": { "op": "rotate", "axis": axis, "angle": angle }, "points": [point] }),
    )
}

#[wasm_bindgen_test]
fn boundary_returns_the_derivation_as_plain_objects() {
    let d = call("z", "90", ["1", "0", "0"]).unwrap();
    // The angle, Rz(θ), the inverse check, the points, and point 1 row by row.
    assert_eq!(d.steps.len(), 5);
    let p = d.results.iter().find(|n| n.label == "p'_{1}").unwrap();
    assert_eq!(p.value["kind"], "vector");
    assert_eq!(p.value["shown"], serde_json::json!(["0", "1", "0", "1"]));
}

#[wasm_bindgen_test]
fn boundary_throws_field_errors_not_panics() {
    for (angle, field) in [("", "angle"), ("abc", "angle"), ("1e999", "angle")] {
        let e = call("z", angle, ["1", "0", "0"]).unwrap_err();
        assert_eq!(e.field, field);
        assert!(e.message.starts_with("The angle θ"), "{}", e.message);
    }
    let e = call("z", "10", ["1", "zz", "0"]).unwrap_err();
    assert_eq!(e.field, "points.0.y");
}

#[wasm_bindgen_test]
fn boundary_carries_a_whole_chain_in_one_call() {
    let d = call_json(json!({
        "operation": { "op": "chain", "items": [
            { "op": "translate", "d": ["1", "0", "0"] },
            { "op": "rotate", "axis": "z", "angle": "90" }
        ]},
        "points": [["0", "0", "0"]]
    }))
    .unwrap();
    let p = d.results.iter().find(|n| n.label == "p'_{1}").unwrap();
    assert_eq!(p.value["shown"], serde_json::json!(["0", "1", "0", "1"]));
}

#[wasm_bindgen_test]
fn boundary_reports_a_malformed_request() {
    let e = call("w", "10", ["1", "0", "0"]).unwrap_err();
    assert_eq!(e.field, "request");
    let e = call_json(json!({ "operation": { "op": "teleport" } })).unwrap_err();
    assert_eq!(e.field, "request");
    let e = compute(wasm_bindgen::JsValue::from_f64(3.0)).unwrap_err();
    let e: Error = serde_wasm_bindgen::from_value(e).unwrap();
    assert_eq!(e.field, "request");
}
