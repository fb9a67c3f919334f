//! The paste reader: any text gives a rectangular grid of finite numbers (and as many cells)
//! or an error.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Ok(p) = xform3d::text::paste::parse(text, xform3d::base::units::AngleUnit::Deg) {
            let (_, w) = p.shape();
            assert!(p
                .rows
                .iter()
                .all(|r| r.len() == w && r.iter().all(|x| x.is_finite())));
            assert!(p.cells.len() == p.rows.len() && p.cells.iter().all(|r| r.len() == w));
        }
    }
});
