//! S, S⁻¹ and scaling about a fixed point.
mod support;

use glam::DVec3;
use serde_json::json;
use support::*;
use xform3d::base::matrix::rows;
use xform3d::transformations::scale::about_point;

test_everywhere! {
    fn scale_and_its_inverse() {
        let d = compute(json!({ "operation": { "op": "scale", "s": ["2", "0.5", "-1"] }, "points": [["1", "2", "3"]] })).unwrap();
        assert_eq!(result_rows(&d, "matrix"), [[2.0, 0.0, 0.0, 0.0], [0.0, 0.5, 0.0, 0.0], [0.0, 0.0, -1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]);
        assert_eq!(result_vector(&d, "point.1"), [2.0, 1.0, -3.0, 1.0]);
        let xform3d::steps::Value::Matrix { rows, .. } = step_value(&d, "inverse") else { panic!() };
        assert_eq!([rows[0][0], rows[1][1], rows[2][2]], [0.5, 2.0, -1.0]);
    }
}

test_everywhere! {
    fn scaling_about_a_fixed_point_keeps_it_and_matches_the_closed_form() {
        let d = compute(json!({ "operation": { "op": "scale", "s": ["2", "3", "4"], "fixed": ["1", "-1", "2"] } })).unwrap();
        let m = result_rows(&d, "matrix");
        // Closed form: last column (1 − s)·pf.
        assert_eq!(m, [[2.0, 0.0, 0.0, -1.0], [0.0, 3.0, 0.0, 2.0], [0.0, 0.0, 4.0, -6.0], [0.0, 0.0, 0.0, 1.0]]);
        let pf = DVec3::new(1.0, -1.0, 2.0);
        assert_eq!(about_point(DVec3::new(2.0, 3.0, 4.0), pf).transform_point3(pf), pf);
        assert_eq!(rows(&about_point(DVec3::new(2.0, 3.0, 4.0), pf)), m);
    }
}

test_everywhere! {
    fn a_zero_scale_factor_is_refused_by_name() {
        assert_field_error(json!({ "operation": { "op": "scale", "s": ["1", "0", "1"] } }), "s.y", "sy is 0");
        assert_field_error(json!({ "operation": { "op": "scale", "s": ["1", "1", "NaN"] } }), "s.z", "not a number");
        assert_field_error(json!({ "operation": { "op": "scale", "s": ["1", "1", "1"], "fixed": ["", "0", "0"] } }), "fixed.x", "empty");
    }
}
