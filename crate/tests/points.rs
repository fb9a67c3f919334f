//! The batch point transforms: the full 4×4 with the divide by w against glam's
//! `project_point3` (an independent path), points at infinity reported per point, the affine
//! fast path and directions refusing a projective M, and (in the SIMD build, the `simd` layer of
//! tests/run-all) the same bits as the per-point scalar code.
mod support;

use glam::{DMat4, DQuat, DVec3, DVec4};
use support::*;
use xform3d::transformations::points::{
    transform_directions, transform_point, transform_points, transform_points_affine,
};

fn perspective() -> DMat4 {
    // OpenGL's perspective (fov 60°, aspect 1.5, near 0.1, far 100) after a rigid motion.
    let (near, far, f) = (0.1, 100.0, 1.0 / 30f64.to_radians().tan());
    let p = DMat4::from_cols(
        DVec4::new(f / 1.5, 0.0, 0.0, 0.0),
        DVec4::new(0.0, f, 0.0, 0.0),
        DVec4::new(0.0, 0.0, (far + near) / (near - far), -1.0),
        DVec4::new(0.0, 0.0, 2.0 * far * near / (near - far), 0.0),
    );
    let q = DQuat::from_axis_angle(DVec3::new(1.0, 2.0, 3.0).normalize(), 0.3);
    p * DMat4::from_scale_rotation_translation(
        DVec3::new(2.0, 1.0, 0.5),
        q,
        DVec3::new(1.0, -2.0, -8.0),
    )
}

fn grid(n: usize) -> Vec<f64> {
    (0..3 * n)
        .map(|k| ((k * 37) % 1001) as f64 * 0.002 - 1.0)
        .collect()
}

test_everywhere! {
    fn projective_points_are_divided_by_w_like_glam() {
        let m = perspective();
        for n in [0, 1, 2, 3, 7, 64, 1001] {
            let mut xyz = grid(n);
            let before = xyz.clone();
            let mut status = vec![9u8; n];
            assert_eq!(transform_points(&m, &mut xyz, &mut status), 0, "n = {n}");
            assert!(status.iter().all(|&s| s == 0));
            for k in 0..n {
                let p = DVec3::from_slice(&before[3 * k..]);
                let want = m.project_point3(p);
                // Three products and sums per row, then a division: a few ε relative to the
                // largest term (entries ≲ 4, points ≲ 1, so 1/w ≲ 20 here).
                let scale = want.abs().max_element().max(1.0);
                assert_slice_close(&xyz[3 * k..3 * k + 3], &want.to_array(), 16.0 * EPS * scale, "vs project_point3");
                // Every build (scalar or SIMD) gives the per-point code's bits.
                let one = transform_point(&m, p.x, p.y, p.z).unwrap();
                assert_eq!(&xyz[3 * k..3 * k + 3], &one, "n = {n}, point {k}: the batch and the single point differ");
            }
        }
    }
}

test_everywhere! {
    fn a_point_sent_to_infinity_is_reported_where_it_is() {
        // M = perspective: w′ = −z, so every point with z = 0 goes to infinity.
        let p = DMat4::from_cols(DVec4::X, DVec4::Y, DVec4::new(0.0, 0.0, 1.0, -1.0), DVec4::new(0.0, 0.0, 0.0, 0.0));
        let mut xyz = vec![1.0, 2.0, -1.0, 3.0, 4.0, 0.0, 5.0, 6.0, -2.0, 7.0, 8.0, 0.0, 1.0, 1.0, -4.0];
        let mut status = vec![0u8; 5];
        assert_eq!(transform_points(&p, &mut xyz, &mut status), 2);
        assert_eq!(status, [0, 1, 0, 1, 0]);
        assert!(xyz[3..6].iter().chain(&xyz[9..12]).all(|v| v.is_nan()));
        assert_slice_close(&xyz[..3], &[1.0, 2.0, -1.0], 0.0, "w = 1");
        assert_slice_close(&xyz[6..9], &[2.5, 3.0, -1.0], 0.0, "w = 2");
        assert_slice_close(&xyz[12..], &[0.25, 0.25, -1.0], 0.0, "w = 4");
    }
}

test_everywhere! {
    fn the_affine_path_and_directions_refuse_a_projective_matrix() {
        let q = DQuat::from_axis_angle(DVec3::Z, std::f64::consts::FRAC_PI_2);
        let m = DMat4::from_rotation_translation(q, DVec3::new(10.0, 0.0, 0.0));
        let mut pts = vec![1.0, 0.0, 0.0];
        transform_points_affine(&m, &mut pts).unwrap();
        // Rz(90°) takes x to y, then + (10, 0, 0); cos 90° = 6.1e-17.
        assert_slice_close(&pts, &[10.0, 1.0, 0.0], 2.0 * EPS * 10.0, "affine point");
        let mut dirs = vec![1.0, 0.0, 0.0];
        transform_directions(&m, &mut dirs).unwrap();
        assert_slice_close(&dirs, &[0.0, 1.0, 0.0], 2.0 * EPS, "a direction is not translated");
        let pm = perspective();
        assert_error("affine path", transform_points_affine(&pm, &mut pts), "m", "projective");
        assert_error("directions", transform_directions(&pm, &mut dirs), "m", "would become points");
        // The full path agrees with the affine one where M is affine (w′ = 1: the divide is exact).
        let (mut a, mut b) = (grid(50), grid(50));
        transform_points_affine(&m, &mut a).unwrap();
        transform_points(&m, &mut b, &mut [0; 50]);
        assert_eq!(a, b);
    }
}
