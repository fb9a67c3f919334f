//! The expression reader: any text evaluates or fails with a column inside it; never a panic,
//! a hang or a non-finite value, in either angle mode.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        use xform3d::base::units::AngleUnit;
        for unit in [AngleUnit::Deg, AngleUnit::Rad] {
            match xform3d::text::expression::evaluate(text, unit) {
                Ok(e) => assert!(e.value.is_finite()),
                Err(e) => assert!(
                    e.column >= 1
                        && e.column
                            <= text.chars().count().max(xform3d::text::expression::MAX_LEN) + 1
                ),
            }
        }
    }
});
