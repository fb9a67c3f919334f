//! Seeded random rotations (the convert panel's `from: random`): SplitMix64's numbers and
//! Shoemake's quaternion against mpmath at 50 digits (tests/reference/random.json,
//! make_random_vectors.py, with SplitMix64 written out in Python), and uniformity by the
//! distributions a uniform rotation has: its angle θ with P(angle ≤ θ) = (θ − sin θ)/π, the axis's
//! z uniform in [−1, 1], each quaternion component² with mean 1/4 (Kolmogorov–Smirnov over 100,000
//! seeds, at α = 0.001).
mod support;

use serde::Deserialize;
use serde_json::json;
use support::*;
use xform3d::base::random::{random_rotation, SplitMix64};

const VECTORS: &str = include_str!("../../tests/reference/random.json");

#[derive(Deserialize)]
struct Vectors {
    cases: Vec<Case>,
}
#[derive(Deserialize)]
struct Case {
    seed: u64,
    u: [f64; 3],
    q: [f64; 4],
}

/// The Kolmogorov–Smirnov distance of the samples from the distribution `cdf`.
fn ks(mut xs: Vec<f64>, cdf: impl Fn(f64) -> f64) -> f64 {
    xs.sort_by(f64::total_cmp);
    let n = xs.len() as f64;
    xs.iter().enumerate().fold(0.0_f64, |d, (i, &x)| {
        let f = cdf(x);
        d.max((f - i as f64 / n).abs())
            .max(((i + 1) as f64 / n - f).abs())
    })
}

test_everywhere! {
    fn splitmix64_and_shoemake_match_mpmath() {
        let v: Vectors = serde_json::from_str(VECTORS).unwrap();
        assert!(v.cases.len() >= 500);
        let mut worst = 0.0_f64;
        for c in &v.cases {
            let (u, q) = random_rotation(c.seed);
            // The numbers are exact (53-bit fractions), in Rust as in Python.
            assert_eq!(u, c.u, "seed {}", c.seed);
            // sin 2πu and cos 2πu: the argument 2πu is off by ≤ 4 ε (u < 1, 2π < 8, and τ's own
            // rounding), the square roots by ½ ε, the products by ½ ε: 8 ε.
            let off = q.to_array().iter().zip(&c.q).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
            assert!(off <= 8.0 * EPS, "seed {}: {q:?} vs {:?} ({off:e})", c.seed, c.q);
            worst = worst.max(off / EPS);
            assert!((q.length() - 1.0).abs() <= 4.0 * EPS);
        }
        println!("random: {} seeds, worst {worst:.2} ε", v.cases.len());
        // SplitMix64's published first output for seed 0.
        assert_eq!(SplitMix64(0).next_u64(), 0xE220_A839_7B1D_CDAF);
    }
}

test_everywhere! {
    fn random_rotations_are_uniform_over_all_rotations() {
        const N: usize = 100_000;
        let qs: Vec<_> = (0..N as u64).map(|s| random_rotation(s.wrapping_mul(0x2545_F491_4F6C_DD1D)).1).collect();
        // Kolmogorov–Smirnov at α = 0.001: the distance stays below 1.95/√N.
        let crit = 1.95 / (N as f64).sqrt();
        let angle = ks(qs.iter().map(|q| 2.0 * q.xyz().length().atan2(q.w.abs())).collect(), |t| (t - t.sin()) / std::f64::consts::PI);
        assert!(angle < crit, "angle: D = {angle} ≥ {crit}");
        let axis_z = ks(qs.iter().map(|q| q.xyz().normalize().z).collect(), |z| (z + 1.0) / 2.0);
        assert!(axis_z < crit, "axis z: D = {axis_z} ≥ {crit}");
        // Uniform on the 4D sphere: every component's square has mean 1/4, to 4 standard errors.
        for k in 0..4 {
            let m = qs.iter().map(|q| q.to_array()[k].powi(2)).sum::<f64>() / N as f64;
            // The square of a component of a uniform point on S³ has variance 1/8 − 1/16 = 1/16
            // (its second moment is 1/8): standard error 1/(4√N).
            assert!((m - 0.25).abs() < 4.0 / (4.0 * (N as f64).sqrt()), "component {k}: mean square {m}");
        }
        println!("random: KS angle {angle:.5}, axis z {axis_z:.5} (critical {crit:.5})");
    }
}

test_everywhere! {
    fn the_panel_shows_the_numbers_and_refuses_a_bad_seed_by_name() {
        let d = compute_rotation(json!({ "operation": { "op": "convert", "from": "random", "seed": "2026" } })).unwrap();
        let titles: Vec<String> = d.steps.iter().map(|s| s.title.to_string()).collect();
        assert_eq!(titles[..2], ["Three uniform numbers from the seed", "Shoemake's uniform quaternion"]);
        let (_, q) = random_rotation(2026);
        assert_slice_close(&result_quat(&d, "quaternion"), &xform3d::rotations::quaternion::canonical(q).to_array(), 0.0, "seed 2026");
        for bad in ["-1", "1.5", "1e17"] {
            assert_rotation_error(json!({ "operation": { "op": "convert", "from": "random", "seed": bad } }), "seed", "whole number from 0 to 2⁵³");
        }
        assert_rotation_error(json!({ "operation": { "op": "convert", "from": "random", "seed": "" } }), "seed", "empty");
    }
}
