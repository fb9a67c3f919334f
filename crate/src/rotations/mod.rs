//! The lecture's rotations: about the coordinate axes, Euler angles, Rodrigues, the 7-matrix method about an arbitrary axis, quaternions and their algebra, the conversions between them, LERP/SLERP/SQUAD, the mean of several rotations, the best rotation between two sets of vectors, and seeded uniform random rotations.
//!
//! It also holds the registry of the rotation-representation half ([`RotationOperation`]), one
//! line each.

#[cfg(feature = "align")]
pub mod align;
pub mod arbitrary_axis;
pub mod conversions;
pub mod euler;
pub mod interpolation;
#[cfg(feature = "mean")]
pub mod mean;
pub mod quaternion;
pub mod rodrigues;
pub mod rotation;

use crate::base::json::{at, elsewhere, FromJson, Json};
use crate::base::units::AngleUnit;
use crate::context::{AnswerMistakes, Settings};
use crate::messages::errors::FieldError;
use crate::messages::sentence::Sentence;
use crate::steps::{Builder, Value};

/// The registry of the rotation-representation half: each operation once, as
/// `Variant "name" (its feature) Request => derive`, then its exercises' generator (`practice
/// |level, dice, unit, wxyz| …`); a variant whose module only the full build holds carries that
/// `#[cfg]`. It makes the [`RotationOperation`] enum, its names ([`ROTATION_VARIANTS`],
/// [`RotationOperation::name`]), its JSON reader, the one dispatch of
/// [`compute_rotation`](crate::operation::compute_rotation), of the checker's mistakes (each
/// request's [`AnswerMistakes`]) and of its exercises ([`practice`]). An operation a build does
/// not hold answers [`FieldError::not_here`]. A new operation is its own module here and one
/// line below.
macro_rules! rotation_operations {
    ($($(#[$attr:meta])* $variant:ident $name:literal ($feature:literal) $request:ty => $derive:path,
        practice |$level:ident, $d:ident, $unit:ident, $wxyz:ident| $draw:expr;)+) => {
        $crate::practice_column! { $($(#[$attr])* $name |$level, $d, $unit, $wxyz| $draw;)+ }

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
            pub fn derive(&self, s: &Settings, b: &mut Builder) -> Result<(), FieldError> {
                match self {
                    $($(#[$attr])* #[cfg(feature = $feature)]
                    RotationOperation::$variant(r) => $derive(r, s, b),)+
                    // A lean build holds only its group's operations (Cargo.toml).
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
                    other => RotationOperation::NotHere(elsewhere(v, other, ROTATION_VARIANTS)?),
                })
            }
        }
    };
}

rotation_operations! {
    Convert "convert" ("convert") conversions::ConvertRequest => conversions::derive,
        practice |level, d, unit, wxyz| conversions::practice(level, d, unit);
    Algebra "algebra" ("algebra") quaternion::AlgebraRequest => quaternion::derive,
        practice |level, d, unit, wxyz| quaternion::practice(level, d);
    #[cfg(feature = "mean")]
    Mean "mean" ("mean") mean::MeanRequest => mean::derive,
        practice |level, d, unit, wxyz| mean::practice(level, d, wxyz);
    #[cfg(feature = "align")]
    Align "align" ("align") align::AlignRequest => align::derive,
        practice |level, d, unit, wxyz| align::practice(level, d);
}
