//! The answer checker: each diagnosis, with the mistake made on purpose.
mod support;

use glam::{DMat4, DVec3};
use serde_json::json;
use xform3d::base::matrix::rows;
use xform3d::checker::{check, CheckRequest, Kind};
use xform3d::export::{grid, Format, Numbers};

fn verdict(v: serde_json::Value) -> (Kind, String) {
    let r: CheckRequest = support::read(v).expect("check request");
    let v = check(&r).unwrap();
    (v.kind, v.message.to_string())
}

fn text(m: &DMat4, numbers: Numbers, precision: u32) -> String {
    grid(
        &rows(m).iter().map(|r| r.to_vec()).collect::<Vec<_>>(),
        Format::Matlab,
        numbers,
        precision,
    )
}

fn rz(deg: f64) -> DMat4 {
    DMat4::from_rotation_z(deg.to_radians())
}

fn transform(op: serde_json::Value, answer: &str) -> (Kind, String) {
    verdict(json!({ "half": "transform", "request": { "operation": op }, "answer": answer }))
}

test_everywhere! {
    fn correct_and_rounded() {
        let op = json!({ "op": "rotate", "axis": "z", "angle": "30" });
        assert_eq!(transform(op.clone(), &text(&rz(30.0), Numbers::Full, 6)).0, Kind::Correct);
        let (k, m) = transform(op.clone(), &text(&rz(30.0), Numbers::Rounded, 4));
        assert_eq!(k, Kind::Rounded);
        // 0.8660 is printed 0.866: three decimals.
        assert!(m.contains("3 decimals"), "{m}");
        // Exact forms are read too, and a 3×3 answer is fine for a rotation.
        assert_eq!(transform(op.clone(), "[√3/2 -1/2 0; 1/2 √3/2 0; 0 0 1]").0, Kind::Correct);
        // Rounded too far is not correct.
        assert_ne!(transform(op, "[0.8 -0.5 0; 0.5 0.8 0; 0 0 1]").0, Kind::Correct);
    }
}

test_everywhere! {
    fn transposed_is_the_inverse_rotation() {
        let (k, m) = transform(json!({ "op": "rotate", "axis": "z", "angle": "30" }), &text(&rz(30.0).transpose(), Numbers::Rounded, 6));
        assert_eq!(k, Kind::Mistake);
        assert!(m.contains("transposed") && m.contains("inverse"), "{m}");
    }
}

test_everywhere! {
    fn row_vector_convention() {
        let op = json!({ "op": "chain", "items": [ { "op": "rotate", "axis": "z", "angle": "30" }, { "op": "translate", "d": ["1", "2", "3"] } ] });
        let m = DMat4::from_translation(DVec3::new(1.0, 2.0, 3.0)) * rz(30.0);
        let (k, msg) = transform(op, &text(&m.transpose(), Numbers::Full, 6));
        assert_eq!(k, Kind::Mistake);
        assert!(msg.contains("row-vector convention"), "{msg}");
    }
}

test_everywhere! {
    fn multiplication_order_reversed() {
        let op = json!({ "op": "chain", "items": [ { "op": "rotate", "axis": "z", "angle": "30" }, { "op": "translate", "d": ["1", "2", "3"] } ] });
        let wrong = rz(30.0) * DMat4::from_translation(DVec3::new(1.0, 2.0, 3.0));
        let (k, msg) = transform(op, &text(&wrong, Numbers::Full, 6));
        assert_eq!(k, Kind::Mistake);
        assert!(msg.contains("order is reversed"), "{msg}");
    }
}

test_everywhere! {
    fn degrees_read_as_radians_and_the_sign() {
        let op = json!({ "op": "rotate", "axis": "z", "angle": "30" });
        let (k, msg) = transform(op.clone(), &text(&DMat4::from_rotation_z(30.0), Numbers::Rounded, 6));
        assert_eq!(k, Kind::Mistake);
        assert!(msg.contains("read as radians"), "{msg}");
        let (k, msg) = transform(op, &text(&rz(-30.0), Numbers::Rounded, 6));
        assert_eq!(k, Kind::Mistake);
        // Rz(−θ) is also Rz(θ)ᵀ: either diagnosis names the inverse turn.
        assert!(msg.contains("transposed") || msg.contains("sign"), "{msg}");
        let (k, msg) = transform(json!({ "op": "pivot", "pivot": ["1", "1", "0"], "angle": "30" }),
            &text(&(DMat4::from_translation(DVec3::new(1.0, 1.0, 0.0)) * rz(-30.0) * DMat4::from_translation(DVec3::new(-1.0, -1.0, 0.0))), Numbers::Full, 6));
        assert_eq!(k, Kind::Mistake);
        assert!(msg.contains("sign of the angle"), "{msg}");
    }
}

test_everywhere! {
    fn another_euler_order() {
        let op = json!({ "op": "euler", "sequence": "ZYX", "angles": ["30", "45", "60"] });
        let xyz = xform3d::rotations::euler::Sequence::parse("s", "XYZ").unwrap().matrix([30f64.to_radians(), 45f64.to_radians(), 60f64.to_radians()]);
        let (k, msg) = transform(op, &text(&xyz, Numbers::Full, 6));
        assert_eq!(k, Kind::Mistake);
        assert!(msg.contains("XYZ"), "{msg}");
    }
}

test_everywhere! {
    fn missing_normalisation() {
        let op = json!({ "op": "rodrigues", "axis": ["0", "0", "2"], "angle": "90" });
        let raw = xform3d::rotations::rodrigues::matrix(DVec3::new(0.0, 0.0, 2.0), 90f64.to_radians());
        let (k, msg) = transform(op, &text(&raw, Numbers::Full, 6));
        assert_eq!(k, Kind::Mistake);
        assert!(msg.contains("not normalised"), "{msg}");
    }
}

test_everywhere! {
    fn quaternion_answers() {
        let req = json!({ "operation": { "op": "convert", "from": "axis_angle", "axis": ["0", "0", "1"], "angle": "90" } });
        let rot = |answer: &str| verdict(json!({ "half": "rotation", "request": req, "key": "quaternion", "answer": answer }));
        assert_eq!(rot("[0, 0, 0.7071068, 0.7071068]").0, Kind::Rounded);
        assert_eq!(rot("0 0 -0.70710678 -0.70710678").0, Kind::Equivalent);
        assert!(rot("0 0 -0.70710678 -0.70710678").1.contains("−q"));
        assert!(rot("0.70710678, 0, 0, 0.70710678").1.contains("w first"));
        let (k, m) = rot("0 0 -0.70710678 0.70710678");
        assert_eq!(k, Kind::Mistake);
        assert!(m.contains("conjugate"), "{m}");
        let (k, m) = rot("1 2 3 4");
        assert_eq!(k, Kind::Wrong);
        assert!(m.contains("largest difference"), "{m}");
        let (k, m) = rot("1 2 3");
        assert_eq!(k, Kind::Wrong);
        assert!(m.contains("3 numbers but the result has 4"), "{m}");
    }
}

test_everywhere! {
    /// With the order switch on w, x, y, z the answer is read scalar first, as it is shown: w
    /// first is right, x, y, z, w is the other order (said so), and the conjugate is still found.
    fn quaternion_answers_follow_the_order_switch() {
        let req = json!({ "operation": { "op": "convert", "from": "axis_angle", "axis": ["0", "0", "1"], "angle": "90" }, "options": { "quat_order": "wxyz" } });
        let rot = |answer: &str| verdict(json!({ "half": "rotation", "request": req, "key": "quaternion", "answer": answer }));
        assert_eq!(rot("0.70710678, 0, 0, 0.70710678").0, Kind::Rounded);
        assert_eq!(rot("-0.70710678, 0, 0, -0.70710678").0, Kind::Equivalent);
        let (k, m) = rot("0 0 0.70710678 0.70710678");
        assert_eq!(k, Kind::Equivalent);
        assert!(m.contains("written w last"), "{m}");
        let (k, m) = rot("0.70710678 0 0 -0.70710678");
        assert_eq!(k, Kind::Mistake);
        assert!(m.contains("conjugate"), "{m}");
        // A non-unit q typed in: its unnormalised form, w first, is the named mistake.
        let req = json!({ "operation": { "op": "convert", "from": "quaternion", "q": ["0", "0", "1", "1"] }, "options": { "quat_order": "wxyz" } });
        let (k, m) = verdict(json!({ "half": "rotation", "request": req, "key": "quaternion", "answer": "1 0 0 1" }));
        assert_eq!(k, Kind::Mistake);
        assert!(m.contains("not normalised"), "{m}");
    }
}

test_everywhere! {
    fn unreadable_answers_are_field_errors() {
        let r: CheckRequest = support::read(json!({ "half": "transform", "request": { "operation": { "op": "rotate", "axis": "z", "angle": "30" } }, "answer": "[[1, 2], [3" })).unwrap();
        assert_eq!(check(&r).unwrap_err().field, "answer");
        let r: CheckRequest = support::read(json!({ "half": "transform", "request": { "operation": { "op": "rotate", "axis": "z", "angle": "x" } }, "answer": "1" })).unwrap();
        assert_eq!(check(&r).unwrap_err().field, "angle");
    }
}

test_everywhere! {
    fn convert_checks_every_result_and_names_the_half_angle_slip() {
        let convert = |answer: &str| verdict(json!({ "half": "rotation", "request": { "operation": {
            "op": "convert", "from": "axis_angle", "axis": ["0", "0", "1"], "angle": "90", "to_sequence": "ZYX" } }, "answer": answer }));
        let (k, m) = convert("[0, 0, √2/2, √2/2]");
        assert_eq!(k, Kind::Correct, "{m}");
        assert!(m.contains("the quaternion q"), "{m}");
        let (k, m) = convert("[0 -1 0; 1 0 0; 0 0 1]");
        assert_eq!(k, Kind::Correct, "{m}");
        assert!(m.contains("the rotation matrix R"), "{m}");
        let (k, m) = convert("90 0 0");
        assert_eq!(k, Kind::Correct, "{m}");
        assert!(m.contains("the Euler angles"), "{m}");
        let (k, m) = convert("90");
        assert_eq!(k, Kind::Correct, "{m}");
        // sin 90°, cos 90° where sin 45°, cos 45° belong.
        let (k, m) = convert("0 0 1 0");
        assert_eq!(k, Kind::Mistake, "{m}");
        assert!(m.contains("half angle"), "{m}");
        // The verdict follows the request: the same answer against 60° is wrong.
        let (k, _) = verdict(json!({ "half": "rotation", "request": { "operation": {
            "op": "convert", "from": "axis_angle", "axis": ["0", "0", "1"], "angle": "60" } }, "answer": "[0, 0, √2/2, √2/2]" }));
        assert_ne!(k, Kind::Correct);
    }
}

test_everywhere! {
    fn a_shear_with_the_wrong_sign_is_named() {
        let op = json!({ "op": "shear", "plane": "xy", "by": "angle", "value": "60" });
        let (k, m) = transform(op, "[1 -√3/3 0 0; 0 1 0 0; 0 0 1 0; 0 0 0 1]");
        assert_eq!(k, Kind::Mistake, "{m}");
        assert!(m.contains("wrong sign"), "{m}");
    }
}

test_everywhere! {
    /// A product's factors in the other order are named: p·q asked, q·p typed; the lecture's qq′
    /// asked, Hamilton's q·q′ in the slide's order typed.
    fn quaternion_products_in_the_other_order_are_named() {
        // p·q = (1, 1, 1, 1) and q·p = (1, 1, −1, 1): not ±p·q, as the scalar part is not 0.
        let p = ["1", "0", "0", "1"];
        let q = ["0", "1", "0", "1"];
        let product = json!({ "operation": { "op": "algebra", "kind": "product", "p": p, "q": q } });
        let check = |req: &serde_json::Value, answer: &str| verdict(json!({ "half": "rotation", "request": req, "answer": answer }));
        assert_eq!(check(&product, "1 1 1 1").0, Kind::Correct);
        let (k, m) = check(&product, "1 1 -1 1");
        assert_eq!(k, Kind::Mistake);
        assert!(m.contains("other order"), "{m}");
        // The lecture's qq′ with q = (1, 0, 0, 1) (the first field, p) and q′ = (0, 1, 0, 1):
        // Hamilton's q′·q = (1, 1, −1, 1); in the slide's written order, (1, 1, 1, 1).
        let lecture = json!({ "operation": { "op": "algebra", "kind": "lecture_product", "p": p, "q": q } });
        assert_eq!(check(&lecture, "1 1 -1 1").0, Kind::Correct);
        let (k, m) = check(&lecture, "1 1 1 1");
        assert_eq!(k, Kind::Mistake);
        assert!(m.contains("Hamilton's q·q′"), "{m}");
    }
}

test_everywhere! {
    /// The interpolation panel's results can be checked: SLERP halfway from no turn to 120°
    /// about z is the turn by 60°; its conjugate and LERP's q at t = 1/4 (not SLERP's) are named.
    fn interpolation_answers_are_checked_against_the_result_asked_for() {
        let key = |deg: &str| json!({ "kind": "axis_angle", "axis": ["0", "0", "1"], "angle": deg });
        let req = |t: &str| json!({ "operation": { "keys": [key("0"), key("120")], "t": t } });
        let check = |t: &str, key: &str, answer: &str| verdict(json!({ "half": "interpolation", "request": req(t), "key": key, "answer": answer }));
        assert_eq!(check("0.5", "q.slerp", "0 0 1/2 sqrt(3)/2").0, Kind::Correct);
        let (k, m) = check("0.5", "q.slerp", "0 0 -1/2 sqrt(3)/2");
        assert_eq!(k, Kind::Mistake);
        assert!(m.contains("conjugate"), "{m}");
        // At t = 1/4 LERP's q is not SLERP's (LERP does not turn at constant speed).
        let lerp = {
            let (s, c) = (0.25f64 * 3f64.sqrt() / 2.0, 0.75 + 0.25 * 0.5);
            let n = (s * s + c * c).sqrt();
            format!("0 0 {} {}", s / n, c / n)
        };
        let (k, m) = check("0.25", "q.slerp", &lerp);
        assert_eq!(k, Kind::Mistake, "{m}");
        assert!(m.contains("LERP's q"), "{m}");
        assert_eq!(check("0.5", "euler.slerp", "60 0 0").0, Kind::Correct);
    }
}

test_everywhere! {
    /// A practice exercise's answer, typed in reading order, is judged right by the checker, in
    /// the wasm build too (the panels whose form is the request's fields as they are).
    fn practice_answers_are_judged_right() {
        use xform3d::exercises::exercise;
        use xform3d::practice::LEVELS;
        use xform3d::base::units::AngleUnit;
        let halves = [
            ("transform", &["translate", "scale", "shear", "rotate", "euler", "pivot", "arbitrary_axis", "rodrigues", "look_at", "projection"][..]),
            ("rotation", &["convert", "algebra", "mean", "align"][..]),
        ];
        let mut judged = 0;
        for (half, panels) in halves {
            for panel in panels {
                for level in 1..=LEVELS {
                    for seed in [1, 77, 2026] {
                        let e = exercise(panel, level, seed, AngleUnit::Deg, false).unwrap();
                        let state: serde_json::Value = serde_json::from_str(&e.state).unwrap();
                        let mut op = state["editor"].clone();
                        op.as_object_mut().unwrap().insert("op".into(), json!(panel));
                        // `op` first, as the page sends it.
                        let mut first = serde_json::Map::new();
                        first.insert("op".into(), json!(panel));
                        for (k, v) in op.as_object().unwrap() {
                            if k != "op" {
                                first.insert(k.clone(), v.clone());
                            }
                        }
                        let answer: Vec<String> = e.answer.iter().map(|r| r.iter().map(|x| format!("{x:?}")).collect::<Vec<_>>().join(" ")).collect();
                        let (k, m) = verdict(json!({ "half": half, "request": { "operation": first, "options": { "angle_unit": "deg" } }, "answer": answer.join("\n") }));
                        assert_eq!(k, Kind::Correct, "{panel} {level} {seed}: {m}");
                        judged += 1;
                    }
                }
            }
        }
        assert_eq!(judged, 14 * 3 * 3);
    }
}

test_everywhere! {
    /// A result is asked for by its key; a label, as library callers sent before keys, still
    /// asks for the same result, and a key wins over a label. A key or label of no result says so.
    fn a_result_is_asked_for_by_key_and_still_by_label() {
        let req = json!({ "operation": { "op": "convert", "from": "axis_angle", "axis": ["0", "0", "1"], "angle": "90" } });
        let q = "0 0 sqrt(2)/2 sqrt(2)/2";
        let by = |which: serde_json::Value| {
            let mut r = json!({ "half": "rotation", "request": req, "answer": q });
            r.as_object_mut().unwrap().extend(which.as_object().unwrap().clone());
            verdict(r).0
        };
        assert_eq!(by(json!({ "key": "quaternion" })), Kind::Correct);
        assert_eq!(by(json!({ "label": "q" })), Kind::Correct);
        assert_eq!(by(json!({ "key": "quaternion", "label": "R" })), Kind::Correct);
        for which in [json!({ "key": "q" }), json!({ "label": "quaternion" })] {
            let mut r = json!({ "half": "rotation", "request": req, "answer": q });
            r.as_object_mut().unwrap().extend(which.as_object().unwrap().clone());
            let read: xform3d::checker::CheckRequest = xform3d::messages::errors::read(&r.to_string()).unwrap();
            let e = xform3d::checker::check(&read).unwrap_err();
            assert!(e.message.text().contains("no such result"), "{which}: {e}");
        }
    }
}
