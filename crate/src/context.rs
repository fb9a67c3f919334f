//! What every operation shares, and nothing else (a leaf: it knows the step model and the text
//! layer, not the operations): the request's [`Settings`] with its one display context, what an
//! operation yields ([`Built`]), and the shape of an operation read from its request
//! ([`Transformation`]).

use glam::{DMat4, DVec4};

use crate::base::format::{Display, DEFAULT_PRECISION};
use crate::base::units::AngleUnit;
use crate::messages::errors::FieldError;
use crate::steps::math::Node;
use crate::steps::Builder;
use crate::text::input;

/// How a request is read and shown: the unit of its angle fields, the one display context
/// (precision, exact forms) that every number of its derivation goes through, and the readings
/// of its fields (returned with its derivation).
#[derive(Clone, Debug)]
pub struct Settings {
    pub unit: AngleUnit,
    pub display: Display,
    pub readings: std::rc::Rc<input::Readings>,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            unit: AngleUnit::Deg,
            display: Display {
                precision: DEFAULT_PRECISION,
                exact: false,
            },
            readings: Default::default(),
        }
    }
}

impl Settings {
    /// How this request's fields are read: in its unit, recorded in its readings.
    pub fn reader(&self) -> input::Reader<'_> {
        input::Reader::new(self.unit, &self.readings)
    }

    pub fn num(&self, x: f64) -> Node {
        self.display.node(x)
    }

    /// `2, 0, 1`.
    pub fn list(&self, xs: &[f64]) -> Node {
        self.display.list(xs, ", ")
    }

    /// An angle as typed, with its unit (`30°` or `0.5 rad`).
    pub fn typed_angle(&self, typed: f64) -> Node {
        match self.unit {
            AngleUnit::Deg => crate::formula!("#^\\circ", self.num(typed)),
            AngleUnit::Rad => crate::formula!("#\\ \\text{rad}", self.num(typed)),
        }
    }

    /// The exact values of vector fields just read, where every component has an exact reading
    /// that is the f64 value read (a re-read of another text leaves none); `vectors` are
    /// (prefix, value read).
    pub fn exact_vectors(
        &self,
        vectors: &[(&str, glam::DVec3)],
    ) -> Option<Vec<[crate::base::surd::Surd; 3]>> {
        vectors
            .iter()
            .map(|(prefix, read)| {
                let v = self.readings.exact_vec3(prefix)?;
                let agree = v
                    .iter()
                    .zip(read.to_array())
                    .all(|(x, r)| same(x.to_f64(), r));
                agree.then_some(v)
            })
            .collect()
    }

    /// The exact angle in degrees of the angle field `field` just read as `read` (in the
    /// field's unit), as [`Settings::exact_vectors`] checks them; none beyond two turns, where
    /// sin and cos of the angle in radians are no longer within a few ε in f64 (the exact 1 of
    /// cos 3.6e17° against f64's 0.93), so that the exact values would not be glam's.
    pub fn exact_angle(&self, field: &str, read: f64) -> Option<crate::base::surd::Rational> {
        let exact = self.readings.exact(field)?;
        let degrees = same(exact.to_f64(), read).then(|| exact.degrees(self.unit))??;
        let turns = degrees.checked_div(crate::base::surd::Rational::int(360))?;
        (turns.numer().unsigned_abs() <= 2 * turns.denom().unsigned_abs()).then_some(degrees)
    }

    /// [`Settings::exact_vectors`] and [`Settings::exact_angle`] together.
    pub fn exact_inputs(
        &self,
        vectors: &[(&str, glam::DVec3)],
        angle: (&str, f64),
    ) -> Option<ExactInputs> {
        Some((
            self.exact_vectors(vectors)?,
            self.exact_angle(angle.0, angle.1)?,
        ))
    }

    /// Reads an angle field in this request's unit; returns (radians, as typed).
    pub fn angle(
        &self,
        field: &str,
        name: impl Into<crate::messages::sentence::Sentence>,
        text: &str,
    ) -> Result<(f64, f64), FieldError> {
        input::angle(field, name, text, self.reader())
    }
}

/// An exact reading is the value read where the two are within 4 ε.
fn same(exact: f64, read: f64) -> bool {
    (exact - read).abs() <= 4.0 * f64::EPSILON * read.abs().max(1.0)
}

/// Exact vectors, and an angle in degrees, as [`Settings::exact_inputs`] reads them.
pub type ExactInputs = (
    Vec<[crate::base::surd::Surd; 3]>,
    crate::base::surd::Rational,
);

/// The matrix an operation produced, with its symbol (`T`, `R_z(\theta)`, `M`) and a label with
/// its values for a chain (`T(2, 0, 1)`).
#[derive(Clone, Debug)]
pub struct Built {
    pub matrix: DMat4,
    /// A label of the core's (see [`Node::label`]).
    pub symbol: String,
    pub label: Node,
}

/// An operation of the transformation half, read from its request once (every field parsed
/// and checked): its matrix, its symbol and label, and its derivation.
pub trait Transformation {
    fn matrix(&self) -> DMat4;
    /// Its symbol (`T`, `R_z(\theta)`): a label of the core's; a general matrix is the
    /// lecture's M.
    fn symbol(&self) -> String {
        "M".into()
    }
    /// Its label with its values, for a chain (`T(2, 0, 1)`); a general matrix is just M.
    fn label(&self) -> Node {
        "M".into()
    }
    /// Writes every step of its derivation.
    ///
    /// # Errors
    /// Only where a step needs a check the reading cannot make (an operand's own derivation).
    fn explain(&self, b: &mut Builder) -> Result<(), FieldError>;

    /// Steps of its own for the points it is applied to (after the matrix-times-column steps
    /// every operation gets); none unless the lecture has another way to write them.
    fn explain_points(&self, _points: &[DVec4], _b: &mut Builder) {}

    fn built(&self) -> Built {
        Built {
            matrix: self.matrix(),
            symbol: self.symbol(),
            label: self.label(),
        }
    }
}

/// A likely mistake on an operation's request, for the answer checker: the request as the
/// mistake would have written it (the checker computes it), or the matrix it would give.
pub enum Mistake<R> {
    Request(crate::messages::sentence::Sentence, R),
    Matrix(crate::messages::sentence::Sentence, DMat4),
}

impl<R> Mistake<R> {
    /// The same mistake on the request of another type (`Operation::Pivot` of a pivot's).
    pub fn map<S>(self, f: impl FnOnce(R) -> S) -> Mistake<S> {
        match self {
            Mistake::Request(why, r) => Mistake::Request(why, f(r)),
            Mistake::Matrix(why, m) => Mistake::Matrix(why, m),
        }
    }
}

/// The mistakes an operation's request invites beyond those of every result (transposed,
/// degrees read as radians), stated in the operation's own module.
pub trait Mistakes: Sized {
    /// The request with every angle negated (a clockwise turn for a counter-clockwise one);
    /// itself where it has no angle.
    fn negated(&self) -> Self;
    /// The mistakes of this operation only, its fields read with angles in `unit` (none where a
    /// field does not read).
    fn mistakes(&self, unit: crate::base::units::AngleUnit) -> Vec<Mistake<Self>>;
}

/// The mistakes a rotation-half request invites beyond those of every result (the conjugate, the
/// transpose, the full angle, degrees read as radians), stated in the operation's own module:
/// each the numbers the mistake gives, in the order `answer` shows them.
pub trait AnswerMistakes {
    /// The mistakes of this operation only, for the result `answer`, its fields read with
    /// angles in `unit` (none where a field does not read; none by default).
    fn mistakes(
        &self,
        _answer: &crate::steps::Value,
        _unit: crate::base::units::AngleUnit,
    ) -> Vec<(crate::messages::sentence::Sentence, Vec<f64>)> {
        Vec::new()
    }
}

/// `-(text)`: a typed value negated as typed.
pub fn negated_text(text: &str) -> String {
    format!("-({text})")
}

/// An operand of a composite (a chain's item, what is inverted or decomposed): any operation of
/// the registry, which the composites hold without naming it.
pub trait Operand {
    /// The operand read from its request, with its steps.
    ///
    /// # Errors
    /// Its first bad field.
    fn parse<'a>(&'a self, s: &Settings) -> Result<Box<dyn Transformation + 'a>, FieldError>;
    /// Its matrix only, without steps.
    ///
    /// # Errors
    /// Its first bad field.
    fn build(&self, s: &Settings) -> Result<Built, FieldError>;
    /// Whether it is itself a chain (a chain's items may not be).
    fn is_chain(&self) -> bool;
    /// The operand with every angle negated ([`Mistakes::negated`]).
    fn negated(&self) -> Self;
}

/// `matrix`, `symbol` and `label` of a [`Transformation`] that keeps its [`Built`] in a field
/// `built` (made once, when it was read).
#[macro_export]
macro_rules! built_accessors {
    () => {
        fn matrix(&self) -> glam::DMat4 {
            self.built.matrix
        }

        fn symbol(&self) -> String {
            self.built.symbol.clone()
        }

        fn label(&self) -> $crate::steps::math::Node {
            self.built.label.clone()
        }
    };
}
