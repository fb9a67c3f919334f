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

use glam::{DMat4, DVec4};

use crate::base::matrix::rows;
use crate::context::Built;
use crate::messages::errors::FieldError;
use crate::steps::math::Node;
use crate::steps::Builder;
use crate::text::input;

/// The most points one request may transform.
pub const MAX_POINTS: usize = 1000;

/// The bottom row of M is exactly 0 0 0 1.
pub fn is_affine(m: &DMat4) -> bool {
    m.x_axis.w == 0.0 && m.y_axis.w == 0.0 && m.z_axis.w == 0.0 && m.w_axis.w == 1.0
}

fn projective_refusal(what: crate::messages::sentence::Sentence) -> FieldError {
    FieldError::new(
        "m",
        crate::say!("M is projective (its bottom row is not 0 0 0 1), so {0}: use transform, which divides by w", what),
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
/// have one byte per point. With WebAssembly SIMD each point as two lanes of two, with the same bits.
pub fn transform_points(m: &DMat4, xyz: &mut [f64], status: &mut [u8]) -> usize {
    // All finite until shown otherwise: one memset rather than a byte store per point.
    status.fill(0);
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    let done = simd::transform_leading(m, xyz);
    #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
    let done = 0;
    // Only the points from the first at infinity on can be at infinity: count them here, not
    // in another pass over `status`.
    let mut at_infinity = 0;
    for (p, s) in xyz[3 * done..]
        .chunks_exact_mut(3)
        .zip(status[done..].iter_mut())
    {
        match transform_point(m, p[0], p[1], p[2]) {
            Some(q) => p.copy_from_slice(&q),
            None => {
                p.copy_from_slice(&[f64::NAN; 3]);
                *s = 1;
                at_infinity += 1;
            }
        }
    }
    at_infinity
}

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod simd {
    //! One point per step as two lanes of two, (x′, y′) and (z′, w′), with the scalar code's
    //! operations in its order (so the same bits); from the first point with w′ = 0 on, the
    //! scalar code takes over.
    use core::arch::wasm32::*;

    use glam::DMat4;

    /// Transforms the leading points, up to the first point at infinity; returns how many it
    /// did. One point per step, its 4-vector (x′, y′ | z′, w′) as two lanes of two: the matrix
    /// columns stay in eight registers (the row-per-lane form needs sixteen splats and spills
    /// them, and rebuilds its constants, in V8's code), and x, y, z are splatted by the load.
    pub fn transform_leading(m: &DMat4, xyz: &mut [f64]) -> usize {
        let c = m.to_cols_array();
        let pair = |k: usize| f64x2(c[k], c[k + 1]);
        let (c0xy, c0zw, c1xy, c1zw) = (pair(0), pair(2), pair(4), pair(6));
        let (c2xy, c2zw, c3xy, c3zw) = (pair(8), pair(10), pair(12), pair(14));
        // Not a constant: V8 would rebuild a constant 1.0 in every step (four instructions).
        let one = f64x2_splat(core::hint::black_box(1.0));
        let column = |x, y, z, a, b, c, d| {
            f64x2_add(
                f64x2_add(f64x2_add(f64x2_mul(a, x), f64x2_mul(b, y)), f64x2_mul(c, z)),
                d,
            )
        };
        let points = xyz.len() / 3;
        let base = xyz.as_mut_ptr();
        for i in 0..points {
            // SAFETY: i < points, so the three f64 at 3i, 3i + 1, 3i + 2 lie in `xyz`; each
            // load reads one of them, the stores write the first two (unaligned) and the third.
            unsafe {
                let ptr = base.add(3 * i);
                let x = v128_load64_splat(ptr as *const u64);
                let y = v128_load64_splat(ptr.add(1) as *const u64);
                let z = v128_load64_splat(ptr.add(2) as *const u64);
                let zw = column(x, y, z, c0zw, c1zw, c2zw, c3zw);
                if f64x2_extract_lane::<1>(zw) == 0.0 {
                    // A point at infinity: the scalar code takes over from here and says so.
                    return i;
                }
                let inv = f64x2_div(one, i64x2_shuffle::<1, 1>(zw, zw));
                let xy = f64x2_mul(column(x, y, z, c0xy, c1xy, c2xy, c3xy), inv);
                v128_store(ptr as *mut v128, xy);
                v128_store64_lane::<0>(f64x2_mul(zw, inv), ptr.add(2) as *mut u64);
            }
        }
        points
    }
}

/// Points at w = 1 through an affine M (no divide).
///
/// # Errors
/// A projective M (bottom row not 0 0 0 1).
pub fn transform_points_affine(m: &DMat4, xyz: &mut [f64]) -> Result<(), FieldError> {
    if !is_affine(m) {
        return Err(projective_refusal(crate::say!(
            "its points need the divide by w"
        )));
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
        return Err(projective_refusal(crate::say!(
            "directions (w = 0) would become points"
        )));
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

/// The points a request transforms, as typed (`points.0.x`, …), read as points (w = 1).
///
/// # Errors
/// More than [`MAX_POINTS`] points, or the first bad coordinate.
pub fn read(texts: &[[String; 3]], read: input::Reader<'_>) -> Result<Vec<DVec4>, FieldError> {
    if texts.len() > MAX_POINTS {
        return Err(FieldError::new(
            "points",
            crate::say!(
                "There are {0} points; at most {1} can be transformed at once",
                texts.len(),
                MAX_POINTS
            ),
        ));
    }
    texts
        .iter()
        .enumerate()
        .map(|(i, t)| {
            let n = i + 1;
            input::vec3(
                &format!("points.{}", i),
                input::components(&crate::say!("Point {0}", n)),
                t,
                read,
            )
            .map(|p| p.extend(1.0))
        })
        .collect()
}

/// The transformed points computed exactly, where the matrix was (every entry of M has an
/// exact value in this request) and the points were typed exactly: p′ = M·p recorded beside
/// glam's ([`crate::base::surd::know`]).
pub fn know_exactly(m: &DMat4, points: &[DVec4], s: &crate::context::Settings) -> Option<()> {
    use crate::base::surd::{know, known, Surd};
    if !s.display.exact || points.is_empty() {
        return None;
    }
    let rows = crate::base::matrix::rows(m);
    let exact: Vec<Vec<Surd>> = rows
        .iter()
        .map(|r| r.iter().map(|&x| known(x)).collect())
        .collect::<Option<_>>()?;
    for (i, p) in points.iter().enumerate() {
        let [x] = s
            .exact_vectors(&[(&format!("points.{i}"), p.truncate())])?
            .try_into()
            .ok()?;
        let column = [x[0].clone(), x[1].clone(), x[2].clone(), Surd::int(1)];
        let q = *m * *p;
        let scale =
            p.abs().max_element() * rows.iter().flatten().fold(1.0, |a: f64, b| a.max(b.abs()));
        for (k, row) in exact.iter().enumerate() {
            let mut sum = Surd::zero();
            for (e, c) in row.iter().zip(&column) {
                sum = sum.checked_add(&e.checked_mul(c)?)?;
            }
            know(q[k], &sum, scale);
        }
    }
    Some(())
}

/// A projective matrix's points back in space: each p′ divided by its w′ (the perspective
/// divide), said for a point behind the camera (w′ < 0) and refused for one at infinity (w′ = 0).
fn divide_by_w(built: &Built, points: &[DVec4], b: &mut Builder) {
    let mut lines = Vec::new();
    let mut values = Vec::new();
    let mut notes = Vec::new();
    for (i, p) in points.iter().enumerate() {
        let q = built.matrix * *p;
        let label = format!("p'_{{{}}}/w'", i + 1);
        if q.w == 0.0 {
            notes.push(crate::say!(
                "Point {0} has w′ = 0: it goes to infinity (it lies in the plane of the eye), so it cannot be divided by w′.",
                i + 1
            ));
            continue;
        }
        let d = q.truncate() / q.w;
        if q.w < 0.0 {
            notes.push(crate::say!(
                "Point {0} has w′ < 0: it is behind the camera, and the divide flips it through the centre, so it must be clipped away before it is drawn.",
                i + 1
            ));
        }
        lines.push(crate::formula!(
            "# = #",
            Node::label(&label),
            b.column(&d.to_array())
        ));
        values.push(
            b.vector(&label, &d.to_array())
                .keyed(&format!("divided.{}", i + 1)),
        );
        b.result(
            &format!("divided.{}", i + 1),
            b.vector(&label, &d.to_array()),
        );
    }
    if lines.is_empty() {
        for n in notes {
            b.warning(n);
        }
        return;
    }
    let explanation = notes.into_iter().fold(
        crate::messages::sentence::Sentence::from("A projective matrix leaves w′ ≠ 1: the point in space it stands for is (x′/w′, y′/w′, z′/w′). For a projection these are the normalised device coordinates, where the view volume is the cube of clip space."),
        crate::messages::sentence::Sentence::and,
    );
    b.step(
        "Divide by w′: the points in space",
        explanation,
        "p'/w' = \\left(\\frac{x'}{w'},\\ \\frac{y'}{w'},\\ \\frac{z'}{w'}\\right)",
        Node::join(lines, ",\\quad "),
        values,
    );
}

/// The steps of p′ = M·p for each point: the product, the divide by w′ where M is projective,
/// and the first points' coordinates written out as row-times-column sums.
pub fn explain(built: &Built, points: &[DVec4], b: &mut Builder) {
    let m_rows = rows(&built.matrix);
    let mut values = Vec::new();
    let mut lines = Vec::new();
    let mut projective = false;
    for (i, p) in points.iter().enumerate() {
        let q = built.matrix * *p;
        let label = format!("p'_{{{}}}", i + 1);
        if q.w != 1.0 {
            projective = true;
        }
        lines.push(crate::formula!(
            "# = #",
            Node::label(&label),
            b.column(&q.to_array())
        ));
        let key = format!("{}{}", crate::steps::keys::POINT, i + 1);
        values.push(b.vector(&label, &q.to_array()).keyed(&key));
        b.result(&key, b.vector(&label, &q.to_array()));
    }
    let explanation = if projective {
        "Each point is written as a column with w = 1 and multiplied by the matrix; where w′ ≠ 1 the matrix is projective and the point in space is (x′/w′, y′/w′, z′/w′)."
    } else {
        "Each point is written as a column with w = 1 and multiplied by the matrix."
    };
    b.step(
        "Apply the matrix to the points",
        explanation,
        crate::formula!("p' = #\\,p", Node::label(&built.symbol)),
        crate::formula!(
            "# = # \\cdot p,\\quad #",
            Node::label(&built.symbol),
            b.mat(&m_rows),
            Node::join(lines, ",\\quad ")
        ),
        values,
    );
    if projective {
        divide_by_w(built, points, b);
    }
    // Each coordinate of the first points as the row-times-column sum it is, with the numbers.
    const WRITTEN_OUT: usize = 3;
    for (n, p) in points.iter().enumerate().take(WRITTEN_OUT) {
        let q = built.matrix * *p;
        let coords = if projective { 4 } else { 3 };
        let name = ["x", "y", "z", "w"];
        let lines: Vec<Node> = (0..coords)
            .map(|i| {
                let terms =
                    (0..4).map(|j| crate::formula!("(#)(#)", b.num(m_rows[i][j]), b.num(p[j])));
                crate::formula!("#' = # = #", name[i], Node::join(terms, " + "), b.num(q[i]))
            })
            .collect();
        let more = if n + 1 == WRITTEN_OUT && points.len() > WRITTEN_OUT {
            crate::say!(
                "The other {0} points are multiplied the same way (their results are below).",
                points.len() - WRITTEN_OUT
            )
        } else {
            crate::messages::sentence::Sentence::none()
        };
        b.step(
            crate::say!("Point {0}: each row times the column", n + 1),
            crate::say!("Each coordinate of p′ is a row of the matrix times the column (x, y, z, 1): the sum of four products.").and(more),
            "x' = m_{11}x + m_{12}y + m_{13}z + m_{14}\\cdot 1,\\quad y' = m_{21}x + \\dots,\\quad z' = m_{31}x + \\dots",
            Node::join(lines, ",\\quad "),
            vec![],
        );
    }
}
