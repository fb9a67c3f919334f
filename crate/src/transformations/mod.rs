//! The lecture's transformations as 4×4 matrices: translation, scale, shear, pivots, chains, the inverse and the decomposition, with the row/column conventions and the batch of points.
//!
//! It also holds the registry of the transformation half ([`Operation`]): every operation that
//! yields a 4×4 matrix, this folder's and the rotations', one line each.

pub mod chain;
pub mod decompose;
pub mod inverse;
pub mod pivot;
pub mod points;
pub mod scale;
pub mod shear;
pub mod translation;
pub mod view;

use crate::base::json::{at, elsewhere, FromJson, Json};
use crate::base::units::AngleUnit;
use crate::context::{Built, Mistake, Mistakes, Settings, Transformation};
use crate::messages::errors::FieldError;
use crate::rotations::{arbitrary_axis, euler, rodrigues, rotation};

/// The registry of the transformation half: each operation once, as
/// `Variant "name" (its feature with steps, its feature as an item) Request => Reader`, then its
/// exercises' generator where it has one (`practice |level, dice, unit, wxyz| …`). It makes the
/// [`Operation`] enum, its names ([`VARIANTS`], [`Operation::name`]), its JSON reader, the one
/// dispatch of [`Operation::parse`] (with steps) and [`Operation::build`] (the matrix only), of
/// the checker's mistakes (each Request's [`Mistakes`]) and of its exercises ([`practice`]). A
/// lean build (Cargo.toml) holds an operation's steps only with its first feature and its
/// reading and matrix only with its second. A new operation is its own module here (or in
/// rotations/) and one line below.
macro_rules! transformations {
    ($($variant:ident $name:literal ($steps:literal, $item:literal) $request:ty => $reader:ty
        $(, practice |$level:ident, $d:ident, $unit:ident, $wxyz:ident| $draw:expr)?;)+) => {
        $crate::practice_column! { $($($name |$level, $d, $unit, $wxyz| $draw;)?)+ }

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
                    // A lean build holds only its group's operations (Cargo.toml): the page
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
                    other => Operation::NotHere(elsewhere(v, other, VARIANTS)?),
                })
            }
        }
    };
}

transformations! {
    Translate "translate" ("translate", "item-translate") translation::TranslateRequest => translation::Translation,
        practice |level, d, unit, wxyz| translation::practice(level, d);
    Scale "scale" ("scale", "item-scale") scale::ScaleRequest => scale::Scale,
        practice |level, d, unit, wxyz| scale::practice(level, d);
    Shear "shear" ("shear", "item-shear") shear::ShearRequest => shear::Shear,
        practice |level, d, unit, wxyz| shear::practice(level, d, unit);
    Rotate "rotate" ("rotate", "item-rotate") rotation::RotateRequest => rotation::Rotation,
        practice |level, d, unit, wxyz| rotation::practice(level, d, unit);
    Euler "euler" ("euler", "item-euler") euler::EulerRequest => euler::EulerRotation,
        practice |level, d, unit, wxyz| euler::practice(level, d, unit);
    Pivot "pivot" ("pivot", "item-pivot") pivot::PivotRequest => pivot::Pivot,
        practice |level, d, unit, wxyz| pivot::practice(level, d, unit);
    ArbitraryAxis "arbitrary_axis" ("arbitrary_axis", "item-arbitrary_axis") arbitrary_axis::ArbitraryAxisRequest => arbitrary_axis::ArbitraryAxis,
        practice |level, d, unit, wxyz| arbitrary_axis::practice(level, d, unit);
    Rodrigues "rodrigues" ("rodrigues", "item-rodrigues") rodrigues::RodriguesRequest => rodrigues::Rodrigues,
        practice |level, d, unit, wxyz| rodrigues::practice(level, d, unit);
    Matrix "matrix" ("matrix", "item-matrix") chain::MatrixRequest => chain::Matrix;
    Chain "chain" ("chain", "chain") chain::ChainRequest<Operation> => chain::Chain,
        practice |level, d, unit, wxyz| chain::practice(level, d, unit);
    Inverse "inverse" ("inverse", "inverse") inverse::InverseRequest<Operation> => inverse::Inverse<'_>,
        practice |level, d, unit, wxyz| inverse::practice(level, d, unit);
    Decompose "decompose" ("decompose", "decompose") decompose::DecomposeRequest<Operation> => decompose::Decompose,
        practice |level, d, unit, wxyz| decompose::practice(level, d);
    LookAt "look_at" ("look_at", "item-look_at") view::LookAtRequest => view::LookAt,
        practice |level, d, unit, wxyz| view::practice_look_at(level, d);
    Projection "projection" ("projection", "item-projection") view::ProjectionRequest => view::Projection,
        practice |level, d, unit, wxyz| view::practice_projection(level, d, unit);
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
