//! Quaternion algebra (the lecture's second half): q = xi + yj + zk + w = ⟨v, s⟩, stored x y z w
//! (glam's `DQuat`), with i² = j² = k² = ijk = −1.
//!
//! * The product is Hamilton's (ij = k). The lecture writes qq′ = ⟨sv′ + s′v + v′×v, ss′ − v·v′⟩,
//!   "q rotated by q′", which is Hamilton's q′·q ([`lecture_product`]).
//! * The inverse is q⁻¹ = q*/|q|² (the slide's q*/|q| holds only for unit q). glam's own
//!   `DQuat::inverse` assumes a unit quaternion and is never used here.
//! * exp and log work for any quaternion: exp(q) = e^w (cos|v| + v̂ sin|v|),
//!   log(q) = ln|q| + v̂·atan2(|v|, w).

use glam::{DQuat, DVec3};

use crate::context::Settings;
use crate::messages::errors::FieldError;
use crate::messages::sentence::Sentence;
use crate::steps::math::Node;
use crate::steps::Builder;
use crate::text::input;

/// Hamilton's product p·q, written out from its components.
/// The lecture's general quaternion → matrix form (correct for unit q; |q|²·R otherwise).
pub fn quat_to_rows_general(q: DQuat) -> crate::base::matrix::Rows3 {
    let (x, y, z, w) = (q.x, q.y, q.z, q.w);
    [
        [
            x * x - y * y - z * z + w * w,
            2.0 * x * y - 2.0 * w * z,
            2.0 * x * z + 2.0 * w * y,
        ],
        [
            2.0 * x * y + 2.0 * w * z,
            -x * x + y * y - z * z + w * w,
            2.0 * y * z - 2.0 * w * x,
        ],
        [
            2.0 * x * z - 2.0 * w * y,
            2.0 * y * z + 2.0 * w * x,
            -x * x - y * y + z * z + w * w,
        ],
    ]
}

/// The rotation matrix of a unit quaternion. The general form is used: on unit quaternions it
/// is the more accurate of the two (its diagonal is a sum of four squares rather than 1 minus
/// two of them), which keeps quaternion → matrix → quaternion within 1 ε per component.
pub fn quat_to_matrix(q: DQuat) -> glam::DMat4 {
    crate::base::matrix::from_rows3(&quat_to_rows_general(q))
}

pub fn hamilton(p: DQuat, q: DQuat) -> DQuat {
    DQuat::from_xyzw(
        p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y,
        p.w * q.y - p.x * q.z + p.y * q.w + p.z * q.x,
        p.w * q.z + p.x * q.y - p.y * q.x + p.z * q.w,
        p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z,
    )
}

/// The lecture's product qq′ = ⟨sv′ + s′v + v′×v, ss′ − v·v′⟩ (equal to Hamilton's q′·q).
pub fn lecture_product(q: DQuat, q2: DQuat) -> DQuat {
    let (v, s) = (q.xyz(), q.w);
    let (v2, s2) = (q2.xyz(), q2.w);
    let vec = s * v2 + s2 * v + v2.cross(v);
    DQuat::from_xyzw(vec.x, vec.y, vec.z, s * s2 - v.dot(v2))
}

pub fn conjugate(q: DQuat) -> DQuat {
    DQuat::from_xyzw(-q.x, -q.y, -q.z, q.w)
}

/// |q| without overflow or underflow for any finite components.
pub fn norm(q: DQuat) -> f64 {
    let v = glam::DVec4::from(q);
    let m = v.abs().max_element();
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    m * (v / m).length()
}

/// |v| of a 3-vector without overflow or underflow for any finite components (scaled by the
/// largest one, as [`norm`]).
pub fn length3(v: DVec3) -> f64 {
    let m = v.abs().max_element();
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    m * (v / m).length()
}

/// v/|v| for any finite non-zero v (scaled first, so 1e-200 and 1e200 components work).
fn direction3(v: DVec3) -> DVec3 {
    let m = v.abs().max_element();
    (v / m).normalize()
}

/// q/|q| for any finite non-zero q: divided by its largest component first, so subnormal and
/// huge components keep their precision (4.4e-320 / |q| directly loses digits).
pub fn unit(q: DQuat) -> DQuat {
    let v = glam::DVec4::from(q);
    let m = v.abs().max_element();
    let s = v / m;
    DQuat::from_vec4(s / s.length())
}

/// q as given where it is unit to rounding (|q|² within 8ε of 1), else q/|q| ([`unit`]): the
/// keyframes of an interpolation, so that it returns them bit for bit at its ends (as three.js
/// guarantees), where dividing by a |q| of 1 ± ε would change a last digit.
pub fn unit_kept(q: DQuat) -> DQuat {
    if (q.length_squared() - 1.0).abs() <= 8.0 * f64::EPSILON {
        q
    } else {
        unit(q)
    }
}

/// q⁻¹ = q*/|q|²; None for the zero quaternion.
pub fn inverse(q: DQuat) -> Option<DQuat> {
    let n = norm(q);
    if n == 0.0 {
        return None;
    }
    // Divide by |q| twice: q*/|q|² without squaring a tiny or huge norm.
    let c = glam::DVec4::from(conjugate(q)) / n / n;
    Some(DQuat::from_vec4(c))
}

/// exp(q) = e^w·(cos|v| + v̂·sin|v|); for a pure quaternion vθ (|v| = 1) the lecture's
/// v sin θ + cos θ.
pub fn exp(q: DQuat) -> DQuat {
    let v = q.xyz();
    let t = length3(v);
    let e = q.w.exp();
    let xyz = if t < 1e-4 {
        // sin t / t → 1 as t → 0; the series keeps full accuracy below 1e-4.
        v * (e * (1.0 - t * t / 6.0))
    } else {
        // v̂·sin t, with v̂ scaled so that |v| = 1e160 does not overflow on the way.
        direction3(v) * (e * t.sin())
    };
    DQuat::from_xyzw(xyz.x, xyz.y, xyz.z, e * t.cos())
}

/// log(q) = ln|q| + v̂·atan2(|v|, w); None for the zero quaternion. For q on the negative real
/// axis (v = 0, w < 0) the axis is not unique: i·π is returned and [`log_is_ambiguous`] says so.
pub fn log(q: DQuat) -> Option<DQuat> {
    let n = norm(q);
    if n == 0.0 {
        return None;
    }
    let v = q.xyz();
    // Scaled: |v| of (1e-200, 1e-200, 1e-200) is 1.7e-200, not 0, and of 1e160s not ∞.
    let t = length3(v);
    let angle = t.atan2(q.w);
    let xyz = if t > 0.0 {
        direction3(v) * angle
    } else {
        DVec3::new(angle, 0.0, 0.0)
    };
    Some(DQuat::from_xyzw(xyz.x, xyz.y, xyz.z, n.ln()))
}

pub fn log_is_ambiguous(q: DQuat) -> bool {
    q.xyz() == DVec3::ZERO && q.w < 0.0
}

/// q^t = exp(t·log q); None for the zero quaternion.
pub fn power(q: DQuat, t: f64) -> Option<DQuat> {
    log(q).map(|l| exp(DQuat::from_vec4(glam::DVec4::from(l) * t)))
}

/// The rotation angle between two orientations (unit quaternions), in radians, in [0, π]:
/// the 3D angle is twice the 4D angle φ between ±p and q, computed stably as
/// 2·atan2(|v|, |w|) of p*·q rather than 2·acos(|p·q|).
pub fn angle_between(p: DQuat, q: DQuat) -> f64 {
    let r = hamilton(conjugate(p), q);
    2.0 * r.xyz().length().atan2(r.w.abs())
}

/// Rotates v by the unit quaternion q: q·(v, 0)·q*.
pub fn rotate(q: DQuat, v: DVec3) -> DVec3 {
    let p = DQuat::from_xyzw(v.x, v.y, v.z, 0.0);
    hamilton(hamilton(q, p), conjugate(q)).xyz()
}

/// The canonical one of ±q: w ≥ 0 (and, when w = 0, the first non-zero component positive).
pub fn canonical(q: DQuat) -> DQuat {
    let a = [q.w, q.x, q.y, q.z];
    match a.iter().find(|&&c| c != 0.0) {
        Some(&c) if c < 0.0 => -q,
        _ => q,
    }
}

/// Reads a quaternion from fields `{prefix}.x`, `.y`, `.z`, `.w`.
pub fn read(
    prefix: &str,
    name: impl Into<Sentence>,
    texts: &[String; 4],
    read: crate::text::input::Reader<'_>,
) -> Result<DQuat, FieldError> {
    let name: Sentence = name.into();
    let mut c = [0.0; 4];
    for (i, part) in ["x", "y", "z", "w"].iter().enumerate() {
        c[i] = input::number(
            &format!("{}.{}", prefix, part),
            crate::say!("{0} {1}", name, *part),
            &texts[i],
            read,
        )?;
    }
    Ok(DQuat::from_array(c))
}

/// Reads a quaternion that must not be zero (its field error points at `{prefix}.w`).
pub fn read_nonzero(
    prefix: &str,
    name: impl Into<Sentence>,
    texts: &[String; 4],
    why: &'static str,
    reader: crate::text::input::Reader<'_>,
) -> Result<DQuat, FieldError> {
    let name: Sentence = name.into();
    let q = read(prefix, name.clone(), texts, reader)?;
    if norm(q) == 0.0 {
        return Err(FieldError::new(
            &format!("{}.w", prefix),
            crate::say!("{0} is the zero quaternion, {1}", name, Sentence::from(why)),
        ));
    }
    if !norm(q).is_finite() {
        return Err(FieldError::new(
            &format!("{}.w", prefix),
            crate::say!("{0} is too large: |q| overflows a 64-bit number", name),
        ));
    }
    Ok(q)
}

/// Normalises a quaternion for use as a rotation, with the step that says so when needed.
pub fn normalise_step(b: &mut Builder, label: &str, q: DQuat) -> DQuat {
    let name = Node::label(label);
    let n = norm(q);
    let u = unit(q);
    let is_unit = (n - 1.0).abs() <= 4.0 * f64::EPSILON;
    b.step(
        crate::say!("Unit length: |{0}|", label),
        if is_unit {
            "A rotation needs a unit quaternion; this one already has length 1."
        } else {
            "A rotation needs a unit quaternion: it is divided by its length (q and any positive multiple of it give the same rotation)."
        },
        crate::formula!("|#| = \\sqrt{x^2 + y^2 + z^2 + w^2},\\quad \\hat # = \\frac{#}{|#|}", &name, &name, &name, &name),
        crate::formula!("|#| = #,\\quad \\hat # = #", &name, b.num(n), &name, b.quat_vec(u)),
        vec![
            b.scalar(&format!("|{label}|"), n).keyed(&format!("norm_{label}")),
            b.quat(&format!("\\hat {}", label), u).keyed(&format!("unit_{label}")),
        ],
    );
    u
}

/// Which algebra operation to show.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AlgebraKind {
    Product,
    LectureProduct,
    Dot,
    Angle,
    Add,
    Negate,
    Magnitude,
    Conjugate,
    Inverse,
    Exp,
    Log,
    Power,
    Rotate,
    Normalise,
}

crate::json_names!(AlgebraKind {
    "product" => AlgebraKind::Product,
    "lecture_product" => AlgebraKind::LectureProduct,
    "dot" => AlgebraKind::Dot,
    "angle" => AlgebraKind::Angle,
    "add" => AlgebraKind::Add,
    "negate" => AlgebraKind::Negate,
    "magnitude" => AlgebraKind::Magnitude,
    "conjugate" => AlgebraKind::Conjugate,
    "inverse" => AlgebraKind::Inverse,
    "exp" => AlgebraKind::Exp,
    "log" => AlgebraKind::Log,
    "power" => AlgebraKind::Power,
    "rotate" => AlgebraKind::Rotate,
    "normalise" => AlgebraKind::Normalise,
});

#[derive(Clone, Debug)]
pub struct AlgebraRequest {
    pub kind: AlgebraKind,
    /// q (x, y, z, w as typed).
    pub q: [String; 4],
    /// The second operand p (q′ in the lecture's product), where the operation has one.
    pub p: Option<[String; 4]>,
    /// The exponent t of q^t.
    pub t: Option<String>,
    /// The vector to rotate.
    pub v: Option<[String; 3]>,
}

/// A product's factors in the other order: quaternions do not commute.
impl crate::context::AnswerMistakes for AlgebraRequest {
    fn mistakes(
        &self,
        answer: &crate::steps::Value,
        unit: crate::base::units::AngleUnit,
    ) -> Vec<(Sentence, Vec<f64>)> {
        let crate::steps::Value::Quaternion { order, .. } = answer else {
            return Vec::new();
        };
        let in_order = |q: DQuat| crate::steps::in_order(q, order == "wxyz").to_vec();
        let (Ok(q), Some(Ok(p))) = (
            read("q", "q", &self.q, unit.into()),
            self.p.as_ref().map(|p| read("p", "p", p, unit.into())),
        ) else {
            return Vec::new();
        };
        match self.kind {
            AlgebraKind::Product => vec![(
                "The factors are in the other order: that is q·p, not p·q (the quaternion product does not commute)".into(),
                in_order(hamilton(q, p)),
            )],
            // The first field (p) is the lecture's q, the second (q) its q′.
            AlgebraKind::LectureProduct => vec![(
                "That is Hamilton's q·q′ in the order the slide writes it; the lecture's qq′ is Hamilton's q′·q".into(),
                in_order(hamilton(p, q)),
            )],
            // One operand, or two that commute or are not multiplied: no order to slip on.
            AlgebraKind::Dot
            | AlgebraKind::Angle
            | AlgebraKind::Add
            | AlgebraKind::Negate
            | AlgebraKind::Magnitude
            | AlgebraKind::Conjugate
            | AlgebraKind::Inverse
            | AlgebraKind::Exp
            | AlgebraKind::Log
            | AlgebraKind::Power
            | AlgebraKind::Rotate
            | AlgebraKind::Normalise => Vec::new(),
        }
    }
}

impl crate::base::json::FromJson for AlgebraRequest {
    fn from_json(v: &crate::base::json::Json) -> Result<Self, String> {
        let o = v.object()?;
        Ok(AlgebraRequest {
            kind: o.get("kind")?,
            q: o.get("q")?,
            p: o.opt("p")?,
            t: o.opt("t")?,
            v: o.opt("v")?,
        })
    }
}

/// The typed second operand p, or the error that says it is missing.
fn second_text(req: &AlgebraRequest) -> Result<&[String; 4], FieldError> {
    req.p
        .as_ref()
        .ok_or_else(|| FieldError::new("p.x", "This operation needs a second quaternion p"))
}

fn second(req: &AlgebraRequest, s: &Settings) -> Result<DQuat, FieldError> {
    read("p", "p", second_text(req)?, s.reader())
}

/// The algebra operations, each with its steps. Returns nothing: results go into `b`.
pub fn derive(req: &AlgebraRequest, s: &Settings, b: &mut Builder) -> Result<(), FieldError> {
    let q = read("q", "q", &req.q, s.reader())?;
    match req.kind {
        AlgebraKind::Product => {
            let p = second(req, s)?;
            let pq = hamilton(p, q);
            let qp = hamilton(q, p);
            b.step(
                "Hamilton's product p·q",
                "Multiply term by term with i² = j² = k² = ijk = −1 (ij = k, jk = i, ki = j, and the reverse order negates); in scalar–vector form pq = ⟨s_p v_q + s_q v_p + v_p × v_q, s_p s_q − v_p·v_q⟩.",
                "p\\,q = \\langle s_p\\mathbf{v}_q + s_q\\mathbf{v}_p + \\mathbf{v}_p \\times \\mathbf{v}_q,\\; s_p s_q - \\mathbf{v}_p\\cdot\\mathbf{v}_q \\rangle",
                crate::formula!("p\\,q = #,\\quad q\\,p = #", b.quat_vec(pq), b.quat_vec(qp)),
                vec![b.quat("pq", pq).keyed("pq"), b.quat("qp", qp).keyed("qp")],
            );
            let commutator = glam::DVec4::from(pq) - glam::DVec4::from(qp);
            b.step(
                "The order matters",
                "pq and qp differ by twice the cross product of the vector parts: quaternion multiplication is not commutative (pq = qp only when the vector parts are parallel).",
                "p\\,q - q\\,p = \\langle 2\\,\\mathbf{v}_p \\times \\mathbf{v}_q,\\ 0\\rangle",
                crate::formula!("p\\,q - q\\,p = #", b.quat_vec(DQuat::from_vec4(commutator))),
                vec![],
            );
            b.result("product", b.quat("pq", pq));
        }
        AlgebraKind::LectureProduct => {
            // The factors in the order the slide writes them: the first field (id `p`, shown
            // above) is the lecture's q, the second (id `q`) is q′.
            let first = read("p", "q (the first factor)", second_text(req)?, s.reader())?;
            let (q, q2) = (first, q);
            let lec = lecture_product(q, q2);
            let ham = hamilton(q2, q);
            b.step(
                "The lecture's product qq′",
                "The slide writes qq′ = ⟨sv′ + s′v + v′×v, ss′ − v·v′⟩ and reads it as “q rotated by q′”: q acts first, then q′. The factors are typed in that order: q first, q′ second.",
                "q\\,q' = \\langle s\\mathbf{v}' + s'\\mathbf{v} + \\mathbf{v}' \\times \\mathbf{v},\\; s s' - \\mathbf{v}\\cdot\\mathbf{v}' \\rangle",
                crate::formula!("q\\,q' = #", b.quat_vec(lec)),
                vec![b.quat("qq'", lec).keyed("qq_prime")],
            );
            b.step(
                "It is Hamilton's q′·q",
                "With v′×v (not v×v′) the slide's product is Hamilton's product in the other order: q′ is on the left, so it acts after q, as with matrices M′·M.",
                "q\\,q'_{\\text{lecture}} = q' \\cdot q_{\\text{Hamilton}}",
                crate::formula!("q' \\cdot q = #", b.quat_vec(ham)),
                vec![b.quat("q' \\cdot q", ham).keyed("q_prime_cdot_q")],
            );
            b.result("lecture_product", b.quat("qq'", lec));
        }
        AlgebraKind::Dot => {
            let p = second(req, s)?;
            let d = p.dot(q);
            let (np, nq) = (norm(p), norm(q));
            let cos_phi = if np > 0.0 && nq > 0.0 {
                (d / np / nq).clamp(-1.0, 1.0)
            } else {
                f64::NAN
            };
            b.step_and_result(
                "dot",
                "The dot product",
                "As for vectors: the sum of the products of the components, equal to |p||q| cos φ where φ is the angle between them in 4D.",
                "p \\cdot q = x_p x_q + y_p y_q + z_p z_q + w_p w_q = |p||q|\\cos\\varphi",
                crate::formula!("p\\cdot q = #,\\quad \\cos\\varphi = #", b.num(d), if cos_phi.is_nan() { "\\text{undefined (a zero quaternion)}".into() } else { b.num(cos_phi) }),
                b.scalar("p \\cdot q", d).keyed("p_cdot_q"),
            );
        }
        AlgebraKind::Angle => {
            let p = read_nonzero(
                "p",
                "p",
                second_text(req)?,
                "so it is no orientation",
                s.reader(),
            )?;
            let q = read_nonzero("q", "q", &req.q, "so it is no orientation", s.reader())?;
            let pu = normalise_step(b, "p", p);
            let qu = normalise_step(b, "q", q);
            let dot = pu.dot(qu);
            let phi = dot.abs().clamp(0.0, 1.0).acos();
            let theta = angle_between(pu, qu);
            b.step(
                "The angle between the orientations",
                "The angle between two unit quaternions in 4D is half the angle of the 3D rotation that takes one orientation to the other; q and −q are the same orientation, hence |p·q|. It is computed as 2·atan2(|v|, |w|) of p*q, which stays accurate for nearly equal orientations where acos loses half the digits.",
                "\\theta = 2\\varphi,\\quad \\cos\\varphi = |\\hat p \\cdot \\hat q|",
                crate::formula!("|\\hat p\\cdot\\hat q| = #,\\quad \\varphi = #^\\circ,\\quad \\theta = #^\\circ", b.num(dot.abs()), b.num(phi.to_degrees()), b.num(theta.to_degrees())),
                vec![b.scalar("\\varphi", phi).keyed("varphi"), b.scalar("\\theta", theta).keyed("theta")],
            );
            b.result("angle", b.scalar("\\theta", s.unit.from_radians(theta)));
        }
        AlgebraKind::Add => {
            let p = second(req, s)?;
            let sum = DQuat::from_vec4(glam::DVec4::from(p) + glam::DVec4::from(q));
            b.step_and_result(
                "sum",
                "The sum",
                "Component by component; the sum of two unit quaternions is in general not a unit quaternion.",
                "p + q = [\\mathbf{v}_p + \\mathbf{v}_q,\\ s_p + s_q]",
                crate::formula!("p + q = #,\\quad |p + q| = #", b.quat_vec(sum), b.num(norm(sum))),
                b.quat("p+q", sum).keyed("p_plus_q"),
            );
        }
        AlgebraKind::Negate => {
            let n = -q;
            b.step_and_result(
                "negated",
                "The negation",
                "Every component changes sign. As a rotation −q is the same as q: the axis flips and the angle becomes 360° − θ, which is the same turn.",
                "-q = [-\\mathbf{v},\\ -s] = [-x, -y, -z, -w]",
                crate::formula!("-q = #", b.quat_vec(n)),
                b.quat("-q", n).keyed("minus_q"),
            );
        }
        AlgebraKind::Magnitude => {
            let n = norm(q);
            b.step_and_result(
                "norm",
                "The magnitude",
                "The length of q as a 4-vector; unit quaternions (|q| = 1) are the rotations.",
                "|q| = \\sqrt{x^2 + y^2 + z^2 + w^2}",
                crate::formula!("|q| = #", b.num(n)),
                b.scalar("|q|", n).keyed("norm_q"),
            );
        }
        AlgebraKind::Conjugate => {
            let c = conjugate(q);
            b.step_and_result(
                "conjugate",
                "The conjugate",
                "The vector part changes sign; for a unit quaternion the conjugate is the inverse rotation.",
                "q^* = [\\mathbf{v}\\ s]^* = [-\\mathbf{v}\\ s] = [-x, -y, -z, w]",
                crate::formula!("q^* = #", b.quat_vec(c)),
                b.quat("q^*", c).keyed("q_conj"),
            );
        }
        AlgebraKind::Inverse => {
            let n = norm(q);
            let inv = inverse(q).ok_or_else(|| {
                FieldError::new(
                    "q.w",
                    "q is the zero quaternion, which has no inverse (q·q⁻¹ = 1 is impossible)",
                )
            })?;
            let check = hamilton(q, inv);
            b.step(
                "The inverse q⁻¹ = q*/|q|²",
                "The slide writes q*/|q|; that is right only when |q| = 1. In general q·q* = |q|², so the conjugate must be divided by the squared length.",
                "q^{-1} = \\frac{q^*}{|q|^2}\\quad\\left(\\text{not } \\tfrac{q^*}{|q|} \\text{ unless } |q| = 1\\right)",
                crate::formula!("|q| = #,\\quad q^{-1} = #,\\quad q\\,q^{-1} = #", b.num(n), b.quat_vec(inv), b.quat_vec(check)),
                vec![b.scalar("|q|", n).keyed("norm_q"), b.quat("q^{-1}", inv).keyed("q_inv"), b.quat("qq^{-1}", check).keyed("qq_inv")],
            );
            if (n - 1.0).abs() > 4.0 * f64::EPSILON {
                let slide = DQuat::from_vec4(glam::DVec4::from(conjugate(q)) / n);
                b.step(
                    "What the slide's formula would give",
                    "q*/|q| is off by the factor |q|: multiplying back does not give 1.",
                    "q\\,\\frac{q^*}{|q|} = |q| \\ne 1",
                    crate::formula!(
                        "\\frac{q^*}{|q|} = #,\\quad q\\,\\frac{q^*}{|q|} = #",
                        b.quat_vec(slide),
                        b.quat_vec(hamilton(q, slide))
                    ),
                    vec![b.quat("q^*/|q|", slide).keyed("q_conj_over_norm_q")],
                );
            }
            b.result("inverse", b.quat("q^{-1}", inv));
        }
        AlgebraKind::Exp => {
            let e = exp(q);
            let t = length3(q.xyz());
            b.step(
                "The exponential",
                "For a pure quaternion vθ (|v| = 1) the lecture's exp(vθ) = v sin θ + cos θ; a real part w multiplies the result by e^w (a factor that glm once dropped).",
                "\\exp(q) = e^{w}\\left(\\cos|\\mathbf{v}| + \\hat{\\mathbf{v}}\\sin|\\mathbf{v}|\\right),\\quad \\exp(\\mathbf{v}\\theta) = \\mathbf{v}\\sin\\theta + \\cos\\theta",
                crate::formula!("|\\mathbf{v}| = #,\\quad e^w = #,\\quad \\exp(q) = #", b.num(t), b.num(q.w.exp()), b.quat_vec(e)),
                vec![b.scalar("|\\mathbf{v}|", t).keyed("norm_v"), b.quat("\\exp(q)", e).keyed("exp_q")],
            );
            if !e.is_finite() {
                return Err(if q.w.exp().is_finite() {
                    FieldError::new(
                        "q.x",
                        "q's vector part is too long: |v| overflows a 64-bit number",
                    )
                } else {
                    FieldError::new(
                        "q.w",
                        "q's real part w is too large: e^w overflows a 64-bit number",
                    )
                });
            }
            b.result("exp", b.quat("\\exp(q)", e));
        }
        AlgebraKind::Log => {
            let l = log(q).ok_or_else(|| {
                FieldError::new(
                    "q.w",
                    "q is the zero quaternion, whose logarithm is undefined (ln 0)",
                )
            })?;
            b.step(
                "The logarithm",
                if log_is_ambiguous(q) {
                    "q lies on the negative real axis: its angle is π about any axis, so the vector part of log q is not unique; the x axis is used."
                } else {
                    "The inverse of exp: for a unit quaternion v sin θ + cos θ the lecture's log = vθ; in general the real part is ln|q| and the angle is atan2(|v|, w)."
                },
                "\\log(q) = \\ln|q| + \\hat{\\mathbf{v}}\\,\\operatorname{atan2}(|\\mathbf{v}|, w),\\quad \\log(\\mathbf{v}\\sin\\theta + \\cos\\theta) = \\mathbf{v}\\theta",
                crate::formula!("\\ln|q| = #,\\quad \\log(q) = #,\\quad \\exp(\\log q) = #", b.num(norm(q).ln()), b.quat_vec(l), b.quat_vec(exp(l))),
                vec![b.quat("\\log(q)", l).keyed("log_q")],
            );
            b.result("log", b.quat("\\log(q)", l));
        }
        AlgebraKind::Power => {
            let t = input::number(
                "t",
                "The exponent t",
                req.t.as_deref().unwrap_or(""),
                s.reader(),
            )?;
            let r = power(q, t).ok_or_else(|| {
                FieldError::new(
                    "q.w",
                    "q is the zero quaternion, so q^t = exp(t·log q) is undefined",
                )
            })?;
            if !r.is_finite() {
                return Err(FieldError::new(
                    "t",
                    "q^t overflows a 64-bit number: use a smaller exponent",
                ));
            }
            let n = norm(q);
            let half = length3(q.xyz()).atan2(q.w);
            b.step(
                "The power q^t",
                crate::say!("Through the logarithm: q^t = exp(t·log q). With q = |q|(v̂ sin(θ/2) + cos(θ/2)) and θ = 2·atan2(|v|, w) = {0}° ∈ [0°, 360°], q^t = |q|^t (v̂ sin(tθ/2) + cos(tθ/2)): for a unit q it turns by t·θ about v̂.", b.display().text((2.0 * half).to_degrees())),
                "q^t = \\exp(t\\,\\log q) = |q|^t\\left(\\hat{\\mathbf{v}}\\sin\\frac{t\\theta}{2} + \\cos\\frac{t\\theta}{2}\\right),\\quad \\theta = 2\\operatorname{atan2}(|\\mathbf{v}|, w)",
                crate::formula!("t = #,\\quad \\theta = #^\\circ,\\quad q^t = #", b.num(t), b.num((2.0 * half).to_degrees()), b.quat_vec(r)),
                vec![b.scalar("t", t).keyed("t"), b.scalar("\\theta", 2.0 * half).keyed("theta"), b.quat("q^t", r).keyed("q_t")],
            );
            b.result("power", b.quat("q^t", r));
            if q.w < 0.0 && n.is_finite() {
                // −q is the same rotation with θ′ = 360° − θ ≤ 180°; its power is scipy's
                // Rotation ** t (which canonicalises first).
                let c = power(-q, t).unwrap_or(r);
                if c.is_finite() {
                    b.step(
                        "The rotation power (scipy's Rotation ** t)",
                        crate::say!("q has w < 0, so its angle θ = {0}° is more than 180°. As a rotation q is the same as −q, a turn by 360° − θ = {1}° the other way round; scaling that angle by t, as scipy's Rotation ** t and most rotation libraries do, gives (−q)^t, which is a different rotation from the algebraic q^t unless t is a whole number. Both are shown: q^t is the quaternion algebra of the lecture, (−q)^t the rotation power.", b.display().text((2.0 * half).to_degrees()), b.display().text(360.0 - (2.0 * half).to_degrees())),
                        "(-q)^t = \\exp(t\\,\\log(-q)),\\quad \\theta' = 360^\\circ - \\theta",
                        crate::formula!("(-q)^t = #", b.quat_vec(c)),
                        vec![b.quat("(-q)^t", c).keyed("power_of_minus_q")],
                    );
                    b.result("power_of_minus_q", b.quat("(-q)^t", c));
                }
            }
        }
        AlgebraKind::Normalise => {
            let q = read_nonzero(
                "q",
                "q",
                &req.q,
                "which has no direction to keep (its length is 0)",
                s.reader(),
            )?;
            b.step(
                "The form of q",
                "q = xi + yj + zk + w: three imaginary parts forming the vector v = (x, y, z) and the real scalar s = w. The multiplicative identity is ⟨0, 0, 0, 1⟩ (q·1 = q, the rotation by 0°); the additive identity ⟨0, 0, 0, 0⟩ (q + 0 = q) is no rotation.",
                "q = xi + yj + zk + w = \\langle \\mathbf{v}, s \\rangle,\\quad \\mathbf{v} = (x, y, z),\\ s = w",
                crate::formula!("\\mathbf{v} = #,\\quad s = #", b.column(&q.xyz().to_array()), b.num(q.w)),
                vec![b.vector("\\mathbf{v}", &q.xyz().to_array()).keyed("v"), b.scalar("s", q.w).keyed("s")],
            );
            let u = normalise_step(b, "q", q);
            let c = canonical(u);
            b.step(
                "q and −q, and the canonical form",
                "Unit quaternions lie on the 4D unit sphere; q and −q are opposite points on it but the same rotation. The canonical one has w ≥ 0.",
                "q \\equiv -q,\\quad w \\ge 0",
                crate::formula!("\\hat q_{\\text{canonical}} = #", b.quat_vec(c)),
                vec![b.quat("\\hat q_{\\text{canonical}}", c).keyed("hat_q_canonical")],
            );
            b.result("unit", b.quat("\\hat q", u));
        }
        AlgebraKind::Rotate => {
            let q = read_nonzero("q", "q", &req.q, "so it is no rotation", s.reader())?;
            let v = input::vec3(
                "v",
                input::symbols(["v x", "v y", "v z"]),
                req.v
                    .as_ref()
                    .ok_or_else(|| FieldError::new("v.x", "This operation needs a vector v"))?,
                s.reader(),
            )?;
            let u = normalise_step(b, "q", q);
            let r = rotate(u, v);
            let m = quat_to_matrix(u);
            let via_matrix = m.transform_vector3(v);
            b.step(
                "Rotate v: q·v·q*",
                "Write v as the pure quaternion ⟨v, 0⟩, multiply by q on the left and by q* on the right; the vector part is the rotated vector.",
                "v' = q\\,\\langle \\mathbf{v}, 0\\rangle\\,q^*",
                crate::formula!("v' = #", b.column(&r.to_array())),
                vec![b.vector("v'", &r.to_array()).keyed("v_prime")],
            );
            b.step(
                "Check with the rotation matrix",
                "The same rotation as a matrix R(q) gives the same vector.",
                "v' = R(q)\\,\\mathbf{v}",
                crate::formula!(
                    "R(q)\\,\\mathbf{v} = #,\\quad \\max|\\Delta| = #",
                    b.column(&via_matrix.to_array()),
                    b.num((via_matrix - r).abs().max_element())
                ),
                vec![b.vector("R(q)v", &via_matrix.to_array()).keyed("r_q_v")],
            );
            b.result("rotated", b.vector("v'", &r.to_array()));
        }
    }
    Ok(())
}

/// Exercises: 1 Hamilton's product p·q of small whole quaternions; 2 the inverse
/// q⁻¹ = q*/|q|² (the slide's q*/|q| is a slip); 3 the lecture's product qq′, which is Hamilton's
/// q′·q. The answers are written from the product's components, not from glam.
pub fn practice(level: u8, dice: &mut crate::practice::Dice) -> crate::practice::Practice {
    use crate::practice::{hamilton, quaternion_exact, Practice, State};
    let quaternion = |q: [f64; 4]| quaternion_exact(q, false);
    let whole = |dice: &mut crate::practice::Dice| loop {
        let q = [0, 1, 2, 3].map(|_| dice.int(-2, 2) as f64);
        if q.iter().filter(|x| **x != 0.0).count() >= 2 {
            return q;
        }
    };
    let list = |q: [f64; 4]| {
        State::List(
            q.iter()
                .map(|&x| State::text(crate::practice::typed(x)))
                .collect(),
        )
    };
    // Factors that do not commute, and whose product in the other order is not ±p·q (its
    // scalar part is not 0), so that the order matters and shows.
    let (q, p) = loop {
        let (q, p) = (whole(dice), whole(dice));
        let cross = [
            q[1] * p[2] - q[2] * p[1],
            q[2] * p[0] - q[0] * p[2],
            q[0] * p[1] - q[1] * p[0],
        ];
        if cross != [0.0; 3] && hamilton(p, q)[3] != 0.0 {
            break (q, p);
        }
    };
    // Each level's kind is the editor's first field and the key of the result it asks for.
    let (kind, operands, statement, answer) = match level {
        1 => (
            "product",
            vec![("q", list(q)), ("p", list(p))],
            crate::say!(
                "Write Hamilton's product p·q of p = {0} and q = {1} (x, y, z, w).",
                quaternion(p),
                quaternion(q)
            ),
            hamilton(p, q),
        ),
        2 => {
            let n2: f64 = q.iter().map(|x| x * x).sum();
            (
                "inverse",
                vec![("q", list(q))],
                crate::say!(
                    "Write the inverse q⁻¹ of q = {0} (x, y, z, w).",
                    quaternion(q)
                ),
                [-q[0] / n2, -q[1] / n2, -q[2] / n2, q[3] / n2],
            )
        }
        // The first field (p) is the lecture's q, the second (q) its q′.
        _ => (
            "lecture_product",
            vec![("q", list(q)), ("p", list(p))],
            crate::say!(
                "Write the lecture's product qq′ of q = {0} and q′ = {1} (x, y, z, w).",
                quaternion(p),
                quaternion(q)
            ),
            hamilton(q, p),
        ),
    };
    let mut fields = vec![("kind", State::text(kind))];
    fields.extend(operands);
    Practice::rows(
        kind,
        State::editor(fields),
        statement,
        vec![answer.to_vec()],
    )
}
