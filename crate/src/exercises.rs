//! The exercises of every panel by name: the panel's generator (in its operation's module, next
//! to the code that computes it) drawn with the dice of a seed until its answer is clean.

use crate::base::units::AngleUnit;
use crate::messages::errors::FieldError;
use crate::messages::sentence::Sentence;
use crate::practice::{clean, Dice, Practice, EXACT, LEVELS};
use crate::rotations::{
    arbitrary_axis, conversions, euler, interpolation, quaternion, rodrigues, rotation,
};
use crate::say;
use crate::transformations::{chain, decompose, inverse, pivot, scale, shear, translation, view};

/// One exercise, as the page gets it.
#[derive(Clone, Debug)]
pub struct Exercise {
    pub panel: String,
    pub level: u8,
    pub seed: u32,
    /// The panel state (`{ editor, points }`) as JSON.
    pub state: String,
    pub statement: Sentence,
    pub answer: Vec<Vec<f64>>,
    /// The result the answer is checked against (the checker's `key`); none: the first.
    pub key: Option<String>,
    /// Its label, as shown (a library caller may check by it, as before keys were).
    pub label: Option<String>,
    /// The givens as a formula (lines of MathML pieces, as a step's), when the words alone
    /// would not do (a 4×4 matrix).
    pub formula: Vec<Vec<String>>,
    /// The answer as the page shows it with exact forms (`√3/2`), for the answer sheet.
    pub shown: Vec<Vec<String>>,
}

/// `{ panel, level, seed, state, statement, answer, key?, label?, formula?, shown }`.
impl crate::base::json::ToJson for Exercise {
    fn write_json(&self, out: &mut String) {
        crate::base::json::object(out)
            .field("panel", &self.panel)
            .field("level", &self.level)
            .field("seed", &self.seed)
            .field("state", &self.state)
            .field("statement", &self.statement)
            .field("answer", &self.answer)
            .some("key", &self.key)
            .some("label", &self.label)
            .some("formula", &self.formula)
            .field("shown", &self.shown)
            .end();
    }
}

/// The exercise of `panel` at `level` (1 to 3) from `seed`, with its angles in `unit` and its
/// quaternion rows w first where `wxyz` (the conventions bar's order).
///
/// # Errors
/// A level outside 1 to 3, or a panel without exercises.
pub fn exercise(
    panel: &str,
    level: u8,
    seed: u32,
    unit: AngleUnit,
    wxyz: bool,
) -> Result<Exercise, FieldError> {
    if !(1..=LEVELS).contains(&level) {
        return Err(FieldError::new("level", "The level is 1, 2 or 3"));
    }
    let mut dice = Dice::new(seed);
    // Drawn again (from the same dice, so the seed still decides) until every entry of the answer
    // has an exact form the page shows and the answer is not the identity.
    let mut p = draw(panel, level, &mut dice, unit, wxyz)?;
    for _ in 0..64 {
        if clean(&p.answer) {
            break;
        }
        p = draw(panel, level, &mut dice, unit, wxyz)?;
    }
    Ok(Exercise {
        panel: panel.to_string(),
        level,
        seed,
        state: p.state.json(),
        statement: p.statement,
        shown: p
            .answer
            .iter()
            .map(|r| r.iter().map(|&x| EXACT.text(x)).collect())
            .collect(),
        answer: p.answer,
        key: p.of.map(|(k, _)| k.to_string()),
        label: p.of.map(|(_, l)| l.to_string()),
        formula: p
            .given
            .map(|g| vec![vec![g.mathml(true)]])
            .unwrap_or_default(),
    })
}

/// The registry of exercises: each panel that has them once, in the menu's order, with its
/// generator (in its operation's module) called with the level, the dice, the angle unit and
/// the quaternion order. It makes [`PANELS`] and the dispatch of an exercise by its panel.
macro_rules! exercises {
    ($($(#[$cfg:meta])? $panel:literal => |$level:ident, $d:ident, $unit:ident, $wxyz:ident| $draw:expr;)+) => {
        /// The panels that have exercises, in the menu's order.
        pub const PANELS: &[&str] = &[$($panel),+];

        #[allow(unused_variables)]
        fn draw(
            panel: &str,
            level: u8,
            d: &mut Dice,
            unit: AngleUnit,
            wxyz: bool,
        ) -> Result<Practice, FieldError> {
            Ok(match panel {
                $($(#[$cfg])? $panel => {
                    let ($level, $d, $unit, $wxyz) = (level, &mut *d, unit, wxyz);
                    $draw
                })+
                _ => {
                    return Err(FieldError::new(
                        "panel",
                        say!(
                            "There are no exercises for this panel yet ({0})",
                            panel.to_string()
                        ),
                    ))
                }
            })
        }
    };
}

exercises! {
    "translate" => |level, d, unit, wxyz| translation::practice(level, d);
    "scale" => |level, d, unit, wxyz| scale::practice(level, d);
    "shear" => |level, d, unit, wxyz| shear::practice(level, d, unit);
    "rotate" => |level, d, unit, wxyz| rotation::practice(level, d, unit);
    "euler" => |level, d, unit, wxyz| euler::practice(level, d, unit);
    "pivot" => |level, d, unit, wxyz| pivot::practice(level, d, unit);
    "arbitrary_axis" => |level, d, unit, wxyz| arbitrary_axis::practice(level, d, unit);
    "rodrigues" => |level, d, unit, wxyz| rodrigues::practice(level, d, unit);
    "chain" => |level, d, unit, wxyz| chain::practice(level, d, unit);
    "inverse" => |level, d, unit, wxyz| inverse::practice(level, d, unit);
    "decompose" => |level, d, unit, wxyz| decompose::practice(level, d);
    "convert" => |level, d, unit, wxyz| conversions::practice(level, d, unit);
    "algebra" => |level, d, unit, wxyz| quaternion::practice(level, d);
    #[cfg(feature = "extra")]
    "mean" => |level, d, unit, wxyz| crate::rotations::mean::practice(level, d, wxyz);
    #[cfg(feature = "extra")]
    "align" => |level, d, unit, wxyz| crate::rotations::align::practice(level, d);
    "interpolate" => |level, d, unit, wxyz| interpolation::practice(level, d, unit);
    "look_at" => |level, d, unit, wxyz| view::practice_look_at(level, d);
    "projection" => |level, d, unit, wxyz| view::practice_projection(level, d, unit);
}
