//! Keyframe interpolation: LERP, SLERP and SQUAD (the lecture's last slides).
//!
//! * LERP(q₁, q₂, t) = (1 − t)q₁ + t·q₂ leaves the unit sphere (|q(t)| < 1 between the ends); the
//!   normalised form is offered.
//! * SLERP(q₁, q₂, t) = q₁·sin((1 − t)Ω)/sin Ω + q₂·sin(tΩ)/sin Ω, with Ω the 4D angle between
//!   them computed stably as 2·atan2(|q₂ − q₁|, |q₂ + q₁|). For Ω → 0 the weights tend to
//!   (1 − t, t), used below Ω = 1e-8 where they agree to f64 precision. By default q₂ is negated
//!   when q₁·q₂ < 0 (the shortest path; the lecture does not do this); a switch turns it off.
//! * SQUAD(qᵢ, qᵢ₊₁, aᵢ, aᵢ₊₁, t) = slerp(slerp(qᵢ, qᵢ₊₁, t), slerp(aᵢ, aᵢ₊₁, t), 2t(1 − t)) with
//!   Shoemake's inner points aᵢ = qᵢ·exp(−(log(qᵢ⁻¹qᵢ₊₁) + log(qᵢ⁻¹qᵢ₋₁))/4) (the slide's is
//!   garbled) and aᵢ = qᵢ at the two end keyframes. SQUAD is C¹ at the keyframes (the slide says C²).
//!
//! Several keyframes share t ∈ [0, 1] evenly: segment i covers [i/(n−1), (i+1)/(n−1)].

use glam::{DQuat, DVec4};

use crate::base::json::{self, ToJson};

use crate::context::Settings;
use crate::messages::errors::FieldError;
use crate::rotations::conversions::axis_angle_to_quat;
use crate::rotations::euler::Sequence;
use crate::rotations::quaternion::{self, angle_between, conjugate, exp, hamilton, log, norm};
use crate::steps::math::Node;
use crate::steps::{Builder, Derivation};
use crate::text::input;

/// The most keyframes one request may have.
pub const MAX_KEYS: usize = 64;
/// The most samples one batch may produce (10⁷: 320 MB of quaternions).
pub const MAX_SAMPLES: usize = 10_000_000;
/// Below this 4D angle SLERP's weights are (1 − t, t) to f64 precision.
pub const SMALL_OMEGA: f64 = 1e-8;

fn v4(q: DQuat) -> DVec4 {
    DVec4::from(q)
}

fn q4(v: DVec4) -> DQuat {
    DQuat::from_vec4(v)
}

/// (1 − t)q₁ + t·q₂, not normalised.
pub fn lerp(q1: DQuat, q2: DQuat, t: f64) -> DQuat {
    q4(v4(q1) * (1.0 - t) + v4(q2) * t)
}

/// The 4D angle Ω between unit q₁ and q₂, stably.
pub fn omega(q1: DQuat, q2: DQuat) -> f64 {
    2.0 * (v4(q2) - v4(q1)).length().atan2((v4(q2) + v4(q1)).length())
}

/// π/2 in two parts for the Cody–Waite reductions: its first 33 bits, and the rest.
const PIO2_1: f64 = 1.570_796_326_734_125_614_17;
const PIO2_1T: f64 = 6.077_100_506_506_192_249_32e-11;

/// sin x for x ∈ [0, π] (SLERP's arguments tΩ and (1 − t)Ω never leave it), to within 1 ulp.
///
/// The general `sin` first reduces any argument modulo π/2 with a long path for huge ones; here
/// one Cody–Waite step with a two-part π/2 is exact enough, and the two fdlibm kernels
/// (Sun Microsystems' public polynomials for |r| ≤ π/4) finish. This halves the cost of a SLERP
/// sample in wasm, where `sin` is a software routine. Outside [0, π] it falls back to `f64::sin`.
#[inline]
pub fn sin_0_pi(x: f64) -> f64 {
    if !(0.0..=std::f64::consts::PI).contains(&x) {
        return x.sin();
    }
    if x <= std::f64::consts::FRAC_PI_4 {
        return kernel_sin(x, 0.0);
    }
    const PIO2_2: f64 = 6.077_100_506_303_965_976_60e-11; // next 33 bits
    const PIO2_2T: f64 = 2.022_266_248_795_950_631_54e-21; // π/2 − PIO2_1 − PIO2_2
    let n = if x < 3.0 * std::f64::consts::FRAC_PI_4 {
        1.0
    } else {
        2.0
    };
    let mut hi = x - n * PIO2_1; // exact (Sterbenz)
    let mut w = n * PIO2_1T;
    let mut r = hi - w;
    if r.abs() < 1e-3 {
        // Near π the first two parts cancel: take 33 more bits of π/2 (fdlibm's second round).
        let t = hi;
        w = n * PIO2_2;
        hi = t - w;
        w = n * PIO2_2T - ((t - hi) - w);
        r = hi - w;
    }
    let y = (hi - r) - w;
    if n == 1.0 {
        kernel_cos(r, y)
    } else {
        -kernel_sin(r, y)
    }
}

/// fdlibm's __kernel_sin(x, y, 1): sin(x + y) for |x| ≤ π/4, y the tail of x.
#[inline]
fn kernel_sin(x: f64, y: f64) -> f64 {
    let [s1, s2, s3, s4, s5, s6] = SIN_C;
    let z = x * x;
    let v = z * x;
    let r = s2 + z * (s3 + z * (s4 + z * (s5 + z * s6)));
    x - ((z * (0.5 * y - v * r) - y) - v * s1)
}

/// fdlibm's __kernel_cos(x, y): cos(x + y) for |x| ≤ π/4.
#[inline]
fn kernel_cos(x: f64, y: f64) -> f64 {
    let [c1, c2, c3, c4, c5, c6] = COS_C;
    let z = x * x;
    let w = z * z;
    let r = z * (c1 + z * (c2 + z * c3)) + w * w * (c4 + z * (c5 + z * c6));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    w + (((1.0 - w) - hz) + (z * r - x * y))
}

/// (sin x, cos x) for x ∈ [0, π], both to within about 1 ε absolute (SLERP multiplies them
/// by unit quaternions, so absolute accuracy is what counts).
///
/// One Cody–Waite reduction x = n·π/2 + r, |r| ≤ π/4, n ∈ {0, 1, 2}, shared by both; then the
/// fdlibm minimax polynomials for sin r and cos r (Sun Microsystems' public coefficients),
/// evaluated side by side: in a build with WebAssembly SIMD (`+simd128`) as the two lanes of one
/// f64x2, otherwise as two scalar Horner chains with the same operations in the same order, so
/// the two builds give the same bits ([`sin_cos_0_pi_scalar`] is the scalar one, in every build,
/// for the test that says so). Outside [0, π] it falls back to `f64::sin_cos`.
#[inline]
pub fn sin_cos_0_pi(x: f64) -> (f64, f64) {
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    {
        simd::sin_cos_0_pi(x)
    }
    #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
    {
        sin_cos_0_pi_scalar(x)
    }
}

/// The polynomial coefficients of [`sin_cos_0_pi`]: sin r = r + r·z·S(z), cos r = 1 − z/2 +
/// z²·C(z) with z = r², S and C of degree 5 (fdlibm's __kernel_sin S1…S6, __kernel_cos C1…C6).
const SIN_C: [f64; 6] = [
    -1.666_666_666_666_663_243_48e-01,
    8.333_333_333_322_489_461_24e-03,
    -1.984_126_982_985_794_931_26e-04,
    2.755_731_370_707_006_767_89e-06,
    -2.505_076_025_340_686_341_95e-08,
    1.589_690_995_211_550_102_21e-10,
];
const COS_C: [f64; 6] = [
    4.166_666_666_666_660_190_37e-02,
    -1.388_888_888_887_410_957_49e-03,
    2.480_158_728_947_672_941_57e-05,
    -2.755_731_435_139_066_330_35e-07,
    2.087_572_321_298_174_827_47e-09,
    -1.135_964_755_778_819_482_28e-11,
];

/// The reduction of [`sin_cos_0_pi`]: (n, r) with x = n·π/2 + r.
#[inline(always)]
fn reduce_0_pi(x: f64) -> (u32, f64) {
    let n = if x <= std::f64::consts::FRAC_PI_4 {
        0
    } else if x < 3.0 * std::f64::consts::FRAC_PI_4 {
        1
    } else {
        2
    };
    let nf = n as f64;
    // x − n·PIO2_1 is exact (Sterbenz); the tail PIO2_1T leaves an absolute error near 1e-21.
    (n, (x - nf * PIO2_1) - nf * PIO2_1T)
}

/// (sin x, cos x) from the kernel values (sin r, cos r) and the quadrant n.
#[inline(always)]
fn quadrant(n: u32, s: f64, c: f64) -> (f64, f64) {
    match n {
        0 => (s, c),
        1 => (c, -s),
        _ => (-s, -c),
    }
}

/// The scalar [`sin_cos_0_pi`] (every build has it).
#[inline]
pub fn sin_cos_0_pi_scalar(x: f64) -> (f64, f64) {
    if !(0.0..=std::f64::consts::PI).contains(&x) {
        return x.sin_cos();
    }
    let (n, r) = reduce_0_pi(x);
    let z = r * r;
    // Estrin's scheme (z², z⁴ alongside): shorter dependency chains than Horner's, so the
    // pipelined SIMD loop is not latency-bound; the same order in both builds.
    let z2 = z * z;
    let z4 = z2 * z2;
    let ps =
        (SIN_C[0] + SIN_C[1] * z) + z2 * (SIN_C[2] + SIN_C[3] * z) + z4 * (SIN_C[4] + SIN_C[5] * z);
    let pc =
        (COS_C[0] + COS_C[1] * z) + z2 * (COS_C[2] + COS_C[3] * z) + z4 * (COS_C[4] + COS_C[5] * z);
    let s = r + (r * z) * ps;
    let c = (1.0 - 0.5 * z) + (z * z) * pc;
    quadrant(n, s, c)
}

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod simd {
    //! The two Horner chains of `sin_cos_0_pi` as the lanes of one f64x2 (lane 0 sin, lane 1
    //! cos): the same operations per lane as the scalar code, hence the same bits.
    use core::arch::wasm32::*;

    use super::{quadrant, reduce_0_pi, COS_C, PIO2_1, PIO2_1T, SIN_C};

    #[inline]
    pub fn sin_cos_0_pi(x: f64) -> (f64, f64) {
        if !(0.0..=std::f64::consts::PI).contains(&x) {
            return x.sin_cos();
        }
        let (n, r) = reduce_0_pi(x);
        let z = r * r;
        let (zz, z2) = (f64x2_splat(z), f64x2_splat(z * z));
        let z4 = f64x2_mul(z2, z2);
        let pair = |a: usize| {
            f64x2_add(
                f64x2(SIN_C[a], COS_C[a]),
                f64x2_mul(f64x2(SIN_C[a + 1], COS_C[a + 1]), zz),
            )
        };
        let p = f64x2_add(
            f64x2_add(pair(0), f64x2_mul(z2, pair(2))),
            f64x2_mul(z4, pair(4)),
        );
        let v = f64x2_add(f64x2(r, 1.0 - 0.5 * z), f64x2_mul(f64x2(r * z, z * z), p));
        quadrant(n, f64x2_extract_lane::<0>(v), f64x2_extract_lane::<1>(v))
    }

    /// q₁·cos(x) + e·sin(x) at x = k·step·Ω for every sample k, two samples per iteration (one
    /// per lane): the reduction, both polynomials and the quadrant choice of the scalar code
    /// done lane-wise with the same operations, so every bit agrees with `sin_cos_0_pi`.
    pub fn fill_arc(q1: glam::DVec4, e: glam::DVec4, om: f64, step: f64, quats: &mut [f64]) {
        let one = f64x2_splat(1.0);
        let (p4, p34) = (
            f64x2_splat(std::f64::consts::FRAC_PI_4),
            f64x2_splat(3.0 * std::f64::consts::FRAC_PI_4),
        );
        let n = quats.len() / 4;
        let mut chunks = quats.chunks_exact_mut(8);
        let mut k = 0usize;
        // [k, k + 1] as f64 (exact: integers below 2⁵³), so x = (k·step)·Ω as the scalar code.
        let (mut kk, two, stepv, omv) = (
            f64x2(0.0, 1.0),
            f64x2_splat(2.0),
            f64x2_splat(step),
            f64x2_splat(om),
        );
        for out in &mut chunks {
            let x = f64x2_mul(f64x2_mul(kk, stepv), omv);
            kk = f64x2_add(kk, two);
            // n = [x > π/4] + [x ≥ 3π/4], as the scalar branches choose it.
            let m1 = f64x2_gt(x, p4);
            let m2 = f64x2_ge(x, p34);
            let nf = f64x2_add(v128_and(m1, one), v128_and(m2, one));
            let r = f64x2_sub(
                f64x2_sub(x, f64x2_mul(nf, f64x2_splat(PIO2_1))),
                f64x2_mul(nf, f64x2_splat(PIO2_1T)),
            );
            let z = f64x2_mul(r, r);
            let z2 = f64x2_mul(z, z);
            let z4 = f64x2_mul(z2, z2);
            let est = |c: &[f64; 6]| {
                let pair =
                    |a: usize| f64x2_add(f64x2_splat(c[a]), f64x2_mul(f64x2_splat(c[a + 1]), z));
                f64x2_add(
                    f64x2_add(pair(0), f64x2_mul(z2, pair(2))),
                    f64x2_mul(z4, pair(4)),
                )
            };
            let (ps, pc) = (est(&SIN_C), est(&COS_C));
            let sk = f64x2_add(r, f64x2_mul(f64x2_mul(r, z), ps));
            let ck = f64x2_add(
                f64x2_sub(one, f64x2_mul(f64x2_splat(0.5), z)),
                f64x2_mul(f64x2_mul(z, z), pc),
            );
            // Quadrants: n = 0 → (S, C); 1 → (C, −S); 2 → (−S, −C).
            let s = v128_bitselect(v128_bitselect(f64x2_neg(sk), ck, m2), sk, m1);
            let c = v128_bitselect(v128_bitselect(f64x2_neg(ck), f64x2_neg(sk), m2), ck, m1);
            // The four components of both samples as vectors (lane 0 sample k, lane 1 k + 1),
            // then interleaved into x y z w x y z w.
            let xs = f64x2_add(
                f64x2_mul(f64x2_splat(q1.x), c),
                f64x2_mul(f64x2_splat(e.x), s),
            );
            let ys = f64x2_add(
                f64x2_mul(f64x2_splat(q1.y), c),
                f64x2_mul(f64x2_splat(e.y), s),
            );
            let zs = f64x2_add(
                f64x2_mul(f64x2_splat(q1.z), c),
                f64x2_mul(f64x2_splat(e.z), s),
            );
            let ws = f64x2_add(
                f64x2_mul(f64x2_splat(q1.w), c),
                f64x2_mul(f64x2_splat(e.w), s),
            );
            let ptr = out.as_mut_ptr() as *mut v128;
            // SAFETY: `out` is a chunk of exactly 8 f64 (64 bytes); v128_store allows any
            // alignment.
            unsafe {
                v128_store(ptr, i64x2_shuffle::<0, 2>(xs, ys));
                v128_store(ptr.add(1), i64x2_shuffle::<0, 2>(zs, ws));
                v128_store(ptr.add(2), i64x2_shuffle::<1, 3>(xs, ys));
                v128_store(ptr.add(3), i64x2_shuffle::<1, 3>(zs, ws));
            }
            k += 2;
        }
        if k < n {
            let (s, c) = sin_cos_0_pi(k as f64 * step * om);
            chunks
                .into_remainder()
                .copy_from_slice(&(q1 * c + e * s).to_array());
        }
    }
}

/// SLERP's two weights for angle Ω at t.
pub fn slerp_weights(omega: f64, t: f64) -> (f64, f64) {
    if omega < SMALL_OMEGA {
        (1.0 - t, t)
    } else {
        let s = omega.sin();
        (sin_0_pi((1.0 - t) * omega) / s, sin_0_pi(t * omega) / s)
    }
}

/// The shortest-path partner of q₂ for q₁ (negated when q₁·q₂ < 0).
pub fn shortest(q1: DQuat, q2: DQuat) -> DQuat {
    if q1.dot(q2) < 0.0 {
        -q2
    } else {
        q2
    }
}

/// SLERP of unit quaternions, along the arc from q₁ to q₂ as given (no flip); exactly q₁ at
/// t = 0 and q₂ at t = 1, and for opposite q₁, q₂ the circle of [`SlerpSegment::with_axis`].
pub fn slerp(q1: DQuat, q2: DQuat, t: f64) -> DQuat {
    SlerpSegment::new(q1, q2).at(t)
}

/// Below this chord |q₁ + q₂| the keyframes are opposite points of the 4D sphere (q₂ ≈ −q₁).
///
/// Every great circle through q₁ also passes through −q₁, so two (nearly) opposite keyframes do
/// not say which circle SLERP should follow, and the usual weights sin((1 − t)Ω)/sin Ω divide by
/// a sin Ω that is all rounding. Inside this band the circle is built from q₁ and a unit 4D
/// direction e ⟂ q₁ instead: q(t) = q₁·cos(tΩ) + e·sin(tΩ), which has unit length by construction.
pub const ANTIPODAL: f64 = 1e-6;

/// The part of q₂ perpendicular to q₁ smaller than this is rounding, not a direction.
pub const NOISE: f64 = 1e-12;

/// How a segment's great circle was chosen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Circle {
    /// The two keyframes determine it (the ordinary case).
    Defined,
    /// Nearly opposite keyframes whose small difference still fixes the circle; it is very
    /// sensitive to their last digits.
    Sensitive,
    /// Opposite keyframes: the circle is the turn about this axis, the keyframes' own.
    FromAxis(glam::DVec3),
    /// Opposite keyframes with no axis of their own: the turn about this axis was taken.
    Ambiguous(glam::DVec3),
}

/// A SLERP segment prepared once and evaluated at many t (the batch path):
/// q(t) = q₁·cos(tΩ) + e·sin(tΩ), with e the unit 4D direction ⟂ q₁ in the plane of q₁ and q₂
/// (the same great arc as the lecture's q₁·sin((1 − t)Ω)/sin Ω + q₂·sin(tΩ)/sin Ω, written
/// so that one sine–cosine pair per sample suffices and |q(t)| = 1 to rounding even when
/// sin Ω is tiny).
#[derive(Clone, Copy, Debug)]
pub struct SlerpSegment {
    q1: DVec4,
    q2: DVec4,
    omega: f64,
    /// The unit direction e ⟂ q₁ of the circle (zero below [`SMALL_OMEGA`], where the
    /// weights are (1 − t, t)).
    e: DVec4,
    pub circle: Circle,
}

/// The own axis of a unit quaternion (v/|v|), if it is not a turn by (a multiple of) 360°.
fn own_axis(q: DQuat) -> Option<glam::DVec3> {
    let v = q.xyz();
    (v.length() >= ANTIPODAL).then(|| v.normalize())
}

impl SlerpSegment {
    /// The segment from unit q₁ to unit q₂ as given.
    pub fn new(q1: DQuat, q2: DQuat) -> Self {
        Self::with_axis(q1, q2, None)
    }

    /// The segment from unit q₁ to unit q₂; `axis` is the axis the keyframes were typed with
    /// (axis–angle keyframes), which decides the circle when q₂ = −q₁.
    pub fn with_axis(q1: DQuat, q2: DQuat, axis: Option<glam::DVec3>) -> Self {
        let omega = omega(q1, q2);
        let (a, b) = (v4(q1), v4(q2));
        let mut seg = SlerpSegment {
            q1: a,
            q2: b,
            omega,
            e: DVec4::ZERO,
            circle: Circle::Defined,
        };
        if omega < SMALL_OMEGA {
            return seg;
        }
        let p = b - a * a.dot(b);
        let (e, circle) = if (a + b).length() >= ANTIPODAL {
            (p, Circle::Defined)
        } else if p.length() >= NOISE {
            (p, Circle::Sensitive)
        } else {
            let hint = axis.or_else(|| own_axis(q1)).or_else(|| own_axis(q2));
            let (u, circle) = match hint {
                Some(u) => (u, Circle::FromAxis(u)),
                None => (glam::DVec3::Z, Circle::Ambiguous(glam::DVec3::Z)),
            };
            // q₁·(u, 0) is the velocity of turning about u from q₁: a unit 4D vector ⟂ q₁.
            let e = v4(quaternion::hamilton(
                q1,
                DQuat::from_xyzw(u.x, u.y, u.z, 0.0),
            ));
            // Of the circle's two senses, the one towards q₂ (its rounding says which way the
            // keyframes were typed: z 0° → z 360° turns positively).
            (if e.dot(b) < 0.0 { -e } else { e }, circle)
        };
        // Once more against q₁ (Gram–Schmidt twice): p comes from a cancellation when q₂ is
        // near ±q₁, and any part of e along q₁ would take the samples off the unit sphere.
        let e = e / e.length();
        let e = e - a * a.dot(e);
        seg.e = e / e.length();
        seg.circle = circle;
        seg
    }

    /// The 4D angle Ω of the segment.
    pub fn omega(&self) -> f64 {
        self.omega
    }

    /// The lecture's two weights sin((1 − t)Ω)/sin Ω and sin(tΩ)/sin Ω at t, for the steps
    /// (None on an opposite-keyframe circle, where sin Ω = 0).
    pub fn weights(&self, t: f64) -> Option<(f64, f64)> {
        matches!(self.circle, Circle::Defined).then(|| slerp_weights(self.omega, t))
    }

    /// The rotation at local t; exactly the keyframes at t = 0 and t = 1.
    #[inline]
    pub fn at(&self, t: f64) -> DQuat {
        if t == 0.0 {
            return q4(self.q1);
        }
        if t == 1.0 {
            return q4(self.q2);
        }
        if self.omega < SMALL_OMEGA {
            return q4(self.q1 * (1.0 - t) + self.q2 * t);
        }
        let (s, c) = sin_cos_0_pi(t * self.omega);
        q4(self.q1 * c + self.e * s)
    }

    /// `at(k·step)` for every sample k, as x, y, z, w into `quats`, bit for bit: the same
    /// operations with the per-sample tests of `at` hoisted out (t = 0 and t = 1 are written
    /// last). With SIMD, two samples per step, one per lane.
    pub fn fill(&self, quats: &mut [f64], step: f64) {
        let n = quats.len() / 4;
        if self.omega < SMALL_OMEGA || n < 2 {
            fill(quats, step, |t| self.at(t));
            return;
        }
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        simd::fill_arc(self.q1, self.e, self.omega, step, quats);
        #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
        {
            let (q1, e, om) = (self.q1, self.e, self.omega);
            for (k, out) in quats.chunks_exact_mut(4).enumerate() {
                let (s, c) = sin_cos_0_pi_scalar(k as f64 * step * om);
                out.copy_from_slice(&(q1 * c + e * s).to_array());
            }
        }
        // The ends as `at` gives them: q₁ at t = 0, and at the last t (1, or what (n − 1)·step
        // rounds to) whatever `at` says, also when that t lies a rounding beyond 1.
        quats[..4].copy_from_slice(&self.q1.to_array());
        let last = (n - 1) as f64 * step;
        quats[4 * (n - 1)..4 * n].copy_from_slice(&self.at(last).to_array());
    }
}

/// Shoemake's inner quadrangle point for keyframe i (qᵢ itself at the two ends).
pub fn inner_point(prev: Option<DQuat>, q: DQuat, next: Option<DQuat>) -> DQuat {
    match (prev, next) {
        (Some(p), Some(n)) => {
            let inv = conjugate(q); // unit: q⁻¹ = q*
            let l1 = log(hamilton(inv, n)).unwrap_or(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0));
            let l0 = log(hamilton(inv, p)).unwrap_or(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0));
            let e = q4((v4(l1) + v4(l0)) * -0.25);
            hamilton(q, exp(DQuat::from_xyzw(e.x, e.y, e.z, 0.0)))
        }
        _ => q,
    }
}

/// How the keyframes are interpolated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    Lerp,
    Slerp,
    Squad,
}

crate::json_names!(Method { "lerp" => Method::Lerp, "slerp" => Method::Slerp, "squad" => Method::Squad });

impl Method {
    pub const ALL: [Method; 3] = [Method::Lerp, Method::Slerp, Method::Squad];
}

/// Keyframes made ready for interpolation: unit, sign-aligned (if shortest), with SQUAD's
/// inner points made on first use (LERP and SLERP do not need their logs and exponentials).
#[derive(Clone, Debug)]
pub struct Path {
    pub keys: Vec<DQuat>,
    pub segments: Vec<SlerpSegment>,
    /// The axis each keyframe was typed with (empty when none), for the inner segments.
    axes: Vec<Option<glam::DVec3>>,
    squad: std::cell::OnceCell<SquadInner>,
    /// The time each keyframe is reached at (increasing, see [`key_times`]): the path's
    /// parameter then runs over [t₀, tₙ]. None: over [0, 1], keyframe i at i/n.
    times: Option<Vec<f64>>,
}

/// Key times t₀ < t₁ < …, one per keyframe, checked.
///
/// # Errors
/// Another count than `keys`, a time that is not finite, or times that do not increase.
pub fn key_times(times: &[f64], keys: usize) -> Result<Vec<f64>, FieldError> {
    if times.len() != keys {
        return Err(FieldError::new(
            "times",
            crate::say!(
                "There are {0} key times for {1} keyframes: give one time per keyframe (or none)",
                times.len(),
                keys
            ),
        ));
    }
    if let Some(i) = times.iter().position(|t| !t.is_finite()) {
        return Err(FieldError::new(
            "times",
            crate::say!("Key time {0} is too large", i + 1),
        ));
    }
    if let Some(i) = (1..times.len()).find(|&i| times[i] <= times[i - 1]) {
        return Err(FieldError::new(
            "times",
            crate::say!(
                "Key time {0} is not after key time {1}: the times must increase, one keyframe after another",
                i + 1,
                i
            ),
        ));
    }
    let span = times[times.len() - 1] - times[0];
    if !span.is_finite() {
        return Err(FieldError::new(
            "times",
            "The key times span too wide a range for 64-bit numbers",
        ));
    }
    Ok(times.to_vec())
}

/// SQUAD's inner points sᵢ and the segments between neighbouring ones.
#[derive(Clone, Debug)]
struct SquadInner {
    points: Vec<DQuat>,
    segments: Vec<SlerpSegment>,
}

/// The axis typed with keyframe i + 1, else with keyframe i: it decides segment i's circle
/// when its keyframes are opposite.
fn typed_axis(axes: &[Option<glam::DVec3>], i: usize) -> Option<glam::DVec3> {
    let axis = |i: usize| axes.get(i).copied().flatten();
    axis(i + 1).or(axis(i))
}

impl Path {
    /// # Errors
    /// Fewer than two keyframes, more than [`MAX_KEYS`], or a zero or non-finite keyframe.
    pub fn new(keys: &[DQuat], shortest_path: bool) -> Result<Path, FieldError> {
        Self::with_axes(keys, &[], shortest_path)
    }

    /// As [`Path::new`], with the axis each keyframe was typed with (`None` where it has none,
    /// or `axes` empty): where two neighbouring keyframes are opposite quaternions, that axis
    /// decides which great circle joins them (z 0° → z 360° turns about z).
    ///
    /// # Errors
    /// As [`Path::new`].
    pub fn with_axes(
        keys: &[DQuat],
        axes: &[Option<glam::DVec3>],
        shortest_path: bool,
    ) -> Result<Path, FieldError> {
        if keys.len() < 2 {
            return Err(FieldError::new(
                "keys",
                "Interpolation needs at least two keyframes",
            ));
        }
        if keys.len() > MAX_KEYS {
            return Err(FieldError::new(
                "keys",
                crate::say!("At most {0} keyframes are allowed", MAX_KEYS),
            ));
        }
        let mut out: Vec<DQuat> = Vec::with_capacity(keys.len());
        for (i, &k) in keys.iter().enumerate() {
            let n = norm(k);
            if !k.is_finite() || n == 0.0 || !n.is_finite() {
                return Err(FieldError::new(
                    &format!("keys.{}", i),
                    crate::say!("Keyframe {0} is not a rotation (zero or too large)", i + 1),
                ));
            }
            let u = quaternion::unit_kept(k);
            let u = match out.last() {
                Some(&prev) if shortest_path => shortest(prev, u),
                _ => u,
            };
            out.push(u);
        }
        let segments = out
            .windows(2)
            .enumerate()
            .map(|(i, w)| SlerpSegment::with_axis(w[0], w[1], typed_axis(axes, i)))
            .collect();
        Ok(Path {
            keys: out,
            segments,
            axes: axes.to_vec(),
            squad: std::cell::OnceCell::new(),
            times: None,
        })
    }

    /// The same path with keyframe i reached at time `times[i]` (from [`key_times`]): its
    /// parameter is then the time, from the first key time to the last.
    pub fn with_times(mut self, times: Vec<f64>) -> Path {
        debug_assert_eq!(times.len(), self.keys.len());
        self.times = Some(times);
        self
    }

    /// The range of the path's parameter: [0, 1], or [t₀, tₙ] with key times.
    pub fn domain(&self) -> (f64, f64) {
        match &self.times {
            Some(t) => (t[0], t[t.len() - 1]),
            None => (0.0, 1.0),
        }
    }

    fn squad(&self) -> &SquadInner {
        self.squad.get_or_init(|| {
            let keys = &self.keys;
            let points: Vec<DQuat> = (0..keys.len())
                .map(|i| {
                    let prev = if i > 0 { Some(keys[i - 1]) } else { None };
                    inner_point(prev, keys[i], keys.get(i + 1).copied())
                })
                .collect();
            let segments = points
                .windows(2)
                .enumerate()
                .map(|(i, w)| SlerpSegment::with_axis(w[0], w[1], typed_axis(&self.axes, i)))
                .collect();
            SquadInner { points, segments }
        })
    }

    /// SQUAD's inner points s₀ … sₙ₋₁ (one per keyframe).
    pub fn inner(&self) -> &[DQuat] {
        &self.squad().points
    }

    /// The SLERP segments between neighbouring inner points.
    pub fn inner_segments(&self) -> &[SlerpSegment] {
        &self.squad().segments
    }

    /// The first segment whose keyframes are opposite quaternions (q₂ ≈ −q₁, |q₁ + q₂| below
    /// [`ANTIPODAL`]): LERP's chord between them passes through (or next to) the zero
    /// quaternion, which is no rotation.
    pub fn opposite_segment(&self) -> Option<usize> {
        // Exactly the segments whose circle was not fixed by the two keyframes alone.
        self.segments
            .iter()
            .position(|s| !matches!(s.circle, Circle::Defined))
    }

    /// The segment and local parameter for t in the path's [`domain`](Path::domain): evenly
    /// spaced keyframes on [0, 1], or with key times the segment [tᵢ, tᵢ₊₁] holding t and
    /// s = (t − tᵢ)/(tᵢ₊₁ − tᵢ), as scipy's Slerp(times) computes it.
    #[inline]
    pub fn locate(&self, t: f64) -> (usize, f64) {
        let n = self.segments.len();
        if let Some(k) = &self.times {
            let i = k.partition_point(|&x| x <= t).saturating_sub(1).min(n - 1);
            return (i, ((t - k[i]) / (k[i + 1] - k[i])).clamp(0.0, 1.0));
        }
        let u = t * n as f64;
        let i = (u.floor() as usize).min(n - 1);
        (i, u - i as f64)
    }

    /// The interpolated rotation at t in the path's domain (LERP is normalised here).
    #[inline]
    pub fn at(&self, method: Method, t: f64) -> DQuat {
        let (i, s) = self.locate(t);
        match method {
            Method::Lerp => {
                let q = lerp(self.keys[i], self.keys[i + 1], s);
                q4(v4(q) / v4(q).length())
            }
            Method::Slerp => self.segments[i].at(s),
            Method::Squad => {
                let a = self.segments[i].at(s);
                let b = self.inner_segments()[i].at(s);
                slerp(a, b, 2.0 * s * (1.0 - s))
            }
        }
    }

    /// n = quats.len()/4 samples evenly spread over the domain (t = k/(n − 1), or with key
    /// times t₀ + (tₙ − t₀)·k/(n − 1)), written as x, y, z, w into `quats`, and, if asked, the
    /// angular speed |dθ/dt| (radians per unit t, central differences) into `speed`.
    pub fn sample_into(&self, method: Method, quats: &mut [f64], speed: Option<&mut [f64]>) {
        let n = quats.len() / 4;
        if n == 0 {
            return;
        }
        let step = if n > 1 { 1.0 / (n - 1) as f64 } else { 0.0 };
        let (a, b) = self.domain();
        let timed = self.times.is_some();
        // One loop per method, so that each inner loop is the method alone (the same operations
        // as `at`, hence bit for bit the same results).
        match (method, timed) {
            (Method::Lerp, false) => fill(quats, step, |t| self.at(Method::Lerp, t)),
            (Method::Slerp, false) => {
                if let [seg] = self.segments[..] {
                    // A single segment: no search for it per sample (locate gives i = 0 and
                    // s = t·1 − 0 = t, exactly), and a loop of its own.
                    seg.fill(quats, step);
                } else {
                    fill(quats, step, |t| self.at(Method::Slerp, t));
                }
            }
            (Method::Squad, false) => fill(quats, step, |t| self.at(Method::Squad, t)),
            (m, true) => fill(quats, step, |u| self.at(m, a + (b - a) * u)),
        }
        let Some(speed) = speed else { return };
        if n == 1 {
            speed[0] = 0.0;
            return;
        }
        let get = |k: usize| DQuat::from_slice(&quats[4 * k..4 * k + 4]);
        let width = b - a;
        for k in 0..n {
            let (lo, hi) = (k.saturating_sub(1), (k + 1).min(n - 1));
            speed[k] = angle_between(get(lo), get(hi)) / ((hi - lo) as f64 * step * width);
        }
    }
}

/// Writes f(k·step) for every sample k as x, y, z, w.
#[inline(always)]
fn fill(quats: &mut [f64], step: f64, f: impl Fn(f64) -> DQuat) {
    for (k, out) in quats.chunks_exact_mut(4).enumerate() {
        out.copy_from_slice(&f(k as f64 * step).to_array());
    }
}

/// A keyframe as typed.
#[derive(Clone, Debug)]
pub enum Keyframe {
    Quaternion { q: [String; 4] },
    AxisAngle { axis: [String; 3], angle: String },
    Euler { angles: [String; 3] },
}

/// `{ kind: "quaternion", q }`, `{ kind: "axis_angle", axis, angle }` or `{ kind: "euler", angles }`.
impl crate::base::json::FromJson for Keyframe {
    fn from_json(v: &crate::base::json::Json) -> Result<Self, String> {
        let o = v.object()?;
        let kind: String = o.get("kind")?;
        match kind.as_str() {
            "quaternion" => Ok(Keyframe::Quaternion { q: o.get("q")? }),
            "axis_angle" => Ok(Keyframe::AxisAngle {
                axis: o.get("axis")?,
                angle: o.get("angle")?,
            }),
            "euler" => Ok(Keyframe::Euler {
                angles: o.get("angles")?,
            }),
            other => Err(crate::base::json::unknown_variant(
                other,
                &["quaternion", "axis_angle", "euler"],
            )),
        }
    }
}

#[derive(Clone, Debug)]
pub struct InterpolateRequest {
    pub keys: Vec<Keyframe>,
    /// The t at which the steps are shown, in [0, 1].
    pub t: String,
    pub shortest: bool,
    /// The Euler convention of Euler keyframes and of the Euler angles shown (default ZYX).
    pub sequence: Option<String>,
    /// How many samples each plotted curve has (default 101, at most 2001).
    pub samples: Option<usize>,
    /// The time of each keyframe, increasing (scipy's `Slerp(times, rotations)`); empty: evenly
    /// spaced, and t runs over [0, 1]. Given, t is a time in [t₀, tₙ].
    pub times: Option<String>,
}

impl crate::base::json::FromJson for InterpolateRequest {
    fn from_json(v: &crate::base::json::Json) -> Result<Self, String> {
        let o = v.object()?;
        Ok(InterpolateRequest {
            keys: o.get("keys")?,
            t: o.get("t")?,
            shortest: o.opt("shortest")?.unwrap_or(true),
            sequence: o.opt("sequence")?,
            samples: o.opt("samples")?,
            times: o.opt("times")?,
        })
    }
}

/// One plotted curve: the angle turned from the first keyframe and the angular speed.
#[derive(Clone, Debug)]
pub struct Curve {
    pub method: Method,
    pub t: Vec<f64>,
    /// Degrees turned from the first keyframe.
    pub angle: Vec<f64>,
    /// Degrees per unit t.
    pub speed: Vec<f64>,
    /// The rotations themselves, x, y, z, w per sample (for the 3D view).
    pub quats: Vec<[f64; 4]>,
}

/// `{ method, t, angle, speed, quats }`, the method by its name (`slerp`).
impl ToJson for Curve {
    fn write_json(&self, out: &mut String) {
        let method = match self.method {
            Method::Lerp => "lerp",
            Method::Slerp => "slerp",
            Method::Squad => "squad",
        };
        json::object(out)
            .field("method", method)
            .field("t", &self.t)
            .field("angle", &self.angle)
            .field("speed", &self.speed)
            .field("quats", &self.quats)
            .end();
    }
}

/// The derivation at the chosen t, and the three curves for the plot.
#[derive(Clone, Debug)]
pub struct Interpolation {
    pub derivation: Derivation,
    pub curves: Vec<Curve>,
}

/// `{ derivation, curves }`.
impl ToJson for Interpolation {
    fn write_json(&self, out: &mut String) {
        json::object(out)
            .field("derivation", &self.derivation)
            .field("curves", &self.curves)
            .end();
    }
}

fn read_keys(
    req: &InterpolateRequest,
    s: &Settings,
    seq: Sequence,
    b: &mut Builder,
) -> Result<(Vec<DQuat>, Vec<Option<glam::DVec3>>), FieldError> {
    let mut lines = Vec::new();
    let mut values = Vec::new();
    let mut out = Vec::new();
    let mut axes = Vec::new();
    for (i, k) in req.keys.iter().enumerate() {
        let pre = format!("keys.{i}");
        let name = crate::say!("Keyframe {0}", i + 1);
        axes.push(None);
        let q = match k {
            Keyframe::Quaternion { q } => quaternion::read_nonzero(
                &format!("{}.q", pre),
                name.clone(),
                q,
                "which is no rotation",
                s.reader(),
            )?,
            Keyframe::AxisAngle { axis, angle } => {
                let a = input::direction(
                    &format!("{}.axis", pre),
                    crate::say!("{0}'s axis", name),
                    axis,
                    s.reader(),
                )?;
                let (theta, _) = s.angle(
                    &format!("{}.angle", pre),
                    crate::say!("{0}'s angle", name),
                    angle,
                )?;
                axes[i] = Some(a.unit);
                axis_angle_to_quat(a.unit, theta)
            }
            Keyframe::Euler { angles } => {
                let mut rad = [0.0; 3];
                for j in 0..3 {
                    (rad[j], _) = s.angle(
                        &format!("{}.angles.{}", pre, j),
                        crate::say!("{0}'s θ{1}", name, ["₁", "₂", "₃"][j]),
                        &angles[j],
                    )?;
                }
                seq.to_quat(rad)
            }
        };
        let u = quaternion::unit_kept(q);
        lines.push(crate::formula!("q_{#} = #", i + 1, b.quat_vec(u)));
        values.push(
            b.quat(&format!("q_{{{}}}", i + 1), u)
                .keyed(&format!("key.{}", i + 1)),
        );
        out.push(u);
    }
    b.step(
        "Keyframes → quaternions",
        crate::say!("The lecture's pipeline starts with q = Euler2Quaternion(frame): every keyframe becomes a unit quaternion (Euler angles in the {0} convention, axis–angle as [a·sin(θ/2), cos(θ/2)], quaternions normalised).", seq.name()),
        "q_i = \\text{Euler2Quaternion}(\\text{frame}_i)",
        crate::steps::math::Node::lines(lines),
        values,
    );
    Ok((out, axes))
}

/// The derivation at t and the plotted curves.
///
/// # Errors
/// Bad keyframes, fewer than two, t outside [0, 1] (the rule: t = 0 is the first keyframe and
/// t = 1 the last; beyond them there is nothing to interpolate), or too many samples.
pub fn interpolate(
    req: &InterpolateRequest,
    s: &Settings,
    b: &mut Builder,
) -> Result<Vec<Curve>, FieldError> {
    let seq = match &req.sequence {
        Some(t) if !t.trim().is_empty() => Sequence::parse_noted("sequence", t, s.reader())?,
        _ => Sequence::LECTURE,
    };
    let samples = req.samples.unwrap_or(101);
    if !(2..=2001).contains(&samples) {
        return Err(FieldError::new(
            "samples",
            "The plot takes between 2 and 2001 samples",
        ));
    }
    let (raw, axes) = read_keys(req, s, seq, b)?;
    let times = match req.times.as_deref().map(str::trim) {
        Some(text) if !text.is_empty() => Some(
            crate::text::paste::parse(text, s.unit)
                .map_err(|e| FieldError::new("times", e.message))?
                .flat(),
        ),
        _ => None,
    };
    let times = times.map(|ts| key_times(&ts, raw.len())).transpose()?;
    let t = input::number("t", "t", &req.t, s.reader())?;
    // t in the path's domain: [0, 1], or the key times' [t₀, tₙ].
    match &times {
        None => {
            if !(0.0..=1.0).contains(&t) {
                return Err(FieldError::new(
                    "t",
                    crate::say!("t = {0} is outside [0, 1]: t = 0 is the first keyframe and t = 1 the last, and there is nothing to interpolate beyond them", s.display.text_nonzero(t)),
                ));
            }
        }
        Some(ts) => {
            let (t0, tn) = (ts[0], ts[ts.len() - 1]);
            if !(t0..=tn).contains(&t) {
                return Err(FieldError::new(
                    "t",
                    crate::say!("t = {0} is outside the key times [{1}, {2}]: the first keyframe is at {1} and the last at {2}, and there is nothing to interpolate beyond them", s.display.text_nonzero(t), s.display.text(t0), s.display.text(tn)),
                ));
            }
        }
    }
    let path = Path::with_axes(&raw, &axes, req.shortest)?;
    let path = match &times {
        Some(ts) => path.with_times(ts.clone()),
        None => path,
    };
    let flipped: Vec<usize> = (1..raw.len())
        .filter(|&i| v4(path.keys[i]) != v4(raw[i]))
        .map(|i| i + 1)
        .collect();
    b.step(
        "The shortest path",
        if !req.shortest {
            "Off (as in the lecture): each keyframe is used as given, so where qᵢ·qᵢ₊₁ < 0 the interpolation takes the long way round (more than 180°)."
        } else if flipped.is_empty() {
            "On: q and −q are the same rotation, and each keyframe is negated if its dot product with the previous one is negative. None needed it here."
        } else {
            "On: q and −q are the same rotation, and each keyframe whose dot product with the previous one is negative is negated, so that every segment turns the short way (at most 180°)."
        },
        "q_i \\cdot q_{i+1} < 0 \\;\\Rightarrow\\; q_{i+1} := -q_{i+1}",
        if flipped.is_empty() { Node::from("\\text{no keyframe negated}") } else { crate::formula!("\\text{negated: } #", Node::join(flipped.iter().map(|&i| crate::formula!("q_{#}", i)), ", ")) },
        vec![],
    );
    let (i, local) = path.locate(t);
    if let Some(ts) = &times {
        b.step(
            "Key times: which segment, and how far into it",
            "Keyframe i is reached at time tᵢ (scipy's Slerp(times, rotations)). The time t falls in one segment [tᵢ, tᵢ₊₁], and every method runs through that segment with the local parameter s = (t − tᵢ)/(tᵢ₊₁ − tᵢ). A segment short in time is run through fast: SLERP's angular speed there is Ωᵢ/(tᵢ₊₁ − tᵢ), so it jumps at a keyframe where the spacing changes, and SQUAD's inner points, made for evenly spaced keys, keep its direction smooth but not its speed.",
            "t_i \\le t \\le t_{i+1},\\quad s = \\frac{t - t_i}{t_{i+1} - t_i}",
            crate::formula!(
                "t = #,\\quad [t_{#}, t_{#}] = [#, #],\\quad s = #",
                b.num(t),
                i + 1,
                i + 2,
                b.num(ts[i]),
                b.num(ts[i + 1]),
                b.num(local)
            ),
            vec![b.scalar("s", local).keyed("s")],
        );
    }
    let (qa, qb) = (path.keys[i], path.keys[i + 1]);
    let seg = crate::say!(
        "segment {0} (from keyframe {0} to {1}), local t = {2}",
        i + 1,
        i + 2,
        b.display().text(local)
    );
    let lerp_raw = lerp(qa, qb, local);
    let lerp_n = norm(lerp_raw);
    let opposite = path.opposite_segment();
    let lerp_u = match opposite {
        Some(j) => {
            let refusal = lerp_refusal(j).message;
            b.step(
                "LERP",
                crate::say!("A weighted average of the two keyframes ({0}). {1} So LERP is not shown here.", seg, refusal),
                "\\operatorname{Lerp}(q_1, q_2, t) = (1-t)\\,q_1 + t\\,q_2,\\quad q_2 = -q_1 \\;\\Rightarrow\\; \\operatorname{Lerp}(q_1, q_2, \\tfrac12) = 0",
                crate::formula!("\\operatorname{Lerp} = #,\\quad |q(t)| = #", b.quat_vec(lerp_raw), b.num(lerp_n)),
                vec![b.quat("\\operatorname{Lerp}", lerp_raw).keyed("lerp"), b.scalar("|q(t)|", lerp_n).keyed("lerp_norm")],
            );
            // An error message of the core's (a FieldError, in the errors' catalogue).
            b.warning(crate::say!("{0}", refusal));
            None
        }
        None => {
            let lerp_u = q4(v4(lerp_raw) / lerp_n);
            b.step(
                "LERP",
                crate::say!("A weighted average of the two keyframes ({0}). It cuts through the 4D sphere, so |q(t)| < 1 between the ends and must be normalised to be a rotation; its angular speed is not constant.", seg),
                "\\operatorname{Lerp}(q_1, q_2, t) = (1-t)\\,q_1 + t\\,q_2 = q_1 + t(q_2 - q_1)",
                crate::formula!("\\operatorname{Lerp} = #,\\quad |q(t)| = #,\\quad \\frac{q(t)}{|q(t)|} = #", b.quat_vec(lerp_raw), b.num(lerp_n), b.quat_vec(lerp_u)),
                vec![b.quat("\\operatorname{Lerp}", lerp_raw).keyed("lerp"), b.scalar("|q(t)|", lerp_n).keyed("lerp_norm"), b.quat("\\operatorname{Lerp}/|\\cdot|", lerp_u).keyed("lerp_over_norm_cdot")],
            );
            Some(lerp_u)
        }
    };
    for (j, sg) in path.segments.iter().enumerate() {
        match sg.circle {
            Circle::Ambiguous(u) => b.warning(crate::say!("Keyframes {0} and {1} are opposite quaternions (q₂ = −q₁) and neither has an axis of its own, so no single great circle joins them: every turn by 360° about any axis does. The path shown turns about the {2} axis.", j + 1, j + 2, axis_name(u, b.display()))),
            Circle::Sensitive => b.warning(crate::say!("Keyframes {0} and {1} are nearly opposite quaternions (|q₁ + q₂| < 10⁻⁶): the great circle between them is fixed only by their last digits, and a change in the eighth decimal can turn the path about another axis.", j + 1, j + 2)),
            Circle::FromAxis(_) | Circle::Defined => {}
        }
    }
    let cur = path.segments[i];
    let om = cur.omega();
    let sl = path.at(Method::Slerp, t);
    match (cur.weights(local), cur.circle) {
        (Some((wa, wb)), _) => b.step(
            "SLERP",
            crate::say!("Along the great arc of the 4D sphere at constant angular speed ({0}). Ω is the 4D angle between the keyframes, computed as 2·atan2(|q₂ − q₁|, |q₂ + q₁|), which stays accurate when they are nearly equal (where acos(q₁·q₂) loses half the digits){1}.", seg, crate::messages::sentence::Sentence::from(if om < SMALL_OMEGA { "; here Ω is below 1e-8, where the weights are (1 − t, t) to f64 precision" } else { "" })),
            "\\operatorname{Slerp}(q_1, q_2, t) = q_1\\frac{\\sin((1-t)\\Omega)}{\\sin\\Omega} + q_2\\frac{\\sin(t\\Omega)}{\\sin\\Omega},\\quad \\cos\\Omega = q_1\\cdot q_2",
            crate::formula!("\\Omega = #^\\circ,\\ \\sin\\Omega = #,\\ w_1 = #,\\ w_2 = #,\\quad \\operatorname{Slerp} = #", b.num(om.to_degrees()), b.num(om.sin()), b.num(wa), b.num(wb), b.quat_vec(sl)),
            vec![b.scalar("\\Omega", om).keyed("omega"), b.scalar("w_1", wa).keyed("w_1"), b.scalar("w_2", wb).keyed("w_2"), b.quat("\\operatorname{Slerp}", sl).keyed("slerp")],
        ),
        (None, circle) => {
            let why = match circle {
                Circle::FromAxis(u) => crate::say!("The keyframes are opposite quaternions (q₂ = −q₁: a turn by 360° apart), so sin Ω = 0 and the usual weights divide by zero; and every great circle through q₁ reaches −q₁. The keyframes' own axis, the {0} axis, picks the circle: the turn about it, q(t) = q₁·cos(tΩ) + e·sin(tΩ) with e = q₁·(u, 0) ⟂ q₁.", axis_name(u, b.display())),
                Circle::Ambiguous(u) => crate::say!("The keyframes are opposite quaternions (q₂ = −q₁) and have no axis of their own, so the path is ambiguous: the turn about the {0} axis is taken, q(t) = q₁·cos(tΩ) + e·sin(tΩ) with e = q₁·(u, 0) ⟂ q₁.", axis_name(u, b.display())),
                _ => "The keyframes are nearly opposite quaternions, so sin Ω is tiny and the usual weights would magnify rounding: the circle is written as q(t) = q₁·cos(tΩ) + e·sin(tΩ), with e the unit part of q₂ perpendicular to q₁.".into(),
            };
            b.step(
                "SLERP",
                crate::say!("Along a great arc of the 4D sphere at constant angular speed ({0}).", seg).and(why),
                "\\operatorname{Slerp}(q_1, q_2, t) = q_1\\cos(t\\Omega) + e\\,\\sin(t\\Omega),\\quad e \\perp q_1,\\ |e| = 1",
                crate::formula!("\\Omega = #^\\circ,\\quad \\operatorname{Slerp} = #", b.num(om.to_degrees()), b.quat_vec(sl)),
                vec![b.scalar("\\Omega", om).keyed("omega"), b.quat("\\operatorname{Slerp}", sl).keyed("slerp")],
            )
        }
    }
    let (ai, ai1) = (path.inner()[i], path.inner()[i + 1]);
    let sq = path.at(Method::Squad, t);
    let ends = if path.keys.len() == 2 {
        "With only two keyframes both are ends, so aᵢ = qᵢ and SQUAD equals SLERP."
    } else {
        "At the first and last keyframe there is no neighbour on one side, so a = q there."
    };
    b.step(
        "SQUAD",
        crate::say!("A cubic blend of SLERPs ({0}) whose inner points aᵢ make the curve's tangent continuous at the keyframes (C¹; the slide says C², which SQUAD is not). The slide's formula for aᵢ is garbled; Shoemake's is used. {1}", seg, ends),
        "\\operatorname{Squad} = \\operatorname{slerp}\\!\\big(\\operatorname{slerp}(q_i, q_{i+1}, t), \\operatorname{slerp}(a_i, a_{i+1}, t), 2t(1-t)\\big),\\quad a_i = q_i \\exp\\!\\left(-\\frac{\\log(q_i^{-1}q_{i+1}) + \\log(q_i^{-1}q_{i-1})}{4}\\right)",
        crate::formula!("a_i = #,\\quad a_{i+1} = #,\\quad 2t(1-t) = #,\\quad \\operatorname{Squad} = #", b.quat_vec(ai), b.quat_vec(ai1), b.num(2.0 * local * (1.0 - local)), b.quat_vec(sq)),
        vec![b.quat("a_i", ai).keyed("a_i"), b.quat("a_{i+1}", ai1).keyed("a_i_plus_1"), b.quat("\\operatorname{Squad}", sq).keyed("squad")],
    );
    let mut euler_lines = Vec::new();
    let shown = [("Lerp", lerp_u), ("Slerp", Some(sl)), ("Squad", Some(sq))];
    for (m, q) in shown.iter().filter_map(|&(m, q)| q.map(|q| (m, q))) {
        let ex = seq.from_quat(q);
        euler_lines.push(crate::formula!(
            "#: (#)",
            Node::Ident(m.into(), crate::steps::math::Style::Operator),
            Node::join(
                ex.angles.map(|a| s.typed_angle(s.unit.from_radians(a))),
                ",\\ "
            )
        ));
        let method = m.to_lowercase();
        b.result(
            &format!("q.{method}"),
            b.quat(&format!("q_{{\\text{{{method}}}}}"), q),
        );
        b.result(
            &format!("euler.{method}"),
            b.vector(
                &format!("\\theta_{{\\text{{{method}}}}}"),
                &ex.angles.map(|a| s.unit.from_radians(a)),
            ),
        );
    }
    b.step(
        "Back to Euler angles",
        crate::say!("The lecture's pipeline ends with qr.Quaternion2Euler(): the interpolated rotations in the {0} convention.", seq.name()),
        "\\text{Quaternion2Euler}(q_r)",
        crate::steps::math::Node::lines(euler_lines),
        vec![],
    );
    let mut curves = Vec::new();
    for m in Method::ALL {
        if m == Method::Lerp && opposite.is_some() {
            continue;
        }
        let mut quats = vec![0.0; 4 * samples];
        let mut speed = vec![0.0; samples];
        path.sample_into(m, &mut quats, Some(&mut speed));
        let q0 = path.keys[0];
        let angle = (0..samples)
            .map(|k| angle_between(q0, DQuat::from_slice(&quats[4 * k..4 * k + 4])).to_degrees())
            .collect();
        // Over the path's domain: t from t₀ to tₙ with key times (and speed per unit time).
        let (a, z) = path.domain();
        curves.push(Curve {
            method: m,
            t: (0..samples)
                .map(|k| a + (z - a) * (k as f64 / (samples - 1) as f64))
                .collect(),
            angle,
            speed: speed.iter().map(|v| v.to_degrees()).collect(),
            quats: quats
                .chunks_exact(4)
                .map(|c| [c[0], c[1], c[2], c[3]])
                .collect(),
        });
    }
    Ok(curves)
}

/// "x", "y", "z" for a coordinate axis, else the direction's components as the derivation
/// shows numbers.
fn axis_name(u: glam::DVec3, d: crate::base::format::Display) -> String {
    for (name, a) in [
        ("x", glam::DVec3::X),
        ("y", glam::DVec3::Y),
        ("z", glam::DVec3::Z),
    ] {
        if (u - a).length() < 1e-12 {
            return name.into();
        }
        if (u + a).length() < 1e-12 {
            return format!("−{name}");
        }
    }
    format!("({})", u.to_array().map(|c| d.text(c)).join(", "))
}

fn lerp_refusal(i: usize) -> FieldError {
    FieldError::new(
        &format!("keys.{}", i + 1),
        crate::say!(
            "Keyframes {0} and {1} are opposite quaternions (q₂ = −q₁, the same rotation): LERP's straight line between them passes through the zero quaternion, which is no rotation. Turn the shortest path on, or use SLERP.",
            i + 1,
            i + 2
        ),
    )
}

/// A reusable sample buffer for the batch API: JavaScript reads the results through
/// Float64Array views of wasm memory at [`Samples::quats_ptr`] and [`Samples::speed_ptr`]
/// (create the views after each call: a call may grow memory, which detaches old views).
#[derive(Default)]
pub struct Samples {
    pub quats: Vec<f64>,
    pub speed: Vec<f64>,
}

impl Samples {
    /// Samples the path through `keys` (x, y, z, w per keyframe) n times, with the angular speed
    /// of each sample if `with_speed` (otherwise `speed` is left empty).
    ///
    /// # Errors
    /// A key count that is not a multiple of 4, fewer than two keyframes, bad keyframes, an
    /// unknown method, n = 0 or n > [`MAX_SAMPLES`].
    pub fn sample(
        &mut self,
        keys: &[f64],
        method: &str,
        n: usize,
        shortest_path: bool,
        with_speed: bool,
    ) -> Result<(), FieldError> {
        self.sample_at_times(keys, &[], method, n, shortest_path, with_speed)
    }

    /// As [`Samples::sample`], with keyframe i reached at `times[i]` (increasing; empty: evenly
    /// spaced, as `sample`): the n samples are evenly spaced in time from the first key time to
    /// the last (scipy's `Slerp(times, rotations)` at `linspace(t₀, tₙ, n)`), the speed is per
    /// unit time.
    ///
    /// # Errors
    /// As [`Samples::sample`], and times that are not one per keyframe, finite and increasing.
    pub fn sample_at_times(
        &mut self,
        keys: &[f64],
        times: &[f64],
        method: &str,
        n: usize,
        shortest_path: bool,
        with_speed: bool,
    ) -> Result<(), FieldError> {
        let method = match method {
            "lerp" => Method::Lerp,
            "slerp" => Method::Slerp,
            "squad" => Method::Squad,
            _ => {
                return Err(FieldError::new(
                    "method",
                    "The method must be lerp, slerp or squad",
                ))
            }
        };
        if keys.len() % 4 != 0 {
            return Err(FieldError::new(
                "keys",
                "Keyframes come as x, y, z, w: the array length must be a multiple of 4",
            ));
        }
        if n == 0 || n > MAX_SAMPLES {
            return Err(FieldError::new(
                "n",
                crate::say!(
                    "The number of samples must be between 1 and {0}",
                    MAX_SAMPLES
                ),
            ));
        }
        let qs: Vec<DQuat> = keys.chunks_exact(4).map(DQuat::from_slice).collect();
        let path = Path::new(&qs, shortest_path)?;
        let path = if times.is_empty() {
            path
        } else {
            path.with_times(key_times(times, qs.len())?)
        };
        if method == Method::Lerp {
            if let Some(i) = path.opposite_segment() {
                return Err(lerp_refusal(i));
            }
        }
        self.quats.resize(4 * n, 0.0);
        self.speed.resize(if with_speed { n } else { 0 }, 0.0);
        path.sample_into(
            method,
            &mut self.quats,
            if with_speed {
                Some(&mut self.speed)
            } else {
                None
            },
        );
        Ok(())
    }
}

/// Exercises: 1 SLERP between no turn and a turn about a coordinate axis, at t = 1/3, 1/2, 2/3 or
/// 3/4; 2 the same between quaternion keyframes about a direction of whole length such as
/// (1, 2, 2)/3; 3 the lecture's pipeline, Euler → quaternion → SLERP → Euler, asked for the
/// ZYX angles at t. Between two turns about one axis SLERP turns at constant speed, so q(t) is
/// the turn by t·θ: written from the table.
pub fn practice(
    level: u8,
    dice: &mut crate::practice::Dice,
    unit: crate::base::units::AngleUnit,
) -> crate::practice::Practice {
    use crate::practice::{
        quaternion_exact, tuple, turn, typed_exact, whole_direction, Angle, Practice, State,
    };
    // (θ, t as typed, t·θ): t·θ/2 in the table, θ ≤ 180° (the shortest way is this one).
    let (theta, t_text, turned) = dice.pick(&[
        (120, "0.5", 60),
        (180, "0.5", 90),
        (180, "1/3", 60),
        (180, "2/3", 120),
        (90, "2/3", 60),
        (120, "0.75", 90),
    ]);
    let keys = |a: State, b: State| State::List(vec![a, b]);
    let state = |keys: State| {
        State::editor(vec![
            ("keys", keys),
            ("t", State::text(t_text)),
            ("sequence", State::text("ZYX")),
            ("shortest", State::Bool(true)),
        ])
    };
    match level {
        1 | 2 => {
            let (axis, n) = if level == 1 {
                let a = dice.coordinate_axis(true);
                (a, 1.0)
            } else {
                whole_direction(dice)
            };
            let u = axis.map(|x| x / n);
            let q = turn(u, turned);
            let (st, said) = if level == 1 {
                let key = |deg: i64| {
                    State::Object(vec![
                        ("kind", State::text("axis_angle")),
                        (
                            "values",
                            State::Object(vec![
                                ("axis", State::vec3(axis)),
                                ("angle", State::text(Angle(deg).field(unit))),
                            ]),
                        ),
                    ])
                };
                (
                    state(keys(key(0), key(theta))),
                    crate::say!("Write the SLERP q(t) at t = {0} between the keyframes: no turn, and a turn by {1} about the axis {2} (x, y, z, w).", t_text, Angle(theta).shown(unit), tuple(&axis)),
                )
            } else {
                let q2 = turn(u, theta);
                let key = |q: [f64; 4]| {
                    State::Object(vec![
                        ("kind", State::text("quaternion")),
                        (
                            "values",
                            State::Object(vec![(
                                "q",
                                State::List(
                                    q.iter().map(|&x| State::text(typed_exact(x))).collect(),
                                ),
                            )]),
                        ),
                    ])
                };
                (
                    state(keys(key([0.0, 0.0, 0.0, 1.0]), key(q2))),
                    crate::say!("Write the SLERP q(t) at t = {0} between q₁ = [0, 0, 0, 1] and q₂ = {1} (x, y, z, w).", t_text, quaternion_exact(q2, false)),
                )
            };
            Practice::rows("q.slerp", st, said, vec![q.to_vec()]).labelled("q_{\\text{slerp}}")
        }
        _ => {
            // ZYX: the first angle turns about z, the second about y, the third about x; a turn
            // about y stays below 90° (no gimbal lock).
            let k = if turned == 60 {
                dice.below(3) as usize
            } else {
                dice.pick(&[0usize, 2])
            };
            let mut end = [0i64; 3];
            end[k] = theta;
            let mut mid = [0i64; 3];
            mid[k] = turned;
            let key = |a: [i64; 3]| {
                State::Object(vec![
                    ("kind", State::text("euler")),
                    (
                        "values",
                        State::Object(vec![(
                            "angles",
                            State::List(
                                a.iter()
                                    .map(|&d| State::text(Angle(d).field(unit)))
                                    .collect(),
                            ),
                        )]),
                    ),
                ])
            };
            let shown = |a: [i64; 3]| {
                let parts: Vec<String> = a.iter().map(|&d| Angle(d).shown(unit)).collect();
                format!("({})", parts.join(", "))
            };
            // The angles in the unit, as the panel shows them (whole degrees exactly).
            let answer = mid
                .iter()
                .map(|&d| match unit {
                    crate::base::units::AngleUnit::Deg => vec![d as f64],
                    crate::base::units::AngleUnit::Rad => vec![(d as f64).to_radians()],
                })
                .collect();
            Practice::rows("euler.slerp", state(keys(key([0, 0, 0]), key(end))), crate::say!("The lecture's pipeline: Euler keyframes (ZYX) {0} and {1}, to quaternions, SLERP at t = {2}, back to Euler angles. Write the ZYX angles at t.", shown([0, 0, 0]), shown(end), t_text), answer)
            .labelled("\\theta_{\\text{slerp}}")
        }
    }
}
