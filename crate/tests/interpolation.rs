//! LERP, SLERP and SQUAD: the properties the lecture claims (and the ones it gets wrong), scipy's
//! Slerp, the batch path bit for bit, and bad input.
mod support;

use glam::{DQuat, DVec3};
use serde::Deserialize;
use serde_json::json;
use support::*;
use xform3d::interpolation::{Method, Path, Samples};
use xform3d::quaternion::{angle_between, canonical, conjugate, hamilton, power};

fn qa(axis: [f64; 3], deg: f64) -> DQuat {
    DQuat::from_axis_angle(DVec3::from_array(axis).normalize(), deg.to_radians())
}

fn keys() -> Vec<DQuat> {
    vec![
        qa([0.0, 0.0, 1.0], 0.0),
        qa([0.0, 0.0, 1.0], 90.0),
        qa([1.0, 1.0, 0.0], 120.0),
        qa([0.0, 1.0, 0.0], -60.0),
    ]
}

test_everywhere! {
    fn slerp_has_exact_endpoints_and_constant_angular_speed() {
        let (a, b) = (qa([1.0, 2.0, 3.0], 10.0), qa([-1.0, 0.5, 2.0], 140.0));
        let path = Path::new(&[a, b], true).unwrap();
        assert_eq!(path.at(Method::Slerp, 0.0), a);
        assert_slice_close(&path.at(Method::Slerp, 1.0).to_array(), &path.keys[1].to_array(), EPS, "t = 1");
        let total = angle_between(a, b);
        for k in 0..=20 {
            let t = k as f64 / 20.0;
            // Constant speed: the angle turned is t times the whole turn.
            let turned = angle_between(a, path.at(Method::Slerp, t));
            assert!((turned - t * total).abs() <= 16.0 * EPS, "t = {t}: {turned} vs {}", t * total);
        }
    }
}

test_everywhere! {
    fn slerp_equals_the_axis_angle_route() {
        // q₁·(q₁*q₂)^t: turn by t times the relative rotation about its axis.
        let (a, b) = (qa([0.3, -1.0, 0.2], 35.0), qa([1.0, 0.0, 0.4], -75.0));
        let path = Path::new(&[a, b], true).unwrap();
        for t in [0.0, 0.2, 0.5, 0.8, 1.0] {
            let route = hamilton(a, power(hamilton(conjugate(a), path.keys[1]), t).unwrap());
            assert_slice_close(&path.at(Method::Slerp, t).to_array(), &route.to_array(), 8.0 * EPS, "slerp vs exp/log");
        }
    }
}

test_everywhere! {
    fn nearly_equal_keyframes_lose_no_accuracy() {
        let a = qa([1.0, 2.0, 2.0], 50.0);
        for gap in [1e-6_f64, 1e-9, 1e-12, 1e-15] {
            let b = hamilton(a, qa([0.0, 0.0, 1.0], gap.to_degrees()));
            let path = Path::new(&[a, b], true).unwrap();
            let mid = path.at(Method::Slerp, 0.5);
            // Half way is a turn of gap/2 from a, to a relative accuracy far better than acos allows.
            let turned = angle_between(a, mid);
            assert!((turned - gap / 2.0).abs() <= gap * 1e-6 + 4.0 * EPS, "gap {gap:e}: {turned:e}");
        }
    }
}

test_everywhere! {
    fn lerp_leaves_the_unit_sphere_and_is_normalised() {
        let d = compute_interpolation(json!({ "operation": { "keys": [
            { "kind": "axis_angle", "axis": ["0", "0", "1"], "angle": "0" },
            { "kind": "axis_angle", "axis": ["0", "0", "1"], "angle": "120" }
        ], "t": "0.5" } })).unwrap();
        let step = d.derivation.steps.iter().find(|s| s.title == "LERP").unwrap();
        let n = scalar(&step.values[1].value);
        // |½(q₁ + q₂)| = cos(Ω/2) with Ω = 60°: 0.866.
        assert!((n - 30f64.to_radians().cos()).abs() <= 4.0 * EPS, "{n}");
        assert_slice_close(&result_quat(&d.derivation, "q_{\\text{lerp}}"), &result_quat(&d.derivation, "q_{\\text{slerp}}"), 4.0 * EPS, "symmetric case: same direction");
    }
}

test_everywhere! {
    fn squad_passes_through_every_keyframe_and_is_c1() {
        let path = Path::new(&keys(), true).unwrap();
        let n = path.keys.len() - 1;
        for i in 0..=n {
            let t = i as f64 / n as f64;
            assert!(angle_between(path.at(Method::Squad, t), path.keys[i]) <= 8.0 * EPS, "keyframe {i}");
        }
        // The first derivative is continuous across the inner keyframes: one-sided difference
        // quotients (h = 1e-5) agree to O(h) (1e-3 relative), while SLERP's jump.
        let h = 1e-5;
        let deriv = |m: Method, t0: f64, t1: f64| {
            let (a, b) = (path.at(m, t0), path.at(m, t1));
            let r = hamilton(conjugate(a), canonical_towards(a, b));
            r.xyz() * (2.0 / (t1 - t0)) // body-frame angular velocity
        };
        for i in 1..n {
            let t = i as f64 / n as f64;
            let left = deriv(Method::Squad, t - h, t);
            let right = deriv(Method::Squad, t, t + h);
            assert!((left - right).length() <= 1e-3 * left.length().max(1.0), "SQUAD kink at keyframe {i}: {left} vs {right}");
            let sl = (deriv(Method::Slerp, t - h, t) - deriv(Method::Slerp, t, t + h)).length();
            assert!(sl > 1e-2, "SLERP has a kink at keyframe {i} ({sl})");
        }
    }
}

fn canonical_towards(a: DQuat, b: DQuat) -> DQuat {
    if a.dot(b) < 0.0 {
        -b
    } else {
        b
    }
}

test_everywhere! {
    fn the_shortest_path_switch() {
        let a = qa([0.0, 0.0, 1.0], 0.0);
        let b = -qa([0.0, 0.0, 1.0], 90.0); // the same rotation, far side of the 4D sphere
        let short = Path::new(&[a, b], true).unwrap();
        let long = Path::new(&[a, b], false).unwrap();
        // Short: half way is 45°; long: the other way round, 135° the other direction.
        assert!((angle_between(a, short.at(Method::Slerp, 0.5)) - 45f64.to_radians()).abs() <= 8.0 * EPS);
        assert!((angle_between(a, long.at(Method::Slerp, 0.5)) - 135f64.to_radians()).abs() <= 8.0 * EPS);
    }
}

#[derive(Deserialize)]
struct SlerpCase {
    keys: [[f64; 4]; 2],
    t: Vec<f64>,
    q: Vec<[f64; 4]>,
}

test_everywhere! {
    fn slerp_matches_scipy() {
        #[derive(Deserialize)]
        struct V {
            slerp: Vec<SlerpCase>,
        }
        let v: V = serde_json::from_str(include_str!("../../tests/reference/rotations.json")).unwrap();
        assert!(v.slerp.len() >= 45);
        for case in &v.slerp {
            let path = Path::new(&[DQuat::from_array(case.keys[0]), DQuat::from_array(case.keys[1])], true).unwrap();
            for (t, want) in case.t.iter().zip(&case.q) {
                let ours = canonical(path.at(Method::Slerp, *t));
                // scipy goes through rotation vectors (exp/log), we through the 4D weights.
                assert_slice_close(&ours.to_array(), &canonical(DQuat::from_array(*want)).to_array(), 8.0 * EPS, "vs scipy Slerp");
            }
        }
    }
}

test_everywhere! {
    fn the_batch_equals_single_samples_bit_for_bit() {
        let flat: Vec<f64> = keys().iter().flat_map(|q| q.to_array()).collect();
        let path = Path::new(&keys(), true).unwrap();
        let mut s = Samples::default();
        for (name, m) in [("lerp", Method::Lerp), ("slerp", Method::Slerp), ("squad", Method::Squad)] {
            s.sample(&flat, name, 257, true, true).unwrap();
            for k in 0..257 {
                let single = path.at(m, k as f64 / 256.0).to_array();
                assert_eq!(&s.quats[4 * k..4 * k + 4], &single, "{name} sample {k}");
            }
            assert_eq!(s.speed.len(), 257);
        }
        // SLERP's speed within a segment is constant: 90° per third of t.
        s.sample(&flat[..8], "slerp", 101, true, true).unwrap();
        for v in &s.speed {
            assert!((v - 90f64.to_radians()).abs() <= 1e-9, "{v}");
        }
    }
}

test_everywhere! {
    fn bad_input_is_refused_not_panicked() {
        let mut s = Samples::default();
        assert_eq!(s.sample(&[0.0, 0.0, 0.0, 1.0], "slerp", 10, true, false).unwrap_err().field, "keys");
        assert_eq!(s.sample(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0], "slerp", 10, true, false).unwrap_err().field, "keys");
        assert_eq!(s.sample(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0], "slerp", 10, true, false).unwrap_err().field, "keys.1");
        assert_eq!(s.sample(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0], "slerp", 0, true, false).unwrap_err().field, "n");
        assert_eq!(s.sample(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0], "slerp", 10_000_000, true, false).unwrap_err().field, "n");
        assert_eq!(s.sample(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, f64::NAN], "slerp", 10, true, false).unwrap_err().field, "keys.1");
        assert_eq!(s.sample(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0], "cubic", 10, true, false).unwrap_err().field, "method");
        let one = json!({ "operation": { "keys": [{ "kind": "quaternion", "q": ["0", "0", "0", "1"] }], "t": "0.5" } });
        assert_eq!(compute_interpolation(one).unwrap_err().field, "keys");
        let two = |t: &str| json!({ "operation": { "keys": [
            { "kind": "quaternion", "q": ["0", "0", "0", "1"] }, { "kind": "euler", "angles": ["90", "0", "0"] }
        ], "t": t } });
        let e = compute_interpolation(two("1.5")).unwrap_err();
        assert_eq!(e.field, "t");
        assert!(e.message.contains("outside [0, 1]"));
        assert!(compute_interpolation(two("1")).is_ok());
        let zero = json!({ "operation": { "keys": [
            { "kind": "quaternion", "q": ["0", "0", "0", "0"] }, { "kind": "quaternion", "q": ["0", "0", "0", "1"] }
        ], "t": "0.5" } });
        assert_eq!(compute_interpolation(zero).unwrap_err().field, "keys.0.q.w");
    }
}

test_everywhere! {
    fn the_lecture_pipeline_euler_in_euler_out() {
        let d = compute_interpolation(json!({ "operation": { "keys": [
            { "kind": "euler", "angles": ["0", "0", "0"] }, { "kind": "euler", "angles": ["90", "0", "0"] }
        ], "t": "0.5" } })).unwrap();
        let titles: Vec<&str> = d.derivation.steps.iter().map(|s| s.title.as_str()).collect();
        assert_eq!(titles, ["Keyframes → quaternions", "The shortest path", "LERP", "SLERP", "SQUAD", "Back to Euler angles"]);
        // Half way between yaw 0° and 90° (ZYX): yaw 45°.
        let xform3d::steps::Value::Vector { values, .. } = d.derivation.result("\\theta_{\\text{slerp}}").unwrap() else { panic!() };
        assert_slice_close(values, &[45.0, 0.0, 0.0], 1e-12, "Euler out");
        assert_eq!(d.curves.len(), 3);
        assert_eq!(d.curves[1].t.len(), 101);
    }
}
