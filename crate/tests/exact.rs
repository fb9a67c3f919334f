//! Exact forms: the standard-angle values, and never a wrong one.
mod support;

use serde_json::json;
use support::*;
use xform3d::base::exact::exact;
use xform3d::text::expression::evaluate;

fn text(x: f64) -> String {
    exact(x)
        .map(|e| e.text)
        .unwrap_or_else(|| format!("{x} (no exact form)"))
}

test_everywhere! {
    fn standard_angle_values() {
        let d = |a: f64| a.to_radians();
        assert_eq!(text(0.5), "1/2");
        assert_eq!(text(-0.25), "-1/4");
        assert_eq!(text(d(30.0).cos()), "√3/2");
        assert_eq!(text(d(45.0).sin()), "√2/2");
        assert_eq!(text(-d(60.0).tan()), "-√3");
        assert_eq!(text(d(30.0).tan()), "√3/3");
        assert_eq!(text(d(75.0).cos()), "(√6 − √2)/4");
        assert_eq!(text(d(15.0).cos()), "(√2 + √6)/4");
        assert_eq!(text(d(36.0).cos()), "(1 + √5)/4");
        assert_eq!(text(d(72.0).cos()), "(√5 − 1)/4");
        assert_eq!(text(d(22.5).cos()), "√(2 + √2)/2");
        assert_eq!(text(2.0 * 2f64.sqrt() / 3.0), "2√2/3");
        assert_eq!(exact(0.123456789), None);
        assert_eq!(exact(3.0), None, "integers are the formatter's");
        assert_eq!(exact(f64::NAN), None);
    }
}

test_everywhere! {
    fn homework_forms_fractions_a_fraction_plus_a_radical_and_pi() {
        // Issue "Homework flow" 3: forms that homework answers (from sympy) take.
        let r3 = 3f64.sqrt();
        assert_eq!(text(17.0 / 25.0), "17/25");
        assert_eq!(text(6.0 / 25.0), "6/25");
        assert_eq!(text(-1.0 / 30.0), "-1/30");
        assert_eq!(text(13.0 / 18.0), "13/18");
        assert_eq!(text((4.0 - 3.0 * r3) / 18.0), "-(3√3 − 4)/18");
        assert_eq!(text(3.0 / 25.0 + 9.0 * r3 / 10.0), "(6 + 45√3)/50");
        assert_eq!(text(-6.0 * r3 / 5.0 - 4.0 / 25.0), "-(4 + 30√3)/25");
        assert_eq!(text(1.0 / 30f64.sqrt()), "√30/30");
        assert_eq!(text(4.0 / 30f64.sqrt()), "2√30/15");
        assert_eq!(text(std::f64::consts::FRAC_PI_4), "π/4");
        assert_eq!(text(-5.0 * std::f64::consts::PI / 6.0), "-5π/6");
        assert_eq!(text(std::f64::consts::PI), "π");
        assert_eq!(exact(-0.033333), None, "a rounded decimal is not −1/30");
        assert_eq!(exact(0.722222), None);
        for x in [17.0 / 25.0, (4.0 - 3.0 * r3) / 18.0, 3.0 / 25.0 + 9.0 * r3 / 10.0, 2.0 / 30f64.sqrt(), 5.0 * std::f64::consts::PI / 6.0] {
            let e = exact(x).unwrap();
            let back = evaluate(&e.text, xform3d::base::units::AngleUnit::Rad).unwrap().value;
            assert!((back - x).abs() <= 1e-12, "{x} shown as {} = {back}", e.text);
        }
    }
}

test_everywhere! {
    fn exact_display_on_request() {
        let d = compute(json!({ "operation": { "op": "rotate", "axis": "z", "angle": "30" }, "options": { "exact": true } })).unwrap();
        // Shown with the typographic minus (U+2212), as the page draws it.
        assert_eq!(result_shown(&d, "matrix")[0], ["√3/2", "−1/2", "0", "0"]);
        assert!(d.steps[1].numeric.latex().contains("\\frac{\\sqrt{3}}{2}"), "{}", d.steps[1].numeric.latex());
        let off = compute(json!({ "operation": { "op": "rotate", "axis": "z", "angle": "30" } })).unwrap();
        assert_eq!(result_shown(&off, "matrix")[0], ["0.866025", "−0.5", "0", "0"]);
    }
}

test_everywhere! {
    fn every_exact_form_reads_back_to_its_number() {
        // Values of sin and cos at every multiple of 7.5° and of small fractions and roots.
        let mut xs: Vec<f64> = (0..48).flat_map(|k| {
            let a = (7.5 * k as f64).to_radians();
            [a.sin(), a.cos(), a.tan()]
        }).collect();
        xs.extend((1..40).map(|k| k as f64 / 12.0));
        xs.extend((1..40).map(|k| (k as f64).sqrt() / 7.0));
        for x in xs {
            if let Some(e) = exact(x) {
                let back = evaluate(&e.text, xform3d::base::units::AngleUnit::Rad).unwrap().value;
                assert!((back - x).abs() <= 1e-12, "{x} shown as {} = {back}", e.text);
            }
        }
    }
}

test_everywhere! {
    fn no_exact_form_that_is_not_simpler_than_the_decimal() {
        // Issue "Edges" 4: translate d = (961695.536, 0, 0) showed √(14797732863395 + √5)/4;
        // about 5 % of 3-decimal values in [1e5, 1e6) got such forms.
        assert_eq!(exact(961695.536), None);
        let d = compute(json!({ "operation": { "op": "translate", "d": ["961695.536", "0", "0"] }, "options": { "exact": true } })).unwrap();
        assert_eq!(result_shown(&d, "matrix")[0][3], "961695.536");
        // A deterministic sweep of 3-decimal values (an LCG over [1e5, 1e6)): none gets a form.
        let mut x: u64 = 12345;
        for _ in 0..4_000 {
            x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            let v = 1e5 + ((x >> 11) % 900_000_000) as f64 / 1000.0;
            assert_eq!(exact(v), None, "{v}");
        }
        // Below that, every form offered has bounded integers (none above 10 000), is rational
        // for these rational values, and evaluates back within the tolerance.
        for k in 1..4_000u64 {
            let v = (k * 7919 % 100_000) as f64 / 1000.0;
            if let Some(e) = exact(v) {
                let ints = e.text.split(|c: char| !c.is_ascii_digit()).filter(|t| !t.is_empty());
                assert!(ints.map(|t| t.parse::<u64>().unwrap()).all(|n| n <= 10_000), "{v}: {}", e.text);
                assert!(!e.text.contains('√'), "{v}: a 3-decimal value is rational: {}", e.text);
                assert!((evaluate(&e.text, xform3d::base::units::AngleUnit::Rad).unwrap().value - v).abs() <= 1e-12, "{v}: {}", e.text);
            }
        }
        // The standard-angle forms with the largest integers are still found: sin 72°.
        assert_eq!(text(72f64.to_radians().sin()), "√(10 + 2√5)/4");
    }
}

test_everywhere! {
    fn the_two_term_tables_are_sorted_as_a_stable_sort_sorts() {
        use xform3d::base::exact::{bucket, by_bucket, BUCKETS};
        // Fractional parts with ties (the same value twice, in two orders of n), values on the
        // buckets' edges and crowded buckets, and an LCG's spread.
        let mut entries: Vec<(f64, u32, i64)> = Vec::new();
        let mut x: u64 = 2026;
        for i in 0..5_000i64 {
            x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            let f = match i % 5 {
                0 => (x >> 11) as f64 / (1u64 << 53) as f64,
                1 => ((x >> 40) % BUCKETS as u64) as f64 / BUCKETS as f64,
                2 => 0.5 + ((x >> 50) % 8) as f64 * 1e-9,
                3 => entries[(x >> 33) as usize % entries.len()].0,
                _ => 1.0 - f64::EPSILON / 2.0,
            };
            entries.push((f, (x >> 60) as u32, i));
        }
        let (table, index) = by_bucket(&entries);
        let mut sorted = entries.clone();
        sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
        assert_eq!(table, sorted);
        assert_eq!(index.len(), BUCKETS + 1);
        for (k, &at) in index.iter().enumerate() {
            let first = sorted.partition_point(|e| bucket(e.0) < k);
            assert_eq!(at as usize, first, "bucket {k}");
        }
    }
}
