//! The paste reader: any text gives a rectangular grid of finite numbers or an error.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Ok(p) = xform3d::paste::parse(text) {
            let (_, w) = p.shape();
            assert!(p
                .rows
                .iter()
                .all(|r| r.len() == w && r.iter().all(|x| x.is_finite())));
        }
    }
});
