//! Numbers typed as expressions: `30°`, `pi/6`, `sqrt(3)/2`, `2·cos(45 deg)`, `1.5e-3`.
//!
//! Grammar (precedence from low to high; `^` is right-associative and binds tighter than a
//! leading minus, so −2^2 = −4):
//!
//! ```text
//! sum     := product (("+" | "-" | "−") product)*
//! product := unary (("*" | "×" | "·" | "/" | "÷") unary | implicit | unit)*
//!                                                      (2pi, 3sqrt(2), 2(1+1), pi/6 rad)
//! unit    := "°" | "deg" | "rad"      (applies to the product before it: pi/6 rad = (pi/6) rad)
//! unary   := ("-" | "−" | "+") unary | power
//! power   := atom ("^" unary)?
//! atom    := number | "pi" | "π" | "e" | "(" sum ")" | function "(" sum ("," sum)? ")"
//!          | function power unit*  (sin 30°)  | "√" atom
//! ```
//!
//! Functions: sqrt, sin, cos, tan, cot, sec, csc, asin, acos, atan, atan2(y, x), abs, ln, exp.
//!
//! Angles are read as on a scientific calculator in the page's angle mode ([`AngleUnit`]): in
//! degree mode sin/cos/tan/cot/sec/csc take degrees and asin/acos/atan/atan2 return degrees
//! (`sin(30)` = 0.5, `asin(0.5)` = 30, `atan2(1, 1)` = 45); in radian mode both are radians. A
//! unit written after a value overrides the mode: `30°` and `30 deg` are degrees, `pi/6 rad` is
//! radians, in either mode. The value of an expression is in the mode's unit wherever it is an
//! angle (`pi/6 rad` in degree mode is 30).
//!
//! The work is bounded: at most [`MAX_LEN`] characters and [`MAX_DEPTH`] nested levels, so no
//! input can make it hang or overflow the stack. Errors give the column (from 1).

use crate::base::cut;
use crate::base::surd::{Rational, Surd};
use crate::base::units::AngleUnit;

/// Longer input is refused before it is read.
pub const MAX_LEN: usize = 1000;
/// Deeper nesting (parentheses, function calls, unary signs) is refused.
pub const MAX_DEPTH: usize = 64;

/// What an expression evaluated to.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluated {
    /// The value; where it is an angle, in the mode's unit.
    pub value: f64,
    /// The text was a plain number (`-1.5`, `2e-3`), not an expression: nothing to show of how
    /// it was read.
    pub plain: bool,
    /// The value exactly, where every number in the text has an exact reading and every
    /// operation on them an exact result (see [`Exactly`]).
    pub exact: Option<Exactly>,
}

/// An exact reading of a typed value: a number of Q(√2, √3, …), or a rational multiple of π
/// (an angle in radians). Integers and fractions are exact, and so are decimals of at most four
/// places once reduced (0.3 is 3/10, 0.0625 is 1/16); a longer decimal (0.8660254, 0.707107) is
/// taken as a rounded value, and so are e, ln, exp and the trigonometric functions of angles
/// that are not standard (sin 1 in radians, cos 20°).
#[derive(Clone, Debug, PartialEq)]
pub enum Exactly {
    Number(Surd),
    Pi(Rational),
}

impl Exactly {
    /// The number, if it is one (π/6 is not, in this sense: it is an angle in radians).
    pub fn number(&self) -> Option<&Surd> {
        match self {
            Exactly::Number(n) => Some(n),
            Exactly::Pi(_) => None,
        }
    }

    /// The value in f64.
    pub fn to_f64(&self) -> f64 {
        match self {
            Exactly::Number(n) => n.to_f64(),
            Exactly::Pi(r) => r.to_f64() * std::f64::consts::PI,
        }
    }

    /// This value read as an angle in `unit`, in degrees: 30 in degree mode, π/6 in radians.
    pub fn degrees(&self, unit: AngleUnit) -> Option<Rational> {
        match (self, unit) {
            (Exactly::Number(n), AngleUnit::Deg) => n.as_rational(),
            (Exactly::Number(n), AngleUnit::Rad) if n.is_zero() => Some(Rational::ZERO),
            (Exactly::Pi(r), AngleUnit::Rad) => r.checked_mul(Rational::int(180)),
            _ => None,
        }
    }

    /// An angle of `degrees` as a value in `unit`.
    fn angle(degrees: Rational, unit: AngleUnit) -> Option<Exactly> {
        Some(match unit {
            AngleUnit::Deg => Exactly::Number(Surd::from(degrees)),
            AngleUnit::Rad => Exactly::Pi(degrees.checked_div(Rational::int(180))?),
        })
    }

    fn rational(&self) -> Option<Rational> {
        self.number()?.as_rational()
    }

    fn neg(&self) -> Option<Exactly> {
        Some(match self {
            Exactly::Number(n) => Exactly::Number(n.checked_neg()?),
            Exactly::Pi(r) => Exactly::Pi(r.checked_neg()?),
        })
    }

    fn add(&self, o: &Exactly) -> Option<Exactly> {
        Some(match (self, o) {
            (Exactly::Number(a), Exactly::Number(b)) => Exactly::Number(a.checked_add(b)?),
            (Exactly::Pi(a), Exactly::Pi(b)) => Exactly::Pi(a.checked_add(*b)?),
            (Exactly::Number(z), other) | (other, Exactly::Number(z)) if z.is_zero() => {
                other.clone()
            }
            _ => return None,
        })
    }

    fn mul(&self, o: &Exactly) -> Option<Exactly> {
        Some(match (self, o) {
            (Exactly::Number(a), Exactly::Number(b)) => Exactly::Number(a.checked_mul(b)?),
            (Exactly::Pi(p), n @ Exactly::Number(_)) | (n @ Exactly::Number(_), Exactly::Pi(p)) => {
                Exactly::Pi(p.checked_mul(n.rational()?)?)
            }
            _ => return None,
        })
    }

    fn div(&self, o: &Exactly) -> Option<Exactly> {
        Some(match (self, o) {
            (Exactly::Number(a), Exactly::Number(b)) => Exactly::Number(a.checked_div(b)?),
            (Exactly::Pi(p), n @ Exactly::Number(_)) => Exactly::Pi(p.checked_div(n.rational()?)?),
            (Exactly::Pi(a), Exactly::Pi(b)) => Exactly::Number(Surd::from(a.checked_div(*b)?)),
            _ => return None,
        })
    }

    /// x^e for a rational e = n/2 or n (|n| ≤ 64): √x to the n-th, or x to the n-th.
    fn pow(&self, e: &Exactly) -> Option<Exactly> {
        let (x, e) = (self.number()?, e.rational()?);
        let (base, n) = match e.denom() {
            1 => (x.clone(), e.numer()),
            2 => (x.sqrt()?, e.numer()),
            _ => return None,
        };
        if n.unsigned_abs() > 64 {
            return None;
        }
        let mut out = Surd::int(1);
        for _ in 0..n.unsigned_abs() {
            out = out.checked_mul(&base)?;
        }
        Some(Exactly::Number(if n < 0 { out.recip()? } else { out }))
    }
}

/// A decimal literal (`0.3`, `1.5e-3`, `12`) as a fraction, where it reduces to one whose
/// denominator is at most 10⁴ (see [`Exactly`]).
fn exact_decimal(text: &str) -> Option<Rational> {
    let (mantissa, exponent) = match text.find(['e', 'E']) {
        Some(k) => (cut(text, ..k), cut(text, k + 1..).parse::<i32>().ok()?),
        None => (text, 0),
    };
    let (whole, fraction) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    let digits = format!("{whole}{fraction}");
    let digits = digits.trim_start_matches('0');
    if digits.len() > 30 {
        return None;
    }
    // Digit by digit: i128's own reader adds its code to every build.
    let n = digits.bytes().try_fold(0i128, |n, d| {
        n.checked_mul(10)?
            .checked_add(i128::from(d.checked_sub(b'0').filter(|d| *d < 10)?))
    })?;
    let shift = exponent - fraction.len() as i32;
    if shift.unsigned_abs() > 30 {
        return None;
    }
    let ten = 10i128.checked_pow(shift.unsigned_abs())?;
    let r = if shift >= 0 {
        Rational::new(n.checked_mul(ten)?, 1)?
    } else {
        Rational::new(n, ten)?
    };
    (r.denom() <= 10_000).then_some(r)
}

/// A value as it is read: the f64 of record, and its exact reading where it has one.
#[derive(Clone, Debug)]
struct V {
    f: f64,
    x: Option<Exactly>,
}

impl V {
    fn inexact(f: f64) -> V {
        V { f, x: None }
    }

    fn with(f: f64, x: Option<Exactly>) -> V {
        V { f, x }
    }
}

/// Why an expression could not be read: the message and the column (from 1) where it went wrong.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ExprError {
    pub message: crate::messages::sentence::Sentence,
    pub column: usize,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Tok {
    Num(f64, usize, usize), // its value, and its byte range in the source (as typed)
    Ident(usize, usize),    // byte range in the source
    Op(char),
    LParen,
    RParen,
    Comma,
    End,
}

struct Lexer<'a> {
    src: &'a str,
    toks: Vec<(Tok, usize)>, // token and its column (chars, from 1)
}

fn is_ident_char(c: char) -> bool {
    c.is_alphabetic() || c == '_'
}

impl<'a> Lexer<'a> {
    fn lex(src: &'a str) -> Result<Lexer<'a>, ExprError> {
        let mut toks = Vec::new();
        let chars: Vec<(usize, char)> = src.char_indices().collect();
        let mut i = 0;
        while i < chars.len() {
            let (byte, c) = chars[i];
            let col = i + 1;
            if c.is_whitespace() {
                i += 1;
                continue;
            }
            if c.is_ascii_digit()
                || (c == '.' && chars.get(i + 1).is_some_and(|(_, d)| d.is_ascii_digit()))
            {
                let start = i;
                while i < chars.len() && (chars[i].1.is_ascii_digit() || chars[i].1 == '.') {
                    i += 1;
                }
                // An exponent: e or E, an optional sign, then digits (else the e is Euler's e).
                if i < chars.len() && matches!(chars[i].1, 'e' | 'E') {
                    let mut j = i + 1;
                    if j < chars.len() && matches!(chars[j].1, '+' | '-' | '−') {
                        j += 1;
                    }
                    if j < chars.len() && chars[j].1.is_ascii_digit() {
                        while j < chars.len() && chars[j].1.is_ascii_digit() {
                            j += 1;
                        }
                        i = j;
                    }
                }
                let end_byte = chars.get(i).map_or(src.len(), |(b, _)| *b);
                let text = cut(src, chars[start].0..end_byte).replace('−', "-");
                let v = crate::base::format::decimal(&text).ok_or_else(|| ExprError {
                    message: crate::say!(
                        "“{0}” is not a number",
                        text.chars().take(24).collect::<String>()
                    ),
                    column: start + 1,
                })?;
                toks.push((Tok::Num(v, chars[start].0, end_byte), start + 1));
                continue;
            }
            if is_ident_char(c) && c != 'π' && c != '√' {
                let start = i;
                while i < chars.len()
                    && (is_ident_char(chars[i].1) || chars[i].1.is_ascii_digit())
                    && chars[i].1 != 'π'
                {
                    i += 1;
                }
                let end_byte = chars.get(i).map_or(src.len(), |(b, _)| *b);
                toks.push((Tok::Ident(byte, end_byte), start + 1));
                continue;
            }
            let tok = match c {
                '(' | '[' => Tok::LParen,
                ')' | ']' => Tok::RParen,
                ',' => Tok::Comma,
                '+' | '-' | '−' | '*' | '×' | '·' | '⋅' | '/' | '÷' | '^' | '°' | '√' | 'π' => {
                    Tok::Op(c)
                }
                _ => {
                    return Err(ExprError {
                        message: crate::say!("unexpected “{0}”", c),
                        column: col,
                    });
                }
            };
            toks.push((tok, col));
            i += 1;
        }
        toks.push((Tok::End, chars.len() + 1));
        Ok(Lexer { src, toks })
    }
}

struct Parser<'a> {
    lex: Lexer<'a>,
    pos: usize,
    depth: usize,
    unit: AngleUnit,
    /// How many π were read so far, and how many units (°, deg, rad): an argument of sin that
    /// holds a π but no unit is ambiguous in degree mode.
    pis: usize,
    units: usize,
}

const FUNCTIONS: [&str; 14] = [
    "sqrt", "sin", "cos", "tan", "cot", "sec", "csc", "asin", "acos", "atan", "atan2", "abs", "ln",
    "exp",
];

impl<'a> Parser<'a> {
    fn peek(&self) -> Tok {
        self.lex.toks[self.pos].0
    }

    fn col(&self) -> usize {
        self.lex.toks[self.pos].1
    }

    fn ident(&self, t: Tok) -> &'a str {
        match t {
            Tok::Ident(a, b) => cut(self.lex.src, a..b),
            _ => "",
        }
    }

    fn describe(&self, t: Tok) -> crate::messages::sentence::Sentence {
        match t {
            // As typed: no number formatting in an error message.
            Tok::Num(_, a, b) => crate::say!(
                "the number {0}",
                cut(self.lex.src, a..b).chars().take(24).collect::<String>()
            ),
            Tok::Ident(..) => crate::say!("“{0}”", self.ident(t)),
            Tok::Op(c) => crate::say!("“{0}”", c),
            Tok::LParen => crate::say!("“{0}”", "("),
            Tok::RParen => crate::say!("“{0}”", ")"),
            Tok::Comma => crate::say!("“{0}”", ","),
            Tok::End => "the end".into(),
        }
    }

    fn unexpected(&self) -> ExprError {
        let t = self.peek();
        let message = match t {
            Tok::End => "the expression ends too soon".into(),
            _ => crate::say!("unexpected {0}", self.describe(t)),
        };
        ExprError {
            message,
            column: self.col(),
        }
    }

    fn enter(&mut self) -> Result<(), ExprError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(ExprError {
                message: crate::say!("more than {0} nested levels", MAX_DEPTH),
                column: self.col(),
            });
        }
        Ok(())
    }

    fn sum(&mut self) -> Result<V, ExprError> {
        self.enter()?;
        let mut v = self.product()?;
        loop {
            match self.peek() {
                Tok::Op('+') => {
                    self.pos += 1;
                    let b = self.product()?;
                    v = V::with(v.f + b.f, both(&v, &b, Exactly::add));
                }
                Tok::Op('-') | Tok::Op('−') => {
                    self.pos += 1;
                    let b = self.product()?;
                    let x = both(&v, &b, |a, b| a.add(&b.neg()?));
                    v = V::with(v.f - b.f, x);
                }
                _ => break,
            }
        }
        self.depth -= 1;
        Ok(v)
    }

    fn starts_atom(&self) -> bool {
        matches!(
            self.peek(),
            Tok::Num(..) | Tok::Ident(..) | Tok::LParen | Tok::Op('π') | Tok::Op('√')
        )
    }

    fn product(&mut self) -> Result<V, ExprError> {
        let mut v = self.unary()?;
        loop {
            match self.peek() {
                Tok::Op('°') => v = self.units(v)?,
                _ if self.is_unit() => v = self.units(v)?,
                Tok::Op('*') | Tok::Op('×') | Tok::Op('·') | Tok::Op('⋅') => {
                    self.pos += 1;
                    let b = self.unary()?;
                    v = V::with(v.f * b.f, both(&v, &b, Exactly::mul));
                }
                Tok::Op('/') | Tok::Op('÷') => {
                    self.pos += 1;
                    let col = self.col();
                    let d = self.unary()?;
                    if d.f == 0.0 {
                        return Err(ExprError {
                            message: "division by zero".into(),
                            column: col,
                        });
                    }
                    v = V::with(v.f / d.f, both(&v, &d, Exactly::div));
                }
                // Implicit multiplication: 2pi, 3sqrt(2), 2(1 + 1). Units are not factors, and two
                // numbers side by side ("1 2") are a typo rather than a product.
                _ if self.starts_atom()
                    && !self.is_unit()
                    && !matches!(self.peek(), Tok::Num(..)) =>
                {
                    let b = self.power()?;
                    v = V::with(v.f * b.f, both(&v, &b, Exactly::mul));
                }
                _ => break,
            }
        }
        Ok(v)
    }

    fn is_unit(&self) -> bool {
        matches!(self.ident(self.peek()), "deg" | "rad")
    }

    fn unary(&mut self) -> Result<V, ExprError> {
        match self.peek() {
            Tok::Op('-') | Tok::Op('−') => {
                self.pos += 1;
                self.enter()?;
                let v = self.unary()?;
                self.depth -= 1;
                Ok(V::with(-v.f, v.x.and_then(|x| x.neg())))
            }
            Tok::Op('+') => {
                self.pos += 1;
                self.enter()?;
                let v = self.unary()?;
                self.depth -= 1;
                Ok(v)
            }
            _ => self.power(),
        }
    }

    fn power(&mut self) -> Result<V, ExprError> {
        let base = self.atom()?;
        if self.peek() == Tok::Op('^') {
            self.pos += 1;
            self.enter()?;
            let e = self.unary()?;
            self.depth -= 1;
            return Ok(V::with(base.f.powf(e.f), both(&base, &e, Exactly::pow)));
        }
        Ok(base)
    }

    /// `v` followed by its unit (`°`, `deg`, `rad`), in the mode's unit. A value has one unit:
    /// a second one right after it (`30°°`, `30° rad`) is refused, not applied twice.
    fn units(&mut self, mut v: V) -> Result<V, ExprError> {
        let mut read = 0;
        loop {
            let unit = matches!(self.peek(), Tok::Op('°')) || self.is_unit();
            if unit {
                if read > 0 {
                    return Err(ExprError {
                        message: crate::say!(
                            "{0} follows another unit: an angle has one unit (30°, not 30°°)",
                            self.describe(self.peek())
                        ),
                        column: self.col(),
                    });
                }
                read += 1;
                self.units += 1;
            }
            match self.peek() {
                t if t == Tok::Op('°') || self.ident(t) == "deg" => {
                    self.pos += 1;
                    let x =
                        v.x.as_ref()
                            .and_then(|x| Exactly::angle(x.degrees(AngleUnit::Deg)?, self.unit));
                    v = V::with(self.unit.from_degrees(v.f), x);
                }
                t if self.ident(t) == "rad" => {
                    self.pos += 1;
                    let x =
                        v.x.as_ref()
                            .and_then(|x| Exactly::angle(x.degrees(AngleUnit::Rad)?, self.unit));
                    v = V::with(self.unit.from_radians(v.f), x);
                }
                _ => return Ok(v),
            }
        }
    }

    fn consume(
        &mut self,
        want: Tok,
        what: crate::messages::sentence::Sentence,
    ) -> Result<(), ExprError> {
        if self.peek() == want {
            self.pos += 1;
            Ok(())
        } else {
            let found = self.describe(self.peek());
            Err(ExprError {
                message: crate::say!("expected {0} but found {1}", what, found),
                column: self.col(),
            })
        }
    }

    fn atom(&mut self) -> Result<V, ExprError> {
        let t = self.peek();
        let col = self.col();
        match t {
            Tok::Num(v, a, b) => {
                self.pos += 1;
                let text = cut(self.lex.src, a..b).replace('−', "-");
                Ok(V::with(
                    v,
                    exact_decimal(&text).map(|r| Exactly::Number(Surd::from(r))),
                ))
            }
            Tok::Op('π') => {
                self.pos += 1;
                self.pis += 1;
                Ok(pi())
            }
            Tok::Op('√') => {
                self.pos += 1;
                self.enter()?;
                let v = self.atom()?;
                self.depth -= 1;
                checked_sqrt(v, col)
            }
            Tok::LParen => {
                self.pos += 1;
                let v = self.sum()?;
                self.consume(Tok::RParen, crate::say!("“{0}”", ")"))?;
                Ok(v)
            }
            Tok::Ident(..) => {
                let name = self.ident(t).to_ascii_lowercase();
                self.pos += 1;
                match name.as_str() {
                    "pi" => {
                        self.pis += 1;
                        return Ok(pi());
                    }
                    "e" => return Ok(V::inexact(std::f64::consts::E)),
                    _ => {}
                }
                if !FUNCTIONS.contains(&name.as_str()) {
                    return Err(ExprError {
                        message: crate::say!("“{0}” is not a known name (pi, e, sqrt, sin, cos, tan, cot, sec, csc, asin, acos, atan, atan2, abs, ln, exp)", self.ident(t).chars().take(16).collect::<String>()),
                        column: col,
                    });
                }
                let mark = (self.pis, self.units);
                if self.peek() != Tok::LParen && name != "atan2" {
                    // sin 30°, cos x: a function applied to what follows, as written on paper.
                    self.enter()?;
                    let a = self.power()?;
                    let a = self.units(a)?;
                    self.depth -= 1;
                    self.unambiguous(&name, mark, col)?;
                    return apply(&name, a, None, col, self.unit);
                }
                self.consume(Tok::LParen, crate::say!("“(” after {0}", name.as_str()))?;
                self.enter()?;
                let a = self.sum()?;
                let b = if name == "atan2" {
                    self.consume(Tok::Comma, "“,” between atan2's two arguments".into())?;
                    Some(self.sum()?)
                } else {
                    None
                };
                self.consume(Tok::RParen, crate::say!("“{0}”", ")"))?;
                self.depth -= 1;
                self.unambiguous(&name, mark, col)?;
                apply(&name, a, b, col, self.unit)
            }
            _ => Err(self.unexpected()),
        }
    }
}

impl Parser<'_> {
    /// In degree mode, sin(pi/6) would be the sine of 0.52°, almost surely not what was meant
    /// (π belongs to radians): such an argument must say its unit. `mark` is (π, units) read
    /// before the argument.
    fn unambiguous(
        &self,
        name: &str,
        mark: (usize, usize),
        column: usize,
    ) -> Result<(), ExprError> {
        let forward = matches!(name, "sin" | "cos" | "tan" | "cot" | "sec" | "csc");
        if forward && self.unit == AngleUnit::Deg && self.pis > mark.0 && self.units == mark.1 {
            return Err(ExprError {
                message: crate::say!(
                    "{0} takes degrees in degree mode, but its argument holds π, which belongs to radians: write {0}(pi/6 rad) for radians or {0}(30) for degrees",
                    name
                ),
                column,
            });
        }
        Ok(())
    }
}

fn pi() -> V {
    V::with(std::f64::consts::PI, Some(Exactly::Pi(Rational::ONE)))
}

/// `f` of both exact readings, where both have one.
fn both(a: &V, b: &V, f: impl FnOnce(&Exactly, &Exactly) -> Option<Exactly>) -> Option<Exactly> {
    f(a.x.as_ref()?, b.x.as_ref()?)
}

fn checked_sqrt(v: V, column: usize) -> Result<V, ExprError> {
    if v.f < 0.0 {
        Err(ExprError {
            message: "the square root of a negative number is not real".into(),
            column,
        })
    } else {
        let x =
            v.x.as_ref()
                .and_then(|x| Some(Exactly::Number(x.number()?.sqrt()?)));
        Ok(V::with(v.f.sqrt(), x))
    }
}

/// The standard angle (a multiple of 15° or 18°) nearest `degrees` whose exact (cos, sin) pass
/// `is`, as a value in `unit`.
fn standard(
    degrees: f64,
    unit: AngleUnit,
    is: impl Fn(&Surd, &Surd) -> Option<bool>,
) -> Option<Exactly> {
    [15.0, 18.0].into_iter().find_map(|step: f64| {
        let a = Rational::int(((degrees / step).round() * step) as i64);
        let (c, s) = (Surd::cos_deg(a)?, Surd::sin_deg(a)?);
        is(&c, &s)?.then_some(())?;
        Exactly::angle(a, unit)
    })
}

/// The exact value of `name` at exact arguments, where it has one.
fn apply_exactly(
    name: &str,
    a: &Exactly,
    b: Option<&Exactly>,
    f: f64,
    unit: AngleUnit,
) -> Option<Exactly> {
    let cos = |a: &Exactly| Surd::cos_deg(a.degrees(unit)?);
    let sin = |a: &Exactly| Surd::sin_deg(a.degrees(unit)?);
    let n = |s: Surd| Some(Exactly::Number(s));
    let degrees = unit.to_radians(f).to_degrees();
    match name {
        "sqrt" => n(a.number()?.sqrt()?),
        "sin" => n(sin(a)?),
        "cos" => n(cos(a)?),
        "tan" => n(sin(a)?.checked_div(&cos(a)?)?),
        "cot" => n(cos(a)?.checked_div(&sin(a)?)?),
        "sec" => n(cos(a)?.recip()?),
        "csc" => n(sin(a)?.recip()?),
        "asin" => standard(degrees, unit, |_, s| Some(s == a.number()?)),
        "acos" => standard(degrees, unit, |c, _| Some(c == a.number()?)),
        "atan" => standard(degrees, unit, |c, s| {
            Some(s.checked_div(c)? == *a.number()?)
        }),
        // atan2(y, x): the angle of (x, y), the same direction as (cos, sin).
        "atan2" => {
            let (y, x) = (a.number()?, b?.number()?);
            standard(degrees, unit, |c, s| {
                Some(
                    y.checked_mul(c)? == x.checked_mul(s)?
                        && y.signum()? == s.signum()?
                        && x.signum()? == c.signum()?,
                )
            })
        }
        "abs" => match a {
            Exactly::Number(x) if x.signum()? < 0 => n(x.checked_neg()?),
            Exactly::Pi(r) if r.signum() < 0 => Some(Exactly::Pi(r.checked_neg()?)),
            _ => Some(a.clone()),
        },
        _ => None, // ln and exp of exact numbers are not in the field
    }
}

/// sin and cos of an angle in `unit`. In degrees the argument is first reduced exactly (a
/// remainder of whole degrees is exact in f64) so that whole quarter turns give exactly 0 and ±1
/// (cos 90 = 0, not 6.1e-17).
fn sin_cos(a: f64, unit: AngleUnit) -> (f64, f64) {
    match unit {
        AngleUnit::Rad => a.sin_cos(),
        AngleUnit::Deg => {
            let r = a.rem_euclid(360.0);
            if r == 0.0 {
                (0.0, 1.0)
            } else if r == 90.0 {
                (1.0, 0.0)
            } else if r == 180.0 {
                (0.0, -1.0)
            } else if r == 270.0 {
                (-1.0, 0.0)
            } else {
                // (−180°, 180°]: the smaller the argument, the smaller the rounding of π/180.
                let r = if r > 180.0 { r - 360.0 } else { r };
                r.to_radians().sin_cos()
            }
        }
    }
}

fn apply(name: &str, a: V, b: Option<V>, column: usize, unit: AngleUnit) -> Result<V, ExprError> {
    let f = apply_f64(name, a.f, b.as_ref().map(|b| b.f), column, unit)?;
    let x = a.x.as_ref().and_then(|x| match &b {
        Some(b) => apply_exactly(name, x, Some(b.x.as_ref()?), f, unit),
        None => apply_exactly(name, x, None, f, unit),
    });
    Ok(V::with(f, x))
}

fn apply_f64(
    name: &str,
    a: f64,
    b: Option<f64>,
    column: usize,
    unit: AngleUnit,
) -> Result<f64, ExprError> {
    let domain = |ok: bool, what: &'static str| {
        if ok {
            Ok(())
        } else {
            Err(ExprError {
                message: what.into(),
                column,
            })
        }
    };
    Ok(match name {
        "sqrt" => return checked_sqrt(V::inexact(a), column).map(|v| v.f),
        "sin" => sin_cos(a, unit).0,
        "cos" => sin_cos(a, unit).1,
        "tan" => {
            let (s, c) = sin_cos(a, unit);
            domain(c != 0.0, "tan is undefined where cos is 0 (90°, 270°, …)")?;
            s / c
        }
        "cot" => {
            let (s, c) = sin_cos(a, unit);
            domain(s != 0.0, "cot is undefined where sin is 0 (0°, 180°, …)")?;
            c / s
        }
        "sec" => {
            let c = sin_cos(a, unit).1;
            domain(c != 0.0, "sec is undefined where cos is 0 (90°, 270°, …)")?;
            1.0 / c
        }
        "csc" => {
            let s = sin_cos(a, unit).0;
            domain(s != 0.0, "csc is undefined where sin is 0 (0°, 180°, …)")?;
            1.0 / s
        }
        "asin" => {
            domain(
                (-1.0..=1.0).contains(&a),
                "asin takes a value between −1 and 1",
            )?;
            unit.from_radians(a.asin())
        }
        "acos" => {
            domain(
                (-1.0..=1.0).contains(&a),
                "acos takes a value between −1 and 1",
            )?;
            unit.from_radians(a.acos())
        }
        "atan" => unit.from_radians(a.atan()),
        "atan2" => unit.from_radians(a.atan2(b.unwrap_or(1.0))),
        "abs" => a.abs(),
        "ln" => {
            domain(a > 0.0, "ln takes a positive value")?;
            a.ln()
        }
        _ => a.exp(), // "exp", the only name left (FUNCTIONS was checked)
    })
}

/// Evaluates an expression, reading angles in `unit` (see the module docs).
///
/// # Errors
/// Empty or too long input, a syntax error (with its column), an unknown name, a value out of a
/// function's domain, division by zero, or a result that is not a finite number.
pub fn evaluate(text: &str, unit: AngleUnit) -> Result<Evaluated, ExprError> {
    if text.chars().count() > MAX_LEN {
        return Err(ExprError {
            message: crate::say!("longer than {0} characters", MAX_LEN),
            column: MAX_LEN + 1,
        });
    }
    if text.trim().is_empty() {
        return Err(ExprError {
            message: "empty".into(),
            column: 1,
        });
    }
    let lex = Lexer::lex(text)?;
    let plain = is_plain_number(&lex);
    let mut p = Parser {
        lex,
        pos: 0,
        depth: 0,
        unit,
        pis: 0,
        units: 0,
    };
    let v = p.sum()?;
    if p.peek() != Tok::End {
        return Err(p.unexpected());
    }
    if !v.f.is_finite() {
        return Err(ExprError {
            message: "the result is too large for a 64-bit number (or not a number)".into(),
            column: 1,
        });
    }
    // The exact reading is kept only where it is the value read in f64 (a few ε of the larger
    // of the two): never an exact form of another number. They differ only where the f64 sum
    // lost digits (1e15 + 0.3 − 1e15 is 0.25 in f64), and then the f64 value is the one shown.
    let exact = v.x.filter(|x| {
        let e = x.to_f64();
        (e - v.f).abs() <= 64.0 * f64::EPSILON * e.abs().max(v.f.abs()).max(1.0)
    });
    Ok(Evaluated {
        value: v.f,
        plain,
        exact,
    })
}

/// A number with at most a sign before it.
fn is_plain_number(lex: &Lexer) -> bool {
    let toks: Vec<Tok> = lex.toks.iter().map(|t| t.0).collect();
    matches!(
        toks.as_slice(),
        [Tok::Num(..), Tok::End] | [Tok::Op('-' | '−' | '+'), Tok::Num(..), Tok::End]
    )
}
