//! Exact forms of numbers that are exact to within 1e-12: integers, p/q with a small q,
//! (p/q)·√k, the sums that standard angles produce such as (√6 − √2)/4 = cos 75°, and nested
//! roots such as √(2 + √2)/2 = cos 22.5°.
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

const SQUAREFREE: [u32; 10] = [2, 3, 5, 6, 7, 10, 11, 13, 14, 15];
const SUM_ROOTS: [u32; 5] = [1, 2, 3, 5, 6];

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
    static CACHE: std::cell::RefCell<std::collections::HashMap<u64, Option<Exact>>> =
        std::cell::RefCell::new(std::collections::HashMap::new());
}

/// The exact form of `x`, if there is one this module knows; None for integers (the formatter
/// shows those already), non-finite values and numbers with no such form.
pub fn exact(x: f64) -> Option<Exact> {
    if let Some(hit) = CACHE.with(|c| c.borrow().get(&x.to_bits()).cloned()) {
        return hit;
    }
    let found = search(x);
    CACHE.with(|c| {
        let mut c = c.borrow_mut();
        if c.len() > 4096 {
            c.clear();
        }
        c.insert(x.to_bits(), found.clone());
    });
    found
}

fn search(x: f64) -> Option<Exact> {
    if !x.is_finite() || x.abs() > 1e6 || (x - x.round()).abs() <= TOLERANCE {
        return None;
    }
    let sign = if x < 0.0 { "-" } else { "" };
    let ax = x.abs();
    // p/q
    for q in 2..=16i64 {
        let p = (ax * q as f64).round() as i64;
        if p != 0 && p <= MAX_NUMERATOR && close(p as f64 / q as f64, ax) && gcd(p, q) == 1 {
            return Some(Exact {
                text: format!("{sign}{p}/{q}"),
                latex: format!("{sign}\\frac{{{p}}}{{{q}}}"),
            });
        }
    }
    // (p/q)·√k
    for q in 1..=12i64 {
        for k in SQUAREFREE {
            let r = (k as f64).sqrt();
            let p = (ax * q as f64 / r).round() as i64;
            if p == 0 || p.abs() > 100 || !close(p as f64 * r / q as f64, ax) || gcd(p, q) != 1 {
                continue;
            }
            {
                let (t, l) = (term_text(p, k), term_latex(p, k));
                return Some(if q == 1 {
                    Exact {
                        text: format!("{sign}{t}"),
                        latex: format!("{sign}{l}"),
                    }
                } else {
                    Exact {
                        text: format!("{sign}{t}/{q}"),
                        latex: format!("{sign}\\frac{{{l}}}{{{q}}}"),
                    }
                });
            }
        }
    }
    // (a√m + b√n)/q
    for q in 1..=12i64 {
        for (mi, &m) in SUM_ROOTS.iter().enumerate() {
            for &n in &SUM_ROOTS[mi + 1..] {
                let (rm, rn) = ((m as f64).sqrt(), (n as f64).sqrt());
                for b in (-6i64..=6).filter(|&b| b != 0) {
                    let a = ((ax * q as f64 - b as f64 * rn) / rm).round() as i64;
                    if a == 0
                        || a.abs() > 12
                        || !close((a as f64 * rm + b as f64 * rn) / q as f64, ax)
                        || gcd(gcd(a, b), q) != 1
                    {
                        continue;
                    }
                    {
                        // The positive term first: a√m + b√n, or b√n − |a|√m.
                        let ((p, pm), (r, rm_)) = if a > 0 {
                            ((a, m), (b, n))
                        } else {
                            ((b, n), (a, m))
                        };
                        let op = if r < 0 { "−" } else { "+" };
                        let opl = if r < 0 { "-" } else { "+" };
                        let (nt, nl) = (
                            format!("{} {op} {}", term_text(p, pm), term_text(r, rm_)),
                            format!("{} {opl} {}", term_latex(p, pm), term_latex(r, rm_)),
                        );
                        return Some(if q == 1 {
                            Exact {
                                text: format!("{sign}({nt})"),
                                latex: format!("{sign}({nl})"),
                            }
                        } else {
                            Exact {
                                text: format!("{sign}({nt})/{q}"),
                                latex: format!("{sign}\\frac{{{nl}}}{{{q}}}"),
                            }
                        });
                    }
                }
            }
        }
    }
    // √(a + b√m)/q
    for q in [1i64, 2, 4] {
        for m in [2u32, 3, 5] {
            let rm = (m as f64).sqrt();
            for b in (-4i64..=4).filter(|&b| b != 0) {
                let a = (ax * ax * (q * q) as f64 - b as f64 * rm).round() as i64;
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
                    return Some(if q == 1 {
                        Exact {
                            text: format!("{sign}√({it})"),
                            latex: format!("{sign}\\sqrt{{{il}}}"),
                        }
                    } else {
                        Exact {
                            text: format!("{sign}√({it})/{q}"),
                            latex: format!("{sign}\\frac{{\\sqrt{{{il}}}}}{{{q}}}"),
                        }
                    });
                }
            }
        }
    }
    None
}
