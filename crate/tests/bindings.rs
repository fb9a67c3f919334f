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

/// The error an export threw, as `{ field, message }`.
fn thrown(e: wasm_bindgen::JsValue) -> Error {
    serde_wasm_bindgen::from_value(e).unwrap()
}

fn js(v: serde_json::Value) -> wasm_bindgen::JsValue {
    v.serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .unwrap()
}

#[wasm_bindgen_test]
fn boundary_refuses_a_key_it_does_not_know() {
    let e = call_json(json!({
        "operation": { "op": "rotate", "axis": "z", "angle": "1" },
        "options": { "angle_units": "rad" }
    }))
    .unwrap_err();
    assert_eq!(e.field, "request");
    assert!(
        e.message
            .contains("options: unknown key `angle_units`, did you mean `angle_unit`?"),
        "{}",
        e.message
    );
}

#[wasm_bindgen_test]
fn boundary_checks_every_argument_of_practice() {
    use wasm_bindgen::JsValue;
    use xform3d::bindings::practice;
    let deg = || JsValue::from_str("deg");
    let xyzw = || JsValue::from_str("xyzw");
    let num = JsValue::from_f64;
    assert!(practice(
        JsValue::from_str("rotate"),
        num(1.0),
        num(7.0),
        deg(),
        xyzw()
    )
    .is_ok());
    for (level, seed, field, says) in [
        (
            257.0,
            1.0,
            "level",
            "invalid value: 257, expected a whole number from 1 to 3",
        ),
        (1.5, 1.0, "level", "invalid value: 1.5"),
        (f64::NAN, 1.0, "level", "invalid value: NaN"),
        (
            1.0,
            -1.0,
            "seed",
            "invalid value: -1, expected a whole number from 0 to 4294967295",
        ),
        (1.0, 4294967296.0, "seed", "invalid value: 4294967296"),
    ] {
        let e = thrown(
            practice(
                JsValue::from_str("rotate"),
                num(level),
                num(seed),
                deg(),
                xyzw(),
            )
            .unwrap_err(),
        );
        assert_eq!(e.field, field, "{}", e.message);
        assert!(e.message.contains(says), "{}", e.message);
    }
    let e = thrown(
        practice(
            JsValue::from_str("rotate"),
            num(1.0),
            num(1.0),
            JsValue::from_str("radians"),
            xyzw(),
        )
        .unwrap_err(),
    );
    assert_eq!(e.field, "angle_unit");
    assert!(
        e.message
            .contains("unknown variant `radians`, expected one of `deg`, `rad`"),
        "{}",
        e.message
    );
    let e = thrown(
        practice(
            JsValue::from_str("rotate"),
            num(1.0),
            num(1.0),
            deg(),
            JsValue::from_str("WXYZ"),
        )
        .unwrap_err(),
    );
    assert_eq!(e.field, "quat_order");
    assert!(
        e.message.contains("expected one of `xyzw`, `wxyz`"),
        "{}",
        e.message
    );
    let e = thrown(
        practice(
            JsValue::from_str("rotate"),
            JsValue::UNDEFINED,
            num(1.0),
            deg(),
            xyzw(),
        )
        .unwrap_err(),
    );
    assert!(
        e.message.contains("missing argument `level`"),
        "{}",
        e.message
    );
    let e = thrown(practice(JsValue::UNDEFINED, num(1.0), num(1.0), deg(), xyzw()).unwrap_err());
    assert_eq!(e.field, "panel");
    assert!(
        e.message.contains("missing argument `panel`"),
        "{}",
        e.message
    );
    let e = thrown(
        practice(
            JsValue::from_str("rotate"),
            JsValue::from_str("1"),
            num(1.0),
            deg(),
            xyzw(),
        )
        .unwrap_err(),
    );
    assert!(
        e.message
            .contains("level: invalid type: a string, expected a number"),
        "{}",
        e.message
    );
}

#[wasm_bindgen_test]
fn boundary_names_the_paste_unit_and_checks_it() {
    use wasm_bindgen::JsValue;
    use xform3d::bindings::parse_paste;
    assert!(parse_paste(
        JsValue::from_str("cos(60) sin(60) 0"),
        JsValue::from_str("rad")
    )
    .is_ok());
    let e = thrown(parse_paste(JsValue::from_str("1 2 3"), JsValue::UNDEFINED).unwrap_err());
    assert_eq!(e.field, "angle_unit");
    assert!(
        e.message.contains("missing argument `angle_unit`"),
        "{}",
        e.message
    );
    let e = thrown(
        parse_paste(
            JsValue::from_str("cos(60) sin(60)"),
            JsValue::from_str("radians"),
        )
        .unwrap_err(),
    );
    assert_eq!(e.field, "angle_unit");
    assert!(
        e.message.contains("unknown variant `radians`"),
        "{}",
        e.message
    );
    let e = thrown(parse_paste(JsValue::from_str("1 2 3"), JsValue::from_str("RAD")).unwrap_err());
    assert!(e.message.contains("unknown variant `RAD`"), "{}", e.message);
    // The text itself, missing or not a string, is named (not read as "undefined").
    let e = thrown(parse_paste(JsValue::UNDEFINED, JsValue::from_str("deg")).unwrap_err());
    assert_eq!(e.field, "text");
    assert!(
        e.message.contains("missing argument `text`"),
        "{}",
        e.message
    );
    let e = thrown(parse_paste(JsValue::from_f64(3.0), JsValue::from_str("deg")).unwrap_err());
    assert!(
        e.message
            .contains("text: invalid type: the number 3, expected a string"),
        "{}",
        e.message
    );
}

#[wasm_bindgen_test]
fn boundary_sizes_batches_by_whole_numbers_only() {
    use wasm_bindgen::JsValue;
    use xform3d::bindings::{PointBatch, Sampler};
    let mut b = PointBatch::new();
    assert!(b.resize(JsValue::from_f64(5.0)).is_ok());
    for n in [4294967301.0, 1.5, -1.0, f64::NAN, 2e7 + 1.0] {
        let e = thrown(b.resize(JsValue::from_f64(n)).unwrap_err());
        assert_eq!(e.field, "n");
        assert!(
            e.message
                .contains("expected a whole number from 0 to 20000000"),
            "{n}: {}",
            e.message
        );
    }
    let keys = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.5f64.sqrt(), 0.5f64.sqrt()];
    let mut s = Sampler::new();
    let (slerp, three) = (JsValue::from_str("slerp"), JsValue::from_f64(3.0));
    let (yes, no) = (JsValue::from_bool(true), JsValue::from_bool(false));
    assert!(s
        .sample(&keys, slerp.clone(), three.clone(), yes.clone(), no.clone())
        .is_ok());
    assert_eq!(s.count(), 3);
    // Each argument wrong in turn: (method, n, shortest, speed), the field and what is said.
    let cases = [
        (
            [
                slerp.clone(),
                JsValue::from_f64(4294967299.0),
                yes.clone(),
                no.clone(),
            ],
            "n",
            "invalid value: 4294967299",
        ),
        (
            [JsValue::UNDEFINED, three.clone(), yes.clone(), no.clone()],
            "method",
            "missing argument `method`",
        ),
        (
            [slerp.clone(), three.clone(), JsValue::UNDEFINED, no.clone()],
            "shortest",
            "missing argument `shortest`",
        ),
        (
            [
                slerp.clone(),
                three.clone(),
                yes.clone(),
                JsValue::from_f64(1.0),
            ],
            "speed",
            "speed: invalid type: the number 1, expected a boolean",
        ),
    ];
    for ([method, n, shortest, speed], field, says) in cases {
        let e = thrown(s.sample(&keys, method, n, shortest, speed).unwrap_err());
        assert_eq!(e.field, field, "{}", e.message);
        assert!(e.message.contains(says), "{}", e.message);
    }
}

#[wasm_bindgen_test]
fn boundary_refuses_what_would_be_clamped_or_is_no_rotation() {
    use xform3d::bindings::{export_value, snippets};
    let e = thrown(
        export_value(js(
            json!({ "rows": [[1.0]], "format": "plain", "precision": 100 }),
        ))
        .unwrap_err(),
    );
    assert_eq!(e.field, "request");
    assert!(
        e.message
            .contains("precision: invalid value: 100, expected a whole number from 1 to 15"),
        "{}",
        e.message
    );
    assert!(export_value(js(
        json!({ "rows": [[1.0]], "format": "plain", "precision": 15 })
    ))
    .is_ok());
    let e = thrown(snippets(js(json!({ "quaternion": [0, 0, 0, 0] }))).unwrap_err());
    assert_eq!(e.field, "quaternion");
    assert!(e.message.contains("norm 0"), "{}", e.message);
    // NaN and ∞ passed as numbers reach the core as null (JSON.stringify): said so.
    let q = js_sys::Array::of4(&0.0.into(), &0.0.into(), &f64::NAN.into(), &1.0.into());
    let req = js_sys::Object::new();
    js_sys::Reflect::set(&req, &"quaternion".into(), &q).unwrap();
    let e = thrown(snippets(req.into()).unwrap_err());
    assert!(e.message.contains("quaternion: 2: invalid type: null (NaN, ±Infinity and undefined become null in JSON), expected a number"), "{}", e.message);
}
