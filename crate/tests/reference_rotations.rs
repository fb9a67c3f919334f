//! Rotation representations against scipy's Rotation (vectors and generator in tests/reference/).
mod support;

use glam::DQuat;
use serde::Deserialize;
use support::*;
use xform3d::rotations::conversions::{rotation_vector, rows_to_quat};
use xform3d::rotations::euler::Sequence;
use xform3d::rotations::quaternion::{angle_between, canonical};

const VECTORS: &str = include_str!("../../tests/reference/rotations.json");

#[derive(Deserialize)]
struct Vectors {
    quat_to_euler: Vec<QuatEuler>,
    euler_to_quat: Vec<EulerQuat>,
    matrix_to_quat: Vec<MatrixQuat>,
    quat_to_rotvec: Vec<QuatRotvec>,
}
#[derive(Deserialize)]
struct QuatEuler {
    sequence: String,
    q: [f64; 4],
    angles: [f64; 3],
    gimbal: bool,
}
#[derive(Deserialize)]
struct EulerQuat {
    sequence: String,
    angles_deg: [String; 3],
    q: [f64; 4],
}
#[derive(Deserialize)]
struct MatrixQuat {
    rows: [[f64; 3]; 3],
    q: [f64; 4],
}
#[derive(Deserialize)]
struct QuatRotvec {
    q: [f64; 4],
    rotvec: [f64; 3],
}

fn vectors() -> Vectors {
    serde_json::from_str(VECTORS).expect("tests/reference/rotations.json parses")
}

fn angle_gap(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(std::f64::consts::TAU);
    d.min(std::f64::consts::TAU - d)
}

test_everywhere! {
    fn quat_to_euler_matches_scipy_in_all_24_conventions() {
        let v = vectors();
        let (mut sum, mut count, mut worst) = (0.0, 0usize, 0.0_f64);
        for case in &v.quat_to_euler {
            let seq = Sequence::parse("s", &case.sequence).unwrap();
            let q = DQuat::from_array(case.q);
            let ex = seq.from_quat(q);
            assert_eq!(ex.gimbal.is_some(), case.gimbal, "{} {:?}", case.sequence, case.q);
            // Whatever the angles, they must give back the rotation (a few ε).
            let err = angle_between(q, seq.to_quat(ex.angles));
            assert!(err <= 8.0 * EPS, "{} {:?}: round trip {err:e}", case.sequence, case.q);
            if !case.gimbal || ex.snapped {
                for k in 0..3 {
                    let g = angle_gap(ex.angles[k], case.angles[k]);
                    sum += g;
                    count += 1;
                    worst = worst.max(g);
                }
            }
        }
        let mean = sum / count as f64;
        // Goal of the issue: mean < 1e-15 rad. Each angle is an atan2 of sums of two rounded
        // components on both sides: a few ε at worst.
        assert!(mean < 1e-15, "mean angle difference from scipy {mean:e} rad");
        assert!(worst <= 16.0 * EPS, "worst angle difference from scipy {worst:e} rad");
    }
}

test_everywhere! {
    fn euler_to_quat_matches_scipy() {
        for case in &vectors().euler_to_quat {
            let seq = Sequence::parse("s", &case.sequence).unwrap();
            let a = case.angles_deg.clone().map(|t| t.parse::<f64>().unwrap().to_radians());
            let q = canonical(seq.to_quat(a));
            // Three products of half-angle sines and cosines: a few ε per component.
            assert_slice_close(&q.to_array(), &case.q, 4.0 * EPS, &case.sequence);
        }
    }
}

test_everywhere! {
    fn matrix_to_quat_matches_scipy_including_near_180_degrees() {
        for case in &vectors().matrix_to_quat {
            let q = canonical(rows_to_quat(&case.rows));
            // The matrix entries are rounded once by scipy; the quaternion follows within 4 ε.
            assert_slice_close(&q.to_array(), &case.q, 4.0 * EPS, "from_matrix");
        }
    }
}

test_everywhere! {
    fn rotation_vector_matches_scipy() {
        for case in &vectors().quat_to_rotvec {
            let r = rotation_vector(DQuat::from_array(case.q));
            assert_slice_close(&r.to_array(), &case.rotvec, 8.0 * EPS, "as_rotvec");
        }
    }
}
