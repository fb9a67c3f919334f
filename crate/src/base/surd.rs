//! Exact numbers of the lecture's answers, computed rather than recognised: the elements of
//! Q(√p₁, …, √pₖ), sums of rational multiples of square roots of squarefree integers over one
//! common denominator, such as (4 − 2√3 − 3√14)/28 or √182/14.
//!
//! The four operations (division rationalises the denominator), the sign and comparison, the
//! square root of a non-negative rational, cos and sin of the standard angles (multiples of 15°
//! in Q(√2, √3); the multiples of 18° whose values lie in Q(√5)), and the value as an f64 within
//! 1 ulp. Every number is a [`Rational`] over i128, and every operation is checked: an overflow,
//! a radicand past [`MAX_RADICAND`] or more than [`MAX_TERMS`] terms gives `None` ("not exact")
//! instead of a wrong or a slow answer. Nothing here panics.
//!
//! The written form is one fraction over the common denominator, its terms in the order of
//! their radicands (1, √2, √3, √6, √14, …), each radical simplified (√12 is 2√3), and a minus
//! sign in front where every term is negative: `(4 - 2√3 - 3√14)/28`, `-(1 + √3)/2`, `√182/14`.

use crate::base::exact::Exact;

/// The largest radicand kept (√p·√q of two kept radicands may exceed it: then not exact).
pub const MAX_RADICAND: u64 = 1_000_000_000;
/// The most terms a number keeps (Q(√2, √3, √7, √11, √13) has 32).
pub const MAX_TERMS: usize = 32;

fn gcd(a: i128, b: i128) -> i128 {
    let (mut a, mut b) = (a.unsigned_abs(), b.unsigned_abs());
    while b != 0 {
        (a, b) = (b, a % b);
    }
    // gcd(i128::MIN, 0) is 2¹²⁷, which is no i128: treated as no common factor.
    i128::try_from(a).unwrap_or(1)
}

fn gcd_u64(mut a: u64, mut b: u64) -> u64 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

/// A fraction n/d in lowest terms with d ≥ 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Rational {
    n: i128,
    d: i128,
}

impl Rational {
    pub const ZERO: Rational = Rational { n: 0, d: 1 };
    pub const ONE: Rational = Rational { n: 1, d: 1 };

    /// n/d in lowest terms; None for d = 0 (or a sign that does not fit).
    pub fn new(n: i128, d: i128) -> Option<Rational> {
        if d == 0 {
            return None;
        }
        let g = gcd(n, d).max(1);
        let (n, d) = (n / g, d / g);
        if d < 0 {
            Some(Rational {
                n: n.checked_neg()?,
                d: d.checked_neg()?,
            })
        } else {
            Some(Rational { n, d })
        }
    }

    pub fn int(n: i64) -> Rational {
        Rational { n: n as i128, d: 1 }
    }

    pub fn numer(self) -> i128 {
        self.n
    }

    pub fn denom(self) -> i128 {
        self.d
    }

    pub fn is_zero(self) -> bool {
        self.n == 0
    }

    /// −1, 0 or 1.
    pub fn signum(self) -> i32 {
        self.n.signum() as i32
    }

    /// The integer it is, if it is one.
    pub fn as_int(self) -> Option<i128> {
        (self.d == 1).then_some(self.n)
    }

    pub fn checked_neg(self) -> Option<Rational> {
        Some(Rational {
            n: self.n.checked_neg()?,
            d: self.d,
        })
    }

    pub fn checked_add(self, o: Rational) -> Option<Rational> {
        let g = gcd(self.d, o.d).max(1);
        let n = self
            .n
            .checked_mul(o.d / g)?
            .checked_add(o.n.checked_mul(self.d / g)?)?;
        Rational::new(n, self.d.checked_mul(o.d / g)?)
    }

    pub fn checked_sub(self, o: Rational) -> Option<Rational> {
        self.checked_add(o.checked_neg()?)
    }

    pub fn checked_mul(self, o: Rational) -> Option<Rational> {
        let (g1, g2) = (gcd(self.n, o.d).max(1), gcd(o.n, self.d).max(1));
        Rational::new(
            (self.n / g1).checked_mul(o.n / g2)?,
            (self.d / g2).checked_mul(o.d / g1)?,
        )
    }

    /// 1/r; None for 0.
    pub fn recip(self) -> Option<Rational> {
        Rational::new(self.d, self.n)
    }

    pub fn checked_div(self, o: Rational) -> Option<Rational> {
        self.checked_mul(o.recip()?)
    }

    /// The value, within 1 ulp (a double-double quotient, rounded once).
    pub fn to_f64(self) -> f64 {
        dd_div(dd_int(self.n), dd_int(self.d)).round()
    }

    /// The nearest integer below or at r.
    pub fn floor(self) -> i128 {
        self.n.div_euclid(self.d)
    }
}

/// An element of Q(√p₁, …, √pₖ): Σ cᵢ√kᵢ / den, the kᵢ squarefree and increasing (k = 1 is the
/// rational part), no cᵢ zero, den ≥ 1, and no factor common to den and every cᵢ.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Surd {
    terms: Vec<(u64, i128)>,
    den: i128,
}

impl From<Rational> for Surd {
    fn from(r: Rational) -> Surd {
        Surd {
            terms: if r.n == 0 { Vec::new() } else { vec![(1, r.n)] },
            den: r.d,
        }
    }
}

impl Surd {
    pub fn zero() -> Surd {
        Surd::from(Rational::ZERO)
    }

    pub fn int(n: i64) -> Surd {
        Surd::from(Rational::int(n))
    }

    /// Σ cᵢ√kᵢ / den from terms in any order, each kᵢ squarefree and at most
    /// [`MAX_RADICAND`], equal radicands merged; None past the bounds.
    fn new(mut terms: Vec<(u64, i128)>, den: i128) -> Option<Surd> {
        if den == 0 {
            return None;
        }
        // Merged into order by binary search (a general sort would add its code to every
        // build for lists of a few dozen terms).
        let mut merged: Vec<(u64, i128)> = Vec::with_capacity(terms.len());
        for (k, c) in terms.drain(..) {
            let at = merged.partition_point(|t| t.0 < k);
            match merged.get_mut(at) {
                Some(t) if t.0 == k => t.1 = t.1.checked_add(c)?,
                _ => merged.insert(at, (k, c)),
            }
        }
        merged.retain(|t| t.1 != 0);
        if merged.len() > MAX_TERMS {
            return None;
        }
        let g = merged.iter().fold(den, |g, t| gcd(g, t.1)).max(1);
        let sign = if den < 0 { -1 } else { 1 };
        let g = g * sign;
        for t in &mut merged {
            t.1 /= g;
        }
        Some(Surd {
            terms: merged,
            den: den.checked_div(g)?,
        })
    }

    /// √r for a rational r ≥ 0 (√(13/14) = √182/14); None for r < 0, or for a numerator and
    /// denominator whose product has a factor past trial division ([`square_part`]).
    pub fn sqrt_rational(r: Rational) -> Option<Surd> {
        if r.n < 0 {
            return None;
        }
        if r.n == 0 {
            return Some(Surd::zero());
        }
        // √(n/d) = √(n·d)/d, and n·d = s²·k with k squarefree.
        let (s, k) = square_part(r.n.checked_mul(r.d)?)?;
        Surd::new(vec![(k, s)], r.d)
    }

    /// The rational it is, if it has no radical.
    pub fn as_rational(&self) -> Option<Rational> {
        match self.terms.as_slice() {
            [] => Some(Rational::ZERO),
            [(1, c)] => Rational::new(*c, self.den),
            _ => None,
        }
    }

    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// The terms cᵢ√kᵢ/den, as (kᵢ, cᵢ/den), in increasing kᵢ.
    pub fn terms(&self) -> impl Iterator<Item = (u64, Rational)> + '_ {
        self.terms
            .iter()
            .filter_map(|&(k, c)| Some((k, Rational::new(c, self.den)?)))
    }

    pub fn checked_neg(&self) -> Option<Surd> {
        let terms = self
            .terms
            .iter()
            .map(|&(k, c)| Some((k, c.checked_neg()?)))
            .collect::<Option<Vec<_>>>()?;
        Some(Surd {
            terms,
            den: self.den,
        })
    }

    pub fn checked_add(&self, o: &Surd) -> Option<Surd> {
        let g = gcd(self.den, o.den).max(1);
        let (a, b) = (o.den / g, self.den / g);
        let mut terms = Vec::with_capacity(self.terms.len() + o.terms.len());
        for &(k, c) in &self.terms {
            terms.push((k, c.checked_mul(a)?));
        }
        for &(k, c) in &o.terms {
            terms.push((k, c.checked_mul(b)?));
        }
        Surd::new(terms, self.den.checked_mul(a)?)
    }

    pub fn checked_sub(&self, o: &Surd) -> Option<Surd> {
        self.checked_add(&o.checked_neg()?)
    }

    pub fn checked_mul(&self, o: &Surd) -> Option<Surd> {
        let mut terms = Vec::with_capacity(self.terms.len() * o.terms.len());
        for &(k1, c1) in &self.terms {
            for &(k2, c2) in &o.terms {
                // √k₁·√k₂ = g·√((k₁/g)(k₂/g)) with g = gcd(k₁, k₂): squarefree again.
                let g = gcd_u64(k1, k2);
                let k = (k1 / g).checked_mul(k2 / g)?;
                if k > MAX_RADICAND {
                    return None;
                }
                terms.push((k, c1.checked_mul(c2)?.checked_mul(g as i128)?));
            }
        }
        Surd::new(terms, self.den.checked_mul(o.den)?)
    }

    pub fn mul_rational(&self, r: Rational) -> Option<Surd> {
        self.checked_mul(&Surd::from(r))
    }

    /// This number with the sign of every term whose radicand the prime p divides flipped (the
    /// conjugate √p ↦ −√p).
    fn conjugate(&self, p: u64) -> Option<Surd> {
        let terms = self
            .terms
            .iter()
            .map(|&(k, c)| Some((k, if k % p == 0 { c.checked_neg()? } else { c })))
            .collect::<Option<Vec<_>>>()?;
        Some(Surd {
            terms,
            den: self.den,
        })
    }

    /// A prime that divides one of the radicands, if there is a radical.
    fn a_prime(&self) -> Option<u64> {
        let k = self.terms.iter().map(|t| t.0).max().filter(|&k| k > 1)?;
        Some(smallest_factor(k))
    }

    /// 1/x, the denominator rationalised: x times its conjugates over each prime of its
    /// radicands is rational. The work is done on integer coefficients with their common
    /// factor taken out at each step, so that the numbers grow no more than the norm of x does.
    /// None for 0 or past the bounds.
    pub fn recip(&self) -> Option<Surd> {
        if self.is_zero() {
            return None;
        }
        // 1/x = den/N for x = N/den; then 1/N = (conjugates)/(N·conjugates).
        let mut scale = Rational::new(self.den, 1)?;
        let (g, mut x) = self.primitive();
        scale = scale.checked_div(Rational::new(g, 1)?)?;
        let mut times = Surd::int(1);
        while let Some(p) = x.a_prime() {
            let c = x.conjugate(p)?;
            let (gt, t) = times.checked_mul(&c)?.primitive();
            let (gx, y) = x.checked_mul(&c)?.primitive();
            scale = scale.checked_mul(Rational::new(gt, gx)?)?;
            (times, x) = (t, y);
        }
        times.mul_rational(scale.checked_div(x.as_rational()?)?)
    }

    /// The numerator's common factor g and N/g (den 1): x = g·(N/g)/den.
    fn primitive(&self) -> (i128, Surd) {
        let g = self.terms.iter().fold(0, |g, t| gcd(g, t.1)).max(1);
        let terms = self.terms.iter().map(|&(k, c)| (k, c / g)).collect();
        (g, Surd { terms, den: 1 })
    }

    pub fn checked_div(&self, o: &Surd) -> Option<Surd> {
        self.checked_mul(&o.recip()?)
    }

    /// −1, 0 or 1, exactly: from the value where it is far from 0, else from x = a + b√p as
    /// sign(a) or, where a and b differ in sign, sign(a)·sign(a² − p·b²), in the smaller field.
    pub fn signum(&self) -> Option<i32> {
        if self.is_zero() {
            return Some(0);
        }
        let (v, bound) = self.value_and_bound();
        if v.hi.abs() > bound {
            return Some(if v.hi > 0.0 { 1 } else { -1 });
        }
        let p = match self.a_prime() {
            Some(p) => p,
            None => return Some(self.terms.first()?.1.signum() as i32),
        };
        let (mut a, mut b) = (Vec::new(), Vec::new());
        for &(k, c) in &self.terms {
            if k % p == 0 {
                b.push((k / p, c));
            } else {
                a.push((k, c));
            }
        }
        let (a, b) = (Surd::new(a, self.den)?, Surd::new(b, self.den)?);
        let (sa, sb) = (a.signum()?, b.signum()?);
        if sa == 0 || sb == 0 || sa == sb {
            return Some(if sa == 0 { sb } else { sa });
        }
        let pb2 = b
            .checked_mul(&b)?
            .mul_rational(Rational::new(p as i128, 1)?)?;
        Some(sa * a.checked_mul(&a)?.checked_sub(&pb2)?.signum()?)
    }

    /// −1, 0 or 1 as self is below, at or above o.
    pub fn compare(&self, o: &Surd) -> Option<i32> {
        self.checked_sub(o)?.signum()
    }

    /// √x where x is a rational square (|u|² of an integer axis); None otherwise.
    pub fn sqrt(&self) -> Option<Surd> {
        Surd::sqrt_rational(self.as_rational()?)
    }

    /// The value as a double-double, and a bound on its error.
    fn value_and_bound(&self) -> (Dd, f64) {
        let den = dd_int(self.den);
        let mut sum = Dd::ZERO;
        let mut size = 0.0;
        for &(k, c) in &self.terms {
            let term = dd_mul(dd_div(dd_int(c), den), dd_sqrt(k));
            size += term.hi.abs();
            sum = dd_add(sum, term);
        }
        // Each term is within a few units of 2⁻¹⁰⁴ of itself, and so is each partial sum.
        (sum, size * 2f64.powi(-96))
    }

    /// The value, within 1 ulp where the terms do not cancel to less than 2⁻⁴⁰ of their size
    /// (double-double sums of the terms, rounded once).
    pub fn to_f64(&self) -> f64 {
        self.value_and_bound().0.round()
    }

    /// The written form, as text the calculator reads back (`(4 - 2√3 - 3√14)/28`) and as
    /// LaTeX (`\frac{4 - 2\sqrt{3} - 3\sqrt{14}}{28}`).
    pub fn form(&self) -> Exact {
        if self.terms.is_empty() {
            return Exact {
                text: "0".into(),
                latex: "0".into(),
            };
        }
        let negative = self.terms.iter().all(|t| t.1 < 0);
        let (mut text, mut latex) = (String::new(), String::new());
        for (i, &(k, c)) in self.terms.iter().enumerate() {
            let c = if negative { -c } else { c };
            let (coef, minus) = (c.unsigned_abs(), c < 0);
            if i == 0 {
                if minus {
                    text.push('-');
                    latex.push('-');
                }
            } else {
                let op = if minus { " - " } else { " + " };
                text.push_str(op);
                latex.push_str(op);
            }
            let digits = decimal(coef);
            match (coef, k) {
                (_, 1) => {
                    text.push_str(&digits);
                    latex.push_str(&digits);
                }
                (1, k) => {
                    text.push_str(&format!("√{k}"));
                    latex.push_str(&format!("\\sqrt{{{k}}}"));
                }
                (_, k) => {
                    text.push_str(&format!("{digits}√{k}"));
                    latex.push_str(&format!("{digits}\\sqrt{{{k}}}"));
                }
            }
        }
        let sign = if negative { "-" } else { "" };
        let sum = self.terms.len() > 1;
        match (self.den, sum) {
            (1, false) => Exact {
                text: format!("{sign}{text}"),
                latex: format!("{sign}{latex}"),
            },
            (1, true) if negative => Exact {
                text: format!("-({text})"),
                latex: format!("-({latex})"),
            },
            (1, true) => Exact { text, latex },
            (q, false) => {
                let q = decimal(q.unsigned_abs());
                Exact {
                    text: format!("{sign}{text}/{q}"),
                    latex: format!("{sign}\\frac{{{latex}}}{{{q}}}"),
                }
            }
            (q, true) => {
                let q = decimal(q.unsigned_abs());
                Exact {
                    text: format!("{sign}({text})/{q}"),
                    latex: format!("{sign}\\frac{{{latex}}}{{{q}}}"),
                }
            }
        }
    }

    /// cos of `degrees`, exactly where it is a standard angle: a multiple of 15° (in
    /// Q(√2, √3)), or a multiple of 18° whose cosine lies in Q(√5) (36°, 72°, 108°, …); None
    /// for any other angle (18° and 54° need nested roots).
    pub fn cos_deg(degrees: Rational) -> Option<Surd> {
        let a = degrees.as_int()?.rem_euclid(360);
        // Reduced to the first quadrant: cos(a) = ±cos(r), r in [0°, 90°].
        let (r, sign) = match a {
            0..=90 => (a, 1),
            91..=180 => (180 - a, -1),
            181..=270 => (a - 180, -1),
            _ => (360 - a, 1),
        };
        let value = match r {
            0 => Surd::int(1),
            90 => Surd::zero(),
            60 => Surd::new(vec![(1, 1)], 2)?,
            45 => Surd::new(vec![(2, 1)], 2)?,
            30 => Surd::new(vec![(3, 1)], 2)?,
            15 => Surd::new(vec![(2, 1), (6, 1)], 4)?,
            75 => Surd::new(vec![(2, -1), (6, 1)], 4)?,
            36 => Surd::new(vec![(1, 1), (5, 1)], 4)?,
            72 => Surd::new(vec![(1, -1), (5, 1)], 4)?,
            _ => return None,
        };
        if sign < 0 {
            value.checked_neg()
        } else {
            Some(value)
        }
    }

    /// sin of `degrees`, exactly where [`Surd::cos_deg`] has cos(90° − degrees).
    pub fn sin_deg(degrees: Rational) -> Option<Surd> {
        Surd::cos_deg(Rational::int(90).checked_sub(degrees)?)
    }

    /// The standard angle in [0°, 360°) whose cosine and sine these are, if there is one.
    pub fn standard_angle(cos: &Surd, sin: &Surd) -> Option<Rational> {
        let guess = sin
            .to_f64()
            .atan2(cos.to_f64())
            .to_degrees()
            .rem_euclid(360.0);
        [15.0, 18.0]
            .into_iter()
            .map(|step| ((guess / step).round() * step).rem_euclid(360.0))
            .map(|a| Rational::int(a as i64))
            .find(|&a| {
                Surd::cos_deg(a).is_some_and(|c| c == *cos)
                    && Surd::sin_deg(a).is_some_and(|s| s == *sin)
            })
    }
}

/// n in decimal digits (u128's own formatting adds its code to every build).
fn decimal(mut n: u128) -> String {
    let mut digits = Vec::new();
    loop {
        digits.push(b'0' + (n % 10) as u8);
        n /= 10;
        if n == 0 {
            break;
        }
    }
    digits.iter().rev().map(|&d| d as char).collect()
}

/// The smallest prime factor of k ≥ 2.
fn smallest_factor(k: u64) -> u64 {
    let mut p = 2;
    while p * p <= k {
        if k % p == 0 {
            return p;
        }
        p += if p == 2 { 1 } else { 2 };
    }
    k
}

/// m ≥ 1 as s²·k with k squarefree (k ≤ [`MAX_RADICAND`]); None where m has a factor past
/// trial division (up to 2¹⁴, a fraction of a millisecond) that is neither a prime below 2²⁸
/// nor a square.
fn square_part(m: i128) -> Option<(i128, u64)> {
    const TRIAL: u64 = 1 << 14;
    let mut rest = u128::try_from(m).ok()?;
    let (mut s, mut k): (u128, u128) = (1, 1);
    let mut p: u64 = 2;
    while (p as u128) * (p as u128) <= rest && p <= TRIAL {
        let q = p as u128;
        while rest % (q * q) == 0 {
            rest /= q * q;
            s = s.checked_mul(q)?;
        }
        if rest % q == 0 {
            rest /= q;
            k = k.checked_mul(q)?;
        }
        p += if p == 2 { 1 } else { 2 };
    }
    if rest > 1 {
        let r = isqrt(rest);
        if r * r == rest {
            s = s.checked_mul(r)?;
        } else if rest < (TRIAL as u128) * (TRIAL as u128) {
            // No factor up to its square root: a prime.
            k = k.checked_mul(rest)?;
        } else {
            return None;
        }
    }
    if k > MAX_RADICAND as u128 {
        return None;
    }
    Some((i128::try_from(s).ok()?, k as u64))
}

fn isqrt(n: u128) -> u128 {
    let mut r = (n as f64).sqrt() as u128;
    while r > 0 && r.checked_mul(r).is_none_or(|rr| rr > n) {
        r -= 1;
    }
    while (r + 1).checked_mul(r + 1).is_some_and(|rr| rr <= n) {
        r += 1;
    }
    r
}

/// A double-double: hi + lo with |lo| ≤ ulp(hi)/2, about 106 bits.
#[derive(Clone, Copy, Debug)]
struct Dd {
    hi: f64,
    lo: f64,
}

impl Dd {
    const ZERO: Dd = Dd { hi: 0.0, lo: 0.0 };

    fn round(self) -> f64 {
        self.hi + self.lo
    }
}

/// a + b = s + e exactly (Knuth).
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// a·b = p + e exactly (Dekker's split; no fused multiply-add, which wasm lacks).
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    const SPLIT: f64 = 134_217_729.0; // 2²⁷ + 1
    let split = |x: f64| {
        let t = SPLIT * x;
        let hi = t - (t - x);
        (hi, x - hi)
    };
    let p = a * b;
    let ((ah, al), (bh, bl)) = (split(a), split(b));
    (p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
}

fn dd_add(a: Dd, b: Dd) -> Dd {
    let (s, e) = two_sum(a.hi, b.hi);
    let (t, f) = two_sum(a.lo, b.lo);
    let (s, e) = two_sum(s, e + t);
    let (hi, lo) = two_sum(s, e + f);
    Dd { hi, lo }
}

fn dd_mul(a: Dd, b: Dd) -> Dd {
    let (p, e) = two_prod(a.hi, b.hi);
    let (hi, lo) = two_sum(p, e + (a.hi * b.lo + a.lo * b.hi));
    Dd { hi, lo }
}

fn dd_div(a: Dd, b: Dd) -> Dd {
    let q1 = a.hi / b.hi;
    let r = dd_add(a, dd_mul(b, Dd { hi: -q1, lo: 0.0 }));
    let q2 = r.hi / b.hi;
    let r = dd_add(r, dd_mul(b, Dd { hi: -q2, lo: 0.0 }));
    let q3 = r.hi / b.hi;
    let (hi, lo) = two_sum(q1, q2);
    dd_add(Dd { hi, lo }, Dd { hi: q3, lo: 0.0 })
}

/// An i128 as a double-double (exact up to 106 bits; within 2⁻¹⁰⁶ of itself beyond).
fn dd_int(n: i128) -> Dd {
    let hi = n as f64;
    let lo = n.saturating_sub(hi as i128) as f64;
    let (hi, lo) = two_sum(hi, lo);
    Dd { hi, lo }
}

/// √k for an integer k, one Newton step past the f64 root.
fn dd_sqrt(k: u64) -> Dd {
    let x = k as f64;
    let s = x.sqrt();
    if s == 0.0 {
        return Dd::ZERO;
    }
    let (p, e) = two_prod(s, s);
    let (hi, lo) = two_sum(s, ((x - p) - e) / (2.0 * s));
    Dd { hi, lo }
}

/// A 4×4 matrix of exact numbers, row by row (as [`crate::base::matrix::Rows4`]).
pub type ExactRows = [[Surd; 4]; 4];

/// The product a·b of exact 4×4 matrices; None past the bounds.
pub fn product(a: &ExactRows, b: &ExactRows) -> Option<ExactRows> {
    let mut out: ExactRows = Default::default();
    for (i, row) in out.iter_mut().enumerate() {
        for (j, entry) in row.iter_mut().enumerate() {
            let mut sum = Surd::zero();
            for (k, b_row) in b.iter().enumerate() {
                sum = sum.checked_add(&a[i][k].checked_mul(&b_row[j])?)?;
            }
            *entry = sum;
        }
    }
    Some(out)
}

impl Default for Surd {
    fn default() -> Surd {
        Surd::zero()
    }
}

/// The exact values of the request being answered, by the f64 each stands for, in increasing
/// order, each with its written form (made once: a derivation shows a number many times): an
/// operation whose inputs are exact computes its values exactly beside glam's ([`know`]), and
/// [`crate::base::format::Display`] shows a number as the exact value found for it
/// ([`known`]) before it tries to recognise one.
#[derive(Default)]
struct Known {
    values: Vec<(f64, Surd, Exact)>,
    /// Counts the requests, so that what is remembered of one is not taken for the next's.
    generation: u64,
}

thread_local! {
    static KNOWN: std::cell::RefCell<Known> = std::cell::RefCell::new(Known::default());
}

/// The most exact values one request keeps (a 7-matrix edit has about 150).
const MAX_KNOWN: usize = 4096;

/// Forgets the exact values of the request before (each request starts with none).
pub fn forget() {
    KNOWN.with(|k| {
        let mut k = k.borrow_mut();
        k.values.clear();
        k.generation = k.generation.wrapping_add(1);
    });
}

/// Which request the exact values are of: changes with every [`forget`].
pub fn generation() -> u64 {
    KNOWN.with(|k| k.borrow().generation)
}

/// Records that `value`, computed in f64, is exactly `x`, where the two agree: within 16 ε of
/// `scale` (the size of what `value` was computed from: 1 for a rotation's entries, the
/// largest coordinate for a translation's). Returns whether it was recorded; a disagreement is
/// a bug in the exact path (a debug assertion fires), and the decimal is shown instead.
pub fn know(value: f64, x: &Surd, scale: f64) -> bool {
    let exact = x.to_f64();
    let agree = value.is_finite() && (exact - value).abs() <= 16.0 * f64::EPSILON * scale.max(1.0);
    debug_assert!(
        agree,
        "the exact {} ({exact:e}) is not the computed {value:e}",
        x.form().text
    );
    if agree {
        KNOWN.with(|k| {
            let values = &mut k.borrow_mut().values;
            let at = values.partition_point(|e| e.0 < value);
            let here = values.get(at).is_some_and(|e| e.0 == value);
            if !here && values.len() < MAX_KNOWN {
                values.insert(at, (value, x.clone(), x.form()));
            }
        });
    }
    agree
}

/// [`know`] for every entry of a matrix.
pub fn know_rows(values: &crate::base::matrix::Rows4, xs: &ExactRows, scale: f64) {
    for (vr, xr) in values.iter().zip(xs) {
        for (v, x) in vr.iter().zip(xr) {
            know(*v, x, scale);
        }
    }
}

/// The entry recorded for `value` in this request: the one recorded for this very f64, else
/// the nearest within 4 ε of it (the same number computed in another order).
fn nearest<T>(value: f64, take: impl FnOnce(&(f64, Surd, Exact)) -> T) -> Option<T> {
    KNOWN.with(|k| {
        let k = k.borrow();
        let at = k.values.partition_point(|e| e.0 < value);
        let tol = 4.0 * f64::EPSILON * value.abs().max(1.0);
        [at.checked_sub(1), Some(at)]
            .into_iter()
            .flatten()
            .filter_map(|i| k.values.get(i))
            .filter(|e| (e.0 - value).abs() <= tol)
            .min_by(|a, b| (a.0 - value).abs().total_cmp(&(b.0 - value).abs()))
            .map(take)
    })
}

/// The exact value recorded for `value` in this request ([`nearest`]).
pub fn known(value: f64) -> Option<Surd> {
    nearest(value, |e| e.1.clone())
}

/// The written form of the exact value recorded for `value`, where it is no integer (the
/// formatter writes those).
pub fn known_form(value: f64) -> Option<Option<Exact>> {
    nearest(value, |e| {
        (e.1.as_rational().and_then(|r| r.as_int()).is_none()).then(|| e.2.clone())
    })
}
