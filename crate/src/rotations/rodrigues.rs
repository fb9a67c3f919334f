//! Rodrigues' formula: the rotation by θ about a unit axis a,
//! R = I·cos θ + Sym(a)(1 − cos θ) + Skew(a)·sin θ, and its vector-component form
//! R(x) = cos θ·x + (1 − cos θ)(a·x)a + sin θ·(a × x).

use glam::{DMat4, DVec3};

use crate::base::matrix::{from_rows3, rows3, Rows3};
use crate::context::{Built, Settings, Transformation};
use crate::messages::errors::FieldError;
use crate::steps::math::Node;
use crate::steps::Builder;
use crate::text::input::{self, Direction};

/// Sym(a) = a·aᵀ, the outer product: Sym(a)·x = a(a·x).
pub fn sym(a: DVec3) -> Rows3 {
    [
        [a.x * a.x, a.x * a.y, a.x * a.z],
        [a.x * a.y, a.y * a.y, a.y * a.z],
        [a.x * a.z, a.y * a.z, a.z * a.z],
    ]
}

/// Skew(a): Skew(a)·x = a × x.
pub fn skew(a: DVec3) -> Rows3 {
    [[0.0, -a.z, a.y], [a.z, 0.0, -a.x], [-a.y, a.x, 0.0]]
}

fn scaled(m: &Rows3, k: f64) -> Rows3 {
    m.map(|r| r.map(|e| e * k))
}

fn sum(terms: [Rows3; 3]) -> Rows3 {
    let mut r = [[0.0; 3]; 3];
    for m in terms {
        for i in 0..3 {
            for j in 0..3 {
                r[i][j] += m[i][j];
            }
        }
    }
    r
}

const IDENTITY3: Rows3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// The rotation by `theta` (radians) about the unit axis `a`, by Rodrigues' formula.
pub fn matrix(a: DVec3, theta: f64) -> DMat4 {
    let (s, c) = theta.sin_cos();
    from_rows3(&sum([
        scaled(&IDENTITY3, c),
        scaled(&sym(a), 1.0 - c),
        scaled(&skew(a), s),
    ]))
}

#[derive(Clone, Debug)]
pub struct RodriguesRequest {
    /// The axis a (any length but zero), as typed.
    pub axis: [String; 3],
    pub angle: String,
}

impl crate::base::json::FromJson for RodriguesRequest {
    fn from_json(v: &crate::base::json::Json) -> Result<Self, String> {
        let o = v.object()?;
        Ok(RodriguesRequest {
            axis: o.get("axis")?,
            angle: o.get("angle")?,
        })
    }
}

impl crate::context::Mistakes for RodriguesRequest {
    fn negated(&self) -> Self {
        RodriguesRequest {
            angle: crate::context::negated_text(&self.angle),
            ..self.clone()
        }
    }
    /// The axis not normalised.
    fn mistakes(&self, unit: crate::base::units::AngleUnit) -> Vec<crate::context::Mistake<Self>> {
        match (
            input::direction("axis", "", &self.axis, unit.into()),
            input::angle("angle", "", &self.angle, unit.into()),
        ) {
            (Ok(axis), Ok((theta, _))) if (axis.length - 1.0).abs() > 1e-12 => {
                vec![crate::context::Mistake::Matrix(
                    "The axis was not normalised: Rodrigues' formula needs a unit axis".into(),
                    matrix(axis.typed, theta),
                )]
            }
            _ => Vec::new(),
        }
    }
}

#[derive(Clone)]
struct Read {
    axis: Direction,
    theta: f64,
    typed: f64,
}

fn read(req: &RodriguesRequest, s: &Settings) -> Result<Read, FieldError> {
    let axis = input::direction("axis", "The axis a", &req.axis, s.reader())?;
    let (theta, typed) = s.angle("angle", "The angle θ", &req.angle)?;
    Ok(Read { axis, theta, typed })
}

/// The rotation about an axis through the origin (Rodrigues), read from its request.
pub struct Rodrigues {
    s: Settings,
    read: Read,
    built: Built,
}

impl Rodrigues {
    pub fn parse(req: &RodriguesRequest, s: &Settings) -> Result<Self, FieldError> {
        let read = read(req, s)?;
        let r = &read;
        let built = Built {
            matrix: matrix(r.axis.unit, r.theta),
            symbol: "R".into(),
            label: crate::formula!("R_{a}(#)", s.typed_angle(r.typed)),
        };
        Ok(Rodrigues {
            s: s.clone(),
            read,
            built,
        })
    }
}

/// Writes the normalisation step shared by every construction that takes an axis.
pub fn normalise_step(b: &mut Builder, label: &str, d: &Direction) {
    let name = Node::label(label);
    let unit = (d.length - 1.0).abs() <= 4.0 * f64::EPSILON;
    b.step(
        "Normalise the axis",
        if unit {
            "The axis must be a unit vector; this one already is."
        } else {
            "The axis must be a unit vector: it is divided by its length (the direction is all that matters)."
        },
        crate::formula!("# = \\frac{u}{\\lVert u \\rVert}", &name),
        crate::formula!("\\lVert u \\rVert = #,\\quad # = #", b.num(d.length), &name, b.column(&d.unit.to_array())),
        vec![
            b.vector("u", &d.typed.to_array()).keyed(crate::steps::keys::AXIS),
            b.scalar("\\lVert u \\rVert", d.length).keyed("norm_u"),
            b.vector(label, &d.unit.to_array()).keyed("unit_axis"),
        ],
    );
}

impl Transformation for Rodrigues {
    fn explain_points(&self, points: &[glam::DVec4], b: &mut Builder) {
        vector_forms(&self.read, &self.built.matrix, points, b);
    }

    crate::built_accessors!();

    fn explain(&self, b: &mut Builder) -> Result<(), FieldError> {
        let (s, built) = (&self.s, self.built.clone());
        let r = self.read.clone();
        let a = r.axis.unit;
        normalise_step(b, "a", &r.axis);
        let (sin, cos) = r.theta.sin_cos();
        let (sy, sk) = (sym(a), skew(a));
        b.step(
        "Symmetric and skew matrices of a",
        "Sym(a) = a·aᵀ projects onto the axis (Sym(a)·x = a(a·x)); Skew(a) makes the cross product (Skew(a)·x = a × x).",
        "\\operatorname{Sym}(a) = \\begin{bmatrix} a_x^2 & a_xa_y & a_xa_z \\\\ a_xa_y & a_y^2 & a_ya_z \\\\ a_xa_z & a_ya_z & a_z^2 \\end{bmatrix},\\quad \\operatorname{Skew}(a) = \\begin{bmatrix} 0 & -a_z & a_y \\\\ a_z & 0 & -a_x \\\\ -a_y & a_x & 0 \\end{bmatrix}",
        crate::formula!("\\operatorname{Sym}(a) = #,\\quad \\operatorname{Skew}(a) = #", b.mat3(&sy), b.mat3(&sk)),
        vec![b.matrix3("\\operatorname{Sym}(a)", &sy).keyed("sym_a"), b.matrix3("\\operatorname{Skew}(a)", &sk).keyed("skew_a")],
    );
        let (t1, t2, t3) = (
            scaled(&IDENTITY3, cos),
            scaled(&sy, 1.0 - cos),
            scaled(&sk, sin),
        );
        b.step(
        "The three weighted terms",
        "Each matrix is weighted by its factor: cos θ, 1 − cos θ and sin θ.",
        "I\\cos\\theta,\\quad \\operatorname{Sym}(a)(1-\\cos\\theta),\\quad \\operatorname{Skew}(a)\\sin\\theta",
        crate::formula!("\\theta = #,\\ \\cos\\theta = #,\\ 1-\\cos\\theta = #,\\ \\sin\\theta = #:\\quad #,\\quad #,\\quad #", s.typed_angle(r.typed), b.num(cos), b.num(1.0 - cos), b.num(sin), b.mat3(&t1), b.mat3(&t2), b.mat3(&t3)),
        vec![b.matrix3("I\\cos\\theta", &t1).keyed("i_cos_theta"), b.matrix3("\\operatorname{Sym}(a)(1-\\cos\\theta)", &t2).keyed("sym_a_1_minus_cos_theta"), b.matrix3("\\operatorname{Skew}(a)\\sin\\theta", &t3).keyed("skew_a_sin_theta")],
    );
        let rm = rows3(&built.matrix);
        b.step(
        "Add them: the rotation matrix",
        "The sum is the lecture's written-out matrix; its diagonal entries are a² + cos θ(1 − a²).",
        "R = I\\cos\\theta + \\operatorname{Sym}(a)(1-\\cos\\theta) + \\operatorname{Skew}(a)\\sin\\theta = \\begin{bmatrix} a_x^2+\\cos\\theta(1-a_x^2) & a_xa_y(1-\\cos\\theta)-a_z\\sin\\theta & a_xa_z(1-\\cos\\theta)+a_y\\sin\\theta \\\\ a_xa_y(1-\\cos\\theta)+a_z\\sin\\theta & a_y^2+\\cos\\theta(1-a_y^2) & a_ya_z(1-\\cos\\theta)-a_x\\sin\\theta \\\\ a_xa_z(1-\\cos\\theta)-a_y\\sin\\theta & a_ya_z(1-\\cos\\theta)+a_x\\sin\\theta & a_z^2+\\cos\\theta(1-a_z^2) \\end{bmatrix}",
        crate::formula!("R = #", b.mat3(&rm)),
        vec![b.matrix3("R", &rm).keyed("r")],
    );
        Ok(())
    }
}

/// The vector-component form for each of the points to transform (the first few): the same
/// answers as the matrix (p′ = R·p), found the other way, so both forms are shown for one list
/// of points.
fn vector_forms(r: &Read, m: &DMat4, points: &[glam::DVec4], b: &mut Builder) {
    const WRITTEN_OUT: usize = 3;
    let a = r.axis.unit;
    let (sin, cos) = r.theta.sin_cos();
    for (n, p) in points.iter().enumerate().take(WRITTEN_OUT) {
        let x = p.truncate();
        let par = a * a.dot(x);
        let perp = x - par;
        let w = a.cross(x);
        let rx = cos * x + (1.0 - cos) * a.dot(x) * a + sin * w;
        let via_matrix = m.transform_point3(x);
        b.step(
            crate::say!("The vector-component form (point {0})", n + 1),
            "Split x into its part along the axis, which does not move, and the part across it, which turns by θ towards w = a × x. It gives the same point as R·p above.",
            "x_\\parallel = (a\\cdot x)a,\\quad x_\\perp = x - x_\\parallel,\\quad w = a \\times x_\\perp = a \\times x,\\quad R(x) = x_\\parallel + \\cos\\theta\\,x_\\perp + \\sin\\theta\\,w = \\cos\\theta\\,x + (1-\\cos\\theta)(a\\cdot x)a + \\sin\\theta\\,(a\\times x)",
            crate::formula!("x = #,\\quad a\\cdot x = #,\\quad x_\\parallel = #,\\quad x_\\perp = #,\\quad w = #,\\quad R(x) = #", b.column(&x.to_array()), b.num(a.dot(x)), b.column(&par.to_array()), b.column(&perp.to_array()), b.column(&w.to_array()), b.column(&rx.to_array())),
            vec![
                b.vector("x_\\parallel", &par.to_array()).keyed("x_parallel"),
                b.vector("x_\\perp", &perp.to_array()).keyed("x_perp"),
                b.vector("w", &w.to_array()).keyed("w"),
                b.vector("R(x)", &rx.to_array()).keyed("r_of_x"),
                b.vector("R\\,x", &via_matrix.to_array()).keyed("r_times_x"),
            ],
        );
    }
}

/// Exercises: 1 about a coordinate axis by one of the slide's angles; 2 about a direction of
/// whole length, such as (1, 2, 2), to be normalised first; 3 about a diagonal (±1, ±1, ±1), whose
/// unit vector has √3 in it, by a multiple of 30°. The answer is R = c·I + s·[u]× + (1 − c)·u uᵀ
/// written out entry by entry from the exact cos θ and sin θ.
pub fn practice(
    level: u8,
    dice: &mut crate::practice::Dice,
    unit: crate::base::units::AngleUnit,
) -> crate::practice::Practice {
    use crate::practice::{about, tuple, whole_direction, Angle, Practice, State, FIRST, THIRTIES};
    let (axis, length, theta) = match level {
        1 => {
            let a = dice.coordinate_axis(false);
            (a, 1.0, Angle(dice.pick(FIRST)))
        }
        2 => {
            let (a, n) = whole_direction(dice);
            (a, n, Angle(dice.standard()))
        }
        _ => {
            let a = [0, 1, 2].map(|_| if dice.coin() { -1.0 } else { 1.0 });
            (a, 3f64.sqrt(), Angle(dice.pick(THIRTIES)))
        }
    };
    let (c, s) = theta.cos_sin();
    Practice::matrix(
        State::editor(vec![
            ("axis", State::vec3(axis)),
            ("angle", State::text(theta.field(unit))),
        ]),
        crate::say!("Write the 4×4 matrix of the rotation by θ = {0} about the axis a = {1} (Rodrigues' formula).", theta.shown(unit), tuple(&axis)),
        about(axis.map(|x| x / length), c, s),
    )
}
