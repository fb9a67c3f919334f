//! The lecture's 7-matrix method against Rodrigues, glam and the quaternion route.
mod support;

use glam::{DMat4, DQuat, DVec3};
use serde_json::json;
use support::*;
use xform3d::base::matrix::{from_rows, rows};
use xform3d::rotations::arbitrary_axis::SevenMatrices;

/// Seven 4×4 products of entries ≤ 1 with translations up to |P| ≤ 10 against one Rodrigues
/// product: ~6 roundings per entry per factor; 64 ε·10 leaves margin (worst seen about 10 ε·10).
const SEVEN_TOL: f64 = 64.0 * EPS * 10.0;

fn independent(p1: DVec3, p2: DVec3, theta: f64) -> DMat4 {
    let axis = (p2 - p1).normalize();
    DMat4::from_translation(p1)
        * DMat4::from_quat(DQuat::from_axis_angle(axis, theta))
        * DMat4::from_translation(-p1)
}

test_everywhere! {
    fn seven_matrices_equal_the_quaternion_route_on_a_sweep() {
        let pts = [
            (DVec3::new(1.0, 2.0, 3.0), DVec3::new(4.0, 6.0, 8.0)),
            (DVec3::new(-1.0, 0.5, 2.0), DVec3::new(-1.0, 0.5, -7.0)),
            (DVec3::new(0.0, 0.0, 0.0), DVec3::new(0.0, -3.0, 0.0)),
            (DVec3::new(2.0, 1.0, 1.0), DVec3::new(-5.0, 1.0, 1.0)), // parallel to x: d = 0
            (DVec3::new(2.0, 1.0, 1.0), DVec3::new(9.0, 1.0, 1.0)),  // +x: d = 0
        ];
        for (p1, p2) in pts {
            for k in -12..=12 {
                let theta = (30.0 * k as f64).to_radians();
                let sm = SevenMatrices::new(p1, p2, theta).unwrap();
                assert_rows_close(&rows(&sm.matrix()), &rows(&independent(p1, p2, theta)), SEVEN_TOL, "7-matrix vs quaternion");
            }
        }
    }
}

test_everywhere! {
    fn the_alignment_takes_v_onto_z() {
        let sm = SevenMatrices::new(DVec3::new(1.0, 2.0, 3.0), DVec3::new(2.0, 4.0, 5.0), 0.3).unwrap();
        let aligned = from_rows(&sm.factors[4]) * from_rows(&sm.factors[5]);
        assert_slice_close(&aligned.transform_vector3(sm.v).to_array(), &[0.0, 0.0, 1.0], 4.0 * EPS, "Ry·Rx·v = z");
        // The slide's Ry: cos θy = d, sin θy = −αx.
        assert_eq!(sm.y_turn, (sm.d, -sm.v.x));
        assert_eq!(sm.x_turn, (sm.v.z / sm.d, sm.v.y / sm.d));
    }
}

test_everywhere! {
    fn the_seven_matrix_steps_have_every_factor_and_partial_product() {
        let d = compute(json!({ "operation": { "op": "arbitrary_axis", "p1": ["1", "2", "3"], "p2": ["2", "4", "5"], "angle": "60" } })).unwrap();
        let titles: Vec<&str> = d.steps.iter().map(|s| s.title.text()).collect();
        assert_eq!(titles, [
            "The axis vector u = P2 − P1",
            "Normalise: v and its direction cosines",
            "d, the length of v's projection on the yz-plane",
            "Rx(θx): turn v about x into the xz-plane",
            "Ry(θy): turn v about y onto the z axis",
            "Rz(θ): the rotation itself, about the aligned axis",
            "Undo the alignment and the translation",
            "Multiply the seven matrices, right to left",
            "Check against Rodrigues' formula",
        ]);
        // u = (1, 2, 2), |u| = 3, v = (1/3, 2/3, 2/3), d = √(8)/3.
        assert_slice_close(&[scalar(step_value(&d, "u_norm"))], &[3.0], 0.0, "|u|");
        assert_slice_close(&[scalar(step_value(&d, "d"))], &[8f64.sqrt() / 3.0], 2.0 * EPS, "d");
        // θx = atan2(αy, αz) = 45°, θy = atan2(−αx, d) = −19.47°.
        assert_slice_close(&[scalar(step_value(&d, "theta_x")).to_degrees()], &[45.0], 1e-13, "θx");
        assert_slice_close(&[scalar(step_value(&d, "theta_y")).to_degrees()], &[-(1.0f64 / 8f64.sqrt()).atan().to_degrees()], 1e-13, "θy");
        assert!(d.steps[4].explanation.contains("sin θy = −αx"));
        let products = support::step_with(&d, "partial.7");
        assert_eq!(products.values.iter().filter(|n| n.key.starts_with("partial.")).count(), 7, "seven partial products");
        assert_eq!(products.values.iter().find(|n| n.key == "partial.7").unwrap().label, "T(P_0)R_x(-\\theta_x)R_y(-\\theta_y)R_z(\\theta)R_y(\\theta_y)R_x(\\theta_x)T(-P_0)");
        assert!(scalar(step_value(&d, "rodrigues_gap")) <= SEVEN_TOL);
    }
}

test_everywhere! {
    fn the_d_zero_branch_is_explained_not_divided_by_zero() {
        let d = compute(json!({ "operation": { "op": "arbitrary_axis", "p1": ["0", "1", "1"], "p2": ["5", "1", "1"], "angle": "90" }, "points": [["0", "2", "1"]] })).unwrap();
        assert_eq!(d.steps[3].title, "Rx(θx): not needed, the axis is the x axis");
        assert!(d.steps[3].explanation.contains("identity"));
        // Rotating (0, 2, 1) by 90° about the line y = 1, z = 1 (direction +x): (0, 1, 2).
        assert_slice_close(&result_vector(&d, "point.1"), &[0.0, 1.0, 2.0, 1.0], 8.0 * EPS, "p'");
        assert!(result_rows(&d, "matrix").iter().flatten().all(|e| e.is_finite()));
    }
}

test_everywhere! {
    fn coincident_points_are_refused_in_the_students_words() {
        assert_field_error(
            json!({ "operation": { "op": "arbitrary_axis", "p1": ["1", "2", "3"], "p2": ["1", "2", "3"], "angle": "30" } }),
            "p2",
            "P1 and P2 are the same point, so they define no axis",
        );
        assert_field_error(
            json!({ "operation": { "op": "arbitrary_axis", "p1": ["-1e308", "0", "0"], "p2": ["1e308", "0", "0"], "angle": "30" } }),
            "p2.x",
            "too large",
        );
    }
}

test_everywhere! {
    fn a_tiny_d_does_not_underflow_and_the_text_follows_the_branch_taken() {
        // Issue "Edges" 2: d = √(αy² + αz²) underflowed for 1e-162 < d < 1.5e-154, so
        // P2 = (1, 1e-160, 0), θ = 90° gave entries ±1.000011. The axis is x to 1e-160, so M is
        // Rx(90°) to within rounding (closed form: entries 0, ±1; cos 90° = 6.1e-17 in f64).
        for tiny in [1e-160, 1e-155, 1e-200, 1e-300, 5e-324] {
            let sm = SevenMatrices::new(DVec3::ZERO, DVec3::new(1.0, tiny, 0.0), 90f64.to_radians()).unwrap();
            assert_eq!(sm.d, tiny, "d for αy = {tiny:e}");
            let rx90 = [[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, -1.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]];
            // Seven products of exact 0/±1 entries and cos 90° = 6.1e-17: a few ε.
            assert_rows_close(&rows(&sm.matrix()), &rx90, 4.0 * EPS, "7-matrix, d tiny");
            let quat = independent(DVec3::ZERO, DVec3::new(1.0, tiny, 0.0), 90f64.to_radians());
            assert_rows_close(&rows(&sm.matrix()), &rows(&quat), 4.0 * EPS, "7-matrix vs quaternion, d tiny");
        }
        // The step shows d as it is (scientific notation, never "0") and says the x-turn is made.
        for (y, shown) in [("1e-160", "1 \\times 10^{-160}"), ("1e-13", "1 \\times 10^{-13}")] {
            let d = compute(json!({ "operation": { "op": "arbitrary_axis", "p1": ["0", "0", "0"], "p2": ["1", y, "0"], "angle": "90" } })).unwrap();
            let step = support::step_with(&d, "d");
            assert!(step.numeric.latex().ends_with(&support::tex(&format!("= {shown}"))), "{y}: {}", step.numeric.latex());
            let rx = support::step_with(&d, "theta_x");
            assert!(rx.title.contains("turn v about x"), "{y}: {}", rx.title);
            assert!(rx.explanation.contains("tiny but not 0"), "{y}: {}", rx.explanation);
        }
        // d = 0 exactly takes the other branch and says so.
        let d = compute(json!({ "operation": { "op": "arbitrary_axis", "p1": ["0", "0", "0"], "p2": ["1", "0", "0"], "angle": "90" } })).unwrap();
        assert!(support::step_with(&d, "theta_x").title.starts_with("Rx(θx): not needed"));
    }
}

test_everywhere! {
    fn the_values_the_page_draws_carry_stable_keys_not_labels() {
        // The 3D view draws the axis line from P0 along u and the transformed points: it finds
        // them by key (the labels are for display and may change).
        let d = compute(json!({
            "operation": { "op": "arbitrary_axis", "p1": ["1", "2", "3"], "p2": ["2", "4", "5"], "angle": "60" },
            "points": [["1", "0", "0"], ["0", "1", "0"]]
        }))
        .unwrap();
        let keyed = |key: &str| d.steps.iter().flat_map(|s| &s.values).find(|n| n.key == key).map(|n| n.value.clone());
        match (keyed("p0"), keyed("axis")) {
            (Some(xform3d::steps::Value::Vector { values: p0, .. }), Some(xform3d::steps::Value::Vector { values: u, .. })) => {
                assert_eq!(p0, vec![1.0, 2.0, 3.0]);
                assert_eq!(u, vec![1.0, 2.0, 2.0]);
            }
            other => panic!("p0 and axis not found by key: {other:?}"),
        }
        let points: Vec<&str> = d.results.iter().map(|r| r.key.as_str()).filter(|k| k.starts_with("point.")).collect();
        assert_eq!(points, ["point.1", "point.2"]);
    }
}
