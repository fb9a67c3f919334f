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

/// Points at w = 1 through any 4×4 M, divided by w′. Returns how many points went to infinity
/// (w′ = 0): those are written as NaN and marked 1 in `status` (0 for the others), which must
/// have one byte per point.
pub fn transform_points(m: &DMat4, xyz: &mut [f64], status: &mut [u8]) -> usize {
    let (c0, c1, c2, c3) = (m.x_axis, m.y_axis, m.z_axis, m.w_axis);
    let mut at_infinity = 0;
    for (p, s) in xyz.chunks_exact_mut(3).zip(status.iter_mut()) {
        let (x, y, z) = (p[0], p[1], p[2]);
        let w = c0.w * x + c1.w * y + c2.w * z + c3.w;
        let px = c0.x * x + c1.x * y + c2.x * z + c3.x;
        let py = c0.y * x + c1.y * y + c2.y * z + c3.y;
        let pz = c0.z * x + c1.z * y + c2.z * z + c3.z;
        if w == 0.0 {
            p.copy_from_slice(&[f64::NAN; 3]);
            *s = 1;
            at_infinity += 1;
        } else {
            let inv = 1.0 / w;
            p.copy_from_slice(&[px * inv, py * inv, pz * inv]);
            *s = 0;
        }
    }
    at_infinity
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
