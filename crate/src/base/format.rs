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
//! 4. Very large values (|x| ≥ 1e15), and large ones that are not integers (|x| ≥ 1e12: their
//!    digits after the point are below what an f64 of that size carries), are shown in
//!    scientific notation (`3.752999e14`, never `375299968947541.4375`).

use std::cmp::Ordering;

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
    if x.abs() >= 1e12 {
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

/// `x` in scientific notation with `decimals` (at most 6) digits after the mantissa's point,
/// trailing zeros (and a point left bare) dropped: exactly what Rust's `format!("{:.*e}",
/// decimals, x)` writes, so trimmed (tested bit for bit against it, crate/tests/format.rs),
/// without the standard library's float formatting. The digits are rounded from `x`'s shortest round-trip digits ([`shortest`]): a
/// rounding of those can differ from a rounding of `x` itself only where they end exactly on the
/// halfway point (a tie point strictly between the two would be a shorter round-trip form), and
/// there `x` is compared with that point exactly ([`compare`]).
pub fn scientific(x: f64, decimals: u32) -> String {
    let wanted = decimals.min(6) as usize + 1;
    if x == 0.0 || !x.is_finite() {
        return if x.is_nan() {
            "NaN".into()
        } else if x.is_infinite() {
            if x > 0.0 { "inf" } else { "-inf" }.into()
        } else {
            // No sign on a zero, as in fixed notation.
            "0e0".into()
        };
    }
    let (digits, q) = shortest(x.abs());
    // x ≈ digits · 10^q; its first digit stands at 10^exponent.
    let n = decimal_length(digits);
    let mut exponent = q + n as i32 - 1;
    let mut head = digits;
    if n <= wanted && x.abs() < f64::MIN_POSITIVE {
        // A subnormal carries fewer than `wanted` digits (5e-324 is 4.94…e-324): its digits
        // exactly. A normal x lies within 2^-53 of `digits` (relatively), far inside the
        // rounding interval of any 7-digit form, so `digits` is its rounding.
        (head, exponent) = subnormal_digits(x.abs(), wanted, exponent);
    } else if n > wanted {
        let cut = 10u64.pow((n - wanted) as u32);
        head = digits / cut;
        let tail = digits % cut;
        let half = cut / 2;
        let up = match tail.cmp(&half) {
            Ordering::Greater => true,
            Ordering::Less => false,
            // On the halfway point: which side x is on, exactly; on it, to even.
            Ordering::Equal => match compare(x.abs(), digits, q) {
                Ordering::Greater => true,
                Ordering::Less => false,
                Ordering::Equal => head % 2 == 1,
            },
        };
        if up {
            head += 1;
            if head == 10u64.pow(wanted as u32) {
                head /= 10;
                exponent += 1;
            }
        }
    }
    let mut text = String::with_capacity(24);
    if x < 0.0 {
        text.push('-');
    }
    let mut body = String::with_capacity(20);
    push_digits(&mut body, head, 1);
    // ASCII digits: byte 1 is a character boundary.
    let (first, rest) = (crate::base::cut(&body, ..1), crate::base::cut(&body, 1..));
    text.push_str(first);
    let rest = rest.trim_end_matches('0');
    if !rest.is_empty() {
        text.push('.');
        text.push_str(rest);
    }
    text.push('e');
    if exponent < 0 {
        text.push('-');
    }
    push_digits(&mut text, exponent.unsigned_abs() as u64, 1);
    text
}

/// The shortest decimal digits that read back as `x` (finite, > 0), as `(digits, q)` with
/// x ≈ digits · 10^q and no trailing zero in `digits` (at most 17 digits): from ryu.
fn shortest(x: f64) -> (u64, i32) {
    let mut buffer = ryu::Buffer::new();
    let text = buffer.format_finite(x);
    let (mantissa, power) = match text.split_once('e') {
        Some((m, p)) => (m, p.parse::<i32>().unwrap_or(0)),
        None => (text, 0),
    };
    let (whole, fraction) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    let mut digits = 0u64;
    let mut q = power - fraction.len() as i32;
    for b in whole.bytes().chain(fraction.bytes()) {
        digits = digits * 10 + u64::from(b - b'0');
    }
    while digits != 0 && digits % 10 == 0 {
        digits /= 10;
        q += 1;
    }
    (digits, q)
}

/// A subnormal x's first `wanted` significant digits, rounded exactly (ties to even), and the
/// power of ten of the first, starting from a guess `k` one off at most: x = m·2^-1074, so
/// x·10^s = m·5^s / 2^(1074−s), whose whole part and remainder are read off the big integer.
fn subnormal_digits(x: f64, wanted: usize, mut k: i32) -> (u64, i32) {
    let m = x.to_bits() & ((1 << 52) - 1);
    let low = 10u64.pow(wanted as u32 - 1);
    loop {
        let s = wanted as i32 - 1 - k;
        let mut n = Big::from(m);
        n.times_five_to(s as u32);
        let (head, rest) = n.split_at_bit((1074 - s) as u32);
        if head < low {
            k -= 1;
        } else if head >= low * 10 {
            k += 1;
        } else {
            let up = rest == Ordering::Greater || (rest == Ordering::Equal && head % 2 == 1);
            return match head + u64::from(up) {
                h if h == low * 10 => (low, k + 1),
                h => (h, k),
            };
        }
    }
}

fn decimal_length(mut n: u64) -> usize {
    let mut length = 1;
    while n >= 10 {
        n /= 10;
        length += 1;
    }
    length
}

/// `|x|` as m·2^e exactly (m < 2^53): the bits of a finite f64.
fn parts(x: f64) -> (u64, i32) {
    let bits = x.to_bits();
    let biased = ((bits >> 52) & 0x7ff) as i32;
    let fraction = bits & ((1 << 52) - 1);
    if biased == 0 {
        (fraction, -1074)
    } else {
        (fraction | 1 << 52, biased - 1075)
    }
}

/// `x` (finite, > 0) against digits · 10^q, exactly: x = m·2^e, and both sides are multiplied by
/// 2^a·5^b until every power is whole, then compared as big integers (at most ~2,100 bits).
fn compare(x: f64, digits: u64, q: i32) -> Ordering {
    let (m, e) = parts(x);
    // m·2^e against digits·2^q·5^q.
    let a = 0.max(-e).max(-q);
    let b = 0.max(-q);
    let mut left = Big::from(m);
    left.times_five_to(b as u32);
    left.shift_left((e + a) as u32);
    let mut right = Big::from(digits);
    right.times_five_to((q + b) as u32);
    right.shift_left((q + a) as u32);
    left.cmp(&right)
}

/// A natural number in base 2^32, least significant limb first, for [`compare`] only.
#[derive(PartialEq, Eq)]
struct Big(Vec<u32>);

impl Big {
    fn from(n: u64) -> Big {
        Big(vec![n as u32, (n >> 32) as u32])
    }

    fn times(&mut self, k: u32) {
        let mut carry = 0u64;
        for limb in &mut self.0 {
            let t = u64::from(*limb) * u64::from(k) + carry;
            *limb = t as u32;
            carry = t >> 32;
        }
        if carry != 0 {
            self.0.push(carry as u32);
        }
    }

    fn times_five_to(&mut self, mut n: u32) {
        // 5^13 < 2^32.
        while n >= 13 {
            self.times(1_220_703_125);
            n -= 13;
        }
        self.times(5u32.pow(n));
    }

    fn shift_left(&mut self, n: u32) {
        let (limbs, bits) = ((n / 32) as usize, n % 32);
        if bits != 0 {
            self.times(1 << bits);
        }
        self.0.splice(0..0, std::iter::repeat_n(0, limbs));
    }

    /// This number divided by 2^bit: its whole part (which must fit 64 bits), and its remainder
    /// against one half.
    fn split_at_bit(&self, bit: u32) -> (u64, Ordering) {
        let limb = |i: usize| u64::from(self.0.get(i).copied().unwrap_or(0));
        let (at, offset) = ((bit / 32) as usize, bit % 32);
        // Bits bit .. bit + 64 of the 96 read from the three limbs there.
        let window =
            u128::from(limb(at)) | u128::from(limb(at + 1)) << 32 | u128::from(limb(at + 2)) << 64;
        let whole = (window >> offset) as u64;
        let bit_set = |b: u32| limb((b / 32) as usize) >> (b % 32) & 1 == 1;
        let half = bit - 1;
        let rest = if !bit_set(half) {
            Ordering::Less
        } else if (0..half).any(bit_set) {
            Ordering::Greater
        } else {
            Ordering::Equal
        };
        (whole, rest)
    }

    fn trimmed(&self) -> &[u32] {
        let end = self.0.iter().rposition(|&l| l != 0).map_or(0, |i| i + 1);
        &self.0[..end]
    }
}

impl PartialOrd for Big {
    fn partial_cmp(&self, other: &Big) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Big {
    fn cmp(&self, other: &Big) -> Ordering {
        let (a, b) = (self.trimmed(), other.trimmed());
        a.len()
            .cmp(&b.len())
            .then_with(|| a.iter().rev().cmp(b.iter().rev()))
    }
}

/// `x` rounded to `precision` digits after the decimal point, with its trailing zeros (and a
/// point left bare) dropped and no sign on a zero: exactly what `format!("{:.*}", precision, x)`
/// writes, so trimmed (tested bit for bit against it, crate/tests/format.rs), without the
/// standard library's float formatting,
/// for |x| < 1e18 (the formatter asks for |x| < 1e15 only) and a precision of at most
/// [`MAX_PRECISION`] (more is taken as that); a value outside that range is written in scientific
/// notation ([`scientific`]). x = m·2^e exactly, so x·10^precision = m·10^precision·2^e, and
/// m·10^precision < 2^53·2^50 (times 2^e ≤ 2^7 where e ≥ 0) is exact in 128 bits: the integer
/// nearest to it, ties to even (as Rust rounds), is found exactly, with no floating-point step.
pub fn fixed(x: f64, precision: u32) -> String {
    let precision = precision.min(MAX_PRECISION);
    if !(x.abs() < 1e18) {
        return scientific(x, precision);
    }
    let (m, e) = parts(x);
    let scale = 10u64.pow(precision);
    let scaled = m as u128 * scale as u128;
    let rounded = if e >= 0 {
        // x ≥ 2^52 (a normal x with e ≥ 0), below 1e18 < 2^60 so e ≤ 7: an integer, with
        // nothing to round.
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
    // Below 1e18·10^15 + 1: the integer part is below 2^60 and the decimals below 10^15.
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

/// How numbers are shown: the precision, and whether exact forms (√3/2) replace decimals where a
/// value is exact to within 1e-12 ([`crate::base::exact`]).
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

    /// As [`Display::text`], with every minus sign the typographic one (U+2212), as a value is
    /// shown on the page (`−0.5`, `−(3√3 − 1)/9`); copies keep ASCII `-`.
    pub fn shown(&self, x: f64) -> String {
        self.text(x).replace('-', "−")
    }

    /// As [`Display::text`], except that a non-zero value is never shown as `0` (a value a
    /// message is about: 1e-200 times a rotation, det R = −1e-20).
    pub fn text_nonzero(&self, x: f64) -> String {
        if x != 0.0 && x.is_finite() && x.abs() <= INTEGER_TOLERANCE {
            number_nonzero(x, self.precision)
        } else {
            self.text(x)
        }
    }

    /// The exact form `x` is shown in, if the display asks for exact forms and it has one: the
    /// exact value computed for it in this request ([`crate::base::surd::known`]), else one
    /// recognised from its digits ([`crate::base::exact`]). Integers are left to the formatter.
    pub fn exact_form(&self, x: f64) -> Option<crate::base::exact::Exact> {
        if !self.exact {
            return None;
        }
        match crate::base::surd::known_form(x) {
            Some(form) => form,
            None => crate::base::exact::exact(x),
        }
    }
}

/// The nearest `f64` to a decimal literal, `[+-]? (d+ (. d*)? | . d+) ([eE] [+-]? d+)?` (the
/// grammar of Rust's own reader, without its words `inf` and `NaN`), or `None` for any other text.
/// The one place where text becomes a float: the expression reader's literals and the JSON
/// reader's numbers. In the wasm build the engine reads it (`parseFloat`, correctly rounded, as
/// Rust's reader is: crate/tests/expression.rs compares the two on 200,000 literals), so the
/// module carries no float-reading code of its own, nor that code's 10 KB table of powers of
/// five; natively, Rust's reader.
pub fn decimal(text: &str) -> Option<f64> {
    let b = text.as_bytes();
    let digits = |i: &mut usize| {
        let from = *i;
        while b.get(*i).is_some_and(u8::is_ascii_digit) {
            *i += 1;
        }
        *i - from
    };
    let mut i = usize::from(matches!(b.first(), Some(b'+' | b'-')));
    let mut mantissa = digits(&mut i);
    if b.get(i) == Some(&b'.') {
        i += 1;
        mantissa += digits(&mut i);
    }
    if mantissa == 0 {
        return None;
    }
    if matches!(b.get(i), Some(b'e' | b'E')) {
        i += 1;
        if matches!(b.get(i), Some(b'+' | b'-')) {
            i += 1;
        }
        if digits(&mut i) == 0 {
            return None;
        }
    }
    if i != b.len() {
        return None;
    }
    #[cfg(target_arch = "wasm32")]
    return Some(js_sys::parse_float(text));
    #[cfg(not(target_arch = "wasm32"))]
    text.parse().ok()
}
