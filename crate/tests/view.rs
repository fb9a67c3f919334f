//! The look-at view matrix (`transformations::view`, gluLookAt) against mpmath at 50 digits
//! (tests/reference/lookat.json, make_lookat_vectors.py), and by independent checks: its rotation
//! is orthonormal with det +1, the eye goes to the origin and the target onto −z.
mod support;

use glam::{DMat3, DVec3};
use serde::Deserialize;
use serde_json::json;
use support::*;
use xform3d::base::matrix::rows;
use xform3d::transformations::view::look_at;

const VECTORS: &str = include_str!("../../tests/reference/lookat.json");

#[derive(Deserialize)]
struct Vectors {
    cases: Vec<Case>,
}
#[derive(Deserialize)]
struct Case {
    eye: [f64; 3],
    target: [f64; 3],
    up: [f64; 3],
    view: [[f64; 4]; 4],
}

test_everywhere! {
    fn the_view_matrix_matches_mpmath_and_maps_the_eye_and_the_target() {
        let v: Vectors = serde_json::from_str(VECTORS).unwrap();
        assert!(v.cases.len() >= 150);
        let mut worst = 0.0_f64;
        for c in &v.cases {
            let (eye, target, up) = (DVec3::from_array(c.eye), DVec3::from_array(c.target), DVec3::from_array(c.up));
            let (frame, view) = look_at(eye, target, up).unwrap();
            let got = rows(&view);
            // The right vector is fixed by f × û to within ε/|f × û| (an up leaning close to the
            // direction of view leaves it to the last digits); the translation column carries
            // |eye| times the rotation's error. 8 ε of that.
            let lean = frame.forward.cross(up.normalize()).length();
            let tol = 8.0 * EPS * (1.0 / lean).max(1.0);
            for i in 0..4 {
                for j in 0..4 {
                    let scale = if j == 3 { 1.0 + eye.length() } else { 1.0 };
                    let gap = (got[i][j] - c.view[i][j]).abs() / scale;
                    assert!(gap <= tol, "eye {:?} target {:?} up {:?}: V[{i}][{j}] = {}, mpmath {} ({gap:e} > {tol:e})", c.eye, c.target, c.up, got[i][j], c.view[i][j]);
                    worst = worst.max(gap / tol);
                }
            }
            // Independent: the rotation part is orthonormal with det +1.
            let r = DMat3::from_mat4(view);
            let gap = (r.transpose() * r - DMat3::IDENTITY).to_cols_array().iter().fold(0.0_f64, |m, x| m.max(x.abs()));
            assert!(gap <= 8.0 * EPS && (r.determinant() - 1.0).abs() <= 8.0 * EPS);
            // The eye goes to the origin, the target to (0, 0, −distance).
            let d = (target - eye).length();
            assert!(view.transform_point3(eye).abs().max_element() <= 8.0 * EPS * (1.0 + eye.length()));
            let t = view.transform_point3(target);
            assert!((t - DVec3::new(0.0, 0.0, -d)).abs().max_element() <= 8.0 * EPS * (1.0 + eye.length() + target.length()), "{t:?} vs −{d}");
        }
        println!("look-at: {} cameras, worst {:.3} of the tolerance", v.cases.len(), worst);
    }
}

test_everywhere! {
    fn the_look_at_panel_explains_each_vector_and_refuses_what_fixes_no_camera() {
        let req = |eye: [&str; 3], target: [&str; 3], up: [&str; 3]| {
            compute(json!({ "operation": { "op": "look_at", "eye": eye, "target": target, "up": up }, "points": [["1", "2", "3"]] }))
        };
        // The lecture-style case: the camera on +z looking at the origin is T(0, 0, −5).
        let d = req(["0", "0", "5"], ["0", "0", "0"], ["0", "1", "0"]).unwrap();
        assert_eq!(result_rows(&d, "matrix"), [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, -5.0], [0.0, 0.0, 0.0, 1.0]]);
        let titles: Vec<String> = d.steps.iter().map(|s| s.title.to_string()).collect();
        for t in ["Forward: from the eye to the target", "Right: f × up", "True up: s × f", "The view matrix V", "Check: the eye goes to the origin, the target onto −z"] {
            assert!(titles.iter().any(|x| x == t), "{t} in {titles:?}");
        }
        let e = req(["1", "2", "3"], ["1", "2", "3"], ["0", "1", "0"]).unwrap_err();
        assert_eq!(e.field, "target.x");
        assert!(e.message.contains("no direction to look in"), "{}", e.message);
        let e = req(["0", "5", "0"], ["0", "0", "0"], ["0", "2", "0"]).unwrap_err();
        assert_eq!(e.field, "up.x");
        assert!(e.message.contains("parallel to the direction of view"), "{}", e.message);
        let e = req(["0", "0", "5"], ["0", "0", "0"], ["0", "0", "0"]).unwrap_err();
        assert_eq!(e.field, "up.x");
    }
}
