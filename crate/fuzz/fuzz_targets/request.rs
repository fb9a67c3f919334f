//! Whole requests as the page sends them (JSON): any of them computes or gives a field error;
//! interpolation (the panel's request and the batch sampler, evenly spaced or at key times) gives
//! unit quaternions only; a practice exercise is made from any seed, its answer exact.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    // The core's own JSON reader (base::json) on any text, then each request shape.
    let text = std::str::from_utf8(data).unwrap_or("");
    let _ = xform3d::base::json::Json::parse(text);
    if let Ok(req) = xform3d::messages::errors::read::<xform3d::operation::Request>(text) {
        let _ = xform3d::operation::compute(&req);
    }
    if let Ok(req) = xform3d::messages::errors::read::<xform3d::operation::RotationRequest>(text) {
        let _ = xform3d::operation::compute_rotation(&req);
    }
    if let Ok(req) = xform3d::messages::errors::read::<xform3d::checker::CheckRequest>(text) {
        let _ = xform3d::checker::check(&req);
    }
    if let Ok(req) =
        xform3d::messages::errors::read::<xform3d::operation::InterpolationRequest>(text)
    {
        if let Ok(r) = xform3d::operation::compute_interpolation(&req) {
            for c in &r.curves {
                for q in &c.quats {
                    let n = q.iter().map(|v| v * v).sum::<f64>().sqrt();
                    assert!(
                        (n - 1.0).abs() < 1e-12,
                        "an interpolated quaternion is not unit: {q:?}"
                    );
                }
            }
        }
    }
    // Practice from raw bytes: a panel, a level (0 and 4 refused), a seed, a unit and an order;
    // an exercise is always made (no endless redraw) and its answer has exact forms.
    if data.len() >= 6 {
        use xform3d::exercises::{exercise, PANELS};
        use xform3d::practice::clean;
        let panel = PANELS[data[0] as usize % PANELS.len()];
        let seed = u32::from_le_bytes(data[2..6].try_into().unwrap());
        let unit = if data[1] & 8 == 0 {
            xform3d::base::units::AngleUnit::Deg
        } else {
            xform3d::base::units::AngleUnit::Rad
        };
        if let Ok(e) = exercise(panel, data[1] % 5, seed, unit, data[1] & 16 != 0) {
            assert!(clean(&e.answer), "{panel} {seed}: {:?}", e.answer);
        }
    }
    // The batch sampler on raw numbers: the first 8·k bytes as keyframes.
    if data.len() >= 65 {
        let keys: Vec<f64> = data[1..65]
            .chunks_exact(8)
            .map(|b| f64::from_le_bytes(b.try_into().unwrap()))
            .collect();
        let method = ["lerp", "slerp", "squad"][data[0] as usize % 3];
        let mut s = xform3d::rotations::interpolation::Samples::default();
        if s.sample(&keys, method, 17, data[0] & 4 == 0, true).is_ok() {
            for q in s.quats.chunks_exact(4) {
                let n = q.iter().map(|v| v * v).sum::<f64>().sqrt();
                assert!(
                    (n - 1.0).abs() < 1e-12,
                    "{method}: not unit: {q:?} from {keys:?}"
                );
            }
        }
        // The same keyframes at key times (the next 16 bytes: two times).
        if data.len() >= 81 {
            let times: Vec<f64> = data[65..81]
                .chunks_exact(8)
                .map(|b| f64::from_le_bytes(b.try_into().unwrap()))
                .collect();
            if s.sample_at_times(&keys, &times, method, 17, data[0] & 4 == 0, true)
                .is_ok()
            {
                for q in s.quats.chunks_exact(4) {
                    let n = q.iter().map(|v| v * v).sum::<f64>().sqrt();
                    assert!(
                        (n - 1.0).abs() < 1e-12,
                        "{method} at {times:?}: not unit: {q:?} from {keys:?}"
                    );
                }
            }
        }
    }
});
