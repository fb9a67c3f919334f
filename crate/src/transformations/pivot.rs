//! Rotation about a pivot other than the origin: M = T(pf)·R·T(−pf) (move the fixed point to the
//! origin, rotate, move it back), for any axis direction through the pivot, with the lecture's
//! closed form for the z axis.

use glam::{DMat4, DVec3};

use crate::base::matrix::max_abs_difference;
use crate::base::matrix::{rows, Rows4};
use crate::context::{Settings, Transformation};
use crate::messages::errors::FieldError;
use crate::rotations::rodrigues;
use crate::steps::math::Node;
use crate::steps::Builder;
use crate::text::input::{self, Direction};
use crate::transformations::translation::translation_rows;

#[derive(Clone, Debug)]
pub struct PivotRequest {
    /// The axis direction through the pivot (the lecture uses z: 0, 0, 1).
    pub axis: [String; 3],
    /// The pivot (fixed point) pf.
    pub pivot: [String; 3],
    pub angle: String,
}

impl crate::base::json::FromJson for PivotRequest {
    fn from_json(v: &crate::base::json::Json) -> Result<Self, String> {
        let o = v.object()?;
        Ok(PivotRequest {
            axis: o.opt("axis")?.unwrap_or_else(z_axis),
            pivot: o.get("pivot")?,
            angle: o.get("angle")?,
        })
    }
}

impl crate::context::Mistakes for PivotRequest {
    fn negated(&self) -> Self {
        PivotRequest {
            angle: crate::context::negated_text(&self.angle),
            ..self.clone()
        }
    }
    /// The translations swapped, and the axis not normalised.
    fn mistakes(&self, unit: crate::base::units::AngleUnit) -> Vec<crate::context::Mistake<Self>> {
        use crate::context::Mistake;
        let (Ok(axis), Ok(pf), Ok((theta, _))) = (
            input::direction("axis", "", &self.axis, unit.into()),
            input::vec3(
                "pivot",
                input::symbols(["", "", ""]),
                &self.pivot,
                unit.into(),
            ),
            input::angle("angle", "", &self.angle, unit.into()),
        ) else {
            return Vec::new();
        };
        let mut out = vec![Mistake::Matrix("The translations are swapped: T(−pf)·R·T(pf) instead of T(pf)·R·T(−pf) (the pivot must first go to the origin, so T(−pf) stands rightmost)".into(), DMat4::from_translation(-pf) * rodrigues::matrix(axis.unit, theta) * DMat4::from_translation(pf))];
        if (axis.length - 1.0).abs() > 1e-12 {
            let raw = rodrigues::matrix(axis.typed, theta);
            out.push(Mistake::Matrix(
                "The axis was not normalised: Rodrigues' formula needs a unit axis".into(),
                DMat4::from_translation(pf) * raw * DMat4::from_translation(-pf),
            ));
        }
        out
    }
}

fn z_axis() -> [String; 3] {
    ["0".into(), "0".into(), "1".into()]
}

struct Read {
    axis: Direction,
    pf: DVec3,
    theta: f64,
    typed: f64,
}

fn read(req: &PivotRequest, s: &Settings) -> Result<Read, FieldError> {
    let axis = input::direction("axis", "The axis direction", &req.axis, s.reader())?;
    let pf = input::vec3(
        "pivot",
        input::components(&"The pivot".into()),
        &req.pivot,
        s.reader(),
    )?;
    let (theta, typed) = s.angle("angle", "The angle θ", &req.angle)?;
    Ok(Read {
        axis,
        pf,
        theta,
        typed,
    })
}

/// T(pf)·R·T(−pf) as a product.
pub fn product(axis: DVec3, pf: DVec3, theta: f64) -> DMat4 {
    DMat4::from_translation(pf) * rodrigues::matrix(axis, theta) * DMat4::from_translation(-pf)
}

/// The lecture's closed form for the z axis, rows as on paper.
pub fn closed_form_z(pf: DVec3, theta: f64) -> Rows4 {
    let (s, c) = theta.sin_cos();
    let (xf, yf) = (pf.x, pf.y);
    [
        [c, -s, 0.0, xf - xf * c + yf * s],
        [s, c, 0.0, yf - xf * s - yf * c],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

/// The pivot's values computed exactly beside f64, where its fields were typed exactly: the
/// axis, R, T(±pf), pf − R·pf, M and M·pf ([`crate::base::surd::know`]).
fn know_exactly(r: &Read, m: &DMat4, s: &Settings) -> Option<()> {
    use crate::base::surd::{know, know_rows, product as times};
    use crate::transformations::translation::exact_translation_rows;
    let e = rodrigues::exactly(s, &r.axis, r.typed)?;
    let [pf] = s.exact_vectors(&[("pivot", r.pf)])?.try_into().ok()?;
    let scale = r.pf.abs().max_element().max(1.0);
    rodrigues::know_axis(&r.axis, &e);
    let rot = rodrigues::matrix(r.axis.unit, r.theta);
    know_rows(&rows(&rot), &e.r4(), 1.0);
    let minus = {
        let [x, y, z] = pf.each_ref().map(|c| c.checked_neg());
        [x?, y?, z?]
    };
    let (to, back) = (exact_translation_rows(&minus), exact_translation_rows(&pf));
    know_rows(&translation_rows(-r.pf), &to, scale);
    let exact_m = times(&times(&back, &e.r4())?, &to)?;
    know_rows(&rows(m), &exact_m, scale);
    for (v, x) in pf.iter().zip(r.pf.to_array()) {
        know(x, v, scale);
    }
    Some(())
}

/// R about the pivot pf, read from its request.
pub struct Pivot {
    r: Read,
    s: Settings,
    matrix: DMat4,
}

impl Pivot {
    pub fn parse(req: &PivotRequest, s: &Settings) -> Result<Self, FieldError> {
        let r = read(req, s)?;
        let matrix = product(r.axis.unit, r.pf, r.theta);
        know_exactly(&r, &matrix, s);
        Ok(Pivot {
            r,
            s: s.clone(),
            matrix,
        })
    }
}

impl Transformation for Pivot {
    fn matrix(&self) -> DMat4 {
        self.matrix
    }

    fn symbol(&self) -> String {
        "M".into()
    }

    fn label(&self) -> Node {
        crate::formula!("R_{p_f}(#)", self.s.typed_angle(self.r.typed))
    }

    fn explain(&self, b: &mut Builder) -> Result<(), FieldError> {
        let (r, s, built) = (&self.r, &self.s, self.built());
        let is_z = r.axis.unit == DVec3::Z;
        rodrigues::normalise_step(b, "a", &r.axis);
        let rot = rows(&rodrigues::matrix(r.axis.unit, r.theta));
        b.step(
        "The rotation about the origin",
        if is_z {
            "The axis is z, so R is the lecture's Rz(θ)."
        } else {
            "The rotation by θ about the axis a through the origin (Rodrigues' formula)."
        },
        if is_z { "R = R_z(\\theta)" } else { "R = I\\cos\\theta + \\operatorname{Sym}(a)(1-\\cos\\theta) + \\operatorname{Skew}(a)\\sin\\theta" },
        crate::formula!("\\theta = #,\\quad R = #", s.typed_angle(r.typed), b.mat(&rot)),
        vec![b.matrix("R", &rot).keyed("r")],
    );
        let (t_to, t_back) = (translation_rows(-r.pf), translation_rows(r.pf));
        b.step(
        "Move the pivot to the origin, rotate, move it back",
        "T(−pf) takes the pivot to the origin, R turns about the axis there, and T(pf) takes the pivot back; the rightmost matrix acts first.",
        if is_z { "M = T(p_f)\\,R_z(\\theta)\\,T(-p_f)" } else { "M = T(p_f)\\,R\\,T(-p_f)" },
        crate::formula!("M = # # #", b.mat(&t_back), b.mat(&rot), b.mat(&t_to)),
        vec![b.vector("p_f", &r.pf.to_array()).keyed(crate::steps::keys::PIVOT), b.matrix("T(-p_f)", &t_to).keyed("t_minus_p_f"), b.matrix("T(p_f)", &t_back).keyed("t_p_f")],
    );
        let m = rows(&built.matrix);
        let t = r.pf - rodrigues::matrix(r.axis.unit, r.theta).transform_vector3(r.pf);
        b.step(
        "The product",
        "The rotation part is R itself; the last column is pf − R·pf, the shift that keeps the pivot where it is.",
        "M = \\begin{bmatrix} R & p_f - R\\,p_f \\\\ 0 & 1 \\end{bmatrix}",
        crate::formula!("p_f - R\\,p_f = #,\\quad M = #", b.column(&t.to_array()), b.mat(&m)),
        vec![b.vector("p_f - R\\,p_f", &t.to_array()).keyed("p_f_minus_r_p_f"), b.matrix("M", &m).keyed("m")],
    );
        if is_z {
            let closed = closed_form_z(r.pf, r.theta);
            let gap = max_abs_difference(&closed, &m);
            b.step(
            "The lecture's closed form (z axis)",
            "Multiplying out T(pf)·Rz(θ)·T(−pf) by hand gives these entries; they agree with the product above.",
            "M = \\begin{bmatrix} \\cos\\theta & -\\sin\\theta & 0 & x_f - x_f\\cos\\theta + y_f\\sin\\theta \\\\ \\sin\\theta & \\cos\\theta & 0 & y_f - x_f\\sin\\theta - y_f\\cos\\theta \\\\ 0 & 0 & 1 & 0 \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}",
            crate::formula!("M = #,\\quad \\max|M_{\\text{closed}} - M| = #", b.mat(&closed), b.num(gap)),
            vec![b.matrix("M_{\\text{closed}}", &closed).keyed("m_closed"), b.scalar("\\max|M_{\\text{closed}} - M|", gap).keyed("closed_gap")],
        );
        }
        let fixed = built.matrix.transform_point3(r.pf);
        b.step(
            "Check: the pivot stays fixed",
            "A rotation about a pivot must leave the pivot where it is.",
            "M\\,p_f = p_f",
            crate::formula!("M\\,p_f = #", b.column(&fixed.to_array())),
            vec![b.vector("M\\,p_f", &fixed.to_array()).keyed("fixed")],
        );
        Ok(())
    }
}

/// Exercises: 1 about z through a pivot in the xy plane by a multiple of 90°; 2 about x, y or z
/// through any pivot by a multiple of 30° or 45°; 3 about a direction of whole length such as
/// (1, 2, 2). The answer is T(pf)·R(θ)·T(−pf) with R written out entry by entry.
pub fn practice(
    level: u8,
    dice: &mut crate::practice::Dice,
    unit: crate::base::units::AngleUnit,
) -> crate::practice::Practice {
    use crate::practice::{
        about, translation, tuple, whole_direction, Angle, Practice, State, THIRTIES,
    };
    let (axis, length, theta) = match level {
        1 => ([0.0, 0.0, 1.0], 1.0, Angle(dice.pick(&[90, 180, 270, -90]))),
        2 => {
            let a = dice.coordinate_axis(false);
            (a, 1.0, Angle(dice.standard()))
        }
        _ => {
            let (a, n) = whole_direction(dice);
            (a, n, Angle(dice.pick(THIRTIES)))
        }
    };
    let pf = match level {
        1 => [dice.int(-4, 4) as f64, dice.int(-4, 4) as f64, 0.0],
        _ => dice.ints3(-4, 4).map(|k| k as f64),
    };
    let (c, s) = theta.cos_sin();
    let u = axis.map(|x| x / length);
    let m = translation(pf) * about(u, c, s) * translation(pf.map(|x| -x));
    Practice::matrix(
        State::editor(vec![
            ("pivot", State::vec3(pf)),
            ("axis", State::vec3(axis)),
            ("angle", State::text(theta.field(unit))),
        ]),
        crate::say!("Write the 4×4 matrix of the rotation by θ = {0} about the axis {1} through the pivot pf = {2}.", theta.shown(unit), tuple(&axis), tuple(&pf)),
        m,
    )
}
