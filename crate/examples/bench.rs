//! The native side of the benchmark (`make bench` runs it and compares it with the wasm build,
//! three.js and gl-matrix): 10⁶ SLERP samples through the batch path, and 10⁶ points
//! transformed in place. Prints one JSON line: the median time of each, in milliseconds.
use std::time::Instant;

use glam::{DMat4, DQuat, DVec3};
use xform3d::interpolation::Samples;
use xform3d::points::transform_points_affine;

const N: usize = 1_000_000;
const RUNS: usize = 9;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

fn main() {
    let a = DQuat::from_axis_angle(DVec3::new(1.0, 2.0, 3.0).normalize(), 0.3);
    let b = DQuat::from_axis_angle(DVec3::new(-1.0, 0.5, 2.0).normalize(), 2.1);
    let keys: Vec<f64> = [a, b].iter().flat_map(|q| q.to_array()).collect();
    let mut s = Samples::default();
    let mut slerp = Vec::new();
    let mut check = 0.0;
    for _ in 0..RUNS {
        let t0 = Instant::now();
        if s.sample(&keys, "slerp", N, true, false).is_err() {
            return;
        }
        slerp.push(t0.elapsed().as_secs_f64() * 1e3);
        check += s.quats[4 * (N / 2)];
    }
    let m = DMat4::from_scale_rotation_translation(
        DVec3::new(2.0, 1.0, 0.5),
        a,
        DVec3::new(1.0, -2.0, 3.0),
    );
    let mut pts: Vec<f64> = (0..3 * N).map(|k| (k % 1000) as f64 * 0.001).collect();
    let mut points = Vec::new();
    for _ in 0..RUNS {
        let t0 = Instant::now();
        transform_points_affine(&m, &mut pts).expect("M is affine");
        points.push(t0.elapsed().as_secs_f64() * 1e3);
        check += pts[3 * (N / 2)];
    }
    println!(
        "{{\"slerp_ms\": {:.3}, \"points_ms\": {:.3}, \"n\": {N}, \"check\": {}}}",
        median(slerp),
        median(points),
        if check.is_finite() { 1 } else { 0 }
    );
}
