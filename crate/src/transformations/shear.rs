//! Shear in the six planes (the lecture's H_xy(θ): x′ = x + y·cot θ).
//!
//! `H_ab` changes coordinate `a` in proportion to coordinate `b`: a′ = a + k·b, so the factor k
//! sits in row a, column b. Given as the lecture's angle θ (measured from the a axis to the
//! sheared b axis), k = cot θ: 90° is the identity, 0° and 180° are undefined (the b axis would
//! be laid flat). transformations.py's `shear_matrix` takes tan φ of the angle φ = 90° − θ
//! measured from the upright axis instead.

use glam::DMat4;

use crate::base::matrix::{self, rows, Rows4};
use crate::base::units::AngleUnit;
use crate::context::{Built, Settings, Transformation};
use crate::messages::errors::FieldError;
use crate::steps::math::Node;
use crate::steps::Builder;
use crate::text::input;

/// A shear plane: the first letter is the coordinate that changes, the second the one it is
/// proportional to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShearPlane {
    Xy,
    Xz,
    Yx,
    Yz,
    Zx,
    Zy,
}

crate::json_names!(ShearPlane {
    "xy" => ShearPlane::Xy,
    "xz" => ShearPlane::Xz,
    "yx" => ShearPlane::Yx,
    "yz" => ShearPlane::Yz,
    "zx" => ShearPlane::Zx,
    "zy" => ShearPlane::Zy,
});

impl ShearPlane {
    pub const ALL: [ShearPlane; 6] = [
        ShearPlane::Xy,
        ShearPlane::Xz,
        ShearPlane::Yx,
        ShearPlane::Yz,
        ShearPlane::Zx,
        ShearPlane::Zy,
    ];

    /// (row, column): the coordinate that changes and the one it follows.
    pub fn indices(self) -> (usize, usize) {
        match self {
            ShearPlane::Xy => (0, 1),
            ShearPlane::Xz => (0, 2),
            ShearPlane::Yx => (1, 0),
            ShearPlane::Yz => (1, 2),
            ShearPlane::Zx => (2, 0),
            ShearPlane::Zy => (2, 1),
        }
    }

    pub fn letters(self) -> (&'static str, &'static str) {
        let l = ["x", "y", "z"];
        let (i, j) = self.indices();
        (l[i], l[j])
    }
}

/// How the amount of shear is given.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ShearBy {
    /// The lecture's angle θ; the factor is cot θ.
    #[default]
    Angle,
    /// The factor k directly.
    Factor,
}

crate::json_names!(ShearBy { "angle" => ShearBy::Angle, "factor" => ShearBy::Factor });

#[derive(Clone, Debug)]
pub struct ShearRequest {
    pub plane: ShearPlane,
    pub by: ShearBy,
    /// θ (in the request's angle unit) or k, as typed.
    pub value: String,
}

impl crate::base::json::FromJson for ShearRequest {
    fn from_json(v: &crate::base::json::Json) -> Result<Self, String> {
        let o = v.object()?;
        Ok(ShearRequest {
            plane: o.get("plane")?,
            by: o.or_default("by")?,
            value: o.get("value")?,
        })
    }
}

impl crate::context::Mistakes for ShearRequest {
    fn negated(&self) -> Self {
        self.clone()
    }
    /// A shear's sign: −k (or the angle measured the other way, cot(−θ) = −cot θ).
    fn mistakes(&self, _: AngleUnit) -> Vec<crate::context::Mistake<Self>> {
        let wrong = ShearRequest {
            value: crate::context::negated_text(&self.value),
            ..self.clone()
        };
        vec![crate::context::Mistake::Request("The shear has the wrong sign: x′ = x + k·y with k = cot θ, positive for θ below 90° (θ is measured from the x axis)".into(), wrong)]
    }
}

/// The shear matrix with factor `k` in `plane`, rows as on paper.
pub fn shear_rows(plane: ShearPlane, k: f64) -> Rows4 {
    let mut r = matrix::rows(&DMat4::IDENTITY);
    let (i, j) = plane.indices();
    r[i][j] = k;
    r
}

/// (k, θ in radians, θ as typed or None when k was given).
fn read(req: &ShearRequest, s: &Settings) -> Result<(f64, f64, Option<f64>), FieldError> {
    match req.by {
        ShearBy::Factor => {
            let k = input::number("value", "The shear factor k", &req.value, s.reader())?;
            Ok((k, 1.0_f64.atan2(k), None))
        }
        ShearBy::Angle => {
            let (theta, typed) = s.angle("value", "The shear angle θ", &req.value)?;
            // In degrees, multiples of 90° are decided exactly (sin 180° is 1.2e-16 in f64).
            let (quarter, rem) = match s.unit {
                AngleUnit::Deg if typed % 90.0 == 0.0 => (true, (typed / 90.0).rem_euclid(2.0)),
                _ => (false, 0.0),
            };
            let flat = if quarter {
                rem == 0.0
            } else {
                theta.sin().abs() < 1e-15
            };
            if flat {
                return Err(FieldError::new(
                    "value",
                    crate::say!(
                        "The shear angle θ is {0}{1}: cot θ is undefined there, because the sheared axis would lie flat on the other one (use 90° for no shear)",
                        s.display.text(typed),
                        s.unit.text()
                    ),
                ));
            }
            let k = if quarter {
                0.0
            } else {
                theta.cos() / theta.sin()
            };
            Ok((k, theta, Some(typed)))
        }
    }
}

/// A shear, read from its request.
pub struct Shear<'a> {
    req: &'a ShearRequest,
    s: Settings,
    read: (f64, f64, Option<f64>),
    built: Built,
}

impl<'a> Shear<'a> {
    pub fn parse(req: &'a ShearRequest, s: &Settings) -> Result<Self, FieldError> {
        let read = read(req, s)?;
        let (k, _, typed) = read;
        let (a, c) = req.plane.letters();
        let arg = match typed {
            Some(t) => s.typed_angle(t),
            None => crate::formula!("k = #", s.num(k)),
        };
        let built = Built {
            matrix: matrix::from_rows(&shear_rows(req.plane, k)),
            symbol: format!("H_{{{a}{c}}}"),
            label: crate::formula!("H_{##}(#)", a, c, arg),
        };
        Ok(Shear {
            req,
            s: s.clone(),
            read,
            built,
        })
    }
}

fn symbolic(plane: ShearPlane, entry: &'static str) -> Node {
    let mut r: Vec<Vec<Node>> = (0..4)
        .map(|i| {
            (0..4)
                .map(|j| Node::Number(if i == j { "1" } else { "0" }.into()))
                .collect()
        })
        .collect();
    let (i, j) = plane.indices();
    r[i][j] = Node::from(entry);
    Node::matrix(r)
}

impl Transformation for Shear<'_> {
    crate::built_accessors!();

    fn explain(&self, b: &mut Builder) -> Result<(), FieldError> {
        let (req, s, built) = (self.req, &self.s, self.built.clone());
        let (k, theta, typed) = self.read;
        let (a, c) = req.plane.letters();
        let deg = theta.to_degrees();
        match typed {
        Some(t) => b.step(
            "The shear factor from the angle",
            crate::say!("θ is the angle between the {0} axis and the sheared {1} axis; a point at height {1} moves by {1}·cot θ along {0}, so 90° is no shear.", a, c),
            crate::formula!("\\tan\\theta = \\frac{#}{#' - #} \\;\\Rightarrow\\; \\cot\\theta = \\frac{#' - #}{#}", c, a, a, a, a, c),
            crate::formula!("\\theta = #,\\quad \\cot\\theta = #", s.typed_angle(t), b.num(k)),
            vec![b.scalar("\\theta", theta).keyed("theta"), b.scalar("\\cot\\theta", k).keyed("cot_theta")],
        ),
        None => b.step(
            "The shear factor",
            crate::say!("The factor k is given directly; it is cot θ for the angle θ = {0}° between the {1} axis and the sheared {2} axis.", b.display().text(deg), a, c),
            "k = \\cot\\theta \\;\\Leftrightarrow\\; \\theta = \\operatorname{arccot} k",
            crate::formula!("k = #,\\quad \\theta = #^\\circ", b.num(k), b.num(deg)),
            vec![b.scalar("k", k).keyed("k"), b.scalar("\\theta", theta).keyed("theta")],
        ),
    }
        let r = rows(&built.matrix);
        let sym = &Node::label(&built.symbol);
        b.step(
        crate::say!("The shear matrix H{0}{1}", a, c),
        crate::say!("Only {0} changes: {0}′ = {0} + {1}·cot θ; the other coordinates stay, so cot θ sits in row {0}, column {1}.", a, c),
        crate::formula!("#(\\theta) = #,\\quad #' = # + #\\cot\\theta", sym, symbolic(req.plane, "\\cot\\theta"), a, a, c),
        crate::formula!("# = #", sym, b.mat(&r)),
        vec![b.matrix(&built.symbol, &r).keyed("h")],
    );
        let inv = shear_rows(req.plane, -k);
        b.step(
            "The inverse",
            crate::say!(
                "Shearing back by −cot θ (the angle 180° − θ) undoes it: {0} = {0}′ − {1}·cot θ.",
                a,
                c
            ),
            crate::formula!(
                "#^{-1}(\\theta) = #(180^\\circ - \\theta) = #",
                sym,
                sym,
                symbolic(req.plane, "-\\cot\\theta")
            ),
            crate::formula!("#^{-1} = #", sym, b.mat(&inv)),
            vec![b
                .matrix(&format!("{}^{{-1}}", built.symbol), &inv)
                .keyed("inverse")],
        );
        Ok(())
    }
}

/// Exercises: 1 a shear by a factor k; 2 by the lecture's angle θ (k = cot θ); 3 the shear that
/// undoes one given by θ (k = −cot θ, that is 180° − θ).
pub fn practice(
    level: u8,
    dice: &mut crate::practice::Dice,
    unit: AngleUnit,
) -> crate::practice::Practice {
    use crate::practice::{shown, typed, Angle, Practice, State};
    let plane = dice.pick(&ShearPlane::ALL);
    let (a, b) = plane.letters();
    let name = format!("{a}{b}");
    let mut m = DMat4::IDENTITY;
    let (i, j) = plane.indices();
    if level == 1 {
        let k = dice.pick(&[-3.0, -2.0, -1.5, -1.0, -0.5, 0.5, 1.0, 1.5, 2.0, 3.0]);
        m.col_mut(j)[i] = k;
        return Practice::matrix(
            State::editor(vec![
                ("plane", State::text(name.clone())),
                ("by", State::text("factor")),
                ("value", State::text(typed(k))),
            ]),
            crate::say!(
                "Write the 4×4 shear matrix in which {0}′ = {0} + k·{1}, with k = {2}.",
                a,
                b,
                shown(k)
            ),
            m,
        );
    }
    // cot θ from the exact table: θ in (0°, 180°) without 90° (no shear there).
    let theta = Angle(dice.pick(&[30, 45, 60, 120, 135, 150]));
    let (c, s) = theta.cos_sin();
    if level == 2 {
        m.col_mut(j)[i] = c / s;
        return Practice::matrix(
            State::editor(vec![
                ("plane", State::text(name.clone())),
                ("by", State::text("angle")),
                ("value", State::text(theta.field(unit))),
            ]),
            crate::say!("Write the 4×4 shear matrix H_{0}(θ) of the lecture, {1}′ = {1} + {2}·cot θ, with θ = {3}.", name, a, b, theta.shown(unit)),
            m,
        );
    }
    let undo = Angle(180 - theta.0);
    m.col_mut(j)[i] = -c / s;
    Practice::matrix(
        State::editor(vec![
            ("plane", State::text(name.clone())),
            ("by", State::text("angle")),
            ("value", State::text(undo.field(unit))),
        ]),
        crate::say!("Write the 4×4 matrix that undoes the shear H_{0}(θ), {1}′ = {1} + {2}·cot θ, with θ = {3}.", name, a, b, theta.shown(unit)),
        m,
    )
}
