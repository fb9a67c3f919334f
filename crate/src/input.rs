//! Reading the numbers a user typed, with errors that name the field and the cause.
//!
//! This is the plain-number reader of the foundation: decimal and scientific notation, an optional
//! sign (ASCII `-`, `+` or the typographic minus `−`). Words such as `inf` or `NaN`, which Rust's
//! own parser would accept, are refused, and so is anything that overflows `f64` (`1e999`).

use glam::DVec3;
use serde::{Deserialize, Serialize};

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

impl FieldError {
    /// The same error for a field nested under `prefix` (for example the third item of a chain:
    /// `items.2.angle`), with `context` put before the message.
    pub fn within(self, prefix: &str, context: &str) -> Self {
        FieldError {
            field: format!("{prefix}.{}", self.field),
            message: format!("{context}{}", self.message),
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
/// The text may be an expression (see [`crate::expression`]): `30°`, `pi/6`, `sqrt(3)/2`.
pub fn number(field: &str, name: &str, text: &str) -> Result<f64, FieldError> {
    evaluate(field, name, text).map(|e| e.value)
}

fn evaluate(
    field: &str,
    name: &str,
    text: &str,
) -> Result<crate::expression::Evaluated, FieldError> {
    use crate::expression::{evaluate, MAX_LEN};
    let t = text.trim();
    if t.is_empty() {
        return Err(FieldError::new(
            field,
            format!("{name} is empty: type a number"),
        ));
    }
    evaluate(t).map_err(|e| {
        let message = if e.message.starts_with("the result is too large") {
            format!("{name}: “{}” is too large for a 64-bit number (the limit is about 1.8e308)", quote(t))
        } else if e.message.starts_with("longer than") {
            format!("{name} is longer than {MAX_LEN} characters: type a number or a short expression")
        } else {
            format!(
                "{name}: “{}” is not a number (for example 30, -1.5, 2e-3, pi/6 or sqrt(3)/2): {} at column {}",
                quote(t),
                e.message,
                e.column
            )
        };
        FieldError::new(field, message)
    })
}

/// The unit the page's angle fields are typed in.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum AngleUnit {
    #[default]
    Deg,
    Rad,
}

impl AngleUnit {
    /// The unit's symbol in LaTeX, after a number.
    pub fn latex(self) -> &'static str {
        match self {
            AngleUnit::Deg => "^\\circ",
            AngleUnit::Rad => "\\ \\text{rad}",
        }
    }
}

/// Reads an angle typed in `unit` (unless the expression names its own: `30°`, `pi/6 rad`) and
/// returns it in radians, with its value in the field's unit (for display).
pub fn angle(
    field: &str,
    name: &str,
    text: &str,
    unit: AngleUnit,
) -> Result<(f64, f64), FieldError> {
    let e = evaluate(field, name, text)?;
    Ok(match (e.explicit_angle, unit) {
        (true, AngleUnit::Deg) => (e.value, e.value.to_degrees()),
        (_, AngleUnit::Rad) => (e.value, e.value),
        (false, AngleUnit::Deg) => (e.value.to_radians(), e.value),
    })
}

/// Reads a 3-vector from fields `{prefix}.x`, `{prefix}.y`, `{prefix}.z` (components named by
/// `names`, for example `["dx", "dy", "dz"]`).
pub fn vec3(prefix: &str, names: [&str; 3], texts: &[String; 3]) -> Result<DVec3, FieldError> {
    let mut p = [0.0; 3];
    for (i, axis) in ["x", "y", "z"].iter().enumerate() {
        p[i] = number(&format!("{prefix}.{axis}"), names[i], &texts[i])?;
    }
    Ok(DVec3::from_array(p))
}

/// A direction as typed and normalised.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Direction {
    pub typed: DVec3,
    pub unit: DVec3,
    /// |typed| (may overflow to ∞ for huge components; `unit` is still right).
    pub length: f64,
}

/// Reads a direction (an axis) and normalises it.
///
/// # Errors
/// The zero vector (or one so small that its length underflows) has no direction; a vector so
/// large that its length overflows is refused too.
pub fn direction(prefix: &str, name: &str, texts: &[String; 3]) -> Result<Direction, FieldError> {
    let a = vec3(
        prefix,
        [
            &format!("{name} x"),
            &format!("{name} y"),
            &format!("{name} z"),
        ],
        texts,
    )?;
    // Scale by the largest component first, so that neither tiny nor huge components lose
    // the direction to underflow or overflow.
    let m = a.abs().max_element();
    if m == 0.0 {
        return Err(FieldError::new(
            &format!("{prefix}.x"),
            format!("{name} is the zero vector, so it points nowhere and defines no axis"),
        ));
    }
    let s = a / m;
    let n = s.length();
    Ok(Direction {
        typed: a,
        unit: s / n,
        length: m * n,
    })
}

/// Reads an N×N grid of entries from fields `{prefix}.i.j` (row i, column j, from 0).
pub fn grid<const N: usize>(
    prefix: &str,
    texts: &[[String; N]; N],
) -> Result<[[f64; N]; N], FieldError> {
    let mut r = [[0.0; N]; N];
    for i in 0..N {
        for j in 0..N {
            r[i][j] = number(
                &format!("{prefix}.{i}.{j}"),
                &format!("The entry in row {}, column {}", i + 1, j + 1),
                &texts[i][j],
            )?;
        }
    }
    Ok(r)
}
