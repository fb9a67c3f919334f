//! Decomposition M = T·R·H·S of affine matrices.
mod support;

use glam::{DMat3, DMat4, DQuat, DVec3};
use serde_json::json;
use support::*;
use xform3d::base::matrix::rows;
use xform3d::transformations::decompose::decompose;

test_everywhere! {
    fn a_known_trs_comes_back() {
        let r = DQuat::from_axis_angle(DVec3::new(1.0, 2.0, 3.0).normalize(), 0.9);
        let m = DMat4::from_scale_rotation_translation(DVec3::new(2.0, 3.0, 0.5), r, DVec3::new(-1.0, 4.0, 2.0));
        let d = decompose(&m, "of").unwrap();
        assert_slice_close(&d.scale.to_array(), &[2.0, 3.0, 0.5], 16.0 * EPS, "scale");
        assert_slice_close(&d.translation.to_array(), &[-1.0, 4.0, 2.0], 0.0, "translation");
        assert_rows_close(&rows(&DMat4::from_mat3(d.shear)), &rows(&DMat4::IDENTITY), 16.0 * EPS, "no shear");
        assert_rows_close(&rows(&DMat4::from_mat3(d.rotation)), &rows(&DMat4::from_quat(r)), 16.0 * EPS, "rotation");
    }
}

test_everywhere! {
    fn shear_and_mirror_are_recovered_and_recompose() {
        // A = R·H·S with a shear h_xy = 0.5, h_yz = −0.25 and a mirror in x.
        let h = DMat3::from_cols(DVec3::X, DVec3::new(0.5, 1.0, 0.0), DVec3::new(0.0, -0.25, 1.0));
        let r = DMat3::from_rotation_y(0.3);
        let a = r * h * DMat3::from_diagonal(DVec3::new(-2.0, 1.0, 3.0));
        let m = DMat4::from_mat3_translation(a, DVec3::new(1.0, 2.0, 3.0));
        let d = decompose(&m, "of").unwrap();
        assert_slice_close(&d.scale.to_array(), &[-2.0, 1.0, 3.0], 16.0 * EPS, "scale");
        assert!(d.rotation.determinant() > 0.0);
        assert_rows_close(&rows(&d.recompose()), &rows(&m), 32.0 * EPS, "T·R·H·S = M");
        // The mirror is carried by sx alone, so the factors built above come back unchanged.
        assert_rows_close(&rows(&DMat4::from_mat3(d.shear)), &rows(&DMat4::from_mat3(h)), 16.0 * EPS, "H");
        assert_rows_close(&rows(&DMat4::from_mat3(d.rotation)), &rows(&DMat4::from_mat3(r)), 16.0 * EPS, "R");
    }
}

test_everywhere! {
    fn decompose_steps_and_refusals() {
        let d = compute(json!({ "operation": { "op": "decompose", "of": { "op": "euler", "angles": ["10", "20", "30"] } } })).unwrap();
        let titles: Vec<&str> = d.steps.iter().map(|s| s.title.text()).collect();
        assert_eq!(titles[..5], ["The matrix to decompose", "Translation", "Rotation: Gram–Schmidt on the columns of A", "Scale and shear: U = H·S", "Check: T·R·H·S = M"]);
        assert_field_error(
            json!({ "operation": { "op": "decompose", "of": { "op": "matrix", "rows": [["1", "0", "0", "0"], ["0", "1", "0", "0"], ["0", "0", "1", "0"], ["0", "0", "0.5", "1"]] } } }),
            "of",
            "projective, not affine",
        );
        assert_field_error(
            json!({ "operation": { "op": "decompose", "of": { "op": "matrix", "rows": [["1", "0", "0", "0"], ["0", "0", "0", "0"], ["0", "0", "1", "0"], ["0", "0", "0", "1"]] } } }),
            "of",
            "singular",
        );
    }
}

test_everywhere! {
    fn every_factor_is_a_result_and_r_has_an_axis_and_a_signed_angle() {
        let d = compute(json!({ "operation": { "op": "decompose", "of": { "op": "rotate", "axis": "z", "angle": "-30" } } })).unwrap();
        for key in ["translation", "rotation", "axis", "angle", "shear", "scale"] {
            assert!(d.by_key(key).is_some(), "{key}");
        }
        // −30° about +z (the axis's largest component positive), in the bar's unit (degrees).
        assert_slice_close(&result_vector(&d, "axis"), &[0.0, 0.0, 1.0], EPS, "axis");
        assert!((result_scalar(&d, "angle") + 30.0).abs() <= 64.0 * EPS * 30.0, "{}", result_scalar(&d, "angle"));
        let rad = compute(json!({ "operation": { "op": "decompose", "of": { "op": "rotate", "axis": "x", "angle": "0.5" } }, "options": { "angle_unit": "rad" } })).unwrap();
        assert!((result_scalar(&rad, "angle") - 0.5).abs() <= 8.0 * EPS);
        // The answer checker finds the factor an answer is for.
        let r: xform3d::checker::CheckRequest = support::read(json!({ "half": "transform",
            "request": { "operation": { "op": "decompose", "of": { "op": "rotate", "axis": "z", "angle": "-30" } } }, "answer": "-30" })).unwrap();
        let v = xform3d::checker::check(&r).unwrap();
        assert_eq!(v.kind, xform3d::checker::Kind::Correct, "{}", v.message);
        assert!(v.message.contains("the angle θ"), "{}", v.message);
    }
}

test_everywhere! {
    fn a_scale_far_from_one_decomposes_whatever_its_size() {
        for c in ["1e200", "1e-110", "1e-170"] {
            let d = compute(json!({ "operation": { "op": "decompose", "of": { "op": "scale", "s": [c, c, c] } } }));
            let d = d.unwrap_or_else(|e| panic!("{c}: {e:?}"));
            let x: f64 = c.parse().unwrap();
            assert_slice_close(&result_vector(&d, "scale"), &[x, x, x], 0.0, c);
        }
        assert_field_error(
            json!({ "operation": { "op": "decompose", "of": { "op": "matrix", "rows": [["1", "0", "0", "0"], ["0", "1", "0", "0"], ["1", "1", "1e-20", "0"], ["0", "0", "0", "1"]] } } }),
            "of",
            "singular",
        );
    }
}
