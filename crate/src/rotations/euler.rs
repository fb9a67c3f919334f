//! Euler angles: the lecture's R = Rz(θz)·Ry(θy)·Rx(θx) and every one of the 12 axis sequences,
//! intrinsic or extrinsic (24 conventions).
//!
//! Names follow scipy: uppercase = intrinsic (each turn about the moving, already-turned axes),
//! lowercase = extrinsic (about the fixed axes). Angles are given in the order of the letters.
//!
//! * intrinsic `ABC` with (θ₁, θ₂, θ₃): R = R_A(θ₁)·R_B(θ₂)·R_C(θ₃);
//! * extrinsic `abc` with (θ₁, θ₂, θ₃): R = R_c(θ₃)·R_b(θ₂)·R_a(θ₁) (the first turn acts first,
//!   so it stands rightmost);
//! * hence intrinsic `ABC` (θ₁, θ₂, θ₃) = extrinsic `cba` (θ₃, θ₂, θ₁): the lecture's
//!   Rz·Ry·Rx is intrinsic `ZYX` (θz, θy, θx) = extrinsic `xyz` (θx, θy, θz) = glam
//!   `EulerRot::ZYX` = three.js order `'ZYX'`.

use glam::{DMat4, DQuat, DVec3, EulerRot};

use crate::base::matrix::rows;
use crate::context::{Built, Settings, Transformation};
use crate::messages::errors::FieldError;
use crate::rotations::rotation::{axis_matrix, axis_symbolic, Axis};
use crate::steps::math::Node;
use crate::steps::Builder;

/// One of the 24 Euler conventions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Sequence {
    /// The axes in the order of the angles.
    pub axes: [Axis; 3],
    pub intrinsic: bool,
}

/// The Euler sequences typed as words, and the letters each stands for: yaw, pitch, roll is the
/// lecture's intrinsic ZYX; roll, pitch, yaw about the fixed axes (ROS's rpy) is extrinsic xyz,
/// the same rotation. The page names the angles from the same table (the schema).
pub const ALIASES: &[(&str, &str)] = &[
    ("ypr", "ZYX"),
    ("yaw-pitch-roll", "ZYX"),
    ("yaw pitch roll", "ZYX"),
    ("rpy", "xyz"),
    ("roll-pitch-yaw", "xyz"),
    ("roll pitch yaw", "xyz"),
];

impl Sequence {
    /// The lecture's default: intrinsic ZYX, R = Rz(θz)·Ry(θy)·Rx(θx).
    pub const LECTURE: Sequence = Sequence {
        axes: [Axis::Z, Axis::Y, Axis::X],
        intrinsic: true,
    };

    /// All 24 conventions: the 6 Tait–Bryan and 6 proper Euler sequences, intrinsic then extrinsic.
    pub fn all() -> Vec<Sequence> {
        let mut v = Vec::new();
        for intrinsic in [true, false] {
            for a in Axis::ALL {
                for b in Axis::ALL {
                    for c in Axis::ALL {
                        if a != b && b != c {
                            v.push(Sequence {
                                axes: [a, b, c],
                                intrinsic,
                            });
                        }
                    }
                }
            }
        }
        v
    }

    /// Reads `ZYX` (intrinsic) or `xyz` (extrinsic) from the field `field` (see
    /// [`Sequence::parse_noted`] for a request's field, whose reading the page shows).
    ///
    /// Also read: spaces, dashes, commas and dots between the letters (`Z Y X`, `Z-Y-X`); primes
    /// marking the moving axes (`Z-Y′-X″`, `z-y'-x''`: intrinsic whatever the case); `ypr`
    /// (yaw, pitch, roll: intrinsic ZYX) and `rpy` (roll, pitch, yaw about the fixed axes:
    /// extrinsic xyz, the same rotation), the aerospace and ROS meanings.
    pub fn parse(field: &str, text: &str) -> Result<Sequence, FieldError> {
        Self::read(field, text)
    }

    /// [`Sequence::parse`], and records how it was read, in words, for the page to show as it
    /// is typed ([`Sequence::describe`]).
    pub fn parse_noted(
        field: &str,
        text: &str,
        read: crate::text::input::Reader<'_>,
    ) -> Result<Sequence, FieldError> {
        let seq = Self::read(field, text)?;
        read.note(field, seq.describe());
        Ok(seq)
    }

    fn read(field: &str, text: &str) -> Result<Sequence, FieldError> {
        let t = text.trim();
        let bad = |why: &'static str| {
            FieldError::new(
                field,
                crate::say!(
                    "The Euler sequence “{0}” {1}",
                    t.chars().take(12).collect::<String>(),
                    crate::messages::sentence::Sentence::from(why)
                ),
            )
        };
        let lower = t.to_ascii_lowercase();
        if let Some((_, letters)) = ALIASES.iter().find(|(word, _)| *word == lower) {
            return Self::read(field, letters);
        }
        let primed = t.chars().any(|c| matches!(c, '\'' | '′' | '″' | '"'));
        let chars: Vec<char> = t
            .chars()
            .filter(|c| {
                !matches!(
                    c,
                    ' ' | '-' | '–' | ',' | '.' | '·' | '\'' | '′' | '″' | '"'
                )
            })
            .collect();
        if chars.len() != 3 {
            return Err(bad(
                "must have exactly three axis letters, such as ZYX (intrinsic) or xyz (extrinsic); spaces and dashes between them are fine",
            ));
        }
        let upper = chars.iter().all(|c| matches!(c, 'X' | 'Y' | 'Z'));
        let lower = chars.iter().all(|c| matches!(c, 'x' | 'y' | 'z'));
        if !(upper
            || lower
            || (primed
                && chars
                    .iter()
                    .all(|c| matches!(c, 'x' | 'y' | 'z' | 'X' | 'Y' | 'Z'))))
        {
            return Err(bad("must be all uppercase (intrinsic, moving axes) or all lowercase (extrinsic, fixed axes), using only x, y and z"));
        }
        let axis = |c: char| match c.to_ascii_lowercase() {
            'x' => Axis::X,
            'y' => Axis::Y,
            _ => Axis::Z,
        };
        let axes = [axis(chars[0]), axis(chars[1]), axis(chars[2])];
        if axes[0] == axes[1] || axes[1] == axes[2] {
            return Err(bad("turns twice in a row about the same axis, which is one turn, not two: neighbouring letters must differ"));
        }
        Ok(Sequence {
            axes,
            intrinsic: upper || primed,
        })
    }

    /// The sequence in words, with its twin: “intrinsic Z, then the new Y, then the newest X
    /// (= extrinsic x, y, z: the same rotation with the angles in reverse order)”.
    pub fn describe(self) -> crate::messages::sentence::Sentence {
        use crate::messages::sentence::Sentence;
        use crate::say;
        let l = |k: usize| self.axes[k].letter();
        let u = |k: usize| self.axes[k].letter().to_ascii_uppercase();
        let (this, twin) = if self.intrinsic {
            (
                say!(
                    "intrinsic {0}, then the new {1}, then the newest {2} (moving axes)",
                    u(0),
                    u(1),
                    u(2)
                ),
                say!("extrinsic {0}, {1}, {2}", l(2), l(1), l(0)),
            )
        } else {
            (
                say!(
                    "extrinsic {0}, then {1}, then {2} (fixed axes)",
                    l(0),
                    l(1),
                    l(2)
                ),
                say!(
                    "intrinsic {0}, then the new {1}, then the newest {2}",
                    u(2),
                    u(1),
                    u(0)
                ),
            )
        };
        let ypr = Sentence::from(match (self.intrinsic, self.axes) {
            (true, [Axis::Z, Axis::Y, Axis::X]) => "The angles are yaw (θz), pitch (θy), roll (θx); R = Rz·Ry·Rx, the lecture's.",
            (false, [Axis::X, Axis::Y, Axis::Z]) => "The angles are roll (θx), pitch (θy), yaw (θz) (ROS's rpy); R = Rz·Ry·Rx, the lecture's.",
            _ => "",
        });
        say!(
            "{0} = {1} = {2}, the same rotation with the angles in reverse order.",
            self.name(),
            this,
            twin
        )
        .and(ypr)
    }

    /// The angles' names in the order of the letters, as LaTeX: θ_z, θ_y, θ_x; a letter that
    /// comes back (proper Euler, ZXZ) is primed: θ_z, θ_x, θ_{z′}.
    pub fn angle_names(self) -> [String; 3] {
        let mut out: [String; 3] = Default::default();
        for k in 0..3 {
            let l = self.axes[k].letter();
            let again = self.axes[..k].contains(&self.axes[k]);
            out[k] = if again {
                format!("\\theta_{{{}'}}", l)
            } else {
                format!("\\theta_{{{}}}", l)
            };
        }
        out
    }

    /// The label of a result holding the three angles: (θ_z, θ_y, θ_x)_ZYX.
    pub fn angles_label(self) -> String {
        format!(
            "({})_{{\\text{{{}}}}}",
            self.angle_names().join(", "),
            self.name()
        )
    }

    /// scipy's name: `ZYX` or `xyz`.
    pub fn name(self) -> String {
        self.axes
            .iter()
            .map(|a| {
                if self.intrinsic {
                    a.letter().to_ascii_uppercase()
                } else {
                    a.letter().to_string()
                }
            })
            .collect()
    }

    /// The same rotation written the other way: intrinsic ABC = extrinsic cba (angles reversed).
    pub fn equivalent(self) -> Sequence {
        let [a, b, c] = self.axes;
        Sequence {
            axes: [c, b, a],
            intrinsic: !self.intrinsic,
        }
    }

    /// The order in which the elementary matrices stand in the product, left to right, as
    /// (axis, index of its angle).
    pub fn product_order(self) -> [(Axis, usize); 3] {
        let [a, b, c] = self.axes;
        if self.intrinsic {
            [(a, 0), (b, 1), (c, 2)]
        } else {
            [(c, 2), (b, 1), (a, 0)]
        }
    }

    /// glam's name for this convention.
    pub fn glam(self) -> EulerRot {
        use Axis::*;
        use EulerRot::*;
        let i = self.intrinsic;
        match self.axes {
            [Z, Y, X] => {
                if i {
                    ZYX
                } else {
                    ZYXEx
                }
            }
            [Z, X, Y] => {
                if i {
                    ZXY
                } else {
                    ZXYEx
                }
            }
            [Y, X, Z] => {
                if i {
                    YXZ
                } else {
                    YXZEx
                }
            }
            [Y, Z, X] => {
                if i {
                    YZX
                } else {
                    YZXEx
                }
            }
            [X, Y, Z] => {
                if i {
                    XYZ
                } else {
                    XYZEx
                }
            }
            [X, Z, Y] => {
                if i {
                    XZY
                } else {
                    XZYEx
                }
            }
            [Z, Y, Z] => {
                if i {
                    ZYZ
                } else {
                    ZYZEx
                }
            }
            [Z, X, Z] => {
                if i {
                    ZXZ
                } else {
                    ZXZEx
                }
            }
            [Y, X, Y] => {
                if i {
                    YXY
                } else {
                    YXYEx
                }
            }
            [Y, Z, Y] => {
                if i {
                    YZY
                } else {
                    YZYEx
                }
            }
            [X, Y, X] => {
                if i {
                    XYX
                } else {
                    XYXEx
                }
            }
            // The only sequence left: [X, Z, X] (parse and all() admit no other).
            _ => {
                if i {
                    XZX
                } else {
                    XZXEx
                }
            }
        }
    }

    /// three.js's Euler order (intrinsic, Tait–Bryan only), or None for proper Euler sequences.
    pub fn threejs(self) -> Option<String> {
        let [a, b, c] = self.axes;
        if a == c {
            return None;
        }
        let seq = if self.intrinsic { [a, b, c] } else { [c, b, a] };
        Some(
            seq.iter()
                .map(|x| x.letter().to_ascii_uppercase())
                .collect(),
        )
    }

    /// The rotation matrix for angles (θ₁, θ₂, θ₃) in radians, in the order of the letters.
    pub fn matrix(self, angles: [f64; 3]) -> DMat4 {
        let [(a, i), (b, j), (c, k)] = self.product_order();
        axis_matrix(a, angles[i]) * axis_matrix(b, angles[j]) * axis_matrix(c, angles[k])
    }
}

/// The middle angle at a singularity (in the proper-Euler form of the method: θ₂ = 0 or π; for
/// Tait–Bryan sequences these are −90° and +90°).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Gimbal {
    Zero,
    Pi,
}

/// Euler angles extracted from a quaternion (radians, in the order of the letters, each in
/// [−π, π]), and the gimbal lock if there is one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extraction {
    pub angles: [f64; 3],
    /// Within [`GIMBAL_TOL`] of a singular middle angle.
    pub gimbal: Option<Gimbal>,
    /// At the lock the third angle was set to 0 (only where that changes the rotation by less
    /// than [`SNAP_TOL`]).
    pub snapped: bool,
}

/// Within this distance (radians) of the singular middle angle a gimbal lock is reported
/// (scipy's threshold).
pub const GIMBAL_TOL: f64 = 1e-7;

/// At a gimbal lock the third angle is set to 0 only if the rotation changes by at most this
/// (radians). scipy always sets it to 0 within 1e-7, which moves the rotation by up to about
/// 2.4·d at distance d from the lock; keeping the exact angles otherwise bounds the round-trip
/// error by a few ε everywhere.
pub const SNAP_TOL: f64 = 4.0 * f64::EPSILON;

fn unit_axis(a: Axis) -> DVec3 {
    match a {
        Axis::X => DVec3::X,
        Axis::Y => DVec3::Y,
        Axis::Z => DVec3::Z,
    }
}

fn wrap(a: f64) -> f64 {
    use std::f64::consts::PI;
    if a < -PI {
        a + 2.0 * PI
    } else if a > PI {
        a - 2.0 * PI
    } else {
        a
    }
}

impl Sequence {
    /// The rotation as a quaternion: the elementary quaternions multiplied in the same order as
    /// the matrices.
    pub fn to_quat(self, angles: [f64; 3]) -> DQuat {
        self.product_order()
            .iter()
            .fold(DQuat::IDENTITY, |acc, &(a, k)| {
                crate::rotations::quaternion::hamilton(
                    acc,
                    DQuat::from_axis_angle(unit_axis(a), angles[k]),
                )
            })
    }

    /// The quaternion product in LaTeX (`q_Z(\theta_1) q_Y(\theta_2) q_X(\theta_3)`).
    pub fn quat_product(self) -> Node {
        Node::row(
            self.product_order()
                .iter()
                .map(|&(a, k)| {
                    let l = if self.intrinsic {
                        a.letter().to_ascii_uppercase()
                    } else {
                        a.letter().to_string()
                    };
                    crate::formula!("q_{#}(\\theta_#)", Node::label(&l), k + 1)
                })
                .collect(),
        )
    }

    /// Euler angles of a unit quaternion by Bernardes & Viollet (2022), as in scipy.
    /// The permutation of Bernardes and Viollet's method: the sequence as an extrinsic one
    /// (an intrinsic sequence is the reversed extrinsic one with the angles reversed), its first
    /// two axes i, j, the third k (for a proper sequence the axis not used), whether it is
    /// proper, and +1 for an even permutation (i, j, k), −1 for an odd one.
    fn permutation(self) -> (usize, usize, usize, bool, f64) {
        let seq = if self.intrinsic {
            [self.axes[2], self.axes[1], self.axes[0]]
        } else {
            self.axes
        };
        let (i, j) = (seq[0].index(), seq[1].index());
        let proper = seq[0] == seq[2];
        let k = if proper { 3 - i - j } else { seq[2].index() };
        let sign =
            ((i as i32 - j as i32) * (j as i32 - k as i32) * (k as i32 - i as i32) / 2) as f64;
        (i, j, k, proper, sign)
    }

    /// The a, b, c, d of Bernardes and Viollet's method for this sequence, as formulas in x, y,
    /// z, w (`w − y`) and as values for `q` (the values [`Sequence::from_quat`] works with).
    pub fn bv_components(self, q: DQuat) -> [(String, f64); 4] {
        let (i, j, k, proper, sign) = self.permutation();
        let c = q.to_array();
        let n = ["x", "y", "z", "w"];
        let signed = |idx: usize| {
            if sign > 0.0 {
                n[idx].to_string()
            } else {
                format!("−{}", n[idx])
            }
        };
        if proper {
            [
                ("w".into(), c[3]),
                (n[i].into(), c[i]),
                (n[j].into(), c[j]),
                (signed(k), c[k] * sign),
            ]
        } else {
            let plus = if sign > 0.0 { "+" } else { "−" };
            [
                (format!("w − {}", n[j]), c[3] - c[j]),
                (format!("{} {plus} {}", n[i], n[k]), c[i] + c[k] * sign),
                (format!("{} + w", n[j]), c[j] + c[3]),
                (format!("{} − {}", signed(k), n[i]), c[k] * sign - c[i]),
            ]
        }
    }

    pub fn from_quat(self, q: DQuat) -> Extraction {
        use std::f64::consts::PI;
        let (_, _, _, proper, sign) = self.permutation();
        let [(_, a), (_, b), (_, cc), (_, d)] = self.bv_components(q);
        let mut angles = [0.0; 3];
        angles[1] = 2.0 * cc.hypot(d).atan2(a.hypot(b));
        let gimbal = if angles[1].abs() <= GIMBAL_TOL {
            Some(Gimbal::Zero)
        } else if (angles[1] - PI).abs() <= GIMBAL_TOL {
            Some(Gimbal::Pi)
        } else {
            None
        };
        let half_sum = b.atan2(a);
        let half_diff = d.atan2(cc);
        let (first, third) = if self.intrinsic { (2, 0) } else { (0, 2) };
        let finish = |mut angles: [f64; 3]| {
            if !proper {
                angles[third] *= sign;
                angles[1] -= PI / 2.0;
            }
            angles.map(wrap)
        };
        let mut exact = angles;
        exact[first] = half_sum - half_diff;
        exact[third] = half_sum + half_diff;
        let exact = finish(exact);
        let Some(g) = gimbal else {
            return Extraction {
                angles: exact,
                gimbal,
                snapped: false,
            };
        };
        let mut snapped = angles;
        snapped[2] = 0.0;
        snapped[0] = match g {
            Gimbal::Zero => 2.0 * half_sum,
            Gimbal::Pi => 2.0 * half_diff * if self.intrinsic { 1.0 } else { -1.0 },
        };
        let snapped = finish(snapped);
        if crate::rotations::quaternion::angle_between(q, self.to_quat(snapped)) <= SNAP_TOL {
            Extraction {
                angles: snapped,
                gimbal,
                snapped: true,
            }
        } else {
            Extraction {
                angles: exact,
                gimbal,
                snapped: false,
            }
        }
    }
}

#[derive(Clone, Debug)]
pub struct EulerRequest {
    /// `ZYX` (intrinsic) or `xyz` (extrinsic); the lecture's default is `ZYX`.
    pub sequence: String,
    /// θ₁, θ₂, θ₃ in the order of the sequence's letters, in the request's angle unit.
    pub angles: [String; 3],
}

impl crate::base::json::FromJson for EulerRequest {
    fn from_json(v: &crate::base::json::Json) -> Result<Self, String> {
        let o = v.object()?;
        Ok(EulerRequest {
            sequence: o.opt("sequence")?.unwrap_or_else(lecture_sequence),
            angles: o.get("angles")?,
        })
    }
}

impl crate::context::Mistakes for EulerRequest {
    fn negated(&self) -> Self {
        EulerRequest {
            angles: self
                .angles
                .clone()
                .map(|a| crate::context::negated_text(&a)),
            ..self.clone()
        }
    }
    /// The product in the other order (the same axes, intrinsic for extrinsic), and every other
    /// order.
    fn mistakes(&self, _: crate::base::units::AngleUnit) -> Vec<crate::context::Mistake<Self>> {
        use crate::context::Mistake;
        let Ok(seq) = Sequence::parse("sequence", &self.sequence) else {
            return Vec::new();
        };
        let rev = Sequence {
            axes: seq.axes,
            intrinsic: !seq.intrinsic,
        };
        let with = |s: Sequence| EulerRequest {
            sequence: s.name(),
            ..self.clone()
        };
        let mut out = vec![Mistake::Request(
            crate::say!(
                "The multiplication order is reversed: that is {0} ({1}), not {2}",
                rev.name(),
                crate::messages::sentence::Sentence::from(if rev.intrinsic {
                    "intrinsic"
                } else {
                    "extrinsic"
                }),
                seq.name()
            ),
            with(rev),
        )];
        for other in Sequence::all() {
            if other == seq || other == rev {
                continue;
            }
            out.push(Mistake::Request(
                crate::say!(
                    "That is another Euler order: {0} rather than {1}",
                    other.name(),
                    seq.name()
                ),
                with(other),
            ));
        }
        out
    }
}

fn lecture_sequence() -> String {
    "ZYX".into()
}

fn read(req: &EulerRequest, s: &Settings) -> Result<(Sequence, [f64; 3], [f64; 3]), FieldError> {
    let seq = Sequence::parse_noted("sequence", &req.sequence, s.reader())?;
    let mut rad = [0.0; 3];
    let mut typed = [0.0; 3];
    for i in 0..3 {
        let name = crate::say!(
            "The angle θ{0} (about {1})",
            ["₁", "₂", "₃"][i],
            seq.axes[i].letter()
        );
        (rad[i], typed[i]) = s.angle(&format!("angles.{}", i), name, &req.angles[i])?;
    }
    Ok((seq, rad, typed))
}

fn factor_label(axis: Axis, k: usize, intrinsic: bool) -> String {
    let a = if intrinsic {
        axis.letter().to_ascii_uppercase()
    } else {
        axis.letter().to_string()
    };
    format!("R_{{{}}}(\\theta_{})", a, k + 1)
}

/// R from three Euler angles, read from its request.
pub struct EulerRotation {
    s: Settings,
    read: (Sequence, [f64; 3], [f64; 3]),
    built: Built,
}

impl EulerRotation {
    pub fn parse(req: &EulerRequest, s: &Settings) -> Result<Self, FieldError> {
        let read = read(req, s)?;
        let (seq, rad, typed) = read;
        let built = Built {
            matrix: seq.matrix(rad),
            symbol: "R".into(),
            label: crate::formula!(
                "R_{#}(#)",
                Node::Text(seq.name().into()),
                Node::join(typed.iter().map(|&t| s.typed_angle(t)), ", ")
            ),
        };
        Ok(EulerRotation {
            s: s.clone(),
            read,
            built,
        })
    }
}

impl Transformation for EulerRotation {
    crate::built_accessors!();

    fn explain(&self, b: &mut Builder) -> Result<(), FieldError> {
        let (s, built) = (&self.s, self.built.clone());
        let (seq, rad, typed) = self.read;
        let eq = seq.equivalent();
        let kind = crate::messages::sentence::Sentence::from(if seq.intrinsic {
            "intrinsic (about the moving axes)"
        } else {
            "extrinsic (about the fixed axes)"
        });
        let order = seq.product_order();
        let symbolic_product: String = order
            .iter()
            .map(|&(a, k)| factor_label(a, k, seq.intrinsic))
            .collect();
        let three = match seq.threejs() {
            Some(o) => crate::say!("three.js order '{0}' (angles given by axis)", o),
            None => "three.js has no proper-Euler orders".into(),
        };
        b.step(
        crate::say!("The convention: {0} {1}", seq.name(), crate::messages::sentence::Sentence::from(if seq.intrinsic { "intrinsic" } else { "extrinsic" })),
        crate::say!("{0} is {1}: θ₁ about {2}, then θ₂ about {3}, then θ₃ about {4}. It equals {5} {6} with the angles in reverse order. scipy from_euler('{0}', [θ₁, θ₂, θ₃]); glam EulerRot::{7}; {8}.", seq.name(), kind, seq.axes[0].letter(), seq.axes[1].letter(), seq.axes[2].letter(), crate::messages::sentence::Sentence::from(if eq.intrinsic { "intrinsic" } else { "extrinsic" }), eq.name(), &format!("{:?}", seq.glam()), three),
        crate::formula!("R = #", Node::label(&symbolic_product)),
        crate::formula!("\\theta_1 = #,\\ \\theta_2 = #,\\ \\theta_3 = #", s.typed_angle(typed[0]), s.typed_angle(typed[1]), s.typed_angle(typed[2])),
        vec![b.vector("\\theta\\ (\\text{rad})", &rad).keyed(crate::steps::keys::EULER_ANGLES)],
    );
        let mut values = Vec::new();
        let mut numeric = Vec::new();
        let mut symbolic = Vec::new();
        for &(a, k) in &order {
            let label = factor_label(a, k, seq.intrinsic);
            let r = rows(&axis_matrix(a, rad[k]));
            symbolic.push(crate::formula!(
                "# = #",
                Node::label(&label),
                axis_symbolic(a, &format!("\\theta_{}", k + 1))
            ));
            numeric.push(crate::formula!("# = #", Node::label(&label), b.mat(&r)));
            values.push(b.matrix(&label, &r).keyed(&format!("factor.{}", k + 1)));
        }
        b.step(
            "The three elementary rotations",
            "Each turn is one of the lecture's Rx, Ry, Rz with its own angle.",
            Node::join(symbolic, ",\\quad "),
            Node::join(numeric, ",\\quad "),
            values,
        );
        let [(a0, k0), (a1, k1), (a2, k2)] = order;
        let right = axis_matrix(a1, rad[k1]) * axis_matrix(a2, rad[k2]);
        let right_label = format!(
            "{}{}",
            factor_label(a1, k1, seq.intrinsic),
            factor_label(a2, k2, seq.intrinsic)
        );
        b.step(
            "Multiply, right to left",
            "First the two rightmost matrices, then the leftmost one times that product.",
            crate::formula!(
                "#,\\quad R = #\\,(#)",
                Node::label(&right_label),
                Node::label(&factor_label(a0, k0, seq.intrinsic)),
                Node::label(&right_label)
            ),
            crate::formula!(
                "# = #,\\quad R = #",
                Node::label(&right_label),
                b.mat(&rows(&right)),
                b.mat(&rows(&built.matrix))
            ),
            vec![
                b.matrix(&right_label, &rows(&right)).keyed("right"),
                b.matrix("R", &rows(&built.matrix)).keyed("r"),
            ],
        );
        Ok(())
    }
}

/// Exercises: 1 the lecture's ZYX with angles among 0°, 30°, 60°, 90°; 2 any intrinsic Tait–Bryan
/// order, the angles all multiples of 30° or all of 45°; 3 an extrinsic order or a proper Euler
/// order (the same letter twice); beyond level 1 every angle turns and their order matters. The answer is the product of the three elementary rotations,
/// written out: intrinsic ABC is R_A(θ₁)·R_B(θ₂)·R_C(θ₃), extrinsic abc is R_c(θ₃)·R_b(θ₂)·R_a(θ₁).
pub fn practice(
    level: u8,
    dice: &mut crate::practice::Dice,
    unit: crate::base::units::AngleUnit,
) -> crate::practice::Practice {
    use crate::practice::{elementary, Angle, Practice, State, FORTY_FIVES, THIRTIES};
    let name: &str = match level {
        1 => "ZYX",
        2 => dice.pick(&["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"]),
        _ => dice.pick(&["xyz", "zyx", "xzy", "yxz", "ZXZ", "ZYZ", "XYX", "zxz"]),
    };
    let family: &[i64] = match level {
        1 => &[0, 30, 60, 90],
        _ if dice.coin() => THIRTIES,
        _ => FORTY_FIVES,
    };
    let axis = |c: char| match c.to_ascii_lowercase() {
        'x' => 0,
        'y' => 1,
        _ => 2,
    };
    let letters: Vec<char> = name.chars().collect();
    let proper = letters[0].eq_ignore_ascii_case(&letters[2]);
    // Not a gimbal lock (the middle angle ±90° in Tait–Bryan, 0° or 180° in proper Euler) and
    // not the identity: drawn again until neither.
    let (angles, m) = loop {
        let angles = [
            Angle(dice.pick(family)),
            Angle(dice.pick(family)),
            Angle(dice.pick(family)),
        ];
        let r = |k: usize| {
            let (c, s) = angles[k].cos_sin();
            elementary(axis(letters[k]), c, s)
        };
        let (m, reversed) = if name.chars().all(|c| c.is_ascii_uppercase()) {
            (r(0) * r(1) * r(2), r(2) * r(1) * r(0))
        } else {
            (r(2) * r(1) * r(0), r(0) * r(1) * r(2))
        };
        let (c, _) = angles[1].cos_sin();
        let locked = if proper { c.abs() == 1.0 } else { c == 0.0 };
        // Beyond level 1 every angle turns and the order of the turns matters (the product in
        // the other order is another rotation: not so for two half turns, which commute).
        let matters = level == 1
            || (angles.iter().all(|a| a.0.rem_euclid(360) != 0) && !m.abs_diff_eq(reversed, 1e-9));
        if !locked && matters && !m.abs_diff_eq(glam::DMat4::IDENTITY, 1e-9) {
            break (angles, m);
        }
    };
    let shown: Vec<String> = angles.iter().map(|a| a.shown(unit)).collect();
    Practice::matrix(
        State::editor(vec![
            ("sequence", State::text(name)),
            (
                "angles",
                State::List(angles.iter().map(|a| State::text(a.field(unit))).collect()),
            ),
        ]),
        crate::say!(
            "Write the 4×4 rotation matrix of the Euler angles {0} = ({1}, {2}, {3}).",
            name,
            shown[0].clone(),
            shown[1].clone(),
            shown[2].clone()
        ),
        m,
    )
}
