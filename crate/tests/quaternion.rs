//! Quaternion algebra: products in both conventions, inverse, exp/log/power, rotation of vectors.
mod support;

use glam::{DQuat, DVec3};
use serde_json::json;
use support::*;
use xform3d::quaternion::{
    angle_between, canonical, exp, hamilton, inverse, lecture_product, log, power, rotate,
};

fn q(x: f64, y: f64, z: f64, w: f64) -> DQuat {
    DQuat::from_xyzw(x, y, z, w)
}

fn algebra(kind: &str, qv: [&str; 4], p: Option<[&str; 4]>) -> serde_json::Value {
    json!({ "operation": { "op": "algebra", "kind": kind, "q": qv, "p": p } })
}

test_everywhere! {
    fn hamilton_units_follow_ij_k() {
        let (i, j, k, one) = (q(1.0, 0.0, 0.0, 0.0), q(0.0, 1.0, 0.0, 0.0), q(0.0, 0.0, 1.0, 0.0), DQuat::IDENTITY);
        assert_eq!(hamilton(i, j), k);
        assert_eq!(hamilton(j, k), i);
        assert_eq!(hamilton(k, i), j);
        assert_eq!(hamilton(j, i), -k);
        assert_eq!(hamilton(hamilton(i, j), k), -one); // ijk = −1
        assert_eq!(hamilton(i, i), -one);
    }
}

test_everywhere! {
    fn hamilton_equals_glam_and_the_lecture_product_is_reversed() {
        let a = q(0.1, -0.7, 0.3, 0.5);
        let b = q(-0.4, 0.2, 0.9, -0.1);
        assert_slice_close(&hamilton(a, b).to_array(), &a.mul_quat(b).to_array(), 2.0 * EPS, "vs glam");
        // The slide: qq′ = ⟨sv′ + s′v + v′×v, ss′ − v·v′⟩ = Hamilton's q′·q.
        assert_slice_close(&lecture_product(a, b).to_array(), &hamilton(b, a).to_array(), 2.0 * EPS, "lecture = q'q");
        let d = compute_rotation(algebra("lecture_product", ["0.1", "-0.7", "0.3", "0.5"], Some(["-0.4", "0.2", "0.9", "-0.1"]))).unwrap();
        assert_eq!(d.steps[1].title, "It is Hamilton's q′·q");
        assert_slice_close(&result_quat(&d, "qq'"), &hamilton(b, a).to_array(), 2.0 * EPS, "page");
    }
}

test_everywhere! {
    fn inverse_divides_by_the_squared_norm_and_the_step_says_so() {
        let a = q(1.0, 2.0, 0.0, 2.0); // |a| = 3
        let inv = inverse(a).unwrap();
        assert_slice_close(&inv.to_array(), &[-1.0 / 9.0, -2.0 / 9.0, 0.0, 2.0 / 9.0], EPS, "q*/|q|²");
        assert_slice_close(&hamilton(a, inv).to_array(), &[0.0, 0.0, 0.0, 1.0], 2.0 * EPS, "q·q⁻¹ = 1");
        let d = compute_rotation(algebra("inverse", ["1", "2", "0", "2"], None)).unwrap();
        assert!(d.steps[0].explanation.contains("The slide writes q*/|q|"));
        assert_eq!(d.steps[1].title, "What the slide's formula would give");
        // A unit quaternion needs no correction step.
        let unit = compute_rotation(algebra("inverse", ["0", "0.6", "0", "0.8"], None)).unwrap();
        assert_eq!(unit.steps.len(), 1);
        assert_rotation_error(algebra("inverse", ["0", "0", "0", "0"], None), "q.w", "no inverse");
    }
}

test_everywhere! {
    fn exp_and_log_are_inverse_with_the_e_to_the_w_factor() {
        for a in [q(0.3, -0.2, 0.5, 0.0), q(0.3, -0.2, 0.5, 1.5), q(0.0, 0.0, 1e-9, -0.3)] {
            let back = log(exp(a)).unwrap();
            assert_slice_close(&back.to_array(), &a.to_array(), 8.0 * EPS * 2.0, "log(exp q)");
        }
        // exp(vθ) = v sin θ + cos θ for unit v.
        let v = DVec3::new(0.0, 0.6, 0.8);
        let e = exp(q(v.x * 0.9, v.y * 0.9, v.z * 0.9, 0.0));
        assert_slice_close(&e.to_array(), &[0.0, 0.6 * 0.9f64.sin(), 0.8 * 0.9f64.sin(), 0.9f64.cos()], 2.0 * EPS, "lecture exp");
        // e^w scales: exp(q + w) = e^w exp(q) (glm #988 dropped this factor).
        assert_slice_close(&exp(q(0.0, 0.0, 0.0, 2.0)).to_array(), &[0.0, 0.0, 0.0, 2f64.exp()], 2.0 * 7.4 * EPS, "e^w");
        assert_rotation_error(algebra("log", ["0", "0", "0", "0"], None), "q.w", "undefined");
    }
}

test_everywhere! {
    fn power_scales_the_rotation_angle() {
        let a = DQuat::from_axis_angle(DVec3::new(1.0, 2.0, 2.0) / 3.0, 1.2);
        let half = power(a, 0.5).unwrap();
        assert!((angle_between(DQuat::IDENTITY, half) - 0.6).abs() <= 8.0 * EPS);
        assert_slice_close(&hamilton(half, half).to_array(), &a.to_array(), 8.0 * EPS, "q^½·q^½ = q");
    }
}

test_everywhere! {
    fn rotating_a_vector_agrees_with_the_matrix() {
        let d = compute_rotation(json!({ "operation": { "op": "algebra", "kind": "rotate", "q": ["0", "0", "1", "1"], "v": ["1", "0", "0"] } })).unwrap();
        // (0, 0, 1, 1) normalised is 90° about z.
        assert!(d.steps[0].explanation.contains("divided by its length"));
        let xform3d::steps::Value::Vector { values, .. } = d.result("v'").unwrap() else { panic!() };
        assert_slice_close(values, &[0.0, 1.0, 0.0], 4.0 * EPS, "v'");
        let a = DQuat::from_axis_angle(DVec3::new(-0.48, 0.6, 0.64), 2.5);
        let v = DVec3::new(3.0, -1.0, 2.0);
        assert_slice_close(&rotate(a, v).to_array(), &(a * v).to_array(), 16.0 * EPS, "vs glam");
    }
}

test_everywhere! {
    fn the_angle_between_orientations_is_twice_the_4d_angle() {
        let a = DQuat::from_rotation_z(0.3);
        let b = DQuat::from_rotation_z(1.0);
        assert!((angle_between(a, b) - 0.7).abs() <= 4.0 * EPS);
        // q and −q are the same orientation.
        assert!(angle_between(a, -a) <= EPS);
        // Stable near zero where 2·acos loses half the digits: 1e-9 rad apart.
        let c = DQuat::from_rotation_z(0.3 + 1e-9);
        assert!((angle_between(a, c) - 1e-9).abs() <= 1e-9 * 1e-6, "{}", angle_between(a, c));
        let d = compute_rotation(algebra("angle", ["0", "0", "0.2955202066613396", "0.955336489125606"], Some(["0", "0", "0", "1"]))).unwrap();
        assert!((result_scalar(&d, "\\theta") - 0.6f64.to_degrees()).abs() <= 40.0 * 4.0 * EPS, "in degrees");
    }
}

test_everywhere! {
    fn every_algebra_kind_answers_and_names_the_missing_operand() {
        for kind in ["product", "lecture_product", "dot", "angle", "add"] {
            assert_rotation_error(algebra(kind, ["0", "0", "0", "1"], None), "p.x", "second quaternion");
            assert!(compute_rotation(algebra(kind, ["0.1", "0.2", "0.3", "0.9"], Some(["0.5", "0.5", "0.5", "0.5"]))).is_ok(), "{kind}");
        }
        for kind in ["negate", "magnitude", "conjugate", "inverse", "exp", "log", "normalise"] {
            assert!(compute_rotation(algebra(kind, ["0.1", "0.2", "0.3", "0.9"], None)).is_ok(), "{kind}");
        }
        assert_eq!(canonical(q(0.0, 0.0, 0.0, -1.0)), DQuat::IDENTITY);
        let n = compute_rotation(algebra("normalise", ["0", "0", "-3", "-4"], None)).unwrap();
        assert_slice_close(&result_quat(&n, "\\hat q"), &[0.0, 0.0, -0.6, -0.8], EPS, "q/|q|");
        assert!(n.steps[0].explanation.contains("multiplicative identity"));
        assert_rotation_error(algebra("normalise", ["0", "0", "0", "0"], None), "q.w", "length is 0");
        assert_rotation_error(json!({ "operation": { "op": "algebra", "kind": "power", "q": ["0", "0", "0", "1"], "t": "x" } }), "t", "not a number");
        assert_rotation_error(algebra("exp", ["0", "0", "0", "800"], None), "q.w", "too large");
        assert_rotation_error(algebra("magnitude", ["0", "nan", "0", "1"], None), "q.y", "not a number");
    }
}
