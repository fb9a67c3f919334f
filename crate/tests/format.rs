mod support;

use xform3d::base::format::{number, Display};

test_everywhere! {
    fn noise_and_negative_zero_are_shown_as_integers() {
        assert_eq!(number(-0.0, 6), "0");
        assert_eq!(number(std::f64::consts::FRAC_PI_2.cos(), 6), "0"); // 6.1e-17
        assert_eq!(number(0.9999999999999999, 6), "1");
        assert_eq!(number(-3.0000000000001, 6), "-3");
        assert_eq!(number(1e-13, 6), "0");
    }
}

test_everywhere! {
    fn decimals_are_rounded_and_trimmed() {
        assert_eq!(number(30f64.to_radians().cos(), 6), "0.866025");
        assert_eq!(number(0.5, 6), "0.5");
        assert_eq!(number(-0.5000004, 6), "-0.5");
        assert_eq!(number(2.0 / 3.0, 3), "0.667");
        assert_eq!(number(-1e-7 * 4.0, 6), "-4e-7");
        assert_eq!(number(-0.0000001, 6), "-1e-7");
    }
}

test_everywhere! {
    fn small_and_huge_values_use_scientific_notation() {
        assert_eq!(number(3.2e-9, 6), "3.2e-9");
        assert_eq!(number(1.5e20, 6), "1.5e20");
        // As a formula: m × 10^e, built as nodes (never the text 3.2e-9).
        let d = Display { precision: 6, exact: false };
        assert_eq!(d.node(3.2e-9).latex(), "3.2\\times 10^{-9}");
        assert_eq!(d.node(-1.5e20).text(), "−1.5 × 10^20");
        assert_eq!(number(f64::INFINITY, 6), "∞");
        assert_eq!(number(f64::NAN, 6), "NaN");
    }
}

test_everywhere! {
    fn precision_is_clamped() {
        assert_eq!(number(0.1, 99), "0.1");
        assert_eq!(number(1.0 / 3.0, 0), "0.3"); // at least one digit
        assert_eq!(number(1.0 / 3.0, 15), "0.333333333333333");
    }
}

test_everywhere! {
    fn a_value_made_by_cancellation_shows_only_the_digits_it_has() {
        // Issue "Edges" 6: 4.1271625e-9 computed as 4.12716296e-9 was shown 4.127163e-9. Digits
        // stop at 1e-14 absolute (the rounding of terms of size 1), so both show 4.12716e-9.
        assert_eq!(number(4.1271625e-9, 6), "4.12716e-9");
        assert_eq!(number(4.12716296e-9, 6), "4.12716e-9");
        assert_eq!(number(2.5e-12, 6), "2.5e-12");
        assert_eq!(number(3.1415e-13 * 10.0, 6), "3.14e-12");
        // A real cancellation: 1 − cos θ (error ≈ 1.1e-16 absolute) against the truth
        // 2·sin²(θ/2) (no cancellation, 2 ε relative). What is shown is within one unit of its
        // last digit of the truth, and that unit is never below the noise (1e-14).
        for k in 1..=200 {
            let theta = k as f64 * 4.5e-7;
            let cancelled = 1.0 - theta.cos();
            let truth = 2.0 * (theta / 2.0).sin().powi(2);
            let shown = number(cancelled, 6);
            let unit = match shown.split_once('e') {
                Some((mantissa, exponent)) => {
                    let decimals = mantissa.split_once('.').map_or(0, |(_, f)| f.len()) as i32;
                    10f64.powi(exponent.parse::<i32>().unwrap() - decimals)
                }
                None => 1e-6, // fixed notation at precision 6
            };
            assert!(unit >= 1e-14 * 0.999, "θ = {theta:e}: {shown} shows digits below 1e-14");
            let back: f64 = shown.parse().unwrap();
            assert!((back - truth).abs() <= unit, "θ = {theta:e}: {shown} vs the truth {truth:e}");
        }
    }
}

test_everywhere! {
    fn a_tiny_angle_is_no_double_superscript() {
        // Issue "Math as data": 1e-7° made `1\times10^{-7}^\circ`, a KaTeX "Double superscript"
        // error shown raw on the page. The scientific form is braced, so ^\circ applies to it.
        let d = support::compute(serde_json::json!({ "operation": { "op": "rotate", "axis": "z", "angle": "1e-7" } })).unwrap();
        let all: String = d.steps.iter().map(|s| format!("{} {}", s.symbolic.latex(), s.numeric.latex())).collect();
        assert!(all.contains(&support::tex("{1 \\times 10^{-7}}^\\circ")), "{all}");
        assert!(!all.contains("}^{\\circ }^") && !all.contains("10^{-7}^"), "{all}");
    }
}

/// Rust's digits as the formatter shows them: trailing zeros (and a point left bare) dropped, no
/// sign on a zero.
fn trimmed(digits: &str) -> String {
    let t = if digits.contains('.') {
        digits.trim_end_matches('0').trim_end_matches('.')
    } else {
        digits
    };
    if t == "-0" {
        "0".to_string()
    } else {
        t.to_string()
    }
}

test_everywhere! {
    /// `format::fixed`, the formatter's own rounding, writes exactly what Rust's `{:.*}` writes
    /// (with the zeros trimmed): ties to even on the exact binary value, at every precision, for
    /// ties built exactly, values one or two ulps from a tie, random bit patterns, subnormals and
    /// the ends of its range. Under wasm-pack this checks the wasm build's integer arithmetic too.
    fn fixed_rounds_as_rust_formats() {
        use xform3d::base::format::fixed;
        let rust = |x: f64, p: u32| trimmed(&format!("{:.*}", p as usize, x));
        let mut checked = 0u32;
        let mut same = |x: f64, p: u32| {
            assert_eq!(fixed(x, p), rust(x, p), "x = {x:?} ({:#x}), precision {p}", x.to_bits());
            checked += 1;
        };
        let mut r = xform3d::base::random::SplitMix64(0xf1ed_f1ed);
        for p in 1..=15u32 {
            for x in [
                0.0, -0.0, 5e-324, -5e-324, 2.2250738585072014e-308, 1e-300, 0.5, 1.5, 2.5, -2.5,
                0.125, 0.375, -0.125, 9.9999995, 0.9999999999999999, 999999999999999.9,
                -999999999999999.9, 999999999999999.5, 1e15 - 0.125, 4503599627370495.5 / 8.0,
            ] {
                same(x, p);
            }
            for _ in 0..4000 {
                // An exact tie at this precision: n + odd/2^(p+1) (its p+1-th decimal is the
                // last, a 5), with n small enough that the sum is exact.
                let n = (r.next_u64() % (1 << (51 - p.min(50)))) as f64;
                let odd = (r.next_u64() % (1 << p) * 2 + 1) as f64;
                let tie = n + odd / (1u64 << (p + 1)) as f64;
                same(tie, p);
                same(-tie, p);
                // A decimal tie as the nearest f64 (rarely exact) and its neighbours.
                let near = ((r.next_u64() % 2_000_000_000) as f64 + 0.5) / 10f64.powi(p as i32);
                for d in [-2i64, -1, 0, 1, 2] {
                    same(f64::from_bits((near.to_bits() as i64 + d) as u64), p);
                }
                // Any f64 below 1e15 in size: random bits with an exponent from 2^-1074 to 2^49.
                let bits = r.next_u64();
                let x = f64::from_bits(bits & !(0x7ff << 52) | ((bits >> 52) % 1073) << 52);
                same(x, p);
            }
        }
        assert!(checked > 400_000, "{checked}");
    }
}

test_everywhere! {
    /// `format::scientific` (the formatter's notation for the very large and the very small)
    /// writes exactly what Rust's `{:.*e}` writes, its mantissa's zeros trimmed, at every number
    /// of decimals it is asked for (0–6): for decimal ties read from text (the one case where
    /// rounding the shortest digits needs the exact comparison), their neighbours, random bit
    /// patterns over the whole range of f64, subnormals, the carry into a new power of ten and
    /// the ends of the range. Under wasm-pack this checks the wasm build's big-integer steps too.
    fn scientific_rounds_as_rust_formats() {
        use xform3d::base::format::scientific;
        let rust = |x: f64, d: u32| {
            let f = format!("{:.*e}", d as usize, x);
            let (mantissa, exponent) = f.split_once('e').unwrap();
            format!("{}e{exponent}", trimmed(mantissa))
        };
        let mut checked = 0u32;
        let mut same = |x: f64, d: u32| {
            assert_eq!(scientific(x, d), rust(x, d), "x = {x:?} ({:#x}), {d} decimals", x.to_bits());
            checked += 1;
        };
        let mut r = xform3d::base::random::SplitMix64(0x5c1e_4717);
        for d in 0..=6u32 {
            for x in [
                0.0, 5e-324, -5e-324, 1e-323, 2.2250738585072014e-308, 2.225073858507201e-308,
                f64::MAX, -f64::MAX, 1e15, 3.6e17, 1e-300, 1e-7, 4.12716296e-9, 9.9999995e20,
                9.99999949e20, 9.999999500000001e20, 1.2345675e20, 2.5e-7, 3.5e-7, 1.5, 2.5,
                123456789.0, 0.1, 1e308, 1e-310,
            ] {
                same(x, d);
                same(-x, d);
            }
            for _ in 0..3000 {
                // A decimal tie at these many digits: d + 2 significant digits ending in 5,
                // read from text as the nearest f64 (exact only rarely), and its neighbours.
                let digits = d + 2;
                let head = 10u64.pow(digits - 2) + r.next_u64() % (9 * 10u64.pow(digits - 2));
                let exponent = (r.next_u64() % 630) as i32 - 320;
                let x: f64 = format!("{head}5e{exponent}").parse().unwrap();
                for k in [-2i64, -1, 0, 1, 2] {
                    let y = f64::from_bits((x.to_bits() as i64 + k) as u64);
                    if y.is_finite() && y != 0.0 {
                        same(y, d);
                    }
                }
                // A tie that is exact: an integer or a dyadic fraction ending in 5 at that digit.
                let exact = (head * 10 + 5) as f64 * 2f64.powi((r.next_u64() % 40) as i32 - 20);
                same(exact, d);
                // Any finite f64: random bits; and a subnormal, whose few digits are found
                // exactly.
                let bits = r.next_u64();
                let y = f64::from_bits(bits & !(0x7ff << 52) | ((bits >> 52) % 2047) << 52);
                same(y, d);
                same(f64::from_bits(bits >> (12 + bits % 52)), d);
            }
        }
        assert!(checked > 160_000, "{checked}");
    }
}

test_everywhere! {
    fn numbers_in_sentences_carry_the_minus_sign_and_words_keep_their_hyphens() {
        let d = Display { precision: 6, exact: true };
        let s = xform3d::say!("so θx = {0}° and u = {1} within {2}", d.text(-0.5), "(1, -2, 3)", "1e-12");
        assert_eq!(s.text(), "so θx = −1/2° and u = (1, −2, 3) within 1e−12");
        let e = xform3d::say!("{0} is {1}", d.text(-(27f64.sqrt() - 1.0) / 9.0), "x-axis");
        assert_eq!(e.text(), "−(3√3 − 1)/9 is x-axis");
        let w = xform3d::say!("the {0} field and the {1} method", "p-2", "7-matrix");
        assert_eq!(w.text(), "the p-2 field and the 7-matrix method");
    }
}
