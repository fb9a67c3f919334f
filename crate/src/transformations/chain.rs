//! A pasted 4×4 matrix, and a chain: an ordered list of any operations multiplied into one
//! matrix, with every partial product. Column vectors: the transformation applied first stands
//! rightmost, M = Mₙ ⋯ M₂·M₁.

use glam::DMat4;

use crate::base::json::{FromJson, Json};
use crate::base::matrix::{from_rows, rows, Rows4};
use crate::context::{Built, Operand, Settings, Transformation};
use crate::messages::errors::FieldError;
use crate::steps::math::Node;
use crate::steps::Builder;
use crate::text::input;

/// The most items one chain may have.
pub const MAX_ITEMS: usize = 32;

#[derive(Clone, Debug)]
pub struct MatrixRequest {
    /// The 16 entries as typed, row by row as on paper.
    pub rows: [[String; 4]; 4],
    /// A pasted matrix (any format of [`crate::text::paste`]); when present it replaces `rows`.
    pub paste: Option<String>,
}

impl FromJson for MatrixRequest {
    fn from_json(v: &Json) -> Result<Self, String> {
        let o = v.object()?;
        Ok(MatrixRequest {
            rows: o.get("rows")?,
            paste: o.opt("paste")?,
        })
    }
}

impl crate::context::Mistakes for MatrixRequest {
    fn negated(&self) -> Self {
        self.clone()
    }
    fn mistakes(&self, _: crate::base::units::AngleUnit) -> Vec<crate::context::Mistake<Self>> {
        Vec::new()
    }
}

fn read_matrix(req: &MatrixRequest, read: input::Reader<'_>) -> Result<Rows4, FieldError> {
    match req.paste.as_deref().map(str::trim) {
        Some(text) if !text.is_empty() => crate::text::paste::matrix4(text, read.unit),
        _ => input::grid("rows", &req.rows, read),
    }
}

/// A matrix as entered (typed or pasted), read from its request.
pub struct Matrix<'a> {
    req: &'a MatrixRequest,
    s: Settings,
    matrix: DMat4,
}

impl<'a> Matrix<'a> {
    pub fn parse(req: &'a MatrixRequest, s: &Settings) -> Result<Self, FieldError> {
        Ok(Matrix {
            req,
            s: s.clone(),
            matrix: from_rows(&read_matrix(req, s.reader())?),
        })
    }
}

impl Transformation for Matrix<'_> {
    fn matrix(&self) -> DMat4 {
        self.matrix
    }

    fn explain(&self, b: &mut Builder) -> Result<(), FieldError> {
        let (req, s) = (self.req, &self.s);
        let r = rows(&self.matrix);
        b.step(
            "The matrix as entered",
            match req
                .paste
                .as_deref()
                .map(str::trim)
                .filter(|t| !t.is_empty())
                .and_then(|t| crate::text::paste::parse(t, s.unit).ok())
            {
                Some(p) => crate::say!(
                    "Read as a {0} ({1}×{2}), row by row as on paper.",
                    p.format.name(),
                    p.shape().0,
                    p.shape().1
                ),
                None => "Read row by row, as on paper.".into(),
            },
            "M = [m_{ij}]",
            crate::formula!("M = #", b.mat(&r)),
            vec![b.matrix("M", &r).keyed("m")],
        );
        Ok(())
    }
}

#[derive(Clone, Debug)]
pub struct ChainRequest<O> {
    /// The items in the order they are applied: item 1 acts first.
    pub items: Vec<O>,
}

impl<O: FromJson> FromJson for ChainRequest<O> {
    fn from_json(v: &Json) -> Result<Self, String> {
        Ok(ChainRequest {
            items: v.object()?.get("items")?,
        })
    }
}

impl<O: Operand + Clone> crate::context::Mistakes for ChainRequest<O> {
    fn negated(&self) -> Self {
        ChainRequest {
            items: self.items.iter().map(Operand::negated).collect(),
        }
    }
    /// The product in the other order.
    fn mistakes(&self, _: crate::base::units::AngleUnit) -> Vec<crate::context::Mistake<Self>> {
        let mut items = self.items.clone();
        items.reverse();
        vec![crate::context::Mistake::Request("The multiplication order is reversed: with column vectors the first transformation stands rightmost, M = Mₙ ⋯ M₁".into(), ChainRequest { items })]
    }
}

/// Each item's matrix, with errors renamed to `items.N.field`.
fn build_items<O: Operand>(req: &ChainRequest<O>, s: &Settings) -> Result<Vec<Built>, FieldError> {
    if req.items.is_empty() {
        return Err(FieldError::new(
            "items",
            "The chain is empty: add at least one transformation",
        ));
    }
    if req.items.len() > MAX_ITEMS {
        return Err(FieldError::new(
            "items",
            crate::say!(
                "The chain has {0} transformations; at most {1} are allowed",
                req.items.len(),
                MAX_ITEMS
            ),
        ));
    }
    req.items
        .iter()
        .enumerate()
        .map(|(k, item)| {
            if item.is_chain() {
                return Err(FieldError::new(
                    &format!("items.{}", k),
                    crate::say!("Transformation {0}: a chain cannot contain another chain; paste its matrix instead", k + 1),
                ));
            }
            let prefix = format!("items.{k}");
            s.readings.within(&prefix, || item.build(s))
                .map_err(|e| e.within(&prefix, Some(crate::say!("Transformation {0}", k + 1))))
        })
        .collect()
}

/// M = Mₙ ⋯ M₁ for items given in the order they are applied.
pub fn product(items: &[Built]) -> DMat4 {
    items
        .iter()
        .fold(DMat4::IDENTITY, |acc, it| it.matrix * acc)
}

/// A chain of transformations, read from its request (each item read once).
pub struct Chain {
    items: Vec<Built>,
}

impl Chain {
    pub fn parse<O: Operand>(req: &ChainRequest<O>, s: &Settings) -> Result<Self, FieldError> {
        Ok(Chain {
            items: build_items(req, s)?,
        })
    }
}

fn item_symbol(k: usize) -> String {
    format!("M_{{{}}}", k + 1)
}

impl Transformation for Chain {
    fn matrix(&self) -> DMat4 {
        product(&self.items)
    }

    fn explain(&self, b: &mut Builder) -> Result<(), FieldError> {
        let items = &self.items;
        let n = items.len();
        let written: Vec<String> = (0..n).rev().map(item_symbol).collect();
        let mut defs = Vec::new();
        let mut values = Vec::new();
        for (k, it) in items.iter().enumerate() {
            let r = rows(&it.matrix);
            defs.push(crate::formula!(
                "# = # = #",
                Node::label(&item_symbol(k)),
                &it.label,
                b.mat(&r)
            ));
            values.push(
                b.matrix(&item_symbol(k), &r)
                    .keyed(&format!("item.{}", k + 1)),
            );
        }
        b.step(
        "The transformations, in the order they act",
        "With column vectors (p′ = M·p) the first transformation stands rightmost: M₁ acts first, so the product is written Mₙ ⋯ M₂·M₁.",
        crate::formula!("M = #", Node::label(&written.join("\\,"))),
        crate::steps::math::Node::lines(defs),
        values,
    );
        let mut acc = DMat4::IDENTITY;
        let mut numeric = Vec::new();
        let mut partials = Vec::new();
        for (k, it) in items.iter().enumerate() {
            acc = it.matrix * acc;
            let label: String = (0..=k).rev().map(item_symbol).collect();
            numeric.push(crate::formula!(
                "# = #",
                Node::label(&label),
                b.mat(&rows(&acc))
            ));
            partials.push(
                b.matrix(&label, &rows(&acc))
                    .keyed(&format!("partial.{}", k + 1)),
            );
        }
        b.step(
        "Multiply, one transformation at a time",
        "Each partial product puts the next transformation on the left of what has been done so far.",
        crate::formula!("M = #", Node::label(&written.join("\\,"))),
        crate::steps::math::Node::lines(numeric),
        partials,
    );
        crate::transformations::inverse::determinant_step(b, &acc);
        Ok(())
    }
}

/// Exercises: 1 a translation, then a quarter turn; 2 a translation, a rotation by a multiple of
/// 30° or 45°, then a scale; 3 the pivot slide as a chain, T(−pf), Rz(θ), T(pf). The answer is
/// the product Mₙ⋯M₁ (item 1 acts first) of the items' closed forms.
pub fn practice(
    level: u8,
    dice: &mut crate::practice::Dice,
    unit: crate::base::units::AngleUnit,
) -> crate::practice::Practice {
    use crate::practice::{elementary, translation, tuple, Angle, Practice, State};
    let letters = ["x", "y", "z"];
    let translate = |d: [f64; 3]| {
        State::Object(vec![
            ("op", State::text("translate")),
            ("values", State::Object(vec![("d", State::vec3(d))])),
        ])
    };
    let rotate = |k: usize, a: Angle| {
        State::Object(vec![
            ("op", State::text("rotate")),
            (
                "values",
                State::Object(vec![
                    ("axis", State::text(letters[k])),
                    ("angle", State::text(a.field(unit))),
                ]),
            ),
        ])
    };
    // Drawn again until the order matters: the product in the other order is another matrix
    // (a translation along the rotation's axis commutes with it; a pivot at the origin is none).
    loop {
        let d = dice.ints3(-3, 3).map(|k| k as f64);
        let k = if level == 3 {
            2
        } else {
            dice.below(3) as usize
        };
        let theta = Angle(match level {
            1 => dice.pick(&[90, 180, -90]),
            _ => dice.standard(),
        });
        let (c, s) = theta.cos_sin();
        let r = elementary(k, c, s);
        let items = |xs: Vec<State>| State::editor(vec![("items", State::List(xs))]);
        let (p, other) = match level {
            1 => (
                Practice::matrix(
                    items(vec![translate(d), rotate(k, theta)]),
                    crate::say!("Write the 4×4 matrix of the chain: first translate by d = {0}, then rotate by R{1}({2}).", tuple(&d), letters[k], theta.shown(unit)),
                    r * translation(d),
                ),
                translation(d) * r,
            ),
            2 => {
                let sc = [dice.pick(&[0.5, 2.0, 3.0, 1.0]), dice.pick(&[0.5, 2.0, 1.0]), dice.pick(&[2.0, 1.0, 0.5])];
                let scale = State::Object(vec![
                    ("op", State::text("scale")),
                    ("values", State::Object(vec![("s", State::vec3(sc)), ("about", State::text("origin"))])),
                ]);
                let sm = glam::DMat4::from_scale(glam::DVec3::from_array(sc));
                (
                    Practice::matrix(
                        items(vec![translate(d), rotate(k, theta), scale]),
                        crate::say!("Write the 4×4 matrix of the chain: first translate by d = {0}, then rotate by R{1}({2}), then scale by s = {3} about the origin.", tuple(&d), letters[k], theta.shown(unit), tuple(&sc)),
                        sm * r * translation(d),
                    ),
                    translation(d) * r * sm,
                )
            }
            _ => {
                let pf = [d[0], d[1], 0.0];
                let back = pf.map(|x| -x);
                (
                    Practice::matrix(
                        items(vec![translate(back), rotate(2, theta), translate(pf)]),
                        crate::say!("Write the 4×4 matrix of the chain that rotates by {0} about the z axis through pf = {1}: T(−pf), then Rz(θ), then T(pf).", theta.shown(unit), tuple(&pf)),
                        translation(pf) * r * translation(back),
                    ),
                    translation(back) * r * translation(pf),
                )
            }
        };
        let other: Vec<Vec<f64>> = crate::base::matrix::rows(&other)
            .iter()
            .map(|r| r.to_vec())
            .collect();
        let differ = other
            .iter()
            .flatten()
            .zip(p.answer.iter().flatten())
            .any(|(a, b)| (a - b).abs() > 1e-9);
        if differ {
            return p;
        }
    }
}
