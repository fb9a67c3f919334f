//! Quaternion algebra: products in both conventions, inverse, exp/log/power, rotation of vectors.
mod support;

use glam::{DQuat, DVec3};
use serde_json::json;
use support::*;
use xform3d::rotations::quaternion::{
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
        // The factors in reading order: the first field (id p) is the lecture's q = a, the
        // second (id q) is q′ = b; the page gives qq′ = b·a.
        let d = compute_rotation(algebra("lecture_product", ["-0.4", "0.2", "0.9", "-0.1"], Some(["0.1", "-0.7", "0.3", "0.5"]))).unwrap();
        assert_eq!(d.steps[1].title, "It is Hamilton's q′·q");
        assert_slice_close(&result_quat(&d, "lecture_product"), &hamilton(b, a).to_array(), 2.0 * EPS, "page");
        // Hamilton's p·q with the same two fields: first field p = a, second q = b gives a·b —
        // the product switch changes the computation, not only its label.
        let h = compute_rotation(algebra("product", ["-0.4", "0.2", "0.9", "-0.1"], Some(["0.1", "-0.7", "0.3", "0.5"]))).unwrap();
        assert_slice_close(&result_quat(&h, "product"), &hamilton(a, b).to_array(), 2.0 * EPS, "p·q");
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
        let xform3d::steps::Value::Vector { values, .. } = d.by_key("rotated").unwrap() else { panic!() };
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
        assert!((result_scalar(&d, "angle") - 0.6f64.to_degrees()).abs() <= 40.0 * 4.0 * EPS, "in degrees");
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
        assert_slice_close(&result_quat(&n, "unit"), &[0.0, 0.0, -0.6, -0.8], EPS, "q/|q|");
        assert!(n.steps[0].explanation.contains("multiplicative identity"));
        assert_rotation_error(algebra("normalise", ["0", "0", "0", "0"], None), "q.w", "length is 0");
        assert_rotation_error(json!({ "operation": { "op": "algebra", "kind": "power", "q": ["0", "0", "0", "1"], "t": "x" } }), "t", "not a number");
        assert_rotation_error(algebra("exp", ["0", "0", "0", "800"], None), "q.w", "too large");
        assert_rotation_error(algebra("magnitude", ["0", "nan", "0", "1"], None), "q.y", "not a number");
    }
}

test_everywhere! {
    fn log_power_and_exp_survive_a_vector_part_that_under_or_overflows() {
        // Issue "Edges" 3. Closed forms: for q = (s, s, s, −1) with s = 1e-200, |v| = √3·s
        // underflows when squared, but log q = v̂·atan2(|v|, w) = (π/√3)(1, 1, 1), w = ln|q| = 0.
        let pi_root3 = std::f64::consts::PI / 3f64.sqrt();
        let l = log(q(1e-200, 1e-200, 1e-200, -1.0)).unwrap();
        // atan2 and the scaled direction: 2 ε relative each.
        assert_slice_close(&l.to_array(), &[pi_root3, pi_root3, pi_root3, 0.0], 4.0 * EPS, "log of a tiny v");
        // q^½ = exp(½ log q) = v̂·sin(π/2) + cos(π/2) = (1/√3)(1, 1, 1) + 0.
        let r = 1.0 / 3f64.sqrt();
        let h = power(q(1e-200, 1e-200, 1e-200, -1.0), 0.5).unwrap();
        assert_slice_close(&h.to_array(), &[r, r, r, 0.0], 4.0 * EPS, "q^½ of a tiny v");
        // q = (1e160, 1e160, 1e160, 1): |v|² overflows. log q = (π/2 − 1/|v|)·v̂ + ln|q| with
        // ln|q| = 160 ln 10 + ln √3; the 1/|v| = 5.8e-161 correction is far below ε.
        let big = log(q(1e160, 1e160, 1e160, 1.0)).unwrap();
        let each = std::f64::consts::FRAC_PI_2 * r;
        let ln = 160.0 * std::f64::consts::LN_10 + 0.5 * 3f64.ln();
        assert_slice_close(&big.xyz().to_array(), &[each, each, each], 4.0 * EPS, "log of a huge v");
        assert!((big.w - ln).abs() <= 4.0 * EPS * ln, "{} vs {ln}", big.w);
        // exp of that q: w = 1, so |exp q| = e (v̂ sin|v| + cos|v| has length 1) and no overflow.
        let e = exp(q(1e160, 1e160, 1e160, 1.0));
        assert!(e.is_finite(), "{e:?}");
        assert!((e.length() - std::f64::consts::E).abs() <= 8.0 * EPS, "{}", e.length());
        // On the page: exp reports no overflow, log shows the closed form.
        let d = compute_rotation(algebra("exp", ["1e160", "1e160", "1e160", "1"], None)).unwrap();
        assert!(result_quat(&d, "exp").iter().all(|c| c.is_finite()));
        let d = compute_rotation(algebra("log", ["1e-200", "1e-200", "1e-200", "-1"], None)).unwrap();
        assert_slice_close(&result_quat(&d, "log"), &[pi_root3, pi_root3, pi_root3, 0.0], 4.0 * EPS, "page log");
        // A vector part beyond f64 is refused by name, on the vector, not on w.
        assert_rotation_error(algebra("exp", ["1.5e308", "1.5e308", "1.5e308", "1"], None), "q.x", "too long");
    }
}

test_everywhere! {
    fn the_power_of_a_quaternion_with_negative_w_shows_the_rotation_power_too() {
        // Issue "Edges" 11: q = (0, 0, sin 150°, cos 150°) is a turn by 300° about z (w < 0). The
        // algebraic q^½ turns by 150°; scipy's rotation power scales the rotation's own angle
        // (−60°, i.e. 60° about −z) to −30°. Closed forms: q^½ = (0, 0, sin 75°, cos 75°),
        // (−q)^½ = (0, 0, −sin 15°, cos 15°).
        let d = compute_rotation(json!({ "operation": { "op": "algebra", "kind": "power", "q": ["0", "0", "sin(150°)", "cos(150°)"], "t": "0.5" } })).unwrap();
        let (s75, c75) = 75f64.to_radians().sin_cos();
        let (s15, c15) = 15f64.to_radians().sin_cos();
        assert_slice_close(&result_quat(&d, "power"), &[0.0, 0.0, s75, c75], 4.0 * EPS, "q^½");
        assert_slice_close(&result_quat(&d, "power_of_minus_q"), &[0.0, 0.0, -s15, c15], 4.0 * EPS, "(−q)^½");
        assert_eq!(d.results[0].label, "q^t", "the algebraic power stays the headline");
        let step = support::step_with(&d, "power_of_minus_q");
        assert!(step.title.starts_with("The rotation power"), "{}", step.title);
        assert!(step.explanation.contains("scipy"));
        // w ≥ 0: the two agree, and only q^t is shown.
        let d = compute_rotation(json!({ "operation": { "op": "algebra", "kind": "power", "q": ["0", "0", "sin(30°)", "cos(30°)"], "t": "0.5" } })).unwrap();
        assert!(d.by_key("power_of_minus_q").is_none());
    }
}
