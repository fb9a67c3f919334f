//! T(d) and T⁻¹ (the lecture's 3D Translation).
mod support;

use glam::{DMat4, DVec3};
use serde_json::json;
use support::*;
use xform3d::base::matrix::rows;

test_everywhere! {
    fn translation_matches_the_lecture_and_glam() {
        let d = compute(json!({ "operation": { "op": "translate", "d": ["2", "-3", "0.5"] }, "points": [["1", "1", "1"]] })).unwrap();
        let t = result_rows(&d, "matrix");
        assert_eq!(t, [[1.0, 0.0, 0.0, 2.0], [0.0, 1.0, 0.0, -3.0], [0.0, 0.0, 1.0, 0.5], [0.0, 0.0, 0.0, 1.0]]);
        assert_eq!(t, rows(&DMat4::from_translation(DVec3::new(2.0, -3.0, 0.5))));
        assert_eq!(result_vector(&d, "point.1"), [3.0, -2.0, 1.5, 1.0]);
    }
}

test_everywhere! {
    fn inverse_is_minus_d_and_undoes_it_exactly() {
        let d = compute(json!({ "operation": { "op": "translate", "d": ["2", "-3", "0.5"] } })).unwrap();
        let inv = step_value(&d, "inverse");
        let xform3d::steps::Value::Matrix { rows, .. } = inv else { panic!() };
        assert_eq!(rows[0][3], -2.0);
        assert_eq!(rows[1][3], 3.0);
        assert_eq!(rows[2][3], -0.5);
    }
}

test_everywhere! {
    fn translation_bad_input_names_the_component() {
        assert_field_error(json!({ "operation": { "op": "translate", "d": ["2", "x", "0"] } }), "d.y", "dy");
        assert_field_error(json!({ "operation": { "op": "translate", "d": ["1e309", "0", "0"] } }), "d.x", "too large");
    }
}
