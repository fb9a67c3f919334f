//! The native side of `make bench`: the batch API's two loops (SLERP samples and projective
//! point transforms) at the sizes the JavaScript peers run, measured by criterion. The same
//! keyframes and matrix as tests/bench/bench.mjs, which reads criterion's estimates
//! (target/criterion/<group>/<n>/new/estimates.json) into its table.
use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BatchSize, BenchmarkId, Criterion, Throughput};
use glam::{DMat4, DQuat, DVec3};
use xform3d::rotations::interpolation::Samples;
use xform3d::transformations::points::{transform_points, transform_points_affine};

const SIZES: [usize; 4] = [1_000, 10_000, 1_000_000, 10_000_000];

fn keys() -> Vec<f64> {
    let a = DQuat::from_axis_angle(DVec3::new(1.0, 2.0, 3.0).normalize(), 0.3);
    let b = DQuat::from_axis_angle(DVec3::new(-1.0, 0.5, 2.0).normalize(), 2.1);
    [a, b].iter().flat_map(|q| q.to_array()).collect()
}

/// P·T·R·S: a perspective (fov 60°, aspect 1.5, near 0.1, far 100, as three.js's
/// makePerspective) after T = (1, −2, −8), R = the first keyframe, S = (2, 1, 0.5).
fn matrices() -> (DMat4, DMat4) {
    let a = DQuat::from_axis_angle(DVec3::new(1.0, 2.0, 3.0).normalize(), 0.3);
    let affine = DMat4::from_scale_rotation_translation(
        DVec3::new(2.0, 1.0, 0.5),
        a,
        DVec3::new(1.0, -2.0, -8.0),
    );
    let (near, far, f) = (0.1, 100.0, 1.0 / (30f64.to_radians()).tan());
    let p = DMat4::from_cols_array_2d(&[
        [f / 1.5, 0.0, 0.0, 0.0],
        [0.0, f, 0.0, 0.0],
        [0.0, 0.0, (far + near) / (near - far), -1.0],
        [0.0, 0.0, 2.0 * far * near / (near - far), 0.0],
    ]);
    (p * affine, affine)
}

fn points(n: usize) -> Vec<f64> {
    (0..3 * n).map(|k| (k % 1000) as f64 * 0.001).collect()
}

fn bench(c: &mut Criterion) {
    let keys = keys();
    let (projective, affine) = matrices();
    let mut slerp = c.benchmark_group("slerp");
    slerp
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
        .sample_size(10);
    for n in SIZES {
        slerp.throughput(Throughput::Elements(n as u64));
        let mut s = Samples::default();
        slerp.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, &n| {
            b.iter(|| {
                s.sample(black_box(&keys), "slerp", n, true, false)
                    .expect("valid keys");
                black_box(s.quats[0])
            })
        });
    }
    slerp.finish();
    for (name, m) in [("points", projective), ("points_affine", affine)] {
        let mut g = c.benchmark_group(name);
        g.warm_up_time(Duration::from_millis(500))
            .measurement_time(Duration::from_secs(2))
            .sample_size(10);
        for n in SIZES {
            g.throughput(Throughput::Elements(n as u64));
            let pristine = points(n);
            g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, &n| {
                // Each iteration starts from the same points (a projective M applied again and
                // again would run them off to infinity); the copy is made outside the timing,
                // as the JavaScript peers do.
                b.iter_batched_ref(
                    || (pristine.clone(), vec![0u8; n]),
                    |(xyz, status)| {
                        if name == "points" {
                            black_box(transform_points(&m, xyz, status));
                        } else {
                            transform_points_affine(&m, xyz).expect("affine");
                        }
                        black_box(xyz[0])
                    },
                    BatchSize::LargeInput,
                )
            });
        }
        g.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
