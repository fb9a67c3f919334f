//! Decomposition of a 4×4 affine matrix into translation, rotation, shear and scale:
//! M = T·R·H·S (S acts first, then the shear H, then the rotation R, then the translation T).
//!
//! The upper 3×3 block A is factored as A = R·U by Gram–Schmidt on its columns (a QR
//! factorisation, R orthonormal with det R = +1, U upper triangular); then U = H·S with S the
//! diagonal of U and H unit upper triangular. A mirror (det A < 0) is carried by a negative sx.

use glam::{DMat3, DMat4, DVec3};

use crate::base::matrix::is_singular;
use crate::base::matrix::max_abs_difference;
use crate::base::matrix::{rows, rows3, Rows3};
use crate::context::{Settings, Transformation};
use crate::messages::errors::FieldError;
use crate::steps::Builder;

/// The bottom row may differ from 0 0 0 1 by this much and still count as affine.
pub const AFFINE_TOL: f64 = 1e-12;

#[derive(Clone, Debug)]
pub struct DecomposeRequest<O> {
    pub of: Box<O>,
}

impl<O: crate::base::json::FromJson> crate::base::json::FromJson for DecomposeRequest<O> {
    fn from_json(v: &crate::base::json::Json) -> Result<Self, String> {
        Ok(DecomposeRequest {
            of: v.object()?.get("of")?,
        })
    }
}

impl<O: crate::context::Operand + Clone> crate::context::Mistakes for DecomposeRequest<O> {
    fn negated(&self) -> Self {
        DecomposeRequest {
            of: Box::new(self.of.negated()),
        }
    }
    fn mistakes(&self, _: crate::base::units::AngleUnit) -> Vec<crate::context::Mistake<Self>> {
        Vec::new()
    }
}

/// The four factors.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Decomposition {
    pub translation: DVec3,
    pub rotation: DMat3,
    /// Unit upper triangular: x′ = x + h_xy·y + h_xz·z, y′ = y + h_yz·z.
    pub shear: DMat3,
    pub scale: DVec3,
}

impl Decomposition {
    pub fn recompose(&self) -> DMat4 {
        DMat4::from_translation(self.translation)
            * DMat4::from_mat3(self.rotation)
            * DMat4::from_mat3(self.shear)
            * DMat4::from_scale(self.scale)
    }
}

/// Decomposes `m`; errors name `field`.
pub fn decompose(m: &DMat4, field: &str) -> Result<Decomposition, FieldError> {
    let bottom = m.row(3);
    if (bottom - glam::DVec4::W).abs().max_element() > AFFINE_TOL {
        return Err(FieldError::new(
            field,
            crate::say!(
                "The bottom row is ({0}, {1}, {2}, {3}), not (0, 0, 0, 1): the matrix is projective, not affine, so it has no translation–rotation–scale–shear form",
                crate::base::format::number(bottom.x, crate::base::format::DEFAULT_PRECISION),
                crate::base::format::number(bottom.y, crate::base::format::DEFAULT_PRECISION),
                crate::base::format::number(bottom.z, crate::base::format::DEFAULT_PRECISION),
                crate::base::format::number(bottom.w, crate::base::format::DEFAULT_PRECISION)
            ),
        ));
    }
    if is_singular(m) {
        return Err(FieldError::new(
            field,
            "The matrix is singular (det = 0): it flattens space, so one of its scale factors is 0 and no rotation can be recovered",
        ));
    }
    let a = DMat3::from_mat4(*m);
    let (a1, a2, a3) = (a.x_axis, a.y_axis, a.z_axis);
    // Lengths without overflow or underflow: 1e200·I and 1e-170·I decompose too.
    let length = |v: DVec3| crate::base::matrix::length(&v.to_array());
    let sx = length(a1);
    let q1 = a1 / sx;
    let u12 = q1.dot(a2);
    let w2 = a2 - u12 * q1;
    let sy = length(w2);
    let q2 = w2 / sy;
    let u13 = q1.dot(a3);
    let u23 = q2.dot(a3);
    let w3 = a3 - u13 * q1 - u23 * q2;
    let sz = length(w3);
    let q3 = w3 / sz;
    let (mut q1, mut sx, mut u12, mut u13) = (q1, sx, u12, u13);
    if DMat3::from_cols(q1, q2, q3).determinant() < 0.0 {
        q1 = -q1;
        sx = -sx;
        u12 = -u12;
        u13 = -u13;
    }
    let rotation = DMat3::from_cols(q1, q2, q3);
    // U = [[sx, u12, u13], [0, sy, u23], [0, 0, sz]] = H·S with S = diag(sx, sy, sz).
    let shear = DMat3::from_cols(
        DVec3::X,
        DVec3::new(u12 / sy, 1.0, 0.0),
        DVec3::new(u13 / sz, u23 / sz, 1.0),
    );
    Ok(Decomposition {
        translation: m.w_axis.truncate(),
        rotation,
        shear,
        scale: DVec3::new(sx, sy, sz),
    })
}

/// The matrix of an operation and its factors, read from its request (the operand read once,
/// with its fields named `of.…`).
pub struct Decompose {
    m: DMat4,
    d: Decomposition,
    s: Settings,
}

impl Decompose {
    pub fn parse<O: crate::context::Operand>(
        req: &DecomposeRequest<O>,
        s: &Settings,
    ) -> Result<Self, FieldError> {
        let m = s
            .readings
            .within("of", || req.of.build(s))
            .map_err(|e| e.within("of", None))?
            .matrix;
        Ok(Decompose {
            m,
            d: decompose(&m, "of")?,
            s: s.clone(),
        })
    }
}

fn r3(m: &DMat3) -> Rows3 {
    rows3(&DMat4::from_mat3(*m))
}

impl Transformation for Decompose {
    fn matrix(&self) -> DMat4 {
        self.m
    }

    fn explain(&self, b: &mut Builder) -> Result<(), FieldError> {
        let (m, s) = (self.m, &self.s);
        b.step(
        "The matrix to decompose",
        "An affine matrix has bottom row 0 0 0 1; its upper-left 3×3 block A carries rotation, scale and shear, its last column the translation.",
        "M = \\begin{bmatrix} A & t \\\\ 0 & 1 \\end{bmatrix}",
        crate::formula!("M = #", b.mat(&rows(&m))),
        vec![b.matrix("M", &rows(&m)).keyed("m")],
    );
        let d = self.d;
        b.step(
            "Translation",
            "The last column is where the origin goes.",
            "t = (m_{14}, m_{24}, m_{34})",
            crate::formula!("t = #", b.column(&d.translation.to_array())),
            vec![b.vector("t", &d.translation.to_array()).keyed("t")],
        );
        // R as an axis and a signed angle (in the page's unit): the axis is turned so that its
        // largest component is positive, and the angle carries the sign (−30° about z, not 30°
        // about −z); θ = 2·atan2(|v|, w) of R's quaternion, accurate for small angles too.
        let q = crate::rotations::conversions::rows_to_quat(&r3(&d.rotation));
        let (axis, mut theta) = crate::rotations::conversions::quat_to_axis_angle(q);
        let mut axis = axis.unwrap_or(glam::DVec3::Z);
        if theta > std::f64::consts::PI {
            theta -= std::f64::consts::TAU;
        }
        let big = axis.abs().max_element();
        if axis
            .to_array()
            .iter()
            .find(|c| c.abs() == big)
            .is_some_and(|c| *c < 0.0)
        {
            axis = -axis;
            theta = -theta;
        }
        let shown_angle = s.unit.from_radians(theta);
        b.step(
        "Rotation: Gram–Schmidt on the columns of A",
        "Normalising the first column, removing its direction from the others and normalising again gives an orthonormal R with A = R·U, U upper triangular (a QR factorisation); a mirror is moved into the sign of sx so that det R = +1. R turns by θ about the unit axis a (θ = 2·atan2(|v|, w) of its quaternion; the axis is taken with its largest component positive, so θ carries the sign).",
        "A = R\\,U,\\quad R^T R = I,\\quad \\det R = 1,\\quad R = R_{\\mathbf{a}}(\\theta)",
        crate::formula!("R = #,\\quad \\mathbf{a} = #,\\quad \\theta = #", b.mat3(&r3(&d.rotation)), b.column(&axis.to_array()), s.typed_angle(shown_angle)),
        vec![b.matrix3("R", &r3(&d.rotation)).keyed("r"), b.vector("\\mathbf{a}", &axis.to_array()).keyed("a"), b.scalar("\\theta", shown_angle).keyed("theta")],
    );
        b.step(
        "Scale and shear: U = H·S",
        "The diagonal of U holds the scale factors; dividing each column of U by its factor leaves a unit upper-triangular shear H (x′ = x + h_xy·y + h_xz·z, y′ = y + h_yz·z).",
        "U = H\\,S,\\quad S = \\operatorname{diag}(s_x, s_y, s_z),\\quad H = \\begin{bmatrix} 1 & h_{xy} & h_{xz} \\\\ 0 & 1 & h_{yz} \\\\ 0 & 0 & 1 \\end{bmatrix}",
        crate::formula!("s = #,\\quad H = #", b.column(&d.scale.to_array()), b.mat3(&r3(&d.shear))),
        vec![b.vector("s", &d.scale.to_array()).keyed("s"), b.matrix3("H", &r3(&d.shear)).keyed("h")],
    );
        let back = d.recompose();
        let gap = max_abs_difference(&rows(&back), &rows(&m));
        b.step(
        "Check: T·R·H·S = M",
        "Multiplying the factors back (scale first, then shear, rotation, translation) gives the matrix again.",
        "M = T(t)\\,R\\,H\\,S",
        crate::formula!("T R H S = #,\\quad \\max|TRHS - M| = #", b.mat(&rows(&back)), b.num(gap)),
        vec![b.matrix("TRHS", &rows(&back)).keyed("trhs"), b.scalar("\\max|TRHS - M|", gap).keyed("max_norm_trhs_minus_m")],
    );
        // Each factor is an answer of its own (copied and checked like the main result).
        b.result("translation", b.vector("t", &d.translation.to_array()));
        b.result("rotation", b.matrix3("R", &r3(&d.rotation)));
        b.result("axis", b.vector("\\mathbf{a}", &axis.to_array()));
        b.result("angle", b.scalar("\\theta", shown_angle));
        b.result("shear", b.matrix3("H", &r3(&d.shear)));
        b.result("scale", b.vector("s", &d.scale.to_array()));
        Ok(())
    }
}

/// Exercises on M = T·R·H·S: 1 M = T(d)·S(s), asked for s; 2 M = T(d)·R(θ)·S(s) about a
/// coordinate axis, asked for R; 3 with a shear, M = T(d)·Rz(θ)·H·S(s), asked for H. The matrix
/// is written from the factors' closed forms; the answer is the factor asked for (the result of
/// that label).
pub fn practice(level: u8, dice: &mut crate::practice::Dice) -> crate::practice::Practice {
    use crate::practice::{elementary, translation, Angle, Practice, State};
    let d = dice.ints3(-4, 4).map(|k| k as f64);
    let s = [0, 1, 2].map(|_| dice.pick(&[0.5, 1.0, 2.0, 3.0, 4.0]));
    let k = dice.below(3) as usize;
    let theta = Angle(dice.standard());
    let (c, sn) = theta.cos_sin();
    let r = if level == 1 {
        DMat4::IDENTITY
    } else {
        elementary(if level == 3 { 2 } else { k }, c, sn)
    };
    let h = if level == 3 {
        let mut h = DMat4::IDENTITY;
        h.col_mut(1)[0] = dice.pick(&[0.5, 1.0, 2.0, -1.0, -0.5]);
        if dice.coin() {
            h.col_mut(2)[1] = dice.pick(&[1.0, -1.0, 0.5]);
        }
        h
    } else {
        DMat4::IDENTITY
    };
    let m = translation(d) * r * h * DMat4::from_scale(DVec3::from_array(s));
    let entries: Vec<State> = rows(&m)
        .iter()
        .map(|row| {
            State::List(
                row.iter()
                    .map(|&x| State::text(crate::practice::typed_exact(x)))
                    .collect(),
            )
        })
        .collect();
    let state = State::editor(vec![
        ("op", State::text("matrix")),
        (
            "values",
            State::Object(vec![("rows", State::List(entries))]),
        ),
    ]);
    let given = crate::formula!(
        "M = #",
        crate::practice::EXACT.grid(rows(&m).iter().map(|r| &r[..]))
    );
    let three = |m: &DMat4| rows3(m).iter().map(|r| r.to_vec()).collect::<Vec<_>>();
    let (statement, (key, label), answer) = match level {
        1 => (
            crate::say!("M = T·S, with M below: write the scale factors s."),
            ("scale", "s"),
            s.iter().map(|&x| vec![x]).collect(),
        ),
        2 => (
            crate::say!("M = T·R·S, with M below: write the rotation R (3×3)."),
            ("rotation", "R"),
            three(&r),
        ),
        _ => (
            crate::say!(
                "M = T·R·H·S, with M below: write the shear H (3×3, unit upper triangular)."
            ),
            ("shear", "H"),
            three(&h),
        ),
    };
    Practice::rows(key, state, statement, answer)
        .labelled(label)
        .with_given(given)
}
