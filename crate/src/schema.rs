//! The page's forms, stated once: every operation's fields (the ids the core reads, their kinds,
//! the values of every choice, the lecture's defaults), the panels and their groups, the lecture's
//! worked examples and the core's limits. The page draws its forms from this and declares none
//! of its own: `cargo run -p xform3d --example schema` writes it to `web/src/schema.json`
//! (web/build does, and `tests/schema.rs` fails while the committed copy differs).
//!
//! `tests/schema.rs` also holds the schema to the core: every form computes with its defaults,
//! every choice's value is read, every field id is the one the core names in its errors, and
//! every worked example computes.
//!
//! Labels and titles are English sentences of the core's own, for a catalogue to translate;
//! nothing typed by a user is ever part of it. (It is not compiled into the page's wasm: the
//! page reads the JSON at build time, so it costs no first-load wasm bytes.)

use serde::Serialize;

/// How a field is drawn and what shape its value has.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Kind {
    /// One number or expression.
    Number,
    /// One angle, in the conventions bar's unit.
    Angle,
    /// Free text (an Euler sequence).
    Text,
    /// A paste box that fills another field (`fills`).
    Textarea,
    /// A choice among `options`.
    Select,
    /// Three numbers, ids `.x .y .z`.
    Vec3,
    /// Three Euler angles in the order of the sequence's letters, ids `.0 .1 .2`.
    Angles3,
    /// A quaternion, ids `.x .y .z .w`, drawn in the bar's order.
    Quat4,
    /// A 3×3 grid row by row, ids `.i.j`.
    Matrix3,
    /// A 4×4 grid row by row, ids `.i.j`.
    Matrix4,
    /// A list of operations of the transformation half, applied in order (a chain's items,
    /// ids `.i`).
    Items,
    /// One operation of the transformation half, chosen (what to invert or decompose); a chain
    /// too where `chain` is set.
    Item,
    /// On or off (the conventions bar's exact values).
    Checkbox,
}

/// A field's default as typed: one text, a list (vector, quaternion) or rows (a grid).
#[derive(Clone, Copy, Debug, Serialize)]
#[serde(untagged)]
pub enum Value {
    Flag(bool),
    Whole(u32),
    Text(&'static str),
    List(&'static [&'static str]),
    Rows(&'static [&'static [&'static str]]),
}

/// A condition on the form's own values (and, for a label, on the bar's product): the field
/// `field` has one of the values `is`.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct When {
    pub field: &'static str,
    pub is: &'static [&'static str],
    /// The conventions bar's product must be this one ("hamilton" | "lecture").
    #[serde(skip_serializing_if = "Option::is_none")]
    pub product: Option<&'static str>,
}

const fn when(field: &'static str, is: &'static [&'static str]) -> Option<When> {
    Some(When {
        field,
        is,
        product: None,
    })
}

/// One field of a form. The page sends a field exactly when its `when` holds (or it has none).
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Field {
    /// The id the core reads and names in its errors (`d`, its parts `d.x` …).
    pub id: &'static str,
    pub kind: Kind,
    pub label: &'static str,
    /// Another label while a condition holds (the first that holds wins).
    #[serde(skip_serializing_if = "<[_]>::is_empty")]
    pub labels: &'static [(When, &'static str)],
    /// The names of a vector's three parts (errors and screen readers use them).
    #[serde(skip_serializing_if = "<[_]>::is_empty")]
    pub names: &'static [&'static str],
    /// A choice's values (as the core reads them) and their labels.
    #[serde(skip_serializing_if = "<[_]>::is_empty")]
    pub options: &'static [(&'static str, &'static str)],
    pub value: Value,
    /// Shown (and sent) only while this holds.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub when: Option<When>,
    /// A number field that is an angle while this holds (the shear's θ or k).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub angle_when: Option<When>,
    /// A vector whose length is an angle (the rotation vector): its first part shows the unit.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub angle: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub hint: Option<&'static str>,
    /// The field a paste box fills.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fills: Option<&'static str>,
    /// An `item` that may be a whole chain.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub chain: bool,
}

const FIELD: Field = Field {
    id: "",
    kind: Kind::Number,
    label: "",
    labels: &[],
    names: &[],
    options: &[],
    value: Value::Text(""),
    when: None,
    angle_when: None,
    angle: false,
    hint: None,
    fills: None,
    chain: false,
};

const fn vec3(
    id: &'static str,
    label: &'static str,
    names: &'static [&'static str],
    value: &'static [&'static str],
) -> Field {
    Field {
        id,
        kind: Kind::Vec3,
        label,
        names,
        value: Value::List(value),
        ..FIELD
    }
}

const fn angle(id: &'static str, label: &'static str, value: &'static str) -> Field {
    Field {
        id,
        kind: Kind::Angle,
        label,
        value: Value::Text(value),
        ..FIELD
    }
}

const fn quat(id: &'static str, label: &'static str, value: &'static [&'static str]) -> Field {
    Field {
        id,
        kind: Kind::Quat4,
        label,
        value: Value::List(value),
        ..FIELD
    }
}

const fn select(
    id: &'static str,
    label: &'static str,
    options: &'static [(&'static str, &'static str)],
    value: &'static str,
) -> Field {
    Field {
        id,
        kind: Kind::Select,
        label,
        options,
        value: Value::Text(value),
        ..FIELD
    }
}

const fn number(id: &'static str, label: &'static str, value: &'static str) -> Field {
    Field {
        id,
        kind: Kind::Number,
        label,
        value: Value::Text(value),
        ..FIELD
    }
}

const fn text(id: &'static str, label: &'static str, value: &'static str) -> Field {
    Field {
        id,
        kind: Kind::Text,
        label,
        value: Value::Text(value),
        ..FIELD
    }
}

const fn paste(id: &'static str, label: &'static str, fills: &'static str) -> Field {
    Field {
        id,
        kind: Kind::Textarea,
        label,
        fills: Some(fills),
        ..FIELD
    }
}

/// Which half of the core computes a form: `compute` (a transformation, with points),
/// `computeRotation` (a quaternion panel) or `interpolate`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Half {
    Transform,
    Rotation,
    Interpolation,
}

/// An operation's form: the tag the core reads (`op`, or `kind` for a keyframe) and its fields.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Form {
    pub tag: &'static str,
    pub half: Half,
    pub title: &'static str,
    pub fields: &'static [Field],
}

const fn form(
    tag: &'static str,
    half: Half,
    title: &'static str,
    fields: &'static [Field],
) -> Form {
    Form {
        tag,
        half,
        title,
        fields,
    }
}

/// A form of the transformation half.
const fn transform(tag: &'static str, title: &'static str, fields: &'static [Field]) -> Form {
    form(tag, Half::Transform, title, fields)
}

/// A form of the quaternion half.
const fn rotation(tag: &'static str, title: &'static str, fields: &'static [Field]) -> Form {
    form(tag, Half::Rotation, title, fields)
}

/// A keyframe form of the interpolation panel.
const fn keyframe(tag: &'static str, title: &'static str, fields: &'static [Field]) -> Form {
    form(tag, Half::Interpolation, title, fields)
}

const XYZ_D: &[&str] = &["dx", "dy", "dz"];
const XYZ_F: &[&str] = &["xf", "yf", "zf"];
const XYZ_A: &[&str] = &["ax", "ay", "az"];
const IDENTITY4: &[&[&str]] = &[
    &["1", "0", "0", "0"],
    &["0", "1", "0", "0"],
    &["0", "0", "1", "0"],
    &["0", "0", "0", "1"],
];
const SEQUENCE_LABEL: &str = "Sequence (ZYX = intrinsic, xyz = extrinsic)";

/// The forms of the transformation half, in the menu's order (each can stand in a chain).
pub const TRANSFORMS: &[Form] = &[
    transform("translate", "Translation T(d)", &[vec3("d", "d", XYZ_D, &["2", "-1", "3"])]),
    transform("scale", "Scale S(sx, sy, sz)", &[
            vec3("s", "s", &["sx", "sy", "sz"], &["2", "0.5", "1"]),
            select(
                "about",
                "About",
                &[("origin", "the origin"), ("fixed", "a fixed point pf")],
                "origin",
            ),
            Field {
                when: when("about", &["fixed"]),
                ..vec3("fixed", "Fixed point pf", XYZ_F, &["1", "1", "0"])
            },
        ]),
    transform("shear", "Shear H(θ)", &[
            select(
                "plane",
                "Plane",
                &[
                    ("xy", "Hxy: x′ = x + y·k"),
                    ("xz", "Hxz: x′ = x + z·k"),
                    ("yx", "Hyx: y′ = y + x·k"),
                    ("yz", "Hyz: y′ = y + z·k"),
                    ("zx", "Hzx: z′ = z + x·k"),
                    ("zy", "Hzy: z′ = z + y·k"),
                ],
                "xy",
            ),
            select(
                "by",
                "Given as",
                &[
                    ("angle", "the angle θ (k = cot θ)"),
                    ("factor", "the factor k"),
                ],
                "angle",
            ),
            Field {
                id: "value",
                label: "θ or k",
                value: Value::Text("60"),
                angle_when: when("by", &["angle"]),
                ..FIELD
            },
        ]),
    transform("rotate", "Rotation Rx, Ry, Rz", &[
            select("axis", "Axis", &[("x", "x"), ("y", "y"), ("z", "z")], "z"),
            angle("angle", "Angle θ", "30"),
        ]),
    transform("euler", "Euler angles", &[
            Field {
                hint: Some("The lecture: R = Rz(θz)·Ry(θy)·Rx(θx) is ZYX with (θz, θy, θx)."),
                ..text("sequence", SEQUENCE_LABEL, "ZYX")
            },
            Field {
                id: "angles",
                kind: Kind::Angles3,
                label: "θ₁, θ₂, θ₃ (in the order of the letters)",
                value: Value::List(&["30", "45", "60"]),
                ..FIELD
            },
        ]),
    transform("pivot", "Rotation about a pivot", &[
            vec3("pivot", "Pivot pf", XYZ_F, &["1", "1", "0"]),
            vec3("axis", "Axis direction", XYZ_A, &["0", "0", "1"]),
            angle("angle", "Angle θ", "90"),
        ]),
    transform("arbitrary_axis", "Axis through P1 and P2 (7 matrices)", &[
            vec3("p1", "P1", &["x1", "y1", "z1"], &["1", "2", "3"]),
            vec3("p2", "P2", &["x2", "y2", "z2"], &["2", "4", "5"]),
            angle("angle", "Angle θ", "60"),
        ]),
    transform("rodrigues", "Rodrigues (axis and angle)", &[
            vec3("axis", "Axis a", XYZ_A, &["1", "1", "1"]),
            angle("angle", "Angle θ", "120"),
        ]),
    transform("look_at", "Look-at view matrix V (gluLookAt)", &[
            vec3("eye", "Eye (the camera's position)", &["ex", "ey", "ez"], &["3", "3", "3"]),
            vec3("target", "Target (the point looked at)", &["tx", "ty", "tz"], &["0", "0", "0"]),
            vec3("up", "Up (fixes the camera's roll)", &["ux", "uy", "uz"], &["0", "1", "0"]),
        ]),
    transform("projection", "Projection matrix (perspective or orthographic)", &[
            select(
                "kind",
                "From",
                &[
                    ("perspective", "perspective: field of view and aspect (gluPerspective)"),
                    ("frustum", "perspective: the near plane's edges (glFrustum)"),
                    ("orthographic", "orthographic: a box (glOrtho)"),
                ],
                "perspective",
            ),
            Field {
                when: when("kind", &["perspective"]),
                ..angle("fov", "Vertical field of view θ", "90")
            },
            Field {
                when: when("kind", &["perspective"]),
                ..number("aspect", "Aspect ratio (width / height)", "1")
            },
            Field {
                when: when("kind", &["frustum", "orthographic"]),
                ..number("left", "left (l)", "-1")
            },
            Field {
                when: when("kind", &["frustum", "orthographic"]),
                ..number("right", "right (r)", "1")
            },
            Field {
                when: when("kind", &["frustum", "orthographic"]),
                ..number("bottom", "bottom (b)", "-1")
            },
            Field {
                when: when("kind", &["frustum", "orthographic"]),
                ..number("top", "top (t)", "1")
            },
            number("near", "near (n)", "1"),
            number("far", "far (f)", "10"),
            select(
                "depth",
                "Clip-space depth",
                &[
                    ("minus_one", "z in [−1, 1] (OpenGL, three.js)"),
                    ("zero", "z in [0, 1] (WebGPU, Direct3D)"),
                ],
                "minus_one",
            ),
        ]),
    transform("matrix", "A 4×4 matrix", &[
            Field {
                id: "rows",
                kind: Kind::Matrix4,
                label: "M (row by row)",
                value: Value::Rows(IDENTITY4),
                ..FIELD
            },
            paste(
                "paste",
                "or paste it (MATLAB, NumPy, sympy, PyTorch, LaTeX, Mathematica, Markdown, plain): it fills the grid",
                "rows",
            ),
        ]),
];

/// The composite operations of the transformation half: their fields are other operations (a
/// chain's items, the operand to invert or decompose). Their panels open with their first
/// lecture example.
pub const COMPOSITES: &[Form] = &[
    transform("chain", "Chain of transformations", &[Field {
            id: "items",
            kind: Kind::Items,
            label: "M",
            hint: Some("In the order they act: item 1 first. The product is written right to left, M = Mₙ ⋯ M₂·M₁."),
            ..FIELD
        }]),
    transform("inverse", "Inverse and determinant", &[Field {
            id: "of",
            kind: Kind::Item,
            label: "Invert",
            chain: true,
            ..FIELD
        }]),
    transform("decompose", "Decompose T·R·H·S", &[Field {
            id: "of",
            kind: Kind::Item,
            label: "Decompose",
            ..FIELD
        }]),
];

const FROM_Q: Option<When> = when("from", &["quaternion"]);
const FROM_AA: Option<When> = when("from", &["axis_angle"]);
const FROM_M: Option<When> = when("from", &["matrix"]);
const FROM_E: Option<When> = when("from", &["euler"]);
const FROM_V: Option<When> = when("from", &["vectors"]);
const FROM_R: Option<When> = when("from", &["random"]);
const TWO_OPERANDS: &[&str] = &["product", "lecture_product", "dot", "angle", "add"];

/// The labels of an algebra operand, laid out in the order of the formula (the first factor, id
/// p, above the second, id q): in the lecture's qq′ (chosen as such, or "product" with the bar's
/// product set to the lecture's) the first is its q and the second its q′; in Hamilton's p·q
/// they are p and q.
const fn operand_labels(
    in_lecture: &'static str,
    in_hamilton: &'static str,
) -> [(When, &'static str); 3] {
    const fn kind(product: Option<&'static str>, is: &'static [&'static str]) -> When {
        When {
            field: "kind",
            is,
            product,
        }
    }
    [
        (kind(None, &["lecture_product"]), in_lecture),
        (kind(Some("lecture"), &["product"]), in_lecture),
        (kind(None, &["product"]), in_hamilton),
    ]
}

const FIRST_OPERAND: [(When, &str); 3] =
    operand_labels("q (first factor of qq′)", "p (left factor of p·q)");
const SECOND_OPERAND: [(When, &str); 3] =
    operand_labels("q′ (second factor of qq′)", "q (right factor of p·q)");

/// The forms of the quaternion half.
pub const ROTATIONS: &[Form] = &[
    rotation(
        "convert",
        "Convert a rotation",
        &[
            select(
                "from",
                "From",
                &[
                    ("quaternion", "a quaternion q"),
                    ("axis_angle", "an axis and angle"),
                    ("rotation_vector", "a rotation vector θ·a"),
                    ("matrix", "a 3×3 rotation matrix"),
                    ("euler", "Euler angles"),
                    ("vectors", "two vectors: turn u onto v"),
                    ("random", "random (seeded, uniform)"),
                ],
                "quaternion",
            ),
            Field {
                when: FROM_Q,
                ..quat("q", "q", &["0.1", "0.2", "0.3", "0.9"])
            },
            Field {
                when: FROM_Q,
                ..paste(
                    "q_paste",
                    "or paste q in that order (any format, e.g. scipy as_quat()): it fills q",
                    "q",
                )
            },
            Field {
                when: FROM_AA,
                ..vec3("axis", "Axis a", XYZ_A, &["1", "1", "0"])
            },
            Field {
                when: FROM_AA,
                ..angle("angle", "Angle θ", "90")
            },
            Field {
                when: when("from", &["rotation_vector"]),
                angle: true,
                ..vec3(
                    "rotvec",
                    "Rotation vector (length = angle)",
                    &["rx", "ry", "rz"],
                    &["0", "0", "90"],
                )
            },
            Field {
                id: "rows",
                kind: Kind::Matrix3,
                label: "R (row by row)",
                value: Value::Rows(&[&["0", "-1", "0"], &["1", "0", "0"], &["0", "0", "1"]]),
                when: FROM_M,
                ..FIELD
            },
            Field {
                when: FROM_M,
                ..paste(
                    "paste",
                    "or paste R (any format): it fills the grid",
                    "rows",
                )
            },
            Field {
                when: FROM_E,
                ..text("sequence", SEQUENCE_LABEL, "ZYX")
            },
            Field {
                id: "angles",
                kind: Kind::Angles3,
                label: "θ₁, θ₂, θ₃",
                value: Value::List(&["30", "45", "60"]),
                when: FROM_E,
                ..FIELD
            },
            Field {
                when: FROM_V,
                ..vec3(
                    "u",
                    "Vector u (to turn)",
                    &["ux", "uy", "uz"],
                    &["1", "0", "0"],
                )
            },
            Field {
                when: FROM_V,
                ..vec3(
                    "v",
                    "Vector v (its direction is the target)",
                    &["vx", "vy", "vz"],
                    &["0", "1", "0"],
                )
            },
            Field {
                when: FROM_R,
                hint: Some("Any whole number; the same seed gives the same rotation (SplitMix64, then Shoemake's method)."),
                ..text("seed", "Seed", "2026")
            },
            Field {
                hint: Some("The lecture: ZYX, R = Rz·Ry·Rx."),
                ..text("to_sequence", "Euler angles out, in sequence", "ZYX")
            },
        ],
    ),
    rotation(
        "algebra",
        "Quaternion algebra",
        &[
            select(
                "kind",
                "Operation",
                &[
                    (
                        "product",
                        "product (as the bar: Hamilton p·q or the lecture qq′)",
                    ),
                    (
                        "lecture_product",
                        "the lecture's product qq′ (= Hamilton's q′·q)",
                    ),
                    ("dot", "dot product p·q"),
                    ("angle", "angle between orientations"),
                    ("add", "sum p + q"),
                    ("negate", "negation −q"),
                    ("magnitude", "magnitude |q|"),
                    ("normalise", "unit form, identities, q ≡ −q"),
                    ("conjugate", "conjugate q*"),
                    ("inverse", "inverse q⁻¹"),
                    ("exp", "exponential exp q"),
                    ("log", "logarithm log q"),
                    ("power", "power q^t"),
                    ("rotate", "rotate a vector by q"),
                ],
                "product",
            ),
            Field {
                labels: &FIRST_OPERAND,
                when: when("kind", TWO_OPERANDS),
                ..quat("p", "p", &["0.5", "0.5", "0.5", "0.5"])
            },
            Field {
                labels: &SECOND_OPERAND,
                ..quat("q", "q", &["0", "0", "0.382683", "0.92388"])
            },
            Field {
                id: "t",
                label: "Exponent t",
                value: Value::Text("0.5"),
                when: when("kind", &["power"]),
                ..FIELD
            },
            Field {
                when: when("kind", &["rotate"]),
                ..vec3("v", "Vector v", &["vx", "vy", "vz"], &["1", "0", "0"])
            },
        ],
    ),
    rotation(
        "mean",
        "Mean of rotations (scipy Rotation.mean)",
        &[
            Field {
                id: "quats",
                kind: Kind::Textarea,
                label: "Rotations qᵢ, one quaternion per row, in the order of the conventions bar (any format)",
                value: Value::Text("0 0 0.0871557 0.9961947\n0 0 0.1736482 0.9848078\n0 0 -0.3420201 -0.9396926"),
                ..FIELD
            },
            Field {
                hint: Some("One per rotation, e.g. 1 2 1; empty: every weight 1."),
                ..text("weights", "Weights wᵢ", "")
            },
        ],
    ),
    rotation(
        "align",
        "Align two sets of vectors: aᵢ ≈ R bᵢ (scipy align_vectors, Kabsch)",
        &[
            Field {
                id: "a",
                kind: Kind::Textarea,
                label: "Vectors aᵢ in frame A, one per row (x y z)",
                value: Value::Text("0.01 1 0\n-1 0.02 0\n0 0 1\n-1 1 1.02"),
                ..FIELD
            },
            Field {
                id: "b",
                kind: Kind::Textarea,
                label: "The same vectors bᵢ seen in frame B, row by row",
                value: Value::Text("1 0 0\n0 1 0\n0 0 1\n1 1 1"),
                ..FIELD
            },
            Field {
                hint: Some("One per pair, e.g. 1 1 1 2; empty: every weight 1; inf: that pair matched exactly (scipy's primary vector)."),
                ..text("weights", "Weights wᵢ", "")
            },
        ],
    ),
];

/// The keyframe forms of the interpolation panel (tag `kind`; ids under `keys.i`).
pub const KEYFRAMES: &[Form] = &[
    keyframe(
        "quaternion",
        "quaternion",
        &[quat("q", "q", &["0", "0", "0", "1"])],
    ),
    keyframe(
        "axis_angle",
        "axis–angle",
        &[
            vec3("axis", "Axis", XYZ_A, &["0", "0", "1"]),
            angle("angle", "Angle", "90"),
        ],
    ),
    keyframe(
        "euler",
        "Euler angles",
        &[Field {
            id: "angles",
            kind: Kind::Angles3,
            label: "θ₁, θ₂, θ₃",
            value: Value::List(&["0", "0", "0"]),
            ..FIELD
        }],
    ),
];

/// The interpolation panel's own fields (beside its keyframes), and how many samples its
/// curves are drawn with.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Interpolation {
    pub title: &'static str,
    /// The keyframes it opens with: (kind, Euler angles).
    pub keys: &'static [(&'static str, &'static [&'static str])],
    pub t: &'static str,
    pub t_label: &'static str,
    /// The label of t when key times are given (t is then a time).
    pub time_label: &'static str,
    pub times_label: &'static str,
    pub times_hint: &'static str,
    pub sequence: &'static str,
    pub sequence_label: &'static str,
    pub shortest: bool,
    pub shortest_label: &'static str,
    pub samples: usize,
}

pub const INTERPOLATION: Interpolation = Interpolation {
    title: "Interpolation: LERP, SLERP, SQUAD",
    keys: &[
        ("euler", &["0", "0", "0"]),
        ("euler", &["90", "0", "0"]),
        ("euler", &["90", "60", "0"]),
        ("euler", &["0", "30", "45"]),
    ],
    t: "0.4",
    t_label: "t (0 = first keyframe, 1 = last)",
    time_label: "t (a time, from the first key time to the last)",
    times_label: "Key times t₀, t₁, … (optional)",
    times_hint: "One per keyframe, increasing, e.g. 0 1 3 4 (scipy's Slerp(times, rotations)); empty: evenly spaced.",
    sequence: "ZYX",
    sequence_label: "Euler sequence (keyframes and results)",
    shortest: true,
    shortest_label: "Shortest path (negate a keyframe when qᵢ·qᵢ₊₁ < 0)",
    samples: 121,
};

/// One panel of the page: which form it edits, where the menu lists it.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Panel {
    pub id: &'static str,
    /// The operation's tag (`convert`, `chain`, `interpolate` …).
    pub op: &'static str,
    pub half: Half,
    /// Its menu group, which is also the lean build of the core that a visit starting on this
    /// panel loads first (crate/Cargo.toml's feature of the group's name): it computes the
    /// group's panels as they open, and the second module computes what it leaves out.
    pub group: &'static str,
    /// Its name in the menu.
    pub short: &'static str,
    /// Whether points are transformed with its result (the transformation half).
    pub points: bool,
    /// What the "reproduce in code" box writes snippets for: `euler` (the Euler angles step, with
    /// the panel's sequence) or `quaternion` (a quaternion result); none where the result is not
    /// a rotation the snippets name.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub snippets: Option<&'static str>,
}

const fn panel(id: &'static str, half: Half, group: &'static str, short: &'static str) -> Panel {
    Panel {
        id,
        op: id,
        half,
        group,
        short,
        points: matches!(half, Half::Transform),
        snippets: None,
    }
}

/// `p`, with the "reproduce in code" box for its `kind` of rotation.
const fn with_snippets(p: Panel, kind: &'static str) -> Panel {
    Panel {
        snippets: Some(kind),
        ..p
    }
}

/// The panels in the menu's order.
pub const PANELS: &[Panel] = &[
    panel("translate", Half::Transform, "basic", "Translate"),
    panel("scale", Half::Transform, "basic", "Scale"),
    panel("shear", Half::Transform, "basic", "Shear"),
    panel("rotate", Half::Transform, "rotations", "Rx, Ry, Rz"),
    with_snippets(
        panel("euler", Half::Transform, "rotations", "Euler angles"),
        "euler",
    ),
    panel("pivot", Half::Transform, "rotations", "About a pivot"),
    panel(
        "arbitrary_axis",
        Half::Transform,
        "rotations",
        "Axis P1P2 (7 matrices)",
    ),
    panel("rodrigues", Half::Transform, "rotations", "Rodrigues"),
    panel("chain", Half::Transform, "composing", "Chain"),
    panel("inverse", Half::Transform, "composing", "Inverse"),
    panel("decompose", Half::Transform, "composing", "Decompose"),
    with_snippets(
        panel("convert", Half::Rotation, "quaternions", "Convert"),
        "quaternion",
    ),
    panel("algebra", Half::Rotation, "quaternions", "Algebra"),
    panel("mean", Half::Rotation, "quaternions", "Mean"),
    panel("align", Half::Rotation, "quaternions", "Align"),
    panel(
        "interpolate",
        Half::Interpolation,
        "interpolation",
        "LERP · SLERP · SQUAD",
    ),
    panel("look_at", Half::Transform, "viewing", "Look-at"),
    panel("projection", Half::Transform, "viewing", "Projection"),
];

/// The menu's groups, as the lecture groups its topics.
pub const GROUPS: &[(&str, &str)] = &[
    ("basic", "Basic"),
    ("rotations", "Rotations"),
    ("composing", "Composing"),
    ("quaternions", "Quaternions"),
    ("interpolation", "Interpolation"),
    ("viewing", "Viewing"),
];

/// A lecture example: its name and the panel state it loads (the shape of a permalink's state:
/// `editor` the form's values, `points` the points to transform), as JSON.
pub type Example = (&'static str, &'static str);

/// The lecture's worked examples, per panel.
pub const EXAMPLES: &[(&str, &[Example])] = &[
    ("translate", &[
        ("T(d) with d = (2, −1, 3) (slide “3D Translation”)", r#"{"editor":{"d":["2","-1","3"]},"points":[["1","2","3"]]}"#),
        ("Undo it: T⁻¹ = T(−d)", r#"{"editor":{"d":["-2","1","-3"]},"points":[["3","1","6"]]}"#),
    ]),
    ("scale", &[
        ("S(2, 0.5, 1) about the origin (slide “3D Scale”)", r#"{"editor":{"s":["2","0.5","1"],"about":"origin"},"points":[["1","2","3"]]}"#),
        ("S(2, 2, 2) about the fixed point (1, 1, 0)", r#"{"editor":{"s":["2","2","2"],"about":"fixed","fixed":["1","1","0"]},"points":[["1","1","0"],["2","1","0"]]}"#),
    ]),
    ("shear", &[
        ("H_xy(θ) with θ = 60°: x′ = x + y·cot θ (slide “3D Shear”)", r#"{"editor":{"plane":"xy","by":"angle","value":"60"},"points":[["0","1","0"]]}"#),
        ("θ = 45°: cot θ = 1, x′ = x + y", r#"{"editor":{"plane":"xy","by":"angle","value":"45"},"points":[["0","1","0"]]}"#),
        ("θ = 90°: no shear (the identity)", r#"{"editor":{"plane":"xy","by":"angle","value":"90"},"points":[["0","1","0"]]}"#),
    ]),
    ("rotate", &[
        ("Rz(30°) (slide “3D rotation in Z-axis”)", r#"{"editor":{"axis":"z","angle":"30"},"points":[["1","0","0"]]}"#),
        ("Rx(90°): y′ = y cos θ − z sin θ", r#"{"editor":{"axis":"x","angle":"90"},"points":[["0","1","0"]]}"#),
        ("Ry(θ) with θ = −45°", r#"{"editor":{"axis":"y","angle":"-45"},"points":[["1","0","0"]]}"#),
    ]),
    ("euler", &[
        ("R = Rz(θz)·Ry(θy)·Rx(θx) with (30°, 45°, 60°) (slide “Euler angles”)", r#"{"editor":{"sequence":"ZYX","angles":["30","45","60"]},"points":[["1","0","0"]]}"#),
        ("The same rotation as extrinsic xyz (angles reversed)", r#"{"editor":{"sequence":"xyz","angles":["60","45","30"]},"points":[["1","0","0"]]}"#),
        ("Proper Euler ZXZ", r#"{"editor":{"sequence":"ZXZ","angles":["30","45","60"]},"points":[["1","0","0"]]}"#),
    ]),
    ("pivot", &[
        ("M = T(pf)·Rz(θ)·T(−pf), pf = (1, 1), θ = 90° (slide “Rotation about a pivot”)", r#"{"editor":{"pivot":["1","1","0"],"axis":["0","0","1"],"angle":"90"},"points":[["2","1","0"]]}"#),
        ("Any axis: (1, 1, 1) through (1, 0, 0), 120°", r#"{"editor":{"pivot":["1","0","0"],"axis":["1","1","1"],"angle":"120"},"points":[["1","1","0"]]}"#),
    ]),
    ("arbitrary_axis", &[
        ("P1 = (1, 2, 3), P2 = (2, 4, 5), θ = 60° (the 7-matrix method)", r#"{"editor":{"p1":["1","2","3"],"p2":["2","4","5"],"angle":"60"},"points":[["1","2","3"]]}"#),
        ("An axis parallel to x: d = 0, Rx is the identity", r#"{"editor":{"p1":["0","1","1"],"p2":["5","1","1"],"angle":"90"},"points":[["0","2","1"]]}"#),
    ]),
    ("rodrigues", &[
        ("Rotate about the x axis (slide: Rotate([1, 0, 0], θ))", r#"{"editor":{"axis":["1","0","0"],"angle":"30"},"points":[["0","1","0"]]}"#),
        ("Rotate about the y axis", r#"{"editor":{"axis":["0","1","0"],"angle":"30"},"points":[["1","0","0"]]}"#),
        ("Rotate about the z axis", r#"{"editor":{"axis":["0","0","1"],"angle":"30"},"points":[["1","0","0"]]}"#),
        ("120° about (1, 1, 1): the axes are permuted", r#"{"editor":{"axis":["1","1","1"],"angle":"120"},"points":[["1","2","3"]]}"#),
    ]),
    ("chain", &[
        ("Translate, then rotate, then scale", r#"{"editor":{"items":[{"op":"translate","values":{"d":["2","-1","3"]}},{"op":"rotate","values":{"axis":"z","angle":"30"}},{"op":"scale","values":{"s":["2","0.5","1"]}}]}}"#),
        ("The pivot slide as a chain: T(−pf), Rz(90°), T(pf)", r#"{"editor":{"items":[{"op":"translate","values":{"d":["-1","-1","0"]}},{"op":"rotate","values":{"axis":"z","angle":"90"}},{"op":"translate","values":{"d":["1","1","0"]}}]}}"#),
    ]),
    ("inverse", &[
        ("A rigid motion: Rᵀ and −Rᵀt", r#"{"editor":{"op":"pivot","values":{"pivot":["1","1","0"],"axis":["0","0","1"],"angle":"90"}}}"#),
        ("A scale about a point: the general inverse", r#"{"editor":{"op":"scale","values":{"s":["2","4","-8"],"about":"fixed","fixed":["1","1","1"]}}}"#),
    ]),
    ("decompose", &[
        ("An affine matrix with shear", r#"{"editor":{"op":"matrix","values":{"rows":[["2","-1","0","4"],["1","2","0.5","-1"],["0","0","3","2"],["0","0","0","1"]]}}}"#),
    ]),
    ("convert", &[
        ("q = [a·sin(θ/2), cos(θ/2)] from an axis and angle (slide “Quaternion as rotations”)", r#"{"editor":{"from":"axis_angle","axis":["0","0","1"],"angle":"90","to_sequence":"ZYX"}}"#),
        ("A non-unit quaternion: both matrix forms", r#"{"editor":{"from":"quaternion","q":["0","0","2","2"],"to_sequence":"ZYX"}}"#),
        ("Euler → quaternion → Euler at gimbal lock", r#"{"editor":{"from":"euler","sequence":"ZYX","angles":["40","90","25"],"to_sequence":"ZYX"}}"#),
        ("Matrix → quaternion (Rz(90°))", r#"{"editor":{"from":"matrix","rows":[["0","-1","0"],["1","0","0"],["0","0","1"]],"to_sequence":"ZYX"}}"#),
        ("x onto (1, 1, 0): 45° about z (three.js setFromUnitVectors)", r#"{"editor":{"from":"vectors","u":["1","0","0"],"v":["1","1","0"],"to_sequence":"ZYX"}}"#),
        ("Opposite vectors: a half turn about a perpendicular axis", r#"{"editor":{"from":"vectors","u":["0","0","1"],"v":["0","0","-2"],"to_sequence":"ZYX"}}"#),
        ("A random rotation from seed 2026 (uniform: Shoemake's method)", r#"{"editor":{"from":"random","seed":"2026","to_sequence":"ZYX"}}"#),
    ]),
    ("algebra", &[
        ("The inverse q⁻¹ = q*/|q|² (the slide's q*/|q| is a slip)", r#"{"editor":{"kind":"inverse","q":["1","2","0","2"]}}"#),
        ("The lecture's product qq′ = Hamilton's q′·q", r#"{"editor":{"kind":"lecture_product","p":["0","0","0.382683","0.92388"],"q":["0.5","0.5","0.5","0.5"]}}"#),
        ("exp(vθ) = v sin θ + cos θ", r#"{"editor":{"kind":"exp","q":["0","0","0.5","0"]}}"#),
        ("The angle between two orientations (half-angle remark)", r#"{"editor":{"kind":"angle","q":["0","0","0.382683","0.92388"],"p":["0","0","0","1"]}}"#),
    ]),
    ("mean", &[
        ("Two rotations: the mean is the SLERP half-way point (0° and 90° about z → 45°)", r#"{"editor":{"quats":"0 0 0 1\n0 0 0.7071068 0.7071068","weights":""}}"#),
        ("10°, 20°, 40° about z, the last typed as −q: the sign does not matter", r#"{"editor":{"quats":"0 0 0.0871557 0.9961947\n0 0 0.1736482 0.9848078\n0 0 -0.3420201 -0.9396926","weights":""}}"#),
        ("Weighted 3 : 1: x 0° and x 60°", r#"{"editor":{"quats":"0 0 0 1\n0.5 0 0 0.8660254","weights":"3 1"}}"#),
        ("The identity and a half turn about x: no single mean", r#"{"editor":{"quats":"0 0 0 1\n1 0 0 0","weights":""}}"#),
        ("±90° about x and about y: the turns cancel, the mean is the identity", r#"{"editor":{"quats":"0.7071068 0 0 0.7071068\n-0.7071068 0 0 0.7071068\n0 0.7071068 0 0.7071068\n0 -0.7071068 0 0.7071068","weights":""}}"#),
    ]),
    ("align", &[
        ("Rz(90°) from the three axes and (1, 1, 1), exactly: RSSD 0", r#"{"editor":{"a":"0 1 0\n-1 0 0\n0 0 1\n-1 1 1","b":"1 0 0\n0 1 0\n0 0 1\n1 1 1","weights":""}}"#),
        ("Noisy measurements, the last one trusted twice as much", r#"{"editor":{"a":"0.01 1 0\n-1 0.02 0\n0 0 1\n-1 1 1.02","b":"1 0 0\n0 1 0\n0 0 1\n1 1 1","weights":"1 1 1 2"}}"#),
        ("One pair: the shortest rotation, as vector onto vector", r#"{"editor":{"a":"0 0 2","b":"1 0 0","weights":""}}"#),
        ("A mirror image (z flipped): the best rotation, never the reflection", r#"{"editor":{"a":"1 0 0\n0 1 0\n0 0 -1\n1 1 -1","b":"1 0 0\n0 1 0\n0 0 1\n1 1 1","weights":""}}"#),
        ("Vectors all along x: the turn about x is not fixed", r#"{"editor":{"a":"0 1 0\n0 -2 0","b":"1 0 0\n-2 0 0","weights":""}}"#),
    ]),
    ("look_at", &[
        ("Eye (0, 0, 5) looking at the origin: V = T(0, 0, −5)", r#"{"editor":{"eye":["0","0","5"],"target":["0","0","0"],"up":["0","1","0"]},"points":[["1","2","3"]]}"#),
        ("Eye (3, 3, 3) looking at the origin, up y", r#"{"editor":{"eye":["3","3","3"],"target":["0","0","0"],"up":["0","1","0"]},"points":[["0","0","0"]]}"#),
        ("Looking straight down: eye (0, 5, 0), up along −z", r#"{"editor":{"eye":["0","5","0"],"target":["0","0","0"],"up":["0","0","-1"]},"points":[["1","0","0"]]}"#),
    ]),
    ("projection", &[
        ("Perspective, 90° and aspect 1, near 1, far 10: a point on the near plane's corner", r#"{"editor":{"kind":"perspective","fov":"90","aspect":"1","near":"1","far":"10","depth":"minus_one"},"points":[["1","1","-1"]]}"#),
        ("The same frustum from its planes, depth in [0, 1] (WebGPU)", r#"{"editor":{"kind":"frustum","left":"-1","right":"1","bottom":"-1","top":"1","near":"1","far":"10","depth":"zero"},"points":[["0","0","-10"]]}"#),
        ("Orthographic box [−2, 2] × [−1, 1] × [1, 5]", r#"{"editor":{"kind":"orthographic","left":"-2","right":"2","bottom":"-1","top":"1","near":"1","far":"5","depth":"minus_one"},"points":[["2","1","-5"]]}"#),
    ]),
    ("interpolate", &[
        ("Euler keyframes through the lecture pipeline", r#"{"editor":{"keys":[{"kind":"euler","values":{"angles":["0","0","0"]}},{"kind":"euler","values":{"angles":["90","0","0"]}},{"kind":"euler","values":{"angles":["90","60","0"]}},{"kind":"euler","values":{"angles":["0","30","45"]}}],"t":"0.4","sequence":"ZYX","shortest":true}}"#),
        ("Two keyframes: SLERP = SQUAD", r#"{"editor":{"keys":[{"kind":"axis_angle","values":{"axis":["0","0","1"],"angle":"0"}},{"kind":"axis_angle","values":{"axis":["0","0","1"],"angle":"120"}}],"t":"0.5","sequence":"ZYX","shortest":true}}"#),
        ("The long way round (shortest path off)", r#"{"editor":{"keys":[{"kind":"quaternion","values":{"q":["0","0","0","1"]}},{"kind":"quaternion","values":{"q":["0","0","-0.707107","-0.707107"]}}],"t":"0.5","sequence":"ZYX","shortest":false}}"#),
        ("A full turn the long way: z 0° → z 360° (q₂ = −q₁)", r#"{"editor":{"keys":[{"kind":"axis_angle","values":{"axis":["0","0","1"],"angle":"0"}},{"kind":"axis_angle","values":{"axis":["0","0","1"],"angle":"360"}}],"t":"0.25","sequence":"ZYX","shortest":false}}"#),
        ("Key times 0, 1, 4 s (scipy Slerp): z 0° → 90° in 1 s, → 180° in 3 s", r#"{"editor":{"keys":[{"kind":"axis_angle","values":{"axis":["0","0","1"],"angle":"0"}},{"kind":"axis_angle","values":{"axis":["0","0","1"],"angle":"90"}},{"kind":"axis_angle","values":{"axis":["0","0","1"],"angle":"180"}}],"t":"2.5","times":"0, 1, 4","sequence":"ZYX","shortest":true}}"#),
    ]),
];

/// The conventions bar: what every request's `options` carries (the core reads each), how the
/// page writes requests (the product p·q stands for, the Euler sequence panels follow), and the
/// format results are copied in.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Conventions {
    pub options: &'static [Field],
    pub ui: &'static [Field],
    /// How the bar's choices rewrite a panel's request before it is sent.
    pub rewrites: &'static [Rewrite],
    pub copy: Field,
}

/// With the bar's field `ui` at `is`, an operation `op` whose field `field` is `from` is sent
/// with `to` instead (the algebra panel's product as the lecture's qq′).
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Rewrite {
    pub ui: &'static str,
    pub is: &'static str,
    pub op: &'static str,
    pub field: &'static str,
    pub from: &'static str,
    pub to: &'static str,
}

pub const CONVENTIONS: Conventions = Conventions {
    options: &[
        select(
            "angle_unit",
            "Angles",
            &[("deg", "degrees"), ("rad", "radians")],
            "deg",
        ),
        select(
            "quat_order",
            "Quaternions",
            &[
                ("xyzw", "x, y, z, w (lecture, glam)"),
                ("wxyz", "w, x, y, z (scalar first)"),
            ],
            "xyzw",
        ),
        Field {
            id: "exact",
            kind: Kind::Checkbox,
            label: "exact values (√3/2)",
            value: Value::Flag(true),
            ..FIELD
        },
        Field {
            id: "precision",
            label: "Decimals",
            value: Value::Whole(crate::base::format::DEFAULT_PRECISION),
            ..FIELD
        },
    ],
    ui: &[
        select(
            "product",
            "Product",
            &[
                ("hamilton", "Hamilton p·q"),
                ("lecture", "the lecture's qq′ (= q′·q)"),
            ],
            "hamilton",
        ),
        Field {
            hint: Some("ZYX = the lecture's Rz·Ry·Rx; xyz = extrinsic"),
            ..text("sequence", "Euler", "ZYX")
        },
    ],
    rewrites: &[Rewrite {
        ui: "product",
        is: "lecture",
        op: "algebra",
        field: "kind",
        from: "product",
        to: "lecture_product",
    }],
    copy: select(
        "format",
        "Copy as",
        &[
            ("latex_bmatrix", "LaTeX bmatrix"),
            ("latex_pmatrix", "LaTeX pmatrix"),
            ("plain", "plain text"),
            ("markdown", "Markdown table"),
            ("numpy", "NumPy"),
            ("matlab", "MATLAB"),
            ("mathematica", "Mathematica"),
            ("csv", "CSV"),
            ("json", "JSON"),
        ],
        "latex_bmatrix",
    ),
};

/// The core's limits, which the page holds its inputs to.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Limits {
    pub points: usize,
    pub chain_items: usize,
    pub keyframes: usize,
    pub samples: usize,
    pub expression_chars: usize,
    pub paste_bytes: usize,
    pub precision_max: u32,
    /// The longest Euler sequence text kept (the bar's and a panel's).
    pub sequence_chars: usize,
}

pub const LIMITS: Limits = Limits {
    points: crate::transformations::points::MAX_POINTS,
    chain_items: crate::transformations::chain::MAX_ITEMS,
    keyframes: crate::rotations::interpolation::MAX_KEYS,
    samples: crate::rotations::interpolation::MAX_SAMPLES,
    expression_chars: crate::text::expression::MAX_LEN,
    paste_bytes: crate::text::paste::MAX_BYTES,
    precision_max: crate::base::format::MAX_PRECISION,
    sequence_chars: 16,
};

/// Everything the page's forms are drawn from.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Schema {
    /// The transformation forms that can stand inside a chain (and be inverted, decomposed).
    pub transforms: &'static [Form],
    pub composites: &'static [Form],
    pub rotations: &'static [Form],
    pub keyframes: &'static [Form],
    pub interpolation: Interpolation,
    pub panels: &'static [Panel],
    pub conventions: Conventions,
    pub groups: &'static [(&'static str, &'static str)],
    pub examples: &'static [(&'static str, &'static [Example])],
    /// The panels with practice exercises (crate/src/exercises.rs), and how many levels.
    pub practice: &'static [&'static str],
    pub practice_levels: u8,
    pub limits: Limits,
    pub mathml: Mathml,
    /// The Euler sequences typed as words and the letters each stands for
    /// ([`crate::rotations::euler::ALIASES`]), for the page to name the angles.
    pub euler_aliases: &'static [(&'static str, &'static str)],
    /// The stable keys of the values the page reads off a derivation ([`crate::steps::keys`]).
    pub keys: Keys,
}

/// [`crate::steps::keys`], by name.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Keys {
    pub axis: &'static str,
    pub p0: &'static str,
    pub pivot: &'static str,
    pub euler_angles: &'static str,
    pub point: &'static str,
}

/// What the core's MathML may hold (crate/src/steps/math.rs): the page's sanitizer keeps these
/// elements and attributes and nothing else.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Mathml {
    pub elements: &'static [&'static str],
    pub attributes: &'static [&'static str],
}

pub const SCHEMA: Schema = Schema {
    transforms: TRANSFORMS,
    composites: COMPOSITES,
    rotations: ROTATIONS,
    keyframes: KEYFRAMES,
    interpolation: INTERPOLATION,
    panels: PANELS,
    conventions: CONVENTIONS,
    groups: GROUPS,
    examples: EXAMPLES,
    practice: crate::exercises::PANELS,
    practice_levels: crate::practice::LEVELS,
    limits: LIMITS,
    mathml: Mathml {
        elements: crate::steps::math::MATHML_ELEMENTS,
        attributes: crate::steps::math::MATHML_ATTRIBUTES,
    },
    euler_aliases: crate::rotations::euler::ALIASES,
    keys: Keys {
        axis: crate::steps::keys::AXIS,
        p0: crate::steps::keys::P0,
        pivot: crate::steps::keys::PIVOT,
        euler_angles: crate::steps::keys::EULER_ANGLES,
        point: crate::steps::keys::POINT,
    },
};

/// The schema as the page reads it (web/src/schema.json): the worked examples' states as JSON
/// objects, two-space indented, ending in a newline.
///
/// # Errors
/// A worked example whose state is not valid JSON (a test holds every one to compute).
#[cfg(not(target_arch = "wasm32"))]
pub fn json() -> Result<String, String> {
    let mut v = serde_json::to_value(SCHEMA).map_err(|e| e.to_string())?;
    if let Some(serde_json::Value::Array(panels)) = v.get_mut("examples") {
        for panel in panels {
            if let Some(serde_json::Value::Array(list)) = panel.get_mut(1) {
                for example in list {
                    if let Some(state) = example.get_mut(1) {
                        let text = state.as_str().unwrap_or_default().to_owned();
                        *state = serde_json::from_str(&text)
                            .map_err(|e| format!("example {text}: {e}"))?;
                    }
                }
            }
        }
    }
    let mut out = serde_json::to_string_pretty(&v).map_err(|e| e.to_string())?;
    out.push('\n');
    Ok(out)
}
