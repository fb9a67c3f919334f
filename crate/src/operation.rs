//! One request, one derivation: the page sends an [`Operation`] with its [`Options`] and the points
//! to transform, and gets back the whole [`Derivation`] (one wasm call per edit).
//!
//! Every operation yields a 4×4 matrix (a [`Built`]), so any of them can stand in a chain, be
//! inverted or be decomposed.

use glam::DVec4;

use crate::base::format::DEFAULT_PRECISION;
use crate::base::json::{at, unknown_variant, whole_number, FromJson, Json};
use crate::base::matrix::rows;
use crate::base::units::AngleUnit;
pub use crate::context::{Built, Settings, Transformation};
use crate::messages::errors::FieldError;
use crate::rotations::{
    arbitrary_axis, conversions, euler, interpolation, quaternion, rodrigues, rotation,
};
use crate::steps::math::Node;
use crate::steps::{Builder, Derivation};
use crate::text::input;
use crate::transformations::{chain, decompose, inverse, pivot, scale, shear, translation, view};

/// The most points one request may transform.
pub const MAX_POINTS: usize = 1000;

/// Every operation of the lecture's transformation half, read from `{ op, ...fields }`.
#[derive(Clone, Debug)]
pub enum Operation {
    Translate(translation::TranslateRequest),
    Scale(scale::ScaleRequest),
    Shear(shear::ShearRequest),
    Rotate(rotation::RotateRequest),
    Euler(euler::EulerRequest),
    Pivot(pivot::PivotRequest),
    ArbitraryAxis(arbitrary_axis::ArbitraryAxisRequest),
    Rodrigues(rodrigues::RodriguesRequest),
    Matrix(chain::MatrixRequest),
    Chain(chain::ChainRequest<Operation>),
    Inverse(inverse::InverseRequest<Operation>),
    Decompose(decompose::DecomposeRequest<Operation>),
    LookAt(view::LookAtRequest),
    Projection(view::ProjectionRequest),
    /// An operation of this name that a lean build does not hold (its features, Cargo.toml): it
    /// answers [`FieldError::not_here`], and the page computes it in the second module.
    NotHere(&'static str),
}

impl Operation {
    pub fn name(&self) -> &'static str {
        match self {
            Operation::Translate(_) => "translate",
            Operation::Scale(_) => "scale",
            Operation::Shear(_) => "shear",
            Operation::Rotate(_) => "rotate",
            Operation::Euler(_) => "euler",
            Operation::Pivot(_) => "pivot",
            Operation::ArbitraryAxis(_) => "arbitrary_axis",
            Operation::Rodrigues(_) => "rodrigues",
            Operation::Matrix(_) => "matrix",
            Operation::Chain(_) => "chain",
            Operation::Inverse(_) => "inverse",
            Operation::Decompose(_) => "decompose",
            Operation::LookAt(_) => "look_at",
            Operation::Projection(_) => "projection",
            Operation::NotHere(name) => name,
        }
    }

    /// The operation read from its request (the one dispatch): every field parsed and checked,
    /// once.
    #[cfg_attr(not(feature = "transform"), allow(unused_variables, unreachable_code))]
    pub fn parse<'a>(&'a self, s: &Settings) -> Result<Box<dyn Transformation + 'a>, FieldError> {
        Ok(match self {
            #[cfg(feature = "translate")]
            Operation::Translate(r) => Box::new(translation::Translation::parse(r, s)?),
            #[cfg(feature = "scale")]
            Operation::Scale(r) => Box::new(scale::Scale::parse(r, s)?),
            #[cfg(feature = "shear")]
            Operation::Shear(r) => Box::new(shear::Shear::parse(r, s)?),
            #[cfg(feature = "rotate")]
            Operation::Rotate(r) => Box::new(rotation::Rotation::parse(r, s)?),
            #[cfg(feature = "euler")]
            Operation::Euler(r) => Box::new(euler::EulerRotation::parse(r, s)?),
            #[cfg(feature = "pivot")]
            Operation::Pivot(r) => Box::new(pivot::Pivot::parse(r, s)?),
            #[cfg(feature = "arbitrary_axis")]
            Operation::ArbitraryAxis(r) => Box::new(arbitrary_axis::ArbitraryAxis::parse(r, s)?),
            #[cfg(feature = "rodrigues")]
            Operation::Rodrigues(r) => Box::new(rodrigues::Rodrigues::parse(r, s)?),
            #[cfg(feature = "matrix")]
            Operation::Matrix(r) => Box::new(chain::Matrix::parse(r, s)?),
            #[cfg(feature = "chain")]
            Operation::Chain(r) => Box::new(chain::Chain::parse(r, s)?),
            #[cfg(feature = "inverse")]
            Operation::Inverse(r) => Box::new(inverse::Inverse::parse(r, s)?),
            #[cfg(feature = "decompose")]
            Operation::Decompose(r) => Box::new(decompose::Decompose::parse(r, s)?),
            #[cfg(feature = "look_at")]
            Operation::LookAt(r) => Box::new(view::LookAt::parse(r, s)?),
            #[cfg(feature = "projection")]
            Operation::Projection(r) => Box::new(view::Projection::parse(r, s)?),
            // A lean build holds only its panel's operations (Cargo.toml): the page computes
            // another in the second module.
            _ => return Err(FieldError::not_here("op")),
        })
    }

    /// The matrix only, without steps (for the items of a chain, and the operand of a
    /// decomposition). Each operation's own type, not a `dyn` [`Transformation`]: so a build
    /// with the features `item-<op>` of some operations and not theirs (the chain's first
    /// load, Cargo.toml) holds their reading and matrix, and none of their steps.
    #[cfg_attr(not(feature = "transform"), allow(unused_variables, unreachable_code))]
    pub fn build(&self, s: &Settings) -> Result<Built, FieldError> {
        Ok(match self {
            #[cfg(feature = "item-translate")]
            Operation::Translate(r) => translation::Translation::parse(r, s)?.built(),
            #[cfg(feature = "item-scale")]
            Operation::Scale(r) => scale::Scale::parse(r, s)?.built(),
            #[cfg(feature = "item-shear")]
            Operation::Shear(r) => shear::Shear::parse(r, s)?.built(),
            #[cfg(feature = "item-rotate")]
            Operation::Rotate(r) => rotation::Rotation::parse(r, s)?.built(),
            #[cfg(feature = "item-euler")]
            Operation::Euler(r) => euler::EulerRotation::parse(r, s)?.built(),
            #[cfg(feature = "item-pivot")]
            Operation::Pivot(r) => pivot::Pivot::parse(r, s)?.built(),
            #[cfg(feature = "item-arbitrary_axis")]
            Operation::ArbitraryAxis(r) => arbitrary_axis::ArbitraryAxis::parse(r, s)?.built(),
            #[cfg(feature = "item-rodrigues")]
            Operation::Rodrigues(r) => rodrigues::Rodrigues::parse(r, s)?.built(),
            #[cfg(feature = "item-matrix")]
            Operation::Matrix(r) => chain::Matrix::parse(r, s)?.built(),
            #[cfg(feature = "item-look_at")]
            Operation::LookAt(r) => view::LookAt::parse(r, s)?.built(),
            #[cfg(feature = "item-projection")]
            Operation::Projection(r) => view::Projection::parse(r, s)?.built(),
            #[cfg(feature = "chain")]
            Operation::Chain(r) => chain::Chain::parse(r, s)?.built(),
            #[cfg(feature = "inverse")]
            Operation::Inverse(r) => inverse::Inverse::parse(r, s)?.built(),
            #[cfg(feature = "decompose")]
            Operation::Decompose(r) => decompose::Decompose::parse(r, s)?.built(),
            _ => return Err(FieldError::not_here("op")),
        })
    }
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
}

/// `{ op: "name", ...fields }`: the tag picks the variant and its fields are read from the same
/// object.
impl FromJson for Operation {
    #[cfg_attr(not(feature = "transform"), allow(unused_variables))]
    fn from_json(v: &Json) -> Result<Self, String> {
        const VARIANTS: &[&str] = &[
            "translate",
            "scale",
            "shear",
            "rotate",
            "euler",
            "pivot",
            "arbitrary_axis",
            "rodrigues",
            "matrix",
            "chain",
            "inverse",
            "decompose",
            "look_at",
            "projection",
        ];
        let op: String = v.object()?.get("op")?;
        let m = |e: String| at(&op, e);
        Ok(match op.as_str() {
            #[cfg(feature = "item-translate")]
            "translate" => Operation::Translate(FromJson::from_json(v).map_err(m)?),
            #[cfg(feature = "item-scale")]
            "scale" => Operation::Scale(FromJson::from_json(v).map_err(m)?),
            #[cfg(feature = "item-shear")]
            "shear" => Operation::Shear(FromJson::from_json(v).map_err(m)?),
            #[cfg(feature = "item-rotate")]
            "rotate" => Operation::Rotate(FromJson::from_json(v).map_err(m)?),
            #[cfg(feature = "item-euler")]
            "euler" => Operation::Euler(FromJson::from_json(v).map_err(m)?),
            #[cfg(feature = "item-pivot")]
            "pivot" => Operation::Pivot(FromJson::from_json(v).map_err(m)?),
            #[cfg(feature = "item-arbitrary_axis")]
            "arbitrary_axis" => Operation::ArbitraryAxis(FromJson::from_json(v).map_err(m)?),
            #[cfg(feature = "item-rodrigues")]
            "rodrigues" => Operation::Rodrigues(FromJson::from_json(v).map_err(m)?),
            #[cfg(feature = "item-matrix")]
            "matrix" => Operation::Matrix(FromJson::from_json(v).map_err(m)?),
            #[cfg(feature = "chain")]
            "chain" => Operation::Chain(FromJson::from_json(v).map_err(m)?),
            #[cfg(feature = "inverse")]
            "inverse" => Operation::Inverse(FromJson::from_json(v).map_err(m)?),
            #[cfg(feature = "decompose")]
            "decompose" => Operation::Decompose(FromJson::from_json(v).map_err(m)?),
            #[cfg(feature = "item-look_at")]
            "look_at" => Operation::LookAt(FromJson::from_json(v).map_err(m)?),
            #[cfg(feature = "item-projection")]
            "projection" => Operation::Projection(FromJson::from_json(v).map_err(m)?),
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

/// `{ op: "convert" | "algebra" | …, ...fields }`, read as [`Operation`] is.
impl FromJson for RotationOperation {
    #[cfg_attr(not(feature = "rotation"), allow(unused_variables, unreachable_code))]
    fn from_json(v: &Json) -> Result<Self, String> {
        #[cfg(feature = "extra")]
        const VARIANTS: &[&str] = &["convert", "algebra", "mean", "align"];
        #[cfg(not(feature = "extra"))]
        const VARIANTS: &[&str] = &["convert", "algebra"];
        let op: String = v.object()?.get("op")?;
        let m = |e: String| at(&op, e);
        Ok(match op.as_str() {
            #[cfg(feature = "convert")]
            "convert" => RotationOperation::Convert(FromJson::from_json(v).map_err(m)?),
            #[cfg(feature = "algebra")]
            "algebra" => RotationOperation::Algebra(FromJson::from_json(v).map_err(m)?),
            #[cfg(feature = "extra")]
            "mean" => RotationOperation::Mean(FromJson::from_json(v).map_err(m)?),
            #[cfg(feature = "extra")]
            "align" => RotationOperation::Align(FromJson::from_json(v).map_err(m)?),
            other => return Err(unknown_variant(other, VARIANTS)),
        })
    }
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

    fn settings(&self) -> Settings {
        Settings {
            unit: self.angle_unit,
            display: self.display(),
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

/// The operations of the rotation-representation half (quaternions), read as [`Operation`] is.
#[derive(Clone, Debug)]
pub enum RotationOperation {
    Convert(conversions::ConvertRequest),
    Algebra(quaternion::AlgebraRequest),
    /// In the second module only (`extra`): the page computes these panels there.
    #[cfg(feature = "extra")]
    Mean(crate::rotations::mean::MeanRequest),
    #[cfg(feature = "extra")]
    Align(crate::rotations::align::AlignRequest),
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
    input::start_readings();
    let curves = interpolation::interpolate(&req.operation, &s, &mut b)?;
    rotation_conventions(&mut b, &req.options);
    Ok(interpolation::Interpolation {
        derivation: with_readings(finite(b.finish())?, &s),
        curves,
    })
}

/// The derivation with the readings of its fields' expressions (see [`input::Reading`]).
fn with_readings(mut d: Derivation, s: &Settings) -> Derivation {
    d.readings = input::take_readings(s.display.precision);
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
#[cfg_attr(
    not(feature = "rotation"),
    allow(unused_variables, unused_mut, unreachable_code)
)]
pub fn compute_rotation(req: &RotationRequest) -> Result<Derivation, FieldError> {
    let s = req.options.settings();
    let mut b = req.options.builder(match &req.operation {
        RotationOperation::Convert(_) => "convert",
        RotationOperation::Algebra(_) => "algebra",
        #[cfg(feature = "extra")]
        RotationOperation::Mean(_) => "mean",
        #[cfg(feature = "extra")]
        RotationOperation::Align(_) => "align",
    });
    input::start_readings();
    match &req.operation {
        #[cfg(feature = "convert")]
        RotationOperation::Convert(r) => conversions::derive(r, &s, &mut b)?,
        #[cfg(feature = "algebra")]
        RotationOperation::Algebra(r) => quaternion::derive(r, &s, &mut b)?,
        #[cfg(feature = "extra")]
        RotationOperation::Mean(r) => crate::rotations::mean::derive(r, &s, &mut b)?,
        #[cfg(feature = "extra")]
        RotationOperation::Align(r) => crate::rotations::align::derive(r, &s, &mut b)?,
        // A lean build holds only its panel's operation (Cargo.toml).
        #[cfg(not(feature = "rotation"))]
        _ => return Err(FieldError::not_here("op")),
    }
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
    input::start_readings();
    let points = read_points(&req.points, s.unit)?;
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
        apply_to_points(&built, &points, &mut b);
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

fn read_points(texts: &[[String; 3]], unit: AngleUnit) -> Result<Vec<DVec4>, FieldError> {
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
                unit,
            )
            .map(|p| p.extend(1.0))
        })
        .collect()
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
        values.push(b.vector(&label, &d.to_array()));
        b.result(
            b.vector(&label, &d.to_array())
                .keyed(&format!("divided.{}", i + 1)),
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

fn apply_to_points(built: &Built, points: &[DVec4], b: &mut Builder) {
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
        let key = format!("point.{}", i + 1);
        values.push(b.vector(&label, &q.to_array()).keyed(&key));
        b.result(b.vector(&label, &q.to_array()).keyed(&key));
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
