//! Homework-style problems across every panel with exact answers from sympy
//! (tests/reference/make_homework.py → homework.json): each request is what the page sends when
//! the inputs are typed in the order the problem states them. Every answer must be right (within
//! 64 ε relative: the longest chain here is the 7-matrix product, seven 4×4 products of entries
//! ≤ 5, measured worst about 8 ε), shown exactly (no decimal where sympy has an exact form; the
//! form read back within 1e-12) and copyable in every format and numbers mode and back.
mod support;

use support::*;
use xform3d::base::units::AngleUnit;
use xform3d::export::{grid, Format, Numbers};
use xform3d::steps::Value;
use xform3d::text::expression::evaluate;
use xform3d::text::paste::parse;

/// The result as the page's Copy button sends it to the exporter: a matrix by rows, a vector as
/// a column, a quaternion as one row, a scalar as one number; and the cells as shown.
fn layout(v: &Value) -> (Vec<Vec<f64>>, Vec<String>) {
    match v {
        Value::Matrix { rows, shown } => (rows.clone(), shown.iter().flatten().cloned().collect()),
        Value::Vector { values, shown } => {
            (values.iter().map(|x| vec![*x]).collect(), shown.clone())
        }
        Value::Quaternion { xyzw, shown, .. } => (vec![xyzw.to_vec()], shown.clone()),
        Value::Scalar { value, shown } => (vec![vec![*value]], vec![shown.clone()]),
    }
}

fn flatten(v: &serde_json::Value) -> Vec<f64> {
    match v {
        serde_json::Value::Array(a) => a.iter().flat_map(flatten).collect(),
        serde_json::Value::Number(n) => vec![n.as_f64().unwrap()],
        other => panic!("not a number: {other}"),
    }
}

fn check(p: &Problem) -> Result<(), String> {
    let d = match p.half.as_str() {
        "transform" => compute(p.request.clone()),
        "rotation" => compute_rotation(p.request.clone()),
        _ => compute_interpolation(p.request.clone()).map(|i| i.derivation),
    }
    .map_err(|e| format!("refused: {e}"))?;
    let value = d
        .by_key(&p.key)
        .ok_or_else(|| format!("no result {}", p.key))?;
    let (rows, shown) = layout(value);
    let got: Vec<f64> = rows.iter().flatten().copied().collect();
    let want = flatten(&p.values);
    if got.len() != want.len() {
        return Err(format!("{} numbers, sympy has {}", got.len(), want.len()));
    }
    for (k, (g, w)) in got.iter().zip(&want).enumerate() {
        if (g - w).abs() > 64.0 * EPS * w.abs().max(1.0) {
            return Err(format!("entry {k}: {g} but sympy {w}"));
        }
    }
    // Exact: no decimals on the page, and every form reads back.
    for (s, w) in shown.iter().zip(&want) {
        if s.contains('.') || s.contains('e') {
            return Err(format!("shown as the decimal {s}, sympy has an exact form"));
        }
        let back = evaluate(s, AngleUnit::Rad)
            .map_err(|e| format!("{s}: {}", e.message))?
            .value;
        if (back - w).abs() > 1e-12 {
            return Err(format!("{s} reads back as {back}, not {w}"));
        }
    }
    // Copyable in every format and numbers mode, and back through the paste reader.
    for f in Format::ALL {
        for numbers in [Numbers::Exact, Numbers::Rounded, Numbers::Full] {
            let text = grid(&rows, f, numbers, 6);
            if numbers == Numbers::Exact
                && matches!(
                    f,
                    Format::LatexBmatrix | Format::LatexPmatrix | Format::Plain
                )
                && text.contains('.')
            {
                return Err(format!("{f:?} exact copy mixes in decimals: {text}"));
            }
            let back = parse(&text, AngleUnit::Deg).map_err(|e| {
                format!(
                    "{f:?} {numbers:?} copy does not paste back: {}\n{text}",
                    e.message
                )
            })?;
            // Decimals follow the Decimals setting (6 here) in rounded mode, and in exact mode
            // for the code formats, which take no exact forms.
            let code = !matches!(
                f,
                Format::LatexBmatrix | Format::LatexPmatrix | Format::Plain | Format::Markdown
            );
            let tol = if numbers == Numbers::Rounded || (numbers == Numbers::Exact && code) {
                5e-7
            } else {
                1e-12
            };
            for (b, w) in back.flat().iter().zip(&want) {
                if (b - w).abs() > tol * w.abs().max(1.0) {
                    return Err(format!(
                        "{f:?} {numbers:?} copy reads back {b}, not {w}: {text}"
                    ));
                }
            }
            if back.flat().len() != want.len() {
                return Err(format!(
                    "{f:?} {numbers:?} copy reads back {} numbers",
                    back.flat().len()
                ));
            }
        }
    }
    Ok(())
}

test_everywhere! {
    fn homework_answers_are_right_exact_and_copyable() {
        let problems = homework();
        let panels: std::collections::BTreeSet<&str> = problems.iter().map(|p| p.panel.as_str()).collect();
        assert!(problems.len() >= 30 && panels.len() == 14, "{} problems, {} panels", problems.len(), panels.len());
        let failures: Vec<String> = problems
            .iter()
            .filter_map(|p| check(p).err().map(|e| format!("{} ({}): {e}", p.id, p.panel)))
            .collect();
        println!(
            "homework: {}/{} answers right, exact and copyable (9 formats × 3 number modes) across {} panels",
            problems.len() - failures.len(),
            problems.len(),
            panels.len()
        );
        assert!(failures.is_empty(), "{}", failures.join("\n"));
    }
}

/// The decimals in a derivation's formulas (its steps with their numbers, and its results),
/// except angles in degrees that are no standard angle (θx = atan2(2, 3) = 33.690068°), which
/// have no form in radicals. A decimal is a digit, a point and a digit.
fn decimals_in_steps(p: &Problem) -> Vec<String> {
    let d = match p.half.as_str() {
        "transform" => compute(p.request.clone()),
        "rotation" => compute_rotation(p.request.clone()),
        _ => compute_interpolation(p.request.clone()).map(|i| i.derivation),
    }
    .expect("computed above");
    let mut found = Vec::new();
    for s in &d.steps {
        let latex = s.numeric.latex();
        let chars: Vec<char> = latex.chars().collect();
        let mut k = 0;
        while k < chars.len() {
            if chars[k].is_ascii_digit() {
                let start = k;
                while k < chars.len() && (chars[k].is_ascii_digit() || chars[k] == '.') {
                    k += 1;
                }
                let number: String = chars[start..k].iter().collect();
                let after: String = chars[k..chars.len().min(k + 10)].iter().collect();
                let degrees = after.trim_start_matches('}').starts_with("^{\\circ")
                    || after.starts_with("^\\circ");
                if number.contains('.') && !degrees {
                    found.push(format!("{}: {number}", s.title.text()));
                }
            } else {
                k += 1;
            }
        }
    }
    found
}

/// The problems of the second set whose derivation is not yet exact in every step: the
/// conversions and SLERP, which are not yet computed exactly beside f64 (issue "Exact by
/// construction", item 3); their results are recognised where the recogniser knows the form.
const NOT_YET_EXACT: &[&str] = &[
    "convert-euler-zyx-quat",
    "convert-euler-zxz-quat",
    "convert-123-60",
    "convert-110-90",
    "convert-212-120",
    "slerp-123-third",
];

test_everywhere! {
    fn a_students_own_numbers_are_answered_right_and_exactly() {
        let problems = homework_own_numbers();
        assert!(problems.len() >= 30, "{} problems", problems.len());
        let mut wrong = Vec::new();
        let mut inexact = Vec::new();
        let mut exact_results = 0;
        for p in &problems {
            match check(p) {
                Ok(()) => exact_results += 1,
                Err(e) if e.starts_with("shown as the decimal") || e.contains("exact copy mixes in decimals") => {
                    inexact.push(format!("{}: result {e}", p.id))
                }
                Err(e) => wrong.push(format!("{} ({}): {e}", p.id, p.panel)),
            }
        }
        assert!(wrong.is_empty(), "wrong or refused:\n{}", wrong.join("\n"));
        let steps: Vec<(String, Vec<String>)> = problems.iter().map(|p| (p.id.clone(), decimals_in_steps(p))).collect();
        let exact_steps = steps.iter().filter(|(_, d)| d.is_empty()).count();
        println!(
            "homework, own numbers: {}/{} answers right; {exact_results} exact in the result, {exact_steps} exact in every step",
            problems.len(),
            problems.len()
        );
        let mut unexcused: Vec<String> = inexact.iter().filter(|e| !NOT_YET_EXACT.iter().any(|id| e.starts_with(&format!("{id}:")))).cloned().collect();
        for (id, d) in &steps {
            if !d.is_empty() && !NOT_YET_EXACT.contains(&id.as_str()) {
                unexcused.push(format!("{id}: {} decimals in its steps, first {}", d.len(), d[0]));
            }
        }
        assert!(unexcused.is_empty(), "not exact:\n{}", unexcused.join("\n"));
    }
}
