//! Rotation by θ about the axis through P1 and P2: the lecture's 7-matrix method,
//! M = T(P0)·Rx(−θx)·Ry(−θy)·Rz(θ)·Ry(θy)·Rx(θx)·T(−P0) with P0 = P1.
//!
//! The axis direction v = (P2 − P1)/|P2 − P1| = (αx, αy, αz) is first turned about x into the
//! xz-plane (cos θx = αz/d, sin θx = αy/d, d = √(αy² + αz²)), then about y onto the z axis. The
//! slide writes that Ry with cos θy = d and sin θy = −αx, i.e. θy = atan2(−αx, d), a negative
//! angle when αx > 0. When d = 0 the axis is the x axis itself: no x-turn is needed (Rx = I).

use glam::{DMat4, DVec3};

use crate::base::matrix::max_abs_difference;
use crate::base::matrix::{from_rows, rows, Rows4};
use crate::context::{Built, Settings, Transformation};
use crate::messages::errors::FieldError;
use crate::rotations::rodrigues;
use crate::rotations::rotation::{axis_rows, axis_rows_cs, Axis};
use crate::steps::math::Node;
use crate::steps::Builder;
use crate::text::input;
use crate::transformations::translation::translation_rows;

#[derive(Clone, Debug)]
pub struct ArbitraryAxisRequest {
    pub p1: [String; 3],
    pub p2: [String; 3],
    pub angle: String,
}

impl crate::base::json::FromJson for ArbitraryAxisRequest {
    fn from_json(v: &crate::base::json::Json) -> Result<Self, String> {
        let o = v.object()?;
        Ok(ArbitraryAxisRequest {
            p1: o.get("p1")?,
            p2: o.get("p2")?,
            angle: o.get("angle")?,
        })
    }
}

impl crate::context::Mistakes for ArbitraryAxisRequest {
    fn negated(&self) -> Self {
        ArbitraryAxisRequest {
            angle: crate::context::negated_text(&self.angle),
            ..self.clone()
        }
    }
    fn mistakes(&self, _: crate::base::units::AngleUnit) -> Vec<crate::context::Mistake<Self>> {
        Vec::new()
    }
}

/// Everything the method computes, in the lecture's names.
#[derive(Clone, Debug)]
pub struct SevenMatrices {
    pub p0: DVec3,
    pub u: DVec3,
    pub length: f64,
    /// v = (αx, αy, αz).
    pub v: DVec3,
    pub d: f64,
    /// (cos θx, sin θx); (1, 0) when d = 0.
    pub x_turn: (f64, f64),
    /// (cos θy, sin θy) = (d, −αx).
    pub y_turn: (f64, f64),
    pub theta: f64,
    /// The seven factors, left to right: T(P0), Rx(−θx), Ry(−θy), Rz(θ), Ry(θy), Rx(θx), T(−P0).
    pub factors: [Rows4; 7],
}

impl SevenMatrices {
    pub fn new(p1: DVec3, p2: DVec3, theta: f64) -> Result<SevenMatrices, FieldError> {
        let u = p2 - p1;
        if !u.is_finite() {
            return Err(FieldError::new(
                "p2.x",
                "P2 − P1 is too large for a 64-bit number: move the points closer to the origin",
            ));
        }
        let m = u.abs().max_element();
        if m == 0.0 {
            return Err(FieldError::new(
                "p2",
                "P1 and P2 are the same point, so they define no axis",
            )
            .beside("p1"));
        }
        let scaled = u / m;
        let v = scaled / scaled.length();
        let length = m * scaled.length();
        // hypot scales: √(αy² + αz²) squared would underflow for d below 1.5e-154.
        let d = v.y.hypot(v.z);
        let x_turn = if d > 0.0 {
            (v.z / d, v.y / d)
        } else {
            (1.0, 0.0)
        };
        let y_turn = (d, -v.x);
        let (cx, sx) = x_turn;
        let (cy, sy) = y_turn;
        let factors = [
            translation_rows(p1),
            axis_rows_cs(Axis::X, cx, -sx),
            axis_rows_cs(Axis::Y, cy, -sy),
            axis_rows(Axis::Z, theta),
            axis_rows_cs(Axis::Y, cy, sy),
            axis_rows_cs(Axis::X, cx, sx),
            translation_rows(-p1),
        ];
        Ok(SevenMatrices {
            p0: p1,
            u,
            length,
            v,
            d,
            x_turn,
            y_turn,
            theta,
            factors,
        })
    }

    /// The partial products, right to left: T(−P0), Rx(θx)·T(−P0), …, M.
    pub fn partial_products(&self) -> Vec<DMat4> {
        let mut acc = DMat4::IDENTITY;
        let mut out = Vec::with_capacity(7);
        for f in self.factors.iter().rev() {
            acc = from_rows(f) * acc;
            out.push(acc);
        }
        out
    }

    /// The same rotation by Rodrigues' formula, moved to P0: T(P0)·R(v, θ)·T(−P0).
    pub fn rodrigues_check(&self) -> DMat4 {
        DMat4::from_translation(self.p0)
            * rodrigues::matrix(self.v, self.theta)
            * DMat4::from_translation(-self.p0)
    }

    pub fn matrix(&self) -> DMat4 {
        self.factors
            .iter()
            .fold(DMat4::IDENTITY, |acc, f| acc * from_rows(f))
    }
}

fn read(req: &ArbitraryAxisRequest, s: &Settings) -> Result<(SevenMatrices, f64), FieldError> {
    let p1 = input::vec3(
        "p1",
        input::symbols(["P1 x", "P1 y", "P1 z"]),
        &req.p1,
        s.reader(),
    )?;
    let p2 = input::vec3(
        "p2",
        input::symbols(["P2 x", "P2 y", "P2 z"]),
        &req.p2,
        s.reader(),
    )?;
    let (theta, typed) = s.angle("angle", "The angle θ", &req.angle)?;
    let sm = SevenMatrices::new(p1, p2, theta)?;
    if s.display.exact {
        if let Some(inputs) = s.exact_inputs(&[("p1", p1), ("p2", p2)], ("angle", typed)) {
            sm.know_exactly(inputs);
        }
    }
    Ok((sm, typed))
}

impl SevenMatrices {
    /// Computes every value of the method exactly from exact P1, P2 and θ in degrees, beside the
    /// f64 ones, and records each that agrees ([`crate::base::surd::know`]): u, |u|, v, d, the
    /// turns' cosines and sines, the seven factors and the partial products. Stops where a value
    /// has no exact form here (|u| = √2 + … typed as radicals, θ not a standard angle).
    fn know_exactly(&self, (points, degrees): crate::context::ExactInputs) -> Option<()> {
        use crate::base::surd::{know, know_rows, product, Surd};
        use crate::rotations::rotation::exact_axis_rows;
        use crate::transformations::translation::exact_translation_rows;
        let [p1, p2] = [&points[0], &points[1]];
        let scale = p1
            .iter()
            .chain(p2)
            .map(|x| x.to_f64().abs())
            .fold(1.0, f64::max);
        let u: Vec<Surd> = p2
            .iter()
            .zip(p1)
            .map(|(b, a)| b.checked_sub(a))
            .collect::<Option<_>>()?;
        // The f64 axis must be the exact one to within a few ε of its length: P2 − P1 of two
        // large points that do not round exactly (1e15 + 0.3) would leave glam's values far from
        // the exact ones, and the decimals are then what is shown.
        let size = self.u.abs().max_element();
        if u.iter()
            .zip(self.u.to_array())
            .any(|(x, f)| (x.to_f64() - f).abs() > 4.0 * f64::EPSILON * size)
        {
            return None;
        }
        let square = |x: &Surd| x.checked_mul(x);
        let length = u
            .iter()
            .try_fold(Surd::zero(), |n, c| n.checked_add(&square(c)?))?
            .sqrt()?;
        let v: Vec<Surd> = u
            .iter()
            .map(|c| c.checked_div(&length))
            .collect::<Option<_>>()?;
        let d = square(&v[1])?.checked_add(&square(&v[2])?)?.sqrt()?;
        let (cx, sx) = if d.is_zero() {
            (Surd::int(1), Surd::zero())
        } else {
            (v[2].checked_div(&d)?, v[1].checked_div(&d)?)
        };
        let (cy, sy) = (d.clone(), v[0].checked_neg()?);
        for (value, x) in self
            .u
            .to_array()
            .iter()
            .zip(&u)
            .chain(self.v.to_array().iter().zip(&v))
        {
            know(*value, x, scale);
        }
        know(self.length, &length, scale);
        know(self.d, &d, 1.0);
        for (value, x) in [
            (self.x_turn.0, &cx),
            (self.x_turn.1, &sx),
            (self.y_turn.0, &cy),
            (self.y_turn.1, &sy),
        ] {
            know(value, x, 1.0);
            know(-value, &x.checked_neg()?, 1.0);
        }
        let (c, s) = (Surd::cos_deg(degrees)?, Surd::sin_deg(degrees)?);
        let minus = |p: &[Surd; 3]| -> Option<[Surd; 3]> {
            let [x, y, z] = p.each_ref().map(|c| c.checked_neg());
            Some([x?, y?, z?])
        };
        let factors = [
            exact_translation_rows(p1),
            exact_axis_rows(Axis::X, &cx, &sx.checked_neg()?)?,
            exact_axis_rows(Axis::Y, &cy, &sy.checked_neg()?)?,
            exact_axis_rows(Axis::Z, &c, &s)?,
            exact_axis_rows(Axis::Y, &cy, &sy)?,
            exact_axis_rows(Axis::X, &cx, &sx)?,
            exact_translation_rows(&minus(p1)?),
        ];
        for (f, x) in self.factors.iter().zip(&factors) {
            know_rows(f, x, scale);
        }
        let mut acc = factors[6].clone();
        for (k, p) in self.partial_products().iter().enumerate() {
            if k > 0 {
                acc = product(&factors[6 - k], &acc)?;
            }
            know_rows(&rows(p), &acc, scale);
        }
        // M as glam multiplies it (left to right, rounded otherwise than the partial products),
        // and the Rodrigues check's M: the same exact matrix.
        know_rows(&rows(&self.matrix()), &acc, scale);
        know_rows(&rows(&self.rodrigues_check()), &acc, scale);
        Some(())
    }
}

/// The rotation about the axis through P1 and P2 (the 7-matrix method), read from its request.
pub struct ArbitraryAxis {
    s: Settings,
    read: (SevenMatrices, f64),
    built: Built,
}

impl ArbitraryAxis {
    pub fn parse(req: &ArbitraryAxisRequest, s: &Settings) -> Result<Self, FieldError> {
        let read = read(req, s)?;
        let (sm, typed) = &read;
        let built = Built {
            matrix: sm.matrix(),
            symbol: "M".into(),
            label: crate::formula!("R_{P_1P_2}(#)", s.typed_angle(*typed)),
        };
        Ok(ArbitraryAxis {
            s: s.clone(),
            read,
            built,
        })
    }
}

const FACTOR_LABELS: [&str; 7] = [
    "T(P_0)",
    "R_x(-\\theta_x)",
    "R_y(-\\theta_y)",
    "R_z(\\theta)",
    "R_y(\\theta_y)",
    "R_x(\\theta_x)",
    "T(-P_0)",
];

impl Transformation for ArbitraryAxis {
    crate::built_accessors!();

    fn explain(&self, b: &mut Builder) -> Result<(), FieldError> {
        let (s, built) = (&self.s, self.built.clone());
        let (sm, typed) = self.read.clone();
        let v = sm.v;
        b.step(
            "The axis vector u = P2 − P1",
            "The axis runs from P1 to P2; P0 = P1 is the point on it that is moved to the origin.",
            "u = P_2 - P_1 = (x_2 - x_1,\\ y_2 - y_1,\\ z_2 - z_1)",
            crate::formula!(
                "u = #,\\quad P_0 = P_1 = #",
                b.column(&sm.u.to_array()),
                b.column(&sm.p0.to_array())
            ),
            vec![
                b.vector("u", &sm.u.to_array())
                    .keyed(crate::steps::keys::AXIS),
                b.vector("P_0", &sm.p0.to_array())
                    .keyed(crate::steps::keys::P0),
            ],
        );
        let phi = [v.x.acos(), v.y.acos(), v.z.acos()].map(f64::to_degrees);
        b.step(
        "Normalise: v and its direction cosines",
        "Dividing by the length gives the unit vector v = (αx, αy, αz); each α is the cosine of the angle between the axis and a coordinate axis, and their squares add to 1.",
        "v = \\frac{u}{\\lVert u \\rVert} = (\\alpha_x, \\alpha_y, \\alpha_z),\\quad \\cos\\phi_x = \\alpha_x,\\ \\cos\\phi_y = \\alpha_y,\\ \\cos\\phi_z = \\alpha_z,\\quad \\alpha_x^2 + \\alpha_y^2 + \\alpha_z^2 = 1",
        crate::formula!("\\lVert u \\rVert = #,\\quad v = #,\\quad \\phi_x = #^\\circ,\\ \\phi_y = #^\\circ,\\ \\phi_z = #^\\circ,\\quad {\\textstyle\\sum \\alpha^2} = #", b.num(sm.length), b.column(&v.to_array()), b.num(phi[0]), b.num(phi[1]), b.num(phi[2]), b.num(v.length_squared())),
        vec![b.scalar("\\lVert u \\rVert", sm.length).keyed("u_norm"), b.vector("v", &v.to_array()).keyed("v"), b.vector("\\phi\\ (^\\circ)", &phi).keyed("phi")],
    );
        b.step(
            "d, the length of v's projection on the yz-plane",
            "d is what the x-turn works with: the part of v that the turn about x can move.",
            "d = \\sqrt{\\alpha_y^2 + \\alpha_z^2}",
            crate::formula!(
                "d = \\sqrt{(#)^2 + (#)^2} = #",
                b.num_nonzero(v.y),
                b.num_nonzero(v.z),
                b.num_nonzero(sm.d)
            ),
            vec![b.scalar("d", sm.d).keyed("d")],
        );
        let (cx, sx) = sm.x_turn;
        let theta_x = sx.atan2(cx);
        let in_xz = from_rows(&sm.factors[5]).transform_vector3(v);
        if sm.d > 0.0 {
            b.step(
            "Rx(θx): turn v about x into the xz-plane",
            if sm.d <= crate::base::format::INTEGER_TOLERANCE {
                crate::say!("d = {0} is tiny but not 0: the axis is not exactly the x axis, so the x-turn is made.", crate::base::format::number_nonzero(sm.d, b.precision()))
            } else {
                crate::messages::sentence::Sentence::none()
            }
            .and(crate::say!("cos θx = αz/d and sin θx = αy/d, so θx = {0}°; afterwards v has no y component.", b.display().text(theta_x.to_degrees()))),
            "\\cos\\theta_x = \\frac{\\alpha_z}{d},\\quad \\sin\\theta_x = \\frac{\\alpha_y}{d},\\quad R_x(\\theta_x) = \\begin{bmatrix} 1 & 0 & 0 & 0 \\\\ 0 & \\frac{\\alpha_z}{d} & -\\frac{\\alpha_y}{d} & 0 \\\\ 0 & \\frac{\\alpha_y}{d} & \\frac{\\alpha_z}{d} & 0 \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}",
            crate::formula!("\\cos\\theta_x = #,\\ \\sin\\theta_x = #,\\ \\theta_x = #^\\circ,\\quad R_x(\\theta_x) = #,\\quad R_x(\\theta_x)\\,v = #", b.num(cx), b.num(sx), b.num(theta_x.to_degrees()), b.mat(&sm.factors[5]), b.column(&in_xz.to_array())),
            vec![b.scalar("\\theta_x", theta_x).keyed("theta_x"), b.matrix("R_x(\\theta_x)", &sm.factors[5]).keyed("r_x_theta_x"), b.vector("R_x(\\theta_x)\\,v", &in_xz.to_array()).keyed("r_x_theta_x_v")],
        );
        } else {
            b.step(
            "Rx(θx): not needed, the axis is the x axis",
            "d = 0 means αy = αz = 0: v already lies in the xz-plane (it is ±x), so αz/d is 0/0 and no x-turn is made: θx = 0 and Rx(θx) is the identity.",
            "d = 0 \\;\\Rightarrow\\; \\theta_x = 0,\\quad R_x(\\theta_x) = I",
            crate::formula!("R_x(\\theta_x) = #", b.mat(&sm.factors[5])),
            vec![b.scalar("\\theta_x", 0.0).keyed("theta_x"), b.matrix("R_x(\\theta_x)", &sm.factors[5]).keyed("r_x_theta_x")],
        );
        }
        let (cy, sy) = sm.y_turn;
        let theta_y = sy.atan2(cy);
        let on_z = from_rows(&sm.factors[4]).transform_vector3(in_xz);
        b.step(
        "Ry(θy): turn v about y onto the z axis",
        crate::say!("The slide's Ry(θy) has d on the diagonal and −αx top right: cos θy = d and sin θy = −αx, so θy = atan2(−αx, d) = {0}° (negative when αx > 0). Afterwards v is the z axis.", b.display().text(theta_y.to_degrees())),
        "\\cos\\theta_y = d,\\quad \\sin\\theta_y = -\\alpha_x,\\quad R_y(\\theta_y) = \\begin{bmatrix} d & 0 & -\\alpha_x & 0 \\\\ 0 & 1 & 0 & 0 \\\\ \\alpha_x & 0 & d & 0 \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}",
        crate::formula!("\\theta_y = #^\\circ,\\quad R_y(\\theta_y) = #,\\quad R_y(\\theta_y)R_x(\\theta_x)\\,v = #", b.num(theta_y.to_degrees()), b.mat(&sm.factors[4]), b.column(&on_z.to_array())),
        vec![b.scalar("\\theta_y", theta_y).keyed("theta_y"), b.matrix("R_y(\\theta_y)", &sm.factors[4]).keyed("r_y_theta_y"), b.vector("R_yR_x\\,v", &on_z.to_array()).keyed("r_yr_x_v")],
    );
        b.step(
        "Rz(θ): the rotation itself, about the aligned axis",
        "With the axis on z, the wanted rotation is the lecture's Rz(θ).",
        "R_z(\\theta) = \\begin{bmatrix} \\cos\\theta & -\\sin\\theta & 0 & 0 \\\\ \\sin\\theta & \\cos\\theta & 0 & 0 \\\\ 0 & 0 & 1 & 0 \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}",
        crate::formula!("\\theta = #,\\quad R_z(\\theta) = #", s.typed_angle(typed), b.mat(&sm.factors[3])),
        vec![b.matrix("R_z(\\theta)", &sm.factors[3]).keyed("r_z_theta")],
    );
        b.step(
        "Undo the alignment and the translation",
        "Rx(−θx) and Ry(−θy) are the transposes of Rx(θx) and Ry(θy) (the signs of the sines flip); T(P0) moves back.",
        "R_x(-\\theta_x) = R_x(\\theta_x)^T,\\quad R_y(-\\theta_y) = R_y(\\theta_y)^T,\\quad T(P_0)",
        crate::formula!("R_x(-\\theta_x) = #,\\quad R_y(-\\theta_y) = #,\\quad T(P_0) = #", b.mat(&sm.factors[1]), b.mat(&sm.factors[2]), b.mat(&sm.factors[0])),
        vec![
            b.matrix("R_x(-\\theta_x)", &sm.factors[1]).keyed("r_x_minus_theta_x"),
            b.matrix("R_y(-\\theta_y)", &sm.factors[2]).keyed("r_y_minus_theta_y"),
            b.matrix("T(P_0)", &sm.factors[0]).keyed("t_p_0"),
            b.matrix("T(-P_0)", &sm.factors[6]).keyed("t_minus_p_0"),
        ],
    );
        let partials = sm.partial_products();
        let mut numeric = Vec::new();
        let mut values = Vec::new();
        for (k, p) in partials.iter().enumerate() {
            let label: String = FACTOR_LABELS[6 - k..].concat();
            numeric.push(crate::formula!(
                "# = #",
                Node::label(&label),
                b.mat(&rows(p))
            ));
            values.push(
                b.matrix(&label, &rows(p))
                    .keyed(&format!("partial.{}", k + 1)),
            );
        }
        b.step(
        "Multiply the seven matrices, right to left",
        "T(−P0) acts first, so the product is built from the right; each line adds one factor on the left.",
        crate::formula!("M = #", Node::label(&FACTOR_LABELS.concat())),
        crate::steps::math::Node::lines(numeric),
        values,
    );
        let rodrigues = rows(&sm.rodrigues_check());
        let m = rows(&built.matrix);
        let gap = max_abs_difference(&m, &rodrigues);
        b.step(
        "Check against Rodrigues' formula",
        "The same rotation built directly from the axis v and θ (moved to P0 the same way) agrees with the seven-matrix product.",
        "M = T(P_0)\\left(I\\cos\\theta + \\operatorname{Sym}(v)(1-\\cos\\theta) + \\operatorname{Skew}(v)\\sin\\theta\\right)T(-P_0)",
        crate::formula!("M_{\\text{Rodrigues}} = #,\\quad \\max|M - M_{\\text{Rodrigues}}| = #", b.mat(&rodrigues), b.num(gap)),
        vec![b.matrix("M_{\\text{Rodrigues}}", &rodrigues).keyed("m_rodrigues"), b.scalar("\\max|M - M_{\\text{Rodrigues}}|", gap).keyed("rodrigues_gap")],
    );
        Ok(())
    }
}

/// Exercises: 1 the axis through the origin and a point of whole distance, such as (1, 2, 2); 2 a
/// general P1, P2 (P2 − P1 of whole length); 3 an axis parallel to x, where d = 0 and Rx(α) is the
/// identity. The answer is T(P1)·R(θ)·T(−P1) with R written out from u = (P2 − P1)/|P2 − P1|
/// (Rodrigues' form, not the seven matrices).
pub fn practice(
    level: u8,
    dice: &mut crate::practice::Dice,
    unit: crate::base::units::AngleUnit,
) -> crate::practice::Practice {
    use crate::practice::{
        about, translation, tuple, whole_direction, Angle, Practice, State, FIRST,
    };
    let p1 = match level {
        1 => [0.0; 3],
        _ => dice.ints3(-4, 4).map(|k| k as f64),
    };
    let (dir, length) = match level {
        3 => {
            let k = dice.nonzero(-4, 4) as f64;
            ([k, 0.0, 0.0], k.abs())
        }
        // Not parallel to x: that is level 3's case.
        _ => loop {
            let (v, n) = whole_direction(dice);
            if v[1] != 0.0 || v[2] != 0.0 {
                break (v, n);
            }
        },
    };
    let theta = Angle(match level {
        1 => dice.pick(FIRST),
        _ => dice.standard(),
    });
    let p2 = [p1[0] + dir[0], p1[1] + dir[1], p1[2] + dir[2]];
    let (c, s) = theta.cos_sin();
    let u = dir.map(|x| x / length);
    let m = translation(p1) * about(u, c, s) * translation(p1.map(|x| -x));
    Practice::matrix(
        State::editor(vec![
            ("p1", State::vec3(p1)),
            ("p2", State::vec3(p2)),
            ("angle", State::text(theta.field(unit))),
        ]),
        crate::say!("Write the 4×4 matrix of the rotation by θ = {0} about the axis through P1 = {1} and P2 = {2} (from P1 towards P2).", theta.shown(unit), tuple(&p1), tuple(&p2)),
        m,
    )
}
