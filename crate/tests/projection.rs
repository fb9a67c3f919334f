//! The projection matrices (`transformations::view::Projection`: perspective from the field of
//! view, from the near plane's edges, and orthographic; depth in [−1, 1] or [0, 1]) against mpmath
//! at 50 digits (tests/reference/projection.json, make_projection_vectors.py), and by an
//! independent check: the eight corners of the view volume, through the matrix and the divide by
//! w, land on the corners of clip space.
mod support;

use glam::{DVec3, DVec4};
use serde::Deserialize;
use serde_json::json;
use support::*;

const VECTORS: &str = include_str!("../../tests/reference/projection.json");

#[derive(Deserialize)]
struct Vectors {
    cases: Vec<Case>,
}
#[derive(Deserialize)]
struct Case {
    kind: String,
    #[serde(default)]
    left: f64,
    #[serde(default)]
    right: f64,
    #[serde(default)]
    bottom: f64,
    #[serde(default)]
    top: f64,
    #[serde(default)]
    fov_deg: f64,
    #[serde(default)]
    aspect: f64,
    near: f64,
    far: f64,
    depth: String,
    rows: [[f64; 4]; 4],
}

/// The request the page sends for a case (numbers written in full: Rust's shortest round trip).
fn request(c: &Case) -> serde_json::Value {
    let t = |x: f64| x.to_string();
    json!({ "operation": {
        "op": "projection", "kind": c.kind, "fov": t(c.fov_deg), "aspect": t(c.aspect),
        "left": t(c.left), "right": t(c.right), "bottom": t(c.bottom), "top": t(c.top),
        "near": t(c.near), "far": t(c.far), "depth": c.depth,
    }, "points": [["0", "0", "0"]] })
}

test_everywhere! {
    fn projection_matrices_match_mpmath_and_map_the_view_volume_onto_clip_space() {
        let v: Vectors = serde_json::from_str(VECTORS).unwrap();
        assert!(v.cases.len() >= 90);
        let mut worst = 0.0_f64;
        for c in &v.cases {
            let d = compute(request(c)).unwrap_or_else(|e| panic!("{}: {e}", c.kind));
            let got = result_rows(&d, "matrix");
            // The inputs are exact; the differences r − l, t − b, f − n lose digits by the
            // ratio of their terms to their result, and tan(θ/2) by θ/sin θ: 16 ε of that, on
            // each entry's size.
            let spread = |a: f64, b: f64| (a.abs() + b.abs()) / (a - b).abs();
            let (l, r, b, t) = if c.kind == "perspective" {
                let t = c.near * (c.fov_deg.to_radians() / 2.0).tan();
                (-t * c.aspect, t * c.aspect, -t, t)
            } else {
                (c.left, c.right, c.bottom, c.top)
            };
            let theta = c.fov_deg.to_radians();
            let tan = if c.kind == "perspective" { theta / theta.sin() } else { 1.0 };
            let kappa = spread(r, l).max(spread(t, b)).max(spread(c.far, c.near)).max(tan).max(1.0);
            for i in 0..4 {
                for j in 0..4 {
                    let tol = 16.0 * EPS * kappa * c.rows[i][j].abs().max(1.0);
                    let gap = (got[i][j] - c.rows[i][j]).abs();
                    assert!(gap <= tol, "{} {:?}: [{i}][{j}] = {}, mpmath {} ({gap:e} > {tol:e})", c.kind, c.depth, got[i][j], c.rows[i][j]);
                    worst = worst.max(gap / tol);
                }
            }
            // Independent: the corners of the view volume go to the corners of clip space.
            let m = xform3d::base::matrix::from_rows(&got);
            let z_near = if c.depth == "zero" { 0.0 } else { -1.0 };
            for (k, z) in [(c.near, z_near), (c.far, 1.0)] {
                // A perspective's far corners are the near ones scaled by far / near.
                let s = if c.kind == "orthographic" { 1.0 } else { k / c.near };
                for (x, nx) in [(l, -1.0), (r, 1.0)] {
                    for (y, ny) in [(b, -1.0), (t, 1.0)] {
                        let p = m * DVec4::new(x * s, y * s, -k, 1.0);
                        let ndc = p.truncate() / p.w;
                        let gap = (ndc - DVec3::new(nx, ny, z)).abs().max_element();
                        assert!(gap <= 64.0 * EPS * kappa, "{} {:?}: corner ({x}, {y}, {}) → {ndc:?}", c.kind, c.depth, -k);
                    }
                }
            }
        }
        println!("projection: {} matrices, worst {:.3} of the tolerance", v.cases.len(), worst);
    }
}

test_everywhere! {
    fn the_projection_panel_divides_by_w_and_refuses_what_is_no_view_volume() {
        let req = |op: serde_json::Value| compute(json!({ "operation": op, "points": [["1", "1", "-1"]] }));
        let d = req(json!({ "op": "projection", "kind": "perspective", "fov": "90", "aspect": "1", "near": "1", "far": "10", "depth": "minus_one" })).unwrap();
        let p = result_rows(&d, "matrix");
        assert_eq!(p[3], [0.0, 0.0, -1.0, 0.0]);
        assert!((p[2][2] + 11.0 / 9.0).abs() <= 2.0 * EPS && (p[2][3] + 20.0 / 9.0).abs() <= 4.0 * EPS);
        assert!(d.steps.iter().any(|s| s.title.contains("divided by w")));
        assert!(d.conventions.iter().any(|c| c.contains("[−1, 1]")));
        for (op, field) in [
            (json!({ "op": "projection", "kind": "perspective", "fov": "90", "aspect": "1", "near": "0", "far": "10" }), "near"),
            (json!({ "op": "projection", "kind": "perspective", "fov": "180", "aspect": "1", "near": "1", "far": "10" }), "fov"),
            (json!({ "op": "projection", "kind": "perspective", "fov": "60", "aspect": "-1", "near": "1", "far": "10" }), "aspect"),
            (json!({ "op": "projection", "kind": "frustum", "left": "1", "right": "1", "bottom": "-1", "top": "1", "near": "1", "far": "10" }), "right"),
            (json!({ "op": "projection", "kind": "orthographic", "left": "-1", "right": "1", "bottom": "-1", "top": "1", "near": "2", "far": "2" }), "far"),
        ] {
            assert_eq!(req(op).unwrap_err().field, field);
        }
        // An orthographic box may start behind the camera (near < 0).
        assert!(req(json!({ "op": "projection", "kind": "orthographic", "left": "-1", "right": "1", "bottom": "-1", "top": "1", "near": "-2", "far": "2" })).is_ok());
    }
}
