//! Rotations about the coordinate axes: the lecture's Rx(θ), Ry(θ), Rz(θ).
//!
//! Right-handed, counter-clockwise for a positive angle when looking from the tip of the axis
//! toward the origin; column vectors (`p' = R·p`).

use glam::{DMat4, DVec4};
use serde::Deserialize;

use crate::format::DEFAULT_PRECISION;
use crate::input::{self, FieldError};
use crate::matrix::{self, Rows4};
use crate::steps::{Builder, Derivation};

/// A coordinate axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Axis {
    X,
    Y,
    Z,
}

impl Axis {
    /// The lecture's name of the axis, as a LaTeX subscript.
    pub fn letter(self) -> &'static str {
        match self {
            Axis::X => "x",
            Axis::Y => "y",
            Axis::Z => "z",
        }
    }
}

/// The lecture's matrix for a rotation by `theta` (radians) about `axis`, written out from
/// cos θ and sin θ exactly as on the slides (rows as on paper).
pub fn axis_rows(axis: Axis, theta: f64) -> Rows4 {
    let (s, c) = theta.sin_cos();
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

/// The rotation by `theta` (radians) about `axis` as a glam matrix.
pub fn axis_matrix(axis: Axis, theta: f64) -> DMat4 {
    matrix::from_rows(&axis_rows(axis, theta))
}

/// The symbolic form of the lecture's matrix, in LaTeX.
fn axis_symbolic(axis: Axis) -> &'static str {
    match axis {
        Axis::X => "\\begin{bmatrix} 1 & 0 & 0 & 0 \\\\ 0 & \\cos\\theta & -\\sin\\theta & 0 \\\\ 0 & \\sin\\theta & \\cos\\theta & 0 \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}",
        Axis::Y => "\\begin{bmatrix} \\cos\\theta & 0 & \\sin\\theta & 0 \\\\ 0 & 1 & 0 & 0 \\\\ -\\sin\\theta & 0 & \\cos\\theta & 0 \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}",
        Axis::Z => "\\begin{bmatrix} \\cos\\theta & -\\sin\\theta & 0 & 0 \\\\ \\sin\\theta & \\cos\\theta & 0 & 0 \\\\ 0 & 0 & 1 & 0 \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}",
    }
}

/// The lecture's component equations for the rotated point, in LaTeX.
fn axis_equations(axis: Axis) -> &'static str {
    match axis {
        Axis::X => "x' = x,\\quad y' = y\\cos\\theta - z\\sin\\theta,\\quad z' = y\\sin\\theta + z\\cos\\theta",
        Axis::Y => "x' = x\\cos\\theta + z\\sin\\theta,\\quad y' = y,\\quad z' = -x\\sin\\theta + z\\cos\\theta",
        Axis::Z => "x' = x\\cos\\theta - y\\sin\\theta,\\quad y' = x\\sin\\theta + y\\cos\\theta,\\quad z' = z",
    }
}

/// What the page sends for "rotate a point about a coordinate axis": the fields as typed.
#[derive(Clone, Debug, Deserialize)]
pub struct AxisRotationRequest {
    pub axis: Axis,
    /// The angle θ in degrees, as typed.
    pub angle: String,
    /// The point's x, y, z, as typed.
    pub point: [String; 3],
    #[serde(default)]
    pub precision: Option<u32>,
}

/// Rotates a point about a coordinate axis, with the derivation: the angle in radians, the
/// matrix (symbolic and numeric) and the rotated point.
///
/// # Errors
/// A [`FieldError`] naming `angle`, `point.x`, `point.y` or `point.z` when that field is empty,
/// not a number or too large.
pub fn rotate_about_axis(req: &AxisRotationRequest) -> Result<Derivation, FieldError> {
    let deg = input::number("angle", "The angle θ", &req.angle)?;
    let theta = deg.to_radians();
    let p = input::point("point", "The point", &req.point)?;
    let a = req.axis.letter();
    let mut b = Builder::new(
        &format!("rotate_{a}"),
        req.precision.unwrap_or(DEFAULT_PRECISION),
    );

    let (s, c) = theta.sin_cos();
    b.step(
        "Angle in radians",
        "The core works in radians: multiply the angle in degrees by π/180.",
        "\\theta_{\\text{rad}} = \\theta^\\circ \\cdot \\frac{\\pi}{180}",
        &format!(
            "\\theta = {}^\\circ = {}\\ \\text{{rad}},\\quad \\cos\\theta = {},\\quad \\sin\\theta = {}",
            b.tex(deg),
            b.tex(theta),
            b.tex(c),
            b.tex(s)
        ),
        vec![b.scalar("\\theta", theta), b.scalar("\\cos\\theta", c), b.scalar("\\sin\\theta", s)],
    );

    let rows = axis_rows(req.axis, theta);
    let label = format!("R_{a}(\\theta)");
    b.step(
        &format!("The rotation matrix R{a}(θ)"),
        &format!(
            "A rotation about the {a} axis leaves {a} unchanged and turns the other two coordinates by θ, counter-clockwise seen from the tip of the axis."
        ),
        &format!("{label} = {}", axis_symbolic(req.axis)),
        &format!("{label} = {}", b.tex_matrix(&rows)),
        vec![b.matrix(&label, &rows)],
    );

    let m = matrix::from_rows(&rows);
    let rotated = m * DVec4::new(p[0], p[1], p[2], 1.0);
    let out = rotated.to_array();
    b.step(
        "Rotate the point",
        "Multiply the matrix by the point written as a column with w = 1.",
        &format!(
            "p' = {label}\\,p \\quad\\Longleftrightarrow\\quad {}",
            axis_equations(req.axis)
        ),
        &format!(
            "p' = {} {} = {}",
            b.tex_matrix(&rows),
            b.tex_column(&[p[0], p[1], p[2], 1.0]),
            b.tex_column(&out)
        ),
        vec![b.vector("p'", &out)],
    );

    b.result(b.matrix(&label, &rows));
    b.result(b.vector("p'", &out));
    b.convention("Angles typed in degrees; radians inside.");
    b.convention("Right-handed: a positive angle turns counter-clockwise seen from the axis tip.");
    b.convention("Column vectors: p' = M·p, points have w = 1.");
    Ok(b.finish())
}
