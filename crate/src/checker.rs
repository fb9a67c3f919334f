//! The answer checker: the student pastes their answer next to a result and is told whether it
//! is correct, correct up to rounding (to how many decimals), correct as −q, or wrong, with the
//! likely mistake named. Mistakes are found by recomputing the result the way the mistake would
//! have: transposed (the inverse rotation), the row-vector convention, the multiplication order
//! reversed, degrees read as radians (or the reverse), the sign of the angle, another Euler
//! order, a missing normalisation; a quaternion may also be the conjugate or written w first.

use crate::base::json::ToJson;
use crate::base::json::{FromJson, Json};
use crate::messages::sentence::Sentence;
use crate::say;
use glam::DQuat;

use crate::base::units::AngleUnit;
use crate::context::Mistake;
use crate::messages::errors::FieldError;
use crate::operation::{self, Options, Request, RotationRequest};
use crate::rotations::quaternion;
use crate::steps::{Derivation, Value};
use crate::text::paste::{self, Detected};

/// What the page sends: the computation (either half), which result, and the answer; read from
/// `{ half, ...fields }`.
#[derive(Clone, Debug)]
pub enum CheckRequest {
    Transform {
        request: Request,
        which: Option<Which>,
        answer: String,
    },
    Rotation {
        request: RotationRequest,
        which: Option<Which>,
        answer: String,
    },
    /// The interpolation panel: checked against one of its results (LERP's, SLERP's or SQUAD's
    /// q, or their Euler angles).
    Interpolation {
        request: operation::InterpolationRequest,
        which: Option<Which>,
        answer: String,
    },
}

/// The result an answer is checked against: by its stable key (what the page and practice
/// send), or by its label (as before keys were; a library caller may still send one).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Which {
    Key(String),
    Label(String),
}

impl Which {
    fn is(&self, r: &crate::steps::Named) -> bool {
        match self {
            Which::Key(k) => r.key == *k,
            Which::Label(l) => r.label == *l,
        }
    }
}

/// `{ half, request, key?, label?, answer }`, the request of that half (a key wins over a
/// label).
impl FromJson for CheckRequest {
    fn from_json(v: &Json) -> Result<Self, String> {
        let o = v.object()?;
        let half: String = o.get("half")?;
        let key: Option<String> = o.opt("key")?;
        let label: Option<String> = o.opt("label")?;
        let which = key.map(Which::Key).or(label.map(Which::Label));
        let answer = o.get("answer")?;
        Ok(match half.as_str() {
            "transform" => CheckRequest::Transform {
                request: o.get("request")?,
                which,
                answer,
            },
            "rotation" => CheckRequest::Rotation {
                request: o.get("request")?,
                which,
                answer,
            },
            "interpolation" => CheckRequest::Interpolation {
                request: o.get("request")?,
                which,
                answer,
            },
            other => {
                return Err(crate::base::json::unknown_variant(
                    other,
                    &["transform", "rotation", "interpolation"],
                ))
            }
        })
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Correct,
    Rounded,
    Equivalent,
    Mistake,
    Wrong,
}

impl Kind {
    /// The name the page knows the verdict by.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Correct => "correct",
            Kind::Rounded => "rounded",
            Kind::Equivalent => "equivalent",
            Kind::Mistake => "mistake",
            Kind::Wrong => "wrong",
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Verdict {
    pub kind: Kind,
    pub message: Sentence,
    /// The format the answer was read in.
    pub format: String,
}

impl ToJson for Verdict {
    /// `{ kind, message, say, format }`: the English text and the sentence to translate.
    fn write_json(&self, out: &mut String) {
        crate::base::json::object(out)
            .field("kind", self.kind.name())
            .field("message", self.message.text())
            .field("say", &self.message)
            .field("format", &self.format)
            .end();
    }
}

/// The numbers of a result, in reading order, and its shape.
fn numbers(v: &Value) -> (Vec<f64>, (usize, usize)) {
    match v {
        Value::Scalar { value, .. } => (vec![*value], (1, 1)),
        Value::Vector { values, .. } => (values.clone(), (values.len(), 1)),
        // In the order shown (the conventions bar's), which is the order the student reads.
        Value::Quaternion { values, .. } => (values.clone(), (1, 4)),
        Value::Matrix { rows, .. } => (
            rows.iter().flatten().copied().collect(),
            (rows.len(), rows.first().map_or(0, Vec::len)),
        ),
    }
}

/// How many decimals the answer was rounded to: the most digits after a decimal point among its
/// numbers as typed (0, 1 and −0.5 are exact and say nothing; 0.8660 says 4). None when no
/// number has a decimal point (an exact answer such as √3/2 is compared exactly).
fn decimals(answer: &str) -> Option<u32> {
    answer
        .split(|c: char| !(c.is_ascii_digit() || c == '.'))
        .filter_map(|t| t.split_once('.'))
        .map(|(_, f)| f.len() as u32)
        .max()
}

struct Compare {
    worst: f64,
    at: usize,
}

fn compare(answer: &[f64], want: &[f64]) -> Option<Compare> {
    if answer.len() != want.len() {
        return None;
    }
    let mut c = Compare { worst: 0.0, at: 0 };
    for (k, (a, w)) in answer.iter().zip(want).enumerate() {
        let d = (a - w).abs();
        if d > c.worst {
            c = Compare { worst: d, at: k };
        }
    }
    Some(c)
}

/// Within rounding to `dec` decimals (or, for exact-looking answers, 1e-9).
fn matches(answer: &[f64], want: &[f64], dec: Option<u32>) -> bool {
    let scale = want.iter().fold(1.0_f64, |m, w| m.max(w.abs()));
    let tol = match dec {
        Some(d) => 0.5 * 10f64.powi(-(d as i32)) * (1.0 + 1e-9) + 1e-12 * scale,
        None => 1e-9 * scale,
    };
    compare(answer, want).is_some_and(|c| c.worst <= tol)
}

fn transpose(values: &[f64], (r, c): (usize, usize)) -> Vec<f64> {
    (0..c)
        .flat_map(|j| (0..r).map(move |i| values[i * c + j]))
        .collect()
}

/// The upper-left 3×3 block of a 4×4 matrix given in reading order.
fn block3(v: &[f64]) -> Vec<f64> {
    (0..3)
        .flat_map(|i| (0..3).map(move |j| v[i * 4 + j]))
        .collect()
}

fn result_of(d: &Derivation, which: &Option<Which>) -> Result<Value, FieldError> {
    let found = match which {
        Some(w) => d.results.iter().find(|r| w.is(r)),
        None => d.results.first(),
    };
    let field = match which {
        Some(Which::Label(_)) => "label",
        _ => "key",
    };
    found
        .map(|n| n.value.clone())
        .ok_or_else(|| FieldError::new(field, "There is no such result to check against"))
}

fn flipped_unit(o: &Options) -> (Options, Sentence) {
    let mut f = *o;
    let text = match o.angle_unit {
        AngleUnit::Deg => {
            f.angle_unit = AngleUnit::Rad;
            Sentence::from("the angles (in degrees) were read as radians")
        }
        AngleUnit::Rad => {
            f.angle_unit = AngleUnit::Deg;
            Sentence::from("the angles (in radians) were read as degrees")
        }
    };
    (f, text)
}

/// Candidate results of likely mistakes for a transformation request.
fn transform_mistakes(
    req: &Request,
    want: &[f64],
    shape: (usize, usize),
) -> Vec<(Sentence, Vec<f64>)> {
    let mut out = Vec::new();
    let main = |r: &Request| {
        operation::compute(r)
            .ok()
            .and_then(|d| d.results.first().map(|n| numbers(&n.value).0))
    };
    if shape == (3, 3) {
        out.push((
            "The matrix is transposed: that is the inverse rotation (R⁻¹ = Rᵀ)".into(),
            transpose(want, shape),
        ));
    }
    if shape == (4, 4) {
        let mut rot_t = want.to_vec();
        for i in 0..3 {
            for j in 0..3 {
                rot_t[i * 4 + j] = want[j * 4 + i];
            }
        }
        out.push((
            "The rotation part is transposed: that is the inverse rotation (R⁻¹ = Rᵀ)".into(),
            rot_t,
        ));
        out.push(("The whole matrix is transposed: that is the row-vector convention (p′ = p·M, translation in the bottom row); this course uses column vectors, p′ = M·p".into(), transpose(want, shape)));
    }
    let (o, text) = flipped_unit(&req.options);
    if let Some(v) = main(&Request {
        options: o,
        ..req.clone()
    }) {
        out.push((say!("It looks as if {0}", text), v));
    }
    if let Some(v) = main(&Request {
        operation: req.operation.negated(),
        ..req.clone()
    }) {
        out.push(("The sign of the angle is reversed (a clockwise turn): positive angles turn counter-clockwise seen from the tip of the axis".into(), v));
    }
    for mistake in req.operation.mistakes(req.options.angle_unit) {
        match mistake {
            Mistake::Request(why, operation) => {
                if let Some(v) = main(&Request {
                    operation,
                    ..req.clone()
                }) {
                    out.push((why, v));
                }
            }
            Mistake::Matrix(why, m) => out.push((
                why,
                crate::base::matrix::rows(&m)
                    .iter()
                    .flatten()
                    .copied()
                    .collect(),
            )),
        }
    }
    out
}

/// A quaternion's numbers in the order a result shows them (`order` of [`Value::Quaternion`]).
fn in_order(q: DQuat, order: &str) -> Vec<f64> {
    crate::steps::in_order(q, order == "wxyz").to_vec()
}

/// Candidate results of likely mistakes for a quaternion-half request.
fn rotation_mistakes(req: &RotationRequest, value: &Value) -> Vec<(Sentence, Vec<f64>)> {
    let mut out = Vec::new();
    let (want, shape) = numbers(value);
    match value {
        Value::Matrix { .. } if shape == (3, 3) => {
            out.push((
                "The matrix is transposed: that is the inverse rotation (R⁻¹ = Rᵀ)".into(),
                transpose(&want, shape),
            ));
        }
        Value::Quaternion { xyzw, order, .. } => {
            let q = DQuat::from_array(*xyzw);
            let c = quaternion::conjugate(q);
            out.push((
                "That is the conjugate q*: the inverse rotation".into(),
                in_order(c, order),
            ));
            out.push((
                "That is −q*: the inverse rotation".into(),
                in_order(-c, order),
            ));
            // The full angle where the half angle belongs: (a·sin θ, cos θ) instead of
            // (a·sin θ/2, cos θ/2), that is, the quaternion of twice the turn.
            let full = quaternion::hamilton(q, q);
            for v in [full, -full] {
                out.push((
                    "That uses the full angle θ where the half angle θ/2 belongs: q = [a·sin(θ/2), cos(θ/2)]".into(),
                    in_order(v, order),
                ));
            }
        }
        _ => {}
    }
    out.extend(req.operation.mistakes(value, req.options.angle_unit));
    let (o, text) = flipped_unit(&req.options);
    if let Ok(d) = operation::compute_rotation(&RotationRequest {
        options: o,
        ..req.clone()
    }) {
        if let Some(n) = d.results.iter().find(|n| {
            std::mem::discriminant(&n.value) == std::mem::discriminant(value)
                && numbers(&n.value).1 == shape
        }) {
            out.push((say!("It looks as if {0}", text), numbers(&n.value).0));
        }
    }
    out
}

/// Candidate results of likely mistakes at the interpolation panel: the conjugate of a
/// quaternion, and another method's result than the one asked for (LERP's for SLERP's …), read
/// from the derivation already computed.
fn interpolation_mistakes(
    d: &Derivation,
    which: &Option<Which>,
    value: &Value,
) -> Vec<(Sentence, Vec<f64>)> {
    let mut out = Vec::new();
    if let Value::Quaternion { xyzw, order, .. } = value {
        let c = quaternion::conjugate(DQuat::from_array(*xyzw));
        out.push((
            "That is the conjugate q*: the inverse rotation".into(),
            in_order(c, order),
        ));
    }
    let (_, shape) = numbers(value);
    for r in &d.results {
        if which.as_ref().is_some_and(|w| w.is(r)) || numbers(&r.value).1 != shape {
            continue;
        }
        out.push((
            say!(
                "That is {0}, another method than the one asked for",
                result_name(r)
            ),
            numbers(&r.value).0,
        ));
    }
    out
}

fn verdict(kind: Kind, message: impl Into<Sentence>, format: Detected) -> Verdict {
    Verdict {
        kind,
        message: message.into(),
        format: format.name().into(),
    }
}

/// Checks an answer.
///
/// # Errors
/// The computation itself fails (its own field error), the answer cannot be read (field
/// `answer`), or the label names no result.
pub fn check(req: &CheckRequest) -> Result<Verdict, FieldError> {
    let (d, which, answer, unit) = match req {
        CheckRequest::Transform {
            request,
            which,
            answer,
        } => (
            operation::compute(request)?,
            which,
            answer,
            request.options.angle_unit,
        ),
        CheckRequest::Rotation {
            request,
            which,
            answer,
        } => (
            operation::compute_rotation(request)?,
            which,
            answer,
            request.options.angle_unit,
        ),
        CheckRequest::Interpolation {
            request,
            which,
            answer,
        } => (
            operation::compute_interpolation(request)?.derivation,
            which,
            answer,
            request.options.angle_unit,
        ),
    };
    let pasted = paste::parse(answer, unit).map_err(|e| FieldError::new("answer", e.message))?;
    // A panel with many results (convert: q, R, axis, angle, rotation vector, Euler angles;
    // decompose: M, t, R, a, θ, H, s): with no label, the answer is checked against each result
    // of its size and the best verdict wins. The usual mistakes (each a recomputation of the
    // request) are only tried once no result is right.
    if which.is_none() && d.results.len() > 1 {
        let n = pasted.flat().len();
        let sized: Vec<_> = d
            .results
            .iter()
            .filter(|r| {
                let (v, _) = numbers(&r.value);
                v.len() == n || (n == 9 && v.len() == 16)
            })
            .collect();
        let named = |r: &crate::steps::Named, v: Verdict| Verdict {
            message: say!("{0} (compared with {1})", v.message, result_name(r)),
            ..v
        };
        let mut first_wrong = None;
        let mut best: Option<(u8, Verdict)> = None;
        for r in &sized {
            let v = named(r, judge(req, &d, &r.value, &pasted, answer, false)?);
            let rank = match v.kind {
                Kind::Correct => 0,
                Kind::Rounded => 1,
                Kind::Equivalent => 2,
                _ => {
                    first_wrong.get_or_insert(v);
                    continue;
                }
            };
            if best.as_ref().is_none_or(|(b, _)| rank < *b) {
                best = Some((rank, v));
            }
        }
        if let Some((_, v)) = best {
            return Ok(v);
        }
        for r in &sized {
            let v = judge(req, &d, &r.value, &pasted, answer, true)?;
            if v.kind == Kind::Mistake {
                return Ok(named(r, v));
            }
        }
        if let Some(v) = first_wrong {
            return Ok(v);
        }
    }
    let value = result_of(&d, which)?;
    judge(req, &d, &value, &pasted, answer, true)
}

/// A result's name for the student, by its key.
fn result_name(r: &crate::steps::Named) -> Sentence {
    match r.key.as_str() {
        "quaternion" | "align" => "the quaternion q".into(),
        "rotation" if r.label == "R" => "the rotation matrix R".into(),
        "axis" => "the axis a".into(),
        "translation" => "the translation t".into(),
        "shear" => "the shear H".into(),
        "scale" => "the scale factors s".into(),
        "matrix" if r.label == "M" => "the matrix M".into(),
        "angle" => "the angle θ".into(),
        "rotation_vector" => "the rotation vector r".into(),
        "q.lerp" => "LERP's q".into(),
        "q.slerp" => "SLERP's q".into(),
        "q.squad" => "SQUAD's q".into(),
        "euler.lerp" => "LERP's Euler angles".into(),
        "euler.slerp" => "SLERP's Euler angles".into(),
        "euler.squad" => "SQUAD's Euler angles".into(),
        "euler" => "the Euler angles".into(),
        _ => say!("the result {0}", r.label.as_str()),
    }
}

/// The verdict on a pasted answer against one result; the usual mistakes are tried only with
/// `mistakes` (they recompute the request).
impl CheckRequest {
    fn options(&self) -> &Options {
        match self {
            CheckRequest::Transform { request, .. } => &request.options,
            CheckRequest::Rotation { request, .. } => &request.options,
            CheckRequest::Interpolation { request, .. } => &request.options,
        }
    }
}

fn judge(
    req: &CheckRequest,
    d: &Derivation,
    value: &Value,
    pasted: &paste::Pasted,
    answer: &str,
    mistakes: bool,
) -> Result<Verdict, FieldError> {
    let (want, shape) = numbers(value);
    let got = pasted.flat();
    let dec = decimals(answer);
    let f = pasted.format;
    // A 3×3 answer to a 4×4 rotation (no translation): compare the rotation part.
    let (want, shape) =
        if shape == (4, 4) && got.len() == 9 && want[3] == 0.0 && want[7] == 0.0 && want[11] == 0.0
        {
            (block3(&want), (3, 3))
        } else {
            (want, shape)
        };
    if got.len() != want.len() {
        return Ok(verdict(
            Kind::Wrong,
            say!("The answer has {0} numbers but the result has {1} ({2}×{3}): check that the whole result is pasted", got.len(), want.len(), shape.0, shape.1),
            f,
        ));
    }
    if matches(&got, &want, None) {
        return Ok(verdict(Kind::Correct, "Correct.", f));
    }
    if let Some(dd) = dec {
        if matches(&got, &want, Some(dd)) {
            return Ok(verdict(
                Kind::Rounded,
                say!("Correct up to rounding to {0} decimals.", dd as usize),
                f,
            ));
        }
    }
    if let Value::Quaternion { xyzw, order, .. } = value {
        let neg: Vec<f64> = want.iter().map(|c| -c).collect();
        if matches(&got, &neg, dec) {
            return Ok(verdict(
                Kind::Equivalent,
                "Correct as −q: q and −q are the same rotation.",
                f,
            ));
        }
        // The other order: the one scipy (scalar last by default) or a textbook (w first) uses.
        let wxyz = order == "wxyz";
        let other = crate::steps::in_order(DQuat::from_array(*xyzw), !wxyz);
        let message: Sentence = if wxyz {
            "Correct, written w last (x, y, z, w); the order switch says w, x, y, z here, so write w first.".into()
        } else {
            "Correct, written w first (w, x, y, z); here quaternions are x, y, z, w unless the order switch says otherwise.".into()
        };
        if matches(&got, &other, dec) || matches(&got, &other.map(|c| -c), dec) {
            return Ok(verdict(Kind::Equivalent, message, f));
        }
    }
    if let (
        Value::Vector { .. },
        CheckRequest::Rotation { .. } | CheckRequest::Interpolation { .. },
    ) = (value, req)
    {
        // Euler angles may differ by whole turns.
        let wrapped: Vec<f64> = got
            .iter()
            .zip(&want)
            .map(|(g, w)| {
                let turn = if req.options().angle_unit == AngleUnit::Deg {
                    360.0
                } else {
                    std::f64::consts::TAU
                };
                g - ((g - w) / turn).round() * turn
            })
            .collect();
        if matches(&wrapped, &want, dec) {
            return Ok(verdict(
                Kind::Equivalent,
                "Correct up to whole turns (angles differing by 360° are the same).",
                f,
            ));
        }
    }
    let candidates = match req {
        _ if !mistakes => Vec::new(),
        CheckRequest::Transform { request, .. } => transform_mistakes(request, &want, shape),
        CheckRequest::Rotation { request, .. } => rotation_mistakes(request, value),
        CheckRequest::Interpolation { which, .. } => interpolation_mistakes(d, which, value),
    };
    for (why, v) in candidates {
        let v = if v.len() == 16 && want.len() == 9 {
            block3(&v)
        } else {
            v
        };
        if matches(&got, &v, dec) {
            return Ok(verdict(Kind::Mistake, say!("Not quite. {0}.", why), f));
        }
    }
    let c = compare(&got, &want).unwrap_or(Compare {
        worst: f64::NAN,
        at: 0,
    });
    let place = if shape.1 > 1 {
        say!(
            "row {0}, column {1}",
            c.at / shape.1 + 1,
            c.at % shape.1 + 1
        )
    } else {
        say!("entry {0}", c.at + 1)
    };
    Ok(verdict(
        Kind::Wrong,
        say!(
            "Not correct: the largest difference is {0} at {1} (expected {2}, got {3}), and it matches none of the usual mistakes.",
            // At the request's precision (and exact where the expected value is).
            req.options().display().text_nonzero(c.worst),
            place,
            req.options().display().text(want[c.at]),
            req.options().display().text(got[c.at])
        ),
        f,
    ))
}
