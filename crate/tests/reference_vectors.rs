//! The transform engine against independent oracles: scipy's Rotation.from_euler for all 24
//! Euler conventions, and mpmath (50 digits, correctly rounded to f64) for the 7-matrix method,
//! the pivot and the shear. Vectors and their generator: tests/reference/.
mod support;

use serde::Deserialize;
use serde_json::json;
use support::*;

const VECTORS: &str = include_str!("../../tests/reference/transforms.json");

#[derive(Deserialize)]
struct Vectors {
    euler: Vec<EulerCase>,
    arbitrary_axis: Vec<AxisCase>,
    pivot: Vec<PivotCase>,
    shear: Vec<ShearCase>,
}

#[derive(Deserialize)]
struct EulerCase {
    sequence: String,
    angles_deg: [String; 3],
    matrix: [[f64; 4]; 4],
}

#[derive(Deserialize)]
struct AxisCase {
    p1: [String; 3],
    p2: [String; 3],
    angle_deg: String,
    matrix: [[f64; 4]; 4],
}

#[derive(Deserialize)]
struct PivotCase {
    pivot: [String; 3],
    axis: [String; 3],
    angle_deg: String,
    matrix: [[f64; 4]; 4],
}

#[derive(Deserialize)]
struct ShearCase {
    angle_deg: String,
    cot: f64,
}

fn vectors() -> Vectors {
    serde_json::from_str(VECTORS).expect("tests/reference/transforms.json parses")
}

test_everywhere! {
    fn euler_matches_scipy_for_all_24_conventions() {
        let v = vectors();
        assert_eq!(v.euler.len(), 24 * 7);
        for case in &v.euler {
            let d = compute(json!({ "operation": { "op": "euler", "sequence": case.sequence, "angles": case.angles_deg } })).unwrap();
            // scipy goes through a quaternion, we multiply three matrices: each entry has a few
            // ulps of error on either side; 8 ε covers both.
            assert_rows_close(&result_rows(&d, "matrix"), &case.matrix, 8.0 * EPS, &format!("{} {:?}", case.sequence, case.angles_deg));
        }
    }
}

test_everywhere! {
    fn seven_matrix_method_matches_mpmath() {
        for case in &vectors().arbitrary_axis {
            let d = compute(json!({ "operation": { "op": "arbitrary_axis", "p1": case.p1, "p2": case.p2, "angle": case.angle_deg } })).unwrap();
            // Seven factors against a correctly rounded value; translations up to |P| ≤ 10 carry
            // ~10× the absolute error of the rotation part: 32 ε·10.
            assert_rows_close(&result_rows(&d, "matrix"), &case.matrix, 32.0 * EPS * 10.0, &format!("{:?} {:?} {}", case.p1, case.p2, case.angle_deg));
        }
    }
}

test_everywhere! {
    fn pivot_matches_mpmath() {
        for case in &vectors().pivot {
            let d = compute(json!({ "operation": { "op": "pivot", "pivot": case.pivot, "axis": case.axis, "angle": case.angle_deg } })).unwrap();
            assert_rows_close(&result_rows(&d, "matrix"), &case.matrix, 16.0 * EPS * 10.0, &format!("{:?} {:?}", case.pivot, case.axis));
        }
    }
}

test_everywhere! {
    fn shear_cot_matches_mpmath() {
        for case in &vectors().shear {
            let d = compute(json!({ "operation": { "op": "shear", "plane": "xy", "value": case.angle_deg } })).unwrap();
            let k = result_rows(&d, "matrix")[0][1];
            // cos/sin: two correctly rounded values and one division, plus the degree→radian
            // rounding amplified by 1/sin²θ (≤ 3300 at 1°): relative 4 ε·(1 + 1/sin²θ).
            let sin = case.angle_deg.parse::<f64>().unwrap().to_radians().sin();
            let tol = 4.0 * EPS * (1.0 + 1.0 / (sin * sin)) * case.cot.abs().max(1.0);
            assert!((k - case.cot).abs() <= tol, "θ = {}: {k} vs {} (tolerance {tol:e})", case.angle_deg, case.cot);
        }
    }
}
