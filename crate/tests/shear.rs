//! Shear in all six planes, by the lecture's angle (cot θ) or by a factor.
mod support;

use serde_json::json;
use support::*;
use xform3d::transformations::shear::ShearPlane;

fn shear(plane: &str, by: &str, value: &str) -> serde_json::Value {
    json!({ "operation": { "op": "shear", "plane": plane, "by": by, "value": value }, "points": [["1", "2", "3"]] })
}

test_everywhere! {
    fn the_lecture_hxy_is_x_plus_y_cot_theta() {
        let d = compute(shear("xy", "angle", "45")).unwrap();
        let h = result_rows(&d, "matrix");
        assert_rows_close(&h, &[[1.0, 1.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]], 2.0 * EPS, "H_xy(45°)");
        // x' = x + y cot θ = 1 + 2·1
        assert_slice_close(&result_vector(&d, "point.1"), &[3.0, 2.0, 3.0, 1.0], 4.0 * EPS, "H_xy(45°)·p");
        assert!(d.steps[0].symbolic.latex().contains(&support::tex("\\tan\\theta = \\frac{y}{x' - x}")));
    }
}

test_everywhere! {
    fn every_plane_puts_the_factor_in_its_row_and_column() {
        for (name, plane) in ["xy", "xz", "yx", "yz", "zx", "zy"].iter().zip(ShearPlane::ALL) {
            let d = compute(shear(name, "factor", "0.25")).unwrap();
            let h = result_rows(&d, "matrix");
            let (i, j) = plane.indices();
            for r in 0..4 {
                for c in 0..4 {
                    let want = if r == c { 1.0 } else if (r, c) == (i, j) { 0.25 } else { 0.0 };
                    assert_eq!(h[r][c], want, "{name} entry ({r}, {c})");
                }
            }
        }
    }
}

test_everywhere! {
    fn ninety_degrees_is_exactly_the_identity() {
        for v in ["90", "-90", "270"] {
            let d = compute(shear("zy", "angle", v)).unwrap();
            assert_eq!(result_rows(&d, "matrix"), xform3d::base::matrix::rows(&glam::DMat4::IDENTITY), "{v}°");
        }
    }
}

test_everywhere! {
    fn the_angle_and_the_factor_agree() {
        for deg in [10.0_f64, 30.0, 60.0, 120.0, 170.0] {
            let by_angle = compute(shear("yz", "angle", &deg.to_string())).unwrap();
            let k = 1.0 / deg.to_radians().tan();
            let by_factor = compute(shear("yz", "factor", &k.to_string())).unwrap();
            // cot computed as cos/sin vs 1/tan: 2 roundings each, relative to |k| ≤ 5.7.
            assert_rows_close(&result_rows(&by_angle, "matrix"), &result_rows(&by_factor, "matrix"), 4.0 * EPS * k.abs().max(1.0), "angle vs factor");
        }
    }
}

test_everywhere! {
    fn zero_and_180_degrees_are_undefined() {
        for v in ["0", "180", "-180", "360"] {
            assert_field_error(shear("xy", "angle", v), "value", "cot θ is undefined");
        }
        assert_field_error(
            json!({ "operation": { "op": "shear", "plane": "xy", "value": "0" }, "options": { "angle_unit": "rad" } }),
            "value",
            "cot θ is undefined",
        );
        assert_field_error(shear("xy", "factor", "inf"), "value", "not a number");
    }
}

test_everywhere! {
    fn the_inverse_shears_back() {
        let d = compute(shear("xz", "angle", "30")).unwrap();
        let h = xform3d::base::matrix::from_rows(&result_rows(&d, "matrix"));
        let xform3d::steps::Value::Matrix { rows, .. } = step_value(&d, "inverse") else { panic!() };
        let mut r = [[0.0; 4]; 4];
        for i in 0..4 {
            r[i].copy_from_slice(&rows[i]);
        }
        let product = xform3d::base::matrix::rows(&(h * xform3d::base::matrix::from_rows(&r)));
        assert_rows_close(&product, &xform3d::base::matrix::rows(&glam::DMat4::IDENTITY), 0.0, "H·H⁻¹");
    }
}
