//! The step model: one serialisable shape for every operation's derivation.
//!
//! A [`Derivation`] is an ordered list of [`Step`]s plus the final values and the conventions the
//! result assumes. Each step has a title, one sentence of explanation, its formula in LaTeX (the
//! symbolic form, then the numbers substituted) and the values it produced.
//!
//! LaTeX is built only by the core, from its own numbers (through [`crate::base::format`]) and its own
//! labels, never from user text.

/// The stable keys of the step values and results the page reads (the 3D view, the code
/// snippets), exported in the schema: a key is never a label, which is for display only. Every
/// other step value and result carries a key of its own too (crate/tests/schema.rs holds them).
pub mod keys {
    /// The axis of a rotation (a unit vector, or as typed).
    pub const AXIS: &str = "axis";
    /// The point P0 the 7-matrix method moves to the origin.
    pub const P0: &str = "p0";
    /// The fixed point of a pivot or a scale about a point.
    pub const PIVOT: &str = "pivot";
    /// The Euler angles in radians.
    pub const EULER_ANGLES: &str = "angles";
    /// A transformed point's result: this, then its number from 1 (`point.1`).
    pub const POINT: &str = "point.";
    /// The main result of the transformation half (the matrix M).
    pub const MATRIX: &str = "matrix";
    /// The step values an answer carries: those the page reads.
    pub const READ_BY_THE_PAGE: &[&str] = &[AXIS, P0, PIVOT, EULER_ANGLES];
}

pub mod math;
pub mod numbers;

use crate::base::format::Display;
use crate::base::json::{self, ToJson};
use crate::base::matrix::{Rows3, Rows4};
use crate::messages::sentence::Sentence;
use crate::steps::math::Node;

/// A value a step produced. Every variant carries the raw `f64`s (for copying at full precision)
/// and the formatted strings (for display), so the page never formats a number itself.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Scalar {
        value: f64,
        shown: String,
    },
    Vector {
        values: Vec<f64>,
        shown: Vec<String>,
    },
    /// Row by row, as on paper.
    Matrix {
        rows: Vec<Vec<f64>>,
        shown: Vec<Vec<String>>,
    },
    /// A quaternion: `xyzw` always x, y, z, w; `values` and `shown` in the display `order`.
    Quaternion {
        xyzw: [f64; 4],
        order: String,
        values: Vec<f64>,
        shown: Vec<String>,
    },
}

/// Where x, y, z, w stand in the order the conventions bar shows (and reads) a quaternion:
/// x, y, z, w, or w, x, y, z (`wxyz`). The one place that order is decided.
pub const fn quat_order(wxyz: bool) -> [usize; 4] {
    if wxyz {
        [3, 0, 1, 2]
    } else {
        [0, 1, 2, 3]
    }
}

/// q's components in the bar's order.
pub fn in_order(q: glam::DQuat, wxyz: bool) -> [f64; 4] {
    let a = q.to_array();
    quat_order(wxyz).map(|i| a[i])
}

/// The quaternion of four numbers typed in the bar's order.
pub fn from_order(typed: [f64; 4], wxyz: bool) -> glam::DQuat {
    let mut a = [0.0; 4];
    for (k, i) in quat_order(wxyz).into_iter().enumerate() {
        a[i] = typed[k];
    }
    glam::DQuat::from_array(a)
}

impl Value {
    pub fn scalar(value: f64, d: Display) -> Self {
        Value::Scalar {
            value,
            shown: d.shown(value),
        }
    }

    pub fn vector(values: &[f64], d: Display) -> Self {
        Value::Vector {
            values: values.to_vec(),
            shown: values.iter().map(|&v| d.shown(v)).collect(),
        }
    }

    pub fn quaternion(q: glam::DQuat, wxyz: bool, d: Display) -> Self {
        let xyzw = q.to_array();
        let values = in_order(q, wxyz).to_vec();
        Value::Quaternion {
            xyzw,
            order: if wxyz { "wxyz".into() } else { "xyzw".into() },
            shown: values.iter().map(|&v| d.shown(v)).collect(),
            values,
        }
    }

    pub fn matrix(rows: &Rows4, d: Display) -> Self {
        Self::grid(rows.iter().map(|r| &r[..]), d)
    }

    pub fn matrix3(rows: &Rows3, d: Display) -> Self {
        Self::grid(rows.iter().map(|r| &r[..]), d)
    }

    fn grid<'a>(rows: impl Iterator<Item = &'a [f64]>, d: Display) -> Self {
        let rows: Vec<Vec<f64>> = rows.map(|r| r.to_vec()).collect();
        let shown = rows
            .iter()
            .map(|r| r.iter().map(|&v| d.shown(v)).collect())
            .collect();
        Value::Matrix { rows, shown }
    }
}

/// `{ kind, … }`: `kind` is `scalar`, `vector`, `matrix` or `quaternion`, then the variant's
/// fields.
impl ToJson for Value {
    fn write_json(&self, out: &mut String) {
        let mut o = json::object(out);
        match self {
            Value::Scalar { value, shown } => o
                .field("kind", "scalar")
                .field("value", value)
                .field("shown", shown),
            Value::Vector { values, shown } => o
                .field("kind", "vector")
                .field("values", values)
                .field("shown", shown),
            Value::Matrix { rows, shown } => o
                .field("kind", "matrix")
                .field("rows", rows)
                .field("shown", shown),
            Value::Quaternion {
                xyzw,
                order,
                values,
                shown,
            } => o
                .field("kind", "quaternion")
                .field("xyzw", xyzw)
                .field("order", order)
                .field("values", values)
                .field("shown", shown),
        }
        .end();
    }
}

/// A value with the label it has in the lecture's notation (for example `R_z(\theta)`).
#[derive(Clone, Debug, PartialEq)]
pub struct Named {
    /// A LaTeX label chosen by the core.
    pub label: String,
    pub value: Value,
    /// For a result: `label =` as MathML, for the page (made by [`Derivation::draw`]).
    pub mathml: String,
    /// A stable name that the page and the tests use (`axis`, `p0`, `pivot`, `point.1`): the
    /// label is for display only and may change. Empty when nothing refers to the value.
    pub key: String,
}

/// `{ label, value, mathml?, key? }` (the last two only where not empty).
impl ToJson for Named {
    fn write_json(&self, out: &mut String) {
        json::object(out)
            .field("label", &self.label)
            .field("value", &self.value)
            .some("mathml", &self.mathml)
            .some("key", &self.key)
            .end();
    }
}

impl Named {
    pub fn new(label: &str, value: Value) -> Self {
        Named {
            label: label.into(),
            value,
            mathml: String::new(),
            key: String::new(),
        }
    }

    /// The same value with a stable key. Never inlined: a derivation keys every value, and one
    /// call each keeps those sites small in the wasm module.
    #[inline(never)]
    pub fn keyed(mut self, key: &str) -> Self {
        self.key = key.into();
        self
    }
}

/// One step of a derivation.
#[derive(Clone, Debug, PartialEq)]
pub struct Step {
    pub title: Sentence,
    /// One sentence in plain words.
    pub explanation: Sentence,
    /// The formula in its symbolic form.
    pub symbolic: Node,
    /// The same formula with the numbers substituted; [`Node::none`] when there are none.
    pub numeric: Node,
    pub values: Vec<Named>,
    /// `symbolic` and (if any) `numeric` as MathML Core, for the page (made by
    /// [`Derivation::draw`]): each formula as lines of pieces ([`Node::pieces`]), each piece one
    /// `<math>`, so that a narrow screen wraps a formula where it may be cut.
    pub mathml: Vec<Vec<Vec<String>>>,
}

/// `{ title, explanation, values, mathml }`: the formula trees stay in the core (the page gets
/// their MathML), and so do the values the page does not read: it reads a step's values only by
/// the keys [`keys::READ_BY_THE_PAGE`] (the 3D view's axis and pivot, the snippet's angles), and
/// copies are made by the core from the request, so an answer is smaller and parsed sooner.
impl ToJson for Step {
    fn write_json(&self, out: &mut String) {
        let keyed: Vec<&Named> = self
            .values
            .iter()
            .filter(|v| keys::READ_BY_THE_PAGE.contains(&v.key.as_str()))
            .collect();
        json::object(out)
            .field("title", &self.title)
            .field("explanation", &self.explanation)
            .field("values", &keyed)
            .field("mathml", &self.mathml)
            .end();
    }
}

/// A whole derivation: the steps, the final results and the conventions assumed.
#[derive(Clone, Debug, PartialEq)]
pub struct Derivation {
    pub operation: String,
    pub steps: Vec<Step>,
    /// Things the student must know about this result (for example a gimbal lock).
    pub warnings: Vec<Sentence>,
    pub results: Vec<Named>,
    pub conventions: Vec<Sentence>,
    /// How each field holding an expression was read (`asin(0.5)` → 30°), for the page to show
    /// beside it.
    pub readings: Vec<crate::text::input::Reading>,
}

/// What `compute` and `computeRotation` answer: `{ operation, steps, warnings, results,
/// conventions, readings }`.
impl ToJson for Derivation {
    fn write_json(&self, out: &mut String) {
        json::object(out)
            .field("operation", &self.operation)
            .field("steps", &self.steps)
            .field("warnings", &self.warnings)
            .field("results", &self.results)
            .field("conventions", &self.conventions)
            .field("readings", &self.readings)
            .end();
    }
}

impl Value {
    /// Every number in it is finite.
    pub fn is_finite(&self) -> bool {
        match self {
            Value::Scalar { value, .. } => value.is_finite(),
            Value::Vector { values, .. } | Value::Quaternion { values, .. } => {
                values.iter().all(|v| v.is_finite())
            }
            Value::Matrix { rows, .. } => rows.iter().flatten().all(|v| v.is_finite()),
        }
    }
}

impl Derivation {
    /// Every number in every step and result is finite (no overflow to ∞, no NaN), also those
    /// that appear only in a formula (the formatter is the only source of `\\infty` and `NaN`).
    pub fn is_finite(&self) -> bool {
        // Looked for in the bytes: str's substring search (also for a char outside ASCII) brings
        // core's slicing panic into the lean builds.
        let has = |t: &str, what: &str| {
            t.as_bytes()
                .windows(what.len())
                .any(|w| w == what.as_bytes())
        };
        let text_ok = |t: &str| !has(t, "NaN") && !has(t, "∞");
        self.steps
            .iter()
            .flat_map(|s| &s.values)
            .chain(&self.results)
            .all(|n| n.value.is_finite())
            && self
                .steps
                .iter()
                .all(|s| s.numeric.is_finite() && text_ok(&s.explanation))
    }

    /// The result with this stable key.
    pub fn by_key(&self, key: &str) -> Option<&Value> {
        self.results.iter().find(|n| n.key == key).map(|n| &n.value)
    }
}

/// Builds a [`Derivation`] step by step, with the precision that every number uses.
pub struct Builder {
    display: Display,
    wxyz: bool,
    derivation: Derivation,
}

impl Builder {
    pub fn new(operation: &str, display: Display) -> Self {
        Builder {
            display,
            wxyz: false,
            derivation: Derivation {
                operation: operation.to_string(),
                steps: Vec::new(),
                warnings: Vec::new(),
                results: Vec::new(),
                conventions: Vec::new(),
                readings: Vec::new(),
            },
        }
    }

    pub fn precision(&self) -> u32 {
        self.display.precision
    }

    pub fn display(&self) -> Display {
        self.display
    }

    /// A new builder with the same display settings (for a derivation nested in another).
    pub fn sibling(&self, operation: &str) -> Builder {
        Builder::new(operation, self.display).with_wxyz(self.wxyz)
    }

    /// Show quaternions w first (w, x, y, z) instead of the lecture's x, y, z, w.
    pub fn with_wxyz(mut self, wxyz: bool) -> Self {
        self.wxyz = wxyz;
        self
    }

    pub fn wxyz(&self) -> bool {
        self.wxyz
    }

    /// A quaternion ⟨x, y, z, w⟩ (or ⟨w, x, y, z⟩ in that display order).
    pub fn quat_vec(&self, q: glam::DQuat) -> Node {
        crate::formula!(
            "\\langle # \\rangle",
            self.list_sep(&in_order(q, self.wxyz), ",\\ ")
        )
    }

    pub fn quat(&self, label: &str, q: glam::DQuat) -> Named {
        Named::new(label, Value::quaternion(q, self.wxyz, self.display))
    }

    pub fn warning(&mut self, text: impl Into<Sentence>) {
        self.derivation.warnings.push(text.into());
    }

    /// A number at this derivation's precision (and exact form, where it shows them).
    pub fn num(&self, x: f64) -> Node {
        self.display.node(x)
    }

    /// A number that is never shown as 0 unless it is 0 (tiny values in scientific notation),
    /// for values whose being zero decides a branch.
    pub fn num_nonzero(&self, x: f64) -> Node {
        // A value computed exactly is shown as it is (a true 0 as 0).
        if self.display.exact && crate::base::surd::known_form(x).is_some() {
            return self.display.node(x);
        }
        Node::number(&crate::base::format::number_nonzero(
            x,
            self.display.precision,
        ))
    }

    /// Numbers with `separator` between them (`2, 0, 1`).
    pub fn list_sep(&self, xs: &[f64], separator: &'static str) -> Node {
        self.display.list(xs, separator)
    }

    /// A 4×4 matrix between brackets.
    pub fn mat(&self, rows: &Rows4) -> Node {
        self.display.grid(rows.iter().map(|r| &r[..]))
    }

    /// A 3×3 matrix between brackets.
    pub fn mat3(&self, rows: &Rows3) -> Node {
        self.display.grid(rows.iter().map(|r| &r[..]))
    }

    /// A column vector.
    pub fn column(&self, values: &[f64]) -> Node {
        self.display.column(values)
    }

    pub fn scalar(&self, label: &str, value: f64) -> Named {
        Named::new(label, Value::scalar(value, self.display))
    }

    pub fn vector(&self, label: &str, values: &[f64]) -> Named {
        Named::new(label, Value::vector(values, self.display))
    }

    pub fn matrix(&self, label: &str, rows: &Rows4) -> Named {
        Named::new(label, Value::matrix(rows, self.display))
    }

    pub fn matrix3(&self, label: &str, rows: &Rows3) -> Named {
        Named::new(label, Value::matrix3(rows, self.display))
    }

    /// A step: its formula symbolic (a constant of the core's, or a node) and with the numbers
    /// substituted (`""` for none).
    pub fn step(
        &mut self,
        title: impl Into<Sentence>,
        explanation: impl Into<Sentence>,
        symbolic: impl Into<Node>,
        numeric: impl Into<Node>,
        values: Vec<Named>,
    ) {
        self.derivation.steps.push(Step {
            title: title.into(),
            explanation: explanation.into(),
            symbolic: symbolic.into(),
            numeric: numeric.into(),
            values,
            mathml: Vec::new(),
        });
    }

    /// Appends a step made elsewhere (the operand's derivation, inside an inverse).
    pub fn push(&mut self, step: Step) {
        self.derivation.steps.push(step);
    }

    /// A step whose one value is also a result of the derivation, with its stable `key`.
    pub fn step_and_result(
        &mut self,
        key: &str,
        title: impl Into<Sentence>,
        explanation: impl Into<Sentence>,
        symbolic: impl Into<Node>,
        numeric: impl Into<Node>,
        named: Named,
    ) {
        self.step(title, explanation, symbolic, numeric, vec![named.clone()]);
        self.result(key, named);
    }

    /// Puts the main result first (the operation's matrix, ahead of what its steps added), with
    /// the key `matrix`.
    pub fn main_result(&mut self, named: Named) {
        self.derivation.results.insert(0, named.keyed(keys::MATRIX));
    }

    /// A result, with its stable `key` (what the checker, practice and the tests find it by).
    pub fn result(&mut self, key: &str, named: Named) {
        self.derivation.results.push(named.keyed(key));
    }

    pub fn convention(&mut self, text: impl Into<Sentence>) {
        self.derivation.conventions.push(text.into());
    }

    pub fn finish(self) -> Derivation {
        self.derivation
    }
}

impl Derivation {
    /// Draws every step's formulas and every result's label as MathML, for the page. Only the
    /// derivation the page shows needs it (not the checker's recomputations, not a copy).
    pub fn draw(mut self) -> Derivation {
        for step in &mut self.steps {
            step.mathml = [&step.symbolic, &step.numeric]
                .into_iter()
                .filter(|t| !t.is_empty())
                .map(|t| {
                    t.pieces()
                        .iter()
                        .map(|line| line.iter().map(|p| Node::mathml_of(p, true)).collect())
                        .collect()
                })
                .collect();
        }
        for r in &mut self.results {
            r.mathml = Node::label(&format!("{} =", r.label)).mathml(false);
        }
        self
    }
}
