//! Practice: fresh exercises in the lecture's style, reproducible from a seed. Each operation's
//! module holds its own generator (`practice(level, dice, unit)`, next to the code that computes
//! it); this module holds what they share: the dice, the standard angles with their exact cosines
//! and sines, the directions whose length is whole, the closed forms the answers are written
//! with, and the panel state an exercise loads (the shape of a lecture example's).
//!
//! An exercise states its inputs in words, loads them into the panel, and carries its answer
//! computed here from exact values (cos 60° = 1/2 from the table, not from `cos`), so that a test
//! can hold the panel's own computation to it (crate/tests/practice.rs, 1,000 seeds per panel and
//! level). Numbers are chosen so that every entry of the answer has an exact form: angles from one
//! family only (multiples of 30°, whose cosines and sines lie in ℚ(√3), or of 45°, in ℚ(√2)),
//! small integers, and directions such as (1, 2, 2) of length 3.

use glam::{DMat4, DVec3, DVec4};

use crate::base::matrix::rows;
use crate::base::random::SplitMix64;
use crate::base::units::AngleUnit;
use crate::messages::sentence::Sentence;

/// The levels of every panel: 1 the slide's own case, 2 the general case, 3 the case the slide
/// warns about (an inverse, d = 0, a mirror, the lecture's product order …).
pub const LEVELS: u8 = 3;

/// The dice of one exercise: SplitMix64 from its seed (the same numbers on every machine).
pub struct Dice(SplitMix64);

impl Dice {
    pub fn new(seed: u32) -> Dice {
        Dice(SplitMix64(u64::from(seed)))
    }

    /// Uniform in 0..n (n ≥ 1), by rejection (no modulo bias).
    pub fn below(&mut self, n: u64) -> u64 {
        let n = n.max(1);
        let zone = u64::MAX - u64::MAX % n;
        loop {
            let x = self.0.next_u64();
            if x < zone {
                return x % n;
            }
        }
    }

    /// Uniform in lo..=hi.
    pub fn int(&mut self, lo: i64, hi: i64) -> i64 {
        lo + self.below((hi - lo + 1) as u64) as i64
    }

    /// Uniform in lo..=hi without 0.
    pub fn nonzero(&mut self, lo: i64, hi: i64) -> i64 {
        loop {
            let k = self.int(lo, hi);
            if k != 0 {
                return k;
            }
        }
    }

    pub fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
        xs[self.below(xs.len() as u64) as usize]
    }

    pub fn coin(&mut self) -> bool {
        self.below(2) == 1
    }

    /// A multiple of 30° or of 45° (one family, so that every entry keeps one radical), in degrees.
    pub fn standard(&mut self) -> i64 {
        let family = if self.coin() { THIRTIES } else { FORTY_FIVES };
        self.pick(family)
    }

    /// A coordinate axis as a direction, (1, 0, 0), (0, 1, 0) or (0, 0, 1), negated at random
    /// where `signed`.
    pub fn coordinate_axis(&mut self, signed: bool) -> [f64; 3] {
        let mut a = [0.0; 3];
        let k = self.below(3) as usize;
        a[k] = if signed && self.coin() { -1.0 } else { 1.0 };
        a
    }

    /// Three small integers in lo..=hi, not all 0.
    pub fn ints3(&mut self, lo: i64, hi: i64) -> [i64; 3] {
        loop {
            let v = [self.int(lo, hi), self.int(lo, hi), self.int(lo, hi)];
            if v != [0, 0, 0] {
                return v;
            }
        }
    }
}

/// A standard angle in whole degrees.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Angle(pub i64);

/// Multiples of 30° and of 90°: cosines and sines in ℚ(√3).
pub const THIRTIES: &[i64] = &[30, 60, 90, 120, 150, 180, 210, 240, 270, 300, 330];
/// Multiples of 45°: cosines and sines in ℚ(√2).
pub const FORTY_FIVES: &[i64] = &[45, 90, 135, 180, 225, 270, 315];
/// The slide's angles.
pub const FIRST: &[i64] = &[30, 45, 60, 90];

impl Angle {
    /// cos θ and sin θ from their exact values (√2/2, √3/2, 1/2), not from `cos` and `sin`.
    pub fn cos_sin(self) -> (f64, f64) {
        let d = self.0.rem_euclid(360);
        let (r2, r3) = (2f64.sqrt() / 2.0, 3f64.sqrt() / 2.0);
        // The first quadrant, then its reflections.
        let first = |a: i64| match a {
            0 => (1.0, 0.0),
            30 => (r3, 0.5),
            45 => (r2, r2),
            60 => (0.5, r3),
            _ => (0.0, 1.0),
        };
        match d {
            0..=90 => first(d),
            91..=180 => {
                let (c, s) = first(180 - d);
                (-c, s)
            }
            181..=270 => {
                let (c, s) = first(d - 180);
                (-c, -s)
            }
            _ => {
                let (c, s) = first(360 - d);
                (c, -s)
            }
        }
    }

    /// As typed into a field in `unit`: `60`, or `pi/3` in radians.
    pub fn field(self, unit: AngleUnit) -> String {
        match unit {
            AngleUnit::Deg => self.0.to_string(),
            AngleUnit::Rad => {
                let (p, q) = pi_fraction(self.0);
                match (p, q) {
                    (0, _) => "0".into(),
                    (1, 1) => "pi".into(),
                    (-1, 1) => "-pi".into(),
                    (p, 1) => format!("{p}*pi"),
                    (1, q) => format!("pi/{q}"),
                    (-1, q) => format!("-pi/{q}"),
                    (p, q) => format!("{p}*pi/{q}"),
                }
            }
        }
    }

    /// As a statement shows it: `60°`, or `π/3` in radians.
    pub fn shown(self, unit: AngleUnit) -> String {
        match unit {
            AngleUnit::Deg => format!("{}°", minus(self.0)),
            AngleUnit::Rad => self
                .field(unit)
                .replace("*pi", "π")
                .replace("pi", "π")
                .replace('-', "−"),
        }
    }
}

/// degrees/180 as a reduced fraction p/q.
fn pi_fraction(degrees: i64) -> (i64, i64) {
    let g = gcd(degrees.abs(), 180).max(1);
    (degrees / g, 180 / g)
}

fn gcd(a: i64, b: i64) -> i64 {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

/// An integer with a true minus sign.
fn minus(k: i64) -> String {
    if k < 0 {
        format!("−{}", -k)
    } else {
        k.to_string()
    }
}

/// A number as a statement shows it (halves and quarters as decimals, a true minus).
pub fn shown(x: f64) -> String {
    crate::base::format::number(x, 6).replace('-', "−")
}

/// A number as typed into a field.
pub fn typed(x: f64) -> String {
    crate::base::format::number(x, 6)
}

/// (x, y, z) as a statement shows it.
pub fn tuple(v: &[f64]) -> String {
    let parts: Vec<String> = v.iter().map(|&x| shown(x)).collect();
    format!("({})", parts.join(", "))
}

/// Directions whose length is whole: a² + b² + c² = n². Only n ≤ 5: the entries of a rotation
/// about v/n have n² (times 2) in their denominators, and the exact forms go to 100.
const WHOLE: &[([i64; 3], i64)] = &[([1, 2, 2], 3), ([0, 3, 4], 5), ([0, 0, 1], 1)];

/// A direction of whole length (components permuted, signs at random) and that length.
pub fn whole_direction(dice: &mut Dice) -> ([f64; 3], f64) {
    let (v, n) = dice.pick(WHOLE);
    let perm = dice.pick(&[
        [0, 1, 2],
        [0, 2, 1],
        [1, 0, 2],
        [1, 2, 0],
        [2, 0, 1],
        [2, 1, 0],
    ]);
    let mut out = [0.0; 3];
    for (k, &i) in perm.iter().enumerate() {
        let sign = if dice.coin() { -1.0 } else { 1.0 };
        out[k] = sign * v[i] as f64;
    }
    (out, n as f64)
}

/// Rx(θ), Ry(θ), Rz(θ) written out from cos θ and sin θ (axis 0, 1, 2).
pub fn elementary(axis: usize, c: f64, s: f64) -> DMat4 {
    let r = match axis {
        0 => [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]],
        1 => [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]],
        _ => [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
    };
    from3(r)
}

/// The rotation by θ about the unit axis u, entry by entry: R = c·I + s·[u]× + (1 − c)·u uᵀ.
pub fn about(u: [f64; 3], c: f64, s: f64) -> DMat4 {
    let [x, y, z] = u;
    let k = 1.0 - c;
    from3([
        [c + k * x * x, k * x * y - s * z, k * x * z + s * y],
        [k * x * y + s * z, c + k * y * y, k * y * z - s * x],
        [k * x * z - s * y, k * y * z + s * x, c + k * z * z],
    ])
}

fn from3(r: [[f64; 3]; 3]) -> DMat4 {
    DMat4::from_cols(
        DVec4::new(r[0][0], r[1][0], r[2][0], 0.0),
        DVec4::new(r[0][1], r[1][1], r[2][1], 0.0),
        DVec4::new(r[0][2], r[1][2], r[2][2], 0.0),
        DVec4::W,
    )
}

pub fn translation(d: [f64; 3]) -> DMat4 {
    DMat4::from_translation(DVec3::from_array(d))
}

/// A panel state, built from the core's own numbers and names (never from typed text): strings,
/// lists and objects, written as JSON.
#[derive(Clone, Debug, PartialEq)]
pub enum State {
    Text(String),
    Bool(bool),
    List(Vec<State>),
    Object(Vec<(&'static str, State)>),
}

impl State {
    pub fn text(s: impl Into<String>) -> State {
        State::Text(s.into())
    }

    /// Three numbers as typed.
    pub fn vec3(v: [f64; 3]) -> State {
        State::List(v.iter().map(|&x| State::text(typed(x))).collect())
    }

    /// `{ "editor": …, "points": [] }`, as a lecture example's state.
    pub fn editor(fields: Vec<(&'static str, State)>) -> State {
        State::Object(vec![
            ("editor", State::Object(fields)),
            ("points", State::List(Vec::new())),
        ])
    }

    pub fn json(&self) -> String {
        crate::base::json::ToJson::to_json(self)
    }
}

/// The state as JSON, through the writer of the core's answers.
impl crate::base::json::ToJson for State {
    fn write_json(&self, out: &mut String) {
        match self {
            State::Text(s) => s.write_json(out),
            State::Bool(b) => b.write_json(out),
            State::List(xs) => xs.write_json(out),
            State::Object(fields) => {
                let mut o = crate::base::json::object(out);
                for (name, x) in fields {
                    o.field(name, x);
                }
                o.end();
            }
        }
    }
}

/// What an operation's generator makes: the state to load, what is asked, and the answer (the
/// result with the key `key`, row by row; a quaternion as one row x, y, z, w).
pub struct Practice {
    pub state: State,
    pub statement: Sentence,
    pub answer: Vec<Vec<f64>>,
    /// The key of the result the answer is checked against (`matrix`, `q.slerp`, …).
    pub key: &'static str,
    /// That result's label where it is not the panel's first (SLERP's q: `q_{\text{slerp}}`),
    /// for a library caller that checks by label.
    pub label: Option<&'static str>,
    /// A formula of the givens, shown under the statement (a matrix to decompose).
    pub given: Option<crate::steps::math::Node>,
}

impl Practice {
    /// An answer row by row (a quaternion as one row x, y, z, w; a vector as a column), the
    /// result with the key `key`.
    pub fn rows(
        key: &'static str,
        state: State,
        statement: Sentence,
        answer: Vec<Vec<f64>>,
    ) -> Practice {
        Practice {
            state,
            statement,
            answer,
            key,
            label: None,
            given: None,
        }
    }

    /// A 4×4 answer: the transformation half's main result M.
    pub fn matrix(state: State, statement: Sentence, m: DMat4) -> Practice {
        Practice::rows(
            crate::steps::keys::MATRIX,
            state,
            statement,
            rows(&m).iter().map(|r| r.to_vec()).collect(),
        )
    }

    /// With the formula `given` under the statement.
    pub fn with_given(mut self, given: crate::steps::math::Node) -> Practice {
        self.given = Some(given);
        self
    }

    /// With the label of the result it is checked against, where that is not the panel's first.
    pub fn labelled(mut self, label: &'static str) -> Practice {
        self.label = Some(label);
        self
    }
}

/// How the answer sheet and the givens show numbers: exact forms, else 6 decimals.
pub const EXACT: crate::base::format::Display = crate::base::format::Display {
    precision: crate::base::format::DEFAULT_PRECISION,
    exact: true,
};

/// Whether every entry is whole or has an exact form ([`crate::base::exact`]), and the answer is
/// not the identity (nothing to compute).
pub fn clean(answer: &[Vec<f64>]) -> bool {
    let whole = |x: f64| (x - x.round()).abs() <= crate::base::exact::TOLERANCE;
    let identity = answer.len() == 4
        && answer.iter().enumerate().all(|(i, r)| {
            r.iter()
                .enumerate()
                .all(|(j, &x)| x == if i == j { 1.0 } else { 0.0 })
        });
    !identity
        && answer
            .iter()
            .flatten()
            .all(|&x| whole(x) || crate::base::exact::exact(x).is_some())
}

/// Hamilton's product a·b of quaternions (x, y, z, w), written out (ij = k).
pub fn hamilton(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    let [ax, ay, az, aw] = a;
    let [bx, by, bz, bw] = b;
    [
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    ]
}

/// A number as typed where its exact form reads back (a paste box of rows): `√3/2`, `-1/2`,
/// `(1+√3)/2`, `2` (no spaces inside, so that a row's entries stay apart).
pub fn typed_exact(x: f64) -> String {
    if (x - x.round()).abs() <= crate::base::exact::TOLERANCE {
        return typed(x.round());
    }
    EXACT.text(x).replace(' ', "")
}

/// Rows of numbers as a paste box holds them: one row per line, entries by commas.
pub fn rows_text(rows: &[Vec<f64>]) -> String {
    rows.iter()
        .map(|r| {
            r.iter()
                .map(|&x| typed_exact(x))
                .collect::<Vec<_>>()
                .join(", ")
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// A quaternion (x, y, z, w) as a statement shows it, exact, in the bar's order.
pub fn quaternion_exact(q: [f64; 4], wxyz: bool) -> String {
    let o = if wxyz { [q[3], q[0], q[1], q[2]] } else { q };
    let parts: Vec<String> = o.iter().map(|&x| EXACT.text(x).replace('-', "−")).collect();
    format!("[{}]", parts.join(", "))
}

/// The quaternion (x, y, z, w) of a turn by `degrees` about the unit axis `u`, from the table
/// (half the angle must be a standard angle).
pub fn turn(u: [f64; 3], degrees: i64) -> [f64; 4] {
    let (c, s) = Angle(degrees / 2).cos_sin();
    [u[0] * s, u[1] * s, u[2] * s, c]
}

/// The exercises of a registry's operations (its lines' `practice` column): [`PRACTICE`] names
/// them and `practice(name, …)` draws the one named with its generator, which lives in the
/// operation's own module.
#[macro_export]
macro_rules! practice_column {
    ($($(#[$attr:meta])* $name:literal |$level:ident, $d:ident, $unit:ident, $wxyz:ident| $draw:expr;)*) => {
        /// The operations with exercises, in the registry's order.
        pub const PRACTICE: &[&str] = &[$($name),*];

        /// An exercise of the operation `name` at `level`, or none where it has no generator.
        #[allow(unused_variables)]
        pub fn practice(
            name: &str,
            level: u8,
            d: &mut $crate::practice::Dice,
            unit: $crate::base::units::AngleUnit,
            wxyz: bool,
        ) -> Option<$crate::practice::Practice> {
            match name {
                $($(#[$attr])* $name => {
                    let ($level, $d, $unit, $wxyz) = (level, &mut *d, unit, wxyz);
                    Some($draw)
                })*
                _ => None,
            }
        }
    };
}
