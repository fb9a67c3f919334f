//! Typed numbers and expressions: values, units, precedence, errors with their column, bounds.
mod support;

use serde_json::json;
use support::*;
use xform3d::expression::evaluate;

fn value(s: &str) -> f64 {
    evaluate(s)
        .unwrap_or_else(|e| panic!("{s}: {} at column {}", e.message, e.column))
        .value
}

fn error(s: &str) -> (String, usize) {
    let e = evaluate(s).expect_err(s);
    (e.message, e.column)
}

test_everywhere! {
    fn numbers_constants_and_functions() {
        let table: [(&str, f64); 24] = [
            ("30", 30.0), ("-1.5", -1.5), ("2e-3", 2e-3), ("1.5E+2", 150.0), (".5", 0.5),
            ("pi/6", std::f64::consts::FRAC_PI_6), ("π", std::f64::consts::PI), ("e", std::f64::consts::E),
            ("sqrt(3)/2", 3f64.sqrt() / 2.0), ("√2", 2f64.sqrt()), ("√(2)·√2", 2f64.sqrt() * 2f64.sqrt()),
            ("2^10", 1024.0), ("2^3^2", 512.0), ("-2^2", -4.0), ("2^-1", 0.5), ("(1+2)*3", 9.0),
            ("1 + 2 × 3", 7.0), ("7 ÷ 2", 3.5), ("2pi", 2.0 * std::f64::consts::PI), ("3(1 − 2)", -3.0),
            ("atan2(1, 1)", std::f64::consts::FRAC_PI_4), ("cot(pi/4)", 1.0 / (std::f64::consts::FRAC_PI_4).tan()),
            ("abs(-3) + ln(e)", 4.0), ("−4", -4.0),
        ];
        for (s, want) in table {
            assert!((value(s) - want).abs() <= 4.0 * EPS * want.abs().max(1.0), "{s} = {} not {want}", value(s));
        }
    }
}

test_everywhere! {
    fn degrees_and_radians_units() {
        assert_eq!(value("30°"), 30f64.to_radians());
        assert_eq!(value("30 deg"), 30f64.to_radians());
        assert!((value("sin(30°)") - 0.5).abs() <= EPS);
        assert!(evaluate("90°").unwrap().explicit_angle);
        assert!(evaluate("pi/2 rad").unwrap().explicit_angle);
        assert!(!evaluate("pi/2").unwrap().explicit_angle);
        // In a degree field, an explicit unit overrides the default.
        let deg = compute(json!({ "operation": { "op": "rotate", "axis": "z", "angle": "pi/2 rad" }, "points": [["1", "0", "0"]] })).unwrap();
        assert_slice_close(&result_vector(&deg, "p'_{1}"), &[0.0, 1.0, 0.0, 1.0], 2.0 * EPS, "π/2 rad in a degree field");
        let rad = compute(json!({ "operation": { "op": "rotate", "axis": "z", "angle": "90°" }, "options": { "angle_unit": "rad" }, "points": [["1", "0", "0"]] })).unwrap();
        assert_slice_close(&result_vector(&rad, "p'_{1}"), &[0.0, 1.0, 0.0, 1.0], 2.0 * EPS, "90° in a radian field");
        let plain = compute(json!({ "operation": { "op": "rotate", "axis": "z", "angle": "45 + 45" }, "points": [["1", "0", "0"]] })).unwrap();
        assert_slice_close(&result_vector(&plain, "p'_{1}"), &[0.0, 1.0, 0.0, 1.0], 2.0 * EPS, "45 + 45 degrees");
    }
}

test_everywhere! {
    fn errors_point_at_the_column() {
        assert_eq!(error("(1 + 2))"), ("unexpected “)”".into(), 8));
        assert_eq!(error("2 * (3 + 4"), ("expected “)” but found the end".into(), 11));
        assert_eq!(error("1 +"), ("the expression ends too soon".into(), 4));
        assert_eq!(error("foo(2)").1, 1);
        assert!(error("foo(2)").0.contains("not a known name"));
        assert_eq!(error("1 / 0"), ("division by zero".into(), 5));
        assert_eq!(error("sqrt(-1)").1, 1);
        assert_eq!(error("2 # 3"), ("unexpected “#”".into(), 3));
        assert_eq!(error("1 2").0, "unexpected the number 2");
        assert!(error("1e999").0.contains("too large"));
        assert!(error("asin(2)").0.contains("between −1 and 1"));
        assert!(error("atan2(1)").0.contains("“,”"));
    }
}

test_everywhere! {
    fn the_work_is_bounded() {
        let deep = format!("{}1{}", "(".repeat(10_000), ")".repeat(10_000));
        assert!(error(&deep).0.contains("longer than"));
        let nested = format!("{}1{}", "(".repeat(100), ")".repeat(100));
        assert!(error(&nested).0.contains("nested levels"));
        assert!(error(&"-".repeat(200)).0.contains("nested levels"));
        assert!(error(&"√".repeat(200)).0.contains("nested levels"));
        let huge = "9".repeat(10_000_000);
        assert!(error(&huge).0.contains("longer than"));
        let fifty = format!("{}1{}", "(".repeat(50), ")".repeat(50));
        assert_eq!(value(&fifty), 1.0);
    }
}

test_everywhere! {
    fn field_errors_keep_the_students_words() {
        assert_field_error(json!({ "operation": { "op": "translate", "d": ["2 * (3", "0", "0"] } }), "d.x", "at column 7");
        assert_field_error(json!({ "operation": { "op": "translate", "d": ["1", "sqrt(-4)", "0"] } }), "d.y", "not real");
    }
}
