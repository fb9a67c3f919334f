//! Rotation about a pivot: M = T(pf)·R·T(−pf), the lecture's z closed form, any axis.
mod support;

use glam::{DMat4, DVec3};
use serde_json::json;
use support::*;
use xform3d::base::matrix::rows;
use xform3d::transformations::pivot::{closed_form_z, product};

/// The closed form and the product differ in how the last column is summed (three products,
/// entries up to |pf| ≤ 10): 8 ε relative to 10.
const PIVOT_TOL: f64 = 8.0 * EPS * 10.0;

test_everywhere! {
    fn z_closed_form_equals_the_product_every_15_degrees() {
        let pf = DVec3::new(3.0, -2.0, 5.0);
        for k in -24..=24 {
            let theta = (15.0 * k as f64).to_radians();
            assert_rows_close(&closed_form_z(pf, theta), &rows(&product(DVec3::Z, pf, theta)), PIVOT_TOL, "closed vs product");
        }
    }
}

test_everywhere! {
    fn lecture_example_rotate_90_about_1_1() {
        let d = compute(json!({ "operation": { "op": "pivot", "pivot": ["1", "1", "0"], "angle": "90" }, "points": [["2", "1", "0"]] })).unwrap();
        // (2, 1) is one unit right of the pivot (1, 1); a quarter turn puts it one unit above.
        assert_slice_close(&result_vector(&d, "point.1"), &[1.0, 2.0, 0.0, 1.0], 4.0 * EPS, "p'");
        assert_eq!(result_shown(&d, "matrix")[0], ["0", "−1", "0", "2"]);
        assert_eq!(result_shown(&d, "matrix")[1], ["1", "0", "0", "0"]);
    }
}

test_everywhere! {
    fn pivot_steps_show_the_product_the_closed_form_and_the_check() {
        let d = compute(json!({ "operation": { "op": "pivot", "pivot": ["2", "3", "0"], "angle": "30" } })).unwrap();
        let titles: Vec<&str> = d.steps.iter().map(|s| s.title.text()).collect();
        assert_eq!(titles, [
            "Normalise the axis",
            "The rotation about the origin",
            "Move the pivot to the origin, rotate, move it back",
            "The product",
            "The lecture's closed form (z axis)",
            "Check: the pivot stays fixed",
        ]);
        assert!(scalar(step_value(&d, "closed_gap")) <= PIVOT_TOL);
        assert!(d.steps[4].symbolic.latex().contains(&support::tex("x_f - x_f\\cos\\theta + y_f\\sin\\theta")));
        let xform3d::steps::Value::Vector { values, .. } = step_value(&d, "fixed") else { panic!() };
        assert_slice_close(values, &[2.0, 3.0, 0.0], 8.0 * EPS * 3.0, "M·pf = pf");
    }
}

test_everywhere! {
    fn any_axis_through_the_pivot_keeps_the_axis_line_fixed() {
        let d = compute(json!({ "operation": { "op": "pivot", "axis": ["1", "2", "2"], "pivot": ["1", "0", "-1"], "angle": "77" },
                                "points": [["1", "0", "-1"], ["1.5", "1", "0"]] })).unwrap();
        // Both points are on the axis line pf + t·(1, 2, 2) (t = 0 and t = 0.5).
        assert_slice_close(&result_vector(&d, "point.1"), &[1.0, 0.0, -1.0, 1.0], 16.0 * EPS, "pf");
        assert_slice_close(&result_vector(&d, "point.2"), &[1.5, 1.0, 0.0, 1.0], 16.0 * EPS, "on the axis");
        assert!(d.steps.iter().all(|s| !s.title.contains("closed form")), "the z closed form is only for the z axis");
        let m = result_rows(&d, "matrix");
        let want = DMat4::from_translation(DVec3::new(1.0, 0.0, -1.0))
            * DMat4::from_axis_angle(DVec3::new(1.0, 2.0, 2.0) / 3.0, 77f64.to_radians())
            * DMat4::from_translation(DVec3::new(-1.0, 0.0, 1.0));
        assert_rows_close(&m, &rows(&want), 16.0 * EPS, "vs glam");
    }
}

test_everywhere! {
    fn a_zero_axis_is_refused() {
        assert_field_error(json!({ "operation": { "op": "pivot", "axis": ["0", "0", "0"], "pivot": ["1", "1", "0"], "angle": "9" } }), "axis.x", "zero vector");
    }
}
