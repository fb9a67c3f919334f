//! Property tests (native only: proptest needs an OS random source). The same properties are
//! checked on fixed sweeps under wasm by the other test files.
#![cfg(not(target_arch = "wasm32"))]
mod support;

use glam::{DMat3, DMat4, DQuat, DVec3, DVec4};
use proptest::prelude::*;
use support::{assert_rows_close, EPS};
use xform3d::base::json::ToJson;
use xform3d::base::matrix::rows;
use xform3d::rotations::arbitrary_axis::SevenMatrices;
use xform3d::rotations::conversions::{
    axis_angle_to_quat, quat_to_axis_angle, quat_to_rows_general, rotation_vector, rows_to_quat,
};
use xform3d::rotations::euler::Sequence;
use xform3d::rotations::quaternion::{angle_between, canonical};
use xform3d::rotations::rodrigues;
use xform3d::rotations::rotation::{axis_matrix, axis_rows, Axis};
use xform3d::transformations::decompose::decompose;
use xform3d::transformations::pivot::{closed_form_z, product};

fn unit_quat() -> impl Strategy<Value = DQuat> {
    any_quat().prop_map(|q| q.normalize())
}

fn any_quat() -> impl Strategy<Value = DQuat> {
    (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0)
        .prop_map(|(x, y, z, w)| DQuat::from_xyzw(x, y, z, w))
        .prop_filter("not too short", |q| q.length() > 0.1)
}

fn point() -> impl Strategy<Value = DVec3> {
    (-10.0f64..10.0, -10.0f64..10.0, -10.0f64..10.0).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

/// A direction whose length is at least 1e-3 of the box size (shorter ones are refused only at 0).
fn direction() -> impl Strategy<Value = DVec3> {
    point().prop_filter("not too short", |v| v.length() > 1e-2)
}

fn any_axis() -> impl Strategy<Value = Axis> {
    prop_oneof![Just(Axis::X), Just(Axis::Y), Just(Axis::Z)]
}

fn extreme() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(0.0),
        Just(-0.0),
        Just(1e308),
        Just(-1e308),
        Just(1e-308),
        Just(5e-324),
        Just(1e-160),
        Just(1e160),
        Just(1e-12),
        Just(90.0),
        Just(180.0),
        Just(360.0),
        Just(1.0),
        Just(-1.0),
        -1e3f64..1e3,
    ]
}

/// What a student might type: a number (often extreme), an expression, or any text.
fn field_text() -> impl Strategy<Value = String> {
    prop_oneof![
        3 => extreme().prop_map(|x| format!("{x:e}")),
        3 => extreme().prop_map(|x| x.to_string()),
        2 => prop_oneof![Just("pi/6"), Just("sqrt(3)/2"), Just("1e999"), Just("-"), Just(""), Just("atan2(1, 1)"), Just("90°"), Just("2 rad")].prop_map(String::from),
        1 => ".{0,10}",
    ]
}

/// How many request shapes [`request`] makes.
const OPERATIONS: usize = 40;

/// Request number `op` (every operation of both halves, the interpolation and the checker),
/// its fields filled from `t`.
fn request(op: usize, t: &[String]) -> Request {
    use serde_json::json;
    let v3 = |i: usize| json!([t[i], t[i + 1], t[i + 2]]);
    let v4 = |i: usize| json!([t[i], t[i + 1], t[i + 2], t[i + 3]]);
    let rows4 = json!([v4(0), v4(4), v4(8), v4(12)]);
    let rows3 = json!([v3(0), v3(3), v3(6)]);
    let transform = |operation: serde_json::Value| json!({ "operation": operation, "points": [v3(13)], "options": { "exact": op % 2 == 0 } });
    let kinds = [
        "product",
        "lecture_product",
        "dot",
        "angle",
        "add",
        "negate",
        "magnitude",
        "conjugate",
        "inverse",
        "exp",
        "log",
        "power",
        "rotate",
        "normalise",
    ];
    let planes = ["xy", "xz", "yx", "yz", "zx", "zy"];
    match op {
        0 => Request::Transform(transform(json!({ "op": "translate", "d": v3(0) }))),
        1 => Request::Transform(transform(
            json!({ "op": "scale", "s": v3(0), "fixed": v3(3) }),
        )),
        2 => Request::Transform(transform(
            json!({ "op": "shear", "plane": planes[t[0].len() % 6], "value": t[1] }),
        )),
        3 => Request::Transform(transform(
            json!({ "op": "shear", "plane": "zx", "by": "factor", "value": t[1] }),
        )),
        4 => Request::Transform(transform(
            json!({ "op": "rotate", "axis": (["x", "y", "z"][t[0].len() % 3]), "angle": t[1] }),
        )),
        5 => Request::Transform(transform(
            json!({ "op": "euler", "sequence": (["ZYX", "xyz", "ZXZ", "yzy"][t[0].len() % 4]), "angles": v3(1) }),
        )),
        6 => Request::Transform(transform(
            json!({ "op": "pivot", "axis": v3(0), "pivot": v3(3), "angle": t[6] }),
        )),
        7 => Request::Transform(transform(
            json!({ "op": "arbitrary_axis", "p1": v3(0), "p2": v3(3), "angle": t[6] }),
        )),
        8 => Request::Transform(transform(
            json!({ "op": "rodrigues", "axis": v3(0), "angle": t[3] }),
        )),
        9 => Request::Transform(transform(json!({ "op": "matrix", "rows": rows4 }))),
        10 => Request::Transform(transform(
            json!({ "op": "chain", "items": [{ "op": "rotate", "axis": "x", "angle": t[0] }, { "op": "translate", "d": v3(1) }, { "op": "scale", "s": v3(4), "fixed": v3(7) }] }),
        )),
        11 => Request::Transform(transform(
            json!({ "op": "inverse", "of": { "op": "matrix", "rows": rows4 } }),
        )),
        12 => Request::Transform(transform(
            json!({ "op": "inverse", "of": { "op": "scale", "s": v3(0), "fixed": v3(3) } }),
        )),
        13 => Request::Transform(transform(
            json!({ "op": "decompose", "of": { "op": "matrix", "rows": rows4 } }),
        )),
        14 => Request::Transform(transform(
            json!({ "op": "decompose", "of": { "op": "arbitrary_axis", "p1": v3(0), "p2": v3(3), "angle": t[6] } }),
        )),
        15 => Request::Rotation(
            json!({ "operation": { "op": "convert", "from": "quaternion", "q": v4(0) } }),
        ),
        16 => Request::Rotation(
            json!({ "operation": { "op": "convert", "from": "axis_angle", "axis": v3(0), "angle": t[3] } }),
        ),
        17 => Request::Rotation(
            json!({ "operation": { "op": "convert", "from": "rotation_vector", "rotvec": v3(0) } }),
        ),
        18 => Request::Rotation(
            json!({ "operation": { "op": "convert", "from": "matrix", "rows": rows3 } }),
        ),
        19 => Request::Rotation(
            json!({ "operation": { "op": "convert", "from": "euler", "sequence": (["ZYX", "zxz"][t[0].len() % 2]), "angles": v3(1), "to_sequence": "XYZ" } }),
        ),
        20..=33 => Request::Rotation(
            json!({ "operation": { "op": "algebra", "kind": kinds[op - 20], "q": v4(0), "p": v4(4), "t": t[8], "v": v3(9) }, "options": { "quat_order": (["xyzw", "wxyz"][op % 2]) } }),
        ),
        34 => Request::Interpolation(json!({ "operation": { "keys": [
            { "kind": "quaternion", "q": v4(0) }, { "kind": "axis_angle", "axis": v3(4), "angle": t[7] }, { "kind": "euler", "angles": v3(8) }
        ], "t": t[11], "shortest": t[12].len() % 2 == 0, "samples": 11 } })),
        35 => Request::Interpolation(json!({ "operation": { "keys": [
            { "kind": "axis_angle", "axis": v3(0), "angle": t[3] }, { "kind": "axis_angle", "axis": v3(0), "angle": t[4] }
        ], "t": "0.25", "shortest": false, "samples": 11 } })),
        36 => Request::Interpolation(json!({ "operation": { "keys": [
            { "kind": "quaternion", "q": v4(0) }, { "kind": "quaternion", "q": [format!("-{}", t[0]), format!("-{}", t[1]), format!("-{}", t[2]), format!("-{}", t[3])] }
        ], "t": "0.5", "shortest": false, "samples": 11 } })),
        37 => Request::Check(
            json!({ "half": "transform", "request": { "operation": { "op": "rotate", "axis": "z", "angle": t[0] } }, "answer": t[1..10].join(" ") }),
        ),
        38 => Request::Check(
            json!({ "half": "rotation", "request": { "operation": { "op": "convert", "from": "axis_angle", "axis": v3(0), "angle": t[3] } }, "answer": t[4..8].join(", ") }),
        ),
        _ => Request::Samples(
            t[..8].iter().map(|x| x.parse().unwrap_or(0.5)).collect(),
            ["lerp", "slerp", "squad"][t[8].len() % 3],
            t[9].len() % 2 == 0,
        ),
    }
}

/// A request of one of the four entry points.
enum Request {
    Transform(serde_json::Value),
    Rotation(serde_json::Value),
    Interpolation(serde_json::Value),
    Check(serde_json::Value),
    /// The batch sampler: flat keys, method, shortest path.
    Samples(Vec<f64>, &'static str, bool),
}

/// Every key of a JSON request, at any depth: the fields an error may name.
fn keys(v: &serde_json::Value, out: &mut Vec<String>) {
    match v {
        serde_json::Value::Object(m) => {
            for (k, x) in m {
                out.push(k.clone());
                keys(x, out);
            }
        }
        serde_json::Value::Array(a) => a.iter().for_each(|x| keys(x, out)),
        _ => {}
    }
}

/// Asserts what the two request properties promise: Ok → every number in the serialised
/// result is finite (the JSON writer writes NaN and ∞ as null) and no text shows NaN or ∞;
/// Err → the error names a field of the request (its first segment is one of the request's
/// keys) and says something.
fn assert_sound(req: &Request) {
    let (json, result): (serde_json::Value, Result<String, xform3d::FieldError>) = match req {
        Request::Transform(j) => (j.clone(), support::compute(j.clone()).map(|d| d.to_json())),
        Request::Rotation(j) => (
            j.clone(),
            support::compute_rotation(j.clone()).map(|d| d.to_json()),
        ),
        Request::Interpolation(j) => (
            j.clone(),
            support::compute_interpolation(j.clone())
                .map(|d| d.derivation.to_json() + &d.curves.to_json()),
        ),
        Request::Check(j) => {
            let r: xform3d::checker::CheckRequest =
                support::read(j.clone()).expect("the checker's shape");
            (j.clone(), xform3d::checker::check(&r).map(|v| v.to_json()))
        }
        Request::Samples(keys, method, shortest) => {
            let mut s = xform3d::rotations::interpolation::Samples::default();
            let r = s.sample(keys, method, 33, *shortest, true).map(|()| {
                assert!(
                    s.quats.iter().chain(&s.speed).all(|x| x.is_finite()),
                    "{method} {keys:?}: {:?}",
                    s.quats
                );
                for q in s.quats.chunks_exact(4) {
                    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
                    assert!((n - 1.0).abs() <= 8.0 * EPS, "{method} {keys:?}: |q| = {n}");
                }
                String::new()
            });
            (
                serde_json::json!({ "keys": keys, "method": method, "n": 33 }),
                r,
            )
        }
    };
    match result {
        Ok(text) => {
            let near = |pat: &str| {
                text.find(pat)
                    .map(|i| {
                        text[i.saturating_sub(300)..]
                            .chars()
                            .take(400)
                            .collect::<String>()
                    })
                    .unwrap_or_default()
            };
            assert!(
                !text.contains("null"),
                "a non-finite number in the result: …{}… for {json}",
                near("null")
            );
            for bad in ["NaN", "\\\\infty", "∞"] {
                assert!(
                    !text.contains(bad),
                    "the result shows {bad}: …{}… for {json}",
                    near(bad)
                );
            }
        }
        Err(e) => {
            let mut names = Vec::new();
            keys(&json, &mut names);
            let first = e.field.split('.').next().unwrap_or("");
            // "result" is the panel's own error line: an overflow no single field is to blame for.
            assert!(
                first == "result" || names.iter().any(|k| k == first),
                "the error names “{}”, which is no field of the request ({}) for {json}",
                e.field,
                e.message
            );
            assert!(
                e.message.chars().count() >= 10,
                "the message says nothing: {:?} for {json}",
                e.message
            );
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(10_000))]

    /// The lecture's matrix equals the quaternion route, for any angle in one turn either way.
    /// Tolerance: see tests/rotation.rs (8 ε).
    #[test]
    fn lecture_matrix_equals_quaternion_route(axis in any_axis(), theta in -6.3f64..6.3) {
        let v = match axis { Axis::X => DVec3::X, Axis::Y => DVec3::Y, Axis::Z => DVec3::Z };
        let q = DMat4::from_quat(DQuat::from_axis_angle(v, theta));
        assert_rows_close(&axis_rows(axis, theta), &rows(&q), 8.0 * EPS, "lecture vs quaternion");
    }

    /// A rotation keeps lengths and the coordinate along its own axis. Relative tolerance 8 ε
    /// on |p| ≤ 1e3: three products and two sums per component.
    #[test]
    fn rotation_keeps_length_and_axis_coordinate(
        axis in any_axis(), theta in -6.3f64..6.3,
        x in -1e3f64..1e3, y in -1e3f64..1e3, z in -1e3f64..1e3,
    ) {
        let p = DVec4::new(x, y, z, 1.0);
        let q = axis_matrix(axis, theta) * p;
        let scale = p.truncate().length().max(1.0);
        prop_assert!((q.truncate().length() - p.truncate().length()).abs() <= 8.0 * EPS * scale);
        let k = match axis { Axis::X => 0, Axis::Y => 1, Axis::Z => 2 };
        prop_assert_eq!(q[k], p[k]);
        prop_assert_eq!(q.w, 1.0);
    }

    /// The 7-matrix method = Rodrigues = the quaternion route = glam's from_axis_angle, all
    /// moved to P1. Tolerance: see tests/arbitrary_axis.rs (64 ε·10).
    #[test]
    fn seven_matrices_rodrigues_quaternion_and_glam_agree(p1 in point(), u in direction(), theta in -6.3f64..6.3) {
        let p2 = p1 + u;
        let v = (p2 - p1).normalize();
        let seven = SevenMatrices::new(p1, p2, theta).unwrap().matrix();
        let t = DMat4::from_translation(p1);
        let ti = DMat4::from_translation(-p1);
        let via_rodrigues = t * rodrigues::matrix(v, theta) * ti;
        let via_quat = t * DMat4::from_quat(DQuat::from_axis_angle(v, theta)) * ti;
        let via_glam = t * DMat4::from_axis_angle(v, theta) * ti;
        let tol = 64.0 * EPS * 10.0;
        assert_rows_close(&rows(&seven), &rows(&via_rodrigues), tol, "7-matrix vs Rodrigues");
        assert_rows_close(&rows(&seven), &rows(&via_quat), tol, "7-matrix vs quaternion");
        assert_rows_close(&rows(&via_rodrigues), &rows(&via_glam), tol, "Rodrigues vs glam");
    }

    /// The axis parallel to x (d = 0) takes the explained branch and still agrees.
    #[test]
    fn seven_matrices_on_the_x_axis(p1 in point(), len in prop_oneof![-10.0f64..-0.01, 0.01f64..10.0], theta in -6.3f64..6.3) {
        let p2 = p1 + DVec3::new(len, 0.0, 0.0);
        let sm = SevenMatrices::new(p1, p2, theta).unwrap();
        prop_assert_eq!(sm.d, 0.0);
        let axis = DVec3::new(len.signum(), 0.0, 0.0);
        let want = DMat4::from_translation(p1) * DMat4::from_axis_angle(axis, theta) * DMat4::from_translation(-p1);
        assert_rows_close(&rows(&sm.matrix()), &rows(&want), 64.0 * EPS * 10.0, "x-axis branch");
    }

    /// The lecture's pivot closed form = the product T(pf)·Rz·T(−pf) (8 ε·10, tests/pivot.rs).
    #[test]
    fn pivot_closed_form_equals_product(pf in point(), theta in -6.3f64..6.3) {
        assert_rows_close(&closed_form_z(pf, theta), &rows(&product(DVec3::Z, pf, theta)), 8.0 * EPS * 10.0, "pivot");
    }

    /// Every Euler convention = glam's constructor, for any angles (16 ε, tests/euler.rs).
    #[test]
    fn euler_matches_glam(k in 0usize..24, a in -3.2f64..3.2, b in -3.2f64..3.2, c in -3.2f64..3.2) {
        let seq = Sequence::all()[k];
        let glam = DMat4::from_quat(DQuat::from_euler(seq.glam(), a, b, c));
        assert_rows_close(&rows(&seq.matrix([a, b, c])), &rows(&glam), 16.0 * EPS, &seq.name());
    }

    /// R⁻¹ = Rᵀ = R(−θ) for the lecture's matrices (exact: same cos, negated sin).
    #[test]
    fn inverse_transpose_negative_angle(axis in any_axis(), theta in -6.3f64..6.3) {
        let m = axis_matrix(axis, theta);
        assert_rows_close(&rows(&m.transpose()), &axis_rows(axis, -theta), 0.0, "Rᵀ = R(−θ)");
        assert_rows_close(&rows(&(m.inverse())), &axis_rows(axis, -theta), 4.0 * EPS, "glam inverse = R(−θ)");
    }

    /// Decomposing T·R·H·S gives back a product equal to the matrix, with a proper rotation.
    /// Scales in [0.1, 10] and shears in [−2, 2] keep the matrix well conditioned; 1e-12
    /// relative to the largest entry (about 4500 ε) bounds Gram–Schmidt's loss on such inputs.
    #[test]
    fn decomposition_recomposes(
        t in point(), axis in direction(), theta in -3.1f64..3.1,
        s in (0.1f64..10.0, 0.1f64..10.0, 0.1f64..10.0), mirror in any::<bool>(),
        h in (-2.0f64..2.0, -2.0f64..2.0, -2.0f64..2.0),
    ) {
        let sx = if mirror { -s.0 } else { s.0 };
        let shear = DMat3::from_cols(DVec3::X, DVec3::new(h.0, 1.0, 0.0), DVec3::new(h.1, h.2, 1.0));
        let a = DMat3::from_axis_angle(axis.normalize(), theta) * shear * DMat3::from_diagonal(DVec3::new(sx, s.1, s.2));
        let m = DMat4::from_mat3_translation(a, t);
        let d = decompose(&m, "of").unwrap();
        prop_assert!((d.rotation.determinant() - 1.0).abs() < 1e-12);
        let scale = rows(&m).iter().flatten().fold(1.0f64, |w, e| w.max(e.abs()));
        assert_rows_close(&rows(&d.recompose()), &rows(&m), 1e-12 * scale, "T·R·H·S");
        prop_assert!((d.scale.x - sx).abs() <= 1e-9 * scale);
    }

    /// Any text in any field of any operation, of both halves, the interpolation and the
    /// checker: a derivation with only finite numbers, or an error that names a field of the
    /// request in words (see `assert_sound`). Texts are mostly well-formed extreme numbers, so
    /// every operation is reached past its first field (random text alone almost never parsed).
    #[test]
    fn any_request_gives_a_finite_result_or_names_a_field(texts in proptest::collection::vec(field_text(), 16), op in 0usize..OPERATIONS) {
        let req = request(op, &texts);
        assert_sound(&req);
    }

    /// The same with numbers only: huge, tiny, subnormal and zero values in every field.
    #[test]
    fn extreme_numbers_give_a_finite_result_or_name_a_field(v in proptest::collection::vec(extreme(), 16), op in 0usize..OPERATIONS) {
        let texts: Vec<String> = v.iter().map(|x| format!("{x:e}")).collect();
        assert_sound(&request(op, &texts));
    }

    /// Quaternion → matrix → quaternion within 2 ε per component (measured worst: 1 ε on 10⁶,
    /// `cargo run --release -p xform3d --example accuracy`).
    #[test]
    fn quat_matrix_quat(q in unit_quat()) {
        let back = canonical(rows_to_quat(&quat_to_rows_general(q)));
        support::assert_slice_close(&back.to_array(), &canonical(q).to_array(), 2.0 * EPS, "q → R → q");
    }

    /// Our matrix → quaternion agrees with glam's (2 ε: both near-exact on exact input).
    #[test]
    fn matrix_to_quat_matches_glam(q in unit_quat()) {
        let r = quat_to_rows_general(q);
        let ours = canonical(rows_to_quat(&r));
        let glam = canonical(DQuat::from_mat3(&DMat3::from_cols_array_2d(&r).transpose()));
        support::assert_slice_close(&ours.to_array(), &glam.to_array(), 4.0 * EPS, "vs glam from_mat3");
    }

    /// Axis–angle → quaternion → axis–angle (the angle in (0, π), so the axis is unique).
    #[test]
    fn axis_angle_round_trip(axis in direction(), theta in 1e-6f64..3.14) {
        let a = axis.normalize();
        let (back_axis, back_theta) = quat_to_axis_angle(axis_angle_to_quat(a, theta));
        prop_assert!((back_theta - theta).abs() <= 4.0 * EPS * theta.max(1.0));
        let back_axis = back_axis.unwrap();
        // Error model: v = a·sin(θ/2) rounds each component once (relative ε), and v/|v| divides
        // by a norm with relative error ≤ 1.5 ε, so the axis is a to within about 3 ε whatever θ
        // (the ratio cancels the scale of sin(θ/2); measured worst 1.5 ε). The old bound,
        // 4 ε/sin(θ/2), grew to 1.8e-9 at θ = 1e-6 and could not fail.
        support::assert_slice_close(&back_axis.to_array(), &a.to_array(), 4.0 * EPS, "axis");
    }

    /// Rotation vector → quaternion → rotation vector.
    #[test]
    fn rotation_vector_round_trip(axis in direction(), theta in 1e-6f64..3.14) {
        let r = axis.normalize() * theta;
        let q = axis_angle_to_quat(axis.normalize(), theta);
        // Error model: r = axis·θ with the axis within 3 ε (above) and θ = 2·atan2(|v|, w)
        // within 2 ε relative, so each component is within about 5 ε·θ of the truth (|r| = θ).
        // The old bound, 8 ε·3.2/sin(θ/2), was 1.1 % of |r| at θ = 1e-6.
        support::assert_slice_close(&rotation_vector(q).to_array(), &r.to_array(), 6.0 * EPS * theta, "rotvec");
    }

    /// Euler → quaternion → Euler → quaternion gives the same rotation (8 ε), for all 24
    /// conventions and any angles, gimbal lock or not.
    #[test]
    fn euler_quat_euler(k in 0usize..24, a in -3.14f64..3.14, b in -3.14f64..3.14, c in -3.14f64..3.14) {
        let seq = Sequence::all()[k];
        let q = seq.to_quat([a, b, c]);
        let ex = seq.from_quat(q);
        prop_assert!(angle_between(q, seq.to_quat(ex.angles)) <= 8.0 * EPS, "{}", seq.name());
        for t in ex.angles {
            prop_assert!(t.abs() <= std::f64::consts::PI);
        }
    }

    /// The Euler matrix product equals the matrix of the Euler quaternion (16 ε), and glam's.
    #[test]
    fn euler_matrix_equals_euler_quaternion(k in 0usize..24, a in -3.14f64..3.14, b in -3.14f64..3.14, c in -3.14f64..3.14) {
        let seq = Sequence::all()[k];
        let from_q = xform3d::base::matrix::from_rows3(&quat_to_rows_general(seq.to_quat([a, b, c])));
        assert_rows_close(&rows(&seq.matrix([a, b, c])), &rows(&from_q), 16.0 * EPS, &seq.name());
        let glam = DQuat::from_euler(seq.glam(), a, b, c);
        support::assert_slice_close(&canonical(seq.to_quat([a, b, c])).to_array(), &canonical(glam).to_array(), 8.0 * EPS, "vs glam from_euler");
    }

    /// q·v·q* equals R(q)·v and glam's q * v (16 ε on |v| ≤ 10·√3).
    #[test]
    fn rotating_vectors_three_ways(q in unit_quat(), v in point()) {
        let by_q = xform3d::rotations::quaternion::rotate(q, v);
        let by_m = xform3d::rotations::conversions::quat_to_matrix(q).transform_vector3(v);
        support::assert_slice_close(&by_q.to_array(), &by_m.to_array(), 16.0 * EPS * 18.0, "qvq* vs R v");
        support::assert_slice_close(&by_q.to_array(), &(q * v).to_array(), 16.0 * EPS * 18.0, "vs glam");
    }

    /// Hamilton = glam's product; the lecture's product = Hamilton reversed; q·q⁻¹ = 1.
    #[test]
    fn products_and_inverse(p in any_quat(), q in any_quat()) {
        use xform3d::rotations::quaternion::{hamilton, inverse, lecture_product};
        let scale = p.length() * q.length();
        support::assert_slice_close(&hamilton(p, q).to_array(), &p.mul_quat(q).to_array(), 4.0 * EPS * scale, "vs glam");
        support::assert_slice_close(&lecture_product(p, q).to_array(), &hamilton(q, p).to_array(), 4.0 * EPS * scale, "lecture");
        let one = hamilton(q, inverse(q).unwrap());
        support::assert_slice_close(&one.to_array(), &[0.0, 0.0, 0.0, 1.0], 8.0 * EPS, "q q⁻¹");
    }

    /// log(exp(q)) = q for |v| < π (where log is the principal branch).
    #[test]
    fn exp_log(x in -1.8f64..1.8, y in -1.8f64..1.8, z in -1.8f64..1.8, w in -3.0f64..3.0) {
        use xform3d::rotations::quaternion::{exp, log};
        let q = DQuat::from_xyzw(x, y, z, w);
        prop_assume!(q.xyz().length() < 3.1);
        let back = log(exp(q)).unwrap();
        // atan2 near |v| = π amplifies: 1e-13 absolute covers |v| ≤ 3.1 with margin.
        support::assert_slice_close(&back.to_array(), &q.to_array(), 1e-13, "log exp");
    }

    /// SLERP's sine for [0, π] stays within 2 ulps of the platform's sin (measured: 1 ulp
    /// worst on 5·10⁶ arguments), also right next to π where the reduction cancels.
    #[test]
    fn sin_0_pi_matches_sin(x in 0.0f64..=std::f64::consts::PI, near in 0.0f64..1e-3) {
        for a in [x, std::f64::consts::PI - near] {
            let ours = xform3d::rotations::interpolation::sin_0_pi(a);
            let ulps = (ours.to_bits() as i64 - a.sin().to_bits() as i64).abs();
            prop_assert!(ulps <= 2, "sin({a:e}): {ours:e} vs {:e} ({ulps} ulps)", a.sin());
        }
    }

    /// Every finite f64, printed the usual ways, reads back exactly.
    #[test]
    fn numbers_read_back_exactly(x in proptest::num::f64::NORMAL | proptest::num::f64::SUBNORMAL | proptest::num::f64::ZERO) {
        for text in [format!("{x}"), format!("{x:e}"), format!("{x:E}")] {
            let back = xform3d::text::expression::evaluate(&text, xform3d::base::units::AngleUnit::Rad).unwrap().value;
            prop_assert_eq!(back.to_bits(), x.to_bits(), "{}", text);
        }
    }

    /// Any text evaluates or fails with a column inside it (never a panic).
    #[test]
    fn any_text_evaluates_or_fails_cleanly(s in "[-+*/^()0-9.eEπ√°,a-z ]{0,40}") {
        if let Err(e) = xform3d::text::expression::evaluate(&s, xform3d::base::units::AngleUnit::Rad) {
            prop_assert!(e.column >= 1 && e.column <= s.chars().count() + 1, "{:?} column {}", s, e.column);
        }
    }

    /// Every copy format, in every numbers mode, reads back through the paste reader to the same
    /// numbers: bit for bit within 4 ulps for full decimals (short decimals absorb rounding
    /// noise), within 1e-12 for exact forms, within half a unit of the last decimal for rounded
    /// ones. Entries are a mix of exact values (fractions, radicals, sums) and arbitrary ones.
    #[test]
    fn every_copy_format_pastes_back(raw in proptest::collection::vec((-1000.0f64..1000.0, 0usize..8, -20i64..20, 1i64..30), 1..16), cols in 1usize..5, precision in 1u32..10) {
        use xform3d::export::{grid, Format, Numbers};
        let r2 = 2f64.sqrt();
        let r3 = 3f64.sqrt();
        let values: Vec<f64> = raw.iter().map(|&(x, kind, p, q)| {
            let (p, q) = (p as f64, q as f64);
            match kind {
                0 => p / q,
                1 => p / q * r2,
                2 => (p + 3.0 * r3) / q,
                3 => (p * r2 - r3) / q,
                4 => x * 1e-9,
                5 => x.round(),
                _ => x,
            }
        }).collect();
        let cols = cols.min(values.len());
        let rows: Vec<Vec<f64>> = values.chunks(cols).filter(|c| c.len() == cols).map(<[f64]>::to_vec).collect();
        prop_assume!(!rows.is_empty());
        for f in Format::ALL {
            for numbers in [Numbers::Full, Numbers::Rounded, Numbers::Exact] {
                let text = grid(&rows, f, numbers, precision);
                let back = xform3d::text::paste::parse(&text, xform3d::base::units::AngleUnit::Deg)
                    .map_err(|e| TestCaseError::fail(format!("{f:?} {numbers:?}: {text}\n{}", e.message)))?;
                prop_assert_eq!(back.shape(), (rows.len(), cols), "{:?} {:?}: {}", f, numbers, text);
                for (a, w) in back.flat().iter().zip(rows.iter().flatten()) {
                    let tol = match numbers {
                        Numbers::Full => 4.0 * f64::EPSILON * w.abs() + 1e-12 * (w.abs() < 1e-11) as u8 as f64,
                        // Rounded to `precision` decimals, or to 6 significant digits in
                        // scientific notation for tiny and huge values (the formatter's rule).
                        _ => (0.5 * 10f64.powi(-(precision as i32))).max(w.abs() * 1e-5) + 1e-12,
                    };
                    prop_assert!((a - w).abs() <= tol, "{:?} {:?}: {} read back as {} in {}", f, numbers, w, a, text);
                }
            }
        }
    }

    /// The JSON string writer (which skips 8 bytes at a time where none needs escaping) writes
    /// what a character-by-character writer of its rules writes, and serde_json reads it back,
    /// for any text: escapes at every offset of a word, quotes, backslashes, control characters
    /// and multi-byte characters among them.
    #[test]
    fn json_strings_are_written_by_the_rules_and_read_back(
        s in "[a-z<>='\"\\\u{0}-\u{1f}\u{7f}é√한𝑥\u{2028}]{0,40}",
        any in any::<String>(),
    ) {
        for text in [&s, &any] {
            let mut out = String::new();
            xform3d::base::json::write_string(&mut out, text);
            let mut rules = String::from('"');
            for c in text.chars() {
                match c {
                    '"' => rules.push_str("\\\""),
                    '\\' => rules.push_str("\\\\"),
                    '\n' => rules.push_str("\\n"),
                    c if (c as u32) < 0x20 => rules.push_str(&format!("\\u{:04x}", c as u32)),
                    c if c.is_ascii() => rules.push(c),
                    // Outside ASCII: its UTF-16 code units, each as \uXXXX.
                    c => {
                        for u in c.encode_utf16(&mut [0; 2]) {
                            rules.push_str(&format!("\\u{:04x}", u));
                        }
                    }
                }
            }
            rules.push('"');
            prop_assert_eq!(&out, &rules, "{:?}", text);
            prop_assert_eq!(&serde_json::from_str::<String>(&out).unwrap(), text);
        }
    }

    /// An exact form is never wrong: for random numbers and for constructed exact ones, any form
    /// offered evaluates back (through the expression reader) to within 1e-12.
    #[test]
    fn exact_forms_evaluate_back(x in -10.0f64..10.0, p in -20i64..20, q in 1i64..13, k in 0usize..10) {
        let roots = [1.0, 2.0, 3.0, 5.0, 6.0, 7.0, 10.0, 11.0, 13.0, 14.0];
        let constructed = p as f64 / q as f64 * f64::sqrt(roots[k]);
        for v in [x, constructed, constructed.sin(), (p as f64 * 7.5).to_radians().cos()] {
            if let Some(e) = xform3d::base::exact::exact(v) {
                let back = xform3d::text::expression::evaluate(&e.text, xform3d::base::units::AngleUnit::Rad).unwrap().value;
                prop_assert!((back - v).abs() <= 1e-12, "{} shown as {} = {}", v, e.text, back);
            }
        }
    }
}

/// Σ (p/q)·√k as an exact number.
fn exact_sum(terms: &[(u64, i64, i64)]) -> xform3d::base::surd::Surd {
    use xform3d::base::surd::{Rational, Surd};
    terms.iter().fold(Surd::zero(), |sum, &(k, p, q)| {
        let r = Rational::new(p as i128, q as i128).unwrap();
        let term = Surd::sqrt_rational(Rational::int(k as i64))
            .unwrap()
            .mul_rational(r)
            .unwrap();
        sum.checked_add(&term).unwrap()
    })
}

fn exact_input() -> impl Strategy<Value = xform3d::base::surd::Surd> {
    let radicand = prop::sample::select(vec![1u64, 2, 3, 5, 6, 7, 13, 14, 21, 29, 42]);
    prop::collection::vec((radicand, -60i64..=60, 1i64..=36), 1..4).prop_map(|t| exact_sum(&t))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]
    #[test]
    fn the_algebra_holds_exactly(x in exact_input(), y in exact_input()) {
        prop_assert_eq!(x.checked_add(&y).unwrap().checked_sub(&y).unwrap(), x.clone());
        prop_assert_eq!(x.checked_mul(&y).unwrap(), y.checked_mul(&x).unwrap());
        // 1/x has the coefficients of x's norm: x·(1/x) may pass i128, and is then refused
        // (not exact); where it is made, it is 1 (tests/surd.rs holds how often it is made).
        if let Some(one) = x.recip().and_then(|r| x.checked_mul(&r)) {
            prop_assert_eq!(one, xform3d::base::surd::Surd::int(1));
        }
        // The sign is the value's, where the value is clearly away from 0.
        let v = x.to_f64();
        if v.abs() > 1e-9 {
            prop_assert_eq!(x.signum(), Some(if v > 0.0 { 1 } else { -1 }));
        }
        prop_assert_eq!(x.checked_sub(&x).unwrap().signum(), Some(0));
    }
}

/// A request of the lecture's families with exact inputs: the 7-matrix method, Rodrigues and
/// the pivot, integer points and axes and a multiple of 15°, with one point to move.
fn exact_request() -> impl Strategy<Value = serde_json::Value> {
    let int3 = || proptest::array::uniform3(-4i32..=4).prop_map(|v| v.map(|c| c.to_string()));
    (0usize..3, int3(), int3(), int3(), -24i32..=24).prop_filter_map("an axis", |(op, a, b, p, k)| {
        let angle = (15 * k).to_string();
        let operation = match op {
            0 if a != b => serde_json::json!({"op": "arbitrary_axis", "p1": a, "p2": b, "angle": angle}),
            1 if b.iter().any(|c| c != "0") => serde_json::json!({"op": "rodrigues", "axis": b, "angle": angle}),
            2 if b.iter().any(|c| c != "0") => serde_json::json!({"op": "pivot", "pivot": a, "axis": b, "angle": angle}),
            _ => return None,
        };
        Some(serde_json::json!({"operation": operation, "options": {"exact": true}, "points": [p]}))
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]
    /// With exact inputs of these families every entry of the result is shown exactly, and each
    /// form, read back through the expression reader, is the f64 result: within 16 ε of the
    /// entry or of 4, the largest coordinate (a translation and a moved point are built from them).
    #[test]
    fn the_exact_forms_shown_are_the_f64_results(req in exact_request()) {
        let d = support::compute(req.clone()).unwrap();
        for named in &d.results {
            let (values, shown): (Vec<f64>, Vec<String>) = match &named.value {
                xform3d::steps::Value::Matrix { rows, shown } => (rows.iter().flatten().copied().collect(), shown.iter().flatten().cloned().collect()),
                xform3d::steps::Value::Vector { values, shown } => (values.clone(), shown.clone()),
                _ => continue,
            };
            for (v, s) in values.iter().zip(&shown) {
                prop_assert!(!s.contains('.') && !s.contains('e'), "{req}: {s} is no exact form");
                let back = xform3d::text::expression::evaluate(s, xform3d::base::units::AngleUnit::Deg).unwrap().value;
                prop_assert!((back - v).abs() <= 16.0 * EPS * v.abs().max(4.0), "{req}: {s} = {back} shown for {v}");
            }
        }
    }
}
