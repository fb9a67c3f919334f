//! The inverse of any result, and its determinant. A rigid motion (orthonormal rotation part,
//! bottom row 0 0 0 1) is inverted in closed form, M⁻¹ = [Rᵀ | −Rᵀt]; any other matrix by the
//! general inverse, refused when it is singular.

use glam::{DMat3, DMat4, DVec3};

pub use crate::base::matrix::is_singular;
use crate::base::matrix::max_abs_difference;
use crate::base::matrix::{equilibrated, rows, rows3};
use crate::context::{Settings, Transformation};
use crate::messages::errors::FieldError;
use crate::steps::math::Node;
use crate::steps::Builder;

/// The tolerance for "RᵀR = I" that makes a matrix rigid (about 4500 ε).
pub const ORTHONORMAL_TOL: f64 = 1e-12;

#[derive(Clone, Debug)]
pub struct InverseRequest<O> {
    pub of: Box<O>,
}

impl<O: crate::base::json::FromJson> crate::base::json::FromJson for InverseRequest<O> {
    fn from_json(v: &crate::base::json::Json) -> Result<Self, String> {
        Ok(InverseRequest {
            of: v.object()?.get("of")?,
        })
    }
}

impl<O: crate::context::Operand + Clone> crate::context::Mistakes for InverseRequest<O> {
    fn negated(&self) -> Self {
        InverseRequest {
            of: Box::new(self.of.negated()),
        }
    }
    fn mistakes(&self, _: crate::base::units::AngleUnit) -> Vec<crate::context::Mistake<Self>> {
        Vec::new()
    }
}

/// Whether `m` is affine: its bottom row is exactly 0 0 0 1.
pub fn is_affine(m: &DMat4) -> bool {
    m.row(3).to_array() == [0.0, 0.0, 0.0, 1.0]
}

/// Whether `m` is a rigid motion (rotation or reflection plus translation).
pub fn is_rigid(m: &DMat4) -> bool {
    let r = DMat3::from_mat4(*m);
    let gap = rows3(&DMat4::from_mat3(r.transpose() * r))
        .iter()
        .enumerate()
        .fold(0.0_f64, |w, (i, row)| {
            row.iter().enumerate().fold(w, |w, (j, &e)| {
                w.max((e - if i == j { 1.0 } else { 0.0 }).abs())
            })
        });
    is_affine(m) && gap <= ORTHONORMAL_TOL
}

/// det M, or where it lies outside f64's range though M is regular (1e200·I: 1e600) the
/// factors of det N · ∏ dᵢ ([`equilibrated`]), each inside it.
pub enum Determinant {
    Value(f64),
    Product { det_n: f64, lengths: [f64; 4] },
}

pub fn determinant(m: &DMat4) -> Determinant {
    let plain = m.determinant();
    if plain.is_normal() || plain == 0.0 && is_singular(m) {
        return Determinant::Value(plain);
    }
    let (n, lengths) = equilibrated(m);
    Determinant::Product {
        det_n: n.determinant(),
        lengths,
    }
}

/// The determinant, explained.
pub fn determinant_step(b: &mut Builder, m: &DMat4) {
    let det = determinant(m);
    let sign = match det {
        Determinant::Value(x) => x,
        Determinant::Product { det_n, .. } => det_n,
    };
    let meaning = if is_singular(m) {
        "det = 0: the matrix flattens space, so it has no inverse."
    } else if sign < 0.0 {
        "det < 0: the matrix mirrors space (it turns a right-handed frame into a left-handed one)."
    } else if (sign - 1.0).abs() <= 1e-12 && matches!(det, Determinant::Value(_)) {
        "det = 1: volumes and orientation are kept, as by every rotation and translation."
    } else {
        "|det| is the factor by which the matrix scales volumes."
    };
    match det {
        Determinant::Value(x) => b.step(
            "The determinant",
            meaning,
            "\\det M",
            crate::formula!("\\det M = #", b.num(x)),
            vec![b.scalar("\\det M", x).keyed("det")],
        ),
        // Beyond f64: its factors, the lengths of M's rows and det N (N: each row of M divided
        // by its length), with no value to copy.
        Determinant::Product { det_n, lengths } => b.step(
            "The determinant",
            meaning,
            "\\det M = |r_1|\\,|r_2|\\,|r_3|\\,|r_4| \\det N",
            crate::formula!(
                "\\det M = # \\cdot # \\cdot # \\cdot # \\cdot #",
                b.num(lengths[0]),
                b.num(lengths[1]),
                b.num(lengths[2]),
                b.num(lengths[3]),
                b.num(det_n)
            ),
            vec![],
        ),
    }
}

/// M⁻¹, or an error naming `field` when M is singular. A rigid motion is inverted as
/// [Rᵀ | −Rᵀt]; any other M as N⁻¹·D⁻¹ ([`equilibrated`]), whatever its scale.
pub fn invert(m: &DMat4, field: &str) -> Result<DMat4, FieldError> {
    if is_singular(m) {
        return Err(FieldError::new(
            field,
            crate::say!(
                "The matrix is singular (det M = {0}): it flattens space onto a plane, a line or a point, so no inverse exists",
                crate::base::format::number_nonzero(m.determinant(), crate::base::format::DEFAULT_PRECISION)
            ),
        ));
    }
    if is_rigid(m) {
        let r = DMat3::from_mat4(*m).transpose();
        let t = -(r * m.w_axis.truncate());
        return Ok(DMat4::from_mat3_translation(r, t));
    }
    let (n, d) = equilibrated(m);
    Ok(n.inverse() * DMat4::from_diagonal(glam::DVec4::from_array(d.map(|x| 1.0 / x))))
}

/// M⁻¹ of an operation, read from its request (the operand read once, with its fields named
/// `of.…`).
pub struct Inverse<'a> {
    of: Box<dyn Transformation + 'a>,
    inv: DMat4,
}

impl<'a> Inverse<'a> {
    pub fn parse<O: crate::context::Operand>(
        req: &'a InverseRequest<O>,
        s: &Settings,
    ) -> Result<Self, FieldError> {
        let of = s
            .readings
            .within("of", || req.of.parse(s))
            .map_err(|e| e.within("of", None))?;
        let inv = invert(&of.matrix(), "of")?;
        Ok(Inverse { of, inv })
    }
}

impl Transformation for Inverse<'_> {
    fn matrix(&self) -> DMat4 {
        self.inv
    }

    fn symbol(&self) -> String {
        "M^{-1}".into()
    }

    fn label(&self) -> Node {
        crate::formula!("\\left(#\\right)^{-1}", self.of.label())
    }

    fn explain(&self, b: &mut Builder) -> Result<(), FieldError> {
        let mut inner = b.sibling("of");
        self.of
            .explain(&mut inner)
            .map_err(|e| e.within("of", None))?;
        for step in inner.finish().steps {
            b.push(step);
        }
        let m = self.of.matrix();
        determinant_step(b, &m);
        let inv = self.inv;
        if is_rigid(&m) {
            let r = DMat3::from_mat4(m);
            let t: DVec3 = m.w_axis.truncate();
            let rt = DMat4::from_mat3(r.transpose());
            let minus = -(r.transpose() * t);
            b.step(
            "A rigid motion: invert in closed form",
            "The rotation part R is orthonormal (RᵀR = I), so its inverse is its transpose, and the translation t is undone by −Rᵀt.",
            "M = \\begin{bmatrix} R & t \\\\ 0 & 1 \\end{bmatrix} \\;\\Rightarrow\\; M^{-1} = \\begin{bmatrix} R^T & -R^T t \\\\ 0 & 1 \\end{bmatrix}",
            crate::formula!("R^T = #,\\quad -R^T t = #", b.mat3(&rows3(&rt)), b.column(&minus.to_array())),
            vec![b.matrix3("R^T", &rows3(&rt)).keyed("r_t"), b.vector("-R^T t", &minus.to_array()).keyed("minus_r_t_t")],
        );
        } else {
            b.step(
            "The general inverse",
            "The matrix is not a rigid motion, so it is inverted by the adjugate over the determinant.",
            "M^{-1} = \\frac{1}{\\det M}\\operatorname{adj} M",
            crate::formula!("M^{-1} = #", b.mat(&rows(&inv))),
            vec![b.matrix("M^{-1}", &rows(&inv)).keyed("m_inv")],
        );
        }
        let gap = max_abs_difference(&rows(&(m * inv)), &rows(&DMat4::IDENTITY));
        b.step(
            "Check: M·M⁻¹ = I",
            "Multiplying back gives the identity, up to rounding.",
            "M\\,M^{-1} = I",
            crate::formula!(
                "M^{-1} = #,\\quad \\max|M M^{-1} - I| = #",
                b.mat(&rows(&inv)),
                b.num(gap)
            ),
            vec![
                b.matrix("M^{-1}", &rows(&inv)).keyed("m_inv"),
                b.scalar("\\max|MM^{-1} - I|", gap)
                    .keyed("max_norm_mm_inv_minus_i"),
            ],
        );
        Ok(())
    }
}

/// Exercises: 1 the inverse of a translation, T(−d); 2 of Rx, Ry or Rz, Rᵀ; 3 of a chain
/// (compose, then invert: the factors reversed), of a rotation about a pivot, [Rᵀ | −Rᵀt], or of a
/// scale about a fixed point. The answers are written from the inverse's closed form (T(−d),
/// R(−θ), T(−d)·R(−θ), T(pf)·R(−θ)·T(−pf), T(pf)·S(1/s)·T(−pf)).
pub fn practice(
    level: u8,
    dice: &mut crate::practice::Dice,
    unit: crate::base::units::AngleUnit,
) -> crate::practice::Practice {
    use crate::practice::{about, elementary, translation, tuple, Angle, Practice, State};
    let of = |op: &'static str, values: Vec<(&'static str, State)>| {
        State::editor(vec![
            ("op", State::text(op)),
            ("values", State::Object(values)),
        ])
    };
    let theta = Angle(dice.standard());
    let (c, s) = theta.cos_sin();
    match level {
        1 => {
            let d = dice.ints3(-5, 5).map(|k| k as f64);
            Practice::matrix(
                of("translate", vec![("d", State::vec3(d))]),
                crate::say!(
                    "Write the inverse of the translation T(d) with d = {0}.",
                    tuple(&d)
                ),
                translation(d.map(|x| -x)),
            )
        }
        2 => {
            let k = dice.below(3) as usize;
            let letter = ["x", "y", "z"][k];
            Practice::matrix(
                of(
                    "rotate",
                    vec![
                        ("axis", State::text(letter)),
                        ("angle", State::text(theta.field(unit))),
                    ],
                ),
                crate::say!(
                    "Write the inverse of the rotation R{0}(θ) with θ = {1}.",
                    letter,
                    theta.shown(unit)
                ),
                elementary(k, c, -s),
            )
        }
        // Compose, then invert: (Rk(θ)·T(d))⁻¹ = T(−d)·Rk(−θ), the factors reversed.
        _ if dice.below(3) == 0 => {
            let d = dice.ints3(-3, 3).map(|k| k as f64);
            let k = dice.below(3) as usize;
            let letter = ["x", "y", "z"][k];
            let chain = State::Object(vec![(
                "items",
                State::List(vec![
                    State::Object(vec![
                        ("op", State::text("translate")),
                        ("values", State::Object(vec![("d", State::vec3(d))])),
                    ]),
                    State::Object(vec![
                        ("op", State::text("rotate")),
                        (
                            "values",
                            State::Object(vec![
                                ("axis", State::text(letter)),
                                ("angle", State::text(theta.field(unit))),
                            ]),
                        ),
                    ]),
                ]),
            )]);
            Practice::matrix(
                State::editor(vec![("op", State::text("chain")), ("values", chain)]),
                crate::say!("Write the inverse of the chain: first translate by d = {0}, then rotate by R{1}({2}).", tuple(&d), letter, theta.shown(unit)),
                translation(d.map(|x| -x)) * elementary(k, c, -s),
            )
        }
        _ if dice.coin() => {
            let pf = [dice.int(-3, 3) as f64, dice.int(-3, 3) as f64, 0.0];
            Practice::matrix(
                of("pivot", vec![
                    ("pivot", State::vec3(pf)),
                    ("axis", State::vec3([0.0, 0.0, 1.0])),
                    ("angle", State::text(theta.field(unit))),
                ]),
                crate::say!("Write the inverse of the rotation by θ = {0} about the z axis through the pivot pf = {1}.", theta.shown(unit), tuple(&pf)),
                translation(pf) * about([0.0, 0.0, 1.0], c, -s) * translation(pf.map(|x| -x)),
            )
        }
        _ => {
            let sc = [
                dice.pick(&[2.0, 4.0, -2.0, 0.5]),
                dice.pick(&[2.0, 4.0, -1.0]),
                dice.pick(&[2.0, 0.5, -4.0]),
            ];
            let f = dice.ints3(-3, 3).map(|k| k as f64);
            Practice::matrix(
                of(
                    "scale",
                    vec![
                        ("s", State::vec3(sc)),
                        ("about", State::text("fixed")),
                        ("fixed", State::vec3(f)),
                    ],
                ),
                crate::say!(
                    "Write the inverse of the scale by s = {0} about the fixed point pf = {1}.",
                    tuple(&sc),
                    tuple(&f)
                ),
                translation(f)
                    * glam::DMat4::from_scale(glam::DVec3::from_array(sc.map(|x| 1.0 / x)))
                    * translation(f.map(|x| -x)),
            )
        }
    }
}
