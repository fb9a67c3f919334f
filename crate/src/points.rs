//! Homogeneous points and directions in bulk (the batch API's point half): the lecture's
//! p′ = M·p with points at w = 1 and directions at w = 0, on x, y, z triples laid out flat.
//!
//! * [`transform_points`]: the full 4×4, projective included: (x′, y′, z′, w′) = M·(x, y, z, 1),
//!   then the divide by w′ (what three.js's `Vector3.applyMatrix4` and gl-matrix's
//!   `vec3.transformMat4` do). A point with w′ = 0 is sent to infinity: it is written as NaN and
//!   counted, and its index is marked in the status slice, never a silent NaN.
//! * [`transform_points_affine`]: the fast path for affine M (bottom row 0 0 0 1, checked): no
//!   divide. A projective M is refused.
//! * [`transform_directions`]: w = 0 in, so no translation; refused for a projective M, under
//!   which a direction is no direction.
//!
//! Cost per point: affine 9 multiplications and 9 additions; projective 12 of each and one
//! division (three multiplications by 1/w′).

use glam::DMat4;

use crate::input::FieldError;

/// The bottom row of M is exactly 0 0 0 1.
pub fn is_affine(m: &DMat4) -> bool {
    m.x_axis.w == 0.0 && m.y_axis.w == 0.0 && m.z_axis.w == 0.0 && m.w_axis.w == 1.0
}

fn projective_refusal(what: &str) -> FieldError {
    FieldError::new(
        "m",
        format!("M is projective (its bottom row is not 0 0 0 1), so {what}: use transform, which divides by w"),
    )
}

/// One point through M with the divide by w′ (None where w′ = 0): the operations that every
/// build performs per point, in this order.
#[inline(always)]
pub fn transform_point(m: &DMat4, x: f64, y: f64, z: f64) -> Option<[f64; 3]> {
    let (c0, c1, c2, c3) = (m.x_axis, m.y_axis, m.z_axis, m.w_axis);
    let w = c0.w * x + c1.w * y + c2.w * z + c3.w;
    if w == 0.0 {
        return None;
    }
    let inv = 1.0 / w;
    Some([
        (c0.x * x + c1.x * y + c2.x * z + c3.x) * inv,
        (c0.y * x + c1.y * y + c2.y * z + c3.y) * inv,
        (c0.z * x + c1.z * y + c2.z * z + c3.z) * inv,
    ])
}

/// Points at w = 1 through any 4×4 M, divided by w′. Returns how many points went to infinity
/// (w′ = 0): those are written as NaN and marked 1 in `status` (0 for the others), which must
/// have one byte per point. With WebAssembly SIMD two points per step, with the same bits.
pub fn transform_points(m: &DMat4, xyz: &mut [f64], status: &mut [u8]) -> usize {
    // All finite until shown otherwise: one memset rather than a byte store per point.
    status.fill(0);
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    let done = simd::transform_pairs(m, xyz);
    #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
    let done = 0;
    for (p, s) in xyz[3 * done..]
        .chunks_exact_mut(3)
        .zip(status[done..].iter_mut())
    {
        match transform_point(m, p[0], p[1], p[2]) {
            Some(q) => p.copy_from_slice(&q),
            None => {
                p.copy_from_slice(&[f64::NAN; 3]);
                *s = 1;
            }
        }
    }
    status.iter().filter(|&&s| s == 1).count()
}

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod simd {
    //! Two points per step (lane 0 the first, lane 1 the second), the scalar operations done
    //! lane-wise; a pair with a w′ = 0 goes through the scalar code.
    use core::arch::wasm32::*;

    use glam::DMat4;

    /// Transforms the leading pairs of points, up to the first pair with a point at infinity;
    /// returns how many points it did (even).
    pub fn transform_pairs(m: &DMat4, xyz: &mut [f64]) -> usize {
        let (c0, c1, c2, c3) = (m.x_axis, m.y_axis, m.z_axis, m.w_axis);
        let sp = f64x2_splat;
        let (m00, m01, m02, m03) = (sp(c0.x), sp(c1.x), sp(c2.x), sp(c3.x));
        let (m10, m11, m12, m13) = (sp(c0.y), sp(c1.y), sp(c2.y), sp(c3.y));
        let (m20, m21, m22, m23) = (sp(c0.z), sp(c1.z), sp(c2.z), sp(c3.z));
        let (m30, m31, m32, m33) = (sp(c0.w), sp(c1.w), sp(c2.w), sp(c3.w));
        let (one, zero) = (sp(1.0), sp(0.0));
        let row = |a, b, c, d, x, y, z| {
            f64x2_add(
                f64x2_add(f64x2_add(f64x2_mul(a, x), f64x2_mul(b, y)), f64x2_mul(c, z)),
                d,
            )
        };
        let pairs = xyz.len() / 6;
        for (i, p) in xyz.chunks_exact_mut(6).enumerate() {
            let ptr = p.as_mut_ptr() as *mut v128;
            // SAFETY: `p` is a chunk of exactly 6 f64 (48 bytes = three v128); unaligned
            // loads and stores are allowed.
            let (a, b, c) =
                unsafe { (v128_load(ptr), v128_load(ptr.add(1)), v128_load(ptr.add(2))) };
            // x0 y0 | z0 x1 | y1 z1 → X = (x0, x1), Y = (y0, y1), Z = (z0, z1).
            let x = i64x2_shuffle::<0, 3>(a, b);
            let y = i64x2_shuffle::<1, 2>(a, c);
            let z = i64x2_shuffle::<0, 3>(b, c);
            let w = row(m30, m31, m32, m33, x, y, z);
            if v128_any_true(f64x2_eq(w, zero)) {
                // A point at infinity: the scalar code takes over from this pair and says so.
                return 2 * i;
            }
            let inv = f64x2_div(one, w);
            let ox = f64x2_mul(row(m00, m01, m02, m03, x, y, z), inv);
            let oy = f64x2_mul(row(m10, m11, m12, m13, x, y, z), inv);
            let oz = f64x2_mul(row(m20, m21, m22, m23, x, y, z), inv);
            // SAFETY: as above.
            unsafe {
                v128_store(ptr, i64x2_shuffle::<0, 2>(ox, oy));
                v128_store(ptr.add(1), i64x2_shuffle::<0, 3>(oz, ox));
                v128_store(ptr.add(2), i64x2_shuffle::<1, 3>(oy, oz));
            }
        }
        2 * pairs
    }
}

/// Points at w = 1 through an affine M (no divide).
///
/// # Errors
/// A projective M (bottom row not 0 0 0 1).
pub fn transform_points_affine(m: &DMat4, xyz: &mut [f64]) -> Result<(), FieldError> {
    if !is_affine(m) {
        return Err(projective_refusal("its points need the divide by w"));
    }
    let (c0, c1, c2, c3) = (m.x_axis, m.y_axis, m.z_axis, m.w_axis);
    for p in xyz.chunks_exact_mut(3) {
        let (x, y, z) = (p[0], p[1], p[2]);
        p[0] = c0.x * x + c1.x * y + c2.x * z + c3.x;
        p[1] = c0.y * x + c1.y * y + c2.y * z + c3.y;
        p[2] = c0.z * x + c1.z * y + c2.z * z + c3.z;
    }
    Ok(())
}

/// Directions at w = 0 through an affine M: the upper 3×3 only, no translation.
///
/// # Errors
/// A projective M: it would give a direction a w′ ≠ 0, making it a point.
pub fn transform_directions(m: &DMat4, xyz: &mut [f64]) -> Result<(), FieldError> {
    if !is_affine(m) {
        return Err(projective_refusal("directions (w = 0) would become points"));
    }
    let (c0, c1, c2) = (m.x_axis, m.y_axis, m.z_axis);
    for p in xyz.chunks_exact_mut(3) {
        let (x, y, z) = (p[0], p[1], p[2]);
        p[0] = c0.x * x + c1.x * y + c2.x * z;
        p[1] = c0.y * x + c1.y * y + c2.y * z;
        p[2] = c0.z * x + c1.z * y + c2.z * z;
    }
    Ok(())
}
