//! Exact forms of numbers that are exact to within 1e-12: p/q (q ≤ 100), (p/q)·√k (k ≤ 100, so
//! also √30/30), a fraction plus a radical (a + b√k)/q such as (6 + 45√3)/50, the sums that
//! standard angles produce such as (√6 − √2)/4 = cos 75°, nested roots such as √(2 + √2)/2 =
//! cos 22.5°, and rational multiples of π (π/4, 5π/6) for angles in radians.
//!
//! A form is only ever offered after it has been evaluated back in f64 and found within
//! [`TOLERANCE`] of the number, so an exact form is never wrong by more than that; the text form
//! is also an expression the calculator reads back (property-tested).

/// How close the exact form must be.
pub const TOLERANCE: f64 = 1e-12;

/// An exact form, as text (`√3/2`, readable back as an expression) and as LaTeX.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Exact {
    pub text: String,
    pub latex: String,
}

/// The largest numerator of p/q offered: beyond it the decimal is simpler (961695.5 is better
/// read as it is than as 1923391/2).
const MAX_NUMERATOR: i64 = 10_000;
/// The largest integer a under the root of √(a ± b√m)/q.
const MAX_NESTED: i64 = 16;

fn gcd(a: i64, b: i64) -> i64 {
    let (mut a, mut b) = (a.abs(), b.abs());
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

fn root_text(k: u32) -> String {
    if k == 1 {
        "1".into()
    } else {
        format!("√{k}")
    }
}

fn root_latex(k: u32) -> String {
    if k == 1 {
        "1".into()
    } else {
        format!("\\sqrt{{{k}}}")
    }
}

/// a·√m as text with its coefficient (`3√2`, `√6`, `2`).
fn term_text(a: i64, m: u32) -> String {
    match (a.abs(), m) {
        (n, 1) => n.to_string(),
        (1, _) => root_text(m),
        (n, _) => format!("{n}{}", root_text(m)),
    }
}

fn term_latex(a: i64, m: u32) -> String {
    match (a.abs(), m) {
        (n, 1) => n.to_string(),
        (1, _) => root_latex(m),
        (n, _) => format!("{n}{}", root_latex(m)),
    }
}

fn close(value: f64, x: f64) -> bool {
    (value - x).abs() <= TOLERANCE
}

thread_local! {
    /// A derivation shows the same numbers many times (in its values, its LaTeX and its
    /// results): remember the last few thousand answers.
    static CACHE: std::cell::RefCell<crate::base::BitsMap<u64, Option<Exact>>> =
        std::cell::RefCell::new(Default::default());
}

/// The exact form of `x`, if there is one this module knows; None for integers (the formatter
/// shows those already), non-finite values and numbers with no such form.
pub fn exact(x: f64) -> Option<Exact> {
    if let Some(hit) = CACHE.with(|c| c.borrow().get(&x.to_bits()).cloned()) {
        return hit;
    }
    let found = search(x);
    CACHE.with(|c| crate::base::remember(&mut c.borrow_mut(), x.to_bits(), found.clone()));
    found
}

/// The simplest p/q (q ≤ `max_q`, |p| ≤ [`MAX_NUMERATOR`]) within `tol` of `x`, from the
/// continued fraction of `x`: if any such fraction exists it is a convergent (|x − p/q| is far
/// below 1/(2q²) for every q allowed here, Legendre's theorem).
fn rational(x: f64, max_q: i64, tol: f64) -> Option<(i64, i64)> {
    let (mut p0, mut q0, mut p1, mut q1) = (0i64, 1i64, 1i64, 0i64);
    let mut r = x;
    for _ in 0..40 {
        let a = r.floor();
        if a.abs() > MAX_NUMERATOR as f64 {
            return None;
        }
        let a = a as i64;
        let (p2, q2) = (
            a.checked_mul(p1)?.checked_add(p0)?,
            a.checked_mul(q1)?.checked_add(q0)?,
        );
        if q2 > max_q || p2.abs() > MAX_NUMERATOR {
            return None;
        }
        if (p2 as f64 / q2 as f64 - x).abs() <= tol {
            return Some((p2, q2));
        }
        (p0, q0, p1, q1) = (p1, q1, p2, q2);
        let f = r - a as f64;
        if f == 0.0 {
            return None;
        }
        r = 1.0 / f;
    }
    None
}

/// `sign`·(numerator)/q as text and LaTeX; `q` may be 1. A numerator that is a sum (`sum`) is
/// put in parentheses where it is not already a fraction's: (1 + √5)/4, \\frac{1 + \\sqrt{5}}{4},
/// and (2 + √3) with q = 1.
fn over(sign: &str, text: String, latex: String, q: i64, sum: bool) -> Exact {
    let text = if sum { format!("({text})") } else { text };
    if q == 1 {
        let latex = if sum { format!("({latex})") } else { latex };
        Exact {
            text: format!("{sign}{text}"),
            latex: format!("{sign}{latex}"),
        }
    } else {
        Exact {
            text: format!("{sign}{text}/{q}"),
            latex: format!("{sign}\\frac{{{latex}}}{{{q}}}"),
        }
    }
}

/// Squarefree k ≤ 100 (for (p/q)·√k: √30/30 is a unit quaternion's 1/√30).
fn squarefree_upto_100() -> impl Iterator<Item = u32> {
    (2u32..=100).filter(|k| (2u32..=10).all(|d| k % (d * d) != 0))
}

fn is_square(n: i64) -> Option<i64> {
    if n < 0 {
        return None;
    }
    let r = (n as f64).sqrt().round() as i64;
    (r - 1..=r + 1).find(|s| *s >= 0 && s * s == n)
}

/// Two-term forms (a√m + b√n)/q, m < n (m = 1 is a fraction plus a radical, 3/25 + 9√3/10 =
/// (6 + 45√3)/50): x·q/√m − b√(n/m) = a must be an integer, so the fractional parts of x·q/√m and
/// b·√(n/m) agree. For each m, a table of those fractional parts over every n and b, sorted and
/// indexed by [`BUCKETS`] equal slices of [0, 1), so that each q costs one lookup of a slice
/// (almost always empty) instead of a loop over n and b or a binary search.
struct TwoTerms {
    m: u32,
    /// The largest |a|, |b| and q of this family.
    max_a: i64,
    max_q: i64,
    /// (fractional part of b·√(n/m), n, b), sorted.
    table: Vec<(f64, u32, i64)>,
    /// `index[k]`: the first entry of the table at or above k / BUCKETS (and the table's length
    /// at k = BUCKETS).
    index: Vec<u32>,
    /// Bit k: some entry lies in the k-th of [`SLICES`] equal slices of [0, 1). Almost every q
    /// of almost every number finds its slices empty here, one load, before the index is read.
    occupied: Vec<u64>,
}

/// Slices of [0, 1) in the bitmap of a [`TwoTerms`] table: 2¹⁶, so that about one in fifty is
/// occupied for the largest table (1,200 entries); far wider than the window (2·10⁻⁹) that is
/// looked up.
const SLICES: usize = 1 << 16;

/// Slices of [0, 1) in the index of a [`TwoTerms`] table: about four times its entries, so that
/// a slice holds at most a few.
pub const BUCKETS: usize = 4096;

/// The largest f64 below 1.
const BELOW_ONE: f64 = 1.0 - f64::EPSILON / 2.0;

fn slice(x: f64) -> usize {
    ((x * SLICES as f64) as usize).min(SLICES - 1)
}

impl TwoTerms {
    /// Whether some entry may lie in [lo, hi] (0 ≤ lo ≤ hi < 1, narrower than a slice): false
    /// only if none does.
    fn maybe(&self, lo: f64, hi: f64) -> bool {
        let bit = |k: usize| self.occupied[k / 64] >> (k % 64) & 1 == 1;
        bit(slice(lo)) || bit(slice(hi))
    }

    /// The entries of the slices that hold [lo, hi] (0 ≤ lo ≤ hi < 1): a superset of those whose
    /// fractional part lies in it, almost always empty.
    fn near(&self, lo: f64, hi: f64) -> &[(f64, u32, i64)] {
        let (from, to) = (
            self.index[bucket(lo)] as usize,
            self.index[bucket(hi) + 1] as usize,
        );
        self.table.get(from..to).unwrap_or(&[])
    }
}

fn two_term_tables() -> &'static [TwoTerms] {
    static TABLES: std::sync::OnceLock<Vec<TwoTerms>> = std::sync::OnceLock::new();
    TABLES.get_or_init(|| {
        // m = 1: the radicals of standard angles and short axes, |b| ≤ 100, q ≤ 100 (the
        // 7-matrix's (4 − 3√3)/18). m > 1: sums of standard-angle radicals such as
        // (√6 − √2)/4 = cos 75°, with small integers.
        let families: [(u32, &[u32], i64, i64, i64); 4] = [
            (1, &[2, 3, 5, 6, 7, 10], 100, MAX_NUMERATOR, 100),
            (2, &[3, 5, 6], 6, 12, 12),
            (3, &[5, 6], 6, 12, 12),
            (5, &[6], 6, 12, 12),
        ];
        families
            .iter()
            .map(|&(m, ns, max_b, max_a, max_q)| {
                let mut entries = Vec::new();
                for &n in ns {
                    let r = (n as f64 / m as f64).sqrt();
                    for b in (-max_b..=max_b).filter(|&b| b != 0) {
                        let v = b as f64 * r;
                        entries.push((v - v.floor(), n, b));
                    }
                }
                let (table, index) = by_bucket(&entries);
                let mut occupied = vec![0u64; SLICES / 64];
                for &(frac, _, _) in &table {
                    occupied[slice(frac) / 64] |= 1 << (slice(frac) % 64);
                }
                TwoTerms {
                    m,
                    max_a,
                    max_q,
                    table,
                    index,
                    occupied,
                }
            })
            .collect()
    })
}

/// The bucket of [`BUCKETS`] that holds x (0 ≤ x < 1).
pub fn bucket(x: f64) -> usize {
    ((x * BUCKETS as f64) as usize).min(BUCKETS - 1)
}

/// `entries` sorted by their fractional part, as a stable sort would (ties in their order), and
/// the index of the sorted table: `index[k]` is the first entry in bucket k or above. A counting
/// sort by bucket, then each bucket (a few entries) by insertion: on the page's first call, and
/// without the standard library's sort, ~1.3 KB gzip of every build.
pub fn by_bucket(entries: &[(f64, u32, i64)]) -> (Vec<(f64, u32, i64)>, Vec<u32>) {
    let mut index = vec![0u32; BUCKETS + 1];
    for e in entries {
        index[bucket(e.0) + 1] += 1;
    }
    for k in 0..BUCKETS {
        index[k + 1] += index[k];
    }
    let mut next = index.clone();
    let mut table = vec![(0.0, 0, 0); entries.len()];
    for &e in entries {
        let at = &mut next[bucket(e.0)];
        table[*at as usize] = e;
        *at += 1;
    }
    for k in 0..BUCKETS {
        let Some(slice) = table.get_mut(index[k] as usize..index[k + 1] as usize) else {
            continue;
        };
        for i in 1..slice.len() {
            let mut j = i;
            while j > 0 && slice[j - 1].0 > slice[j].0 {
                slice.swap(j - 1, j);
                j -= 1;
            }
        }
    }
    (table, index)
}

/// (a, m, b, n, q) with x = (a√m + b√n)/q, a ≠ 0, b ≠ 0, within the bounds of its family.
fn two_terms(ax: f64) -> Option<(i64, u32, i64, u32, i64)> {
    let w = 1e-9;
    for fam in two_term_tables() {
        let rm = (fam.m as f64).sqrt();
        for q in 1..=fam.max_q {
            let t = ax * q as f64 / rm;
            if t > fam.max_a as f64 + 100.0 * 4.0 {
                break;
            }
            let f = t - t.floor();
            // [f − w, f + w], wrapped round at 0 and 1 (the second range is empty otherwise).
            let ranges = if f < w {
                [(0.0, f + w), (f + 1.0 - w, BELOW_ONE)]
            } else if f > 1.0 - w {
                [(f - w, BELOW_ONE), (0.0, f - 1.0 + w)]
            } else {
                [(f - w, f + w), (1.0, 0.0)]
            };
            for (lo, hi) in ranges {
                if lo > hi || !fam.maybe(lo, hi) {
                    continue;
                }
                for &(frac, n, b) in fam.near(lo, hi) {
                    if frac < lo || frac > hi {
                        continue;
                    }
                    let rn = (n as f64).sqrt();
                    let a = ((ax * q as f64 - b as f64 * rn) / rm).round() as i64;
                    if a != 0
                        && a.abs() <= fam.max_a
                        && gcd(gcd(a, b), q) == 1
                        && close((a as f64 * rm + b as f64 * rn) / q as f64, ax)
                    {
                        return Some((a, fam.m, b, n, q));
                    }
                }
            }
        }
    }
    None
}

fn search(x: f64) -> Option<Exact> {
    if !x.is_finite() || x.abs() > 1e6 || (x - x.round()).abs() <= TOLERANCE {
        return None;
    }
    let sign = if x < 0.0 { "-" } else { "" };
    let ax = x.abs();
    // p/q: 17/25, −1/30, the 7-matrix's 13/18.
    if let Some((p, q)) = rational(ax, 100, TOLERANCE) {
        return Some(over(sign, p.to_string(), p.to_string(), q, false));
    }
    // (p/q)·√k: x² = p²k/q² is rational; read it off and split p²k into a square and k.
    if let Some((n, d)) = rational(ax * ax, 10_000, 4.0 * TOLERANCE * ax.max(1.0)) {
        let nd = n.checked_mul(d)?;
        for k in squarefree_upto_100() {
            if nd % k as i64 != 0 {
                continue;
            }
            if let Some(s) = is_square(nd / k as i64) {
                // x = √(n/d) = √(nd)/d = s√k/d
                let g = gcd(s, d);
                let (p, q) = (s / g, d / g);
                if p > 0
                    && p <= 1000
                    && q <= 100
                    && close(p as f64 * (k as f64).sqrt() / q as f64, ax)
                {
                    return Some(over(sign, term_text(p, k), term_latex(p, k), q, false));
                }
            }
        }
    }
    // (a√m + b√n)/q, m = 1 included: the positive term first (a√m + b√n, or b√n − |a|√m).
    if let Some((a, m, b, n, q)) = two_terms(ax) {
        let ((p, pm), (r, rm)) = if a > 0 {
            ((a, m), (b, n))
        } else {
            ((b, n), (a, m))
        };
        let op = if r < 0 { ("−", "-") } else { ("+", "+") };
        let nt = format!("{} {} {}", term_text(p, pm), op.0, term_text(r, rm));
        let nl = format!("{} {} {}", term_latex(p, pm), op.1, term_latex(r, rm));
        return Some(over(sign, nt, nl, q, true));
    }
    // √(a + b√m)/q
    for q in [1i64, 2, 4] {
        for m in [2u32, 3, 5] {
            let rm = (m as f64).sqrt();
            for b in (-4i64..=4).filter(|&b| b != 0) {
                let near_a = ax * ax * (q * q) as f64 - b as f64 * rm;
                // A form found below has |√(a + b√m) − q·x| ≤ q·10⁻¹², so a + b√m is within
                // q·10⁻¹²·(√(a + b√m) + q·x) ≤ 4·10⁻¹²·10 of (q·x)² (q ≤ 4, and a ≤ 16, |b| ≤ 4
                // keep the root below 5): near_a is then within 10⁻⁹ of the integer a, so any
                // other b is passed over without the root.
                let nearest = near_a.round_ties_even();
                if (near_a - nearest).abs() > 1e-9 {
                    continue;
                }
                let a = nearest as i64;
                let inner = a as f64 + b as f64 * rm;
                // Standard angles give a ≤ 8 (cos 7.5° = √(8 + … )); a bound keeps huge values
                // from getting forms like √(14797732863395 + √5)/4, which are no simpler.
                if a <= 0 || a > MAX_NESTED || inner <= 0.0 {
                    continue;
                }
                if close(inner.sqrt() / q as f64, ax) {
                    let op = if b < 0 { "−" } else { "+" };
                    let opl = if b < 0 { "-" } else { "+" };
                    let (it, il) = (
                        format!("{a} {op} {}", term_text(b, m)),
                        format!("{a} {opl} {}", term_latex(b, m)),
                    );
                    return Some(over(
                        sign,
                        format!("√({it})"),
                        format!("\\sqrt{{{il}}}"),
                        q,
                        false,
                    ));
                }
            }
        }
    }
    // (p/q)·π: angles in radians (log q = (0, 0, π/4, 0)).
    if let Some((p, q)) = rational(ax / std::f64::consts::PI, 180, TOLERANCE / 4.0) {
        if close(p as f64 * std::f64::consts::PI / q as f64, ax) {
            let (t, l) = if p == 1 {
                ("π".to_string(), "\\pi".to_string())
            } else {
                (format!("{p}π"), format!("{p}\\pi"))
            };
            return Some(over(sign, t, l, q, false));
        }
    }
    None
}
