//! LERP, SLERP and SQUAD: the properties the lecture claims (and the ones it gets wrong), scipy's
//! Slerp, the batch path bit for bit, and bad input.
mod support;

use glam::{DQuat, DVec3};
use serde::Deserialize;
use serde_json::json;
use support::*;
use xform3d::rotations::interpolation::{Method, Path, Samples};
use xform3d::rotations::quaternion::{angle_between, canonical, conjugate, hamilton, power};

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
        assert_eq!(support::step_with(&d.derivation, "lerp_norm").title, "LERP");
        let n = scalar(support::step_value(&d.derivation, "lerp_norm"));
        // |½(q₁ + q₂)| = cos(Ω/2) with Ω = 60°: 0.866.
        assert!((n - 30f64.to_radians().cos()).abs() <= 4.0 * EPS, "{n}");
        assert_slice_close(&result_quat(&d.derivation, "q.lerp"), &result_quat(&d.derivation, "q.slerp"), 4.0 * EPS, "symmetric case: same direction");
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
        assert_eq!(s.sample(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0], "slerp", 10_000_001, true, false).unwrap_err().field, "n");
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
        let titles: Vec<&str> = d.derivation.steps.iter().map(|s| s.title.text()).collect();
        assert_eq!(titles, ["Keyframes → quaternions", "The shortest path", "LERP", "SLERP", "SQUAD", "Back to Euler angles"]);
        // Half way between yaw 0° and 90° (ZYX): yaw 45°.
        let xform3d::steps::Value::Vector { values, .. } = d.derivation.by_key("euler.slerp").unwrap() else { panic!() };
        assert_slice_close(values, &[45.0, 0.0, 0.0], 1e-12, "Euler out");
        assert_eq!(d.curves.len(), 3);
        assert_eq!(d.curves[1].t.len(), 101);
    }
}

/// The rotation angle of a unit quaternion, in degrees, in [0, 180] (2·atan2(|v|, |w|)).
fn angle_deg(q: [f64; 4]) -> f64 {
    let v = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]).sqrt();
    (2.0 * v.atan2(q[3].abs())).to_degrees()
}

fn unit_length_error(q: [f64; 4]) -> f64 {
    ((q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt() - 1.0).abs()
}

fn axis_angle_keys(a: (&str, &str), b: (&str, &str), t: &str, shortest: bool) -> serde_json::Value {
    json!({ "operation": { "keys": [
        { "kind": "axis_angle", "axis": ["0", "0", "1"], "angle": a.1 },
        { "kind": "axis_angle", "axis": ["0", "0", "1"], "angle": b.1 }
    ], "t": t, "shortest": shortest } })
}

test_everywhere! {
    fn the_long_way_from_z_0_to_z_360_turns_about_z() {
        // Issue "Edges" 1: with the shortest path off, z 0° → z 360° at t = ¼ showed
        // (0, 0, √2/2, 1), |q| = 1.22 and 70.53°. The keyframes' own axis decides the circle:
        // a quarter of a 360° turn about z is 90° about z, q = (0, 0, sin 45°, cos 45°).
        let d = compute_interpolation(axis_angle_keys(("z", "0"), ("z", "360"), "0.25", false)).unwrap();
        let q = result_quat(&d.derivation, "q.slerp");
        let h = std::f64::consts::FRAC_1_SQRT_2;
        // Closed form; the circle's e is exact and cos/sin of tΩ = π/4 are within 1 ulp: 2 ε.
        assert_slice_close(&q, &[0.0, 0.0, h, h], 2.0 * EPS, "SLERP at t = 1/4");
        assert!((angle_deg(q) - 90.0).abs() <= 1e-12, "{}", angle_deg(q));
        let step = d.derivation.steps.iter().find(|s| s.title == "SLERP").unwrap();
        assert!(step.explanation.contains("own axis, the z axis"), "{}", step.explanation);
        // SQUAD with two keys is SLERP.
        assert_slice_close(&result_quat(&d.derivation, "q.squad"), &q, 2.0 * EPS, "SQUAD");
        // LERP is refused by name, not NaN, and its curve is left out.
        assert!(d.derivation.warnings.iter().any(|w| w.contains("opposite quaternions")), "{:?}", d.derivation.warnings);
        assert!(d.derivation.by_key("q.lerp").is_none());
        assert!(d.curves.iter().all(|c| c.method != Method::Lerp));
        // Every plotted sample is a unit quaternion, and the SLERP angle grows linearly to 360°:
        // the 3D angle turned from keyframe 1 is 360°·t folded into [0, 180].
        for c in &d.curves {
            for (k, q) in c.quats.iter().enumerate() {
                assert!(unit_length_error(*q) <= 4.0 * EPS, "{:?} sample {k}: {q:?}", c.method);
                let t = c.t[k];
                let expected = 360.0 * t;
                let folded = if expected > 180.0 { 360.0 - expected } else { expected };
                assert!((c.angle[k] - folded).abs() <= 1e-9, "{:?} t = {t}: {} vs {folded}", c.method, c.angle[k]);
            }
        }
        // The reverse direction turns back: z 360° → z 0° at t = ¼ is 270° about z.
        let d = compute_interpolation(axis_angle_keys(("z", "360"), ("z", "0"), "0.25", false)).unwrap();
        let q = result_quat(&d.derivation, "q.slerp");
        assert_slice_close(&q, &[0.0, 0.0, h, -h], 2.0 * EPS, "z 360° → z 0° at t = 1/4");
    }
}

test_everywhere! {
    fn opposite_quaternions_with_no_axis_are_an_ambiguous_path_said_so() {
        // (0,0,0,1) → (0,0,0,−1) gave the zero quaternion and LERP NaN.
        let d = compute_interpolation(json!({ "operation": { "keys": [
            { "kind": "quaternion", "q": ["0", "0", "0", "1"] }, { "kind": "quaternion", "q": ["0", "0", "0", "-1"] }
        ], "t": "0.5", "shortest": false } })).unwrap();
        let q = result_quat(&d.derivation, "q.slerp");
        // Half way round the circle through the identity and (z, 0): exactly the 180° turn about z.
        assert_slice_close(&q, &[0.0, 0.0, 1.0, 0.0], 2.0 * EPS, "SLERP at t = 1/2");
        assert!(d.derivation.warnings.iter().any(|w| w.contains("ambiguous") || w.contains("no single great circle")), "{:?}", d.derivation.warnings);
        assert!(d.derivation.warnings.iter().any(|w| w.contains("about the z axis")));
        // The batch refuses LERP by name; SLERP and SQUAD give unit quaternions.
        let flat = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0];
        let mut s = Samples::default();
        assert_error("LERP of opposite keys", s.sample(&flat, "lerp", 11, false, false), "keys.1", "opposite quaternions");
        for m in ["slerp", "squad"] {
            s.sample(&flat, m, 101, false, true).unwrap();
            for q in s.quats.chunks_exact(4) {
                assert!(unit_length_error([q[0], q[1], q[2], q[3]]) <= 4.0 * EPS, "{m}: {q:?}");
            }
            assert!(s.speed.iter().all(|v| v.is_finite()));
        }
        // With the shortest path on they are the same rotation: no turn at all.
        s.sample(&flat, "lerp", 11, true, false).unwrap();
        for q in s.quats.chunks_exact(4) {
            assert_slice_close(q, &[0.0, 0.0, 0.0, 1.0], EPS, "shortest path");
        }
    }
}

test_everywhere! {
    fn nearly_opposite_keys_follow_their_own_circle_and_are_warned() {
        // q₂ = −q₁ turned by a further 1e-9 rad about x: the two keys fix the circle (about x)
        // only through that small difference; SLERP must stay on it and stay unit.
        let a = qa([0.0, 0.0, 1.0], 40.0);
        let b = -hamilton(a, qa([1.0, 0.0, 0.0], 1e-9f64.to_degrees()));
        let path = Path::new(&[a, b], false).unwrap();
        assert_eq!(path.segments[0].circle, xform3d::rotations::interpolation::Circle::Sensitive);
        for k in 0..=8 {
            let t = k as f64 / 8.0;
            let q = path.at(Method::Slerp, t);
            assert!(unit_length_error(q.to_array()) <= 4.0 * EPS, "t = {t}: {q:?}");
            // The relative rotation a*·q(t) is a turn about x (the circle's own axis), up to the
            // conditioning of the circle, ε/|q₂ − (q₁·q₂)q₁| ≈ 2e-7.
            let r = hamilton(conjugate(a), q);
            assert!(r.y.abs() + r.z.abs() <= 1e-6, "t = {t}: {r:?}");
        }
    }
}

test_everywhere! {
    fn endpoints_are_the_keyframes_exactly() {
        // Issue "Edges" 11 (three.js guarantees it): t = 0 and t = 1 return the keyframes, not
        // the keyframe times (1 − 1.1e-16).
        let ks = keys();
        let path = Path::new(&ks, true).unwrap();
        for m in Method::ALL {
            assert_eq!(path.at(m, 0.0), path.keys[0], "{m:?} at 0");
            assert_eq!(path.at(m, 1.0), *path.keys.last().unwrap(), "{m:?} at 1");
        }
        for (a, b) in [(qa([1.0, 0.0, 0.0], 10.0), qa([0.0, 1.0, 0.0], 170.0)), (qa([1.0, 2.0, 3.0], 33.0), qa([3.0, 2.0, 1.0], -99.0))] {
            assert_eq!(xform3d::rotations::interpolation::slerp(a, b, 0.0), a);
            assert_eq!(xform3d::rotations::interpolation::slerp(a, b, 1.0), b);
        }
    }
}

test_everywhere! {
    fn the_simd_and_scalar_sine_cosine_give_the_same_bits() {
        // In a build with +simd128 (the `simd` layer of tests/run-all) `sin_cos_0_pi` runs as the
        // lanes of one f64x2; it must equal the scalar chains bit for bit, over [0, π], at the
        // quadrant boundaries π/4 and 3π/4, and next to 0 and π. In the scalar build the two are
        // one function and this checks the sweep against f64's own sin and cos instead (2 ε).
        use xform3d::rotations::interpolation::{sin_cos_0_pi, sin_cos_0_pi_scalar};
        let pi = std::f64::consts::PI;
        let mut xs: Vec<f64> = (0..=20_000).map(|k| pi * k as f64 / 20_000.0).collect();
        for b in [0.0, pi / 4.0, 3.0 * pi / 4.0, pi] {
            let mut x = b;
            for _ in 0..8 {
                xs.extend([x, f64::from_bits(x.to_bits() + 1), f64::from_bits(x.to_bits().saturating_sub(1))]);
                x = f64::from_bits(x.to_bits() + 1);
            }
        }
        for x in xs.into_iter().filter(|x| (0.0..=pi).contains(x)) {
            let (s, c) = sin_cos_0_pi(x);
            let (ss, cs) = sin_cos_0_pi_scalar(x);
            assert_eq!((s.to_bits(), c.to_bits()), (ss.to_bits(), cs.to_bits()), "x = {x:e}");
            // Absolute accuracy (what SLERP needs): within 2 ε of the platform's sin and cos.
            assert!((s - x.sin()).abs() <= 2.0 * EPS && (c - x.cos()).abs() <= 2.0 * EPS, "x = {x:e}: ({s}, {c}) vs ({}, {})", x.sin(), x.cos());
        }
    }
}

const KEY_TIMES: &str = include_str!("../../tests/reference/keytimes.json");

#[derive(serde::Deserialize)]
struct KeyTimes {
    cases: Vec<KeyTimesCase>,
}
#[derive(serde::Deserialize)]
struct KeyTimesCase {
    keys: Vec<[f64; 4]>,
    times: Vec<f64>,
    query: Vec<f64>,
    q: Vec<[f64; 4]>,
}

test_everywhere! {
    /// Interpolation at key times against scipy's Slerp(times, rotations) (tests/reference/
    /// keytimes.json, make_keytimes_vectors.py): 60 paths, 1,196 query times, the key times among
    /// them. The local parameter s = (t − tᵢ)/(tᵢ₊₁ − tᵢ) is computed as scipy computes it; the
    /// rest is SLERP (ours by weights, scipy's as q₁·exp(s·log(q₁⁻¹q₂))), a few ε each: 8 ε.
    fn slerp_at_key_times_matches_scipy() {
        let v: KeyTimes = serde_json::from_str(KEY_TIMES).unwrap();
        let mut worst = 0.0_f64;
        let mut count = 0;
        for c in &v.cases {
            let keys: Vec<DQuat> = c.keys.iter().map(|k| DQuat::from_array(*k)).collect();
            let times = xform3d::rotations::interpolation::key_times(&c.times, keys.len()).unwrap();
            let path = Path::new(&keys, true).unwrap().with_times(times);
            for (t, want) in c.query.iter().zip(&c.q) {
                let got = path.at(Method::Slerp, *t);
                let want = DQuat::from_array(*want);
                let d = |a: DQuat, b: DQuat| (a - b).to_array().iter().fold(0.0_f64, |m, x| m.max(x.abs()));
                let off = d(got, want).min(d(got, -want));
                assert!(off <= 8.0 * EPS, "t = {t} in {:?}: {got:?} vs scipy {want:?} ({off:e})", c.times);
                worst = worst.max(off / EPS);
                count += 1;
            }
        }
        println!("key times: {count} samples, worst {worst:.2} ε");
    }
}

test_everywhere! {
    /// The panel with key times: t is a time, the step names the segment and s, the curves run
    /// over the times and SLERP's speed in each segment is Ωᵢ/(tᵢ₊₁ − tᵢ) per unit time; the
    /// batch sampler gives the same samples; bad times are refused by name.
    fn key_times_on_the_panel_and_in_the_batch() {
        let keys = json!([
            { "kind": "axis_angle", "axis": ["0", "0", "1"], "angle": "0" },
            { "kind": "axis_angle", "axis": ["0", "0", "1"], "angle": "90" },
            { "kind": "axis_angle", "axis": ["0", "0", "1"], "angle": "180" }
        ]);
        // 0 → 90° in 1 s, 90° → 180° in 3 s: at t = 2.5 the turn is 90° + 90°·1.5/3 = 135°.
        let r = compute_interpolation(json!({ "operation": { "keys": keys, "t": "2.5", "times": "0, 1, 4" } })).unwrap();
        let q = match r.derivation.by_key("q.slerp") {
            Some(xform3d::steps::Value::Quaternion { xyzw, .. }) => *xyzw,
            other => panic!("{other:?}"),
        };
        assert!(((2.0 * q[2].atan2(q[3])).to_degrees() - 135.0).abs() < 1e-9, "{q:?}");
        assert!(r.derivation.steps.iter().any(|s| s.title == "Key times: which segment, and how far into it"));
        let slerp = r.curves.iter().find(|c| c.method == Method::Slerp).unwrap();
        assert_eq!((slerp.t[0], *slerp.t.last().unwrap()), (0.0, 4.0));
        // 90°/s in the first second, 30°/s after (away from the keyframe the differences straddle).
        assert!((slerp.speed[5] - 90.0).abs() < 1e-6, "{}", slerp.speed[5]);
        assert!((slerp.speed[90] - 30.0).abs() < 1e-6, "{}", slerp.speed[90]);
        // The batch: the same path at linspace(0, 4, n).
        let flat: Vec<f64> = [0.0_f64, 90.0, 180.0].iter().flat_map(|a| DQuat::from_rotation_z(a.to_radians()).to_array()).collect();
        let mut s = Samples::default();
        s.sample_at_times(&flat, &[0.0, 1.0, 4.0], "slerp", 9, true, true).unwrap();
        let at = |k: usize| DQuat::from_slice(&s.quats[4 * k..4 * k + 4]);
        // Sample 5 is t = 2.5: 135°.
        assert!(((2.0 * at(5).z.atan2(at(5).w)).to_degrees() - 135.0).abs() < 1e-9);
        assert!((s.speed[7] - 30f64.to_radians()).abs() < 1e-9, "{}", s.speed[7]);
        // Bad times, by name.
        for (times, cause) in [("0, 1", "2 key times for 3 keyframes"), ("0, 2, 1", "Key time 3 is not after key time 2"), ("0, 1, 1", "Key time 3 is not after key time 2"), ("0, 1, x", "")] {
            let e = compute_interpolation(json!({ "operation": { "keys": keys, "t": "0.5", "times": times } })).unwrap_err();
            assert_eq!(e.field, "times", "{times}");
            assert!(e.message.to_string().contains(cause), "{times}: {}", e.message);
        }
        let e = compute_interpolation(json!({ "operation": { "keys": keys, "t": "5", "times": "0, 1, 4" } })).unwrap_err();
        assert_eq!(e.field, "t");
        assert!(e.message.to_string().contains("outside the key times [0, 4]"), "{}", e.message);
        assert_eq!(s.sample_at_times(&flat, &[0.0, 1.0], "slerp", 9, true, false).unwrap_err().field, "times");
    }
}

test_everywhere! {
    fn slerp_returns_the_keyframes_bit_for_bit_at_its_ends() {
        // three.js's Quaternion test "slerp": exactly the keys at t = 0 and t = 1. A unit key
        // whose |q| rounds to 1 ± ε came back a last digit off after q/|q|.
        let y = 0.4087830051091744_f64;
        let a = DQuat::from_xyzw(0.0, y, 0.0, (1.0 - y * y).sqrt());
        let b = DQuat::from_xyzw(0.5, 0.5, -0.5, 0.5);
        let c = DQuat::from_xyzw(-0.2672612419124244, 0.5345224838248488, 0.8017837257372732, 0.0);
        for q in [a, b, c] {
            assert!((q.length_squared() - 1.0).abs() <= 8.0 * EPS);
        }
        let text = |q: DQuat| q.to_array().map(|x| format!("{x:?}"));
        for (p, q) in [(a, b), (b, c), (c, a)] {
            for (t, want) in [("0", p), ("1", q)] {
                let d = compute_interpolation(json!({ "operation": { "keys": [
                    { "kind": "quaternion", "q": text(p) }, { "kind": "quaternion", "q": text(q) }
                ], "t": t, "shortest": false } })).unwrap();
                assert_eq!(result_quat(&d.derivation, "q.slerp"), want.to_array(), "t = {t}");
            }
            // The batch sampler: its first and last samples are the keys.
            let flat: Vec<f64> = [p, q].iter().flat_map(|k| k.to_array()).collect();
            let mut s = Samples::default();
            for n in [2, 3, 1001] {
                s.sample(&flat, "slerp", n, false, false).unwrap();
                assert_eq!(&s.quats[..4], &p.to_array(), "first of {n}");
                assert_eq!(&s.quats[4 * (n - 1)..], &q.to_array(), "last of {n}");
            }
        }
        // A key that is not unit is still normalised.
        let d = compute_interpolation(json!({ "operation": { "keys": [
            { "kind": "quaternion", "q": ["0", "0", "0", "2"] }, { "kind": "quaternion", "q": ["0", "0", "1", "1"] }
        ], "t": "0" } })).unwrap();
        assert_eq!(result_quat(&d.derivation, "q.slerp"), [0.0, 0.0, 0.0, 1.0]);
    }
}

test_everywhere! {
    fn a_tiny_t_outside_the_keys_is_said_as_it_is() {
        // −1e-20 lies outside [0, 1]; the message shows it, not 0 (which lies inside).
        let e = compute_interpolation(json!({ "operation": { "keys": [
            { "kind": "quaternion", "q": ["0", "0", "0", "1"] }, { "kind": "quaternion", "q": ["0", "0", "1", "1"] }
        ], "t": "-1e-20" } })).unwrap_err();
        assert_eq!(e.field, "t");
        assert!(e.to_string().contains("t = −1e−20 is outside [0, 1]"), "{e}");
    }
}
