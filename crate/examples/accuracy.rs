//! Measures the accuracy figures quoted in the README and the issue notes:
//!   cargo run --release -p xform3d --example accuracy [N]
//! 1. quaternion → matrix → quaternion on N random rotations (default 10⁶): the worst
//!    per-component error in ε, after canonicalising (q ≡ −q);
//! 2. the gimbal sweep: Euler → quaternion → Euler at pitch π/2 − d for d from 1e-3 to 1e-15,
//!    all 24 conventions: the worst rotation error of the round trip, against max(1e-12, 2d);
//! 3. quaternion → Euler angles against scipy's as_euler (tests/reference/rotations.json), all
//!    24 conventions: mean and worst angle difference.
use glam::DQuat;
use xform3d::rotations::conversions::{quat_to_rows_general, rows_to_quat};
use xform3d::rotations::euler::Sequence;
use xform3d::rotations::quaternion::{angle_between, canonical};

/// A small deterministic generator (xorshift64*), so every run measures the same rotations.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
    /// A uniformly random unit quaternion (Shoemake's method).
    fn quat(&mut self) -> DQuat {
        use std::f64::consts::TAU;
        let (u1, u2, u3) = (self.next(), self.next(), self.next());
        let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
        DQuat::from_xyzw(
            a * (TAU * u2).sin(),
            a * (TAU * u2).cos(),
            b * (TAU * u3).sin(),
            b * (TAU * u3).cos(),
        )
    }
}

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1_000_000);
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let mut worst = 0.0_f64;
    let mut sum = 0.0_f64;
    for _ in 0..n {
        let q = rng.quat();
        let q = DQuat::from_vec4(glam::DVec4::from(q) / glam::DVec4::from(q).length());
        let back = canonical(rows_to_quat(&quat_to_rows_general(q)));
        let e = (glam::DVec4::from(back) - glam::DVec4::from(canonical(q)))
            .abs()
            .max_element();
        worst = worst.max(e);
        sum += e;
    }
    println!("quaternion → matrix → quaternion, {n} random rotations:");
    println!(
        "  worst component error {:.3e} = {:.2} ε, mean {:.2} ε",
        worst,
        worst / f64::EPSILON,
        sum / n as f64 / f64::EPSILON
    );

    println!("gimbal sweep (Euler → quaternion → Euler at middle angle π/2 − d, or d for proper sequences):");
    let mut d = 1e-3_f64;
    while d >= 1e-15 {
        let mut worst_rot = 0.0_f64;
        for seq in Sequence::all() {
            let proper = seq.axes[0] == seq.axes[2];
            for (k, side) in [(1.0, 1.0), (2.0, -1.0)] {
                let middle = if proper {
                    d * k
                } else {
                    side * (std::f64::consts::FRAC_PI_2 - d)
                };
                let angles = [0.7 * side, middle, -1.3];
                let q = seq.to_quat(angles);
                let ex = seq.from_quat(q);
                worst_rot = worst_rot.max(angle_between(q, seq.to_quat(ex.angles)));
            }
        }
        let bound = (2.0 * d).max(1e-12);
        println!(
            "  d = {d:.0e}: worst rotation error {worst_rot:.3e} rad (bound {bound:.0e}) {}",
            if worst_rot <= bound { "ok" } else { "EXCEEDED" }
        );
        d /= 10.0;
    }

    let v: serde_json::Value =
        serde_json::from_str(include_str!("../../tests/reference/rotations.json"))
            .unwrap_or_default();
    let (mut sum, mut count, mut worst) = (0.0, 0usize, 0.0_f64);
    for case in v["quat_to_euler"].as_array().into_iter().flatten() {
        let (Some(seq), Some(q), Some(angles)) = (
            case["sequence"].as_str(),
            case["q"].as_array(),
            case["angles"].as_array(),
        ) else {
            continue;
        };
        let Ok(seq) = Sequence::parse("s", seq) else {
            continue;
        };
        let q: Vec<f64> = q.iter().filter_map(|x| x.as_f64()).collect();
        let ex = seq.from_quat(DQuat::from_xyzw(q[0], q[1], q[2], q[3]));
        if ex.gimbal.is_some() && !ex.snapped {
            continue;
        }
        for (k, a) in angles.iter().filter_map(|x| x.as_f64()).enumerate() {
            let d = (ex.angles[k] - a).rem_euclid(std::f64::consts::TAU);
            let g = d.min(std::f64::consts::TAU - d);
            sum += g;
            count += 1;
            worst = worst.max(g);
        }
    }
    println!(
        "quaternion → Euler angles vs scipy {}, {count} angles in 24 conventions:",
        v["oracles"]["scipy"]
    );
    println!(
        "  mean difference {:.3e} rad, worst {:.3e} rad ({:.2} ε)",
        sum / count.max(1) as f64,
        worst,
        worst / f64::EPSILON
    );
}
