//! Rodrigues' formula, term by term, and its vector-component form.
mod support;

use glam::{DMat4, DVec3};
use serde_json::json;
use support::*;
use xform3d::base::matrix::rows;
use xform3d::rotations::rodrigues::{matrix, skew, sym};

test_everywhere! {
    fn rodrigues_matches_glam_and_the_lecture_special_cases() {
        for (axis, theta) in [(DVec3::X, 0.4), (DVec3::Y, -2.0), (DVec3::Z, 3.0), (DVec3::new(1.0, -2.0, 0.5).normalize(), 1.234)] {
            assert_rows_close(&rows(&matrix(axis, theta)), &rows(&DMat4::from_axis_angle(axis, theta)), 8.0 * EPS, "vs glam");
        }
        // Rotate((a), 0) = I.
        assert_rows_close(&rows(&matrix(DVec3::new(0.6, 0.0, 0.8), 0.0)), &rows(&DMat4::IDENTITY), 0.0, "θ = 0");
    }
}

test_everywhere! {
    fn sym_and_skew_do_what_the_lecture_says() {
        let a = DVec3::new(0.36, 0.48, 0.8);
        let x = DVec3::new(1.0, -2.0, 3.0);
        let apply = |m: [[f64; 3]; 3]| DVec3::new(m[0][0] * x.x + m[0][1] * x.y + m[0][2] * x.z, m[1][0] * x.x + m[1][1] * x.y + m[1][2] * x.z, m[2][0] * x.x + m[2][1] * x.y + m[2][2] * x.z);
        assert_slice_close(&apply(sym(a)).to_array(), &(a * a.dot(x)).to_array(), 4.0 * EPS, "Sym(a)x = a(a·x)");
        assert_slice_close(&apply(skew(a)).to_array(), &a.cross(x).to_array(), 4.0 * EPS, "Skew(a)x = a × x");
    }
}

test_everywhere! {
    fn a_non_unit_axis_is_normalised_and_the_step_says_so() {
        let d = compute(json!({ "operation": { "op": "rodrigues", "axis": ["0", "0", "2"], "angle": "90" }, "points": [["1", "0", "0"]] })).unwrap();
        assert!(d.steps[0].explanation.contains("divided by its length"));
        assert_slice_close(&result_vector(&d, "point.1"), &[0.0, 1.0, 0.0, 1.0], 2.0 * EPS, "R(x)");
        let unit = compute(json!({ "operation": { "op": "rodrigues", "axis": ["0", "0", "1"], "angle": "90" } })).unwrap();
        assert!(unit.steps[0].explanation.contains("already is"));
    }
}

test_everywhere! {
    fn the_vector_component_form_equals_the_matrix() {
        // One list of points, both forms shown for each (the first three written out).
        let d = compute(json!({ "operation": { "op": "rodrigues", "axis": ["1", "1", "1"], "angle": "120" }, "points": [["1", "2", "3"], ["0", "0", "1"]] })).unwrap();
        // 120° about (1, 1, 1) permutes the axes: (x, y, z) → (z, x, y).
        assert_slice_close(&result_vector(&d, "point.1"), &[3.0, 1.0, 2.0, 1.0], 16.0 * EPS, "R·p");
        assert!(d.steps.iter().any(|s| s.title == "The vector-component form (point 2)"));
        let step = d.steps.iter().find(|s| s.title == "The vector-component form (point 1)").unwrap();
        let get = |l: &str| match &step.values.iter().find(|n| n.label == l).unwrap().value {
            xform3d::steps::Value::Vector { values, .. } => values.clone(),
            _ => panic!(),
        };
        assert_slice_close(&get("x_\\parallel"), &[2.0, 2.0, 2.0], 8.0 * EPS, "x∥ = (a·x)a");
        assert_slice_close(&get("x_\\perp"), &[-1.0, 0.0, 1.0], 8.0 * EPS, "x⊥");
        assert_slice_close(&get("R(x)"), &get("R\\,x"), 16.0 * EPS, "component form vs matrix");
    }
}

test_everywhere! {
    fn rodrigues_bad_input() {
        assert_field_error(json!({ "operation": { "op": "rodrigues", "axis": ["0", "0", "0"], "angle": "9" } }), "axis.x", "zero vector");
        assert_field_error(json!({ "operation": { "op": "rodrigues", "axis": ["0", "0", "1"], "angle": "9" }, "points": [["a", "0", "0"]] }), "points.0.x", "not a number");
    }
}
