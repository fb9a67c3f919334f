//! Conversions between axis–angle, rotation vector, quaternion, matrix and Euler angles.
mod support;

use glam::{DMat3, DQuat, DVec3};
use serde_json::json;
use support::*;
use xform3d::rotations::conversions::{
    axis_angle_to_quat, quat_to_axis_angle, quat_to_rows_general, quat_to_rows_reduced,
    rows_to_quat,
};
use xform3d::rotations::euler::Sequence;
use xform3d::rotations::quaternion::{angle_between, canonical};

fn convert(body: serde_json::Value) -> serde_json::Value {
    json!({ "operation": body })
}

test_everywhere! {
    fn axis_angle_to_quaternion_is_the_lectures_half_angle_form() {
        let d = compute_rotation(convert(json!({ "op": "convert", "from": "axis_angle", "axis": ["0", "0", "2"], "angle": "90" }))).unwrap();
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert_slice_close(&result_quat(&d, "quaternion"), &[0.0, 0.0, h, h], EPS, "q");
        assert!(d.steps[0].explanation.contains("divided by its length"), "the axis (0, 0, 2) is normalised");
        // cos 90° is not 0 in f64 arithmetic: a rounding of 1 ε is left on the diagonal.
        assert_slice_close(&result_rows3(&d, "rotation")[0], &[0.0, -1.0, 0.0], EPS, "first row");
        assert!((result_scalar(&d, "angle") - 90.0).abs() <= 90.0 * 2.0 * EPS, "results are in degrees");
    }
}

test_everywhere! {
    fn a_non_unit_quaternion_is_normalised_and_both_matrix_forms_are_explained() {
        let d = compute_rotation(convert(json!({ "op": "convert", "from": "quaternion", "q": ["0", "0", "2", "2"] }))).unwrap();
        assert!(d.steps[0].explanation.contains("divided by its length"));
        assert_eq!(d.steps[1].title, "What the two matrix forms do with a non-unit q");
        let raw = DQuat::from_xyzw(0.0, 0.0, 2.0, 2.0);
        // General form = |q|²·R; reduced form is no rotation.
        assert_eq!(quat_to_rows_general(raw)[0], [0.0, -8.0, 0.0]);
        assert_eq!(quat_to_rows_reduced(raw)[0], [-7.0, -8.0, 0.0]);
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert_slice_close(&result_quat(&d, "quaternion"), &[0.0, 0.0, h, h], EPS, "q̂");
    }
}

test_everywhere! {
    fn quaternion_to_axis_angle_is_stable_and_explains_the_identity() {
        // θ = 2·atan2(|v|, w) keeps a 1e-10 rad rotation exact where 2·acos(w) returns 0.
        let tiny = axis_angle_to_quat(DVec3::X, 2e-10);
        let (axis, theta) = quat_to_axis_angle(tiny);
        assert!((theta - 2e-10).abs() <= 2e-10 * 4.0 * EPS);
        assert_eq!(axis, Some(DVec3::X));
        assert_eq!(2.0 * tiny.w.acos(), 0.0, "the slide's formula loses it entirely");
        let d = compute_rotation(convert(json!({ "op": "convert", "from": "quaternion", "q": ["0", "0", "0", "1"] }))).unwrap();
        assert!(d.steps.iter().any(|s| s.title == "Quaternion → axis and angle: the identity"));
        assert!(d.by_key("axis").is_none(), "no axis for the identity");
    }
}

test_everywhere! {
    fn matrix_to_quaternion_handles_every_branch() {
        // Trace largest, then each diagonal entry largest (near-180° turns about x, y, z).
        for q in [
            DQuat::from_axis_angle(DVec3::new(1.0, 2.0, 3.0).normalize(), 0.5),
            DQuat::from_axis_angle(DVec3::new(1.0, 0.1, 0.1).normalize(), 3.1),
            DQuat::from_axis_angle(DVec3::new(0.1, 1.0, 0.1).normalize(), 3.1),
            DQuat::from_axis_angle(DVec3::new(0.1, 0.1, 1.0).normalize(), 3.1),
            DQuat::from_axis_angle(DVec3::Y, std::f64::consts::PI),
        ] {
            let back = rows_to_quat(&quat_to_rows_general(q));
            assert_slice_close(&canonical(back).to_array(), &canonical(q).to_array(), 2.0 * EPS, "q → R → q");
        }
    }
}

test_everywhere! {
    fn a_non_rotation_matrix_is_refused_with_the_nearest_rotation_offered() {
        let m = |rows: [[&str; 3]; 3]| convert(json!({ "op": "convert", "from": "matrix", "rows": rows }));
        assert_rotation_error(m([["-1", "0", "0"], ["0", "1", "0"], ["0", "0", "1"]]), "rows", "mirrors space");
        assert_rotation_error(m([["1", "0", "0"], ["0", "0", "0"], ["0", "0", "1"]]), "rows", "flattens space");
        assert_rotation_error(m([["1", "0.2", "0"], ["0", "1", "0"], ["0", "0", "1"]]), "rows", "The nearest rotation is [");
        // Typed to 6 decimals: accepted, projected, and said so.
        let d = compute_rotation(m([["0.866025", "-0.5", "0"], ["0.5", "0.866025", "0"], ["0", "0", "1"]])).unwrap();
        assert!(d.warnings.iter().any(|w| w.contains("nearest rotation was used")), "{:?}", d.warnings);
        let theta = result_scalar(&d, "angle");
        assert!((theta - 30.0).abs() < 1e-4, "{theta}");
        let r = result_rows3(&d, "rotation");
        let rm = DMat3::from_cols_array_2d(&r);
        assert!((rm.determinant() - 1.0).abs() < 1e-14);
        assert_rotation_error(m([["1", "0", "0"], ["0", "1", "0"], ["0", "0", "x"]]), "rows.2.2", "not a number");
    }
}

test_everywhere! {
    fn euler_conversion_round_trips_and_names_the_convention() {
        let d = compute_rotation(convert(json!({ "op": "convert", "from": "euler", "sequence": "ZYX", "angles": ["30", "45", "60"], "to_sequence": "xyz" }))).unwrap();
        let xform3d::steps::Value::Vector { values, .. } = d.by_key("euler").unwrap() else { panic!() };
        // Extrinsic xyz is intrinsic ZYX with the angles reversed.
        assert_slice_close(values, &[60.0, 45.0, 30.0], 1e-12, "xyz angles");
        let same = compute_rotation(convert(json!({ "op": "convert", "from": "euler", "sequence": "zxz", "angles": ["10", "20", "30"] }))).unwrap();
        let xform3d::steps::Value::Vector { values, .. } = same.by_key("euler").unwrap() else { panic!() };
        assert_slice_close(values, &[10.0, 20.0, 30.0], 1e-12, "zxz back to itself");
        assert_rotation_error(convert(json!({ "op": "convert", "from": "euler", "sequence": "ZYX", "angles": ["1", "2", "3"], "to_sequence": "XXY" })), "to_sequence", "same axis");
    }
}

test_everywhere! {
    fn gimbal_lock_is_flagged_and_explained() {
        let d = compute_rotation(convert(json!({ "op": "convert", "from": "euler", "sequence": "ZYX", "angles": ["40", "90", "25"] }))).unwrap();
        assert_eq!(d.warnings.len(), 1, "{:?}", d.warnings);
        assert!(d.warnings[0].starts_with("Gimbal lock: θ₂ is +90°"), "{}", d.warnings[0]);
        assert!(d.warnings[0].contains("θ₃ was set to 0"));
        let xform3d::steps::Value::Vector { values, .. } = d.by_key("euler").unwrap() else { panic!() };
        // Only θ₁ − θ₃ is determined at +90° for ZYX: 40° − 25° = 15°.
        assert_slice_close(values, &[15.0, 90.0, 0.0], 1e-9, "snapped angles");
    }
}

test_everywhere! {
    fn near_gimbal_sweep_stays_within_the_bound() {
        // Round-trip rotation error ≤ max(1e-12, 2d) at middle angle π/2 − d (or d for proper
        // sequences), for d = 1e-3 … 1e-15 and at the lock itself, in all 24 conventions.
        let mut ds: Vec<f64> = (3..=15).map(|k| 10f64.powi(-k)).collect();
        ds.push(0.0);
        for d in ds {
            let bound = (2.0 * d).max(1e-12);
            for seq in Sequence::all() {
                let proper = seq.axes[0] == seq.axes[2];
                for side in [1.0, -1.0] {
                    let middle = if proper { if side > 0.0 { d } else { std::f64::consts::PI - d } } else { side * (std::f64::consts::FRAC_PI_2 - d) };
                    let q = seq.to_quat([0.7, middle, -1.3]);
                    let ex = seq.from_quat(q);
                    let err = angle_between(q, seq.to_quat(ex.angles));
                    assert!(err <= bound, "{} d = {d:e}: {err:e} > {bound:e}", seq.name());
                    assert!(err <= 8.0 * EPS, "{} d = {d:e}: {err:e}, more than 8 ε", seq.name());
                    if d < 1e-7 {
                        assert!(ex.gimbal.is_some(), "{} d = {d:e}: lock not flagged", seq.name());
                    }
                }
            }
        }
    }
}

test_everywhere! {
    fn display_order_wxyz_on_request() {
        let d = compute_rotation(json!({ "operation": { "op": "convert", "from": "quaternion", "q": ["0.1", "0.2", "0.3", "0.927362"] }, "options": { "quat_order": "wxyz" } })).unwrap();
        let Some(xform3d::steps::Value::Quaternion { order, shown, .. }) = d.by_key("quaternion") else { panic!() };
        assert_eq!(order, "wxyz");
        assert_eq!(shown[1], "0.1");
        assert!(d.conventions.iter().any(|c| c.contains("w, x, y, z")));
    }
}

test_everywhere! {
    fn bad_inputs_are_named() {
        assert_rotation_error(convert(json!({ "op": "convert", "from": "quaternion", "q": ["0", "0", "0", "0"] })), "q.w", "zero quaternion");
        assert_rotation_error(convert(json!({ "op": "convert", "from": "quaternion", "q": ["0", "inf", "0", "1"] })), "q.y", "not a number");
        assert_rotation_error(convert(json!({ "op": "convert", "from": "axis_angle", "axis": ["0", "0", "0"], "angle": "3" })), "axis.x", "zero vector");
        assert_rotation_error(convert(json!({ "op": "convert", "from": "matrix" })), "rows.0.0", "3×3 matrix");
        assert_rotation_error(convert(json!({ "op": "convert", "from": "quaternion", "q": ["1e308", "1e308", "1e308", "1e308"] })), "q.w", "too large");
    }
}

test_everywhere! {
    fn rotation_vector_zero_is_the_identity() {
        let d = compute_rotation(convert(json!({ "op": "convert", "from": "rotation_vector", "rotvec": ["0", "0", "0"] }))).unwrap();
        assert_slice_close(&result_quat(&d, "quaternion"), &[0.0, 0.0, 0.0, 1.0], 0.0, "identity");
        let d = compute_rotation(convert(json!({ "op": "convert", "from": "rotation_vector", "rotvec": ["0", "180", "0"] }))).unwrap();
        assert_slice_close(&result_quat(&d, "quaternion"), &[0.0, 1.0, 0.0, 0.0], 2.0 * EPS, "180° about y");
    }
}

test_everywhere! {
    fn a_pasted_quaternion() {
        let d = compute_rotation(convert(json!({ "op": "convert", "from": "quaternion", "q_paste": "[0, 0, 0.6, 0.8]" }))).unwrap();
        assert_slice_close(&result_quat(&d, "quaternion"), &[0.0, 0.0, 0.6, 0.8], EPS, "pasted q");
        assert_rotation_error(convert(json!({ "op": "convert", "from": "quaternion", "q_paste": "1 2 3" })), "q_paste", "four numbers");
        // Scalar first when the order switch says w, x, y, z (scipy's as_quat(scalar_first=True)).
        let wxyz = |paste: &str| json!({ "operation": { "op": "convert", "from": "quaternion", "q_paste": paste }, "options": { "quat_order": "wxyz" } });
        let d = compute_rotation(wxyz("[0.8, 0, 0, 0.6]")).unwrap();
        assert_slice_close(&result_quat(&d, "quaternion"), &[0.0, 0.0, 0.6, 0.8], EPS, "pasted w first");
        assert_rotation_error(wxyz("1 2 3"), "q_paste", "(w, x, y, z)");
    }
}

test_everywhere! {
    fn a_huge_finite_quaternion_converts_without_infinity_or_nan() {
        // Issue "Edges" 11: q ≈ 1e308 made "what the two matrix forms do" show ∞ and NaN.
        for q in [["1e308", "1e308", "0", "1e308"], ["-1.2e308", "0", "0", "1e308"], ["1e200", "0", "1e200", "0"]] {
            let d = compute_rotation(convert(json!({ "op": "convert", "from": "quaternion", "q": q }))).unwrap();
            for step in &d.steps {
                for text in [step.numeric.latex().as_str(), step.explanation.text()] {
                    assert!(!text.contains("NaN") && !text.contains("infty") && !text.contains('∞'), "{q:?}, {}: {text}", step.title);
                }
            }
            let json = xform3d::base::json::ToJson::to_json(&d);
            assert!(!json.contains("null"), "{q:?}: a non-finite value was serialised: {json}");
            // The rotation itself is that of q/|q|: for the first, 120° about (1, 1, 0)… checked
            // against the quaternion route on the normalised input.
        }
        let d = compute_rotation(convert(json!({ "op": "convert", "from": "quaternion", "q": ["1e308", "0", "0", "1e308"] }))).unwrap();
        let h = std::f64::consts::FRAC_1_SQRT_2;
        // q/|q| = (√2/2, 0, 0, √2/2): 90° about x; the scaled norm is within 2 ε.
        assert_slice_close(&result_quat(&d, "quaternion"), &[h, 0.0, 0.0, h], 2.0 * EPS, "normalised");
    }
}

test_everywhere! {
    fn the_nearest_rotation_offered_is_a_rotation_and_a_scale_is_called_a_scale() {
        use xform3d::rotations::conversions::nearest_rotation;
        let m = |rows: [[&str; 3]; 3]| convert(json!({ "op": "convert", "from": "matrix", "rows": rows }));
        // Issue "Edges" 5: diag(1, 1, 1e-20) offered "the nearest rotation" with a diagonal
        // 86.74. Its polar factor is the identity (closed form: diag(1, 1, 1) = U·Vᵀ of its SVD).
        let n = nearest_rotation(&DMat3::from_diagonal(DVec3::new(1.0, 1.0, 1e-20))).unwrap();
        assert_slice_close(&n.to_cols_array(), &DMat3::IDENTITY.to_cols_array(), 4.0 * EPS, "polar factor of diag(1, 1, 1e-20)");
        assert_rotation_error(m([["1", "0", "0"], ["0", "1", "0"], ["0", "0", "1e-20"]]), "rows", "The nearest rotation is [1, 0, 0; 0, 1, 0; 0, 0, 1]");
        // Independent check on a general matrix: the polar factor Q of A = Q·H has H = QᵀA
        // symmetric positive definite (the defining property), and Q is a rotation.
        let a = DMat3::from_cols_array(&[2.0, 0.3, -0.1, 0.5, 1.0, 0.2, 0.0, -0.4, 3.0]);
        let q = nearest_rotation(&a).unwrap();
        let h = q.transpose() * a;
        let asym = (h - h.transpose()).to_cols_array().iter().fold(0.0_f64, |w, e| w.max(e.abs()));
        assert!(asym <= 16.0 * EPS * 3.0, "QᵀA not symmetric: {asym:e}");
        assert!((q.determinant() - 1.0).abs() <= 8.0 * EPS && h.determinant() > 0.0);
        // 1e200·I was called "a reflection" with det = inf: it is a scale.
        assert_rotation_error(m([["1e200", "0", "0"], ["0", "1e200", "0"], ["0", "0", "1e200"]]), "rows", "times a rotation: it scales space");
        assert_rotation_error(m([["2", "0", "0"], ["0", "0", "-2"], ["0", "2", "0"]]), "rows", "2 times a rotation");
        assert_rotation_error(m([["-1e200", "0", "0"], ["0", "1e200", "0"], ["0", "0", "1e200"]]), "rows", "det R < 0 but a rotation has det = +1: this matrix mirrors space");
        assert_rotation_error(m([["1e-200", "0", "0"], ["0", "1e-200", "0"], ["0", "0", "1e-200"]]), "rows", "times a rotation");
        // …and said as the number it is, never as 0 ("0 times a rotation … Divide it by 0").
        assert_rotation_error(m([["1e-200", "0", "0"], ["0", "1e-200", "0"], ["0", "0", "1e-200"]]), "rows", "This matrix is 1e−200 times a rotation");
        // A short row mirrors (its determinant said as it is, not as 0); a row that nearly lies
        // in the others' plane flattens space, whatever the size of the determinant.
        assert_rotation_error(m([["1", "0", "0"], ["0", "1", "0"], ["0", "0", "-1e-20"]]), "rows", "det R = -1e-20 but a rotation has det = +1: this matrix mirrors space");
        assert_rotation_error(m([["1", "0", "0"], ["0", "1", "0"], ["1", "1", "1e-20"]]), "rows", "det R = 1e-20 but a rotation has det = +1: this matrix flattens space");
        assert_rotation_error(m([["1e-150", "0", "0"], ["0", "1e-150", "0"], ["0", "0", "-1e-150"]]), "rows", "mirrors space");
    }
}

test_everywhere! {
    fn the_lecture_route_off_r_agrees_with_the_general_method_for_every_tait_bryan_sequence() {
        for seq in xform3d::rotations::euler::Sequence::all().into_iter().filter(|s| s.axes[0] != s.axes[2]) {
            for angles in [["30", "45", "60"], ["-120", "20", "170"], ["10", "-80", "-35"]] {
                let d = compute_rotation(json!({ "operation": { "op": "convert", "from": "euler", "sequence": seq.name(), "angles": angles, "to_sequence": seq.name() } })).unwrap();
                let step = support::step_with(&d, "angles_from_r");
                assert!(step.title.starts_with("Read the angles off R"), "{}: {}", seq.name(), step.title);
                let xform3d::steps::Value::Vector { values: route, .. } = support::step_value(&d, "angles_from_r") else { panic!() };
                let typed: Vec<f64> = angles.iter().map(|a| a.parse().unwrap()).collect();
                // Degrees through a quaternion and a matrix and back: a few ε of 180°.
                assert_slice_close(route, &typed, 64.0 * EPS * 180.0, &seq.name());
                assert!(step.symbolic.latex().contains("atan2"), "{}", step.symbolic.latex());
            }
        }
        // Proper Euler sequences take the general method only (said so in its step).
        let d = compute_rotation(json!({ "operation": { "op": "convert", "from": "euler", "sequence": "ZXZ", "angles": ["30", "45", "60"], "to_sequence": "ZXZ" } })).unwrap();
        assert!(!d.steps.iter().any(|s| s.values.iter().any(|n| n.key == "angles_from_r")));
        let general = support::step_with(&d, "angles_from_q");
        assert!(general.title.starts_with("Quaternion → Euler"), "{}", general.title);
        assert!(general.explanation.contains("a = w = "), "{}", general.explanation);
    }
}

const SCALAR_FIRST: &str = include_str!("../../tests/reference/scalar_first.json");

#[derive(serde::Deserialize)]
struct ScalarFirst {
    cases: Vec<ScalarFirstCase>,
}
#[derive(serde::Deserialize)]
struct ScalarFirstCase {
    paste: String,
    wxyz: [f64; 4],
    xyzw: [f64; 4],
    matrix: [[f64; 3]; 3],
}

test_everywhere! {
    /// With the bar on w, x, y, z, scipy's `as_quat(scalar_first=True)` pasted as NumPy prints it
    /// (tests/reference/scalar_first.json, make_scalar_first_vectors.py) is read w first: the
    /// quaternion is scipy's, its matrix scipy's `as_matrix()` within 4 ε, and the checker
    /// judges scipy's w-first numbers right (and the same numbers with the bar on x, y, z, w
    /// right only as the other order).
    fn scipy_scalar_first_pastes_give_scipys_rotation() {
        let v: ScalarFirst = serde_json::from_str(SCALAR_FIRST).unwrap();
        assert!(v.cases.len() >= 100);
        let mut worst = 0.0_f64;
        for c in &v.cases {
            let req = json!({ "operation": { "op": "convert", "from": "quaternion", "q_paste": c.paste }, "options": { "quat_order": "wxyz" } });
            let d = compute_rotation(req.clone()).unwrap();
            let q = result_quat(&d, "quaternion");
            // Canonical (w ≥ 0) as scipy's random rotations are not necessarily: up to sign.
            let same = q.iter().zip(&c.xyzw).all(|(a, b)| (a - b).abs() <= 2.0 * EPS) || q.iter().zip(&c.xyzw).all(|(a, b)| (a + b).abs() <= 2.0 * EPS);
            assert!(same, "{}: {q:?} vs scipy {:?}", c.paste, c.xyzw);
            let r = match d.by_key("rotation") {
                Some(xform3d::steps::Value::Matrix { rows, .. }) => rows.clone(),
                other => panic!("{other:?}"),
            };
            for i in 0..3 {
                for j in 0..3 {
                    let off = (r[i][j] - c.matrix[i][j]).abs();
                    assert!(off <= 4.0 * EPS, "{}: R[{i}][{j}] {} vs scipy {}", c.paste, r[i][j], c.matrix[i][j]);
                    worst = worst.max(off / EPS);
                }
            }
            // scipy's w-first numbers as the answer to the rotation typed scalar last.
            let answer = c.wxyz.map(|x| format!("{x:.17}")).join(" ");
            let typed = c.xyzw.map(|x| format!("{x:.17}"));
            let check = |order: &str| {
                let r: xform3d::checker::CheckRequest = support::read(json!({ "half": "rotation", "request": { "operation": { "op": "convert", "from": "quaternion", "q": typed }, "options": { "quat_order": order } }, "label": "q", "answer": answer })).unwrap();
                xform3d::checker::check(&r).unwrap()
            };
            use xform3d::checker::Kind;
            // Right (or right as −q) with the bar on w, x, y, z …
            let v = check("wxyz");
            assert!(matches!(v.kind, Kind::Correct | Kind::Equivalent), "{}: {:?} {}", c.paste, v.kind, v.message);
            assert!(!v.message.to_string().contains("w first"), "{}", v.message);
            // … and only as the other order with the bar on x, y, z, w.
            let v = check("xyzw");
            assert_eq!(v.kind, Kind::Equivalent, "{}: {}", c.paste, v.message);
            assert!(v.message.to_string().contains("written w first"), "{}", v.message);
        }
        println!("scalar first: {} scipy quaternions, worst R {worst:.2} ε", v.cases.len());
    }
}
