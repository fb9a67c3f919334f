//! The mean of rotations (the mean panel, scipy's `Rotation.mean`): against scipy on 150 sets
//! (tests/reference/mean.json, make_mean_vectors.py, with each set's eigengap from mpmath), and by
//! independent paths: the mean of two rotations is their SLERP half-way point; no nearby rotation
//! is closer to the set, measured from the matrices themselves; the sign each rotation is typed
//! with changes nothing; Jacobi's eigenvectors satisfy K·v = λv.
mod support;

use glam::{DQuat, DVec3};
use serde::Deserialize;
use serde_json::json;
use support::*;
use xform3d::base::matrix::symmetric_eigen;
use xform3d::rotations::conversions::{axis_angle_to_quat, quat_to_matrix};
use xform3d::rotations::interpolation::{shortest, slerp};
use xform3d::rotations::mean::mean;
use xform3d::rotations::quaternion::canonical;

const VECTORS: &str = include_str!("../../tests/reference/mean.json");

#[derive(Deserialize)]
struct Vectors {
    cases: Vec<Case>,
}
#[derive(Deserialize)]
struct Case {
    quats: Vec<[f64; 4]>,
    weights: Vec<f64>,
    mean: [f64; 4],
    gap: f64,
}

fn units(qs: &[[f64; 4]]) -> Vec<DQuat> {
    qs.iter()
        .map(|q| DQuat::from_array(*q).normalize())
        .collect()
}

/// Σ wᵢ‖Rᵢ − R(q)‖²_F from the matrices (not from K).
fn cost(qs: &[DQuat], w: &[f64], q: DQuat) -> f64 {
    let r = quat_to_matrix(q);
    qs.iter()
        .zip(w)
        .map(|(&p, &wi)| {
            let d = quat_to_matrix(p) - r;
            wi * (d.x_axis.length_squared() + d.y_axis.length_squared() + d.z_axis.length_squared())
        })
        .sum()
}

fn mean_of(quats: &str, weights: &str) -> Result<xform3d::steps::Derivation, xform3d::FieldError> {
    compute_rotation(json!({ "operation": { "op": "mean", "quats": quats, "weights": weights } }))
}

test_everywhere! {
    fn the_mean_matches_scipy_rotation_mean() {
        let v: Vectors = serde_json::from_str(VECTORS).unwrap();
        assert!(v.cases.len() >= 150, "{}", v.cases.len());
        let mut worst = 0.0_f64;
        for c in &v.cases {
            let qs = units(&c.quats);
            let (q, values, _) = mean(&qs, &c.weights);
            let total: f64 = c.weights.iter().sum();
            // An eigenvector moves by at most ‖δK‖/(λ₁ − λ₂) (Davis–Kahan) when K is off by δK;
            // K's n sums of products are off by a few ε·Σwᵢ each, in ours as in numpy's. So
            // 8·n ε·Σwᵢ/gap, and never less than 8 ε.
            let tol = (8.0 * qs.len() as f64 * EPS * total / c.gap).max(8.0 * EPS);
            let want = DQuat::from_array(c.mean);
            // Up to sign (both canonical, but w ≈ 0 leaves the sign to rounding).
            let off = q.abs_diff_max(want);
            assert!(off <= tol, "{:?} w {:?}: ours {q:?}, scipy {want:?} ({off:e} > {tol:e})", c.quats, c.weights);
            worst = worst.max(off / tol);
            // λ₁ − λ₂ ours against mpmath's, to the eigenvalues' accuracy of a few ε·Σwᵢ.
            assert!(((values[0] - values[1]) - c.gap).abs() <= 16.0 * qs.len() as f64 * EPS * total, "gap {} vs {}", values[0] - values[1], c.gap);
        }
        println!("mean: {} sets, worst {:.3} of the tolerance", v.cases.len(), worst);
    }
}

test_everywhere! {
    fn the_mean_of_two_rotations_is_the_slerp_half_way_point() {
        let mut rng = Lcg(11);
        for _ in 0..200 {
            let a = axis_angle_to_quat(rng.unit3(), rng.uniform(0.0, 3.1));
            let b = axis_angle_to_quat(rng.unit3(), rng.uniform(0.0, 3.1));
            // Typed with any sign: the mean is the same.
            let b_typed = if rng.uniform(0.0, 1.0) < 0.5 { -b } else { b };
            let (q, _, _) = mean(&[a, b_typed], &[1.0, 1.0]);
            // The shorter way round, as the mean is (qᵢ and −qᵢ alike).
            let half = canonical(slerp(a, shortest(a, b), 0.5));
            let off = q.abs_diff_max(half);
            // The half-way point rounds to a few ε; the eigenvector to ε/(λ₁ − λ₂) with
            // λ₁ − λ₂ = 2|a·b|, which the angles above keep above 0.04.
            let gap = 2.0 * a.dot(b).abs();
            assert!(off <= 16.0 * EPS / gap, "{a:?} {b:?}: {q:?} vs {half:?} ({off:e})");
        }
    }
}

test_everywhere! {
    fn no_nearby_rotation_is_closer_and_the_signs_do_not_matter() {
        let v: Vectors = serde_json::from_str(VECTORS).unwrap();
        let mut rng = Lcg(5);
        for c in v.cases.iter().step_by(3) {
            let qs = units(&c.quats);
            let (q, values, _) = mean(&qs, &c.weights);
            let here = cost(&qs, &c.weights, q);
            let total: f64 = c.weights.iter().sum();
            // The smallest sum is 8(Σwᵢ − λ₁).
            assert!((here - 8.0 * (total - values[0])).abs() <= 64.0 * qs.len() as f64 * EPS * total, "{here} vs {}", 8.0 * (total - values[0]));
            for _ in 0..20 {
                let nudge = axis_angle_to_quat(rng.unit3(), 1e-3);
                let there = cost(&qs, &c.weights, q * nudge);
                assert!(there >= here - 64.0 * qs.len() as f64 * EPS * total, "{there} < {here}");
            }
            // Every rotation typed as −q: K is the same to the last bit, so is the mean.
            let flipped: Vec<DQuat> = qs.iter().map(|&p| -p).collect();
            assert_eq!(mean(&flipped, &c.weights).0, q);
        }
    }
}

test_everywhere! {
    fn jacobi_finds_eigenvalues_and_orthonormal_eigenvectors() {
        let mut rng = Lcg(3);
        for _ in 0..500 {
            let mut a = [[0.0; 4]; 4];
            for i in 0..4 {
                for j in i..4 {
                    let x = rng.uniform(-1.0, 1.0) * 10f64.powi(rng.uniform(-3.0, 3.0) as i32);
                    a[i][j] = x;
                    a[j][i] = x;
                }
            }
            let norm = a.iter().flatten().map(|x| x * x).sum::<f64>().sqrt();
            let (values, vectors) = symmetric_eigen(&a);
            assert!(values.windows(2).all(|w| w[0] >= w[1]), "{values:?}");
            for (k, v) in vectors.iter().enumerate() {
                for i in 0..4 {
                    let av: f64 = (0..4).map(|j| a[i][j] * v[j]).sum();
                    assert!((av - values[k] * v[i]).abs() <= 32.0 * EPS * norm, "A·v − λv = {:e}", av - values[k] * v[i]);
                }
                for (l, u) in vectors.iter().enumerate() {
                    let dot: f64 = (0..4).map(|i| u[i] * v[i]).sum();
                    let want = if k == l { 1.0 } else { 0.0 };
                    assert!((dot - want).abs() <= 32.0 * EPS, "vᵀu = {dot}");
                }
            }
        }
    }
}

test_everywhere! {
    fn the_panel_shows_the_mean_with_its_steps() {
        // 10°, 20° and 40° about z, the last typed as −q: about 23.3° about z.
        let d = mean_of("0 0 0.0871557 0.9961947\n0 0 0.1736482 0.9848078\n0 0 -0.3420201 -0.9396926", "").unwrap();
        let q = result_quat(&d, "mean");
        let angle = 2.0 * q[2].atan2(q[3]);
        assert!(q[0].abs() < 1e-15 && q[1].abs() < 1e-15 && q[3] > 0.0, "{q:?}");
        assert!((angle.to_degrees() - 23.3).abs() < 0.1, "{}", angle.to_degrees());
        let titles: Vec<String> = d.steps.iter().map(|s| s.title.to_string()).collect();
        assert!(titles.iter().any(|t| t.contains("not simply averaged")), "{titles:?}");
        assert!(d.warnings.is_empty());
        // Weights 3 : 1 between x 0° and x 60°: the panel gives the eigenvector of K itself.
        let d = mean_of("0 0 0 1\n0.5 0 0 0.8660254", "3 1").unwrap();
        let q = result_quat(&d, "mean");
        let (m, _, _) = mean(&[DQuat::IDENTITY, DQuat::from_xyzw(0.5, 0.0, 0.0, 0.8660254).normalize()], &[3.0, 1.0]);
        assert_slice_close(&q, &m.to_array(), 0.0, "weighted");
        // Scalar first when the bar says so.
        let d = compute_rotation(json!({ "operation": { "op": "mean", "quats": "1 0 0 0\n0.7071068 0.7071068 0 0", "weights": "" }, "options": { "quat_order": "wxyz" } })).unwrap();
        let q = result_quat(&d, "mean");
        assert!(((2.0 * q[0].atan2(q[3])).to_degrees() - 45.0).abs() < 1e-5, "{q:?}");
        assert!(q[1].abs() < 1e-15 && q[2].abs() < 1e-15, "about x: {q:?}");
    }
}

test_everywhere! {
    fn evenly_spread_rotations_have_no_single_mean_and_say_so() {
        let d = mean_of("0 0 0 1\n1 0 0 0", "").unwrap();
        assert!(d.warnings.iter().any(|w| w.to_string().contains("no single mean")), "{:?}", d.warnings);
    }
}

test_everywhere! {
    fn bad_sets_are_refused_by_name() {
        let rot = |q: &str, w: &str| json!({ "operation": { "op": "mean", "quats": q, "weights": w } });
        assert_rotation_error(rot("", ""), "quats", "one quaternion per row");
        assert_rotation_error(rot("0 0 1\n0 1 0", ""), "quats", "Row 1 has 3 numbers");
        assert_rotation_error(rot("0 0 0 1\n0 0 0 0", ""), "quats", "Rotation 2 is the zero quaternion");
        assert_rotation_error(rot("0 0 0 1\n0 0 1 0", "1"), "weights", "1 weights for 2 rows");
        assert_rotation_error(rot("0 0 0 1\n0 0 1 0", "1 -1"), "weights", "Weight 2 is negative");
        assert_rotation_error(rot("0 0 0 1\n0 0 1 0", "0 0"), "weights", "add up to 0");
        assert_rotation_error(rot("0 0 0 1\n0 0 1 x", ""), "quats", "");
        // The paste cap, 4096 entries: 1024 rotations, named when passed.
        let many = vec!["0 0 0 1"; 1025].join("\n");
        assert_rotation_error(rot(&many, ""), "quats", "The paste has 4100 entries; at most 4096 are read");
        assert!(mean_of(&vec!["0 0 0 1"; 1024].join("\n"), "").is_ok());
    }
}

/// A small seeded generator (the tests need no rand crate).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn uniform(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
    fn unit3(&mut self) -> DVec3 {
        loop {
            let v = DVec3::new(
                self.uniform(-1.0, 1.0),
                self.uniform(-1.0, 1.0),
                self.uniform(-1.0, 1.0),
            );
            let n = v.length();
            if n > 0.1 && n <= 1.0 {
                return v / n;
            }
        }
    }
}

trait AbsDiff {
    fn abs_diff_max(self, other: DQuat) -> f64;
}
impl AbsDiff for DQuat {
    /// The largest component difference from the nearer of ±other (q and −q are one rotation).
    fn abs_diff_max(self, other: DQuat) -> f64 {
        let d = |a: DQuat, b: DQuat| {
            (a - b)
                .to_array()
                .iter()
                .fold(0.0_f64, |m, x| m.max(x.abs()))
        };
        d(self, other).min(d(self, -other))
    }
}

test_everywhere! {
    fn a_thousand_rotations_are_read_from_one_paste() {
        // Rz(θ) for θ from −10° to 10° in 1000 steps (and each typed with either sign): their
        // mean is the identity, by symmetry, exactly to rounding.
        let quats: Vec<String> = (0..1000)
            .map(|k| {
                let theta = (-10.0 + 20.0 * k as f64 / 999.0_f64).to_radians();
                let s = if k % 2 == 0 { 1.0 } else { -1.0 };
                format!("{:?} {:?} {:?} {:?}", 0.0, 0.0, s * (theta / 2.0).sin(), s * (theta / 2.0).cos())
            })
            .collect();
        let d = mean_of(&quats.join("\n"), "").unwrap_or_else(|e| panic!("{e:?}"));
        let q = canonical(DQuat::from_array(result_quat(&d, "mean")));
        assert_slice_close(&q.to_array(), &[0.0, 0.0, 0.0, 1.0], 1e-13, "mean of 1000");
    }
}
