//! Euler composition: the lecture's Rz·Ry·Rx and all 24 conventions, against glam's own
//! constructors and the equivalence intrinsic ABC = extrinsic cba.
mod support;

use glam::{DMat4, DQuat};
use serde_json::json;
use support::*;
use xform3d::base::matrix::rows;
use xform3d::rotations::euler::Sequence;
use xform3d::rotations::rotation::{axis_matrix, Axis};

/// Three products of rotation matrices with entries ≤ 1 (each entry a sum of 3 products twice
/// over), against glam's quaternion route: 16 ε covers the two routes' rounding with margin.
const EULER_TOL: f64 = 16.0 * EPS;

test_everywhere! {
    fn the_lecture_default_is_rz_ry_rx() {
        let d = compute(json!({ "operation": { "op": "euler", "angles": ["30", "45", "60"] } })).unwrap();
        let (z, y, x) = (30f64.to_radians(), 45f64.to_radians(), 60f64.to_radians());
        let want = axis_matrix(Axis::Z, z) * axis_matrix(Axis::Y, y) * axis_matrix(Axis::X, x);
        assert_rows_close(&result_rows(&d, "matrix"), &rows(&want), 0.0, "Rz·Ry·Rx");
        assert!(d.steps[0].explanation.contains("extrinsic xyz"), "{}", d.steps[0].explanation);
        assert!(d.steps[0].explanation.contains("EulerRot::ZYX"));
        assert!(d.steps[0].explanation.contains("three.js order 'ZYX'"));
    }
}

test_everywhere! {
    fn all_24_conventions_match_glam_every_15_degrees() {
        let seqs = Sequence::all();
        assert_eq!(seqs.len(), 24);
        for seq in seqs {
            for k in 0..24 {
                let a = [(15.0 * k as f64 - 170.0).to_radians(), (7.5 * k as f64 - 80.0).to_radians(), (11.0 * k as f64).to_radians()];
                let ours = seq.matrix(a);
                let glam = DMat4::from_quat(DQuat::from_euler(seq.glam(), a[0], a[1], a[2]));
                assert_rows_close(&rows(&ours), &rows(&glam), EULER_TOL, &seq.name());
            }
        }
    }
}

test_everywhere! {
    fn intrinsic_abc_equals_extrinsic_cba_with_angles_reversed() {
        for seq in Sequence::all() {
            let a = [0.3, -1.1, 2.0];
            let other = seq.equivalent();
            assert_ne!(seq.intrinsic, other.intrinsic);
            assert_rows_close(&rows(&seq.matrix(a)), &rows(&other.matrix([a[2], a[1], a[0]])), 0.0, &seq.name());
        }
    }
}

test_everywhere! {
    fn every_sequence_is_computable_from_a_request() {
        for seq in Sequence::all() {
            let d = compute(json!({ "operation": { "op": "euler", "sequence": seq.name(), "angles": ["10", "20", "30"] } })).unwrap();
            let want = seq.matrix([10f64.to_radians(), 20f64.to_radians(), 30f64.to_radians()]);
            assert_rows_close(&result_rows(&d, "matrix"), &rows(&want), 0.0, &seq.name());
            assert_eq!(d.steps.len(), 3);
        }
    }
}

test_everywhere! {
    fn names_parse_back_and_threejs_orders_are_intrinsic() {
        for seq in Sequence::all() {
            assert_eq!(Sequence::parse("sequence", &seq.name()).unwrap(), seq);
        }
        assert_eq!(Sequence::parse("s", "xyz").unwrap().threejs().as_deref(), Some("ZYX"));
        assert_eq!(Sequence::parse("s", "XYZ").unwrap().threejs().as_deref(), Some("XYZ"));
        assert_eq!(Sequence::parse("s", "ZXZ").unwrap().threejs(), None);
    }
}

test_everywhere! {
    fn bad_sequences_and_angles_are_explained() {
        let req = |s: &str| json!({ "operation": { "op": "euler", "sequence": s, "angles": ["1", "2", "3"] } });
        assert_field_error(req("ZZY"), "sequence", "same axis");
        assert_field_error(req("ZyX"), "sequence", "all uppercase");
        assert_field_error(req("ZY"), "sequence", "exactly three");
        assert_field_error(req("ABC"), "sequence", "only x, y and z");
        assert_field_error(json!({ "operation": { "op": "euler", "angles": ["1", "", "3"] } }), "angles.1", "empty");
    }
}

test_everywhere! {
    fn sequences_are_read_as_people_write_them_and_said_in_words() {
        let p = |t: &str| xform3d::rotations::euler::Sequence::parse("sequence", t).map(|s| s.name());
        for t in ["ZYX", "Z Y X", "Z-Y-X", "z-y'-x''", "Z-Y′-X″", "ypr", "YPR"] {
            assert_eq!(p(t).unwrap(), "ZYX", "{t}");
        }
        for t in ["xyz", "x y z", "x-y-z", "rpy"] {
            assert_eq!(p(t).unwrap(), "xyz", "{t}");
        }
        assert!(p("ZyX").unwrap_err().message.contains("all uppercase"));
        assert!(p("ZZY").unwrap_err().message.contains("twice in a row"));
        let words = xform3d::rotations::euler::Sequence::parse("s", "ZYX").unwrap().describe();
        assert_eq!(words, "ZYX = intrinsic Z, then the new Y, then the newest X (moving axes) = extrinsic x, y, z, the same rotation with the angles in reverse order. The angles are yaw (θz), pitch (θy), roll (θx); R = Rz·Ry·Rx, the lecture's.");
        // The page shows it beside the field, as it is typed.
        let d = compute(json!({ "operation": { "op": "euler", "sequence": "z-x-z", "angles": ["30", "45", "60"] } })).unwrap();
        let r = d.readings.iter().find(|r| r.field == "sequence").unwrap();
        assert!(r.shown.starts_with("zxz = extrinsic z, then x, then z (fixed axes) = intrinsic Z, then the new X, then the newest Z"), "{}", r.shown);
        // The outputs are named by axis.
        let d = compute_rotation(json!({ "operation": { "op": "convert", "from": "quaternion", "q": ["0", "0", "0", "1"], "to_sequence": "ZXZ" } })).unwrap();
        assert!(d.by_key("euler").is_some());
    }
}
