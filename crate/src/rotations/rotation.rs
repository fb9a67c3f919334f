//! Rotations about the coordinate axes: the lecture's Rx(θ), Ry(θ), Rz(θ), and the check
//! R⁻¹(θ) = R(−θ) = Rᵀ(θ).
//!
//! Right-handed, counter-clockwise for a positive angle when looking from the tip of the axis
//! toward the origin; column vectors (`p' = R·p`).

use glam::DMat4;

use crate::base::matrix::{self, rows, Rows4};
use crate::context::{Settings, Transformation};
use crate::messages::errors::FieldError;
use crate::steps::math::Node;
use crate::steps::Builder;

/// A coordinate axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    X,
    Y,
    Z,
}

crate::json_names!(Axis { "x" => Axis::X, "y" => Axis::Y, "z" => Axis::Z });

impl Axis {
    pub const ALL: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

    /// The axis letter (lowercase), as in the lecture's subscripts.
    pub fn letter(self) -> &'static str {
        match self {
            Axis::X => "x",
            Axis::Y => "y",
            Axis::Z => "z",
        }
    }

    pub fn index(self) -> usize {
        self as usize
    }
}

/// The lecture's matrix for a rotation by `theta` (radians) about `axis`, written out from
/// cos θ and sin θ exactly as on the slides (rows as on paper).
pub fn axis_rows(axis: Axis, theta: f64) -> Rows4 {
    let (s, c) = theta.sin_cos();
    axis_rows_cs(axis, c, s)
}

/// The same matrix from a given cosine and sine (the 7-matrix method has them as ratios).
pub fn axis_rows_cs(axis: Axis, c: f64, s: f64) -> Rows4 {
    match axis {
        Axis::X => [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, c, -s, 0.0],
            [0.0, s, c, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ],
        Axis::Y => [
            [c, 0.0, s, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [-s, 0.0, c, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ],
        Axis::Z => [
            [c, -s, 0.0, 0.0],
            [s, c, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ],
    }
}

/// [`axis_rows_cs`] with exact entries.
pub fn exact_axis_rows(
    axis: Axis,
    c: &crate::base::surd::Surd,
    s: &crate::base::surd::Surd,
) -> Option<crate::base::surd::ExactRows> {
    use crate::base::surd::Surd;
    let (o, i, c, s, m) = (
        Surd::zero(),
        Surd::int(1),
        c.clone(),
        s.clone(),
        s.checked_neg()?,
    );
    Some(match axis {
        Axis::X => [
            [i.clone(), o.clone(), o.clone(), o.clone()],
            [o.clone(), c.clone(), m, o.clone()],
            [o.clone(), s, c, o.clone()],
            [o.clone(), o.clone(), o, i],
        ],
        Axis::Y => [
            [c.clone(), o.clone(), s, o.clone()],
            [o.clone(), i.clone(), o.clone(), o.clone()],
            [m, o.clone(), c, o.clone()],
            [o.clone(), o.clone(), o, i],
        ],
        Axis::Z => [
            [c.clone(), m, o.clone(), o.clone()],
            [s, c, o.clone(), o.clone()],
            [o.clone(), o.clone(), i.clone(), o.clone()],
            [o.clone(), o.clone(), o, i],
        ],
    })
}

/// The rotation by `theta` (radians) about `axis` as a glam matrix.
pub fn axis_matrix(axis: Axis, theta: f64) -> DMat4 {
    matrix::from_rows(&axis_rows(axis, theta))
}

/// The symbolic form of the lecture's matrix for angle `t` (a LaTeX symbol such as `\theta`).
pub fn axis_symbolic(axis: Axis, t: &str) -> Node {
    let t = Node::label(t);
    let (c, sn, ms) = (
        crate::formula!("\\cos#", &t),
        crate::formula!("\\sin#", &t),
        crate::formula!("-\\sin#", &t),
    );
    let (one, zero) = (Node::Number("1".into()), Node::Number("0".into()));
    let m: [[&Node; 3]; 3] = match axis {
        Axis::X => [[&one, &zero, &zero], [&zero, &c, &ms], [&zero, &sn, &c]],
        Axis::Y => [[&c, &zero, &sn], [&zero, &one, &zero], [&ms, &zero, &c]],
        Axis::Z => [[&c, &ms, &zero], [&sn, &c, &zero], [&zero, &zero, &one]],
    };
    let mut all: Vec<Vec<Node>> = m
        .iter()
        .map(|r| r.iter().map(|&e| e.clone()).chain([zero.clone()]).collect())
        .collect();
    all.push(vec![zero.clone(), zero.clone(), zero, one]);
    Node::matrix(all)
}

/// The lecture's component equations for the rotated point, in LaTeX.
fn axis_equations(axis: Axis) -> &'static str {
    match axis {
        Axis::X => "x' = x,\\quad y' = y\\cos\\theta - z\\sin\\theta,\\quad z' = y\\sin\\theta + z\\cos\\theta",
        Axis::Y => "x' = x\\cos\\theta + z\\sin\\theta,\\quad y' = y,\\quad z' = -x\\sin\\theta + z\\cos\\theta",
        Axis::Z => "x' = x\\cos\\theta - y\\sin\\theta,\\quad y' = x\\sin\\theta + y\\cos\\theta,\\quad z' = z",
    }
}

/// A rotation about a coordinate axis, as typed.
#[derive(Clone, Debug)]
pub struct RotateRequest {
    pub axis: Axis,
    /// θ in the request's angle unit.
    pub angle: String,
}

impl crate::base::json::FromJson for RotateRequest {
    fn from_json(v: &crate::base::json::Json) -> Result<Self, String> {
        let o = v.object()?;
        Ok(RotateRequest {
            axis: o.get("axis")?,
            angle: o.get("angle")?,
        })
    }
}

impl crate::context::Mistakes for RotateRequest {
    fn negated(&self) -> Self {
        RotateRequest {
            angle: crate::context::negated_text(&self.angle),
            ..self.clone()
        }
    }
    fn mistakes(&self, _: crate::base::units::AngleUnit) -> Vec<crate::context::Mistake<Self>> {
        Vec::new()
    }
}

/// Rx, Ry or Rz, read from its request.
pub struct Rotation {
    axis: Axis,
    /// θ in radians, and as typed.
    theta: f64,
    typed: f64,
    s: Settings,
}

impl Rotation {
    pub fn parse(req: &RotateRequest, s: &Settings) -> Result<Self, FieldError> {
        let (theta, typed) = s.angle("angle", "The angle θ", &req.angle)?;
        Ok(Rotation {
            axis: req.axis,
            theta,
            typed,
            s: s.clone(),
        })
    }
}

impl Transformation for Rotation {
    fn matrix(&self) -> DMat4 {
        axis_matrix(self.axis, self.theta)
    }

    fn symbol(&self) -> String {
        format!("R_{}(\\theta)", self.axis.letter())
    }

    fn label(&self) -> Node {
        crate::formula!("R_#(#)", self.axis.letter(), self.s.typed_angle(self.typed))
    }

    /// Rx, Ry or Rz with the angle, the symbolic and numeric matrix and the inverse check.
    fn explain(&self, b: &mut Builder) -> Result<(), FieldError> {
        let (s, built, theta, typed) = (&self.s, self.built(), self.theta, self.typed);
        let req = self;
        let a = req.axis.letter();
        let (sin, cos) = theta.sin_cos();
        b.step(
            "The angle",
            "The core works in radians; cos θ and sin θ are all the matrix needs.",
            "\\theta_{\\text{rad}} = \\theta^\\circ \\cdot \\frac{\\pi}{180}",
            crate::formula!(
                "\\theta = # = #\\ \\text{rad},\\quad \\cos\\theta = #,\\quad \\sin\\theta = #",
                s.typed_angle(typed),
                b.num(theta),
                b.num(cos),
                b.num(sin)
            ),
            vec![
                b.scalar("\\theta", theta).keyed("theta"),
                b.scalar("\\cos\\theta", cos).keyed("cos_theta"),
                b.scalar("\\sin\\theta", sin).keyed("sin_theta"),
            ],
        );
        let r = rows(&built.matrix);
        b.step(
        crate::say!("The rotation matrix R{0}(θ)", a),
        crate::say!("A rotation about the {0} axis leaves {0} unchanged and turns the other two coordinates by θ, counter-clockwise seen from the tip of the axis: {1}.", a, axis_equations_plain(req.axis)),
        crate::formula!("# = # \\quad\\Longleftrightarrow\\quad #", Node::label(&built.symbol), axis_symbolic(req.axis, "\\theta"), axis_equations(req.axis)),
        crate::formula!("# = #", Node::label(&built.symbol), b.mat(&r)),
        vec![b.matrix(&built.symbol, &r).keyed("r")],
    );
        let t = rows(&built.matrix.transpose());
        let neg = axis_rows(req.axis, -theta);
        let gap = crate::base::matrix::max_abs_difference(&t, &neg);
        b.step(
        "Check: R⁻¹(θ) = R(−θ) = Rᵀ(θ)",
        "Turning back by −θ undoes the rotation, and for a rotation matrix that is the transpose: cos(−θ) = cos θ and sin(−θ) = −sin θ swap the off-diagonal signs.",
        crate::formula!("R_#^{-1}(\\theta) = R_#(-\\theta) = R_#^{T}(\\theta)", a, a, a),
        crate::formula!("R_#^{T}(\\theta) = #,\\quad \\max|R^T - R(-\\theta)| = #", a, b.mat(&t), b.num(gap)),
        vec![b.matrix(&format!("R_{}^{{-1}}(\\theta)", a), &t).keyed("r_inv"), b.scalar("\\max|R^T - R(-\\theta)|", gap).keyed("inverse_gap")],
    );
        Ok(())
    }
}

fn axis_equations_plain(axis: Axis) -> &'static str {
    match axis {
        Axis::X => "x′ = x, y′ = y cos θ − z sin θ, z′ = y sin θ + z cos θ",
        Axis::Y => "x′ = x cos θ + z sin θ, y′ = y, z′ = −x sin θ + z cos θ",
        Axis::Z => "x′ = x cos θ − y sin θ, y′ = x sin θ + y cos θ, z′ = z",
    }
}

/// Exercises: 1 Rx, Ry or Rz by one of the slide's angles; 2 any multiple of 30° or 45°, either
/// sign; 3 the rotation that undoes one (R(−θ) = R(θ)ᵀ).
pub fn practice(
    level: u8,
    dice: &mut crate::practice::Dice,
    unit: crate::base::units::AngleUnit,
) -> crate::practice::Practice {
    use crate::practice::{elementary, Angle, Practice, State, FIRST};
    let k = dice.below(3) as usize;
    let axis = Axis::ALL[k].letter();
    let mut theta = Angle(match level {
        1 => dice.pick(FIRST),
        _ => dice.standard(),
    });
    if level == 2 && dice.coin() {
        theta = Angle(-theta.0);
    }
    let typed = if level == 3 { Angle(-theta.0) } else { theta };
    let (c, s) = typed.cos_sin();
    let state = State::editor(vec![
        ("axis", State::text(axis)),
        ("angle", State::text(typed.field(unit))),
    ]);
    let statement = if level == 3 {
        crate::say!(
            "Write the 4×4 matrix that undoes the rotation R{0}(θ) with θ = {1}.",
            axis,
            theta.shown(unit)
        )
    } else {
        crate::say!(
            "Write the 4×4 rotation matrix R{0}(θ) for θ = {1}.",
            axis,
            theta.shown(unit)
        )
    };
    Practice::matrix(state, statement, elementary(k, c, s))
}
