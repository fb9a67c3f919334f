//! Reading the numbers a user typed, with errors that name the field and the cause.
//!
//! This is the plain-number reader of the foundation: decimal and scientific notation, an optional
//! sign (ASCII `-`, `+` or the typographic minus `−`). Words such as `inf` or `NaN`, which Rust's
//! own parser would accept, are refused, and so is anything that overflows `f64` (`1e999`).

use crate::base::json::{self, ToJson};
use glam::DVec3;

use crate::messages::sentence::Sentence;
use crate::say;

/// How much of a bad input is quoted back in a message.
const QUOTE_LIMIT: usize = 24;

fn quote(text: &str) -> String {
    let mut q: String = text.chars().take(QUOTE_LIMIT).collect();
    if text.chars().count() > QUOTE_LIMIT {
        q.push('…');
    }
    q
}

use crate::base::surd::{Rational, Surd};
use crate::base::units::AngleUnit;
use crate::messages::errors::FieldError;
use crate::text::expression::Exactly;

/// How a field holding an expression was read (`asin(0.5)` → 30°), for the page to show beside
/// the field; plain numbers are not recorded.
#[derive(Clone, Debug, PartialEq)]
pub struct Reading {
    /// The field's id (`angle`, `d.x`, `items.1.angle`).
    pub field: String,
    /// What it was read as: `= 30°` (formatted, with the angle unit where it is an angle), or a
    /// sentence (an Euler sequence in words).
    pub shown: String,
    /// The sentence, where it was read as words (for the page to say in its language).
    pub say: Option<Sentence>,
}

/// `{ field, shown, say? }`.
impl ToJson for Reading {
    fn write_json(&self, out: &mut String) {
        json::object(out)
            .field("field", &self.field)
            .field("shown", &self.shown)
            .some("say", &self.say)
            .end();
    }
}

/// The most readings one request records (a pasted 1000-point list need not echo every one).
const MAX_READINGS: usize = 64;
/// The most exact readings one request keeps (a chain of 20 items has about 100 fields).
const MAX_EXACT: usize = 256;

/// The readings of one request, recorded as its fields are read and returned with its
/// derivation: each entry point makes one ([`Readings::default`]), the request's settings lend it
/// to every reader ([`Reader`]), and [`Readings::take`] ends it.
#[derive(Debug, Default)]
pub struct Readings(
    std::cell::RefCell<Vec<(String, Read)>>,
    /// The exact reading of every field that has one (plain numbers too), for the operations
    /// that compute exactly beside f64 ([`Readings::exact`]).
    std::cell::RefCell<Vec<(String, Exactly)>>,
);

impl Readings {
    /// The readings recorded, formatted to `precision` decimals.
    pub fn take(&self, precision: u32) -> Vec<Reading> {
        self.0
            .borrow_mut()
            .drain(..)
            .map(|(field, read)| match read {
                Read::Number(value, unit) => Reading {
                    field,
                    shown: format!(
                        "= {}{}",
                        crate::base::format::number(value, precision).replace('-', "−"),
                        unit.map_or("", |u| u.text())
                    ),
                    say: None,
                },
                Read::Text(text) => Reading {
                    field,
                    shown: text.text().to_owned(),
                    say: Some(text),
                },
            })
            .collect()
    }

    /// Runs `read` and puts `prefix.` before the fields of the readings it recorded (as
    /// [`FieldError::within`] does for its errors): the items of a chain are `items.2.angle`.
    pub fn within<T>(&self, prefix: &str, read: impl FnOnce() -> T) -> T {
        let (mark, exact_mark) = (self.0.borrow().len(), self.1.borrow().len());
        let out = read();
        for entry in self.0.borrow_mut().iter_mut().skip(mark) {
            entry.0 = format!("{prefix}.{}", entry.0);
        }
        for entry in self.1.borrow_mut().iter_mut().skip(exact_mark) {
            entry.0 = format!("{prefix}.{}", entry.0);
        }
        out
    }

    /// The exact reading of the field `field`, if it was read and has one.
    pub fn exact(&self, field: &str) -> Option<Exactly> {
        let r = self.1.borrow();
        r.iter().rev().find(|e| e.0 == field).map(|e| e.1.clone())
    }

    /// The exact number in `field` (not a multiple of π).
    pub fn exact_number(&self, field: &str) -> Option<Surd> {
        self.exact(field)?.number().cloned()
    }

    /// The exact vector in `{prefix}.x`, `.y`, `.z`.
    pub fn exact_vec3(&self, prefix: &str) -> Option<[Surd; 3]> {
        let [x, y, z] = ["x", "y", "z"].map(|c| self.exact_number(&format!("{prefix}.{c}")));
        Some([x?, y?, z?])
    }

    /// The angle in `field`, typed in `unit`, exactly in degrees.
    pub fn exact_degrees(&self, field: &str, unit: AngleUnit) -> Option<Rational> {
        self.exact(field)?.degrees(unit)
    }

    fn store_exact(&self, field: &str, x: Exactly) {
        let mut r = self.1.borrow_mut();
        if let Some(old) = r.iter_mut().find(|e| e.0 == field) {
            old.1 = x;
        } else if r.len() < MAX_EXACT {
            r.push((field.to_string(), x));
        }
    }

    fn store(&self, field: &str, read: Read) {
        let mut r = self.0.borrow_mut();
        // A field read twice (an operation's matrix, then its steps) is recorded once.
        if let Some(old) = r.iter_mut().find(|e| e.0 == field) {
            old.1 = read;
        } else if r.len() < MAX_READINGS {
            r.push((field.to_string(), read));
        }
    }
}

/// How fields are read: the unit their angles are typed in, and the readings they are recorded
/// in (none for a field read again outside the request: a mistake the checker tries).
#[derive(Clone, Copy, Debug)]
pub struct Reader<'r> {
    pub unit: AngleUnit,
    readings: Option<&'r Readings>,
}

impl<'r> Reader<'r> {
    pub fn new(unit: AngleUnit, readings: &'r Readings) -> Self {
        Reader {
            unit,
            readings: Some(readings),
        }
    }

    /// Records how a field that is not a number was read (an Euler sequence, in words).
    pub fn note(&self, field: &str, text: Sentence) {
        if let Some(r) = self.readings {
            r.store(field, Read::Text(text));
        }
    }

    fn record(&self, field: &str, value: f64, unit: Option<AngleUnit>) {
        if let Some(r) = self.readings {
            r.store(field, Read::Number(value, unit));
        }
    }

    fn record_exact(&self, field: &str, x: Option<Exactly>) {
        if let (Some(r), Some(x)) = (self.readings, x) {
            r.store_exact(field, x);
        }
    }
}

/// Fields read in `unit`, recorded nowhere.
impl From<AngleUnit> for Reader<'static> {
    fn from(unit: AngleUnit) -> Self {
        Reader {
            unit,
            readings: None,
        }
    }
}

/// What a field was read as: a number (an angle where it has a unit), or words.
#[derive(Debug)]
enum Read {
    Number(f64, Option<AngleUnit>),
    Text(Sentence),
}

/// Reads one finite number from the field `field` (its id), described to the student as `name`.
/// The text may be an expression (see [`crate::text::expression`]): `2cos(30)`, `pi/6`, `sqrt(3)/2`;
/// its trigonometric functions read angles in `unit`, as a calculator in that mode does.
pub fn number(
    field: &str,
    name: impl Into<Sentence>,
    text: &str,
    read: Reader<'_>,
) -> Result<f64, FieldError> {
    let e = evaluate(field, name, text, read.unit)?;
    if !e.plain {
        read.record(field, e.value, None);
    }
    read.record_exact(field, e.exact);
    Ok(e.value)
}

fn evaluate(
    field: &str,
    name: impl Into<Sentence>,
    text: &str,
    unit: AngleUnit,
) -> Result<crate::text::expression::Evaluated, FieldError> {
    use crate::text::expression::{evaluate, MAX_LEN};
    let name: Sentence = name.into();
    let t = text.trim();
    if t.is_empty() {
        return Err(FieldError::new(
            field,
            say!("{0} is empty: type a number", name),
        ));
    }
    evaluate(t, unit).map_err(|e| {
        let message = if e.message.id.starts_with("the result is too large") {
            say!("{0}: “{1}” is too large for a 64-bit number (the limit is about 1.8e308)", name, quote(t))
        } else if e.message.id.starts_with("longer than") {
            say!("{0} is longer than {1} characters: type a number or a short expression", name, MAX_LEN)
        } else {
            say!(
                "{0}: “{1}” is not a number (for example 30, -1.5, 2e-3, pi/6 or sqrt(3)/2): {2} at column {3}",
                name,
                quote(t),
                e.message,
                e.column
            )
        };
        FieldError::new(field, message)
    })
}

/// Reads an angle typed in `unit` (unless the expression names its own: `30°`, `pi/6 rad`) and
/// returns it in radians, with its value in the field's unit (for display).
pub fn angle(
    field: &str,
    name: impl Into<Sentence>,
    text: &str,
    read: Reader<'_>,
) -> Result<(f64, f64), FieldError> {
    let e = evaluate(field, name, text, read.unit)?;
    if !e.plain {
        read.record(field, e.value, Some(read.unit));
    }
    read.record_exact(field, e.exact);
    Ok((read.unit.to_radians(e.value), e.value))
}

/// Reads a 3-vector from fields `{prefix}.x`, `{prefix}.y`, `{prefix}.z` (components named by
/// `names`, for example `["dx", "dy", "dz"]`).
pub fn vec3(
    prefix: &str,
    names: [Sentence; 3],
    texts: &[String; 3],
    read: Reader<'_>,
) -> Result<DVec3, FieldError> {
    let mut p = [0.0; 3];
    for (i, (axis, name)) in ["x", "y", "z"].iter().zip(names).enumerate() {
        p[i] = number(&format!("{prefix}.{axis}"), name, &texts[i], read)?;
    }
    Ok(DVec3::from_array(p))
}

/// The names of a vector's three components: "the axis a x", "… y", "… z".
pub fn components(name: &Sentence) -> [Sentence; 3] {
    ["x", "y", "z"].map(|c| say!("{0} {1}", name, c))
}

/// Names that are symbols, not words (`dx`, `P1 x`): said as they are in every language.
pub fn symbols(names: [&str; 3]) -> [Sentence; 3] {
    names.map(|n| say!("{0}", n))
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
pub fn direction(
    prefix: &str,
    name: impl Into<Sentence>,
    texts: &[String; 3],
    read: Reader<'_>,
) -> Result<Direction, FieldError> {
    let name: Sentence = name.into();
    let a = vec3(prefix, components(&name), texts, read)?;
    // Scale by the largest component first, so that neither tiny nor huge components lose
    // the direction to underflow or overflow.
    let m = a.abs().max_element();
    if m == 0.0 {
        return Err(FieldError::new(
            &format!("{prefix}.x"),
            say!(
                "{0} is the zero vector, so it points nowhere and defines no axis",
                name
            ),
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
    read: Reader<'_>,
) -> Result<[[f64; N]; N], FieldError> {
    let mut r = [[0.0; N]; N];
    for i in 0..N {
        for j in 0..N {
            r[i][j] = number(
                &format!("{prefix}.{i}.{j}"),
                say!("The entry in row {0}, column {1}", i + 1, j + 1),
                &texts[i][j],
                read,
            )?;
        }
    }
    Ok(r)
}

/// 16 numbers, row by row, as a matrix; refuses any other count and non-finite entries.
pub fn rows_from_slice(m: &[f64]) -> Result<crate::base::matrix::Rows4, FieldError> {
    if m.len() != 16 || m.iter().any(|e| !e.is_finite()) {
        return Err(FieldError::new(
            "m",
            "The matrix must be 16 finite numbers, row by row",
        ));
    }
    let mut r = [[0.0; 4]; 4];
    for (k, e) in m.iter().enumerate() {
        r[k / 4][k % 4] = *e;
    }
    Ok(r)
}
