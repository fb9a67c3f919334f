//! Reading the numbers a user typed, with errors that name the field and the cause.
//!
//! This is the plain-number reader of the foundation: decimal and scientific notation, an optional
//! sign (ASCII `-`, `+` or the typographic minus `−`). Words such as `inf` or `NaN`, which Rust's
//! own parser would accept, are refused, and so is anything that overflows `f64` (`1e999`).

use serde::Serialize;

/// An input error: which field, and what is wrong with it, in a student's words.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct FieldError {
    /// The field's id as the page knows it (for example `angle` or `point.x`).
    pub field: String,
    /// One sentence for the student; it names the field.
    pub message: String,
}

impl FieldError {
    pub fn new(field: &str, message: impl Into<String>) -> Self {
        FieldError {
            field: field.to_string(),
            message: message.into(),
        }
    }
}

impl std::fmt::Display for FieldError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.field, self.message)
    }
}

impl std::error::Error for FieldError {}

/// How much of a bad input is quoted back in a message.
const QUOTE_LIMIT: usize = 24;

fn quote(text: &str) -> String {
    let mut q: String = text.chars().take(QUOTE_LIMIT).collect();
    if text.chars().count() > QUOTE_LIMIT {
        q.push('…');
    }
    q
}

/// Reads one finite number from the field `field` (its id), described to the student as `name`.
pub fn number(field: &str, name: &str, text: &str) -> Result<f64, FieldError> {
    let t = text.trim();
    if t.is_empty() {
        return Err(FieldError::new(
            field,
            format!("{name} is empty: type a number"),
        ));
    }
    let normalised = t.replacen('−', "-", 1);
    let plain = normalised
        .chars()
        .all(|c| c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'e' | 'E'));
    let parsed = if plain {
        normalised.parse::<f64>().ok()
    } else {
        None
    };
    match parsed {
        None => Err(FieldError::new(
            field,
            format!(
                "{name}: “{}” is not a number (for example 30, -1.5 or 2e-3)",
                quote(t)
            ),
        )),
        Some(v) if !v.is_finite() => Err(FieldError::new(
            field,
            format!(
                "{name}: “{}” is too large for a 64-bit number (the limit is about 1.8e308)",
                quote(t)
            ),
        )),
        Some(v) => Ok(v),
    }
}

/// Reads a point `(x, y, z)` from three fields `{prefix}.x`, `{prefix}.y`, `{prefix}.z`.
pub fn point(prefix: &str, name: &str, texts: &[String; 3]) -> Result<[f64; 3], FieldError> {
    let mut p = [0.0; 3];
    for (i, axis) in ["x", "y", "z"].iter().enumerate() {
        p[i] = number(
            &format!("{prefix}.{axis}"),
            &format!("{name} {axis}"),
            &texts[i],
        )?;
    }
    Ok(p)
}
