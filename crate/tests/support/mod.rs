//! Shared test support: one test body for every target, and assertions that explain themselves.
#![allow(dead_code)]

// Under `wasm-pack test --chrome` (and --firefox, --safari) every test file runs in the browser:
// see crate/build.rs.
#[cfg(all(target_arch = "wasm32", wasm_browser_tests))]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

/// A request (or any value the page sends) read by the core's own reader from the JSON the page
/// would send.
pub fn read<T: xform3d::base::json::FromJson>(
    v: serde_json::Value,
) -> Result<T, xform3d::FieldError> {
    xform3d::messages::errors::read(&v.to_string())
}

/// f64 machine epsilon (2.22e-16), the unit every tolerance below is written in.
pub const EPS: f64 = f64::EPSILON;

/// Declares a test that runs natively under `cargo test` AND under `wasm-pack test` (Node and the
/// browser). Exactly one `fn` per invocation: the test runner counts the invocations to prove that
/// no wasm test was skipped silently.
#[macro_export]
macro_rules! test_everywhere {
    ($(#[$meta:meta])* fn $name:ident() $body:block) => {
        $(#[$meta])*
        #[cfg_attr(not(target_arch = "wasm32"), test)]
        #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
        fn $name() $body
    };
}

/// Asserts that two 4×4 matrices (rows as on paper) agree entry by entry within `tol`, printing
/// both matrices and the worst entry when they do not.
pub fn assert_rows_close(actual: &[[f64; 4]; 4], expected: &[[f64; 4]; 4], tol: f64, what: &str) {
    let mut worst = (0.0_f64, 0, 0);
    for i in 0..4 {
        for j in 0..4 {
            let d = (actual[i][j] - expected[i][j]).abs();
            if !(d <= worst.0) {
                worst = (d, i, j);
            }
        }
    }
    assert!(
        worst.0 <= tol,
        "{what}: entry ({}, {}) differs by {:e} (tolerance {:e} = {:.1} ε)\n actual:   {:?}\n expected: {:?}",
        worst.1,
        worst.2,
        worst.0,
        tol,
        tol / EPS,
        actual,
        expected
    );
}

/// Asserts that two slices agree component by component within `tol`.
pub fn assert_slice_close(actual: &[f64], expected: &[f64], tol: f64, what: &str) {
    assert_eq!(actual.len(), expected.len(), "{what}: lengths differ");
    for (k, (a, e)) in actual.iter().zip(expected).enumerate() {
        let d = (a - e).abs();
        assert!(
            d <= tol,
            "{what}: component {k} differs by {d:e} (tolerance {tol:e})\n actual:   {actual:?}\n expected: {expected:?}"
        );
    }
}

/// Runs a request written as JSON, exactly as the page sends it.
pub fn compute(
    request: serde_json::Value,
) -> Result<xform3d::steps::Derivation, xform3d::FieldError> {
    let req: xform3d::operation::Request = read(request).expect("the request has the page's shape");
    xform3d::operation::compute(&req)
}

/// The matrix result with the key `key`, rows as on paper.
pub fn result_rows(d: &xform3d::steps::Derivation, key: &str) -> [[f64; 4]; 4] {
    match d.by_key(key) {
        Some(xform3d::steps::Value::Matrix { rows, .. }) => {
            let mut r = [[0.0; 4]; 4];
            for i in 0..4 {
                r[i].copy_from_slice(&rows[i]);
            }
            r
        }
        other => panic!("no 4×4 matrix result {key}: {other:?}"),
    }
}

/// The shown (formatted) entries of the matrix result `key`.
pub fn result_shown(d: &xform3d::steps::Derivation, key: &str) -> Vec<Vec<String>> {
    match d.by_key(key) {
        Some(xform3d::steps::Value::Matrix { shown, .. }) => shown.clone(),
        Some(xform3d::steps::Value::Vector { shown, .. }) => vec![shown.clone()],
        other => panic!("no result {key}: {other:?}"),
    }
}

/// The vector result with the key `key`.
pub fn result_vector(d: &xform3d::steps::Derivation, key: &str) -> Vec<f64> {
    match d.by_key(key) {
        Some(xform3d::steps::Value::Vector { values, .. }) => values.clone(),
        other => panic!("no vector result {key}: {other:?}"),
    }
}

/// The one step holding the value with this key.
pub fn step_with<'a>(d: &'a xform3d::steps::Derivation, key: &str) -> &'a xform3d::steps::Step {
    let mut holding = d
        .steps
        .iter()
        .filter(|s| s.values.iter().any(|n| n.key == key));
    let step = holding.next().unwrap_or_else(|| {
        panic!(
            "no step value {key}: {:?}",
            d.steps
                .iter()
                .flat_map(|s| s.values.iter().map(|n| &n.key))
                .collect::<Vec<_>>()
        )
    });
    assert!(holding.next().is_none(), "two steps hold the value {key}");
    step
}

/// A step's value by its key.
pub fn step_value<'a>(d: &'a xform3d::steps::Derivation, key: &str) -> &'a xform3d::steps::Value {
    &step_with(d, key)
        .values
        .iter()
        .find(|n| n.key == key)
        .unwrap()
        .value
}

/// The scalar inside a value.
pub fn scalar(v: &xform3d::steps::Value) -> f64 {
    match v {
        xform3d::steps::Value::Scalar { value, .. } => *value,
        other => panic!("not a scalar: {other:?}"),
    }
}

/// Runs a quaternion-half request written as JSON, as the page sends it.
pub fn compute_rotation(
    request: serde_json::Value,
) -> Result<xform3d::steps::Derivation, xform3d::FieldError> {
    let req: xform3d::operation::RotationRequest =
        read(request).expect("the request has the page's shape");
    xform3d::operation::compute_rotation(&req)
}

/// The x, y, z, w of the quaternion result `key`.
pub fn result_quat(d: &xform3d::steps::Derivation, key: &str) -> [f64; 4] {
    match d.by_key(key) {
        Some(xform3d::steps::Value::Quaternion { xyzw, .. }) => *xyzw,
        other => panic!("no quaternion result {key}: {other:?}"),
    }
}

/// The scalar result `key`.
pub fn result_scalar(d: &xform3d::steps::Derivation, key: &str) -> f64 {
    match d.by_key(key) {
        Some(v) => scalar(v),
        None => panic!("no scalar result {key}"),
    }
}

/// The 3×3 matrix result `key`.
pub fn result_rows3(d: &xform3d::steps::Derivation, key: &str) -> [[f64; 3]; 3] {
    match d.by_key(key) {
        Some(xform3d::steps::Value::Matrix { rows, .. }) if rows.len() == 3 => {
            let mut r = [[0.0; 3]; 3];
            for i in 0..3 {
                r[i].copy_from_slice(&rows[i]);
            }
            r
        }
        other => panic!("no 3×3 matrix result {key}: {other:?}"),
    }
}

/// Runs an interpolation request written as JSON, as the page sends it.
pub fn compute_interpolation(
    request: serde_json::Value,
) -> Result<xform3d::rotations::interpolation::Interpolation, xform3d::FieldError> {
    let req: xform3d::operation::InterpolationRequest =
        read(request).expect("the request has the page's shape");
    xform3d::operation::compute_interpolation(&req)
}

/// Asserts that a computation failed on `field` with a message containing `cause`.
pub fn assert_error<T>(
    what: &str,
    result: Result<T, xform3d::FieldError>,
    field: &str,
    cause: &str,
) {
    match result {
        Ok(_) => panic!("{what}: expected an error on {field}"),
        Err(e) => {
            assert_eq!(e.field, field, "{what}: {}", e.message);
            assert!(
                e.message.contains(cause),
                "{what}: “{}” does not say “{cause}”",
                e.message
            );
        }
    }
}

/// Asserts that a transformation request fails on `field` with a message containing `cause`.
pub fn assert_field_error(request: serde_json::Value, field: &str, cause: &str) {
    assert_error(&request.to_string(), compute(request.clone()), field, cause);
}

/// Asserts that a quaternion-half request fails on `field` with a message containing `cause`.
pub fn assert_rotation_error(request: serde_json::Value, field: &str, cause: &str) {
    assert_error(
        &request.to_string(),
        compute_rotation(request.clone()),
        field,
        cause,
    );
}

/// The homework set (tests/reference/make_homework.py → homework.json): problems across every
/// panel, each with the request the page sends and sympy's answer.
#[derive(serde::Deserialize)]
pub struct Problem {
    pub id: String,
    pub panel: String,
    /// "transform", "rotation" or "interpolation".
    pub half: String,
    pub request: serde_json::Value,
    /// The key of the result the answer is read from.
    pub key: String,
    pub values: serde_json::Value,
}

pub fn homework() -> Vec<Problem> {
    problems(include_str!("../../../tests/reference/homework.json"))
}

/// The second set, a student's own numbers (tests/reference/make_homework_own_numbers.py →
/// homework_own_numbers.json): axes through integer points of irrational length, pivots and
/// Rodrigues about them, chains and inverses, Euler angles, quaternions and SLERP.
pub fn homework_own_numbers() -> Vec<Problem> {
    problems(include_str!(
        "../../../tests/reference/homework_own_numbers.json"
    ))
}

fn problems(json: &str) -> Vec<Problem> {
    #[derive(serde::Deserialize)]
    struct Set {
        problems: Vec<Problem>,
    }
    serde_json::from_str::<Set>(json)
        .expect("a homework set has the set's shape")
        .problems
}

/// LaTeX as the core's renderer writes it (its spacing), to compare a formula with an expected
/// fragment: `tex("x' = x + y")` is `x'=x+y`.
#[allow(dead_code)]
pub fn tex(latex: &str) -> String {
    xform3d::steps::math::parse(latex)
        .expect("an expected formula parses")
        .latex()
}

/// Writes `latex` to `dir/name.tex` and compiles it with pdflatex (no shell escape, stopping at
/// the first error): its log, once it compiled with no error into a PDF. (Native tests call it;
/// under wasm it compiles and is never called.)
pub fn pdflatex(dir: &std::path::Path, name: &str, latex: &str) -> String {
    let file = format!("{name}.tex");
    std::fs::write(dir.join(&file), latex).unwrap();
    let out = std::process::Command::new("pdflatex")
        .args([
            "-interaction=nonstopmode",
            "-halt-on-error",
            "-no-shell-escape",
            &file,
        ])
        .current_dir(dir)
        .output()
        .expect("pdflatex runs (the variable that asked for it says it is installed)");
    let log = std::fs::read_to_string(dir.join(format!("{name}.log")))
        .unwrap_or_else(|_| String::from_utf8_lossy(&out.stdout).into_owned());
    assert!(
        out.status.success(),
        "{name}: pdflatex failed:\n{}",
        &log[log.len().saturating_sub(3000)..]
    );
    assert!(!log.contains("\n! "), "{name}: a LaTeX error:\n{log}");
    assert!(dir.join(format!("{name}.pdf")).exists());
    log
}
