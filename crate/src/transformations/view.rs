//! The look-at view matrix (gluLookAt, three.js `lookAt`): the camera at `eye` looking at
//! `target`, with `up` fixing its roll, gives the orthonormal basis forward, right and true up, and
//! the view matrix V that takes world coordinates to the camera's (right-handed, the camera looking
//! down −z, as OpenGL and three.js). Viewing comes right after the lecture's transformations; V
//! is one of them (a rotation after a translation), so it can stand in a chain or be inverted.

use glam::{DMat4, DVec3, DVec4};
use serde::Deserialize;

use crate::context::{Settings, Transformation};
use crate::steps::math::Node;
use crate::steps::Builder;
use crate::text::input::{self, FieldError};
use crate::transformations::matrix::{rows, Rows4};

#[derive(Clone, Debug, Deserialize)]
pub struct LookAtRequest {
    pub eye: [String; 3],
    pub target: [String; 3],
    pub up: [String; 3],
}

/// Below this |f × û| (f and û unit) the up vector is taken as parallel to the direction of view:
/// it then fixes no roll, and the right vector would be rounding noise.
const PARALLEL_TOL: f64 = 1e-12;

/// The camera's basis: forward f (towards the target), right s = f × up normalised, true up
/// u = s × f; all unit and perpendicular.
#[derive(Clone, Copy, Debug)]
pub struct Frame {
    pub forward: DVec3,
    pub right: DVec3,
    pub up: DVec3,
}

/// The frame and view matrix of a camera at `eye` looking at `target` with `up` (gluLookAt):
/// V = [s; u; −f] (rows) times T(−eye).
///
/// # Errors
/// `eye` = `target` (no direction of view), `up` zero or parallel to it (no roll), or values so
/// large that the distance overflows.
pub fn look_at(eye: DVec3, target: DVec3, up: DVec3) -> Result<(Frame, DMat4), FieldError> {
    let d = target - eye;
    let scale = d.abs().max_element();
    if scale == 0.0 {
        return Err(FieldError::new(
            "target.x",
            "The target is where the eye is, so there is no direction to look in",
        ));
    }
    if !scale.is_finite() {
        return Err(FieldError::new(
            "target.x",
            "The target − eye is too large for a 64-bit number: move the points closer to the origin",
        ));
    }
    // Scaled by the largest component first, so that neither tiny nor huge distances lose the
    // direction.
    let forward = (d / scale).normalize();
    let up_scale = up.abs().max_element();
    if up_scale == 0.0 || !up_scale.is_finite() {
        return Err(FieldError::new(
            "up.x",
            "The up vector is zero (or too large), so it fixes no roll of the camera",
        ));
    }
    let up_unit = (up / up_scale).normalize();
    let side = forward.cross(up_unit);
    if side.length() <= PARALLEL_TOL {
        return Err(FieldError::new(
            "up.x",
            "The up vector is parallel to the direction of view, so it fixes no roll of the camera: choose an up that is not along target − eye",
        ));
    }
    // f × up is off by rounding in every direction, also along f; for an up leaning close to f
    // (|f × up| small) that would leave s out of f's perpendicular plane by ε/|f × up|. Removed,
    // s, u, −f are orthonormal to a few ε for every camera (tests/view.rs).
    let right = side.normalize();
    let right = (right - right.dot(forward) * forward).normalize();
    let true_up = right.cross(forward);
    let frame = Frame {
        forward,
        right,
        up: true_up,
    };
    let rotation = DMat4::from_cols(
        DVec4::new(right.x, true_up.x, -forward.x, 0.0),
        DVec4::new(right.y, true_up.y, -forward.y, 0.0),
        DVec4::new(right.z, true_up.z, -forward.z, 0.0),
        DVec4::W,
    );
    Ok((frame, rotation * DMat4::from_translation(-eye)))
}

/// The view matrix, read from its request.
pub struct LookAt {
    eye: DVec3,
    target: DVec3,
    up: DVec3,
    frame: Frame,
    view: DMat4,
    label: Node,
}

impl LookAt {
    pub fn parse(req: &LookAtRequest, s: &Settings) -> Result<Self, FieldError> {
        let eye = input::vec3(
            "eye",
            input::components(&"The eye".into()),
            &req.eye,
            s.unit,
        )?;
        let target = input::vec3(
            "target",
            input::components(&"The target".into()),
            &req.target,
            s.unit,
        )?;
        let up = input::vec3(
            "up",
            input::components(&"The up vector".into()),
            &req.up,
            s.unit,
        )?;
        let (frame, view) = look_at(eye, target, up)?;
        Ok(LookAt {
            eye,
            target,
            up,
            frame,
            view,
            label: crate::formula!("V(#)", s.list(&eye.to_array())),
        })
    }
}

impl Transformation for LookAt {
    fn matrix(&self) -> DMat4 {
        self.view
    }

    fn symbol(&self) -> String {
        "V".into()
    }

    fn label(&self) -> Node {
        self.label.clone()
    }

    fn explain(&self, b: &mut Builder) -> Result<(), FieldError> {
        let Frame { forward, right, up } = self.frame;
        let d = self.target - self.eye;
        b.step(
            "Forward: from the eye to the target",
            "The camera looks along f, the unit vector from the eye to the target.",
            "\\mathbf{f} = \\frac{\\mathbf{target} - \\mathbf{eye}}{|\\mathbf{target} - \\mathbf{eye}|}",
            crate::formula!(
                "\\mathbf{target} - \\mathbf{eye} = #,\\quad \\mathbf{f} = #",
                b.column(&d.to_array()),
                b.column(&forward.to_array())
            ),
            vec![b.vector("\\mathbf{f}", &forward.to_array())],
        );
        b.step(
            "Right: f × up",
            "The camera's right is perpendicular to the direction of view and to the up vector given; up only has to lean the right way, it need not be perpendicular to f.",
            "\\mathbf{s} = \\frac{\\mathbf{f} \\times \\mathbf{up}}{|\\mathbf{f} \\times \\mathbf{up}|}",
            crate::formula!(
                "\\mathbf{up} = #,\\quad \\mathbf{s} = #",
                b.column(&self.up.to_array()),
                b.column(&right.to_array())
            ),
            vec![b.vector("\\mathbf{s}", &right.to_array())],
        );
        b.step(
            "True up: s × f",
            "The up the camera really has is perpendicular to both: s, u and −f are an orthonormal, right-handed basis (the camera looks down its −z).",
            "\\mathbf{u} = \\mathbf{s} \\times \\mathbf{f}",
            crate::formula!("\\mathbf{u} = #", b.column(&up.to_array())),
            vec![b.vector("\\mathbf{u}", &up.to_array())],
        );
        let view: Rows4 = rows(&self.view);
        b.step(
            "The view matrix V",
            "V first moves the eye to the origin, T(−eye), then turns the basis onto the axes: its rows are s, u and −f. three.js's lookAt gives the camera's own orientation, the columns s, u, −f: the inverse of this rotation.",
            "V = \\begin{bmatrix} s_x & s_y & s_z & 0 \\\\ u_x & u_y & u_z & 0 \\\\ -f_x & -f_y & -f_z & 0 \\\\ 0 & 0 & 0 & 1 \\end{bmatrix} T(-\\mathbf{eye})",
            crate::formula!("V = #", b.mat(&view)),
            vec![b.matrix("V", &view)],
        );
        let eye_seen = self.view.transform_point3(self.eye);
        let target_seen = self.view.transform_point3(self.target);
        b.step(
            "Check: the eye goes to the origin, the target onto −z",
            "In camera coordinates the eye is the origin and the target lies straight ahead, at (0, 0, −distance).",
            "V\\,\\mathbf{eye} = \\mathbf{0},\\quad V\\,\\mathbf{target} = (0, 0, -|\\mathbf{target} - \\mathbf{eye}|)",
            crate::formula!(
                "V\\,\\mathbf{eye} = #,\\quad V\\,\\mathbf{target} = #",
                b.column(&eye_seen.to_array()),
                b.column(&target_seen.to_array())
            ),
            vec![
                b.vector("V\\mathbf{eye}", &eye_seen.to_array()),
                b.vector("V\\mathbf{target}", &target_seen.to_array()),
            ],
        );
        Ok(())
    }
}
