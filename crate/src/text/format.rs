//! The one number formatter: every number the core shows (in a value or in LaTeX) goes through
//! [`number`].
//!
//! Rules, in order:
//! 1. A value within [`INTEGER_TOLERANCE`] of an integer is shown as that integer, so `−0`,
//!    `6.1e-17` (cos 90° in f64) and `0.9999999999999999` are shown as `0`, `0` and `1`.
//! 2. Otherwise the value is rounded to `precision` digits after the decimal point and trailing
//!    zeros are dropped (`0.866025`, `0.5`).
//! 3. A value too small to show at that precision (but not noise) is shown in scientific
//!    notation (`3.2e-9`), so that a small non-zero entry never looks like an exact zero.
//!    It shows no digit below [`ABSOLUTE_NOISE`]: the core's values come from sums of terms of
//!    size about 1, whose rounding leaves an absolute error of a few ε in each, so a small value
//!    made by cancellation (1 − cos θ, a difference of products) carries no digit below that
//!    (4.1271625e-9 is shown 4.12716e-9, not 4.127163e-9 from a computed 4.12716296e-9).
//! 4. Very large values (|x| ≥ 1e15) are shown in scientific notation.

/// Values closer than this to an integer are shown as the integer (floating-point noise).
pub const INTEGER_TOLERANCE: f64 = 1e-12;

/// The absolute size below which a shown digit would be rounding (≈ 45 ε): small values in
/// scientific notation stop at this digit.
pub const ABSOLUTE_NOISE: f64 = 1e-14;

/// The default number of digits after the decimal point.
pub const DEFAULT_PRECISION: u32 = 6;

/// The largest precision accepted; f64 carries about 17 significant digits.
pub const MAX_PRECISION: u32 = 15;

/// Formats `x` for display with `precision` digits after the decimal point (clamped to
/// 1..=[`MAX_PRECISION`]). Non-finite values are shown as `NaN`, `∞` or `−∞` (they should never
/// reach the formatter: inputs are checked first).
pub fn number(x: f64, precision: u32) -> String {
    if x.is_nan() {
        return "NaN".to_string();
    }
    if x.is_infinite() {
        return if x > 0.0 {
            "∞".into()
        } else {
            "−∞".into()
        };
    }
    let precision = precision.clamp(1, MAX_PRECISION);
    let nearest = x.round();
    if (x - nearest).abs() <= INTEGER_TOLERANCE && nearest.abs() < 1e15 {
        // An integer below 1e15 is exact as an i64 (and shown as Rust shows the f64); `+ 0.0`
        // turns −0 into +0.
        return ((nearest + 0.0) as i64).to_string();
    }
    if x.abs() >= 1e15 {
        return scientific(x, precision);
    }
    let trimmed = fixed(x, precision);
    if trimmed == "0" {
        // Not noise (rule 1 did not apply) but below the chosen precision: as many digits as
        // lie above the absolute noise (rule 3).
        let exponent = x.abs().log10().floor();
        let supported = (exponent - ABSOLUTE_NOISE.log10()).max(0.0) as u32;
        return scientific(x, precision.min(supported));
    }
    trimmed
}

/// As [`number`], except that a non-zero value is never shown as `0`: values that rule 1 would
/// round to 0 (|x| ≤ 1e-12) are shown in scientific notation instead. For quantities whose
/// being zero or not decides a branch of the derivation (the 7-matrix method's d).
pub fn number_nonzero(x: f64, precision: u32) -> String {
    if x != 0.0 && x.is_finite() && x.abs() <= INTEGER_TOLERANCE {
        scientific(x, precision)
    } else {
        number(x, precision)
    }
}

/// `x` in scientific notation with `decimals` (at most 6) digits after the mantissa's point.
fn scientific(x: f64, decimals: u32) -> String {
    let s = format!("{:.*e}", decimals.min(6) as usize, x);
    match s.split_once('e') {
        Some((mantissa, exponent)) => format!("{}e{}", trim_zeros(mantissa), exponent),
        None => s,
    }
}

/// `x` rounded to `precision` digits after the decimal point, with its trailing zeros (and a
/// point left bare) dropped and no sign on a zero: exactly `trim_zeros(&format!("{:.*}", precision,
/// x))` (tested bit for bit against it, crate/tests/format.rs), without the formatting machinery,
/// for the formatter's common case (|x| < 1e15, precision ≤ 15; anything else goes through
/// Rust's formatting). x = m·2^e exactly, so x·10^precision = m·10^precision·2^e, and
/// m·10^precision < 2^53·2^50 is exact in 128 bits: the integer nearest to it, ties to even (as
/// Rust rounds), is found exactly, with no floating-point step.
pub fn fixed(x: f64, precision: u32) -> String {
    if !(x.abs() < 1e15) || precision > MAX_PRECISION {
        return trim_zeros(&format!("{:.*}", precision as usize, x));
    }
    let bits = x.to_bits();
    let biased = ((bits >> 52) & 0x7ff) as i32;
    let fraction = bits & ((1 << 52) - 1);
    let (m, e) = if biased == 0 {
        (fraction, -1074)
    } else {
        (fraction | 1 << 52, biased - 1075)
    };
    let scale = 10u64.pow(precision);
    let scaled = m as u128 * scale as u128;
    let rounded = if e >= 0 {
        // Never below 1e15 (a normal x with e ≥ 0 is at least 2^52), kept so that the function
        // is total: an integer, with nothing to round.
        scaled << e
    } else if e <= -128 {
        // Below 2^103·2^-128: less than half a unit of the last digit.
        0
    } else {
        let shift = (-e) as u32;
        let whole = scaled >> shift;
        let rest = scaled & ((1u128 << shift) - 1);
        let half = 1u128 << (shift - 1);
        if rest > half || (rest == half && whole & 1 == 1) {
            whole + 1
        } else {
            whole
        }
    };
    // Below 1e15·10^15 + 1: the two parts fit u64.
    let integer = (rounded / scale as u128) as u64;
    let mut decimals = (rounded % scale as u128) as u64;
    let mut digits = precision;
    while digits > 0 && decimals % 10 == 0 {
        decimals /= 10;
        digits -= 1;
    }
    let mut out = String::with_capacity(24);
    if x.is_sign_negative() && rounded != 0 {
        out.push('-');
    }
    push_digits(&mut out, integer, 1);
    if digits > 0 {
        out.push('.');
        push_digits(&mut out, decimals, digits);
    }
    out
}

/// `n` in decimal, with leading zeros up to `width` digits.
fn push_digits(out: &mut String, mut n: u64, width: u32) {
    let mut buffer = [b'0'; 20];
    let mut at = buffer.len();
    while n > 0 || buffer.len() - at < width as usize {
        at -= 1;
        buffer[at] = b'0' + (n % 10) as u8;
        n /= 10;
    }
    // ASCII digits only.
    out.extend(buffer[at..].iter().map(|&b| b as char));
}

fn trim_zeros(s: &str) -> String {
    if !s.contains('.') {
        return s.to_string();
    }
    let t = s.trim_end_matches('0').trim_end_matches('.');
    if t == "-0" {
        "0".to_string()
    } else {
        t.to_string()
    }
}

/// How numbers are shown: the precision, and whether exact forms (√3/2) replace decimals where a
/// value is exact to within 1e-12 ([`crate::text::exact`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Display {
    pub precision: u32,
    pub exact: bool,
}

impl Default for Display {
    fn default() -> Self {
        Display {
            precision: DEFAULT_PRECISION,
            exact: false,
        }
    }
}

impl Display {
    /// The number as text.
    pub fn text(&self, x: f64) -> String {
        match self.exact_form(x) {
            Some(e) => e.text,
            None => number(x, self.precision),
        }
    }

    /// The number as a formula node: an exact form as its fraction and roots, a decimal as a
    /// number (m × 10^e in scientific notation).
    pub fn node(&self, x: f64) -> crate::steps::math::Node {
        use crate::steps::math::Node;
        thread_local! {
            /// A derivation shows the same numbers many times (a 7-matrix edit asks for ~590
            /// nodes, ~70 of them new): each node as it was made, by the number's bits and the
            /// display (the node depends on nothing else).
            static NODES: std::cell::RefCell<crate::text::BitsMap<(u64, u32, bool), Node>> =
                std::cell::RefCell::new(Default::default());
        }
        let key = (x.to_bits(), self.precision, self.exact);
        if let Some(hit) = NODES.with(|c| c.borrow().get(&key).cloned()) {
            return hit;
        }
        let made = match self.exact_form(x) {
            Some(e) => {
                crate::steps::math::parse(&e.latex).unwrap_or_else(|_| Node::number(&e.text))
            }
            None => Node::number(&number(x, self.precision)),
        };
        NODES.with(|c| crate::text::remember(&mut c.borrow_mut(), key, made.clone()));
        made
    }

    /// Numbers with `separator` (LaTeX of the core's) between them.
    pub fn list(&self, xs: &[f64], separator: &'static str) -> crate::steps::math::Node {
        crate::steps::math::Node::join(xs.iter().map(|&x| self.node(x)), separator)
    }

    /// A matrix of numbers, row by row.
    pub fn grid<'a>(&self, rows: impl Iterator<Item = &'a [f64]>) -> crate::steps::math::Node {
        crate::steps::math::Node::matrix(
            rows.map(|r| r.iter().map(|&x| self.node(x)).collect())
                .collect(),
        )
    }

    /// A column vector.
    pub fn column(&self, values: &[f64]) -> crate::steps::math::Node {
        crate::steps::math::Node::matrix(values.iter().map(|&x| vec![self.node(x)]).collect())
    }

    fn exact_form(&self, x: f64) -> Option<crate::text::exact::Exact> {
        if self.exact {
            crate::text::exact::exact(x)
        } else {
            None
        }
    }
}
