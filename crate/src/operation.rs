//! One request, one derivation: the page sends an [`Operation`] with its [`Options`] and the points
//! to transform, and gets back the whole [`Derivation`] (one wasm call per edit).
//!
//! Every operation yields a 4×4 matrix (a [`Built`]), so any of them can stand in a chain, be
//! inverted or be decomposed.

use crate::base::format::DEFAULT_PRECISION;
use crate::base::json::{at, whole_number, FromJson, Json};
use crate::base::matrix::rows;
use crate::base::units::AngleUnit;
pub use crate::context::{Built, Settings, Transformation};
use crate::messages::errors::FieldError;
use crate::rotations::interpolation;
/// The two halves' registries (transformations/mod.rs, rotations/mod.rs).
pub use crate::rotations::{RotationOperation, ROTATION_VARIANTS};
use crate::steps::{Builder, Derivation};
use crate::transformations::points;
pub use crate::transformations::{Operation, VARIANTS};

/// The order quaternions are shown in.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum QuatOrder {
    /// The lecture's and glam's x, y, z, w.
    #[default]
    Xyzw,
    /// scipy's scalar-first and many textbooks' w, x, y, z.
    Wxyz,
}

crate::json_names!(QuatOrder { "xyzw" => QuatOrder::Xyzw, "wxyz" => QuatOrder::Wxyz });

/// Display options.
#[derive(Clone, Copy, Debug, Default)]
pub struct Options {
    pub precision: Option<u32>,
    pub angle_unit: AngleUnit,
    pub quat_order: QuatOrder,
    /// Show exact forms (√3/2) where a value is exact to within 1e-12.
    pub exact: bool,
}

impl FromJson for Options {
    fn from_json(v: &Json) -> Result<Self, String> {
        let o = v.object()?;
        Ok(Options {
            precision: Options::read_precision(o)?,
            angle_unit: o.or_default("angle_unit")?,
            quat_order: o.or_default("quat_order")?,
            exact: o.or_default("exact")?,
        })
    }
}

impl Options {
    /// The optional field `precision` of `o`: a whole number of decimals from 1 to
    /// [`MAX_PRECISION`](crate::base::format::MAX_PRECISION), refused outside (never clamped).
    ///
    /// # Errors
    /// A precision that is not such a number.
    pub fn read_precision(o: &Json) -> Result<Option<u32>, String> {
        o.opt::<f64>("precision")?
            .map(|x| {
                whole_number(x, 1, crate::base::format::MAX_PRECISION.into())
                    .map(|p| p as u32)
                    .map_err(|e| at("precision", e))
            })
            .transpose()
    }

    /// The request's settings, with fresh readings (one per request), and no exact values yet
    /// (those of the request before are forgotten).
    fn settings(&self) -> Settings {
        crate::base::surd::forget();
        Settings {
            unit: self.angle_unit,
            display: self.display(),
            readings: Default::default(),
        }
    }

    /// How this request's numbers are shown (its precision and exact mode), for text built
    /// outside a derivation (the checker's verdicts).
    pub fn display(&self) -> crate::base::format::Display {
        crate::base::format::Display {
            precision: self.precision.unwrap_or(DEFAULT_PRECISION),
            exact: self.exact,
        }
    }

    fn builder(&self, operation: &str) -> Builder {
        Builder::new(operation, self.display()).with_wxyz(self.quat_order == QuatOrder::Wxyz)
    }
}

/// What the quaternion panels send on every edit.
#[derive(Clone, Debug)]
pub struct RotationRequest {
    pub operation: RotationOperation,
    pub options: Options,
}

impl FromJson for RotationRequest {
    fn from_json(v: &Json) -> Result<Self, String> {
        let o = v.object()?;
        Ok(RotationRequest {
            operation: o.get("operation")?,
            options: o.or_default("options")?,
        })
    }
}

/// What the interpolation panel sends on every edit.
#[derive(Clone, Debug)]
pub struct InterpolationRequest {
    pub operation: interpolation::InterpolateRequest,
    pub options: Options,
}

impl FromJson for InterpolationRequest {
    fn from_json(v: &Json) -> Result<Self, String> {
        let o = v.object()?;
        Ok(InterpolationRequest {
            operation: o.get("operation")?,
            options: o.or_default("options")?,
        })
    }
}

/// The interpolation at the chosen t with its steps, and the plotted curves.
///
/// # Errors
/// The first bad field (`keys.1.q.w`, `t`, `sequence`, …).
pub fn compute_interpolation(
    req: &InterpolationRequest,
) -> Result<interpolation::Interpolation, FieldError> {
    let s = req.options.settings();
    let mut b = req.options.builder("interpolate");
    let curves = interpolation::interpolate(&req.operation, &s, &mut b)?;
    rotation_conventions(&mut b, &req.options);
    Ok(interpolation::Interpolation {
        derivation: with_readings(finite(b.finish())?, &s),
        curves,
    })
}

/// The derivation with the readings of its fields' expressions (see [`crate::text::input::Reading`]).
fn with_readings(mut d: Derivation, s: &Settings) -> Derivation {
    d.readings = s.readings.take(s.display.precision);
    d
}

/// The panel-level error for a result that overflowed: no single field is to blame.
fn overflow(what: &'static str) -> FieldError {
    FieldError::new(
        "result",
        crate::say!("{0} is too large for a 64-bit number (a value overflowed to infinity): use smaller values", crate::messages::sentence::Sentence::from(what)),
    )
}

/// The derivation if every number in it is finite, else the overflow error (never ∞ or NaN on
/// the page).
fn finite(d: Derivation) -> Result<Derivation, FieldError> {
    if d.is_finite() {
        Ok(d)
    } else {
        Err(overflow("A value of the result"))
    }
}

fn rotation_conventions(b: &mut Builder, o: &Options) {
    b.convention(match o.angle_unit {
        AngleUnit::Deg => "Angles typed and shown in degrees; radians inside.",
        AngleUnit::Rad => "Angles typed and shown in radians.",
    });
    b.convention(match o.quat_order {
        QuatOrder::Xyzw => "Quaternions shown x, y, z, w (q = xi + yj + zk + w), as in the lecture and glam.",
        QuatOrder::Wxyz => "Quaternions shown w, x, y, z (scalar first), as in scipy's scalar_first and many textbooks.",
    });
    b.convention("Hamilton's product (ij = k); the lecture's qq′ is Hamilton's q′·q.");
    b.convention("Euler names as scipy: uppercase intrinsic (moving axes), lowercase extrinsic; ZYX = glam EulerRot::ZYX = three.js 'ZYX'.");
}

/// Computes a rotation-representation request with its steps.
///
/// # Errors
/// The first bad field (`q.w`, `axis.x`, `rows`, `to_sequence`, …).
pub fn compute_rotation(req: &RotationRequest) -> Result<Derivation, FieldError> {
    let s = req.options.settings();
    let mut b = req.options.builder(req.operation.name());
    req.operation.derive(&s, &mut b)?;
    rotation_conventions(&mut b, &req.options);
    finite(b.finish()).map(|d| with_readings(d, &s))
}

/// What the page sends on every edit.
#[derive(Clone, Debug)]
pub struct Request {
    pub operation: Operation,
    pub options: Options,
    /// Points to transform with the result, as typed (`points.0.x`, …).
    pub points: Vec<[String; 3]>,
}

impl FromJson for Request {
    fn from_json(v: &Json) -> Result<Self, String> {
        let o = v.object()?;
        Ok(Request {
            operation: o.get("operation")?,
            options: o.or_default("options")?,
            points: o.or_default("points")?,
        })
    }
}

/// Computes a request: the operation's steps, then the points transformed, then the results.
///
/// # Errors
/// The first bad field, named by its id (`d.x`, `angle`, `points.2.y`, `items.1.angle`, …).
pub fn compute(req: &Request) -> Result<Derivation, FieldError> {
    let s = req.options.settings();
    let points = points::read(&req.points, s.reader())?;
    let mut b = req.options.builder(req.operation.name());
    let t = req.operation.parse(&s)?;
    t.explain(&mut b)?;
    let built = t.built();
    if !built.matrix.is_finite() {
        return Err(overflow("The resulting matrix"));
    }
    if points.iter().any(|p| !(built.matrix * *p).is_finite()) {
        return Err(overflow("A transformed point"));
    }
    let m_rows = rows(&built.matrix);
    b.main_result(b.matrix(&built.symbol, &m_rows));
    if !points.is_empty() {
        points::know_exactly(&built.matrix, &points, &s);
        points::explain(&built, &points, &mut b);
        t.explain_points(&points, &mut b);
    }
    b.convention(match s.unit {
        AngleUnit::Deg => "Angles typed in degrees; radians inside.",
        AngleUnit::Rad => "Angles typed in radians.",
    });
    b.convention("Right-handed: a positive angle turns counter-clockwise seen from the axis tip.");
    b.convention("Column vectors: p′ = M·p; points have w = 1. A product applies its rightmost matrix first.");
    b.convention("Matrices are shown row by row, as on paper.");
    finite(b.finish()).map(|d| with_readings(d, &s))
}
