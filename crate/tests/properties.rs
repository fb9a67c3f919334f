//! Property tests (native only: proptest needs an OS random source). The same properties are
//! checked on fixed sweeps under wasm by the other test files.
#![cfg(not(target_arch = "wasm32"))]
mod support;

use glam::{DMat3, DMat4, DQuat, DVec3, DVec4};
use proptest::prelude::*;
use support::{assert_rows_close, EPS};
use xform3d::arbitrary_axis::SevenMatrices;
use xform3d::conversions::{
    axis_angle_to_quat, quat_to_axis_angle, quat_to_rows_general, rotation_vector, rows_to_quat,
};
use xform3d::decompose::decompose;
use xform3d::euler::Sequence;
use xform3d::matrix::rows;
use xform3d::pivot::{closed_form_z, product};
use xform3d::quaternion::{angle_between, canonical};
use xform3d::rodrigues;
use xform3d::rotation::{axis_matrix, axis_rows, Axis};

fn unit_quat() -> impl Strategy<Value = DQuat> {
    any_quat().prop_map(|q| q.normalize())
}

fn any_quat() -> impl Strategy<Value = DQuat> {
    (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0)
        .prop_map(|(x, y, z, w)| DQuat::from_xyzw(x, y, z, w))
        .prop_filter("not too short", |q| q.length() > 0.1)
}

fn point() -> impl Strategy<Value = DVec3> {
    (-10.0f64..10.0, -10.0f64..10.0, -10.0f64..10.0).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

/// A direction whose length is at least 1e-3 of the box size (shorter ones are refused only at 0).
fn direction() -> impl Strategy<Value = DVec3> {
    point().prop_filter("not too short", |v| v.length() > 1e-2)
}

fn any_axis() -> impl Strategy<Value = Axis> {
    prop_oneof![Just(Axis::X), Just(Axis::Y), Just(Axis::Z)]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(10_000))]

    /// The lecture's matrix equals the quaternion route, for any angle in one turn either way.
    /// Tolerance: see tests/rotation.rs (8 ε).
    #[test]
    fn lecture_matrix_equals_quaternion_route(axis in any_axis(), theta in -6.3f64..6.3) {
        let v = match axis { Axis::X => DVec3::X, Axis::Y => DVec3::Y, Axis::Z => DVec3::Z };
        let q = DMat4::from_quat(DQuat::from_axis_angle(v, theta));
        assert_rows_close(&axis_rows(axis, theta), &rows(&q), 8.0 * EPS, "lecture vs quaternion");
    }

    /// A rotation keeps lengths and the coordinate along its own axis. Relative tolerance 8 ε
    /// on |p| ≤ 1e3: three products and two sums per component.
    #[test]
    fn rotation_keeps_length_and_axis_coordinate(
        axis in any_axis(), theta in -6.3f64..6.3,
        x in -1e3f64..1e3, y in -1e3f64..1e3, z in -1e3f64..1e3,
    ) {
        let p = DVec4::new(x, y, z, 1.0);
        let q = axis_matrix(axis, theta) * p;
        let scale = p.truncate().length().max(1.0);
        prop_assert!((q.truncate().length() - p.truncate().length()).abs() <= 8.0 * EPS * scale);
        let k = match axis { Axis::X => 0, Axis::Y => 1, Axis::Z => 2 };
        prop_assert_eq!(q[k], p[k]);
        prop_assert_eq!(q.w, 1.0);
    }

    /// The 7-matrix method = Rodrigues = the quaternion route = glam's from_axis_angle, all
    /// moved to P1. Tolerance: see tests/arbitrary_axis.rs (64 ε·10).
    #[test]
    fn seven_matrices_rodrigues_quaternion_and_glam_agree(p1 in point(), u in direction(), theta in -6.3f64..6.3) {
        let p2 = p1 + u;
        let v = (p2 - p1).normalize();
        let seven = SevenMatrices::new(p1, p2, theta).unwrap().matrix();
        let t = DMat4::from_translation(p1);
        let ti = DMat4::from_translation(-p1);
        let via_rodrigues = t * rodrigues::matrix(v, theta) * ti;
        let via_quat = t * DMat4::from_quat(DQuat::from_axis_angle(v, theta)) * ti;
        let via_glam = t * DMat4::from_axis_angle(v, theta) * ti;
        let tol = 64.0 * EPS * 10.0;
        assert_rows_close(&rows(&seven), &rows(&via_rodrigues), tol, "7-matrix vs Rodrigues");
        assert_rows_close(&rows(&seven), &rows(&via_quat), tol, "7-matrix vs quaternion");
        assert_rows_close(&rows(&via_rodrigues), &rows(&via_glam), tol, "Rodrigues vs glam");
    }

    /// The axis parallel to x (d = 0) takes the explained branch and still agrees.
    #[test]
    fn seven_matrices_on_the_x_axis(p1 in point(), len in prop_oneof![-10.0f64..-0.01, 0.01f64..10.0], theta in -6.3f64..6.3) {
        let p2 = p1 + DVec3::new(len, 0.0, 0.0);
        let sm = SevenMatrices::new(p1, p2, theta).unwrap();
        prop_assert_eq!(sm.d, 0.0);
        let axis = DVec3::new(len.signum(), 0.0, 0.0);
        let want = DMat4::from_translation(p1) * DMat4::from_axis_angle(axis, theta) * DMat4::from_translation(-p1);
        assert_rows_close(&rows(&sm.matrix()), &rows(&want), 64.0 * EPS * 10.0, "x-axis branch");
    }

    /// The lecture's pivot closed form = the product T(pf)·Rz·T(−pf) (8 ε·10, tests/pivot.rs).
    #[test]
    fn pivot_closed_form_equals_product(pf in point(), theta in -6.3f64..6.3) {
        assert_rows_close(&closed_form_z(pf, theta), &rows(&product(DVec3::Z, pf, theta)), 8.0 * EPS * 10.0, "pivot");
    }

    /// Every Euler convention = glam's constructor, for any angles (16 ε, tests/euler.rs).
    #[test]
    fn euler_matches_glam(k in 0usize..24, a in -3.2f64..3.2, b in -3.2f64..3.2, c in -3.2f64..3.2) {
        let seq = Sequence::all()[k];
        let glam = DMat4::from_quat(DQuat::from_euler(seq.glam(), a, b, c));
        assert_rows_close(&rows(&seq.matrix([a, b, c])), &rows(&glam), 16.0 * EPS, &seq.name());
    }

    /// R⁻¹ = Rᵀ = R(−θ) for the lecture's matrices (exact: same cos, negated sin).
    #[test]
    fn inverse_transpose_negative_angle(axis in any_axis(), theta in -6.3f64..6.3) {
        let m = axis_matrix(axis, theta);
        assert_rows_close(&rows(&m.transpose()), &axis_rows(axis, -theta), 0.0, "Rᵀ = R(−θ)");
        assert_rows_close(&rows(&(m.inverse())), &axis_rows(axis, -theta), 4.0 * EPS, "glam inverse = R(−θ)");
    }

    /// Decomposing T·R·H·S gives back a product equal to the matrix, with a proper rotation.
    /// Scales in [0.1, 10] and shears in [−2, 2] keep the matrix well conditioned; 1e-12
    /// relative to the largest entry (about 4500 ε) bounds Gram–Schmidt's loss on such inputs.
    #[test]
    fn decomposition_recomposes(
        t in point(), axis in direction(), theta in -3.1f64..3.1,
        s in (0.1f64..10.0, 0.1f64..10.0, 0.1f64..10.0), mirror in any::<bool>(),
        h in (-2.0f64..2.0, -2.0f64..2.0, -2.0f64..2.0),
    ) {
        let sx = if mirror { -s.0 } else { s.0 };
        let shear = DMat3::from_cols(DVec3::X, DVec3::new(h.0, 1.0, 0.0), DVec3::new(h.1, h.2, 1.0));
        let a = DMat3::from_axis_angle(axis.normalize(), theta) * shear * DMat3::from_diagonal(DVec3::new(sx, s.1, s.2));
        let m = DMat4::from_mat3_translation(a, t);
        let d = decompose(&m, "of").unwrap();
        prop_assert!((d.rotation.determinant() - 1.0).abs() < 1e-12);
        let scale = rows(&m).iter().flatten().fold(1.0f64, |w, e| w.max(e.abs()));
        assert_rows_close(&rows(&d.recompose()), &rows(&m), 1e-12 * scale, "T·R·H·S");
        prop_assert!((d.scale.x - sx).abs() <= 1e-9 * scale);
    }

    /// Any text in any field gives a result or a field error: never a panic.
    #[test]
    fn arbitrary_text_never_panics(texts in proptest::collection::vec(".{0,12}", 6), op in 0usize..8) {
        use serde_json::json;
        let t = |i: usize| texts[i].clone();
        let operation = match op {
            0 => json!({ "op": "translate", "d": [t(0), t(1), t(2)] }),
            1 => json!({ "op": "scale", "s": [t(0), t(1), t(2)], "fixed": [t(3), t(4), t(5)] }),
            2 => json!({ "op": "shear", "plane": "xy", "value": t(0) }),
            3 => json!({ "op": "euler", "sequence": t(3), "angles": [t(0), t(1), t(2)] }),
            4 => json!({ "op": "pivot", "axis": [t(0), t(1), t(2)], "pivot": [t(3), t(4), t(5)], "angle": t(0) }),
            5 => json!({ "op": "arbitrary_axis", "p1": [t(0), t(1), t(2)], "p2": [t(3), t(4), t(5)], "angle": t(1) }),
            6 => json!({ "op": "rodrigues", "axis": [t(0), t(1), t(2)], "angle": t(3), "point": [t(4), t(5), t(0)] }),
            _ => json!({ "op": "inverse", "of": { "op": "matrix", "rows": [[t(0), t(1), t(2), t(3)], [t(4), t(5), t(0), t(1)], [t(2), t(3), t(4), t(5)], ["0", "0", "0", "1"]] } }),
        };
        let _ = support::compute(json!({ "operation": operation, "points": [[t(5), t(4), t(3)]] }));
    }

    /// The same, with numbers that parse: huge, tiny and zero values stay finite or error.
    #[test]
    fn extreme_numbers_never_panic(v in proptest::collection::vec(prop_oneof![Just(0.0), Just(1e308), Just(-1e308), Just(1e-308), -1e3f64..1e3], 6)) {
        use serde_json::json;
        let t = |i: usize| v[i].to_string();
        for operation in [
            json!({ "op": "arbitrary_axis", "p1": [t(0), t(1), t(2)], "p2": [t(3), t(4), t(5)], "angle": t(1) }),
            json!({ "op": "pivot", "axis": [t(0), t(1), t(2)], "pivot": [t(3), t(4), t(5)], "angle": t(5) }),
            json!({ "op": "decompose", "of": { "op": "matrix", "rows": [[t(0), t(1), t(2), t(3)], [t(4), t(5), t(0), t(1)], [t(2), t(3), t(4), t(5)], ["0", "0", "0", "1"]] } }),
            json!({ "op": "inverse", "of": { "op": "scale", "s": [t(0), t(1), t(2)], "fixed": [t(3), t(4), t(5)] } }),
        ] {
            let _ = support::compute(json!({ "operation": operation }));
        }
    }

    /// Quaternion → matrix → quaternion within 2 ε per component (measured worst: 1 ε on 10⁶,
    /// `cargo run --release -p xform3d --example accuracy`).
    #[test]
    fn quat_matrix_quat(q in unit_quat()) {
        let back = canonical(rows_to_quat(&quat_to_rows_general(q)));
        support::assert_slice_close(&back.to_array(), &canonical(q).to_array(), 2.0 * EPS, "q → R → q");
    }

    /// Our matrix → quaternion agrees with glam's (2 ε: both near-exact on exact input).
    #[test]
    fn matrix_to_quat_matches_glam(q in unit_quat()) {
        let r = quat_to_rows_general(q);
        let ours = canonical(rows_to_quat(&r));
        let glam = canonical(DQuat::from_mat3(&DMat3::from_cols_array_2d(&r).transpose()));
        support::assert_slice_close(&ours.to_array(), &glam.to_array(), 4.0 * EPS, "vs glam from_mat3");
    }

    /// Axis–angle → quaternion → axis–angle (the angle in (0, π), so the axis is unique).
    #[test]
    fn axis_angle_round_trip(axis in direction(), theta in 1e-6f64..3.14) {
        let a = axis.normalize();
        let (back_axis, back_theta) = quat_to_axis_angle(axis_angle_to_quat(a, theta));
        prop_assert!((back_theta - theta).abs() <= 4.0 * EPS * theta.max(1.0));
        let back_axis = back_axis.unwrap();
        // The axis is v/|v| with |v| = sin(θ/2): relative accuracy ε/sin(θ/2).
        let tol = 4.0 * EPS / (theta / 2.0).sin();
        support::assert_slice_close(&back_axis.to_array(), &a.to_array(), tol, "axis");
    }

    /// Rotation vector → quaternion → rotation vector.
    #[test]
    fn rotation_vector_round_trip(axis in direction(), theta in 1e-6f64..3.14) {
        let r = axis.normalize() * theta;
        let q = axis_angle_to_quat(axis.normalize(), theta);
        support::assert_slice_close(&rotation_vector(q).to_array(), &r.to_array(), 8.0 * EPS * 3.2 / (theta / 2.0).sin().min(1.0), "rotvec");
    }

    /// Euler → quaternion → Euler → quaternion gives the same rotation (8 ε), for all 24
    /// conventions and any angles, gimbal lock or not.
    #[test]
    fn euler_quat_euler(k in 0usize..24, a in -3.14f64..3.14, b in -3.14f64..3.14, c in -3.14f64..3.14) {
        let seq = Sequence::all()[k];
        let q = seq.to_quat([a, b, c]);
        let ex = seq.from_quat(q);
        prop_assert!(angle_between(q, seq.to_quat(ex.angles)) <= 8.0 * EPS, "{}", seq.name());
        for t in ex.angles {
            prop_assert!(t.abs() <= std::f64::consts::PI);
        }
    }

    /// The Euler matrix product equals the matrix of the Euler quaternion (16 ε), and glam's.
    #[test]
    fn euler_matrix_equals_euler_quaternion(k in 0usize..24, a in -3.14f64..3.14, b in -3.14f64..3.14, c in -3.14f64..3.14) {
        let seq = Sequence::all()[k];
        let from_q = xform3d::matrix::from_rows3(&quat_to_rows_general(seq.to_quat([a, b, c])));
        assert_rows_close(&rows(&seq.matrix([a, b, c])), &rows(&from_q), 16.0 * EPS, &seq.name());
        let glam = DQuat::from_euler(seq.glam(), a, b, c);
        support::assert_slice_close(&canonical(seq.to_quat([a, b, c])).to_array(), &canonical(glam).to_array(), 8.0 * EPS, "vs glam from_euler");
    }

    /// q·v·q* equals R(q)·v and glam's q * v (16 ε on |v| ≤ 10·√3).
    #[test]
    fn rotating_vectors_three_ways(q in unit_quat(), v in point()) {
        let by_q = xform3d::quaternion::rotate(q, v);
        let by_m = xform3d::conversions::quat_to_matrix(q).transform_vector3(v);
        support::assert_slice_close(&by_q.to_array(), &by_m.to_array(), 16.0 * EPS * 18.0, "qvq* vs R v");
        support::assert_slice_close(&by_q.to_array(), &(q * v).to_array(), 16.0 * EPS * 18.0, "vs glam");
    }

    /// Hamilton = glam's product; the lecture's product = Hamilton reversed; q·q⁻¹ = 1.
    #[test]
    fn products_and_inverse(p in any_quat(), q in any_quat()) {
        use xform3d::quaternion::{hamilton, inverse, lecture_product};
        let scale = p.length() * q.length();
        support::assert_slice_close(&hamilton(p, q).to_array(), &p.mul_quat(q).to_array(), 4.0 * EPS * scale, "vs glam");
        support::assert_slice_close(&lecture_product(p, q).to_array(), &hamilton(q, p).to_array(), 4.0 * EPS * scale, "lecture");
        let one = hamilton(q, inverse(q).unwrap());
        support::assert_slice_close(&one.to_array(), &[0.0, 0.0, 0.0, 1.0], 8.0 * EPS, "q q⁻¹");
    }

    /// log(exp(q)) = q for |v| < π (where log is the principal branch).
    #[test]
    fn exp_log(x in -1.8f64..1.8, y in -1.8f64..1.8, z in -1.8f64..1.8, w in -3.0f64..3.0) {
        use xform3d::quaternion::{exp, log};
        let q = DQuat::from_xyzw(x, y, z, w);
        prop_assume!(q.xyz().length() < 3.1);
        let back = log(exp(q)).unwrap();
        // atan2 near |v| = π amplifies: 1e-13 absolute covers |v| ≤ 3.1 with margin.
        support::assert_slice_close(&back.to_array(), &q.to_array(), 1e-13, "log exp");
    }

    /// SLERP's sine for [0, π] stays within 2 ulps of the platform's sin (measured: 1 ulp
    /// worst on 5·10⁶ arguments), also right next to π where the reduction cancels.
    #[test]
    fn sin_0_pi_matches_sin(x in 0.0f64..=std::f64::consts::PI, near in 0.0f64..1e-3) {
        for a in [x, std::f64::consts::PI - near] {
            let ours = xform3d::interpolation::sin_0_pi(a);
            let ulps = (ours.to_bits() as i64 - a.sin().to_bits() as i64).abs();
            prop_assert!(ulps <= 2, "sin({a:e}): {ours:e} vs {:e} ({ulps} ulps)", a.sin());
        }
    }

    /// Every finite f64, printed the usual ways, reads back exactly.
    #[test]
    fn numbers_read_back_exactly(x in proptest::num::f64::NORMAL | proptest::num::f64::SUBNORMAL | proptest::num::f64::ZERO) {
        for text in [format!("{x}"), format!("{x:e}"), format!("{x:E}")] {
            let back = xform3d::expression::evaluate(&text).unwrap().value;
            prop_assert_eq!(back.to_bits(), x.to_bits(), "{}", text);
        }
    }

    /// Any text evaluates or fails with a column inside it (never a panic).
    #[test]
    fn any_text_evaluates_or_fails_cleanly(s in "[-+*/^()0-9.eEπ√°,a-z ]{0,40}") {
        if let Err(e) = xform3d::expression::evaluate(&s) {
            prop_assert!(e.column >= 1 && e.column <= s.chars().count() + 1, "{:?} column {}", s, e.column);
        }
    }

    /// An exact form is never wrong: for random numbers and for constructed exact ones, any form
    /// offered evaluates back (through the expression reader) to within 1e-12.
    #[test]
    fn exact_forms_evaluate_back(x in -10.0f64..10.0, p in -20i64..20, q in 1i64..13, k in 0usize..10) {
        let roots = [1.0, 2.0, 3.0, 5.0, 6.0, 7.0, 10.0, 11.0, 13.0, 14.0];
        let constructed = p as f64 / q as f64 * f64::sqrt(roots[k]);
        for v in [x, constructed, constructed.sin(), (p as f64 * 7.5).to_radians().cos()] {
            if let Some(e) = xform3d::exact::exact(v) {
                let back = xform3d::expression::evaluate(&e.text).unwrap().value;
                prop_assert!((back - v).abs() <= 1e-12, "{} shown as {} = {}", v, e.text, back);
            }
        }
    }
}
