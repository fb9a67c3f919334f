//! The exact numbers (crate/src/base/surd.rs): against mpmath's values at 60 digits
//! (tests/reference/surd.json and its generator), against their own algebra (x·(1/x) = 1,
//! (x + y) − y = x, the sign against the value), and in their written form.
mod support;

use serde::Deserialize;
use xform3d::base::surd::{Rational, Surd};

const VECTORS: &str = include_str!("../../tests/reference/surd.json");

#[derive(Deserialize)]
struct Vectors {
    cases: Vec<Case>,
}

#[derive(Deserialize)]
struct Case {
    x: Vec<(u64, i64, i64)>,
    y: Vec<(u64, i64, i64)>,
    x_value: f64,
    y_value: f64,
    sum: f64,
    difference: f64,
    product: f64,
    quotient: f64,
    sign: i32,
}

fn r(n: i64, d: i64) -> Rational {
    Rational::new(n as i128, d as i128).unwrap()
}

/// Σ (p/q)·√k.
fn surd(terms: &[(u64, i64, i64)]) -> Surd {
    terms.iter().fold(Surd::zero(), |sum, &(k, p, q)| {
        let term = Surd::sqrt_rational(Rational::int(k as i64))
            .unwrap()
            .mul_rational(r(p, q))
            .unwrap();
        sum.checked_add(&term).unwrap()
    })
}

/// How many f64 steps apart a and b are (0 for equal values, 1 for neighbours).
fn ulps(a: f64, b: f64) -> u64 {
    if a == b {
        return 0;
    }
    let key = |x: f64| {
        let bits = x.to_bits() as i64;
        if bits < 0 {
            i64::MIN - bits
        } else {
            bits
        }
    };
    key(a).abs_diff(key(b))
}

fn within_an_ulp(got: f64, want: f64, what: &str) {
    assert!(
        ulps(got, want) <= 1,
        "{what}: {got:e} against mpmath's {want:e} ({} ulps)",
        ulps(got, want)
    );
}

test_everywhere! {
    fn values_agree_with_mpmath_within_an_ulp() {
        let v: Vectors = serde_json::from_str(VECTORS).unwrap();
        assert_eq!(v.cases.len(), 240);
        let (mut exactly, mut compared, mut refused) = (0, 0, 0);
        for (n, c) in v.cases.iter().enumerate() {
            let (x, y) = (surd(&c.x), surd(&c.y));
            let what = |op: &str| format!("case {n} ({}, {}): {op}", x.form().text, y.form().text);
            let mut results = vec![
                (x.to_f64(), c.x_value, "x"),
                (y.to_f64(), c.y_value, "y"),
                (x.checked_add(&y).unwrap().to_f64(), c.sum, "x + y"),
                (x.checked_sub(&y).unwrap().to_f64(), c.difference, "x − y"),
                (x.checked_mul(&y).unwrap().to_f64(), c.product, "x·y"),
            ];
            // Dividing by y takes its norm over Q, a product of 2ᵏ conjugates for k primes in its
            // radicands: past i128 for four-term divisors of 4–5-digit coefficients over three
            // primes or more, which is not exact rather than wrong.
            match x.checked_div(&y) {
                Some(q) => results.push((q.to_f64(), c.quotient, "x/y")),
                None => {
                    let primes: std::collections::BTreeSet<u64> = y.terms().flat_map(|(k, _)| (2..=k).filter(move |p| k % p == 0 && (2..*p).all(|d| p % d != 0))).collect();
                    assert!(primes.len() >= 3 && y.terms().count() >= 3, "{}: refused over {primes:?}", what("x/y"));
                    refused += 1;
                }
            }
            for (got, want, op) in results {
                within_an_ulp(got, want, &what(op));
                exactly += usize::from(got == want);
                compared += 1;
            }
            assert_eq!(x.compare(&y), Some(c.sign), "{}", what("the sign of x − y"));
        }
        assert!(refused <= 10, "{refused} quotients refused");
        // Correctly rounded nearly always: the double-double sum is rounded once.
        assert!(exactly * 100 >= compared * 99, "{exactly} of {compared} correctly rounded");
    }
}

test_everywhere! {
    fn the_written_form_is_one_fraction_with_its_terms_in_order() {
        type Written<'a> = (&'a [(u64, i64, i64)], &'a str, &'a str);
        let cases: [Written; 10] = [
            (&[(1, 4, 28), (3, -2, 28), (14, -3, 28)], "(4 - 2√3 - 3√14)/28", "\\frac{4 - 2\\sqrt{3} - 3\\sqrt{14}}{28}"),
            (&[(14, 1, 28), (1, 16, 28), (3, -8, 28)], "(16 - 8√3 + √14)/28", "\\frac{16 - 8\\sqrt{3} + \\sqrt{14}}{28}"),
            (&[(182, 1, 14)], "√182/14", "\\frac{\\sqrt{182}}{14}"),
            (&[(12, 1, 4)], "√3/2", "\\frac{\\sqrt{3}}{2}"),
            (&[(3, -1, 2)], "-√3/2", "-\\frac{\\sqrt{3}}{2}"),
            (&[(1, -1, 2), (3, -1, 2)], "-(1 + √3)/2", "-\\frac{1 + \\sqrt{3}}{2}"),
            (&[(1, -1, 9), (3, 3, 9)], "(-1 + 3√3)/9", "\\frac{-1 + 3\\sqrt{3}}{9}"),
            (&[(21, 1, 1), (7, -1, 1)], "-√7 + √21", "-\\sqrt{7} + \\sqrt{21}"),
            (&[(6, 7, 1), (7, 3, 1)], "7√6 + 3√7", "7\\sqrt{6} + 3\\sqrt{7}"),
            (&[(1, 6, 4)], "3/2", "\\frac{3}{2}"),
        ];
        for (terms, text, latex) in cases {
            let f = surd(terms).form();
            assert_eq!((f.text.as_str(), f.latex.as_str()), (text, latex));
        }
        assert_eq!(Surd::zero().form().text, "0");
        assert_eq!(surd(&[(50, 1, 1), (2, -5, 1)]).form().text, "0", "√50 − 5√2");
    }
}

test_everywhere! {
    fn the_written_form_reads_back_as_the_same_number() {
        let v: Vectors = serde_json::from_str(VECTORS).unwrap();
        for c in &v.cases {
            let x = surd(&c.x);
            let text = x.form().text;
            let back = xform3d::text::expression::evaluate(&text, xform3d::base::units::AngleUnit::Deg)
                .unwrap_or_else(|e| panic!("{text}: {e:?}"))
                .value;
            // The reader sums the terms in f64: a few ε of the largest term.
            let size: f64 = x.terms().map(|(k, c)| (c.to_f64() * (k as f64).sqrt()).abs()).sum();
            assert!((back - x.to_f64()).abs() <= 8.0 * support::EPS * size.max(1.0), "{text}: {back} against {}", x.to_f64());
        }
    }
}

test_everywhere! {
    fn square_roots_of_rationals_are_simplified() {
        let cases = [((13, 14), "√182/14"), ((12, 1), "2√3"), ((1, 4), "1/2"), ((50, 9), "5√2/3"), ((0, 1), "0"), ((14, 1), "√14")];
        for ((n, d), text) in cases {
            assert_eq!(Surd::sqrt_rational(r(n, d)).unwrap().form().text, text, "√({n}/{d})");
        }
        assert_eq!(Surd::sqrt_rational(r(-1, 2)), None, "no square root of a negative number");
        // |u| of the axis (1, 2, 3): √14, and d = √(αy² + αz²) = √(13/14).
        let u2 = surd(&[(1, 14, 1)]);
        assert_eq!(u2.sqrt().unwrap().form().text, "√14");
        // A radicand with a prime factor past trial division that is no prime below 2²⁸ is not
        // taken apart: not exact rather than slow.
        let big = (1i128 << 61) - 1; // a Mersenne prime: 2⁶¹ − 1
        assert_eq!(Surd::sqrt_rational(Rational::new(big * big * 3, 1).unwrap()).map(|s| s.form().text), Some(format!("{big}√3")));
        assert_eq!(Surd::sqrt_rational(Rational::new(big * 3, 1).unwrap()), None);
    }
}

test_everywhere! {
    fn standard_angles_are_exact_and_others_are_not() {
        let cases = [
            (0, "1", "0"), (15, "(√2 + √6)/4", "(-√2 + √6)/4"), (30, "√3/2", "1/2"), (45, "√2/2", "√2/2"),
            (60, "1/2", "√3/2"), (75, "(-√2 + √6)/4", "(√2 + √6)/4"), (90, "0", "1"), (120, "-1/2", "√3/2"),
            (135, "-√2/2", "√2/2"), (210, "-√3/2", "-1/2"), (330, "√3/2", "-1/2"), (-30, "√3/2", "-1/2"),
            (36, "(1 + √5)/4", ""), (72, "(-1 + √5)/4", ""), (108, "(1 - √5)/4", ""), (18, "", "(-1 + √5)/4"),
        ];
        for (deg, cos, sin) in cases {
            let a = Rational::int(deg);
            let c = Surd::cos_deg(a).map(|s| s.form().text).unwrap_or_default();
            let s = Surd::sin_deg(a).map(|s| s.form().text).unwrap_or_default();
            assert_eq!((c.as_str(), s.as_str()), (cos, sin), "cos and sin of {deg}°");
            if let Some(c) = Surd::cos_deg(a) {
                let rad = (deg as f64).to_radians();
                assert!((c.to_f64() - rad.cos()).abs() <= 2.0 * support::EPS, "cos {deg}°");
            }
        }
        for deg in [1, 10, 20, 22, 40, 100] {
            assert_eq!(Surd::cos_deg(Rational::int(deg)), None, "cos {deg}° is not exact");
        }
        assert_eq!(Surd::cos_deg(r(45, 2)), None, "22.5° needs a nested root");
        for deg in (0..360).step_by(15).chain([36, 72, 108, 144, 216, 252, 288, 324]) {
            let a = Rational::int(deg);
            if let (Some(c), Some(s)) = (Surd::cos_deg(a), Surd::sin_deg(a)) {
                assert_eq!(Surd::standard_angle(&c, &s), Some(a), "the angle of cos, sin {deg}°");
            }
        }
        assert_eq!(Surd::standard_angle(&surd(&[(1, 3, 5)]), &surd(&[(1, 4, 5)])), None, "(3/5, 4/5) is no standard angle");
    }
}

test_everywhere! {
    fn the_seven_matrix_factors_of_an_integer_axis_are_exact() {
        // P1 = (1, 1, 1), P2 = (2, 3, 4): u = (1, 2, 3), |u| = √14, α = u/|u|, d = √(αy² + αz²).
        let norm = surd(&[(1, 14, 1)]).sqrt().unwrap();
        let alpha: Vec<Surd> = [1, 2, 3].iter().map(|&c| Surd::int(c).checked_div(&norm).unwrap()).collect();
        assert_eq!(alpha[0].form().text, "√14/14");
        let d2 = alpha[1].checked_mul(&alpha[1]).unwrap().checked_add(&alpha[2].checked_mul(&alpha[2]).unwrap()).unwrap();
        let d = d2.sqrt().unwrap();
        assert_eq!(d.form().text, "√182/14");
        // cos θx = αz/d, sin θx = αy/d.
        let cos_x = alpha[2].checked_div(&d).unwrap();
        assert_eq!(cos_x.form().text, "3√13/13");
        // The entry: R(30°) about û, row 0 column 1: ux·uy(1 − cos θ) − uz sin θ.
        let (c, s) = (Surd::cos_deg(Rational::int(30)).unwrap(), Surd::sin_deg(Rational::int(30)).unwrap());
        let one_minus = Surd::int(1).checked_sub(&c).unwrap();
        let entry = alpha[0].checked_mul(&alpha[1]).unwrap().checked_mul(&one_minus).unwrap()
            .checked_sub(&alpha[2].checked_mul(&s).unwrap()).unwrap();
        assert_eq!(entry.form().text, "(4 - 2√3 - 3√14)/28");
        assert!((entry.to_f64() - (-0.381753)).abs() < 1e-6);
    }
}

test_everywhere! {
    fn past_the_bounds_a_number_is_not_exact_rather_than_wrong() {
        let huge = Surd::from(Rational::new(i128::MAX / 3, 7).unwrap());
        assert_eq!(huge.checked_mul(&huge), None, "an overflow");
        assert_eq!(Rational::new(1, 0), None);
        assert_eq!(Surd::zero().recip(), None, "1/0");
        // Radicands: √p·√q past the bound.
        let a = Surd::sqrt_rational(Rational::int(99_991)).unwrap(); // a prime
        let b = Surd::sqrt_rational(Rational::int(99_989)).unwrap(); // another
        assert_eq!(a.checked_mul(&b), None, "√(p·q) past the largest radicand");
        // Terms: (1 + √2)(1 + √3)(1 + √5)(1 + √7)(1 + √11)(1 + √13) has 64.
        let mut x = Surd::int(1);
        let mut n = 0;
        for p in [2, 3, 5, 7, 11, 13] {
            let f = Surd::int(1).checked_add(&Surd::sqrt_rational(Rational::int(p)).unwrap()).unwrap();
            match x.checked_mul(&f) {
                Some(y) => {
                    x = y;
                    n += 1;
                }
                None => break,
            }
        }
        assert_eq!(n, 5, "32 terms kept, 64 refused");
    }
}

test_everywhere! {
    fn the_algebra_holds_exactly_on_the_reference_numbers() {
        // The same identities as the property test of tests/properties.rs, on fixed numbers.
        let v: Vectors = serde_json::from_str(VECTORS).unwrap();
        let mut inverted = 0;
        for c in &v.cases {
            let (x, y) = (surd(&c.x), surd(&c.y));
            assert_eq!(x.checked_add(&y).unwrap().checked_sub(&y).unwrap(), x);
            assert_eq!(x.checked_mul(&y).unwrap(), y.checked_mul(&x).unwrap());
            // (1/x has the coefficients of x's norm: x·(1/x) may pass i128, and is then refused.)
            if let Some(one) = x.recip().and_then(|r| x.checked_mul(&r)) {
                assert_eq!(one, Surd::int(1), "{} · 1/it", x.form().text);
                inverted += 1;
            }
            assert_eq!(x.checked_sub(&x).unwrap().signum(), Some(0));
        }
        assert!(inverted >= 200, "x·(1/x) = 1 checked on {inverted} of 240");
    }
}
