//! The look-at view matrix (gluLookAt, three.js `lookAt`): the camera at `eye` looking at
//! `target`, with `up` fixing its roll, gives the orthonormal basis forward, right and true up, and
//! the view matrix V that takes world coordinates to the camera's (right-handed, the camera looking
//! down −z, as OpenGL and three.js). Viewing comes right after the lecture's transformations; V
//! is one of them (a rotation after a translation), so it can stand in a chain or be inverted.

use glam::{DMat4, DVec3, DVec4};

use crate::base::matrix::{rows, Rows4};
use crate::context::{Settings, Transformation};
use crate::messages::errors::FieldError;
use crate::steps::math::Node;
use crate::steps::Builder;
use crate::text::input;

#[derive(Clone, Debug)]
pub struct LookAtRequest {
    pub eye: [String; 3],
    pub target: [String; 3],
    pub up: [String; 3],
}

impl crate::base::json::FromJson for LookAtRequest {
    fn from_json(v: &crate::base::json::Json) -> Result<Self, String> {
        let o = v.object()?;
        Ok(LookAtRequest {
            eye: o.get("eye")?,
            target: o.get("target")?,
            up: o.get("up")?,
        })
    }
}

impl crate::context::Mistakes for LookAtRequest {
    fn negated(&self) -> Self {
        self.clone()
    }
    fn mistakes(&self, _: crate::base::units::AngleUnit) -> Vec<crate::context::Mistake<Self>> {
        Vec::new()
    }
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
            s.reader(),
        )?;
        let target = input::vec3(
            "target",
            input::components(&"The target".into()),
            &req.target,
            s.reader(),
        )?;
        let up = input::vec3(
            "up",
            input::components(&"The up vector".into()),
            &req.up,
            s.reader(),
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
            vec![b.vector("\\mathbf{f}", &forward.to_array()).keyed("f")],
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
            vec![b.vector("\\mathbf{s}", &right.to_array()).keyed("s")],
        );
        b.step(
            "True up: s × f",
            "The up the camera really has is perpendicular to both: s, u and −f are an orthonormal, right-handed basis (the camera looks down its −z).",
            "\\mathbf{u} = \\mathbf{s} \\times \\mathbf{f}",
            crate::formula!("\\mathbf{u} = #", b.column(&up.to_array())),
            vec![b.vector("\\mathbf{u}", &up.to_array()).keyed("u")],
        );
        let view: Rows4 = rows(&self.view);
        b.step(
            "The view matrix V",
            "V first moves the eye to the origin, T(−eye), then turns the basis onto the axes: its rows are s, u and −f. three.js's lookAt gives the camera's own orientation, the columns s, u, −f: the inverse of this rotation.",
            "V = \\begin{bmatrix} s_x & s_y & s_z & 0 \\\\ u_x & u_y & u_z & 0 \\\\ -f_x & -f_y & -f_z & 0 \\\\ 0 & 0 & 0 & 1 \\end{bmatrix} T(-\\mathbf{eye})",
            crate::formula!("V = #", b.mat(&view)),
            vec![b.matrix("V", &view).keyed("v")],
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
                b.vector("V\\mathbf{eye}", &eye_seen.to_array()).keyed("v_eye"),
                b.vector("V\\mathbf{target}", &target_seen.to_array()).keyed("v_target"),
            ],
        );
        Ok(())
    }
}

/// Which projection, and from what.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ProjectionKind {
    /// From the vertical field of view and the aspect ratio (gluPerspective, three.js
    /// PerspectiveCamera).
    Perspective,
    /// From the near plane's edges (glFrustum, three.js makePerspective).
    Frustum,
    /// A box (glOrtho, three.js makeOrthographic).
    Orthographic,
}

crate::json_names!(ProjectionKind {
    "perspective" => ProjectionKind::Perspective,
    "frustum" => ProjectionKind::Frustum,
    "orthographic" => ProjectionKind::Orthographic,
});

/// Where clip space puts depth: OpenGL's z in [−1, 1], or WebGPU's and Direct3D's [0, 1].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Depth {
    #[default]
    MinusOne,
    Zero,
}

crate::json_names!(Depth { "minus_one" => Depth::MinusOne, "zero" => Depth::Zero });

#[derive(Clone, Debug)]
pub struct ProjectionRequest {
    pub kind: ProjectionKind,
    pub fov: Option<String>,
    pub aspect: Option<String>,
    pub left: Option<String>,
    pub right: Option<String>,
    pub bottom: Option<String>,
    pub top: Option<String>,
    pub near: String,
    pub far: String,
    pub depth: Depth,
}

impl crate::base::json::FromJson for ProjectionRequest {
    fn from_json(v: &crate::base::json::Json) -> Result<Self, String> {
        let o = v.object()?;
        Ok(ProjectionRequest {
            kind: o.get("kind")?,
            fov: o.opt("fov")?,
            aspect: o.opt("aspect")?,
            left: o.opt("left")?,
            right: o.opt("right")?,
            bottom: o.opt("bottom")?,
            top: o.opt("top")?,
            near: o.get("near")?,
            far: o.get("far")?,
            depth: o.or_default("depth")?,
        })
    }
}

impl crate::context::Mistakes for ProjectionRequest {
    fn negated(&self) -> Self {
        self.clone()
    }
    fn mistakes(&self, _: crate::base::units::AngleUnit) -> Vec<crate::context::Mistake<Self>> {
        Vec::new()
    }
}

/// The six planes of the view volume (right-handed, the camera at the origin looking down −z:
/// the near and far planes at z = −near and z = −far).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Planes {
    pub left: f64,
    pub right: f64,
    pub bottom: f64,
    pub top: f64,
    pub near: f64,
    pub far: f64,
}

/// The projection matrix (rows as on paper) of the view volume `p`: perspective (glFrustum) or
/// orthographic (glOrtho), with depth in [−1, 1] or [0, 1].
pub fn projection_rows(p: Planes, perspective: bool, depth: Depth) -> Rows4 {
    let Planes {
        left: l,
        right: r,
        bottom: b,
        top: t,
        near: n,
        far: f,
    } = p;
    let (w, h, d) = (r - l, t - b, f - n);
    if perspective {
        let (z, zw) = match depth {
            Depth::MinusOne => (-(f + n) / d, -2.0 * f * n / d),
            Depth::Zero => (-f / d, -f * n / d),
        };
        [
            [2.0 * n / w, 0.0, (r + l) / w, 0.0],
            [0.0, 2.0 * n / h, (t + b) / h, 0.0],
            [0.0, 0.0, z, zw],
            [0.0, 0.0, -1.0, 0.0],
        ]
    } else {
        let (z, zw) = match depth {
            Depth::MinusOne => (-2.0 / d, -(f + n) / d),
            Depth::Zero => (-1.0 / d, -n / d),
        };
        [
            [2.0 / w, 0.0, 0.0, -(r + l) / w],
            [0.0, 2.0 / h, 0.0, -(t + b) / h],
            [0.0, 0.0, z, zw],
            [0.0, 0.0, 0.0, 1.0],
        ]
    }
}

/// A projection matrix, read from its request.
pub struct Projection {
    kind: ProjectionKind,
    depth: Depth,
    planes: Planes,
    /// The field of view (as typed, drawn in the request's unit) and the aspect ratio, where the
    /// perspective comes from them.
    fov: Option<(Node, f64)>,
    matrix: DMat4,
    label: Node,
}

fn need_number(
    v: &Option<String>,
    field: &str,
    name: &'static str,
    s: &Settings,
) -> Result<f64, FieldError> {
    let text = v.as_deref().unwrap_or("");
    input::number(field, name, text, s.reader())
}

impl Projection {
    pub fn parse(req: &ProjectionRequest, s: &Settings) -> Result<Self, FieldError> {
        let near = input::number("near", "near", &req.near, s.reader())?;
        let far = input::number("far", "far", &req.far, s.reader())?;
        let perspective = req.kind != ProjectionKind::Orthographic;
        if perspective && near <= 0.0 {
            return Err(FieldError::new(
                "near",
                "near must be positive: the camera is at the origin, and a perspective divides by the distance in front of it",
            ));
        }
        if far == near || (perspective && far < near) {
            return Err(FieldError::new(
                "far",
                "far must lie beyond near: the view volume between them would be empty",
            ));
        }
        let mut fov = None;
        let planes = match req.kind {
            ProjectionKind::Perspective => {
                let (theta, typed) =
                    s.angle("fov", "The field of view", req.fov.as_deref().unwrap_or(""))?;
                if !(theta > 0.0 && theta < std::f64::consts::PI) {
                    return Err(FieldError::new(
                        "fov",
                        "The field of view must lie strictly between 0° and 180°",
                    ));
                }
                let aspect = need_number(&req.aspect, "aspect", "The aspect ratio", s)?;
                if aspect <= 0.0 {
                    return Err(FieldError::new(
                        "aspect",
                        "The aspect ratio (width / height) must be positive",
                    ));
                }
                fov = Some((s.typed_angle(typed), aspect));
                let top = near * (theta / 2.0).tan();
                let right = top * aspect;
                Planes {
                    left: -right,
                    right,
                    bottom: -top,
                    top,
                    near,
                    far,
                }
            }
            _ => {
                let left = need_number(&req.left, "left", "left", s)?;
                let right = need_number(&req.right, "right", "right", s)?;
                let bottom = need_number(&req.bottom, "bottom", "bottom", s)?;
                let top = need_number(&req.top, "top", "top", s)?;
                if right == left {
                    return Err(FieldError::new(
                        "right",
                        "right equals left: the view volume has no width",
                    ));
                }
                if top == bottom {
                    return Err(FieldError::new(
                        "top",
                        "top equals bottom: the view volume has no height",
                    ));
                }
                Planes {
                    left,
                    right,
                    bottom,
                    top,
                    near,
                    far,
                }
            }
        };
        let r = projection_rows(planes, perspective, req.depth);
        if r.iter().flatten().any(|x| !x.is_finite()) {
            return Err(FieldError::new(
                "far",
                "The projection's entries are too large for 64-bit numbers: bring near and far, or the planes, closer together in scale",
            ));
        }
        let label = if perspective {
            crate::formula!("P(#)", s.list(&[near, far]))
        } else {
            crate::formula!("O(#)", s.list(&[near, far]))
        };
        Ok(Projection {
            kind: req.kind,
            depth: req.depth,
            planes,
            fov,
            matrix: crate::base::matrix::from_rows(&r),
            label,
        })
    }
}

impl Transformation for Projection {
    fn matrix(&self) -> DMat4 {
        self.matrix
    }

    fn symbol(&self) -> String {
        if self.kind == ProjectionKind::Orthographic {
            "O".into()
        } else {
            "P".into()
        }
    }

    fn label(&self) -> Node {
        self.label.clone()
    }

    fn explain(&self, b: &mut Builder) -> Result<(), FieldError> {
        let p = self.planes;
        let perspective = self.kind != ProjectionKind::Orthographic;
        b.convention(match self.depth {
            Depth::MinusOne => "Clip space as OpenGL's: after the divide by w, x, y and z each lie in [−1, 1] inside the view volume (z = −1 on the near plane).",
            Depth::Zero => "Clip space as WebGPU's and Direct3D's: after the divide by w, z lies in [0, 1] inside the view volume (z = 0 on the near plane); x and y in [−1, 1].",
        });
        b.convention("Right-handed, the camera at the origin looking down −z: the near and far planes are at z = −near and z = −far.");
        if let Some((theta, aspect)) = &self.fov {
            b.step(
                "The near plane from the field of view",
                "The vertical field of view θ and the aspect ratio (width / height) fix the near plane's edges: top = near·tan(θ/2), right = top·aspect, and the frustum is symmetric.",
                "t = n\\tan\\tfrac{\\theta}{2},\\quad b = -t,\\quad r = t\\cdot\\text{aspect},\\quad l = -r",
                crate::formula!(
                    "\\theta = #,\\quad \\text{aspect} = #,\\quad t = #,\\quad r = #",
                    theta,
                    b.num(*aspect),
                    b.num(p.top),
                    b.num(p.right)
                ),
                vec![b.scalar("t", p.top).keyed("t"), b.scalar("r", p.right).keyed("r")],
            );
        }
        let rows = rows(&self.matrix);
        let (title, why, symbolic) = match (perspective, self.depth) {
            (true, Depth::MinusOne) => (
                "The perspective matrix P (glFrustum)",
                "x and y are scaled by 2n over the near plane's width and height, z is mapped so that the near plane goes to −1 and the far plane to +1, and the last row puts −z into w: dividing by w is what makes far things small.",
                "P = \\begin{bmatrix} \\frac{2n}{r-l} & 0 & \\frac{r+l}{r-l} & 0 \\\\ 0 & \\frac{2n}{t-b} & \\frac{t+b}{t-b} & 0 \\\\ 0 & 0 & -\\frac{f+n}{f-n} & -\\frac{2fn}{f-n} \\\\ 0 & 0 & -1 & 0 \\end{bmatrix}",
            ),
            (true, Depth::Zero) => (
                "The perspective matrix P (depth in [0, 1])",
                "x and y are scaled by 2n over the near plane's width and height, z is mapped so that the near plane goes to 0 and the far plane to 1, and the last row puts −z into w: dividing by w is what makes far things small.",
                "P = \\begin{bmatrix} \\frac{2n}{r-l} & 0 & \\frac{r+l}{r-l} & 0 \\\\ 0 & \\frac{2n}{t-b} & \\frac{t+b}{t-b} & 0 \\\\ 0 & 0 & -\\frac{f}{f-n} & -\\frac{fn}{f-n} \\\\ 0 & 0 & -1 & 0 \\end{bmatrix}",
            ),
            (false, Depth::MinusOne) => (
                "The orthographic matrix O (glOrtho)",
                "An orthographic projection only moves the box's centre to the origin and scales it to the cube [−1, 1]³ (z flipped, so that the near plane goes to −1); w stays 1, so nothing shrinks with distance.",
                "O = \\begin{bmatrix} \\frac{2}{r-l} & 0 & 0 & -\\frac{r+l}{r-l} \\\\ 0 & \\frac{2}{t-b} & 0 & -\\frac{t+b}{t-b} \\\\ 0 & 0 & -\\frac{2}{f-n} & -\\frac{f+n}{f-n} \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}",
            ),
            (false, Depth::Zero) => (
                "The orthographic matrix O (depth in [0, 1])",
                "An orthographic projection only moves the box's centre to the origin and scales it, x and y to [−1, 1] and z to [0, 1] (flipped, so that the near plane goes to 0); w stays 1, so nothing shrinks with distance.",
                "O = \\begin{bmatrix} \\frac{2}{r-l} & 0 & 0 & -\\frac{r+l}{r-l} \\\\ 0 & \\frac{2}{t-b} & 0 & -\\frac{t+b}{t-b} \\\\ 0 & 0 & -\\frac{1}{f-n} & -\\frac{n}{f-n} \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}",
            ),
        };
        let sym = self.symbol();
        b.step(
            title,
            why,
            symbolic,
            crate::formula!(
                "l = #,\\ r = #,\\ b = #,\\ t = #,\\ n = #,\\ f = #,\\quad # = #",
                b.num(p.left),
                b.num(p.right),
                b.num(p.bottom),
                b.num(p.top),
                b.num(p.near),
                b.num(p.far),
                Node::label(&sym),
                b.mat(&rows)
            ),
            vec![b.matrix(&sym, &rows).keyed("p")],
        );
        // The centres of the near and far planes, through the matrix and the divide by w.
        let clip = |z: f64| {
            let c = self.matrix * DVec4::new(0.0, 0.0, z, 1.0);
            (c, c.truncate() / c.w)
        };
        let (near_clip, near_ndc) = clip(-p.near);
        let (far_clip, far_ndc) = clip(-p.far);
        b.step(
            "Check: the near and far planes, divided by w",
            "The centre of the near plane, (0, 0, −n), and of the far plane, (0, 0, −f), go through the matrix and are divided by their w: they land on the ends of the depth range.",
            "\\mathbf{p}_{\\text{ndc}} = \\frac{(x', y', z')}{w'}",
            crate::formula!(
                "# (0, 0, -n, 1) = #,\\ \\frac{z'}{w'} = #;\\quad # (0, 0, -f, 1) = #,\\ \\frac{z'}{w'} = #",
                Node::label(&sym),
                b.list_sep(&near_clip.to_array(), ", "),
                b.num(near_ndc.z),
                Node::label(&sym),
                b.list_sep(&far_clip.to_array(), ", "),
                b.num(far_ndc.z)
            ),
            vec![
                b.scalar("z_{\\text{near}}", near_ndc.z).keyed("z_near"),
                b.scalar("z_{\\text{far}}", far_ndc.z).keyed("z_far"),
            ],
        );
        Ok(())
    }
}

/// Exercises: 1 a camera on the x or z axis looking at the origin with up y; 2 a camera at a whole
/// distance such as (1, 2, 2) from any target; 3 an up vector that is not perpendicular to the
/// view (Gram–Schmidt gives the true up). The answer is V = [s; u; −f]·T(−eye) from f, s = f × up
/// normalised, u = s × f.
pub fn practice_look_at(level: u8, dice: &mut crate::practice::Dice) -> crate::practice::Practice {
    use crate::practice::{tuple, whole_direction, Practice, State};
    let (eye, target, up) = loop {
        let (dir, target) = match level {
            1 => {
                let mut d = [0.0; 3];
                d[dice.pick(&[0usize, 2])] = dice.nonzero(-6, 6) as f64;
                (d, [0.0; 3])
            }
            _ => {
                let (v, _) = whole_direction(dice);
                let k = dice.pick(&[1.0, 2.0]);
                (v.map(|x| k * x), dice.ints3(-3, 3).map(|k| k as f64))
            }
        };
        let up = match level {
            3 => dice.pick(&[
                [0.0, 1.0, 1.0],
                [1.0, 1.0, 0.0],
                [0.0, 2.0, 1.0],
                [1.0, 2.0, 0.0],
            ]),
            _ => [0.0, 1.0, 0.0],
        };
        let eye = [target[0] + dir[0], target[1] + dir[1], target[2] + dir[2]];
        let f = DVec3::from_array(target) - DVec3::from_array(eye);
        if f.normalize()
            .cross(DVec3::from_array(up).normalize())
            .length()
            > 1e-6
        {
            break (eye, target, up);
        }
    };
    let (e, t, u0) = (
        DVec3::from_array(eye),
        DVec3::from_array(target),
        DVec3::from_array(up),
    );
    let f = (t - e).normalize();
    let s = f.cross(u0).normalize();
    let u = s.cross(f);
    let m = DMat4::from_cols(
        DVec4::new(s.x, u.x, -f.x, 0.0),
        DVec4::new(s.y, u.y, -f.y, 0.0),
        DVec4::new(s.z, u.z, -f.z, 0.0),
        DVec4::new(-s.dot(e), -u.dot(e), f.dot(e), 1.0),
    );
    Practice::matrix(
        State::editor(vec![
            ("eye", State::vec3(eye)),
            ("target", State::vec3(target)),
            ("up", State::vec3(up)),
        ]),
        crate::say!("Write the 4×4 view matrix V of a camera at eye = {0} looking at target = {1} with up = {2}.", tuple(&eye), tuple(&target), tuple(&up)),
        m,
    )
}

/// Exercises: 1 gluPerspective with a 90° field of view (cot 45° = 1); 2 any standard field of view,
/// aspect and depth range; 3 an off-centre orthographic box. The answer is the projection's
/// closed form (cot(fov/2)/aspect, cot(fov/2), the depth row of OpenGL's [−1, 1] or [0, 1]).
pub fn practice_projection(
    level: u8,
    dice: &mut crate::practice::Dice,
    unit: crate::base::units::AngleUnit,
) -> crate::practice::Practice {
    use crate::practice::{shown, typed, Angle, Practice, State};
    let zero = level > 1 && dice.coin();
    let depth = if zero { "zero" } else { "minus_one" };
    let range = if zero { "[0, 1]" } else { "[−1, 1]" };
    let near = dice.pick(&[0.5, 1.0, 2.0]);
    let far = dice.pick(&[5.0, 10.0, 20.0, 50.0, 100.0]);
    let (zz, zw) = if zero {
        (far / (near - far), far * near / (near - far))
    } else {
        ((far + near) / (near - far), 2.0 * far * near / (near - far))
    };
    if level < 3 {
        let fov = Angle(if level == 1 {
            90
        } else {
            dice.pick(&[60, 90, 120])
        });
        let aspect = if level == 1 {
            dice.pick(&[1.0, 2.0])
        } else {
            dice.pick(&[1.0, 2.0, 1.5, 0.5])
        };
        let (c, s) = Angle(fov.0 / 2).cos_sin();
        let cot = c / s;
        let m = DMat4::from_cols(
            DVec4::new(cot / aspect, 0.0, 0.0, 0.0),
            DVec4::new(0.0, cot, 0.0, 0.0),
            DVec4::new(0.0, 0.0, zz, -1.0),
            DVec4::new(0.0, 0.0, zw, 0.0),
        );
        return Practice::matrix(
            State::editor(vec![
                ("kind", State::text("perspective")),
                ("fov", State::text(fov.field(unit))),
                ("aspect", State::text(typed(aspect))),
                ("near", State::text(typed(near))),
                ("far", State::text(typed(far))),
                ("depth", State::text(depth)),
            ]),
            crate::say!("Write the 4×4 perspective projection matrix for a vertical field of view {0}, aspect {1}, near {2} and far {3}, with depth in {4}.", fov.shown(unit), shown(aspect), shown(near), shown(far), range),
            m,
        );
    }
    let (l, r) = (dice.int(-4, 0) as f64, dice.int(1, 4) as f64);
    let (b, t) = (dice.int(-3, 0) as f64, dice.int(1, 3) as f64);
    let (ozz, ozw) = if zero {
        (-1.0 / (far - near), -near / (far - near))
    } else {
        (-2.0 / (far - near), -(far + near) / (far - near))
    };
    let m = DMat4::from_cols(
        DVec4::new(2.0 / (r - l), 0.0, 0.0, 0.0),
        DVec4::new(0.0, 2.0 / (t - b), 0.0, 0.0),
        DVec4::new(0.0, 0.0, ozz, 0.0),
        DVec4::new(-(r + l) / (r - l), -(t + b) / (t - b), ozw, 1.0),
    );
    Practice::matrix(
        State::editor(vec![
            ("kind", State::text("orthographic")),
            ("left", State::text(typed(l))),
            ("right", State::text(typed(r))),
            ("bottom", State::text(typed(b))),
            ("top", State::text(typed(t))),
            ("near", State::text(typed(near))),
            ("far", State::text(typed(far))),
            ("depth", State::text(depth)),
        ]),
        crate::say!("Write the 4×4 orthographic projection matrix of the box left {0}, right {1}, bottom {2}, top {3}, near {4}, far {5}, with depth in {6}.", shown(l), shown(r), shown(b), shown(t), shown(near), shown(far), range),
        m,
    )
}
