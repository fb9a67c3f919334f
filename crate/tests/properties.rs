//! Property tests (native only: proptest needs an OS random source). The same properties are
//! checked on fixed sweeps under wasm by the other test files.
#![cfg(not(target_arch = "wasm32"))]
mod support;

use glam::{DMat4, DQuat, DVec3, DVec4};
use proptest::prelude::*;
use support::{assert_rows_close, EPS};
use xform3d::matrix::rows;
use xform3d::rotation::{axis_matrix, axis_rows, Axis};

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
}
