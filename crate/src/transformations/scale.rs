//! Scale S(sx, sy, sz), its inverse S⁻¹ = S(1/sx, 1/sy, 1/sz), and scaling about a fixed point
//! pf: M = T(pf)·S·T(−pf) (the lecture's "3D Scale").

use glam::{DMat4, DVec3};
use serde::Deserialize;

use crate::operation::{Built, Settings};
use crate::steps::Builder;
use crate::text::input::{self, FieldError};
use crate::transformations::matrix::rows;
use crate::transformations::translation::translation_rows;

#[derive(Clone, Debug, Deserialize)]
pub struct ScaleRequest {
    /// sx, sy, sz as typed.
    pub s: [String; 3],
    /// The fixed point pf, if the scaling is not about the origin.
    #[serde(default)]
    pub fixed: Option<[String; 3]>,
}

struct Read {
    s: DVec3,
    fixed: Option<DVec3>,
}

fn read(req: &ScaleRequest, settings: &Settings) -> Result<Read, FieldError> {
    let s = input::vec3("s", ["sx", "sy", "sz"], &req.s, settings.unit)?;
    for (i, axis) in ["x", "y", "z"].iter().enumerate() {
        if s[i] == 0.0 {
            return Err(FieldError::new(
                &format!("s.{}", axis),
                format!("s{axis} is 0: scaling by 0 flattens every point onto a plane, so nothing can undo it (S has no inverse)"),
            ));
        }
    }
    let fixed = match &req.fixed {
        Some(f) => Some(input::vec3(
            "fixed",
            [
                "The fixed point x",
                "The fixed point y",
                "The fixed point z",
            ],
            f,
            settings.unit,
        )?),
        None => None,
    };
    Ok(Read { s, fixed })
}

/// The matrix of scaling by `s` about `pf`: T(pf)·S·T(−pf), written out (its closed form).
pub fn about_point(s: DVec3, pf: DVec3) -> DMat4 {
    DMat4::from_translation(pf) * DMat4::from_scale(s) * DMat4::from_translation(-pf)
}

pub fn build(req: &ScaleRequest, st: &Settings) -> Result<Built, FieldError> {
    let r = read(req, st)?;
    Ok(match r.fixed {
        None => Built {
            matrix: DMat4::from_scale(r.s),
            symbol: "S".into(),
            label: crate::formula!("S(#)", st.list(&r.s.to_array())),
        },
        Some(pf) => Built {
            matrix: about_point(r.s, pf),
            symbol: "M".into(),
            label: crate::formula!("S_{p_f}(#)", st.list(&r.s.to_array())),
        },
    })
}

const S_SYMBOLIC: &str = "S = \\begin{bmatrix} s_x & 0 & 0 & 0 \\\\ 0 & s_y & 0 & 0 \\\\ 0 & 0 & s_z & 0 \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}";

pub fn derive(req: &ScaleRequest, st: &Settings, b: &mut Builder) -> Result<Built, FieldError> {
    let r = read(req, st)?;
    let s_rows = rows(&DMat4::from_scale(r.s));
    b.step(
        "The scale matrix S",
        "Scaling multiplies each coordinate by its own factor: x′ = sx·x, y′ = sy·y, z′ = sz·z, about the origin.",
        S_SYMBOLIC,
        crate::formula!("S = #", b.mat(&s_rows)),
        vec![b.vector("s", &r.s.to_array()), b.matrix("S", &s_rows)],
    );
    let inv = rows(&DMat4::from_scale(r.s.recip()));
    b.step(
        "The inverse S⁻¹",
        "Undoing a scale divides by each factor again (none is 0).",
        "S^{-1} = \\begin{bmatrix} 1/s_x & 0 & 0 & 0 \\\\ 0 & 1/s_y & 0 & 0 \\\\ 0 & 0 & 1/s_z & 0 \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}",
        crate::formula!("S^{-1} = #", b.mat(&inv)),
        vec![b.matrix("S^{-1}", &inv)],
    );
    if let Some(pf) = r.fixed {
        let t_back = translation_rows(pf);
        let t_to = translation_rows(-pf);
        b.step(
            "Move the fixed point to the origin, scale, move it back",
            "Scaling about a point other than the origin: T(−pf) moves pf to the origin, S scales there, and T(pf) moves it back; the rightmost matrix acts first.",
            "M = T(p_f)\\,S\\,T(-p_f)",
            crate::formula!("M = # # #", b.mat(&t_back), b.mat(&s_rows), b.mat(&t_to)),
            vec![b.vector("p_f", &pf.to_array()).keyed("pivot")],
        );
        let m = about_point(r.s, pf);
        let closed = (DVec3::ONE - r.s) * pf;
        b.step(
            "The product",
            "The fixed point stays where it is: the last column is (1 − s)·pf, component by component.",
            "M = \\begin{bmatrix} s_x & 0 & 0 & (1-s_x)x_f \\\\ 0 & s_y & 0 & (1-s_y)y_f \\\\ 0 & 0 & s_z & (1-s_z)z_f \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}",
            crate::formula!("M = #", b.mat(&rows(&m))),
            vec![b.vector("(1-s)p_f", &closed.to_array()), b.matrix("M", &rows(&m))],
        );
    }
    build(req, st)
}
