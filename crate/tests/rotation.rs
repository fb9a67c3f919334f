//! Rx, Ry, Rz: the lecture's written-out matrices against independent constructions, and the
//! rotate-a-point operation with its steps and its bad inputs.
mod support;

use glam::{DMat4, DQuat, DVec3};
use serde_json::json;
use support::{
    assert_field_error, assert_rows_close, assert_slice_close, compute, result_shown,
    result_vector, EPS,
};
use xform3d::base::matrix::rows;
use xform3d::rotations::rotation::{axis_rows, Axis};

/// Each entry of a rotation matrix is ±sin θ, ±cos θ, 0 or 1, or (quaternion route) a sum of
/// three products of half-angle sines and cosines, each correctly rounded: the routes can differ
/// by a few ulps of 1. 8 ε leaves a factor-of-two margin over the worst seen (about 4 ε).
const ROTATION_TOL: f64 = 8.0 * EPS;

fn request(axis: &str, angle: &str, point: [&str; 3]) -> serde_json::Value {
    json!({ "operation": { "op": "rotate", "axis": axis, "angle": angle }, "points": [point] })
}

fn glam_matrix(axis: Axis, theta: f64) -> DMat4 {
    match axis {
        Axis::X => DMat4::from_rotation_x(theta),
        Axis::Y => DMat4::from_rotation_y(theta),
        Axis::Z => DMat4::from_rotation_z(theta),
    }
}

fn unit(axis: Axis) -> DVec3 {
    match axis {
        Axis::X => DVec3::X,
        Axis::Y => DVec3::Y,
        Axis::Z => DVec3::Z,
    }
}

test_everywhere! {
    fn lecture_matrices_match_glam_and_the_quaternion_route_every_15_degrees() {
        for axis in [Axis::X, Axis::Y, Axis::Z] {
            for k in -24..=24 {
                let theta = (15.0 * k as f64).to_radians();
                let lecture = axis_rows(axis, theta);
                assert_rows_close(&lecture, &rows(&glam_matrix(axis, theta)), ROTATION_TOL, "vs glam");
                let q = DQuat::from_axis_angle(unit(axis), theta);
                assert_rows_close(&lecture, &rows(&DMat4::from_quat(q)), ROTATION_TOL, "vs quaternion");
            }
        }
    }
}

test_everywhere! {
    fn inverse_is_the_transpose_and_the_negative_angle() {
        for axis in [Axis::X, Axis::Y, Axis::Z] {
            let theta = 0.7;
            let m = xform3d::base::matrix::from_rows(&axis_rows(axis, theta));
            assert_rows_close(&rows(&m.transpose()), &axis_rows(axis, -theta), 0.0, "Rᵀ = R(−θ)");
            assert_rows_close(&rows(&(m * m.transpose())), &rows(&DMat4::IDENTITY), 2.0 * EPS, "R·Rᵀ = I");
        }
    }
}

test_everywhere! {
    fn rz_90_takes_x_to_y_and_shows_clean_numbers() {
        let d = compute(request("z", "90", ["1", "0", "0"])).unwrap();
        assert_slice_close(&result_vector(&d, "point.1"), &[0.0, 1.0, 0.0, 1.0], 2.0 * EPS, "Rz(90°)·x");
        assert_eq!(result_shown(&d, "point.1"), [["0", "1", "0", "1"]]);
        let shown = result_shown(&d, "matrix");
        assert_eq!(shown[0], ["0", "−1", "0", "0"]);
        assert_eq!(shown[1], ["1", "0", "0", "0"]);
    }
}

test_everywhere! {
    fn rz_30_matches_the_lecture_equations() {
        let d = compute(request("z", "30", ["2", "1", "5"])).unwrap();
        let (s, c) = 30f64.to_radians().sin_cos();
        // x' = x cos θ − y sin θ, y' = x sin θ + y cos θ, z' = z
        assert_slice_close(&result_vector(&d, "point.1"), &[2.0 * c - s, 2.0 * s + c, 5.0, 1.0], 2.0 * EPS, "p'");
        assert_eq!(result_shown(&d, "point.1"), [["1.232051", "1.866025", "5", "1"]]);
    }
}

test_everywhere! {
    fn rotation_steps_have_the_expected_structure() {
        let d = compute(request("y", "45", ["1", "2", "3"])).unwrap();
        let titles: Vec<&str> = d.steps.iter().map(|s| s.title.text()).collect();
        assert_eq!(
            titles,
            ["The angle", "The rotation matrix Ry(θ)", "Check: R⁻¹(θ) = R(−θ) = Rᵀ(θ)", "Apply the matrix to the points", "Point 1: each row times the column"]
        );
        // Each coordinate as its row-times-column sum, with the numbers.
        let sums = &d.steps[4].numeric.latex();
        assert!(sums.starts_with("x'=(") && sums.contains("y'=(") && sums.contains("z'=("), "{sums}");
        assert!(d.steps[1].symbolic.latex().contains("-\\sin \\theta  & 0 & \\cos \\theta"));
        assert!(d.steps[1].numeric.latex().contains("0.707107"));
        // The inverse check: Rᵀ and R(−θ) agree exactly (the same cos and ±sin).
        assert_eq!(support::scalar(support::step_value(&d, "inverse_gap")), 0.0);
        assert!(!d.conventions.is_empty());
    }
}

test_everywhere! {
    fn bad_numbers_name_the_field_and_the_cause() {
        let cases = [
            (request("z", "", ["1", "0", "0"]), "angle", "empty"),
            (request("z", "   ", ["1", "0", "0"]), "angle", "empty"),
            (request("z", "abc", ["1", "0", "0"]), "angle", "not a number"),
            (request("z", "1e999", ["1", "0", "0"]), "angle", "too large"),
            (request("z", "inf", ["1", "0", "0"]), "angle", "not a number"),
            (request("z", "NaN", ["1", "0", "0"]), "angle", "not a number"),
            (request("z", "30", ["1", "", "0"]), "points.0.y", "empty"),
            (request("z", "30", ["1", "2", "-1e400"]), "points.0.z", "too large"),
            (request("z", "30", ["1..2", "2", "3"]), "points.0.x", "not a number"),
        ];
        for (req, field, cause) in cases {
            assert_field_error(req, field, cause);
        }
    }
}

test_everywhere! {
    fn typographic_minus_and_exponents_are_accepted() {
        let d = compute(request("z", "−90", ["1e0", "+0", "0"])).unwrap();
        assert_slice_close(&result_vector(&d, "point.1"), &[0.0, -1.0, 0.0, 1.0], 2.0 * EPS, "Rz(−90°)·x");
    }
}

test_everywhere! {
    fn long_bad_input_is_quoted_briefly() {
        let long = "x".repeat(10_000);
        let err = compute(request("z", &long, ["1", "0", "0"])).unwrap_err();
        assert!(err.message.chars().count() < 200, "{}", err.message);
    }
}

test_everywhere! {
    fn angles_in_radians_when_asked() {
        let d = compute(json!({
            "operation": { "op": "rotate", "axis": "z", "angle": "1.5707963267948966" },
            "options": { "angle_unit": "rad" },
            "points": [["1", "0", "0"]]
        }))
        .unwrap();
        assert_slice_close(&result_vector(&d, "point.1"), &[0.0, 1.0, 0.0, 1.0], 2.0 * EPS, "Rz(π/2 rad)·x");
        assert!(d.conventions.iter().any(|c| c.contains("radians")));
    }
}
