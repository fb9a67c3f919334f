//! The exercises of every panel by name: the panel's generator (in its operation's module, next
//! to the code that computes it) drawn with the dice of a seed until its answer is clean.

use crate::base::units::AngleUnit;
use crate::messages::errors::FieldError;
use crate::messages::sentence::Sentence;
use crate::practice::{clean, Dice, Practice, EXACT, LEVELS};
use crate::rotations::{self, interpolation};
use crate::say;
use crate::transformations;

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
    /// The key of the result the answer is checked against (the checker's `key`).
    pub key: String,
    /// Its label, as shown (a library caller may check by it, as before keys were).
    pub label: Option<String>,
    /// The givens as a formula (lines of MathML pieces, as a step's), when the words alone
    /// would not do (a 4×4 matrix).
    pub formula: Vec<Vec<String>>,
    /// The answer as the page shows it with exact forms (`√3/2`), for the answer sheet.
    pub shown: Vec<Vec<String>>,
}

/// `{ panel, level, seed, state, statement, answer, key, label?, formula?, shown }`.
impl crate::base::json::ToJson for Exercise {
    fn write_json(&self, out: &mut String) {
        crate::base::json::object(out)
            .field("panel", &self.panel)
            .field("level", &self.level)
            .field("seed", &self.seed)
            .field("state", &self.state)
            .field("statement", &self.statement)
            .field("answer", &self.answer)
            .field("key", &self.key)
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
        key: p.key.to_string(),
        label: p.label.map(str::to_string),
        formula: p
            .given
            .map(|g| vec![vec![g.mathml(true)]])
            .unwrap_or_default(),
    })
}

/// The interpolation panel's: it is a half of its own, not an operation of a registry.
const INTERPOLATE: &str = "interpolate";

const COUNT: usize = transformations::PRACTICE.len() + rotations::PRACTICE.len() + 1;

/// The panels that have exercises: the operations with a `practice` column in the two
/// registries (transformations/mod.rs, rotations/mod.rs), and the interpolation panel.
pub const PANELS: &[&str] = &{
    let mut all = [""; COUNT];
    let mut i = 0;
    while i < transformations::PRACTICE.len() {
        all[i] = transformations::PRACTICE[i];
        i += 1;
    }
    let mut j = 0;
    while j < rotations::PRACTICE.len() {
        all[i + j] = rotations::PRACTICE[j];
        j += 1;
    }
    all[COUNT - 1] = INTERPOLATE;
    all
};

/// An exercise of `panel`, drawn by its operation's generator.
fn draw(
    panel: &str,
    level: u8,
    d: &mut Dice,
    unit: AngleUnit,
    wxyz: bool,
) -> Result<Practice, FieldError> {
    if panel == INTERPOLATE {
        return Ok(interpolation::practice(level, d, unit));
    }
    transformations::practice(panel, level, d, unit, wxyz)
        .or_else(|| rotations::practice(panel, level, d, unit, wxyz))
        .ok_or_else(|| {
            FieldError::new(
                "panel",
                say!(
                    "There are no exercises for this panel yet ({0})",
                    panel.to_string()
                ),
            )
        })
}
