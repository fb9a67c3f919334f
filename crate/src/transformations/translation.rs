//! Translation T(d) and its inverse T⁻¹ = T(−d) (the lecture's "3D Translation").

use glam::{DMat4, DVec3};

use crate::base::matrix::{rows, Rows4};
use crate::context::{Settings, Transformation};
use crate::messages::errors::FieldError;
use crate::steps::math::Node;
use crate::steps::Builder;
use crate::text::input;

#[derive(Clone, Debug)]
pub struct TranslateRequest {
    /// dx, dy, dz as typed.
    pub d: [String; 3],
}

impl crate::base::json::FromJson for TranslateRequest {
    fn from_json(v: &crate::base::json::Json) -> Result<Self, String> {
        Ok(TranslateRequest {
            d: v.object()?.get("d")?,
        })
    }
}

impl crate::context::Mistakes for TranslateRequest {
    fn negated(&self) -> Self {
        self.clone()
    }
    fn mistakes(&self, _: crate::base::units::AngleUnit) -> Vec<crate::context::Mistake<Self>> {
        Vec::new()
    }
}

/// The lecture's T(d), rows as on paper.
pub fn translation_rows(d: DVec3) -> Rows4 {
    [
        [1.0, 0.0, 0.0, d.x],
        [0.0, 1.0, 0.0, d.y],
        [0.0, 0.0, 1.0, d.z],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

/// [`translation_rows`] with exact entries.
pub fn exact_translation_rows(d: &[crate::base::surd::Surd; 3]) -> crate::base::surd::ExactRows {
    use crate::base::surd::Surd;
    let (o, i) = (Surd::zero(), Surd::int(1));
    [
        [i.clone(), o.clone(), o.clone(), d[0].clone()],
        [o.clone(), i.clone(), o.clone(), d[1].clone()],
        [o.clone(), o.clone(), i.clone(), d[2].clone()],
        [o.clone(), o.clone(), o, i],
    ]
}

pub const T_SYMBOLIC: &str = "\\begin{bmatrix} 1 & 0 & 0 & d_x \\\\ 0 & 1 & 0 & d_y \\\\ 0 & 0 & 1 & d_z \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}";

/// T(d), read from its request.
pub struct Translation {
    d: DVec3,
    label: Node,
}

impl Translation {
    pub fn parse(req: &TranslateRequest, s: &Settings) -> Result<Self, FieldError> {
        let d = input::vec3("d", input::symbols(["dx", "dy", "dz"]), &req.d, s.reader())?;
        Ok(Translation {
            d,
            label: crate::formula!("T(#)", s.list(&d.to_array())),
        })
    }
}

impl Transformation for Translation {
    fn matrix(&self) -> DMat4 {
        DMat4::from_translation(self.d)
    }

    fn symbol(&self) -> String {
        "T".into()
    }

    fn label(&self) -> Node {
        self.label.clone()
    }

    /// T(d) and T⁻¹ with their steps.
    fn explain(&self, b: &mut Builder) -> Result<(), FieldError> {
        let d = self.d;
        let t = translation_rows(d);
        b.step(
            "The translation matrix T(d)",
            "A translation adds d to every point: p′ = p + d, written as one matrix product p′ = T·p with the point's w = 1 (a direction, w = 0, is not moved).",
            crate::formula!("T = #", T_SYMBOLIC),
            crate::formula!("T = #", b.mat(&t)),
            vec![b.vector("d", &d.to_array()).keyed("d"), b.matrix("T", &t).keyed("t")],
        );
        let inv = translation_rows(-d);
        let product = DMat4::from_translation(d) * DMat4::from_translation(-d);
        b.step(
            "The inverse T⁻¹ = T(−d)",
            "Undoing a translation moves back by −d; the check T·T⁻¹ = I holds exactly.",
            "T^{-1} = \\begin{bmatrix} 1 & 0 & 0 & -d_x \\\\ 0 & 1 & 0 & -d_y \\\\ 0 & 0 & 1 & -d_z \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}",
            crate::formula!("T^{-1} = #,\\quad T\\,T^{-1} = #", b.mat(&inv), b.mat(&rows(&product))),
            vec![b.matrix("T^{-1}", &inv).keyed("inverse")],
        );
        Ok(())
    }
}

/// Exercises: 1 T(d) for whole d; 2 d with halves; 3 the translation that undoes T(d), T(−d).
pub fn practice(level: u8, dice: &mut crate::practice::Dice) -> crate::practice::Practice {
    use crate::practice::{translation, tuple, Practice, State};
    let d = match level {
        1 => dice.ints3(-5, 5).map(|k| k as f64),
        _ => dice.ints3(-9, 9).map(|k| k as f64 / 2.0),
    };
    if level == 3 {
        let undo = d.map(|x| -x);
        return Practice::matrix(
            State::editor(vec![("d", State::vec3(undo))]),
            crate::say!(
                "Write the 4×4 matrix that undoes the translation by d = {0}.",
                tuple(&d)
            ),
            translation(undo),
        );
    }
    Practice::matrix(
        State::editor(vec![("d", State::vec3(d))]),
        crate::say!(
            "Write the 4×4 translation matrix T(d) for d = {0}.",
            tuple(&d)
        ),
        translation(d),
    )
}
