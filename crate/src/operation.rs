//! One request, one derivation: the page sends an [`Operation`] with its [`Options`] and the points
//! to transform, and gets back the whole [`Derivation`] (one wasm call per edit).
//!
//! Every operation yields a 4×4 matrix (a [`Built`]), so any of them can stand in a chain, be
//! inverted or be decomposed.

use crate::base::format::DEFAULT_PRECISION;
use crate::base::json::{at, unknown_variant, whole_number, FromJson, Json};
use crate::base::matrix::rows;
use crate::base::units::AngleUnit;
use crate::context::{AnswerMistakes, Mistake, Mistakes};
pub use crate::context::{Built, Settings, Transformation};
use crate::messages::errors::FieldError;
use crate::messages::sentence::Sentence;
use crate::rotations::{
    arbitrary_axis, conversions, euler, interpolation, quaternion, rodrigues, rotation,
};
use crate::steps::{Builder, Derivation, Value};
use crate::transformations::{
    chain, decompose, inverse, pivot, points, scale, shear, translation, view,
};

/// The registry of the transformation half: each operation once, as
/// `Variant "name" (its feature with steps, its feature as an item) Request => Reader`. It makes
/// the [`Operation`] enum, its names ([`VARIANTS`], [`Operation::name`]), its JSON reader, the
/// one dispatch of [`Operation::parse`] (with steps) and [`Operation::build`] (the matrix only),
/// and of the checker's mistakes (each Request's [`Mistakes`]). A lean build (Cargo.toml) holds an operation's steps only with its first feature and
/// its reading and matrix only with its second.
macro_rules! transformations {
    ($($variant:ident $name:literal ($steps:literal, $item:literal) $request:ty => $reader:ty;)+) => {
        /// Every operation of the lecture's transformation half, read from `{ op, ...fields }`.
        #[derive(Clone, Debug)]
        pub enum Operation {
            $($variant($request),)+
            /// An operation of this name that a lean build does not hold (its features,
            /// Cargo.toml): it answers [`FieldError::not_here`], and the page computes it in the
            /// second module.
            NotHere(&'static str),
        }

        /// The names of the transformation half's operations, in the registry's order.
        pub const VARIANTS: &[&str] = &[$($name),+];

        impl Operation {
            pub fn name(&self) -> &'static str {
                match self {
                    $(Operation::$variant(_) => $name,)+
                    Operation::NotHere(name) => name,
                }
            }

            /// The operation read from its request (the one dispatch): every field parsed and
            /// checked, once.
            #[cfg_attr(not(feature = "transform"), allow(unused_variables, unreachable_code))]
            pub fn parse<'a>(&'a self, s: &Settings) -> Result<Box<dyn Transformation + 'a>, FieldError> {
                Ok(match self {
                    $(#[cfg(feature = $steps)]
                    Operation::$variant(r) => Box::new(<$reader>::parse(r, s)?),)+
                    // A lean build holds only its panel's operations (Cargo.toml): the page
                    // computes another in the second module.
                    _ => return Err(FieldError::not_here("op")),
                })
            }

            /// The matrix only, without steps (for the items of a chain, and the operand of a
            /// decomposition). Each operation's own type, not a `dyn` [`Transformation`]: so a
            /// build with the features `item-<op>` of some operations and not theirs (the
            /// chain's first load, Cargo.toml) holds their reading and matrix, and none of their
            /// steps.
            #[cfg_attr(not(feature = "transform"), allow(unused_variables, unreachable_code))]
            pub fn build(&self, s: &Settings) -> Result<Built, FieldError> {
                Ok(match self {
                    $(#[cfg(feature = $item)]
                    Operation::$variant(r) => <$reader>::parse(r, s)?.built(),)+
                    _ => return Err(FieldError::not_here("op")),
                })
            }
        }

        impl Operation {
            /// The operation with every angle negated (each operation's [`Mistakes`]).
            pub fn negated(&self) -> Operation {
                match self {
                    $(Operation::$variant(r) => Operation::$variant(r.negated()),)+
                    Operation::NotHere(name) => Operation::NotHere(name),
                }
            }

            /// The mistakes particular to the operation (each operation's [`Mistakes`]), its
            /// angles read in `unit`.
            pub fn mistakes(&self, unit: AngleUnit) -> Vec<Mistake<Operation>> {
                match self {
                    $(Operation::$variant(r) => r.mistakes(unit).into_iter().map(|m| m.map(Operation::$variant)).collect(),)+
                    Operation::NotHere(_) => Vec::new(),
                }
            }
        }

        /// `{ op: "name", ...fields }`: the tag picks the variant and its fields are read from
        /// the same object.
        impl FromJson for Operation {
            #[cfg_attr(not(feature = "transform"), allow(unused_variables))]
            fn from_json(v: &Json) -> Result<Self, String> {
                let op: String = v.object()?.get("op")?;
                let m = |e: String| at(&op, e);
                Ok(match op.as_str() {
                    $(#[cfg(feature = $item)]
                    $name => Operation::$variant(FromJson::from_json(v).map_err(m)?),)+
                    other => match VARIANTS.iter().find(|&&name| name == other) {
                        // Its fields are read in the second module.
                        Some(name) => {
                            v.pass();
                            Operation::NotHere(name)
                        }
                        None => return Err(unknown_variant(other, VARIANTS)),
                    },
                })
            }
        }
    };
}

transformations! {
    Translate "translate" ("translate", "item-translate") translation::TranslateRequest => translation::Translation;
    Scale "scale" ("scale", "item-scale") scale::ScaleRequest => scale::Scale;
    Shear "shear" ("shear", "item-shear") shear::ShearRequest => shear::Shear;
    Rotate "rotate" ("rotate", "item-rotate") rotation::RotateRequest => rotation::Rotation;
    Euler "euler" ("euler", "item-euler") euler::EulerRequest => euler::EulerRotation;
    Pivot "pivot" ("pivot", "item-pivot") pivot::PivotRequest => pivot::Pivot;
    ArbitraryAxis "arbitrary_axis" ("arbitrary_axis", "item-arbitrary_axis") arbitrary_axis::ArbitraryAxisRequest => arbitrary_axis::ArbitraryAxis;
    Rodrigues "rodrigues" ("rodrigues", "item-rodrigues") rodrigues::RodriguesRequest => rodrigues::Rodrigues;
    Matrix "matrix" ("matrix", "item-matrix") chain::MatrixRequest => chain::Matrix;
    Chain "chain" ("chain", "chain") chain::ChainRequest<Operation> => chain::Chain;
    Inverse "inverse" ("inverse", "inverse") inverse::InverseRequest<Operation> => inverse::Inverse<'_>;
    Decompose "decompose" ("decompose", "decompose") decompose::DecomposeRequest<Operation> => decompose::Decompose;
    LookAt "look_at" ("look_at", "item-look_at") view::LookAtRequest => view::LookAt;
    Projection "projection" ("projection", "item-projection") view::ProjectionRequest => view::Projection;
}

impl crate::context::Operand for Operation {
    fn parse<'a>(&'a self, s: &Settings) -> Result<Box<dyn Transformation + 'a>, FieldError> {
        Operation::parse(self, s)
    }
    fn build(&self, s: &Settings) -> Result<Built, FieldError> {
        Operation::build(self, s)
    }
    fn is_chain(&self) -> bool {
        matches!(self, Operation::Chain(_))
    }
    fn negated(&self) -> Self {
        Operation::negated(self)
    }
}

/// The registry of the rotation-representation half: each operation once, as
/// `Variant "name" (its feature) Request => derive;` (a variant whose module only the full build
/// holds carries that `#[cfg]`). It makes the [`RotationOperation`] enum, its names
/// ([`ROTATION_VARIANTS`], [`RotationOperation::name`]), its JSON reader and the one dispatch of
/// [`compute_rotation`]. An operation a build does not hold answers [`FieldError::not_here`].
macro_rules! rotation_operations {
    ($($(#[$attr:meta])* $variant:ident $name:literal ($feature:literal) $request:ty => $derive:path;)+) => {
        /// The operations of the rotation-representation half (quaternions), read from
        /// `{ op, ...fields }`.
        #[derive(Clone, Debug)]
        pub enum RotationOperation {
            $($(#[$attr])* $variant($request),)+
            /// An operation of this name that a lean build does not hold (Cargo.toml).
            NotHere(&'static str),
        }

        /// The names of the rotation half's operations, in the registry's order.
        pub const ROTATION_VARIANTS: &[&str] = &[$($name),+];

        impl RotationOperation {
            pub fn name(&self) -> &'static str {
                match self {
                    $($(#[$attr])* RotationOperation::$variant(_) => $name,)+
                    RotationOperation::NotHere(name) => name,
                }
            }

            /// The operation's steps and results, written into `b` (the one dispatch).
            #[cfg_attr(not(feature = "rotation"), allow(unused_variables))]
            fn derive(&self, s: &Settings, b: &mut Builder) -> Result<(), FieldError> {
                match self {
                    $($(#[$attr])* #[cfg(feature = $feature)]
                    RotationOperation::$variant(r) => $derive(r, s, b),)+
                    // A lean build holds only its panel's operation (Cargo.toml).
                    _ => Err(FieldError::not_here("op")),
                }
            }

            /// The mistakes particular to the operation (each request's [`AnswerMistakes`]), for
            /// the result `answer`, its angles read in `unit`.
            pub fn mistakes(&self, answer: &Value, unit: AngleUnit) -> Vec<(Sentence, Vec<f64>)> {
                match self {
                    $($(#[$attr])* RotationOperation::$variant(r) => r.mistakes(answer, unit),)+
                    RotationOperation::NotHere(_) => Vec::new(),
                }
            }
        }

        /// `{ op: "convert" | "algebra" | …, ...fields }`: the tag picks the variant and its
        /// fields are read from the same object.
        impl FromJson for RotationOperation {
            #[cfg_attr(not(feature = "rotation"), allow(unused_variables))]
            fn from_json(v: &Json) -> Result<Self, String> {
                let op: String = v.object()?.get("op")?;
                let m = |e: String| at(&op, e);
                Ok(match op.as_str() {
                    $($(#[$attr])* #[cfg(feature = $feature)]
                    $name => RotationOperation::$variant(FromJson::from_json(v).map_err(m)?),)+
                    other => match ROTATION_VARIANTS.iter().find(|&&name| name == other) {
                        // Its fields are read in the second module.
                        Some(name) => {
                            v.pass();
                            RotationOperation::NotHere(name)
                        }
                        None => return Err(unknown_variant(other, ROTATION_VARIANTS)),
                    },
                })
            }
        }
    };
}

rotation_operations! {
    Convert "convert" ("convert") conversions::ConvertRequest => conversions::derive;
    Algebra "algebra" ("algebra") quaternion::AlgebraRequest => quaternion::derive;
    #[cfg(feature = "extra")]
    Mean "mean" ("extra") crate::rotations::mean::MeanRequest => crate::rotations::mean::derive;
    #[cfg(feature = "extra")]
    Align "align" ("extra") crate::rotations::align::AlignRequest => crate::rotations::align::derive;
}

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

    /// The request's settings, with fresh readings (one per request).
    fn settings(&self) -> Settings {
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
