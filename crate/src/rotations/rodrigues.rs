//! Rodrigues' formula: the rotation by θ about a unit axis a,
//! R = I·cos θ + Sym(a)(1 − cos θ) + Skew(a)·sin θ, and its vector-component form
//! R(x) = cos θ·x + (1 − cos θ)(a·x)a + sin θ·(a × x).

use glam::{DMat4, DVec3};

use crate::base::matrix::{from_rows3, rows3, Rows3};
use crate::base::surd::{Rational, Surd};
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

/// A 3×3 matrix of exact numbers, row by row.
pub type ExactRows3 = [[Surd; 3]; 3];

/// Rodrigues' formula computed exactly from an exact axis and an angle in degrees: the unit
/// axis and the axis' length, cos θ, sin θ, Sym(u), Skew(u), the three weighted terms and R.
pub struct ExactRodrigues {
    pub length: Surd,
    pub unit: [Surd; 3],
    pub cos: Surd,
    pub sin: Surd,
    pub sym: ExactRows3,
    pub skew: ExactRows3,
    pub terms: [ExactRows3; 3],
    pub r: ExactRows3,
}

impl ExactRodrigues {
    /// None where the axis' length is no square root of a rational, θ is no standard angle, or
    /// a value passes the bounds of [`Surd`].
    pub fn new(axis: &[Surd; 3], degrees: Rational) -> Option<ExactRodrigues> {
        let length = axis
            .iter()
            .try_fold(Surd::zero(), |n, c| n.checked_add(&c.checked_mul(c)?))?
            .sqrt()?;
        let [x, y, z] = axis.each_ref().map(|c| c.checked_div(&length));
        let unit = [x?, y?, z?];
        let (cos, sin) = (Surd::cos_deg(degrees)?, Surd::sin_deg(degrees)?);
        let [ux, uy, uz] = &unit;
        let m = |a: &Surd, b: &Surd| a.checked_mul(b);
        let o = Surd::zero();
        let sym = [
            [m(ux, ux)?, m(ux, uy)?, m(ux, uz)?],
            [m(ux, uy)?, m(uy, uy)?, m(uy, uz)?],
            [m(ux, uz)?, m(uy, uz)?, m(uz, uz)?],
        ];
        let skew = [
            [o.clone(), uz.checked_neg()?, uy.clone()],
            [uz.clone(), o.clone(), ux.checked_neg()?],
            [uy.checked_neg()?, ux.clone(), o.clone()],
        ];
        let identity: ExactRows3 =
            std::array::from_fn(|i| std::array::from_fn(|j| Surd::int((i == j) as i64)));
        let weigh = |rows: &ExactRows3, k: &Surd| -> Option<ExactRows3> {
            let mut out: ExactRows3 = Default::default();
            for (o, r) in out.iter_mut().zip(rows) {
                for (e, x) in o.iter_mut().zip(r) {
                    *e = x.checked_mul(k)?;
                }
            }
            Some(out)
        };
        let terms = [
            weigh(&identity, &cos)?,
            weigh(&sym, &Surd::int(1).checked_sub(&cos)?)?,
            weigh(&skew, &sin)?,
        ];
        let mut r: ExactRows3 = Default::default();
        for (i, row) in r.iter_mut().enumerate() {
            for (j, e) in row.iter_mut().enumerate() {
                *e = terms[0][i][j]
                    .checked_add(&terms[1][i][j])?
                    .checked_add(&terms[2][i][j])?;
            }
        }
        Some(ExactRodrigues {
            length,
            unit,
            cos,
            sin,
            sym,
            skew,
            terms,
            r,
        })
    }

    /// R as a 4×4 matrix (no translation).
    pub fn r4(&self) -> crate::base::surd::ExactRows {
        std::array::from_fn(|i| {
            std::array::from_fn(|j| match (self.r.get(i).and_then(|r| r.get(j)), i == j) {
                (Some(e), _) => e.clone(),
                (None, true) => Surd::int(1),
                (None, false) => Surd::zero(),
            })
        })
    }
}

/// [`crate::base::surd::know`] for every entry of a 3×3 matrix.
pub fn know_rows3(values: &Rows3, xs: &ExactRows3, scale: f64) {
    for (vr, xr) in values.iter().zip(xs) {
        for (v, x) in vr.iter().zip(xr) {
            crate::base::surd::know(*v, x, scale);
        }
    }
}

/// The exact values of a normalised axis: |u| and each component of u/|u|.
pub fn know_axis(d: &Direction, e: &ExactRodrigues) {
    crate::base::surd::know(d.length, &e.length, d.length);
    for (v, x) in d.unit.to_array().iter().zip(&e.unit) {
        crate::base::surd::know(*v, x, 1.0);
    }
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
        if let Some(e) = exactly(s, &r.axis, r.typed) {
            know_axis(&r.axis, &e);
            let (sin, cos) = r.theta.sin_cos();
            let one = Surd::int(1);
            crate::base::surd::know(cos, &e.cos, 1.0);
            crate::base::surd::know(sin, &e.sin, 1.0);
            if let Some(x) = one.checked_sub(&e.cos) {
                crate::base::surd::know(1.0 - cos, &x, 1.0);
            }
            let a = r.axis.unit;
            know_rows3(&sym(a), &e.sym, 1.0);
            know_rows3(&skew(a), &e.skew, 1.0);
            for (t, x) in [
                scaled(&IDENTITY3, cos),
                scaled(&sym(a), 1.0 - cos),
                scaled(&skew(a), sin),
            ]
            .iter()
            .zip(&e.terms)
            {
                know_rows3(t, x, 1.0);
            }
            crate::base::surd::know_rows(&crate::base::matrix::rows(&built.matrix), &e.r4(), 1.0);
        }
        Ok(Rodrigues {
            s: s.clone(),
            read,
            built,
        })
    }
}

/// Rodrigues' formula exactly for the axis field `axis` and the angle field `angle` just read
/// (`typed`: the angle in the field's unit), where the display shows exact forms and both
/// were typed exactly.
pub fn exactly(s: &Settings, axis: &Direction, typed: f64) -> Option<ExactRodrigues> {
    if !s.display.exact {
        return None;
    }
    let [a] = s.exact_vectors(&[("axis", axis.typed)])?.try_into().ok()?;
    ExactRodrigues::new(&a, s.exact_angle("angle", typed)?)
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
