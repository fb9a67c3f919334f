//! The best rotation between two sets of vectors (Wahba's problem; scipy's
//! `Rotation.align_vectors(a, b, weights)`, the Kabsch algorithm's rotation): the R with aᵢ ≈ R bᵢ
//! that makes the loss ½ Σ wᵢ‖aᵢ − R bᵢ‖² smallest. Solved by Davenport's quaternion method:
//! with B = Σ wᵢ aᵢbᵢᵀ the loss is ½Σwᵢ(|aᵢ|² + |bᵢ|²) − tr(RᵀB), and tr(R(q)ᵀB) = qᵀKq for
//! the symmetric 4×4 K below, so q is K's eigenvector of the largest eigenvalue λ₁. A quaternion
//! is always a proper rotation, so the reflection that the SVD route must guard against never
//! appears. K's eigenvalues are sums of B's singular values with signs (s₃ negative when
//! det B < 0): λ = s₁+s₂+s₃, s₁−s₂−s₃, −s₁+s₂−s₃, −s₁−s₂+s₃, which gives the residual and scipy's
//! sensitivity matrix from the same eigenvalues.

use glam::{DMat3, DQuat, DVec3};

use crate::base::matrix::{symmetric_eigen, Rows3, Rows4};
use crate::context::Settings;
use crate::messages::errors::FieldError;
use crate::messages::sentence::Sentence;
use crate::rotations::conversions::{quat_to_rows_general, vector_onto_vector};
use crate::rotations::quaternion::{self, canonical};
use crate::steps::math::Node;
use crate::steps::Builder;

/// Below this λ₁ − λ₂ (relative to λ₁) the largest eigenvalue is taken as repeated: the pairs
/// leave a turn undetermined (all vectors along one line).
const REPEATED: f64 = 1e-9;

#[derive(Clone, Debug)]
pub struct AlignRequest {
    /// The vectors aᵢ (frame A, where they are turned to), one per row.
    pub a: String,
    /// The same vectors bᵢ as seen in frame B, one per row.
    pub b: String,
    /// One weight per pair; empty: every weight 1.
    pub weights: String,
}

/// None beyond those of every result: an alignment has no order or normalisation to slip on.
impl crate::context::AnswerMistakes for AlignRequest {}

impl crate::base::json::FromJson for AlignRequest {
    fn from_json(v: &crate::base::json::Json) -> Result<Self, String> {
        let o = v.object()?;
        Ok(AlignRequest {
            a: o.get("a")?,
            b: o.get("b")?,
            weights: o.or_default("weights")?,
        })
    }
}

/// What the quaternion method gives for a set of pairs.
#[derive(Clone, Debug)]
pub struct Alignment {
    /// The rotation with aᵢ ≈ R bᵢ, canonical (w ≥ 0).
    pub q: DQuat,
    /// B = Σ wᵢ aᵢbᵢᵀ, row by row.
    pub b: Rows3,
    /// K, in x, y, z, w order.
    pub k: Rows4,
    /// K's eigenvalues, the largest first.
    pub values: [f64; 4],
    /// B's singular values, s₃ negative when det B < 0 (the best rotation's).
    pub s: [f64; 3],
    /// Σ wᵢ‖aᵢ − R bᵢ‖² at the optimum, from the eigenvalue: Σwᵢ(|aᵢ|² + |bᵢ|²) − 2λ₁.
    pub ssd: f64,
    /// scipy's sensitivity matrix, mean(w)/ζ·(κI + BBᵀ); None where it is not defined (ζ = 0).
    pub sensitivity: Option<Rows3>,
}

/// The best rotation taking the `b`s onto the `a`s (Davenport's q-method).
pub fn align(a: &[DVec3], b: &[DVec3], w: &[f64]) -> Alignment {
    let mut m = [[0.0; 3]; 3];
    let mut sum_sq = 0.0;
    for ((ai, bi), &wi) in a.iter().zip(b).zip(w) {
        let (ai, bi) = (ai.to_array(), bi.to_array());
        for i in 0..3 {
            for j in 0..3 {
                m[i][j] += wi * ai[i] * bi[j];
            }
        }
        sum_sq +=
            wi * (DVec3::from_array(ai).length_squared() + DVec3::from_array(bi).length_squared());
    }
    let sigma = m[0][0] + m[1][1] + m[2][2];
    let z = [m[2][1] - m[1][2], m[0][2] - m[2][0], m[1][0] - m[0][1]];
    let mut k = [[0.0; 4]; 4];
    for i in 0..3 {
        for j in 0..3 {
            k[i][j] = m[i][j] + m[j][i] - if i == j { sigma } else { 0.0 };
        }
        k[i][3] = z[i];
        k[3][i] = z[i];
    }
    k[3][3] = sigma;
    let (values, vectors) = symmetric_eigen(&k);
    let [l1, l2, l3, l4] = values;
    let s = [(l1 + l2) / 2.0, (l1 + l3) / 2.0, (l1 + l4) / 2.0];
    let zeta = (l1 - l2) * (l1 - l3) * (l1 - l4) / 8.0;
    let kappa = s[0] * s[1] + s[1] * s[2] + s[2] * s[0];
    let sensitivity = (zeta > 0.0 && zeta.is_finite()).then(|| {
        let bm = DMat3::from_cols_array_2d(&m).transpose();
        let bbt = bm * bm.transpose();
        let mean_w = w.iter().sum::<f64>() / w.len() as f64;
        let mut out = [[0.0; 3]; 3];
        for (i, row) in out.iter_mut().enumerate() {
            for (j, c) in row.iter_mut().enumerate() {
                let eye = if i == j { kappa } else { 0.0 };
                *c = mean_w / zeta * (eye + bbt.col(j)[i]);
            }
        }
        out
    });
    Alignment {
        q: canonical(quaternion::unit(DQuat::from_array(vectors[0]))),
        b: m,
        k,
        values,
        s,
        ssd: (sum_sq - 2.0 * l1).max(0.0),
        sensitivity,
    }
}

/// The vectors of a paste, one per row, three numbers each.
fn read_vectors(field: &str, text: &str, s: &Settings) -> Result<Vec<DVec3>, FieldError> {
    let rows = crate::text::paste::rows_of(
        field,
        text,
        3,
        s.unit,
        Sentence::from("Type the vectors, one per row (x y z)"),
    )?;
    rows.iter()
        .enumerate()
        .map(|(i, r)| {
            if r.len() == 3 {
                Ok(DVec3::new(r[0], r[1], r[2]))
            } else {
                Err(FieldError::new(
                    field,
                    crate::say!(
                        "Row {0} has {1} numbers; a vector has three (x, y, z)",
                        i + 1,
                        r.len()
                    ),
                ))
            }
        })
        .collect()
}

pub fn derive(req: &AlignRequest, s: &Settings, b: &mut Builder) -> Result<(), FieldError> {
    let wxyz = b.wxyz();
    let av = read_vectors("a", &req.a, s)?;
    let bv = read_vectors("b", &req.b, s)?;
    if av.len() != bv.len() {
        return Err(FieldError::new(
            "b",
            crate::say!(
                "There are {0} vectors a but {1} vectors b: every aᵢ needs its bᵢ, row by row",
                av.len(),
                bv.len()
            ),
        ));
    }
    let w = crate::text::paste::weights("weights", &req.weights, av.len(), s.unit, true)?;
    // The weights as shown: an infinite one (the primary vector) as a word, not as ∞.
    let shown_weights = Node::join(
        w.iter().map(|&x| match x.is_infinite() {
            true => Node::from("\\text{primary}"),
            false => b.num(x),
        }),
        ",\\ ",
    );
    let table = |vs: &[DVec3]| -> Vec<[f64; 3]> { vs.iter().map(|v| v.to_array()).collect() };
    let (ta, tb) = (table(&av), table(&bv));
    b.step(
        "The pairs: aᵢ ≈ R bᵢ",
        "Each row of a and of b is one vector seen in two frames; R is the rotation that takes every bᵢ as close as it can to its aᵢ, in the weighted least squares sense (Wahba's problem; scipy's align_vectors(a, b)).",
        "\\min_R \\tfrac{1}{2} \\sum_i w_i \\lVert a_i - R\\,b_i \\rVert^2",
        crate::formula!(
            "a = #,\\quad b = #,\\quad w = (#)",
            b.display().grid(ta.iter().map(|r| &r[..])),
            b.display().grid(tb.iter().map(|r| &r[..])),
            shown_weights
        ),
        vec![],
    );
    if av.len() == 1 {
        // One pair fixes no turn about it: the shortest rotation, as scipy does.
        let Some((au, bu, la, lb)) = directions(av[0], bv[0]) else {
            return Err(FieldError::new(
                "a",
                "One of the two vectors is zero (or too large), so it has no direction to turn",
            ));
        };
        let (q, axis, theta) = vector_onto_vector(bu, au);
        let q = canonical(q);
        // R b lies along a, so what is left is the difference of the lengths: scipy's RSSD (0
        // for a primary vector, matched exactly by definition).
        let rssd = match w[0].is_infinite() {
            true => 0.0,
            false => w[0].sqrt() * (la - lb).abs(),
        };
        b.step(
            "One pair: the shortest rotation",
            "A single pair leaves the turn about its own direction free, so, as scipy does, the shortest rotation is taken: b̂ onto â about b̂ × â, by the angle between them (the convert panel's 'two vectors' shows it step by step). No sensitivity is defined for one pair.",
            "\\mathbf{n} = \\frac{\\hat b \\times \\hat a}{|\\hat b \\times \\hat a|},\\quad \\theta = \\operatorname{atan2}(|\\hat b \\times \\hat a|,\\ \\hat b \\cdot \\hat a)",
            crate::formula!(
                "\\mathbf{n} = #,\\quad \\theta = #,\\quad q = #",
                b.column(&axis.to_array()),
                s.typed_angle(s.unit.from_radians(theta)),
                b.quat_vec(q)
            ),
            vec![b.quat("q", q).keyed("q")],
        );
        b.step(
            "How well it fits: the RSSD",
            "R b̂ = â, so R b lies along a and only the lengths can differ: the distance left is | |a| − |b| |, and its weighted root is scipy's RSSD.",
            "\\text{RSSD} = \\sqrt{w_1}\\,\\left|\\,|a_1| - |b_1|\\,\\right|",
            crate::formula!(
                "|a_1| = #,\\quad |b_1| = #,\\quad \\text{RSSD} = #",
                b.num(la),
                b.num(lb),
                b.num(rssd)
            ),
            vec![b.scalar("\\text{RSSD}", rssd).keyed("rssd")],
        );
        b.result("align", b.quat("q", q));
        b.result("rotation", b.matrix3("R", &quat_to_rows_general(q)));
        b.result("rssd", b.scalar("\\text{RSSD}", rssd));
        return Ok(());
    }
    if let Some(p) = w.iter().position(|x| x.is_infinite()) {
        return primary(b, s, &av, &bv, &w, p);
    }
    let al = align(&av, &bv, &w);
    if al.values[0] <= 0.0 {
        return Err(FieldError::new(
            "a",
            "B = Σ wᵢ aᵢ bᵢᵀ is zero (every pair has a zero vector or weight 0), so nothing fixes the rotation",
        ));
    }
    let det_b = DMat3::from_cols_array_2d(&al.b).determinant();
    b.step(
        "The matrix B = Σ wᵢ aᵢ bᵢᵀ",
        "Expanding the loss, ½Σwᵢ(|aᵢ|² + |bᵢ|²) does not depend on R, so the best R makes Σ wᵢ aᵢ·(R bᵢ) = tr(Rᵀ B) largest: everything the pairs say about R is in B.",
        "B = \\sum_i w_i\\, a_i b_i^{T},\\quad \\tfrac{1}{2} \\sum_i w_i \\lVert a_i - R\\,b_i \\rVert^2 = \\tfrac{1}{2} \\sum_i w_i \\left(|a_i|^2 + |b_i|^2\\right) - \\operatorname{tr}(R^{T} B)",
        crate::formula!("B = #,\\quad \\det B = #", b.mat3(&al.b), b.num(det_b)),
        vec![b.matrix3("B", &al.b).keyed("b")],
    );
    let ix = crate::steps::quat_order(wxyz);
    let k_shown: Rows4 = ix.map(|i| ix.map(|j| al.k[i][j]));
    let sigma = al.b[0][0] + al.b[1][1] + al.b[2][2];
    let z = [al.k[0][3], al.k[1][3], al.k[2][3]];
    b.step(
        "Davenport's matrix K",
        "Written out with R = R(q), tr(Rᵀ B) is the quadratic form qᵀ K q of this symmetric 4×4 matrix (the block form for q = (x, y, z, w); the numbers in the order the bar shows q): S = B + Bᵀ, σ = tr B and z from B's antisymmetric part.",
        "K = \\begin{bmatrix} S - \\sigma I & z \\\\ z^{T} & \\sigma \\end{bmatrix},\\quad S = B + B^{T},\\quad \\sigma = \\operatorname{tr} B,\\quad z = \\begin{bmatrix} B_{32} - B_{23} \\\\ B_{13} - B_{31} \\\\ B_{21} - B_{12} \\end{bmatrix}",
        crate::formula!(
            "\\sigma = #,\\quad z = #,\\quad K = #",
            b.num(sigma),
            b.column(&z),
            b.mat(&k_shown)
        ),
        vec![b.matrix("K", &k_shown).keyed("k")],
    );
    let guard = if det_b < 0.0 {
        Sentence::from("Here det B < 0: the best orthogonal matrix would be a reflection, which is no rotation. The SVD route (Kabsch) must flip its last singular vector, diag(1, 1, det UVᵀ); the quaternion gives the best rotation directly, with s₃ counted negative.")
    } else {
        Sentence::from("A quaternion is always a proper rotation, so the reflection that the SVD route (Kabsch) must exclude with diag(1, 1, det UVᵀ) cannot appear here.")
    };
    b.step(
        "The best rotation: K's eigenvector of the largest eigenvalue",
        Sentence::from("The largest qᵀ K q over unit q is K's largest eigenvalue λ₁, at its eigenvector (Jacobi's method, as in the mean of rotations); its sign is free and the one with w ≥ 0 is taken.").and(guard),
        "K\\,q = \\lambda_1 q,\\quad \\lambda_1 \\ge \\lambda_2 \\ge \\lambda_3 \\ge \\lambda_4",
        crate::formula!(
            "\\lambda = (#),\\quad q = #",
            b.list_sep(&al.values, ",\\ "),
            b.quat_vec(al.q)
        ),
        vec![b.quat("q", al.q).keyed("q")],
    );
    let gap = al.values[0] - al.values[1];
    if gap <= REPEATED * al.values[0] {
        b.warning("K's two largest eigenvalues are equal: all the vectors lie along one line, so the turn about that line is not fixed by them. The rotation shown is one of many.");
    }
    // The residual from the pairs themselves: the check of the eigenvalue's.
    let r = crate::rotations::conversions::quat_to_matrix(al.q);
    let direct: f64 = av
        .iter()
        .zip(&bv)
        .zip(&w)
        .map(|((ai, bi), &wi)| wi * (*ai - r.transform_vector3(*bi)).length_squared())
        .sum();
    let total: f64 = w.iter().sum();
    b.step(
        "How well it fits: the singular values and the RSSD",
        "K's eigenvalues are sums of B's singular values with signs, λ₁ = s₁ + s₂ + s₃, λ₂ = s₁ − s₂ − s₃, …, so sᵢ = (λ₁ + λᵢ₊₁)/2. The sum of squared distances left is Σwᵢ(|aᵢ|² + |bᵢ|²) − 2λ₁; computed from the pairs themselves it is the same. scipy reports its root, the RSSD; the RMSD divides by Σwᵢ first.",
        "s_1 = \\tfrac{\\lambda_1 + \\lambda_2}{2},\\ s_2 = \\tfrac{\\lambda_1 + \\lambda_3}{2},\\ s_3 = \\tfrac{\\lambda_1 + \\lambda_4}{2},\\quad \\text{RSSD} = \\sqrt{\\sum_i w_i \\left(|a_i|^2 + |b_i|^2\\right) - 2\\lambda_1}",
        crate::formula!(
            "s = (#),\\quad \\sum_i w_i \\lVert a_i - R\\,b_i \\rVert^2 = #,\\quad \\text{RSSD} = #,\\quad \\text{RMSD} = #",
            b.list_sep(&al.s, ",\\ "),
            b.num(direct),
            b.num(al.ssd.sqrt()),
            b.num((al.ssd / total).sqrt())
        ),
        vec![b.scalar("\\text{RSSD}", al.ssd.sqrt()).keyed("rssd")],
    );
    match al.sensitivity {
        Some(m) => b.step(
            "The sensitivity matrix",
            "How much the estimate moves when the aᵢ are measured with small errors: it is proportional to the covariance of the error as a small rotation vector of frame A (scipy's return_sensitivity; multiply by the variance of the measurements to get the covariance). It grows as the eigengaps shrink: ζ = (s₁ + s₂)(s₂ + s₃)(s₃ + s₁) = (λ₁ − λ₂)(λ₁ − λ₃)(λ₁ − λ₄)/8.",
            "\\text{sensitivity} = \\frac{\\operatorname{mean}(w)}{\\zeta}\\left(\\kappa I + B B^{T}\\right),\\quad \\zeta = (s_1 + s_2)(s_2 + s_3)(s_3 + s_1),\\quad \\kappa = s_1 s_2 + s_2 s_3 + s_3 s_1",
            crate::formula!(
                "\\zeta = #,\\quad \\kappa = #,\\quad \\text{sensitivity} = #",
                b.num((al.values[0] - al.values[1]) * (al.values[0] - al.values[2]) * (al.values[0] - al.values[3]) / 8.0),
                b.num(al.s[0] * al.s[1] + al.s[1] * al.s[2] + al.s[2] * al.s[0]),
                b.mat3(&m)
            ),
            vec![b.matrix3("\\text{sensitivity}", &m).keyed("sensitivity")],
        ),
        None => b.warning("ζ = 0, so the sensitivity is not defined: the pairs do not fix the rotation in every direction."),
    }
    b.result("align", b.quat("q", al.q));
    b.result("rotation", b.matrix3("R", &quat_to_rows_general(al.q)));
    b.result("rssd", b.scalar("\\text{RSSD}", al.ssd.sqrt()));
    if let Some(m) = al.sensitivity {
        b.result("sensitivity", b.matrix3("\\text{sensitivity}", &m));
    }
    Ok(())
}

/// â, b̂ and |a|, |b| of a pair, the lengths found without underflow or overflow (1e-170 vectors
/// have directions); None where either vector is zero or not finite.
fn directions(a: DVec3, b: DVec3) -> Option<(DVec3, DVec3, f64, f64)> {
    let length = |v: DVec3| crate::base::matrix::length(&v.to_array());
    let (la, lb) = (length(a), length(b));
    (la > 0.0 && lb > 0.0 && la.is_finite() && lb.is_finite()).then(|| (a / la, b / lb, la, lb))
}

/// scipy's infinite weight: pair `p` (the primary vector) is matched exactly by the shortest
/// rotation of b̂ₚ onto âₚ, then the turn φ about âₚ that best fits the other pairs is added
/// (the "align-constrain" algorithm): with cᵢ = R₁bᵢ, φ = atan2(Σwᵢ(cᵢ × aᵢ)·âₚ,
/// Σwᵢ(cᵢ·aᵢ − (cᵢ·âₚ)(aᵢ·âₚ))). The RSSD counts the other pairs only.
fn primary(
    b: &mut Builder,
    s: &Settings,
    av: &[DVec3],
    bv: &[DVec3],
    w: &[f64],
    p: usize,
) -> Result<(), FieldError> {
    let Some((ap, bp, _, _)) = directions(av[p], bv[p]) else {
        return Err(FieldError::new(
            "a",
            crate::say!(
                "The primary pair (row {0}) has a zero vector, so it has no direction to match",
                p + 1
            ),
        ));
    };
    let (q1, axis1, theta1) = vector_onto_vector(bp, ap);
    let r1 = crate::rotations::conversions::quat_to_matrix(q1);
    let (mut sin_sum, mut cos_sum) = (0.0, 0.0);
    for (i, (ai, bi)) in av.iter().zip(bv).enumerate() {
        if i == p {
            continue;
        }
        let c = r1.transform_vector3(*bi);
        sin_sum += w[i] * c.cross(*ai).dot(ap);
        cos_sum += w[i] * (c.dot(*ai) - c.dot(ap) * ai.dot(ap));
    }
    let phi = sin_sum.atan2(cos_sum);
    let q2 = crate::rotations::conversions::axis_angle_to_quat(ap, phi);
    let q = canonical(quaternion::hamilton(q2, q1));
    let r = crate::rotations::conversions::quat_to_matrix(q);
    let ssd: f64 = av
        .iter()
        .zip(bv)
        .zip(w)
        .enumerate()
        .filter(|(i, _)| *i != p)
        .map(|(_, ((ai, bi), &wi))| wi * (*ai - r.transform_vector3(*bi)).length_squared())
        .sum();
    let rssd = ssd.sqrt();
    b.step(
        "The primary pair: matched exactly",
        crate::say!("Pair {0} has an infinite weight, so it is matched exactly, as scipy does: first the shortest rotation R₁ of b̂ₚ onto âₚ, about b̂ₚ × âₚ.", p + 1),
        "\\mathbf{n}_1 = \\frac{\\hat b_p \\times \\hat a_p}{|\\hat b_p \\times \\hat a_p|},\\quad \\theta_1 = \\operatorname{atan2}(|\\hat b_p \\times \\hat a_p|,\\ \\hat b_p \\cdot \\hat a_p)",
        crate::formula!(
            "\\mathbf{n}_1 = #,\\quad \\theta_1 = #,\\quad q_1 = #",
            b.column(&axis1.to_array()),
            s.typed_angle(s.unit.from_radians(theta1)),
            b.quat_vec(q1)
        ),
        vec![b.quat("q_1", q1).keyed("q_1")],
    );
    b.step(
        "The turn about âₚ that fits the other pairs",
        "R₁ keeps the primary pair matched whatever turn φ about âₚ follows it; the φ that brings the other pairs cᵢ = R₁bᵢ closest to their aᵢ weighs their components in the plane ⟂ âₚ (the align-constrain algorithm). Then q = q₂·q₁: R₁ first.",
        "\\varphi = \\operatorname{atan2}\\left(\\sum_{i \\ne p} w_i (c_i \\times a_i) \\cdot \\hat a_p,\\ \\sum_{i \\ne p} w_i \\left(c_i \\cdot a_i - (c_i \\cdot \\hat a_p)(a_i \\cdot \\hat a_p)\\right)\\right),\\quad q = q_2\\,q_1",
        crate::formula!(
            "\\varphi = #,\\quad q_2 = #,\\quad q = #,\\quad \\text{RSSD} = #",
            s.typed_angle(s.unit.from_radians(phi)),
            b.quat_vec(q2),
            b.quat_vec(q),
            b.num(rssd)
        ),
        vec![b.quat("q", q).keyed("q"), b.scalar("\\text{RSSD}", rssd).keyed("rssd")],
    );
    if sin_sum == 0.0 && cos_sum == 0.0 {
        b.warning("The other pairs lie along the primary vector (or weigh 0), so the turn about it is not fixed: φ = 0 is taken.");
    }
    b.result("align", b.quat("q", q));
    b.result("rotation", b.matrix3("R", &quat_to_rows_general(q)));
    b.result("rssd", b.scalar("\\text{RSSD}", rssd));
    Ok(())
}

/// Exercises: 1 the rotation about a coordinate axis that turns x and y onto the given aᵢ; 2
/// three pairs of whole vectors; 3 the columns of a rotation about a direction of whole length
/// such as (1, 2, 2), turned from x, y and z. The answer is the turn's quaternion from the table
/// (canonical, w > 0); the aᵢ are R bᵢ written out exactly.
pub fn practice(level: u8, dice: &mut crate::practice::Dice) -> crate::practice::Practice {
    use crate::practice::{about, rows_text, turn, whole_direction, Angle, Practice, State};
    let (u, degrees) = match level {
        3 => {
            let (v, n) = whole_direction(dice);
            (v.map(|x| x / n), dice.pick(&[90, -90]))
        }
        _ => {
            let a = dice.coordinate_axis(false);
            (a, dice.pick(&[60, 90, 120, -60, -90, -120]))
        }
    };
    let (c, s) = Angle(degrees).cos_sin();
    let r = about(u, c, s);
    let b: Vec<[f64; 3]> = match level {
        1 => vec![[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        2 => loop {
            let v: Vec<[f64; 3]> = (0..3)
                .map(|_| dice.ints3(-2, 2).map(|k| k as f64))
                .collect();
            let (p, q) = (DVec3::from_array(v[0]), DVec3::from_array(v[1]));
            if p.cross(q).length() > 0.5 {
                break v;
            }
        },
        _ => vec![[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
    };
    let a: Vec<Vec<f64>> = b
        .iter()
        .map(|v| {
            r.transform_vector3(DVec3::from_array(*v))
                .to_array()
                .to_vec()
        })
        .collect();
    let bs: Vec<Vec<f64>> = b.iter().map(|v| v.to_vec()).collect();
    let mut q = turn(u, degrees);
    if q[3] < 0.0 {
        q = q.map(|x| -x);
    }
    Practice::rows("align", State::editor(vec![
            ("a", State::text(rows_text(&a))),
            ("b", State::text(rows_text(&bs))),
            ("weights", State::text("")),
        ]), crate::say!("Write the unit quaternion q (w ≥ 0) of the rotation R with aᵢ = R bᵢ, for the pairs a = {0} and b = {1}.", rows_text(&a).replace('\n', "; "), rows_text(&bs).replace('\n', "; ")), vec![q.to_vec()])
}
