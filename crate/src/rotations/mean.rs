//! The mean of several rotations (scipy's `Rotation.mean`): the chordal L2 mean, the rotation
//! R(q̄) that makes Σ wᵢ‖Rᵢ − R(q̄)‖²_F smallest. With ‖R(p) − R(q)‖²_F = 8(1 − (p·q)²) for unit
//! quaternions, that is the unit q̄ with the largest q̄ᵀKq̄, K = Σ wᵢ qᵢqᵢᵀ: the eigenvector of K's
//! largest eigenvalue λ₁ (and the smallest sum is 8(Σwᵢ − λ₁)). K is the same for qᵢ and −qᵢ, so
//! the sign each rotation is typed with does not matter, which a plain average of the
//! components gets wrong.

use glam::DQuat;

use crate::base::matrix::{symmetric_eigen, Rows4};
use crate::context::Settings;
use crate::messages::errors::FieldError;
use crate::messages::sentence::Sentence;
use crate::rotations::conversions::{quat_to_matrix, quat_to_rows_general};
use crate::rotations::quaternion::{self, canonical, conjugate, hamilton, norm};
use crate::steps::math::Node;
use crate::steps::Builder;

/// Below this gap λ₁ − λ₂ (relative to Σwᵢ) the largest eigenvalue is taken as repeated: the
/// rotations are spread so evenly that no single mean exists.
const REPEATED: f64 = 1e-9;

#[derive(Clone, Debug)]
pub struct MeanRequest {
    /// The rotations as quaternions, one per row, in the conventions bar's order (any format of
    /// [`crate::text::paste`]).
    pub quats: String,
    /// One weight per rotation; empty: every weight 1.
    pub weights: String,
}

/// None beyond those of every result: a mean has no order or normalisation to slip on.
impl crate::context::AnswerMistakes for MeanRequest {}

impl crate::base::json::FromJson for MeanRequest {
    fn from_json(v: &crate::base::json::Json) -> Result<Self, String> {
        let o = v.object()?;
        Ok(MeanRequest {
            quats: o.get("quats")?,
            weights: o.or_default("weights")?,
        })
    }
}

/// The mean of the unit quaternions `qs` with weights `w` (≥ 0, not all zero): q̄ with w ≥ 0
/// (canonical), and K's eigenvalues, the largest first.
pub fn mean(qs: &[DQuat], w: &[f64]) -> (DQuat, [f64; 4], Rows4) {
    let mut k = [[0.0; 4]; 4];
    for (q, &wi) in qs.iter().zip(w) {
        let a = q.to_array();
        for i in 0..4 {
            for j in 0..4 {
                k[i][j] += wi * a[i] * a[j];
            }
        }
    }
    let (values, vectors) = symmetric_eigen(&k);
    (
        canonical(quaternion::unit(DQuat::from_array(vectors[0]))),
        values,
        k,
    )
}

/// The rotations of the paste, each normalised, with the errors named by row (a paste holds at
/// most 256 numbers, so at most 64 rotations).
fn read_rotations(text: &str, s: &Settings, wxyz: bool) -> Result<Vec<DQuat>, FieldError> {
    let rows = crate::text::paste::rows_of(
        "quats",
        text,
        4,
        s.unit,
        Sentence::from("Type the rotations to average, one quaternion per row"),
    )?;
    let mut qs = Vec::with_capacity(rows.len());
    for (i, r) in rows.iter().enumerate() {
        if r.len() != 4 {
            return Err(FieldError::new(
                "quats",
                if wxyz {
                    crate::say!(
                        "Row {0} has {1} numbers; a quaternion has four (w, x, y, z)",
                        i + 1,
                        r.len()
                    )
                } else {
                    crate::say!(
                        "Row {0} has {1} numbers; a quaternion has four (x, y, z, w)",
                        i + 1,
                        r.len()
                    )
                },
            ));
        }
        let q = crate::steps::from_order([r[0], r[1], r[2], r[3]], wxyz);
        let n = norm(q);
        if n == 0.0 || !n.is_finite() {
            return Err(FieldError::new(
                "quats",
                crate::say!(
                    "Rotation {0} is the zero quaternion (or too large), which is no rotation",
                    i + 1
                ),
            ));
        }
        qs.push(quaternion::unit(q));
    }
    Ok(qs)
}

pub fn derive(req: &MeanRequest, s: &Settings, b: &mut Builder) -> Result<(), FieldError> {
    let wxyz = b.wxyz();
    let qs = read_rotations(&req.quats, s, wxyz)?;
    let w = crate::text::paste::weights("weights", &req.weights, qs.len(), s.unit, false)?;
    let total: f64 = w.iter().sum();
    let table: Vec<[f64; 4]> = qs
        .iter()
        .map(|&q| crate::steps::in_order(q, wxyz))
        .collect();
    b.step(
        "The rotations as unit quaternions",
        "Each row is one rotation qᵢ, divided by its length; a weight wᵢ says how much it counts (every weight is 1 when none is given).",
        "q_i = \\frac{q_i}{|q_i|},\\quad w_i \\ge 0",
        crate::formula!(
            "q_i = #,\\quad w = (#)",
            b.display().grid(table.iter().map(|r| &r[..])),
            b.list_sep(&w, ",\\ ")
        ),
        vec![],
    );
    // The plain average of the components, as typed: what goes wrong without qqᵀ.
    let naive = qs
        .iter()
        .zip(&w)
        .fold(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0), |acc, (&q, &wi)| {
            acc + q * wi
        });
    let naive_len = norm(naive) / total;
    let flipped = qs.iter().any(|q| q.dot(qs[0]) < 0.0);
    let why = if flipped {
        Sentence::from("Here some rotations point away from the first one in 4D (qᵢ·q₁ < 0): the same rotations typed with the other sign would average to something else, and q + (−q) = 0 is no rotation at all.")
    } else {
        Sentence::from("Here every qᵢ is on the same side as q₁ (qᵢ·q₁ ≥ 0), so the plain average happens to be close; typing any of them as −qᵢ, the same rotation, would change it.")
    };
    b.step(
        "Why the quaternions are not simply averaged",
        Sentence::from("q and −q are the same rotation, so an average of the components depends on the sign each rotation was written with. The product q qᵀ is the same for q and −q: the mean is built from those.").and(why),
        "\\frac{\\sum_i w_i q_i}{\\sum_i w_i}\\ \\text{depends on the signs};\\quad (-q)(-q)^{T} = q\\,q^{T}",
        crate::formula!(
            "\\frac{\\sum_i w_i q_i}{\\sum_i w_i} = #,\\quad \\left|\\frac{\\sum_i w_i q_i}{\\sum_i w_i}\\right| = #",
            b.quat_vec(naive * (1.0 / total)),
            b.num(naive_len)
        ),
        vec![],
    );
    let (q_bar, values, k) = mean(&qs, &w);
    // K in the order the quaternions are shown.
    let ix = crate::steps::quat_order(wxyz);
    let k_shown: Rows4 = ix.map(|i| ix.map(|j| k[i][j]));
    b.step(
        "The matrix K = Σ wᵢ qᵢ qᵢᵀ",
        "K is symmetric and 4×4, and the same whichever sign each qᵢ has. For unit quaternions ‖R(p) − R(q)‖²_F = 8(1 − (p·q)²), so the rotation R(q̄) closest to all of them, with the smallest Σ wᵢ‖Rᵢ − R(q̄)‖²_F (the chordal L2 mean, scipy's Rotation.mean), is the unit q̄ that makes q̄ᵀ K q̄ largest.",
        "K = \\sum_i w_i\\, q_i q_i^{T},\\quad \\sum_i w_i \\lVert R_i - R(\\bar q)\\rVert_F^2 = 8\\left(\\sum_i w_i - \\bar q^{T} K \\bar q\\right)",
        crate::formula!("K = #", b.mat(&k_shown)),
        vec![b.matrix("K", &k_shown).keyed("k")],
    );
    b.step(
        "The mean: K's eigenvector of the largest eigenvalue",
        "The largest value of q̄ᵀ K q̄ over unit vectors is K's largest eigenvalue λ₁, reached at its eigenvector. Jacobi's method finds them: plane rotations that zero one off-diagonal entry of K at a time. λ₁/Σwᵢ is 1 when all rotations agree and falls as they spread; the eigenvector's sign is free, and the one with w ≥ 0 is taken.",
        "K\\,\\bar q = \\lambda_1 \\bar q,\\quad \\lambda_1 \\ge \\lambda_2 \\ge \\lambda_3 \\ge \\lambda_4",
        crate::formula!(
            "\\lambda = (#),\\quad \\frac{\\lambda_1}{\\sum_i w_i} = #,\\quad \\bar q = #",
            b.list_sep(&values, ",\\ "),
            b.num(values[0] / total),
            b.quat_vec(q_bar)
        ),
        vec![b.quat("\\bar q", q_bar).keyed("bar_q")],
    );
    if values[0] - values[1] <= REPEATED * total {
        b.warning("K's two largest eigenvalues are equal: the rotations are spread so evenly that no single mean exists (any unit vector in their eigenplane is as close to all of them). The one shown is one of many.");
    }
    // The check by the other path: the sum of squared distances from the matrices themselves.
    let r_bar = quat_to_matrix(q_bar);
    let cost: f64 = qs
        .iter()
        .zip(&w)
        .map(|(&q, &wi)| {
            let d = quat_to_matrix(q) - r_bar;
            wi * (d.x_axis.length_squared() + d.y_axis.length_squared() + d.z_axis.length_squared())
        })
        .sum();
    let angles: Vec<f64> = qs
        .iter()
        .map(|&q| {
            let d = hamilton(conjugate(q_bar), q);
            s.unit.from_radians(2.0 * d.xyz().length().atan2(d.w.abs()))
        })
        .collect();
    b.step(
        "Check: how far each rotation is from the mean",
        "Each rotation's angle from q̄ (of q̄*·qᵢ, the shorter way), and the sum of squared distances computed from the matrices themselves, which matches 8(Σwᵢ − λ₁).",
        "\\theta_i = 2\\operatorname{atan2}(|\\mathbf{v}|, |w|)\\ \\text{of}\\ \\bar q^{*} q_i,\\quad \\sum_i w_i \\lVert R_i - R(\\bar q)\\rVert_F^2 = 8\\left(\\sum_i w_i - \\lambda_1\\right)",
        crate::formula!(
            "\\theta = (#),\\quad \\sum_i w_i \\lVert R_i - R(\\bar q)\\rVert_F^2 = #,\\quad 8\\left(\\sum_i w_i - \\lambda_1\\right) = #",
            Node::join(angles.iter().map(|&a| s.typed_angle(a)), ",\\ "),
            b.num(cost),
            b.num(8.0 * (total - values[0]))
        ),
        vec![],
    );
    b.result("mean", b.quat("\\bar q", q_bar));
    b.result(
        "rotation",
        b.matrix3("R(\\bar q)", &quat_to_rows_general(q_bar)),
    );
    Ok(())
}

/// Exercises: 1 the mean of two turns about one coordinate axis (the turn halfway); 2 of three
/// turns spread evenly about the middle one; 3 as 1 with one quaternion written as −q, the same
/// rotation, which must not change the mean. Written from the table: the mean of turns by
/// m − δ, (m,) m + δ about one axis is the turn by m (q̄ canonical, w > 0).
pub fn practice(
    level: u8,
    dice: &mut crate::practice::Dice,
    wxyz: bool,
) -> crate::practice::Practice {
    use crate::practice::{quaternion_exact, rows_text, turn, Practice, State};
    let axis = dice.coordinate_axis(true);
    // (m, δ): the turns' and the mean's half angles all in the table, δ < 180°.
    let (m, delta) = match level {
        2 => dice.pick(&[(90, 30), (120, 60), (60, 60), (90, 90)]),
        _ => dice.pick(&[(60, 60), (120, 60), (-60, 60), (-120, 60)]),
    };
    let mut turns = vec![turn(axis, m - delta), turn(axis, m + delta)];
    if level == 2 {
        turns.insert(1, turn(axis, m));
    }
    if level == 3 {
        let i = dice.below(2) as usize;
        turns[i] = turns[i].map(|x| -x);
    }
    if dice.coin() {
        turns.reverse();
    }
    let ordered: Vec<Vec<f64>> = turns
        .iter()
        .map(|q| {
            if wxyz {
                vec![q[3], q[0], q[1], q[2]]
            } else {
                q.to_vec()
            }
        })
        .collect();
    let mut mean = turn(axis, m);
    if mean[3] < 0.0 {
        mean = mean.map(|x| -x);
    }
    let list: Vec<String> = turns.iter().map(|&q| quaternion_exact(q, wxyz)).collect();
    let order = if wxyz { "w, x, y, z" } else { "x, y, z, w" };
    Practice::rows("mean", State::editor(vec![
            ("quats", State::text(rows_text(&ordered))),
            ("weights", State::text("")),
        ]), crate::say!("Write the mean rotation q̄ (the chordal L2 mean, w ≥ 0) of the unit quaternions {0} ({1}).", list.join(", "), order), vec![mean.to_vec()])
}
