//! Scale S(sx, sy, sz), its inverse S⁻¹ = S(1/sx, 1/sy, 1/sz), and scaling about a fixed point
//! pf: M = T(pf)·S·T(−pf) (the lecture's "3D Scale").

use glam::{DMat4, DVec3};

use crate::base::matrix::rows;
use crate::context::{Settings, Transformation};
use crate::messages::errors::FieldError;
use crate::steps::math::Node;
use crate::steps::Builder;
use crate::text::input;
use crate::transformations::translation::translation_rows;

#[derive(Clone, Debug)]
pub struct ScaleRequest {
    /// sx, sy, sz as typed.
    pub s: [String; 3],
    /// About the origin or about `fixed` (when absent: about `fixed` if it is given).
    pub about: Option<About>,
    /// The fixed point pf, if the scaling is not about the origin.
    pub fixed: Option<[String; 3]>,
}

impl crate::base::json::FromJson for ScaleRequest {
    fn from_json(v: &crate::base::json::Json) -> Result<Self, String> {
        let o = v.object()?;
        Ok(ScaleRequest {
            s: o.get("s")?,
            about: o.opt("about")?,
            fixed: o.opt("fixed")?,
        })
    }
}

impl crate::context::Mistakes for ScaleRequest {
    fn negated(&self) -> Self {
        self.clone()
    }
    fn mistakes(&self, _: crate::base::units::AngleUnit) -> Vec<crate::context::Mistake<Self>> {
        Vec::new()
    }
}

/// What a scale is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum About {
    Origin,
    Fixed,
}

crate::json_names!(About { "origin" => About::Origin, "fixed" => About::Fixed });

struct Read {
    s: DVec3,
    fixed: Option<DVec3>,
}

fn read(req: &ScaleRequest, settings: &Settings) -> Result<Read, FieldError> {
    let s = input::vec3(
        "s",
        input::symbols(["sx", "sy", "sz"]),
        &req.s,
        settings.reader(),
    )?;
    for (i, axis) in ["x", "y", "z"].iter().enumerate() {
        if s[i] == 0.0 {
            return Err(FieldError::new(
                &format!("s.{}", axis),
                crate::say!("s{0} is 0: scaling by 0 flattens every point onto a plane, so nothing can undo it (S has no inverse)", *axis),
            ));
        }
    }
    let fixed = match (&req.fixed, req.about) {
        (_, Some(About::Origin)) => None,
        (None, Some(About::Fixed)) => {
            return Err(FieldError::new(
                "fixed.x",
                "Scaling about a fixed point needs the point pf",
            ))
        }
        (Some(f), _) => Some(input::vec3(
            "fixed",
            input::components(&"The fixed point".into()),
            f,
            settings.reader(),
        )?),
        (None, _) => None,
    };
    Ok(Read { s, fixed })
}

/// The matrix of scaling by `s` about `pf`: T(pf)·S·T(−pf), written out (its closed form).
pub fn about_point(s: DVec3, pf: DVec3) -> DMat4 {
    DMat4::from_translation(pf) * DMat4::from_scale(s) * DMat4::from_translation(-pf)
}

/// S (about the origin or about pf), read from its request.
pub struct Scale {
    r: Read,
    label: Node,
}

impl Scale {
    pub fn parse(req: &ScaleRequest, st: &Settings) -> Result<Self, FieldError> {
        let r = read(req, st)?;
        let list = st.list(&r.s.to_array());
        let label = match r.fixed {
            None => crate::formula!("S(#)", list),
            Some(_) => crate::formula!("S_{p_f}(#)", list),
        };
        Ok(Scale { r, label })
    }
}

const S_SYMBOLIC: &str = "S = \\begin{bmatrix} s_x & 0 & 0 & 0 \\\\ 0 & s_y & 0 & 0 \\\\ 0 & 0 & s_z & 0 \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}";

impl Transformation for Scale {
    fn matrix(&self) -> DMat4 {
        match self.r.fixed {
            None => DMat4::from_scale(self.r.s),
            Some(pf) => about_point(self.r.s, pf),
        }
    }

    fn symbol(&self) -> String {
        if self.r.fixed.is_some() { "M" } else { "S" }.into()
    }

    fn label(&self) -> Node {
        self.label.clone()
    }

    fn explain(&self, b: &mut Builder) -> Result<(), FieldError> {
        let r = &self.r;
        let s_rows = rows(&DMat4::from_scale(r.s));
        b.step(
        "The scale matrix S",
        "Scaling multiplies each coordinate by its own factor: x′ = sx·x, y′ = sy·y, z′ = sz·z, about the origin.",
        S_SYMBOLIC,
        crate::formula!("S = #", b.mat(&s_rows)),
        vec![b.vector("s", &r.s.to_array()).keyed("s"), b.matrix("S", &s_rows).keyed("s_matrix")],
    );
        let inv = rows(&DMat4::from_scale(r.s.recip()));
        b.step(
        "The inverse S⁻¹",
        "Undoing a scale divides by each factor again (none is 0).",
        "S^{-1} = \\begin{bmatrix} 1/s_x & 0 & 0 & 0 \\\\ 0 & 1/s_y & 0 & 0 \\\\ 0 & 0 & 1/s_z & 0 \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}",
        crate::formula!("S^{-1} = #", b.mat(&inv)),
        vec![b.matrix("S^{-1}", &inv).keyed("inverse")],
    );
        if let Some(pf) = r.fixed {
            let t_back = translation_rows(pf);
            let t_to = translation_rows(-pf);
            b.step(
            "Move the fixed point to the origin, scale, move it back",
            "Scaling about a point other than the origin: T(−pf) moves pf to the origin, S scales there, and T(pf) moves it back; the rightmost matrix acts first.",
            "M = T(p_f)\\,S\\,T(-p_f)",
            crate::formula!("M = # # #", b.mat(&t_back), b.mat(&s_rows), b.mat(&t_to)),
            vec![b.vector("p_f", &pf.to_array()).keyed(crate::steps::keys::PIVOT)],
        );
            let m = about_point(r.s, pf);
            let closed = (DVec3::ONE - r.s) * pf;
            b.step(
            "The product",
            "The fixed point stays where it is: the last column is (1 − s)·pf, component by component.",
            "M = \\begin{bmatrix} s_x & 0 & 0 & (1-s_x)x_f \\\\ 0 & s_y & 0 & (1-s_y)y_f \\\\ 0 & 0 & s_z & (1-s_z)z_f \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}",
            crate::formula!("M = #", b.mat(&rows(&m))),
            vec![b.vector("(1-s)p_f", &closed.to_array()).keyed("1_minus_s_p_f"), b.matrix("M", &rows(&m)).keyed("m")],
        );
        }
        Ok(())
    }
}

/// Exercises: 1 S(s) about the origin; 2 about a fixed point pf, T(pf)·S·T(−pf); 3 a mirror (a
/// negative factor) about a fixed point.
pub fn practice(level: u8, dice: &mut crate::practice::Dice) -> crate::practice::Practice {
    use crate::practice::{translation, tuple, Practice, State};
    let factor =
        |dice: &mut crate::practice::Dice| dice.pick(&[0.5, 2.0, 3.0, 1.5, 4.0, 0.25, 1.0]);
    let mut s = [factor(dice), factor(dice), factor(dice)];
    if s == [1.0, 1.0, 1.0] {
        s[dice.below(3) as usize] = 2.0;
    }
    let scale = glam::DMat4::from_scale(glam::DVec3::from_array(s));
    if level == 1 {
        return Practice::matrix(
            State::editor(vec![
                ("s", State::vec3(s)),
                ("about", State::text("origin")),
            ]),
            crate::say!(
                "Write the 4×4 scale matrix S(s) about the origin for s = {0}.",
                tuple(&s)
            ),
            scale,
        );
    }
    if level == 3 {
        s[dice.below(3) as usize] = -dice.pick(&[1.0, 2.0, 0.5]);
    }
    let f = dice.ints3(-4, 4).map(|k| k as f64);
    let m = translation(f)
        * glam::DMat4::from_scale(glam::DVec3::from_array(s))
        * translation(f.map(|x| -x));
    Practice::matrix(
        State::editor(vec![
            ("s", State::vec3(s)),
            ("about", State::text("fixed")),
            ("fixed", State::vec3(f)),
        ]),
        if level == 3 {
            crate::say!("Write the 4×4 matrix that scales by s = {0} about the fixed point pf = {1} (a negative factor mirrors).", tuple(&s), tuple(&f))
        } else {
            crate::say!(
                "Write the 4×4 matrix that scales by s = {0} about the fixed point pf = {1}.",
                tuple(&s),
                tuple(&f)
            )
        },
        m,
    )
}
