//! Whole requests as the page sends them (JSON): any of them computes or gives a field error.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(req) = serde_json::from_slice::<xform3d::operation::Request>(data) {
        let _ = xform3d::operation::compute(&req);
    }
    if let Ok(req) = serde_json::from_slice::<xform3d::operation::RotationRequest>(data) {
        let _ = xform3d::operation::compute_rotation(&req);
    }
    if let Ok(req) = serde_json::from_slice::<xform3d::checker::CheckRequest>(data) {
        let _ = xform3d::checker::check(&req);
    }
});
