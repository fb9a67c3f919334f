//! Conversions between rotation representations: axis–angle, rotation vector, unit quaternion,
//! rotation matrix and Euler angles (every one of the 24 conventions), each with its steps.
//!
//! * Quaternion → matrix in both of the lecture's forms: the general one (diagonal
//!   x² − y² − z² + w², …), which for a non-unit q gives |q|²·R, and the reduced one
//!   (1 − 2y² − 2z², …), which assumes |q| = 1.
//! * Matrix → quaternion by the robust method that starts from the largest of the trace and the
//!   diagonal entries (Shepperd's; scipy's `from_matrix` does the same), so no square root of a
//!   tiny number is ever divided by.
//! * Quaternion → axis–angle by θ = 2·atan2(|v|, w), not the slide's 2·acos(w), which loses half
//!   the digits near θ = 0 and fails when rounding makes |w| > 1.
//! * Quaternion → Euler angles by Bernardes & Viollet (2022), the direct method scipy uses; a
//!   gimbal lock is detected, flagged and explained.

use glam::{DMat3, DMat4, DQuat, DVec3};

use crate::context::Settings;
use crate::rotations::euler::{Extraction, Gimbal, Sequence};
// The general form is the quaternion algebra's (its rotation of v is checked against it).
use crate::base::matrix::{rows3, Rows3};
use crate::messages::errors::FieldError;
use crate::messages::sentence::Sentence;
use crate::rotations::quaternion::{self, canonical, norm};
pub use crate::rotations::quaternion::{quat_to_matrix, quat_to_rows_general};
use crate::steps::math::Node;
use crate::steps::Builder;

/// Entries of RᵀR − I up to this size count as exactly orthogonal.
pub const ORTHOGONAL_TOL: f64 = 1e-12;
/// Up to this size the matrix is taken as a rounded rotation and replaced by the nearest one
/// (with a warning); beyond it, it is refused. 1e-3 admits matrices typed to 4 decimals.
pub const ROUNDED_TOL: f64 = 1e-3;

/// [a·sin(θ/2), cos(θ/2)] for a unit axis a.
pub fn axis_angle_to_quat(axis: DVec3, theta: f64) -> DQuat {
    let (s, c) = (theta / 2.0).sin_cos();
    DQuat::from_xyzw(axis.x * s, axis.y * s, axis.z * s, c)
}

/// (axis, θ) of a unit quaternion with θ = 2·atan2(|v|, w) ∈ [0, 2π]; the axis is None for the
/// identity (θ = 0: every axis will do).
pub fn quat_to_axis_angle(q: DQuat) -> (Option<DVec3>, f64) {
    let v = q.xyz();
    let s = v.length();
    let theta = 2.0 * s.atan2(q.w);
    if s == 0.0 {
        (None, theta)
    } else {
        (Some(v / s), theta)
    }
}

/// The rotation vector θ·a of the canonical quaternion (θ ∈ [0, π]).
pub fn rotation_vector(q: DQuat) -> DVec3 {
    match quat_to_axis_angle(canonical(q)) {
        (Some(a), t) => a * t,
        (None, _) => DVec3::ZERO,
    }
}

/// The lecture's reduced form, which assumes x² + y² + z² + w² = 1.
pub fn quat_to_rows_reduced(q: DQuat) -> Rows3 {
    let (x, y, z, w) = (q.x, q.y, q.z, q.w);
    [
        [
            1.0 - 2.0 * y * y - 2.0 * z * z,
            2.0 * x * y - 2.0 * w * z,
            2.0 * x * z + 2.0 * w * y,
        ],
        [
            2.0 * x * y + 2.0 * w * z,
            1.0 - 2.0 * x * x - 2.0 * z * z,
            2.0 * y * z - 2.0 * w * x,
        ],
        [
            2.0 * x * z - 2.0 * w * y,
            2.0 * y * z + 2.0 * w * x,
            1.0 - 2.0 * x * x - 2.0 * y * y,
        ],
    ]
}

/// Matrix → unit quaternion (Shepperd's method): the component of largest magnitude comes from
/// the largest of the trace and the diagonal, 4·q_i² = 1 + 2·r_ii − tr (or 4w² = 1 + tr), and
/// the other three from off-diagonal sums and differences divided by 4·q_i, which is never
/// small. On exact rotations the result has unit length to rounding and is not normalised
/// again (that would only add rounding); on anything further off it is.
pub fn rows_to_quat(r: &Rows3) -> DQuat {
    let tr = r[0][0] + r[1][1] + r[2][2];
    let decision = [r[0][0], r[1][1], r[2][2], tr];
    let choice = (1..4).fold(0, |c, k| if decision[k] > decision[c] { k } else { c });
    let mut q = [0.0; 4];
    if choice == 3 {
        let w = 0.5 * (1.0 + tr).sqrt();
        let f = 0.25 / w;
        q = [
            (r[2][1] - r[1][2]) * f,
            (r[0][2] - r[2][0]) * f,
            (r[1][0] - r[0][1]) * f,
            w,
        ];
    } else {
        let i = choice;
        let j = (i + 1) % 3;
        let k = (j + 1) % 3;
        let v = 0.5 * (1.0 - tr + 2.0 * r[i][i]).sqrt();
        let f = 0.25 / v;
        q[i] = v;
        q[j] = (r[j][i] + r[i][j]) * f;
        q[k] = (r[k][i] + r[i][k]) * f;
        q[3] = (r[k][j] - r[j][k]) * f;
    }
    let q = DQuat::from_array(q);
    let n = norm(q);
    if (n - 1.0).abs() > 8.0 * f64::EPSILON {
        DQuat::from_vec4(glam::DVec4::from(q) / n)
    } else {
        q
    }
}

fn orthogonality_gap(m: &DMat3) -> f64 {
    let p = m.transpose() * *m;
    let mut worst = 0.0_f64;
    for (j, col) in [p.x_axis, p.y_axis, p.z_axis].iter().enumerate() {
        for (i, e) in col.to_array().iter().enumerate() {
            worst = worst.max((e - if i == j { 1.0 } else { 0.0 }).abs());
        }
    }
    worst
}

fn frobenius(m: &DMat3) -> f64 {
    m.to_cols_array().iter().map(|e| e * e).sum::<f64>().sqrt()
}

/// The rotation nearest to `m` in the Frobenius norm (the orthogonal polar factor), for
/// det m > 0; None when the iteration does not reach a rotation (never offered then).
///
/// Newton's iteration X ← (γX + (γX)⁻ᵀ)/2 with Higham's scaling γ = √(‖X⁻¹‖/‖X‖), which
/// converges in a few steps even for badly conditioned m (diag(1, 1, 1e-20) takes 8; without γ
/// it crawls by halving and stopped at its cap with a diagonal of 86.74). m is first divided by
/// its largest entry, which does not change the polar factor and keeps X⁻¹ in range.
pub fn nearest_rotation(m: &DMat3) -> Option<DMat3> {
    let big = m
        .to_cols_array()
        .iter()
        .fold(0.0_f64, |w, e| w.max(e.abs()));
    if big == 0.0 || !big.is_finite() {
        return None;
    }
    let mut x = *m * (1.0 / big);
    let mut scaling = true;
    for _ in 0..100 {
        let inv_t = x.inverse().transpose();
        if !inv_t.is_finite() {
            return None;
        }
        let g = if scaling {
            (frobenius(&inv_t) / frobenius(&x)).sqrt()
        } else {
            1.0
        };
        let next = (x * g + inv_t * (1.0 / g)) * 0.5;
        let change = (next - x)
            .to_cols_array()
            .iter()
            .fold(0.0_f64, |w, e| w.max(e.abs()));
        x = next;
        // Near the answer γ ≈ 1 only adds rounding: plain Newton finishes quadratically.
        if change < 1e-2 {
            scaling = false;
        }
        if change <= 4.0 * f64::EPSILON {
            break;
        }
    }
    (orthogonality_gap(&x) <= ORTHOGONAL_TOL && x.determinant() > 0.0).then_some(x)
}

/// How a pasted matrix was accepted as a rotation.
pub enum Accepted {
    Exact,
    Rounded { gap: f64 },
}

/// Checks that `m` is a rotation, returning the rotation to use.
///
/// # Errors
/// A matrix that flattens space (det 0), mirrors it (det < 0), scales it uniformly (c·R with
/// c ≠ 1, whatever the size of c: 1e200·I is judged without overflowing), or is further from
/// orthogonal than [`ROUNDED_TOL`] (the nearest rotation is offered when one was found).
pub fn check_rotation(
    m: &DMat3,
    field: &str,
    d: crate::base::format::Display,
) -> Result<(DMat3, Accepted), FieldError> {
    let big = m
        .to_cols_array()
        .iter()
        .fold(0.0_f64, |w, e| w.max(e.abs()));
    if !big.is_finite() {
        return Err(FieldError::new(field, "An entry is not a finite number"));
    }
    // Judged on m/big: its determinant cannot overflow, and only its sign matters here.
    let unit = if big > 0.0 { *m * (1.0 / big) } else { *m };
    let det = unit.determinant();
    // Flat or not is judged against the scale of each row (matrix::is_singular): diag(1, 1,
    // −1e-20) flattens space, whatever the sign of its tiny determinant.
    let flat = crate::base::matrix::is_singular(&glam::DMat4::from_mat3(unit));
    if flat || det <= 0.0 {
        let what = Sentence::from(if flat {
            "flattens space"
        } else {
            "mirrors space (a reflection)"
        });
        let shown = m.determinant();
        let shown = if shown.is_finite() && (shown != 0.0 || flat) {
            format!("det R = {}", d.text_nonzero(shown))
        } else if flat {
            "det R ≈ 0".to_string()
        } else {
            "det R < 0".to_string()
        };
        return Err(FieldError::new(
            field,
            crate::say!(
                "{0} but a rotation has det = +1: this matrix {1}, so it is no rotation",
                shown,
                what
            ),
        ));
    }
    // A uniform scale c·R: c = big·∛det(m/big), found without forming det m.
    let c = big * det.cbrt();
    if (c - 1.0).abs() > ROUNDED_TOL && orthogonality_gap(&(*m * (1.0 / c))) <= ROUNDED_TOL {
        return Err(FieldError::new(
            field,
            crate::say!(
                "This matrix is {0} times a rotation: it scales space by that factor as well as turning it, so it is no rotation. Divide it by {0} to get the rotation.",
                d.text_nonzero(c)
            ),
        ));
    }
    let gap = orthogonality_gap(m);
    if gap <= ORTHOGONAL_TOL {
        return Ok((*m, Accepted::Exact));
    }
    let nearest = nearest_rotation(m);
    if gap <= ROUNDED_TOL {
        if let Some(r) = nearest {
            return Ok((r, Accepted::Rounded { gap }));
        }
    }
    let offer = match nearest {
        Some(n) => {
            let r = rows3(&DMat4::from_mat3(n));
            let shown: Vec<String> = r
                .iter()
                .map(|row| {
                    row.iter()
                        .map(|e| d.text(*e))
                        .collect::<Vec<_>>()
                        .join(", ")
                })
                .collect();
            crate::say!("The nearest rotation is [{0}]", shown.join("; "))
        }
        None => Sentence::none(),
    };
    let message = if gap.is_finite() {
        crate::say!(
            "This matrix is not orthogonal (RᵀR differs from I by up to {0}, more than {1}), so it is no rotation.",
            crate::base::format::number_nonzero(gap, 2),
            crate::base::format::number_nonzero(ROUNDED_TOL, 2)
        )
    } else {
        Sentence::from("This matrix is not orthogonal, so it is no rotation.")
    };
    Err(FieldError::new(field, message.and(offer)))
}

/// Where the rotation comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum From {
    Quaternion,
    AxisAngle,
    RotationVector,
    Matrix,
    Euler,
    /// The shortest rotation that takes the direction of `u` onto that of `v` (three.js
    /// `Quaternion.setFromUnitVectors`, scipy `align_vectors` with one pair).
    Vectors,
    /// A rotation uniform over all rotations, from a seed (SplitMix64, then Shoemake's method).
    Random,
}

crate::json_names!(From {
    "quaternion" => From::Quaternion,
    "axis_angle" => From::AxisAngle,
    "rotation_vector" => From::RotationVector,
    "matrix" => From::Matrix,
    "euler" => From::Euler,
    "vectors" => From::Vectors,
    "random" => From::Random,
});

#[derive(Clone, Debug)]
pub struct ConvertRequest {
    pub from: From,
    pub q: Option<[String; 4]>,
    /// A pasted quaternion (four numbers in the conventions bar's order, any format); replaces `q` when present.
    pub q_paste: Option<String>,
    pub axis: Option<[String; 3]>,
    pub angle: Option<String>,
    /// θ·a, its length in the request's angle unit.
    pub rotvec: Option<[String; 3]>,
    /// A 3×3 rotation matrix, row by row.
    pub rows: Option<[[String; 3]; 3]>,
    /// A pasted rotation matrix (any format of [`crate::text::paste`]); replaces `rows` when present.
    pub paste: Option<String>,
    pub sequence: Option<String>,
    pub angles: Option<[String; 3]>,
    /// The Euler convention to convert to (default: the input's, else the lecture's ZYX).
    pub to_sequence: Option<String>,
    /// The vector to turn, and the one whose direction it is turned onto (`from: vectors`).
    pub u: Option<[String; 3]>,
    pub v: Option<[String; 3]>,
    /// The seed of a random rotation (`from: random`): a whole number from 0 to 2⁵³.
    pub seed: Option<String>,
}

/// A quaternion typed not normalised, used as if it were.
impl crate::context::AnswerMistakes for ConvertRequest {
    fn mistakes(
        &self,
        answer: &crate::steps::Value,
        unit: crate::base::units::AngleUnit,
    ) -> Vec<(Sentence, Vec<f64>)> {
        let (From::Quaternion, Some(typed)) = (self.from, &self.q) else {
            return Vec::new();
        };
        let Ok(raw) = quaternion::read("q", "q", typed, unit.into()) else {
            return Vec::new();
        };
        match answer {
            crate::steps::Value::Matrix { rows, .. } if rows.len() == 3 && rows.iter().all(|r| r.len() == 3) => vec![(
                "The quaternion was not normalised before the reduced matrix form (which assumes |q| = 1)".into(),
                quat_to_rows_reduced(raw).iter().flatten().copied().collect(),
            )],
            crate::steps::Value::Quaternion { order, .. } => vec![(
                "The quaternion was not normalised: a rotation needs |q| = 1".into(),
                crate::steps::in_order(raw, order == "wxyz").to_vec(),
            )],
            _ => Vec::new(),
        }
    }
}

impl crate::base::json::FromJson for ConvertRequest {
    fn from_json(v: &crate::base::json::Json) -> Result<Self, String> {
        let o = v.object()?;
        Ok(ConvertRequest {
            from: o.get("from")?,
            q: o.opt("q")?,
            q_paste: o.opt("q_paste")?,
            axis: o.opt("axis")?,
            angle: o.opt("angle")?,
            rotvec: o.opt("rotvec")?,
            rows: o.opt("rows")?,
            paste: o.opt("paste")?,
            sequence: o.opt("sequence")?,
            angles: o.opt("angles")?,
            to_sequence: o.opt("to_sequence")?,
            u: o.opt("u")?,
            v: o.opt("v")?,
            seed: o.opt("seed")?,
        })
    }
}

/// Below this |û × v̂| the two directions are taken as parallel or opposite (the axis u × v is then
/// rounding noise): the rotation is the identity, or a half turn about an axis perpendicular to
/// u. Turning û onto v̂ is then off by at most this much.
const PARALLEL_TOL: f64 = 1e-12;

/// An axis perpendicular to the unit vector `u` (three.js's choice in setFromUnitVectors: from
/// the two components that are not the smallest).
fn perpendicular(u: DVec3) -> DVec3 {
    let p = if u.x.abs() > u.z.abs() {
        DVec3::new(-u.y, u.x, 0.0)
    } else {
        DVec3::new(0.0, -u.z, u.y)
    };
    p.normalize()
}

/// The shortest rotation taking the direction of `u` onto that of `v` (both unit): the axis
/// u × v, the angle atan2(|u × v|, u·v); for opposite directions a half turn about an axis
/// perpendicular to u. Returned with the axis and the angle used.
pub fn vector_onto_vector(u: DVec3, v: DVec3) -> (DQuat, DVec3, f64) {
    let w = u.cross(v);
    let c = u.dot(v);
    let s = w.length();
    if s <= PARALLEL_TOL {
        if c > 0.0 {
            return (DQuat::IDENTITY, DVec3::Z, 0.0);
        }
        let a = perpendicular(u);
        return (
            axis_angle_to_quat(a, std::f64::consts::PI),
            a,
            std::f64::consts::PI,
        );
    }
    let theta = s.atan2(c);
    // u × v is off by rounding in every direction, also along u; for nearly opposite vectors
    // (|u × v| small) that tilt of the axis out of u's perpendicular plane would move R·u off v
    // by ε/|u × v|. Removed, R·u = v to a few ε for every pair (tests/onto.rs).
    let a = w / s;
    let a = (a - a.dot(u) * u).normalize();
    (axis_angle_to_quat(a, theta), a, theta)
}

fn need<'a, T>(v: &'a Option<T>, field: &str, what: &'static str) -> Result<&'a T, FieldError> {
    v.as_ref().ok_or_else(|| {
        FieldError::new(
            field,
            crate::say!("Type {0} to convert from", Sentence::from(what)),
        )
    })
}

/// A pasted quaternion: four numbers in any format of [`crate::text::paste`], in the order of the
/// conventions bar (x, y, z, w, or w, x, y, z when `wxyz`: scipy's `scalar_first=True`).
fn pasted_quaternion(
    text: &str,
    unit: crate::base::units::AngleUnit,
    wxyz: bool,
) -> Result<DQuat, FieldError> {
    let p =
        crate::text::paste::parse(text, unit).map_err(|e| FieldError::new("q_paste", e.message))?;
    let f = p.flat();
    if f.len() != 4 {
        return Err(FieldError::new(
            "q_paste",
            if wxyz {
                crate::say!(
                    "A quaternion has four numbers (w, x, y, z); the paste has {0}",
                    f.len()
                )
            } else {
                crate::say!(
                    "A quaternion has four numbers (x, y, z, w); the paste has {0}",
                    f.len()
                )
            },
        ));
    }
    let q = crate::steps::from_order([f[0], f[1], f[2], f[3]], wxyz);
    if norm(q) == 0.0 || !norm(q).is_finite() {
        return Err(FieldError::new(
            "q_paste",
            "The pasted quaternion is zero or too large, so it is no rotation",
        ));
    }
    Ok(q)
}

/// The unit quaternion of the input, with the steps that get there.
fn input_quaternion(
    req: &ConvertRequest,
    s: &Settings,
    b: &mut Builder,
) -> Result<DQuat, FieldError> {
    match req.from {
        From::Quaternion => {
            let q = match req.q_paste.as_deref().map(str::trim) {
                Some(t) if !t.is_empty() => pasted_quaternion(t, s.unit, b.wxyz())?,
                _ => quaternion::read_nonzero(
                    "q",
                    "q",
                    need(&req.q, "q.x", "a quaternion")?,
                    "which is no rotation (every rotation has |q| = 1)",
                    s.reader(),
                )?,
            };
            let u = quaternion::normalise_step(b, "q", q);
            let n = norm(q);
            if (n - 1.0).abs() > 4.0 * f64::EPSILON {
                let general = quat_to_rows_general(q);
                let reduced = quat_to_rows_reduced(q);
                let finite = |r: &Rows3| r.iter().flatten().all(|v| v.is_finite());
                if !(finite(&general) && finite(&reduced)) {
                    // |q|² is beyond f64 (|q| ≳ 1.3e154): say what the forms would give instead
                    // of showing ∞ and NaN.
                    b.step(
                        "What the two matrix forms do with a non-unit q",
                        crate::say!("|q| = {0} is so large that |q|² is beyond the range of 64-bit numbers: the general form would give |q|² times the rotation, and the reduced form (which assumed |q| = 1) entries of the same size, so neither can be written down. Both are right once q is normalised, as above.", b.display().text(n)),
                        "R_{\\text{general}}(q) = |q|^2 R(\\hat q),\\quad R_{\\text{reduced}}(q)^T R_{\\text{reduced}}(q) \\ne I",
                        crate::formula!("|q| = #", b.num(n)),
                        vec![b.scalar("|q|", n).keyed("norm_q")],
                    );
                    return Ok(u);
                }
                b.step(
                    "What the two matrix forms do with a non-unit q",
                    "The general form gives |q|² times the rotation (a rotation and a uniform scale); the reduced form assumed |q| = 1 and gives a matrix that is no rotation at all. Both are right again once q is normalised.",
                    "R_{\\text{general}}(q) = |q|^2 R(\\hat q),\\quad R_{\\text{reduced}}(q)^T R_{\\text{reduced}}(q) \\ne I",
                    crate::formula!("R_{\\text{general}}(q) = #,\\quad R_{\\text{reduced}}(q) = #", b.mat3(&general), b.mat3(&reduced)),
                    vec![b.matrix3("R_{\\text{general}}(q)", &general).keyed("r_general_q"), b.matrix3("R_{\\text{reduced}}(q)", &reduced).keyed("r_reduced_q")],
                );
            }
            Ok(u)
        }
        #[cfg(feature = "convert-inputs")]
        From::AxisAngle => {
            let axis = crate::text::input::direction(
                "axis",
                "The axis a",
                need(&req.axis, "axis.x", "an axis")?,
                s.reader(),
            )?;
            let (theta, typed) = s.angle(
                "angle",
                "The angle θ",
                need(&req.angle, "angle", "an angle")?,
            )?;
            crate::rotations::rodrigues::normalise_step(b, "a", &axis);
            let q = axis_angle_to_quat(axis.unit, theta);
            b.step(
                "Axis–angle → quaternion",
                "A rotation by θ about the unit axis a is the quaternion with vector part a·sin(θ/2) and scalar part cos(θ/2); it has unit length because a does.",
                "q = \\left[a_x\\sin\\tfrac{\\theta}{2},\\ a_y\\sin\\tfrac{\\theta}{2},\\ a_z\\sin\\tfrac{\\theta}{2},\\ \\cos\\tfrac{\\theta}{2}\\right]",
                crate::formula!("\\theta = #,\\quad \\sin\\tfrac{\\theta}{2} = #,\\ \\cos\\tfrac{\\theta}{2} = #,\\quad q = #", s.typed_angle(typed), b.num((theta / 2.0).sin()), b.num((theta / 2.0).cos()), b.quat_vec(q)),
                vec![b.quat("q", q).keyed("q")],
            );
            Ok(q)
        }
        #[cfg(feature = "convert-inputs")]
        From::RotationVector => {
            let r = crate::text::input::vec3(
                "rotvec",
                crate::text::input::symbols(["r x", "r y", "r z"]),
                need(&req.rotvec, "rotvec.x", "a rotation vector")?,
                s.reader(),
            )?;
            let len = r.length();
            let theta = s.unit.to_radians(len);
            let axis = if len > 0.0 { r / len } else { DVec3::X };
            let q = axis_angle_to_quat(axis, theta);
            b.step(
                "Rotation vector → quaternion",
                if len > 0.0 {
                    "A rotation vector r = θ·a packs the axis (its direction) and the angle (its length) into three numbers."
                } else {
                    "The zero rotation vector is the identity: no turn, about any axis."
                },
                "\\theta = |\\mathbf{r}|,\\quad a = \\frac{\\mathbf{r}}{|\\mathbf{r}|},\\quad q = \\left[a\\sin\\tfrac{\\theta}{2},\\ \\cos\\tfrac{\\theta}{2}\\right]",
                crate::formula!("\\theta = #,\\quad q = #", s.typed_angle(len), b.quat_vec(q)),
                vec![b.quat("q", q).keyed("q")],
            );
            Ok(q)
        }
        #[cfg(feature = "convert-inputs")]
        From::Matrix => {
            let r = match req.paste.as_deref().map(str::trim) {
                Some(t) if !t.is_empty() => {
                    let r4 = crate::text::paste::matrix4(t, s.unit)?;
                    [
                        [r4[0][0], r4[0][1], r4[0][2]],
                        [r4[1][0], r4[1][1], r4[1][2]],
                        [r4[2][0], r4[2][1], r4[2][2]],
                    ]
                }
                _ => crate::text::input::grid(
                    "rows",
                    need(&req.rows, "rows.0.0", "a 3×3 matrix")?,
                    s.reader(),
                )?,
            };
            let m = DMat4::from_mat3(DMat3::from_cols_array_2d(&r).transpose());
            let m3 = DMat3::from_mat4(m);
            let (rot, accepted) = check_rotation(&m3, "rows", b.display())?;
            let used = rows3(&DMat4::from_mat3(rot));
            match accepted {
                Accepted::Exact => b.step(
                    "Check: a rotation matrix",
                    "A rotation matrix is orthogonal (RᵀR = I) with det R = +1; this one is, to rounding.",
                    "R^T R = I,\\quad \\det R = 1",
                    crate::formula!("\\det R = #", b.num(m3.determinant())),
                    vec![b.scalar("\\det R", m3.determinant()).keyed("det_r")],
                ),
                Accepted::Rounded { gap } => {
                    let text = crate::say!(
                        "The matrix is orthogonal only to {0} (its entries look rounded), so the nearest rotation was used instead.",
                        crate::base::format::number_nonzero(gap, 1)
                    );
                    b.warning(text.clone());
                    b.step(
                        "The nearest rotation",
                        text,
                        "R = \\operatorname{polar}(M) = \\lim X_k,\\quad X_{k+1} = \\tfrac12\\left(X_k + X_k^{-T}\\right)",
                        crate::formula!("\\max|M^TM - I| = #,\\quad R = #", b.num(gap), b.mat3(&used)),
                        vec![b.scalar("\\max|M^TM - I|", gap).keyed("max_norm_m_t_m_minus_i"), b.matrix3("R", &used).keyed("r")],
                    )
                }
            }
            let q = rows_to_quat(&used);
            let tr = used[0][0] + used[1][1] + used[2][2];
            let largest = ["r_{11}", "r_{22}", "r_{33}", "\\operatorname{tr} R"][{
                let d = [used[0][0], used[1][1], used[2][2], tr];
                (1..4).fold(0, |c, k| if d[k] > d[c] { k } else { c })
            }];
            b.step(
                "Matrix → quaternion",
                "Start from the largest of the trace and the three diagonal entries (here the one named below): it gives the component that is furthest from zero, and the other three follow from sums and differences of off-diagonal entries without dividing by anything small. Then normalise.",
                "4w^2 = 1 + \\operatorname{tr} R,\\quad 4x^2 = 1 + r_{11} - r_{22} - r_{33},\\ \\ldots,\\quad 4wx = r_{32} - r_{23},\\ 4xy = r_{12} + r_{21},\\ \\ldots",
                crate::formula!("\\text{largest: } #,\\quad q = #", largest, b.quat_vec(q)),
                vec![b.quat("q", q).keyed("q")],
            );
            Ok(q)
        }
        #[cfg(feature = "convert-inputs")]
        From::Vectors => {
            let u = crate::text::input::direction(
                "u",
                "The vector u",
                need(&req.u, "u.x", "a vector u")?,
                s.reader(),
            )?;
            let v = crate::text::input::direction(
                "v",
                "The vector v",
                need(&req.v, "v.x", "a vector v")?,
                s.reader(),
            )?;
            b.step(
                "Normalise u and v",
                "Only the directions matter: each vector is divided by its length.",
                "\\hat u = \\frac{\\mathbf{u}}{|\\mathbf{u}|},\\quad \\hat v = \\frac{\\mathbf{v}}{|\\mathbf{v}|}",
                crate::formula!(
                    "|\\mathbf{u}| = #,\\ \\hat u = #,\\quad |\\mathbf{v}| = #,\\ \\hat v = #",
                    b.num(u.length),
                    b.column(&u.unit.to_array()),
                    b.num(v.length),
                    b.column(&v.unit.to_array())
                ),
                vec![b.vector("\\hat u", &u.unit.to_array()).keyed("hat_u"), b.vector("\\hat v", &v.unit.to_array()).keyed("hat_v")],
            );
            let (u, v) = (u.unit, v.unit);
            let (q, axis, theta) = vector_onto_vector(u, v);
            let w = u.cross(v);
            let c = u.dot(v);
            let explanation = if w.length() > PARALLEL_TOL {
                crate::messages::sentence::Sentence::from("The axis is perpendicular to both vectors, û × v̂ normalised (with its rounding along û removed, so that û turns exactly in the plane of û and v̂); the angle is atan2(|û × v̂|, û·v̂), which stays accurate when the vectors are nearly parallel or nearly opposite (where acos(û·v̂) loses half the digits).")
            } else if c > 0.0 {
                "û and v̂ point the same way: no turn is needed, and the rotation is the identity (about any axis).".into()
            } else {
                "û and v̂ point in opposite directions, so û × v̂ = 0 gives no axis: every axis perpendicular to û turns it onto v̂ by 180°. This one is taken (as three.js does: from the two larger components of û); any other perpendicular axis is just as right.".into()
            };
            b.step(
                "The axis and the angle between u and v",
                explanation,
                "\\mathbf{a} = \\frac{\\hat u \\times \\hat v}{|\\hat u \\times \\hat v|},\\quad \\theta = \\operatorname{atan2}(|\\hat u \\times \\hat v|,\\ \\hat u \\cdot \\hat v)",
                crate::formula!(
                    "\\hat u \\times \\hat v = #,\\quad \\hat u \\cdot \\hat v = #,\\quad \\mathbf{a} = #,\\quad \\theta = #",
                    b.column(&w.to_array()),
                    b.num(c),
                    b.column(&axis.to_array()),
                    s.typed_angle(s.unit.from_radians(theta))
                ),
                vec![b.vector("\\mathbf{a}", &axis.to_array()).keyed("a"), b.scalar("\\theta", theta).keyed("theta")],
            );
            b.step(
                "Axis–angle → quaternion",
                "As for any axis and angle: vector part a·sin(θ/2), scalar part cos(θ/2). Away from opposite vectors it is also [û × v̂, 1 + û·v̂] normalised (three.js's setFromUnitVectors), which needs no sine or cosine.",
                "q = \\left[\\mathbf{a}\\sin\\tfrac{\\theta}{2},\\ \\cos\\tfrac{\\theta}{2}\\right] = \\frac{[\\hat u \\times \\hat v,\\ 1 + \\hat u \\cdot \\hat v]}{|[\\hat u \\times \\hat v,\\ 1 + \\hat u \\cdot \\hat v]|}",
                crate::formula!("q = #", b.quat_vec(q)),
                vec![b.quat("q", q).keyed("q")],
            );
            let turned = quat_to_matrix(q).transform_vector3(u);
            b.step(
                "Check: R·û = v̂",
                "The rotation turns û onto v̂, up to rounding.",
                "R(q)\\,\\hat u = \\hat v",
                crate::formula!(
                    "R(q)\\,\\hat u = #,\\quad \\max|R(q)\\,\\hat u - \\hat v| = #",
                    b.column(&turned.to_array()),
                    b.num((turned - v).abs().max_element())
                ),
                vec![b
                    .vector("R(q)\\hat u", &turned.to_array())
                    .keyed("r_q_hat_u")],
            );
            Ok(q)
        }
        #[cfg(feature = "convert-inputs")]
        From::Random => {
            let text = need(&req.seed, "seed", "a seed")?;
            let x = crate::text::input::number("seed", "The seed", text, s.reader())?;
            if !((0.0..=9_007_199_254_740_992.0).contains(&x) && x.fract() == 0.0) {
                return Err(FieldError::new(
                    "seed",
                    "The seed must be a whole number from 0 to 2⁵³ = 9007199254740992",
                ));
            }
            let (u, q) = crate::base::random::random_rotation(x as u64);
            b.step(
                "Three uniform numbers from the seed",
                "SplitMix64, started at the seed, gives u₁, u₂, u₃, each uniform in [0, 1) (its top 53 bits). It is integer arithmetic only, so the same seed gives the same rotation on every machine: a teacher can hand out a seed instead of a rotation.",
                "u_1, u_2, u_3 \\in [0, 1)",
                crate::formula!("u = (#)", b.list_sep(&u, ",\\ ")),
                vec![b.vector("u", &u).keyed("u")],
            );
            b.step(
                "Shoemake's uniform quaternion",
                "A unit quaternion uniform on the 4D sphere is a rotation uniform over all rotations. Shoemake's method draws one from two circles: (x, y) with radius √(1 − u₁) and (z, w) with radius √u₁, each at a uniform angle. Drawing three Euler angles uniformly instead would crowd the rotations near gimbal lock.",
                "q = \\left(\\sqrt{1 - u_1} \\sin 2\\pi u_2,\\ \\sqrt{1 - u_1} \\cos 2\\pi u_2,\\ \\sqrt{u_1} \\sin 2\\pi u_3,\\ \\sqrt{u_1} \\cos 2\\pi u_3\\right)",
                crate::formula!("q = #", b.quat_vec(q)),
                vec![b.quat("q", q).keyed("q")],
            );
            Ok(q)
        }
        #[cfg(feature = "convert-inputs")]
        From::Euler => {
            let seq = Sequence::parse_noted(
                "sequence",
                need(&req.sequence, "sequence", "an Euler sequence")?,
                s.reader(),
            )?;
            let texts = need(&req.angles, "angles.0", "three Euler angles")?;
            let mut rad = [0.0; 3];
            let mut typed = [0.0; 3];
            for i in 0..3 {
                (rad[i], typed[i]) = s.angle(
                    &format!("angles.{}", i),
                    crate::say!("The angle θ{0}", ["₁", "₂", "₃"][i]),
                    &texts[i],
                )?;
            }
            let q = seq.to_quat(rad);
            b.step(
                "Euler angles → quaternion",
                crate::say!("Each turn is the quaternion [e·sin(θ/2), cos(θ/2)] about its axis e; multiplied in the same order as the matrices ({0}, {1}).", seq.name(), crate::messages::sentence::Sentence::from(if seq.intrinsic { "intrinsic: q = q₁·q₂·q₃" } else { "extrinsic: q = q₃·q₂·q₁" })),
                crate::formula!("q = #", seq.quat_product()),
                crate::formula!("\\theta = (#),\\quad q = #", Node::join(typed.iter().map(|&t| s.typed_angle(t)), ",\\ "), b.quat_vec(q)),
                vec![b.quat("q", q).keyed("q")],
            );
            Ok(q)
        }
        // The convert panel opens on a quaternion; its first load reads nothing else
        // (Cargo.toml, feature convert-inputs).
        #[cfg(not(feature = "convert-inputs"))]
        _ => Err(FieldError::not_here("from")),
    }
}

pub fn derive(req: &ConvertRequest, s: &Settings, b: &mut Builder) -> Result<(), FieldError> {
    let q = input_quaternion(req, s, b)?;
    let c = canonical(q);
    b.step(
        "q and −q are the same rotation",
        "Negating all four components flips the axis and turns the angle into 360° − θ: the same rotation. The canonical form has w ≥ 0 (angle at most 180°).",
        "q \\equiv -q,\\quad q_{\\text{canonical}}: w \\ge 0",
        crate::formula!("q = #,\\quad -q = #", b.quat_vec(q), b.quat_vec(-q)),
        vec![b.quat("q", q).keyed("q"), b.quat("-q", -q).keyed("minus_q")],
    );
    let general = quat_to_rows_general(q);
    let reduced = quat_to_rows_reduced(q);
    let gap = (0..9).fold(0.0_f64, |w, k| {
        w.max((general[k / 3][k % 3] - reduced[k / 3][k % 3]).abs())
    });
    b.step(
        "Quaternion → rotation matrix",
        "The lecture gives the matrix twice: the general form, and the reduced form that uses x² + y² + z² + w² = 1 on the diagonal. For a unit quaternion they agree; the general form is the one kept, as it rounds less.",
        "R = \\begin{bmatrix} x^2-y^2-z^2+w^2 & 2xy-2wz & 2xz+2wy \\\\ 2xy+2wz & -x^2+y^2-z^2+w^2 & 2yz-2wx \\\\ 2xz-2wy & 2yz+2wx & -x^2-y^2+z^2+w^2 \\end{bmatrix} = \\begin{bmatrix} 1-2y^2-2z^2 & 2xy-2wz & 2xz+2wy \\\\ 2xy+2wz & 1-2x^2-2z^2 & 2yz-2wx \\\\ 2xz-2wy & 2yz+2wx & 1-2x^2-2y^2 \\end{bmatrix}",
        crate::formula!("R = #,\\quad \\max|R_{\\text{general}} - R_{\\text{reduced}}| = #", b.mat3(&general), b.num(gap)),
        vec![b.matrix3("R", &general).keyed("r"), b.scalar("\\max|R_{\\text{general}} - R_{\\text{reduced}}|", gap).keyed("max_norm_r_general_minus_r_reduced")],
    );
    let (axis, theta) = quat_to_axis_angle(q);
    let vlen = q.xyz().length();
    match axis {
        Some(a) => b.step(
            "Quaternion → axis and angle",
            "The slide's scale = √(x² + y² + z²) and θ = 2·acos(w) are right but lose accuracy near θ = 0 (acos is flat there) and fail if rounding makes |w| > 1; θ = 2·atan2(scale, w) gives the same angle stably.",
            "\\text{scale} = \\sqrt{x^2+y^2+z^2},\\quad a = \\frac{(x, y, z)}{\\text{scale}},\\quad \\theta = 2\\operatorname{acos}(w) = 2\\operatorname{atan2}(\\text{scale}, w)",
            crate::formula!("\\text{scale} = #,\\quad a = #,\\quad \\theta = #^\\circ", b.num(vlen), b.column(&a.to_array()), b.num(theta.to_degrees())),
            vec![b.scalar("\\text{scale}", vlen).keyed("scale"), b.vector("a", &a.to_array()).keyed("a"), b.scalar("\\theta", theta).keyed("theta")],
        ),
        None => b.step(
            "Quaternion → axis and angle: the identity",
            "The vector part is zero, so scale = 0 and x/scale is 0/0: this is the identity rotation (θ = 0°, or 360° for −1), and every axis describes it.",
            "\\text{scale} = 0 \\;\\Rightarrow\\; \\theta = 2\\operatorname{atan2}(0, w),\\ a \\text{ arbitrary}",
            crate::formula!("\\theta = #^\\circ", b.num(theta.to_degrees())),
            vec![b.scalar("\\theta", theta).keyed("theta")],
        ),
    }
    let rv = rotation_vector(q);
    b.step(
        "Rotation vector",
        "The axis scaled by the angle, taken from the canonical quaternion so that the angle is at most 180°.",
        "\\mathbf{r} = \\theta\\,a",
        crate::formula!("\\mathbf{r} = #\\ \\text{rad} = #^\\circ", b.column(&rv.to_array()), b.column(&(rv * 180.0 / std::f64::consts::PI).to_array())),
        vec![b.vector("\\mathbf{r}\\ (\\text{rad})", &rv.to_array()).keyed("r_rad")],
    );
    let to = match (&req.to_sequence, &req.sequence) {
        (Some(t), _) if !t.trim().is_empty() => {
            Sequence::parse_noted("to_sequence", t, s.reader())?
        }
        (_, Some(t)) if req.from == From::Euler => {
            Sequence::parse_noted("sequence", t, s.reader())?
        }
        _ => Sequence::LECTURE,
    };
    let ex = to.from_quat(q);
    euler_step(b, s, to, &ex, q, &general);

    b.result("quaternion", b.quat("q", c));
    b.result("rotation", b.matrix3("R", &general));
    if let Some(a) = axis {
        b.result("axis", b.vector("a", &a.to_array()));
    }
    b.result("angle", b.scalar("\\theta", s.unit.from_radians(theta)));
    b.result(
        "rotation_vector",
        b.vector(
            "\\mathbf{r}",
            &rv.to_array().map(|c| s.unit.from_radians(c)),
        ),
    );
    b.result(
        "euler",
        b.vector(
            &to.angles_label(),
            &ex.angles.map(|a| s.unit.from_radians(a)),
        ),
    );
    Ok(())
}

/// The lecture's route from R to Euler angles for a Tait–Bryan sequence (three different axes):
/// written out, R = R_i(θ₁)·R_j(θ₂)·R_k(θ₃) (intrinsic ijk) has r_ik = s·sin θ₂, and θ₁, θ₃ in
/// the ratios of the entries of row j, column k and of row i, where s = +1 for a cyclic order
/// (xyz, yzx, zxy) and −1 otherwise:
/// θ₂ = atan2(s·r_ik, √(r_ii² + r_ij²)), θ₁ = atan2(−s·r_jk, r_kk), θ₃ = atan2(−s·r_ij, r_ii).
/// An extrinsic sequence abc is the intrinsic cba with its angles in reverse order. Returns the
/// angles (radians, in the order of the letters), or None for a proper Euler sequence.
fn lecture_route(b: &mut Builder, s: &Settings, seq: Sequence, r: &Rows3) -> Option<[f64; 3]> {
    let intr = if seq.intrinsic { seq } else { seq.equivalent() };
    let [i, j, k] = intr.axes.map(|a| a.index());
    if i == k {
        return None;
    }
    let sign = if (j + 3 - i) % 3 == 1 { 1.0 } else { -1.0 };
    let e = |a: usize, c: usize| r[a][c];
    let t2 = (sign * e(i, k)).atan2((e(i, i) * e(i, i) + e(i, j) * e(i, j)).sqrt());
    let t1 = (-sign * e(j, k)).atan2(e(k, k));
    let t3 = (-sign * e(i, j)).atan2(e(i, i));
    let name = |a: usize, c: usize| crate::formula!("r_{##}", a + 1, c + 1);
    let (neg, pos) = if sign > 0.0 { ("-", "") } else { ("", "-") };
    let name_texts = intr.angle_names();
    let names = name_texts.clone().map(|n| Node::label(&n));
    let symbolic = crate::formula!("# = \\operatorname{atan2}\\!\\left(##,\\ \\sqrt{#^2 + #^2}\\right),\\quad # = \\operatorname{atan2}(##, #),\\quad # = \\operatorname{atan2}(##, #)", &names[1], pos, name(i, k), name(i, i), name(i, j), &names[0], neg, name(j, k), name(k, k), &names[2], neg, name(i, j), name(i, i));
    let v = |x: f64| b.num(x);
    let numeric = crate::formula!("# = \\operatorname{atan2}(#, #) = #,\\quad # = \\operatorname{atan2}(#, #) = #,\\quad # = \\operatorname{atan2}(#, #) = #", &names[1], v(sign * e(i, k)), v((e(i, i) * e(i, i) + e(i, j) * e(i, j)).sqrt()), s.typed_angle(s.unit.from_radians(t2)), &names[0], v(-sign * e(j, k)), v(e(k, k)), s.typed_angle(s.unit.from_radians(t1)), &names[2], v(-sign * e(i, j)), v(e(i, i)), s.typed_angle(s.unit.from_radians(t3)));
    let product = intr
        .axes
        .iter()
        .zip(&name_texts)
        .map(|(a, n)| {
            format!(
                "R{}(θ{})",
                a.letter(),
                // `\theta_{x'}` as θx' (by prefix: str's substring search would bring core's
                // slicing panic into the lean build).
                n.strip_prefix("\\theta_{").unwrap_or(n).replace('}', "")
            )
        })
        .collect::<Vec<_>>()
        .join("·");
    let twin = if seq.intrinsic {
        crate::messages::sentence::Sentence::none()
    } else {
        crate::say!("{0} is the intrinsic {1} with the angles in reverse order, so its angles are read off the same way.", seq.name(), intr.name())
    };
    let angles = if seq.intrinsic {
        [t1, t2, t3]
    } else {
        [t3, t2, t1]
    };
    b.step(
        crate::say!("Read the angles off R ({0})", seq.name()),
        crate::say!("The lecture's route: write R = {0} out; one entry is ±sin of the middle angle and the others come in pairs whose ratio is a tangent. atan2 keeps the quadrant, and the square root (the cos of the middle angle, ≥ 0) is better than an arcsin near ±90°.", product).and(twin),
        &symbolic,
        &numeric,
        vec![b.vector("\\theta_{\\text{from } R}", &angles.map(|a| s.unit.from_radians(a))).keyed("angles_from_r")],
    );
    Some(angles)
}

/// Quaternion (unit) → Euler angles: the lecture's route off its matrix `r` first, then the
/// general method that gives the reported angles `ex`.
fn euler_step(b: &mut Builder, s: &Settings, seq: Sequence, ex: &Extraction, q: DQuat, r: &Rows3) {
    let route = lecture_route(b, s, seq, r);
    let back = seq.to_quat(ex.angles);
    let err = quaternion::angle_between(q, back);
    let shown = ex.angles.map(|a| s.typed_angle(s.unit.from_radians(a)));
    let names = match seq.threejs() {
        Some(o) => crate::say!(
            "{0} is scipy's as_euler('{0}'), glam's EulerRot::{1}, three.js order '{2}'.",
            seq.name(),
            format!("{:?}", seq.glam()),
            o
        ),
        None => crate::say!(
            "{0} is scipy's as_euler('{0}'), glam's EulerRot::{1}, and has no three.js order.",
            seq.name(),
            format!("{:?}", seq.glam())
        ),
    };
    let abcd = seq
        .bv_components(q)
        .iter()
        .zip(["a", "b", "c", "d"])
        .map(|((f, v), n)| format!("{n} = {f} = {}", b.display().text(*v)))
        .collect::<Vec<_>>()
        .join(", ");
    let agree = match route {
        Some(r) if ex.gimbal.is_none() => {
            let gap = r
                .iter()
                .zip(&ex.angles)
                .map(|(a, c)| (a - c).abs())
                .fold(0.0, f64::max);
            crate::say!("It agrees with the matrix route above to {0} rad.", crate::base::format::number_nonzero(gap, 2))
        }
        Some(_) => "At gimbal lock the matrix route cannot separate θ₁ from θ₃ (both atan2 arguments vanish); this method decides as below.".into(),
        None => crate::messages::sentence::Sentence::none(),
    };
    b.step(
        crate::say!("Quaternion → Euler angles ({0})", seq.name()),
        names.and(agree).and(crate::say!("The general method, which scipy uses and this page reports: Bernardes and Viollet's direct method permutes the quaternion's components for the sequence — here {0} — then θ₂ = 2·atan2(√(c² + d²), √(a² + b²)) and θ₁, θ₃ from the half-sum atan2(b, a) and half-difference atan2(d, c). Every step is an atan2 of quaternion components, so it stays accurate right up to gimbal lock, and it covers the proper Euler sequences (ZXZ, …) too.", abcd)),
        "\\theta_2 = 2\\operatorname{atan2}\\!\\left(\\sqrt{c^2+d^2}, \\sqrt{a^2+b^2}\\right),\\quad \\theta_\\pm = \\operatorname{atan2}(b, a) \\pm \\operatorname{atan2}(d, c)",
        crate::formula!("(\\theta_1, \\theta_2, \\theta_3) = (#),\\quad \\angle(q, q(\\theta)) = #\\ \\text{rad}", Node::join(shown, ",\\ "), b.num(err)),
        vec![b.vector("\\theta\\ (\\text{rad})", &ex.angles).keyed("angles_from_q"), b.scalar("\\angle(q, q(\\theta))", err).keyed("angle_q_q_theta")],
    );
    if let Some(g) = ex.gimbal {
        let (which, middle) = match (g, seq.axes[0] == seq.axes[2]) {
            (Gimbal::Zero, true) => ("0°", "the first and third axes coincide"),
            (Gimbal::Pi, true) => ("180°", "the first and third axes are opposite"),
            (Gimbal::Zero, false) => ("−90°", "the first and third axes line up"),
            (Gimbal::Pi, false) => ("+90°", "the first and third axes line up"),
        };
        let middle = crate::messages::sentence::Sentence::from(middle);
        let text = if ex.snapped {
            crate::say!(
                "Gimbal lock: θ₂ is {0}, so {1} and only the sum or difference of θ₁ and θ₃ is determined. θ₃ was set to 0 and θ₁ carries the whole turn; any pair with the same sum (or difference) is the same rotation.",
                which,
                middle
            )
        } else {
            crate::say!(
                "Near gimbal lock: θ₂ is within 1e-7 rad of {0}, where {1}. θ₁ and θ₃ are still determined, but only just: a tiny change of the rotation can change them a lot while their sum (or difference) stays put. They are kept exactly rather than rounded to θ₃ = 0, which would move the rotation.",
                which,
                middle
            )
        };
        b.warning(text.clone());
        b.step(
            "Gimbal lock",
            text,
            if ex.snapped {
                "\\theta_3 := 0"
            } else {
                "\\theta_1 \\pm \\theta_3 \\text{ well determined}"
            },
            "",
            vec![],
        );
    }
}

/// Exercises: 1 the quaternion of a turn about a coordinate axis, q = [a·sin(θ/2), cos(θ/2)];
/// 2 about a direction of whole length, such as (1, 2, 2), to be normalised first; 3 the
/// quaternion of the lecture's ZYX Euler angles in quarter turns, q = q_z·q_y·q_x. θ/2 is always
/// a multiple of 30° or 45°, so the answer is written from the exact table.
pub fn practice(
    level: u8,
    dice: &mut crate::practice::Dice,
    unit: crate::base::units::AngleUnit,
) -> crate::practice::Practice {
    use crate::practice::{hamilton, tuple, whole_direction, Angle, Practice, State};
    let statement;
    let (state, q) = if level < 3 {
        let (axis, length) = if level == 1 {
            let a = dice.coordinate_axis(true);
            (a, 1.0)
        } else {
            whole_direction(dice)
        };
        let half = Angle(dice.pick(&[30, 45, 60, -30, -45, -60]));
        let theta = Angle(2 * half.0);
        let (c, s) = half.cos_sin();
        statement = crate::say!("Write the unit quaternion q = [x, y, z, w] of the rotation by θ = {0} about the axis a = {1}.", theta.shown(unit), tuple(&axis));
        (
            State::editor(vec![
                ("from", State::text("axis_angle")),
                ("axis", State::vec3(axis)),
                ("angle", State::text(theta.field(unit))),
                ("to_sequence", State::text("ZYX")),
            ]),
            [
                s * axis[0] / length,
                s * axis[1] / length,
                s * axis[2] / length,
                c,
            ],
        )
    } else {
        let elementary = |k: usize, a: Angle| {
            let (c, s) = Angle(a.0 / 2).cos_sin();
            let mut q = [0.0, 0.0, 0.0, c];
            q[k] = s;
            q
        };
        // ZYX: θ₁ about z, θ₂ about the new y, θ₃ about the newest x. Drawn again while the
        // middle angle is ±90° (gimbal lock) or w = 0 (a half turn, whose sign is a tie); then
        // w > 0, as the panel shows it (the canonical q).
        let (angles, q) = loop {
            let angles = [0, 1, 2].map(|_| Angle(dice.pick(&[0, 90, 180, -90])));
            let q = hamilton(
                hamilton(elementary(2, angles[0]), elementary(1, angles[1])),
                elementary(0, angles[2]),
            );
            if angles[1].0 % 180 != 0 || q[3] == 0.0 {
                continue;
            }
            break (angles, if q[3] < 0.0 { q.map(|x| -x) } else { q });
        };
        let shown: Vec<String> = angles.iter().map(|a| a.shown(unit)).collect();
        statement = crate::say!(
            "Write the unit quaternion q = [x, y, z, w] of the ZYX Euler angles ({0}, {1}, {2}).",
            shown[0].clone(),
            shown[1].clone(),
            shown[2].clone()
        );
        (
            State::editor(vec![
                ("from", State::text("euler")),
                ("sequence", State::text("ZYX")),
                (
                    "angles",
                    State::List(angles.iter().map(|a| State::text(a.field(unit))).collect()),
                ),
                ("to_sequence", State::text("ZYX")),
            ]),
            q,
        )
    };
    Practice::rows("quaternion", state, statement, vec![q.to_vec()])
}
