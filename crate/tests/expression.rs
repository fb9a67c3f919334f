//! Typed numbers and expressions: values, units, precedence, errors with their column, bounds.
mod support;

use serde_json::json;
use support::*;
use xform3d::base::units::AngleUnit;
use xform3d::text::expression::evaluate;

/// The value in radian mode (where trigonometric functions take and give radians).
fn value(s: &str) -> f64 {
    value_in(s, AngleUnit::Rad)
}

fn value_in(s: &str, unit: AngleUnit) -> f64 {
    evaluate(s, unit)
        .unwrap_or_else(|e| panic!("{s}: {} at column {}", e.message, e.column))
        .value
}

fn error(s: &str) -> (String, usize) {
    let e = evaluate(s, AngleUnit::Rad).expect_err(s);
    (e.message.to_string(), e.column)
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
        assert!(!evaluate("90°", AngleUnit::Rad).unwrap().plain);
        assert!(evaluate("-1.5e3", AngleUnit::Rad).unwrap().plain);
        assert!(evaluate("−2", AngleUnit::Deg).unwrap().plain);
        assert!(!evaluate("2 + 1", AngleUnit::Deg).unwrap().plain);
        // In a degree field, an explicit unit overrides the default.
        let deg = compute(json!({ "operation": { "op": "rotate", "axis": "z", "angle": "pi/2 rad" }, "points": [["1", "0", "0"]] })).unwrap();
        assert_slice_close(&result_vector(&deg, "point.1"), &[0.0, 1.0, 0.0, 1.0], 2.0 * EPS, "π/2 rad in a degree field");
        let rad = compute(json!({ "operation": { "op": "rotate", "axis": "z", "angle": "90°" }, "options": { "angle_unit": "rad" }, "points": [["1", "0", "0"]] })).unwrap();
        assert_slice_close(&result_vector(&rad, "point.1"), &[0.0, 1.0, 0.0, 1.0], 2.0 * EPS, "90° in a radian field");
        let plain = compute(json!({ "operation": { "op": "rotate", "axis": "z", "angle": "45 + 45" }, "points": [["1", "0", "0"]] })).unwrap();
        assert_slice_close(&result_vector(&plain, "point.1"), &[0.0, 1.0, 0.0, 1.0], 2.0 * EPS, "45 + 45 degrees");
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
        // One unit per value: 30°° is refused at its second °, not read as 30°.
        assert_eq!(
            error("30°°"),
            ("“°” follows another unit: an angle has one unit (30°, not 30°°)".into(), 4)
        );
        assert!(error("30° rad").0.contains("follows another unit"));
        assert!(evaluate("30° + 15°", AngleUnit::Deg).is_ok());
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

test_everywhere! {
    fn degree_mode_reads_angles_as_a_calculator_in_deg_mode() {
        let deg = |s: &str| value_in(s, AngleUnit::Deg);
        // Trigonometric functions take degrees; inverse ones give degrees (issue "Homework flow", 1).
        assert!((deg("sin(30)") - 0.5).abs() <= EPS);
        assert!((deg("cos(60)") - 0.5).abs() <= 2.0 * EPS);
        assert!((deg("tan(45)") - 1.0).abs() <= 2.0 * EPS);
        assert!((deg("cot(45)") - 1.0).abs() <= 2.0 * EPS);
        assert!((deg("sec(60)") - 2.0).abs() <= 4.0 * EPS);
        assert!((deg("csc(30)") - 2.0).abs() <= 4.0 * EPS);
        assert!((deg("asin(0.5)") - 30.0).abs() <= 30.0 * 2.0 * EPS);
        assert!((deg("acos(0.5)") - 60.0).abs() <= 60.0 * 2.0 * EPS);
        assert!((deg("atan(1)") - 45.0).abs() <= 45.0 * EPS);
        assert!((deg("atan2(1, 1)") - 45.0).abs() <= 45.0 * EPS);
        // Whole quarter turns are exact: no 6.1e-17 for cos 90°.
        assert_eq!(deg("cos(90)"), 0.0);
        assert_eq!(deg("sin(-270)"), 1.0);
        assert_eq!(deg("cos(180)"), -1.0);
        assert!(evaluate("tan(90)", AngleUnit::Deg).unwrap_err().message.contains("undefined"));
        // A unit written after a value overrides the mode; the value is in the mode's unit.
        assert!((deg("sin(pi/6 rad)") - 0.5).abs() <= EPS);
        assert!((deg("pi/6 rad") - 30.0).abs() <= 30.0 * 2.0 * EPS);
        assert_eq!(deg("30°"), 30.0);
        assert!((value("30°") - 30f64.to_radians()).abs() <= EPS);
        assert!((value("sin(30°)") - 0.5).abs() <= EPS);
        assert!((value("asin(0.5)") - std::f64::consts::FRAC_PI_6).abs() <= EPS);
        // π is a number, not an angle unit: in degree mode pi/6 is 0.5236 (degrees, if an angle).
        assert!((deg("pi/6") - std::f64::consts::FRAC_PI_6).abs() <= EPS);
        // But sin(pi/6) in degree mode would be sin 0.52°, almost surely a slip: refused, with
        // both ways out; with a unit it is read.
        let e = evaluate("2·cos(pi/6)", AngleUnit::Deg).unwrap_err();
        assert!(e.message.contains("cos(pi/6 rad)") && e.message.contains("cos(30)"), "{}", e.message);
        assert_eq!(e.column, 3);
        assert!((value("cos(pi/3)") - 0.5).abs() <= 2.0 * EPS);
    }
}

test_everywhere! {
    fn degree_mode_holds_wherever_an_expression_is_read() {
        // An angle field: asin(0.5) is 30°, so Rz(asin(0.5)) turns x to (cos 30°, sin 30°).
        let d = compute(json!({ "operation": { "op": "rotate", "axis": "z", "angle": "asin(0.5)" }, "points": [["1", "0", "0"]] })).unwrap();
        assert_slice_close(&result_vector(&d, "point.1"), &[3f64.sqrt() / 2.0, 0.5, 0.0, 1.0], 2.0 * EPS, "θ = asin(0.5)");
        assert_eq!(d.readings.len(), 1);
        assert_eq!(d.readings[0].field, "angle");
        assert_eq!(d.readings[0].shown, "= 30°");
        // The README's atan2(1, 1) is 45°.
        let d = compute(json!({ "operation": { "op": "rotate", "axis": "z", "angle": "atan2(1, 1)" } })).unwrap();
        assert_eq!(d.readings[0].shown, "= 45°");
        // A matrix cell: cos(30) is cos 30°.
        let mut rows = vec![vec!["1".to_string(), "0".into(), "0".into(), "0".into()]; 4];
        for (i, r) in rows.iter_mut().enumerate() {
            for (j, c) in r.iter_mut().enumerate() {
                *c = if i == j { "1".into() } else { "0".into() };
            }
        }
        rows[0][0] = "cos(30)".into();
        rows[0][1] = "-sin(30)".into();
        let d = compute(json!({ "operation": { "op": "matrix", "rows": rows } })).unwrap();
        let m = result_rows(&d, "matrix");
        assert!((m[0][0] - 3f64.sqrt() / 2.0).abs() <= EPS && (m[0][1] + 0.5).abs() <= EPS, "{m:?}");
        assert_eq!(d.readings.iter().map(|r| r.field.as_str()).collect::<Vec<_>>(), ["rows.0.0", "rows.0.1"]);
        // In radian mode the same cell is cos(30 rad).
        let d = compute(json!({ "operation": { "op": "matrix", "rows": rows }, "options": { "angle_unit": "rad" } })).unwrap();
        assert!((result_rows(&d, "matrix")[0][0] - 30f64.cos()).abs() <= EPS);
        // Pasted text.
        let d = compute(json!({ "operation": { "op": "matrix", "rows": rows, "paste": "[[cos(90), -sin(90), 0], [sin(90), cos(90), 0], [0, 0, 1]]" } })).unwrap();
        assert_eq!(result_rows(&d, "matrix")[0][1], -1.0);
        // The items of a chain name their own fields.
        let d = compute(json!({ "operation": { "op": "chain", "items": [
            { "op": "translate", "d": ["1", "0", "0"] },
            { "op": "rotate", "axis": "z", "angle": "2*45" } ] } })).unwrap();
        assert_eq!(d.readings[0].field, "items.1.angle");
        assert_eq!(d.readings[0].shown, "= 90°");
        // Plain numbers are not echoed.
        let d = compute(json!({ "operation": { "op": "rotate", "axis": "z", "angle": "30" } })).unwrap();
        assert!(d.readings.is_empty());
        // A quaternion typed with trigonometric functions (the rotation half).
        let d = compute_rotation(json!({ "operation": { "op": "convert", "from": "quaternion", "q": ["0", "0", "sin(45)", "cos(45)"] } })).unwrap();
        assert_slice_close(&result_quat(&d, "quaternion"), &[0.0, 0.0, 0.5f64.sqrt(), 0.5f64.sqrt()], 2.0 * EPS, "q = (0, 0, sin 45°, cos 45°)");
    }
}

test_everywhere! {
    fn the_checker_reads_the_answer_in_the_same_mode() {
        let r: xform3d::checker::CheckRequest = support::read(json!({
            "half": "transform",
            "request": { "operation": { "op": "rotate", "axis": "z", "angle": "45" } },
            "answer": "[cos(45), -sin(45), 0, 0; sin(45), cos(45), 0, 0; 0, 0, 1, 0; 0, 0, 0, 1]"
        })).unwrap();
        let v = xform3d::checker::check(&r).unwrap();
        assert_eq!(v.kind, xform3d::checker::Kind::Correct, "{}", v.message);
    }
}

/// A literal of the decimal grammar: up to 25 digits around an optional point, an optional
/// exponent from −345 to +325 (subnormals, the smallest and largest f64, overflow).
fn literal(r: &mut xform3d::base::random::SplitMix64) -> String {
    let mut s = String::new();
    let pick = |r: &mut xform3d::base::random::SplitMix64, n: u64| (r.next_u64() % n) as usize;
    s.push_str(["", "-", "+"][pick(r, 3)]);
    let digits = 1 + pick(r, 25);
    let point = pick(r, digits as u64 + 2);
    for k in 0..digits {
        if k == point {
            s.push('.');
        }
        // Runs of 0 and 9 make the halfway and carry cases of the rounding.
        s.push(b"0123456789000999"[pick(r, 16)] as char);
    }
    if pick(r, 3) > 0 {
        s.push(['e', 'E'][pick(r, 2)]);
        s.push_str(["", "-", "+"][pick(r, 3)]);
        s.push_str(&(pick(r, 671) as i64 - 345).unsigned_abs().to_string());
    }
    s
}

test_everywhere! {
    /// `input::decimal`, the one place where text becomes a float, reads exactly the texts Rust's
    /// reader reads (words aside) and gives the same f64, bit for bit: in the wasm build it is the
    /// engine's parseFloat, so this compares the engine (Node's, then Chromium's) with Rust.
    fn decimal_literals_read_as_rust_reads_them() {
        use xform3d::base::format::decimal;
        let same = |s: &str| {
            let ours = decimal(s).map(f64::to_bits);
            let rust = s.parse::<f64>().ok().map(f64::to_bits);
            assert_eq!(ours, rust, "“{s}”: decimal {:?}, Rust's reader {:?}", decimal(s), s.parse::<f64>().ok());
        };
        // Halfway and near-halfway cases, the ends of the range, the sign of zero.
        for s in [
            "0", "-0", "+0", "0.0", "-0.0", ".5", "5.", "-.5", "+5.", "1e0", "1E+0", "1e-0",
            "0.1", "0.3", "1e23", "9007199254740993", "9007199254740992.5", "9007199254740993.0000000000001",
            "2.2250738585072011e-308", "2.2250738585072014e-308", "4.9406564584124654e-324",
            "2.4703282292062327e-324", "2.4703282292062328e-324", "1e-400", "-1e-400",
            "1.7976931348623157e308", "1.7976931348623158e308", "1.7976931348623159e308", "1e999",
            "8.98846567431158e307", "123456789012345678901234567890", "0.000000000000000000000000000001",
            "7.038531e-26", "2.02402e-300", "3.14159265358979323846264338327950288",
        ] {
            same(s);
        }
        // Not literals: neither reader accepts them, or only Rust's does (its words).
        for s in ["", ".", "+", "-", "e5", ".e5", "1e", "1e+", "1.2.3", "1e5.5", "--1", "1 ", " 1", "0x10", "1_0"] {
            same(s);
        }
        for s in ["inf", "NaN", "infinity", "-inf"] {
            assert_eq!(decimal(s), None, "{s}");
        }
        let mut r = xform3d::base::random::SplitMix64(0x5eed_dec1);
        for _ in 0..100_000 {
            same(&literal(&mut r));
        }
        // Any text of the literal's characters: the two grammars agree.
        for _ in 0..100_000 {
            let n = 1 + (r.next_u64() % 8) as usize;
            let s: String = (0..n).map(|_| b"0123456789.eE+-"[(r.next_u64() % 15) as usize] as char).collect();
            same(&s);
        }
    }
}

/// The exact reading of `s` in `unit`, written out (`√3/2`, `π·1/6` for a multiple of π), or
/// "inexact".
fn exactly(s: &str, unit: AngleUnit) -> String {
    use xform3d::text::expression::Exactly;
    match evaluate(s, unit)
        .unwrap_or_else(|e| panic!("{s}: {e:?}"))
        .exact
    {
        Some(Exactly::Number(n)) => n.form().text,
        Some(Exactly::Pi(r)) => format!("π·{}/{}", r.numer(), r.denom()),
        None => "inexact".into(),
    }
}

test_everywhere! {
    fn typed_values_are_read_exactly_where_they_are_exact() {
        let deg = [
            ("3", "3"), ("-1.5", "-3/2"), ("0.3", "3/10"), ("0.0625", "1/16"), ("1.5e-3", "3/2000"),
            ("2/3", "2/3"), ("√12", "2√3"), ("sqrt(3)/2", "√3/2"), ("2^(1/2)", "√2"), ("8^(3/2)", "16√2"),
            ("2^-2", "1/4"), ("cos(30)", "√3/2"), ("sin 30°", "1/2"), ("cos(15)", "(√2 + √6)/4"),
            ("tan(60)", "√3"), ("cot(30)", "√3"), ("sec(45)", "√2"), ("cos(36)", "(1 + √5)/4"),
            ("asin(0.5)", "30"), ("acos(-sqrt(2)/2)", "135"), ("atan(1)", "45"), ("atan2(-1, -sqrt(3))", "-150"),
            ("pi/6 rad", "30"), ("abs(1 - sqrt(2))", "-1 + √2"), ("1/sqrt(14)", "√14/14"),
            ("(1 + sqrt(3))/(1 - sqrt(3))", "-(2 + √3)"), ("2cos(45)sin(45)", "1"), ("−(1/2)", "-1/2"),
            // No exact reading: rounded decimals, e, ln, exp, angles that are not standard.
            ("0.8660254", "inexact"), ("0.707107", "inexact"), ("1e-12", "inexact"), ("e", "inexact"),
            ("ln(2)", "inexact"), ("exp(1)", "inexact"), ("cos(20)", "inexact"), ("sin(18)", "(-1 + √5)/4"), ("sin(36)", "inexact"),
            ("sqrt(2 + sqrt(2))", "inexact"), ("2^(1/3)", "inexact"), ("cos(0.8660254)", "inexact"),
        ];
        for (s, want) in deg {
            assert_eq!(exactly(s, AngleUnit::Deg), want, "“{s}” in degree mode");
        }
        let rad = [
            ("pi/6", "π·1/6"), ("2pi/3", "π·2/3"), ("π - pi/4", "π·3/4"), ("30°", "π·1/6"), ("45 deg", "π·1/4"),
            ("cos(pi/6)", "√3/2"), ("sin(5pi/4)", "-√2/2"), ("asin(1/2)", "π·1/6"), ("atan2(1, 1)", "π·1/4"),
            ("pi/pi", "1"), ("0", "0"), ("sin(1)", "inexact"), ("pi^2", "inexact"), ("1 + pi", "inexact"),
        ];
        for (s, want) in rad {
            assert_eq!(exactly(s, AngleUnit::Rad), want, "“{s}” in radian mode");
        }
    }
}

test_everywhere! {
    fn an_exact_reading_is_the_value_read() {
        // Every reading above and the lecture's forms: the exact value within a few ε of the f64.
        for unit in [AngleUnit::Deg, AngleUnit::Rad] {
            for s in ["sqrt(3)/2", "(1 + sqrt(3))/(1 - sqrt(3))", "cos(15)+sin(75)", "1/3 + 1/7", "12345.678", "2^(5/2)/7", "atan2(3, 4)", "pi/5"] {
                let e = evaluate(s, unit).unwrap();
                if let Some(x) = &e.exact {
                    assert!((x.to_f64() - e.value).abs() <= 4.0 * EPS * e.value.abs().max(1.0), "{s}: {x:?} against {}", e.value);
                }
            }
        }
    }
}
