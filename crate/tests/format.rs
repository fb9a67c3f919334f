mod support;

use xform3d::format::{latex_number, number};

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
        assert_eq!(latex_number(3.2e-9, 6), "3.2 \\times 10^{-9}");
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
