//! The rotation that turns one vector onto another (the convert panel's `from: vectors`, three.js
//! `setFromUnitVectors`), against scipy's `Rotation.align_vectors` with one pair (vectors and
//! generator in tests/reference/onto.json, make_onto_vectors.py), and by an independent path:
//! the rotation matrix of the result applied to û must give v̂.
mod support;

use glam::{DQuat, DVec3};
use serde::Deserialize;
use serde_json::json;
use support::*;
use xform3d::rotations::conversions::{quat_to_matrix, vector_onto_vector};
use xform3d::rotations::quaternion::canonical;

const VECTORS: &str = include_str!("../../tests/reference/onto.json");

#[derive(Deserialize)]
struct Vectors {
    cases: Vec<Case>,
}
#[derive(Deserialize)]
struct Case {
    u: [f64; 3],
    v: [f64; 3],
    q: [f64; 4],
}

fn onto(u: [&str; 3], v: [&str; 3]) -> Result<xform3d::steps::Derivation, xform3d::FieldError> {
    compute_rotation(json!({ "operation": { "op": "convert", "from": "vectors", "u": u, "v": v } }))
}

test_everywhere! {
    fn vector_onto_vector_matches_scipy_align_vectors() {
        let v: Vectors = serde_json::from_str(VECTORS).unwrap();
        assert!(v.cases.len() >= 200);
        let mut worst = 0.0_f64;
        for c in &v.cases {
            let (u, w) = (DVec3::from_array(c.u).normalize(), DVec3::from_array(c.v).normalize());
            let (q, _, _) = vector_onto_vector(u, w);
            let got = canonical(q).to_array();
            // The rotation is fixed by û × v̂ to within ε/|û × v̂| (nearly opposite vectors leave
            // the axis to their last digits, in scipy's SVD as in our cross product): 8 ε of
            // that, and never less than 8 ε.
            let s = u.cross(w).length().max(1e-300);
            let tol = 8.0 * EPS * (1.0 / s).max(1.0);
            let gap = got.iter().zip(&c.q).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
            assert!(gap <= tol, "u {:?} v {:?}: q {got:?}, scipy {:?} ({gap:e} > {tol:e})", c.u, c.v, c.q);
            worst = worst.max(gap / (8.0 * EPS * (1.0 / s).max(1.0)));
            // The independent path: R(q)·û = v̂, to a few ε for every pair (the axis is kept in
            // û's perpendicular plane), nearly opposite ones included.
            let turned = quat_to_matrix(q).transform_vector3(u);
            assert!((turned - w).abs().max_element() <= 8.0 * EPS, "R·û = {turned:?}, v̂ = {w:?}");
        }
        println!("onto: {} pairs, worst {:.3} of the tolerance", v.cases.len(), worst);
    }
}

test_everywhere! {
    fn opposite_vectors_turn_by_a_half_turn_about_a_perpendicular_axis_and_say_so() {
        for (u, v) in [([1.0, 0.0, 0.0], [-2.0, 0.0, 0.0]), ([0.0, 0.0, 1.0], [0.0, 0.0, -1.0]), ([1.0, 2.0, 3.0], [-2.0, -4.0, -6.0])] {
            let (u, v) = (DVec3::from_array(u).normalize(), DVec3::from_array(v).normalize());
            let (q, axis, theta) = vector_onto_vector(u, v);
            assert_eq!(theta, std::f64::consts::PI);
            assert!(axis.dot(u).abs() <= 2.0 * EPS && (axis.length() - 1.0).abs() <= 2.0 * EPS, "{axis:?} ⟂ {u:?}");
            let turned = quat_to_matrix(q).transform_vector3(u);
            assert!((turned - v).abs().max_element() <= 8.0 * EPS, "{turned:?}");
        }
        let d = onto(["0", "0", "1"], ["0", "0", "-2"]).unwrap();
        assert!(d.steps.iter().any(|s| s.explanation.contains("opposite directions")), "the case is explained");
        // u = z: three.js's perpendicular axis is (0, −u.z, u.y) = −y.
        assert_slice_close(&result_quat(&d, "quaternion"), &[0.0, -1.0, 0.0, 0.0], 2.0 * EPS, "a half turn about −y");
    }
}

test_everywhere! {
    fn parallel_vectors_give_the_identity_and_zero_vectors_are_refused_by_name() {
        let d = onto(["2", "0", "0"], ["5", "0", "0"]).unwrap();
        assert_slice_close(&result_quat(&d, "quaternion"), &[0.0, 0.0, 0.0, 1.0], 0.0, "identity");
        assert!(d.steps.iter().any(|s| s.explanation.contains("point the same way")));
        let e = onto(["0", "0", "0"], ["1", "0", "0"]).unwrap_err();
        assert_eq!(e.field, "u.x");
        assert!(e.message.contains("The vector u is the zero vector"), "{}", e.message);
        let e = onto(["1", "0", "0"], ["0", "0", "0"]).unwrap_err();
        assert_eq!(e.field, "v.x");
        // The lecture-style example: x onto (1, 1, 0) is 45° about z.
        let d = onto(["1", "0", "0"], ["1", "1", "0"]).unwrap();
        let h = (std::f64::consts::PI / 8.0).sin();
        let c = (std::f64::consts::PI / 8.0).cos();
        assert_slice_close(&result_quat(&d, "quaternion"), &[0.0, 0.0, h, c], 2.0 * EPS, "q");
        assert!((result_scalar(&d, "angle") - 45.0).abs() <= 45.0 * 4.0 * EPS);
        let _ = DQuat::IDENTITY;
    }
}
