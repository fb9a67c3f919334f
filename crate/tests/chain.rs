//! Chains (order, partial products), pasted matrices, inverses and the determinant.
mod support;

use glam::{DMat4, DVec3};
use serde_json::json;
use support::*;
use xform3d::base::matrix::rows;

test_everywhere! {
    fn a_pasted_matrix_in_any_format() {
        let d = compute(json!({ "operation": { "op": "matrix", "rows": [["1","0","0","0"],["0","1","0","0"],["0","0","1","0"],["0","0","0","1"]],
            "paste": "[0 -1 0; 1 0 0; 0 0 1]" }, "points": [["1", "0", "0"]] })).unwrap();
        assert_eq!(result_vector(&d, "point.1"), [0.0, 1.0, 0.0, 1.0]);
        assert!(d.steps[0].explanation.contains("MATLAB matrix (3×3)"), "{}", d.steps[0].explanation);
        assert_field_error(json!({ "operation": { "op": "matrix", "rows": [["1","0","0","0"],["0","1","0","0"],["0","0","1","0"],["0","0","0","1"]], "paste": "1 2\n3 4" } }), "paste", "2×2");
    }
}

fn m(rows: [[&str; 4]; 4]) -> serde_json::Value {
    json!({ "op": "matrix", "rows": rows })
}

test_everywhere! {
    fn the_first_item_acts_first_and_stands_rightmost() {
        let d = compute(json!({
            "operation": { "op": "chain", "items": [
                { "op": "translate", "d": ["1", "0", "0"] },
                { "op": "rotate", "axis": "z", "angle": "90" },
                { "op": "scale", "s": ["2", "2", "2"] }
            ]},
            "points": [["0", "0", "0"]]
        }))
        .unwrap();
        // Translate (1,0,0), then turn it to (0,1,0), then double: (0,2,0).
        assert_slice_close(&result_vector(&d, "point.1"), &[0.0, 2.0, 0.0, 1.0], 4.0 * EPS, "S·Rz·T·0");
        let want = DMat4::from_scale(DVec3::splat(2.0)) * DMat4::from_rotation_z(90f64.to_radians()) * DMat4::from_translation(DVec3::X);
        assert_rows_close(&result_rows(&d, "matrix"), &rows(&want), 4.0 * EPS, "M");
        assert_eq!(d.steps[0].symbolic.latex(), support::tex("M = M_{3}\\,M_{2}\\,M_{1}"));
        let partial_labels: Vec<&str> = support::step_with(&d, "partial.1").values.iter().map(|n| n.label.as_str()).collect();
        assert_eq!(partial_labels, ["M_{1}", "M_{2}M_{1}", "M_{3}M_{2}M_{1}"]);
        assert_eq!(support::step_with(&d, "det").title, "The determinant");
        assert_slice_close(&[scalar(support::step_value(&d, "det"))], &[8.0], 16.0 * EPS, "det = 2³");
    }
}

test_everywhere! {
    fn a_pasted_matrix_joins_a_chain() {
        let d = compute(json!({
            "operation": { "op": "chain", "items": [
                m([["0", "-1", "0", "0"], ["1", "0", "0", "0"], ["0", "0", "1", "0"], ["0", "0", "0", "1"]]),
                { "op": "translate", "d": ["0", "0", "5"] }
            ]},
            "points": [["1", "0", "0"]]
        }))
        .unwrap();
        assert_eq!(result_vector(&d, "point.1"), [0.0, 1.0, 5.0, 1.0]);
    }
}

test_everywhere! {
    fn errors_inside_a_chain_name_the_item() {
        assert_field_error(
            json!({ "operation": { "op": "chain", "items": [ { "op": "translate", "d": ["1", "0", "0"] }, { "op": "rotate", "axis": "x", "angle": "oops" } ] } }),
            "items.1.angle",
            "Transformation 2",
        );
        assert_field_error(json!({ "operation": { "op": "chain", "items": [] } }), "items", "empty");
        assert_field_error(
            json!({ "operation": { "op": "chain", "items": [ { "op": "chain", "items": [] } ] } }),
            "items.0",
            "cannot contain another chain",
        );
    }
}

test_everywhere! {
    fn a_rigid_inverse_uses_the_transpose() {
        let d = compute(json!({
            "operation": { "op": "inverse", "of": { "op": "pivot", "pivot": ["1", "2", "3"], "axis": ["1", "1", "0"], "angle": "40" } }
        }))
        .unwrap();
        assert!(d.steps.iter().any(|s| s.title == "A rigid motion: invert in closed form"));
        let inv = xform3d::base::matrix::from_rows(&result_rows(&d, "matrix"));
        let fwd = xform3d::transformations::pivot::product(DVec3::new(1.0, 1.0, 0.0).normalize(), DVec3::new(1.0, 2.0, 3.0), 40f64.to_radians());
        assert_rows_close(&rows(&(inv * fwd)), &rows(&DMat4::IDENTITY), 16.0 * EPS * 3.0, "M⁻¹·M");
        assert_rows_close(&rows(&inv), &rows(&fwd.inverse()), 16.0 * EPS * 3.0, "closed form vs glam's general inverse");
    }
}

test_everywhere! {
    fn a_general_inverse_and_a_singular_one() {
        let d = compute(json!({ "operation": { "op": "inverse", "of": { "op": "scale", "s": ["2", "4", "-8"], "fixed": ["1", "1", "1"] } } })).unwrap();
        assert!(d.steps.iter().any(|s| s.title == "The general inverse"));
        let inv = result_rows(&d, "matrix");
        assert_rows_close(&inv, &rows(&xform3d::transformations::scale::about_point(DVec3::new(0.5, 0.25, -0.125), DVec3::ONE)), 4.0 * EPS, "S⁻¹ about pf");
        assert_field_error(
            json!({ "operation": { "op": "inverse", "of": m([["1", "2", "3", "0"], ["2", "4", "6", "0"], ["0", "0", "1", "0"], ["0", "0", "0", "1"]]) } }),
            "of",
            "singular",
        );
        assert_field_error(json!({ "operation": { "op": "inverse", "of": { "op": "translate", "d": ["", "0", "0"] } } }), "of.d.x", "empty");
    }
}

test_everywhere! {
    fn the_determinant_tells_a_mirror() {
        let d = compute(json!({ "operation": { "op": "chain", "items": [ { "op": "scale", "s": ["-1", "1", "1"] } ] } })).unwrap();
        assert!(d.steps[2].explanation.contains("mirrors"));
    }
}

test_everywhere! {
    fn an_overflowing_result_is_an_error_not_infinity() {
        assert_field_error(
            json!({ "operation": { "op": "chain", "items": [ { "op": "scale", "s": ["1e200", "1", "1"] }, { "op": "scale", "s": ["1e200", "1", "1"] } ] } }),
            "result",
            "too large",
        );
        assert_field_error(
            json!({ "operation": { "op": "scale", "s": ["1e300", "1", "1"] }, "points": [["1e10", "0", "0"]] }),
            "result",
            "transformed point",
        );
    }
}

test_everywhere! {
    fn requests_are_read_by_their_tag_and_nested_operations_too() {
        // The page writes { op, ...fields }; nested operations (chain items, an inverse's
        // operand) are read the same way, from the same object.
        let d = compute(json!({
            "operation": { "op": "inverse", "of": { "op": "chain", "items": [
                { "op": "translate", "d": ["1", "2", "3"] },
                { "op": "rotate", "axis": "z", "angle": "90" }
            ] } }
        }))
        .unwrap();
        assert!(!d.results.is_empty());
        // The tag need not come first (the core's reader looks it up; serde's needed it first).
        let first = compute(json!({ "operation": { "op": "translate", "d": ["1", "2", "3"] } })).unwrap();
        let later = compute(json!({ "operation": { "d": ["1", "2", "3"], "op": "translate" } })).unwrap();
        assert_eq!(first, later);
        // Unknown or missing: refused with a message that names what is wrong, never a panic.
        let unknown: Result<xform3d::operation::Request, _> = support::read(json!({
            "operation": { "op": "teleport" }
        }));
        let e = unknown.unwrap_err();
        assert_eq!(e.field, "request");
        assert!(e.to_string().contains("unknown variant `teleport`, expected one of `translate`"), "{e}");
        let missing: Result<xform3d::operation::Request, _> = support::read(json!({
            "operation": { "op": "rotate", "axis": "z" }
        }));
        let e = missing.unwrap_err().to_string();
        assert!(e.contains("operation: rotate: missing field `angle`"), "{e}");
        let nested: Result<xform3d::operation::Request, _> = support::read(json!({
            "operation": { "op": "chain", "items": [{ "op": "translate", "d": ["1", "2"] }] }
        }));
        let e = nested.unwrap_err().to_string();
        assert!(e.contains("items: 0: translate: d: invalid length 2, expected 3 entries"), "{e}");
        let check: Result<xform3d::checker::CheckRequest, _> = support::read(json!({
            "answer": "1", "half": "transform"
        }));
        assert!(check.unwrap_err().to_string().contains("missing field `request`"));
        let check: Result<xform3d::checker::CheckRequest, _> = support::read(json!({
            "answer": "1", "request": { "operation": { "op": "rotate", "axis": "z", "angle": "30" } }, "half": "transform"
        }));
        assert!(check.is_ok());
    }
}

test_everywhere! {
    fn singular_or_not_is_judged_whatever_the_scale() {
        // c·I inverts to I/c for every c whose inverse f64 holds: the verdict does not depend on
        // det M, which overflows (1e600) or underflows (1e-330) here.
        for c in [1e200, 1e-110, 1e-150, 3e100] {
            let e = format!("{c:e}");
            let d = compute(json!({ "operation": { "op": "inverse", "of": { "op": "scale", "s": [e, e, e] } } })).unwrap();
            let inv = result_rows(&d, "matrix");
            let mut want = [[0.0_f64; 4]; 4];
            for (i, row) in want.iter_mut().enumerate() {
                row[i] = if i < 3 { 1.0 / c } else { 1.0 };
            }
            for i in 0..4 {
                for j in 0..4 {
                    let tol = 2.0 * EPS * want[i][j].abs();
                    assert!((inv[i][j] - want[i][j]).abs() <= tol, "{c}: ({i}, {j}) = {} not {}", inv[i][j], want[i][j]);
                }
            }
            // Its determinant beyond f64 is written as a power of ten, with its sign.
            let det = d.steps.iter().find(|s| s.title == "The determinant").unwrap();
            assert!(!det.explanation.contains("flattens"), "{c}: {}", det.explanation);
        }
        // A short row is no flat one (diag(1, 1, 1e-20) inverts to diag(1, 1, 1e20)); a row
        // that nearly lies in the others' plane is, though det M = 1e-20 is no smaller.
        let d = compute(json!({ "operation": { "op": "inverse", "of": { "op": "scale", "s": ["1", "1", "1e-20"] } } })).unwrap();
        assert_eq!(result_rows(&d, "matrix")[2][2], 1e20);
        assert_field_error(
            json!({ "operation": { "op": "inverse", "of": m([["1", "0", "0", "0"], ["0", "1", "0", "0"], ["1", "1", "1e-20", "0"], ["0", "0", "0", "1"]]) } }),
            "of",
            "singular (det M = 1e−20)",
        );
        assert_field_error(
            json!({ "operation": { "op": "inverse", "of": m([["1e-200", "2e-200", "3e-200", "0"], ["2e-200", "4e-200", "6e-200", "0"], ["0", "0", "1e-200", "0"], ["0", "0", "0", "1"]]) } }),
            "of",
            "singular",
        );
        // A general matrix and its scaled copy: the same inverse, scaled back.
        let general = [["2", "1", "0", "1"], ["0", "3", "1", "2"], ["1", "0", "4", "3"], ["0", "0", "0", "1"]];
        let d = compute(json!({ "operation": { "op": "inverse", "of": m(general) } })).unwrap();
        let inv = xform3d::base::matrix::from_rows(&result_rows(&d, "matrix"));
        let m0 = glam::DMat4::from_cols_array_2d(&[[2.0, 0.0, 1.0, 0.0], [1.0, 3.0, 0.0, 0.0], [0.0, 1.0, 4.0, 0.0], [1.0, 2.0, 3.0, 1.0]]);
        assert_rows_close(&rows(&(inv * m0)), &rows(&glam::DMat4::IDENTITY), 8.0 * EPS, "M⁻¹M");
    }
}
