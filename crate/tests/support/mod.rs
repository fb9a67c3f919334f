//! Shared test support: one test body for every target, and assertions that explain themselves.
#![allow(dead_code)]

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
