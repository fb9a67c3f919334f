//! The best rotation between two sets of vectors (the align panel, scipy's `align_vectors`):
//! against scipy's SVD with Kabsch's guard on 190 sets (tests/reference/align.json,
//! make_align_vectors.py, each set's eigengap from mpmath) for the rotation, the RSSD and the
//! sensitivity matrix; and by independent paths: no nearby rotation fits better (the loss from
//! the pairs themselves), the singular values from K's eigenvalues satisfy Σsᵢ² = ‖B‖²_F and
//! s₁s₂s₃ = det B, noise-free pairs are turned exactly onto each other, and one pair is the
//! vector-onto-vector rotation.
mod support;

use glam::{DMat3, DQuat, DVec3};
use serde::Deserialize;
use serde_json::json;
use support::*;
use xform3d::rotations::align::align;
use xform3d::rotations::conversions::{axis_angle_to_quat, quat_to_matrix, vector_onto_vector};
use xform3d::rotations::quaternion::canonical;

const VECTORS: &str = include_str!("../../tests/reference/align.json");

#[derive(Deserialize)]
struct Vectors {
    cases: Vec<Case>,
}
#[derive(Deserialize)]
struct Case {
    a: Vec<[f64; 3]>,
    b: Vec<[f64; 3]>,
    weights: Vec<f64>,
    q: [f64; 4],
    rssd: f64,
    sensitivity: [[f64; 3]; 3],
    det_b: f64,
    gap: f64,
}

fn vecs(v: &[[f64; 3]]) -> Vec<DVec3> {
    v.iter().map(|x| DVec3::from_array(*x)).collect()
}

/// ½Σwᵢ‖aᵢ − R bᵢ‖², from the pairs.
fn loss(a: &[DVec3], b: &[DVec3], w: &[f64], q: DQuat) -> f64 {
    let r = quat_to_matrix(q);
    a.iter()
        .zip(b)
        .zip(w)
        .map(|((ai, bi), wi)| 0.5 * wi * (*ai - r.transform_vector3(*bi)).length_squared())
        .sum()
}

fn max_diff(a: DQuat, b: DQuat) -> f64 {
    let d = |x: DQuat, y: DQuat| {
        (x - y)
            .to_array()
            .iter()
            .fold(0.0_f64, |m, c| m.max(c.abs()))
    };
    d(a, b).min(d(a, -b))
}

/// Σwᵢ|aᵢ||bᵢ|: the size of B's and K's entries, which their rounding is relative to.
fn scale(a: &[DVec3], b: &[DVec3], w: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .zip(w)
        .map(|((ai, bi), wi)| wi * ai.length() * bi.length())
        .sum()
}

test_everywhere! {
    fn the_rotation_the_rssd_and_the_sensitivity_match_scipy() {
        let v: Vectors = serde_json::from_str(VECTORS).unwrap();
        assert!(v.cases.len() >= 150);
        let (mut worst_q, mut worst_ssd, mut worst_sens) = (0.0_f64, 0.0_f64, 0.0_f64);
        for c in &v.cases {
            let (a, b) = (vecs(&c.a), vecs(&c.b));
            let n = a.len() as f64;
            let al = align(&a, &b, &c.weights);
            let size = scale(&a, &b, &c.weights);
            // The eigenvector moves by at most ‖δK‖/(λ₁ − λ₂) (Davis–Kahan), and K's entries —
            // sums of n products — are off by a few ε·Σwᵢ|aᵢ||bᵢ|, in ours as in scipy's B;
            // the SVD's rotation is as sensitive. So 8·n ε·size/gap, never less than 8 ε.
            let tol_q = (8.0 * n * EPS * size / c.gap).max(8.0 * EPS);
            let off = max_diff(al.q, DQuat::from_array(c.q));
            assert!(off <= tol_q, "q {:?} vs scipy {:?} ({off:e} > {tol_q:e})", al.q, c.q);
            worst_q = worst_q.max(off / tol_q);
            // The sum of squared distances: both subtract 2λ₁ (2Σsᵢ) from Σwᵢ(|aᵢ|² + |bᵢ|²),
            // so both are off by a few ε of that sum: 16·n ε of it.
            let sum_sq: f64 = a.iter().zip(&b).zip(&c.weights).map(|((ai, bi), wi)| wi * (ai.length_squared() + bi.length_squared())).sum();
            let tol_ssd = 16.0 * n * EPS * sum_sq;
            let d_ssd = (al.ssd - c.rssd * c.rssd).abs();
            assert!(d_ssd <= tol_ssd, "ssd {} vs scipy {} ({d_ssd:e} > {tol_ssd:e})", al.ssd, c.rssd * c.rssd);
            worst_ssd = worst_ssd.max(d_ssd / tol_ssd);
            // The sensitivity is mean(w)/ζ·(κI + BBᵀ) with ζ the product of three eigengaps:
            // relative to its largest entry it is off by the eigenvalues' rounding over the
            // smallest gap, 64·n ε·λ₁/gap.
            let s = al.sensitivity.expect("defined for two or more pairs");
            let big = c.sensitivity.iter().flatten().fold(0.0_f64, |m, x| m.max(x.abs()));
            let tol_s = 64.0 * n * EPS * (al.values[0] / c.gap).max(1.0) * big;
            for i in 0..3 {
                for j in 0..3 {
                    let d = (s[i][j] - c.sensitivity[i][j]).abs();
                    assert!(d <= tol_s, "sensitivity[{i}][{j}] {} vs scipy {} ({d:e} > {tol_s:e})", s[i][j], c.sensitivity[i][j]);
                    worst_sens = worst_sens.max(d / tol_s);
                }
            }
            // Kabsch's guard: where the best orthogonal fit is a reflection, s₃ < 0 (where
            // det B is clearly negative: two pairs make B of rank 2, det B = 0 up to rounding).
            if c.det_b < -1e-9 * size.powi(3) {
                assert!(al.s[2] < 0.0, "s = {:?} with det B = {}", al.s, c.det_b);
            }
        }
        println!("align: {} sets, worst q {:.3}, ssd {:.3}, sensitivity {:.3} of the tolerance", v.cases.len(), worst_q, worst_ssd, worst_sens);
    }
}

test_everywhere! {
    fn no_nearby_rotation_fits_better_and_the_singular_values_hold() {
        let v: Vectors = serde_json::from_str(VECTORS).unwrap();
        let mut seed = 7u64;
        let mut next = move || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        for c in &v.cases {
            let (a, b) = (vecs(&c.a), vecs(&c.b));
            let al = align(&a, &b, &c.weights);
            let size = scale(&a, &b, &c.weights);
            let here = loss(&a, &b, &c.weights, al.q);
            for _ in 0..12 {
                let axis = DVec3::new(next(), next(), next()).normalize_or(DVec3::X);
                let there = loss(&a, &b, &c.weights, al.q * axis_angle_to_quat(axis, 1e-4));
                assert!(there >= here - 64.0 * EPS * size, "{there} < {here}");
            }
            // Σsᵢ² = ‖B‖²_F and s₁s₂s₃ = det B (the sign of s₃ included).
            let frob: f64 = al.b.iter().flatten().map(|x| x * x).sum();
            let s2: f64 = al.s.iter().map(|x| x * x).sum();
            assert!((s2 - frob).abs() <= 64.0 * EPS * size * size, "{s2} vs {frob}");
            let det = DMat3::from_cols_array_2d(&al.b).determinant();
            assert!((al.s[0] * al.s[1] * al.s[2] - det).abs() <= 64.0 * EPS * size.powi(3), "{:?} vs det {det}", al.s);
            // R is a rotation, never a reflection.
            let r = DMat3::from_quat(al.q);
            assert!((r.determinant() - 1.0).abs() <= 8.0 * EPS);
        }
    }
}

test_everywhere! {
    fn noise_free_pairs_are_turned_exactly_and_one_pair_is_vector_onto_vector() {
        let r = axis_angle_to_quat(DVec3::new(1.0, 2.0, 2.0) / 3.0, 1.2);
        let b = [DVec3::X, DVec3::new(0.3, -2.0, 0.5), DVec3::new(-1.0, 1.0, 4.0)];
        let a: Vec<DVec3> = b.iter().map(|v| quat_to_matrix(r).transform_vector3(*v)).collect();
        let al = align(&a, &b, &[1.0, 1.0, 1.0]);
        assert!(max_diff(al.q, r) <= 16.0 * EPS, "{:?} vs {r:?}", al.q);
        assert!(al.ssd <= 64.0 * EPS * 30.0, "{}", al.ssd);
        // One pair on the panel: the shortest rotation of b̂ onto â.
        let d = compute_rotation(json!({ "operation": { "op": "align", "a": "0 0 2", "b": "1 0 0", "weights": "" } })).unwrap();
        let (q, _, _) = vector_onto_vector(DVec3::X, DVec3::Z);
        assert_slice_close(&result_quat(&d, "align"), &canonical(q).to_array(), 0.0, "one pair");
        assert!(d.steps.iter().any(|s| s.title == "One pair: the shortest rotation"));
        // Its RSSD, as scipy returns for one pair: R b lies along a, so ||a| − |b|| weighted.
        assert_eq!(result_scalar(&d, "rssd"), 1.0);
        let d = compute_rotation(json!({ "operation": { "op": "align", "a": "0 0 2", "b": "1 0 0", "weights": "4" } })).unwrap();
        assert_eq!(result_scalar(&d, "rssd"), 2.0);
        // scipy's test_align_vectors_single_vector: unit vectors, RSSD 0.
        let d = compute_rotation(json!({ "operation": { "op": "align", "a": "1 0 0", "b": "0 1 0", "weights": "" } })).unwrap();
        assert_eq!(result_scalar(&d, "rssd"), 0.0);
        // Tiny vectors have directions too (as convert's two vectors): 1e-170 is no zero vector.
        let d = compute_rotation(json!({ "operation": { "op": "align", "a": "0 0 1e-170", "b": "1e-170 0 0", "weights": "" } })).unwrap();
        assert_slice_close(&result_quat(&d, "align"), &canonical(q).to_array(), 0.0, "one tiny pair");
        assert!(compute_rotation(json!({ "operation": { "op": "align", "a": "0 0 0", "b": "1 0 0", "weights": "" } })).is_err());
    }
}

test_everywhere! {
    fn the_panel_shows_the_fit_and_warns_where_it_is_not_fixed() {
        // Rz(90°) from the axes and (1, 1, 1), exactly.
        let d = compute_rotation(json!({ "operation": { "op": "align", "a": "0 1 0\n-1 0 0\n0 0 1\n-1 1 1", "b": "1 0 0\n0 1 0\n0 0 1\n1 1 1", "weights": "" } })).unwrap();
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert_slice_close(&result_quat(&d, "align"), &[0.0, 0.0, h, h], 4.0 * EPS, "Rz(90°)");
        assert!(result_scalar(&d, "rssd") <= 1e-7);
        assert!(d.warnings.is_empty(), "{:?}", d.warnings);
        // The mirror image: the best rotation, said to be found where the reflection would be.
        let d = compute_rotation(json!({ "operation": { "op": "align", "a": "1 0 0\n0 1 0\n0 0 -1\n1 1 -1", "b": "1 0 0\n0 1 0\n0 0 1\n1 1 1", "weights": "" } })).unwrap();
        assert!(d.steps.iter().any(|s| s.explanation.to_string().contains("det B < 0")));
        // All along x: the turn about x is free.
        let d = compute_rotation(json!({ "operation": { "op": "align", "a": "0 1 0\n0 -2 0", "b": "1 0 0\n-2 0 0", "weights": "" } })).unwrap();
        assert!(d.warnings.iter().any(|w| w.to_string().contains("not fixed")), "{:?}", d.warnings);
    }
}

test_everywhere! {
    fn bad_sets_are_refused_by_name() {
        let al = |a: &str, b: &str, w: &str| json!({ "operation": { "op": "align", "a": a, "b": b, "weights": w } });
        assert_rotation_error(al("", "1 0 0", ""), "a", "one per row");
        assert_rotation_error(al("1 0 0\n0 1 0", "1 0 0", ""), "b", "2 vectors a but 1 vectors b");
        assert_rotation_error(al("1 0\n0 1", "1 0 0\n0 1 0", ""), "a", "Row 1 has 2 numbers");
        assert_rotation_error(al("1 0 0\n0 1 0", "1 0 0\n0 1 0", "1"), "weights", "1 weights for 2 rows");
        assert_rotation_error(al("0 0 0\n0 0 0", "1 0 0\n0 1 0", ""), "a", "B = Σ wᵢ aᵢ bᵢᵀ is zero");
        assert_rotation_error(al("0 0 0", "1 0 0", ""), "a", "zero");
    }
}

/// A small deterministic generator for the noise test (xorshift64*; normals by Box–Muller).
struct Noise(u64);

impl Noise {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        ((self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }

    fn normal(&mut self) -> f64 {
        let (u, v) = (self.uniform(), self.uniform());
        (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
    }

    fn vector(&mut self, scale: f64) -> DVec3 {
        DVec3::new(self.normal(), self.normal(), self.normal()) * scale
    }
}

fn rows_text(v: &[DVec3]) -> String {
    v.iter()
        .map(|x| format!("{:?} {:?} {:?}", x.x, x.y, x.z))
        .collect::<Vec<_>>()
        .join("\n")
}

test_everywhere! {
    fn scipy_noise_test_on_the_panel_with_a_hundred_and_a_thousand_pairs() {
        // scipy's test_align_vectors_noise: vectors turned by a random rotation, each then off by
        // its own random rotation of σ = 1°; the estimate is within 1.5σ of the rotation, and
        // the RSSD is the root of the squared distances left.
        for n in [100, 1000] {
            let mut g = Noise(0x9E37_79B9_7F4A_7C15 ^ n as u64);
            let rot = xform3d::rotations::quaternion::unit(DQuat::from_xyzw(g.normal(), g.normal(), g.normal(), g.normal()));
            let sigma = 1f64.to_radians();
            let b: Vec<DVec3> = (0..n).map(|_| g.vector(1.0)).collect();
            let a: Vec<DVec3> = b
                .iter()
                .map(|v| {
                    // The rotation vector r as a quaternion: exp(r/2).
                    let r = g.vector(sigma) * 0.5;
                    let noise = xform3d::rotations::quaternion::exp(DQuat::from_xyzw(r.x, r.y, r.z, 0.0));
                    quat_to_matrix(noise).transform_vector3(quat_to_matrix(rot).transform_vector3(*v))
                })
                .collect();
            let d = compute_rotation(json!({ "operation": { "op": "align", "a": rows_text(&a), "b": rows_text(&b), "weights": "" } }))
                .unwrap_or_else(|e| panic!("{n} pairs: {e:?}"));
            let est = DQuat::from_array(result_quat(&d, "align"));
            let error = xform3d::rotations::quaternion::angle_between(rot, est);
            assert!(error <= 1.5 * sigma, "{n} pairs: off by {error:e} rad");
            let r = quat_to_matrix(est);
            let direct: f64 = a.iter().zip(&b).map(|(ai, bi)| (*ai - r.transform_vector3(*bi)).length_squared()).sum();
            let rssd = result_scalar(&d, "rssd");
            assert!((rssd - direct.sqrt()).abs() <= 1e-9 * direct.sqrt(), "{n} pairs: RSSD {rssd} vs {}", direct.sqrt());
        }
    }
}

const PRIMARY: &str = include_str!("../../tests/reference/primary.json");

#[derive(Deserialize)]
struct Primaries {
    cases: Vec<PrimaryCase>,
}
#[derive(Deserialize)]
struct PrimaryCase {
    a: Vec<[f64; 3]>,
    b: Vec<[f64; 3]>,
    primary: usize,
    weights: Vec<Option<f64>>,
    q: [f64; 4],
    rssd: f64,
}

test_everywhere! {
    fn an_infinite_weight_matches_its_pair_exactly_as_scipy() {
        // 54 sets from scipy (tests/reference/make_primary_vectors.py): one weight `inf`, the
        // rest 1 or random. The primary pair is turned exactly (to a few ε); q and the RSSD
        // agree with scipy's to rounding of the angles (≤ 1e-12: atan2 of sums of products).
        let v: Primaries = serde_json::from_str(PRIMARY).unwrap();
        assert!(v.cases.len() >= 50);
        for (k, c) in v.cases.iter().enumerate() {
            let rows = |x: &[[f64; 3]]| x.iter().map(|r| format!("{:?} {:?} {:?}", r[0], r[1], r[2])).collect::<Vec<_>>().join("\n");
            let weights: Vec<String> = c.weights.iter().map(|w| w.map_or("inf".into(), |x| format!("{x:?}"))).collect();
            let d = compute_rotation(json!({ "operation": { "op": "align", "a": rows(&c.a), "b": rows(&c.b), "weights": weights.join(" ") } }))
                .unwrap_or_else(|e| panic!("case {k}: {e:?}"));
            let q = DQuat::from_array(result_quat(&d, "align"));
            assert!(max_diff(q, DQuat::from_array(c.q)) <= 1e-12, "case {k}: {q:?} vs {:?}", c.q);
            let rssd = result_scalar(&d, "rssd");
            assert!((rssd - c.rssd).abs() <= 1e-12 * c.rssd.max(1.0), "case {k}: RSSD {rssd} vs {}", c.rssd);
            // The primary pair: R b̂ₚ = âₚ.
            let (a, b) = (DVec3::from_array(c.a[c.primary]), DVec3::from_array(c.b[c.primary]));
            let turned = quat_to_matrix(q).transform_vector3(b.normalize());
            assert!((turned - a.normalize()).abs().max_element() <= 8.0 * EPS, "case {k}: primary off");
        }
        // One infinite weight only; and an infinite weight in the mean is no weight.
        assert_rotation_error(json!({ "operation": { "op": "align", "a": "1 0 0\n0 1 0", "b": "1 0 0\n0 1 0", "weights": "inf ∞" } }), "weights", "Weight 2 is infinite too");
        assert_rotation_error(json!({ "operation": { "op": "mean", "quats": "0 0 0 1\n0 0 1 0", "weights": "inf 1" } }), "weights", "");
        // A primary pair alone: matched exactly, nothing left (scipy's RSSD 0).
        let d = compute_rotation(json!({ "operation": { "op": "align", "a": "0 0 2", "b": "1 0 0", "weights": "inf" } })).unwrap();
        assert_eq!(result_scalar(&d, "rssd"), 0.0);
    }
}
