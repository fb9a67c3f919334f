//! The only `#[wasm_bindgen]` file: thin wrappers that convert between JavaScript values and the
//! core's types, nothing else. Every export returns a `Result`, so bad input reaches the page as a
//! `{ field, message }` object and never as a panic.
//!
//! With the default feature `extra` it exports everything (the batch API, tests, the page's
//! second module); without it, it is a lean build, a menu group's first load (crate/Cargo.toml's
//! features tell the design once).

use crate::base::json::{FromJson, ToJson};
use wasm_bindgen::prelude::*;

use crate::messages::errors::FieldError;
use crate::operation;
#[cfg(any(feature = "compute", feature = "compute-rotation"))]
use crate::steps::Derivation;

/// A request from the page's object: stringified by the engine (`JSON.stringify`, one call) and
/// read by the core's own reader (base::json), with no deserialiser per request type.
fn request<T: FromJson>(value: JsValue) -> Result<T, JsValue> {
    let text = js_sys::JSON::stringify(&value)
        .ok()
        .and_then(|s| s.as_string())
        .unwrap_or_default();
    crate::messages::errors::read(&text).map_err(|e| to_js(&e))
}

/// An answer as the page's object: written as JSON text by the core (base::json::ToJson) and
/// parsed by the engine (`JSON.parse`, one call), instead of one call per property.
fn to_js<T: ToJson + ?Sized>(value: &T) -> JsValue {
    // The core writes valid JSON (crate/tests/json.rs reads every answer back); if the engine
    // ever refused it, the page gets the engine's error instead of a panic.
    js_sys::JSON::parse(&value.to_json()).unwrap_or_else(|e| e)
}

fn respond<T: ToJson>(result: Result<T, FieldError>) -> Result<JsValue, JsValue> {
    result.map(|v| to_js(&v)).map_err(|e| to_js(&e))
}

/// An argument of an exported function as the core's reader sees a JSON value (a string, a
/// number, NaN included, a boolean; undefined and null as missing), so that it is checked and
/// named as a request's fields are.
#[cfg(feature = "extra")]
fn argument<T: FromJson>(name: &str, v: &JsValue) -> Result<T, JsValue> {
    use crate::base::json::Json;
    let json = if let Some(s) = v.as_string() {
        Json::Text(s)
    } else if let Some(x) = v.as_f64() {
        Json::Number(x)
    } else if let Some(b) = v.as_bool() {
        Json::Bool(b)
    } else if v.is_undefined() || v.is_null() {
        Json::Null
    } else if js_sys::Array::is_array(v) {
        Json::List(Vec::new())
    } else {
        Json::Object(Vec::new(), Default::default())
    };
    crate::messages::errors::argument(name, &json).map_err(|e| to_js(&e))
}

/// A whole-number argument from `min` to `max`: NaN, fractions and numbers outside refused,
/// never wrapped or truncated as a plain `u32` argument would be.
#[cfg(feature = "extra")]
fn whole_argument(name: &str, v: &JsValue, min: u64, max: u64) -> Result<u64, JsValue> {
    let x: f64 = argument(name, v)?;
    crate::base::json::whole_number(x, min, max).map_err(|e| {
        to_js(&FieldError::new(
            name,
            crate::say!(
                "The request does not fit the API: {0}",
                crate::base::json::at(name, e)
            ),
        ))
    })
}

/// Computes one request of the transformation half: `{ operation: { op, ...fields } (op first), options?,
/// points? }` (see `operation::Request`; angles in `options.angle_unit`, degrees by default).
/// Returns the whole derivation, or throws `{ field, message }`.
#[cfg(feature = "compute")]
#[wasm_bindgen]
pub fn compute(req: JsValue) -> Result<JsValue, JsValue> {
    respond(operation::compute(&request::<operation::Request>(req)?).map(Derivation::draw))
}

/// Computes one request of the quaternion half: `{ operation: { op: "convert" | "algebra", … },
/// options? }` (see `operation::RotationRequest`). Returns the derivation, or throws
/// `{ field, message }`.
#[cfg(feature = "compute-rotation")]
#[wasm_bindgen(js_name = computeRotation)]
pub fn compute_rotation(req: JsValue) -> Result<JsValue, JsValue> {
    respond(
        operation::compute_rotation(&request::<operation::RotationRequest>(req)?)
            .map(Derivation::draw),
    )
}

#[cfg(feature = "interpolate")]
/// Interpolates keyframes: `{ operation: { keys, t, shortest?, sequence?, samples? }, options? }`
/// (see `interpolation::InterpolateRequest`). Returns `{ derivation, curves }`, or throws
/// `{ field, message }`.
#[wasm_bindgen]
pub fn interpolate(req: JsValue) -> Result<JsValue, JsValue> {
    respond(
        operation::compute_interpolation(&request::<operation::InterpolationRequest>(req)?).map(
            |mut i| {
                i.derivation = i.derivation.draw();
                i
            },
        ),
    )
}

#[cfg(feature = "extra")]
/// The batch sampler: one call fills wasm memory with n samples; JavaScript reads them through
/// `new Float64Array(memory.buffer, sampler.quatsPtr, 4 * sampler.count)` (and `speedPtr`,
/// `count`), created after the call.
#[wasm_bindgen]
pub struct Sampler {
    inner: crate::rotations::interpolation::Samples,
}

#[cfg(feature = "extra")]
#[wasm_bindgen]
impl Sampler {
    #[wasm_bindgen(constructor)]
    pub fn new() -> Sampler {
        Sampler {
            inner: crate::rotations::interpolation::Samples::default(),
        }
    }

    /// `keys`: x, y, z, w per keyframe; `method`: "lerp" | "slerp" | "squad"; `n`: a whole
    /// number of samples; `shortest` and `speed` booleans (`speed`: also write the angular
    /// speed of each sample, radians per unit t, at `speedPtr`).
    pub fn sample(
        &mut self,
        keys: &[f64],
        method: JsValue,
        n: JsValue,
        shortest: JsValue,
        speed: JsValue,
    ) -> Result<(), JsValue> {
        self.sample_at_times(keys, &[], method, n, shortest, speed)
    }

    /// As `sample`, with keyframe i at `times[i]` (increasing, one per keyframe; scipy's
    /// `Slerp(times, rotations)`): n samples evenly spaced in time from the first key time to
    /// the last; the speed is in radians per unit time.
    #[wasm_bindgen(js_name = sampleAtTimes)]
    pub fn sample_at_times(
        &mut self,
        keys: &[f64],
        times: &[f64],
        method: JsValue,
        n: JsValue,
        shortest: JsValue,
        speed: JsValue,
    ) -> Result<(), JsValue> {
        use crate::rotations::interpolation::MAX_SAMPLES;
        let method: String = argument("method", &method)?;
        let n = whole_argument("n", &n, 1, MAX_SAMPLES as u64)? as usize;
        let shortest: bool = argument("shortest", &shortest)?;
        let speed: bool = argument("speed", &speed)?;
        self.inner
            .sample_at_times(keys, times, &method, n, shortest, speed)
            .map_err(|e| to_js(&e))
    }

    #[wasm_bindgen(getter, js_name = quatsPtr)]
    pub fn quats_ptr(&self) -> *const f64 {
        self.inner.quats.as_ptr()
    }

    #[wasm_bindgen(getter, js_name = speedPtr)]
    pub fn speed_ptr(&self) -> *const f64 {
        self.inner.speed.as_ptr()
    }

    #[wasm_bindgen(getter)]
    pub fn count(&self) -> usize {
        self.inner.quats.len() / 4
    }
}

#[cfg(feature = "extra")]
impl Default for Sampler {
    fn default() -> Self {
        Sampler::new()
    }
}

#[cfg(feature = "extra")]
/// A batch of points (or directions) in wasm memory, transformed in place: JavaScript writes
/// x, y, z per point into `new Float64Array(memory.buffer, batch.ptr, 3 * n)` after
/// `resize(n)`, then calls one of the transforms with the 16 entries of M row by row. See
/// [`crate::transformations::points`] for what each computes.
#[wasm_bindgen]
pub struct PointBatch {
    xyz: Vec<f64>,
    /// One byte per point after `transform`: 1 where w′ = 0 (the point went to infinity).
    status: Vec<u8>,
}

#[cfg(feature = "extra")]
fn matrix_arg(m: &[f64]) -> Result<glam::DMat4, JsValue> {
    let rows = crate::text::input::rows_from_slice(m).map_err(|e| to_js(&e))?;
    Ok(crate::base::matrix::from_rows(&rows))
}

#[cfg(feature = "extra")]
#[wasm_bindgen]
impl PointBatch {
    #[wasm_bindgen(constructor)]
    pub fn new() -> PointBatch {
        PointBatch {
            xyz: Vec::new(),
            status: Vec::new(),
        }
    }

    /// Makes room for n points (a whole number, at most 2·10⁷); returns the pointer to their 3n
    /// numbers.
    pub fn resize(&mut self, n: JsValue) -> Result<*mut f64, JsValue> {
        let n = whole_argument("n", &n, 0, 20_000_000)? as usize;
        self.xyz.resize(3 * n, 0.0);
        self.status.resize(n, 0);
        Ok(self.xyz.as_mut_ptr())
    }

    #[wasm_bindgen(getter)]
    pub fn ptr(&mut self) -> *mut f64 {
        self.xyz.as_mut_ptr()
    }

    /// The n status bytes of the last `transform` (`new Uint8Array(memory.buffer, statusPtr, n)`).
    #[wasm_bindgen(getter, js_name = statusPtr)]
    pub fn status_ptr(&mut self) -> *mut u8 {
        self.status.as_mut_ptr()
    }

    /// Applies any 4×4 M (16 numbers, row by row as on paper) to every point at w = 1 and
    /// divides by w′. Returns how many points went to infinity (w′ = 0): they are NaN and
    /// marked 1 in the status bytes.
    pub fn transform(&mut self, m: &[f64]) -> Result<u32, JsValue> {
        let m = matrix_arg(m)?;
        Ok(
            crate::transformations::points::transform_points(&m, &mut self.xyz, &mut self.status)
                as u32,
        )
    }

    /// The fast path for an affine M (bottom row 0 0 0 1, checked; a projective M throws).
    #[wasm_bindgen(js_name = transformAffine)]
    pub fn transform_affine(&mut self, m: &[f64]) -> Result<(), JsValue> {
        let m = matrix_arg(m)?;
        crate::transformations::points::transform_points_affine(&m, &mut self.xyz)
            .map_err(|e| to_js(&e))
    }

    /// Directions (w = 0) through an affine M: no translation (a projective M throws).
    #[wasm_bindgen(js_name = transformDirections)]
    pub fn transform_directions(&mut self, m: &[f64]) -> Result<(), JsValue> {
        let m = matrix_arg(m)?;
        crate::transformations::points::transform_directions(&m, &mut self.xyz)
            .map_err(|e| to_js(&e))
    }
}

#[cfg(feature = "extra")]
impl Default for PointBatch {
    fn default() -> Self {
        PointBatch::new()
    }
}

#[cfg(feature = "extra")]
/// Checks a student's answer: `{ half: "transform" | "rotation", request, label?, answer }`.
/// Returns `{ kind, message, format }`, or throws `{ field, message }`.
#[wasm_bindgen(js_name = checkAnswer)]
pub fn check_answer(req: JsValue) -> Result<JsValue, JsValue> {
    respond(crate::checker::check(&request::<
        crate::checker::CheckRequest,
    >(req)?))
}

#[cfg(feature = "extra")]
/// A result in a copy format: `{ rows: number[][], format, numbers?: "full" | "rounded" |
/// "exact", precision? }` (a vector as rows of one entry, a quaternion as one row).
#[wasm_bindgen(js_name = exportValue)]
pub fn export_value(req: JsValue) -> Result<JsValue, JsValue> {
    struct Export {
        rows: Vec<Vec<f64>>,
        format: crate::export::Format,
        numbers: crate::export::Numbers,
        precision: Option<u32>,
    }
    impl FromJson for Export {
        fn from_json(v: &crate::base::json::Json) -> Result<Self, String> {
            let o = v.object()?;
            Ok(Export {
                rows: o.get("rows")?,
                format: o.get("format")?,
                numbers: o.or_default("numbers")?,
                precision: operation::Options::read_precision(o)?,
            })
        }
    }
    let e: Export = request(req)?;
    if e.rows.is_empty()
        || e.rows.len() > 64
        || e.rows
            .iter()
            .any(|r| r.len() != e.rows[0].len() || r.len() > 64)
    {
        return Err(to_js(&FieldError::new(
            "rows",
            "A value to export is a non-empty rectangular grid of at most 64×64 numbers",
        )));
    }
    Ok(JsValue::from_str(&crate::export::grid(
        &e.rows,
        e.format,
        e.numbers,
        e.precision
            .unwrap_or(crate::base::format::DEFAULT_PRECISION),
    )))
}

#[cfg(feature = "extra")]
/// Code reproducing a rotation: `{ quaternion: [x, y, z, w] }` or `{ euler: { sequence,
/// degrees: [θ₁, θ₂, θ₃] } }`. Returns `{ scipy, glam, threejs }`.
#[wasm_bindgen]
pub fn snippets(req: JsValue) -> Result<JsValue, JsValue> {
    enum From {
        Quaternion([f64; 4]),
        Euler { sequence: String, degrees: [f64; 3] },
    }
    /// `{ quaternion: [x, y, z, w] }` or `{ euler: { sequence, degrees } }`.
    impl FromJson for From {
        fn from_json(v: &crate::base::json::Json) -> Result<Self, String> {
            let o = v.object()?;
            if let Some(q) = o.opt("quaternion")? {
                return Ok(From::Quaternion(q));
            }
            match o.field("euler") {
                Some(e) => Ok(From::Euler {
                    sequence: e.get("sequence")?,
                    degrees: e.get("degrees")?,
                }),
                None => Err(String::from("expected `quaternion` or `euler`")),
            }
        }
    }
    match request::<From>(req)? {
        From::Quaternion(q) => respond(crate::export::quaternion_snippets(q)),
        From::Euler { sequence, degrees } => respond(
            crate::rotations::euler::Sequence::parse("sequence", &sequence)
                .map(|s| crate::export::euler_snippets(s, degrees)),
        ),
    }
}

#[cfg(feature = "extra")]
/// A practice exercise: `panel` (an id of `exercises::PANELS`), `level` 1 to 3, `seed` (a whole
/// number from 0 to 2³² − 1), angles in `angle_unit` ("deg" | "rad"), quaternion rows in
/// `quat_order` ("xyzw" | "wxyz"). Returns `{ panel, level, seed, state, statement, answer,
/// shown }` (`state` the panel state as JSON), or throws `{ field, message }`.
#[wasm_bindgen]
pub fn practice(
    panel: JsValue,
    level: JsValue,
    seed: JsValue,
    angle_unit: JsValue,
    quat_order: JsValue,
) -> Result<JsValue, JsValue> {
    let panel: String = argument("panel", &panel)?;
    let level = whole_argument("level", &level, 1, crate::practice::LEVELS.into())? as u8;
    let seed = whole_argument("seed", &seed, 0, u32::MAX.into())? as u32;
    let unit = argument("angle_unit", &angle_unit)?;
    let order: operation::QuatOrder = argument("quat_order", &quat_order)?;
    respond(crate::exercises::exercise(
        &panel,
        level,
        seed,
        unit,
        order == operation::QuatOrder::Wxyz,
    ))
}

/// Reads a pasted matrix, vector or quaternion in any supported format, with angles in
/// `angle_unit` ("deg" | "rad", as the options bar): returns `{ rows, format }`, or throws
/// `{ field: "paste", message }`.
///
/// In the second module only: the page fetches it on a first paste, if it has not come yet
/// (the paste reader is 7.9 KB gzip of a lean build).
#[cfg(feature = "extra")]
#[wasm_bindgen(js_name = parsePaste)]
pub fn parse_paste(text: JsValue, angle_unit: JsValue) -> Result<JsValue, JsValue> {
    let text: String = argument("text", &text)?;
    let unit = argument("angle_unit", &angle_unit)?;
    respond(crate::text::paste::parse(&text, unit).map_err(|e| FieldError::new("paste", e.message)))
}

#[cfg(feature = "extra")]
/// The derivation as a LaTeX document or Markdown, or one step of it: `half` is "transform",
/// "rotation" or "interpolation" and `req` the request the panel computes (read by the same code
/// as `compute`, `computeRotation` and `interpolate`); `kind` "latex" | "markdown"; `given`
/// `[{ label, text, field? }]`; `step` from 0, or undefined for the whole document. Returns the
/// text, or throws `{ field, message }`.
#[wasm_bindgen(js_name = copyDerivation)]
pub fn copy_derivation(
    half: JsValue,
    req: JsValue,
    kind: JsValue,
    title: JsValue,
    given: JsValue,
    step: JsValue,
    catalogue: JsValue,
) -> Result<String, JsValue> {
    let step = match step.is_undefined() || step.is_null() {
        true => None,
        false => Some(whole_argument("step", &step, 0, u32::MAX.into())? as usize),
    };
    use crate::document::{self, Computation};
    let half: String = argument("half", &half)?;
    let kind: String = argument("kind", &kind)?;
    let title: String = argument("title", &title)?;
    let c = match half.as_str() {
        "transform" => Computation::Transform(request(req)?),
        "rotation" => Computation::Rotation(request(req)?),
        "interpolation" => Computation::Interpolation(request(req)?),
        _ => {
            return Err(to_js(&FieldError::new(
                "half",
                "The half is transform, rotation or interpolation",
            )))
        }
    };
    let kind = document::Kind::parse(&kind).map_err(|e| to_js(&e))?;
    let given: Vec<document::Given> = request(given)?;
    // The language's templates (the page's Korean catalogue), or null for English.
    let catalogue: Option<crate::messages::sentence::Catalogue> = request(catalogue)?;
    document::copy(&c, kind, &title, &given, step, catalogue.as_ref()).map_err(|e| to_js(&e))
}
