//! Display vs storage, in ONE place: glam stores a `DMat4` column-major (`m.x_axis` is the first
//! column); everything the core shows or serialises is row by row, as on paper (`rows[i][j]` is
//! row `i`, column `j`). [`rows`] and [`from_rows`] are the only conversions, and they are tested
//! against the lecture's written-out matrices.

use glam::{DMat4, DVec4};

/// A 4×4 matrix row by row: `rows[i][j]` is row `i`, column `j`.
pub type Rows4 = [[f64; 4]; 4];

/// A 3×3 matrix row by row.
pub type Rows3 = [[f64; 3]; 3];

/// The rows of the upper-left 3×3 block of `m`.
pub fn rows3(m: &DMat4) -> Rows3 {
    let r = rows(m);
    [
        [r[0][0], r[0][1], r[0][2]],
        [r[1][0], r[1][1], r[1][2]],
        [r[2][0], r[2][1], r[2][2]],
    ]
}

/// The 4×4 matrix with `r` as its upper-left block and no translation.
pub fn from_rows3(r: &Rows3) -> DMat4 {
    from_rows(&[
        [r[0][0], r[0][1], r[0][2], 0.0],
        [r[1][0], r[1][1], r[1][2], 0.0],
        [r[2][0], r[2][1], r[2][2], 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// The rows of `m`, as written on paper.
pub fn rows(m: &DMat4) -> Rows4 {
    [
        m.row(0).to_array(),
        m.row(1).to_array(),
        m.row(2).to_array(),
        m.row(3).to_array(),
    ]
}

/// The matrix whose rows (as written on paper) are `r`.
pub fn from_rows(r: &Rows4) -> DMat4 {
    DMat4::from_cols(
        DVec4::new(r[0][0], r[1][0], r[2][0], r[3][0]),
        DVec4::new(r[0][1], r[1][1], r[2][1], r[3][1]),
        DVec4::new(r[0][2], r[1][2], r[2][2], r[3][2]),
        DVec4::new(r[0][3], r[1][3], r[2][3], r[3][3]),
    )
}

/// The length of a vector of any size, without overflow or underflow (scaled by its largest
/// entry first): 0 only for the zero vector.
pub fn length(v: &[f64]) -> f64 {
    let big = v.iter().fold(0.0_f64, |w, e| w.max(e.abs()));
    if big == 0.0 || !big.is_finite() {
        return big;
    }
    big * v.iter().map(|e| (e / big) * (e / big)).sum::<f64>().sqrt()
}

/// `m` as D·N: N its rows divided by their lengths, D the diagonal of those lengths (`d`). Then
/// det M = det N · ∏ dᵢ with |det N| ≤ 1 (Hadamard's bound), so |det N| says how near to
/// singular M is whatever its scale, and M⁻¹ = N⁻¹·D⁻¹ is found without forming det M (which
/// overflows for 1e200·I and underflows for 1e-110·I). A zero row leaves N's row zero.
#[inline(never)]
pub fn equilibrated(m: &DMat4) -> (DMat4, [f64; 4]) {
    let r = rows(m);
    let d = r.map(|row| length(&row));
    let n = std::array::from_fn(|i| r[i].map(|e| if d[i] > 0.0 { e / d[i] } else { e }));
    (from_rows(&n), d)
}

/// A matrix is treated as singular when |det M| is below this fraction of the Hadamard bound
/// (the product of its row lengths, the largest |det| rows of those lengths can have).
pub const SINGULAR_RATIO: f64 = 1e-12;

/// Whether `m` is singular in the relative sense of [`SINGULAR_RATIO`]: |det N| of its
/// equilibrated form (rows of length 1, [`equilibrated`]), so that the verdict does not depend
/// on the scale: 1e200·I, 1e-110·I and diag(1, 1, 1e-20) are regular, a row that nearly lies in
/// the plane of the others is not, whatever the size of det M.
#[inline(never)]
pub fn is_singular(m: &DMat4) -> bool {
    let (n, d) = equilibrated(m);
    let det = n.determinant();
    !(det.is_finite() && d.iter().all(|x| x.is_finite() && *x > 0.0)) || det.abs() <= SINGULAR_RATIO
}

/// The largest entry-wise difference of two matrices (a check shown in steps).
pub fn max_abs_difference(a: &Rows4, b: &Rows4) -> f64 {
    let mut worst = 0.0_f64;
    for i in 0..4 {
        for j in 0..4 {
            worst = worst.max((a[i][j] - b[i][j]).abs());
        }
    }
    worst
}

/// The eigenvalues and unit eigenvectors of a symmetric 4×4 matrix (Jacobi's method: plane
/// rotations that zero one off-diagonal entry at a time until none is left), the largest first;
/// `vectors[k]` belongs to `values[k]`. Every rotation is orthogonal, so the vectors are
/// orthonormal to rounding and the values are accurate to ε·‖A‖ whatever the eigengap.
pub fn symmetric_eigen(a: &Rows4) -> ([f64; 4], [[f64; 4]; 4]) {
    let mut a = *a;
    // v's columns gather the rotations: A = V·diag(λ)·Vᵀ at the end.
    let mut v = [[0.0; 4]; 4];
    for (i, row) in v.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    // Quadratic convergence: a 4×4 takes five or six sweeps; the cap only bounds the loop.
    for _sweep in 0..64 {
        let off: f64 = (0..4)
            .flat_map(|p| (p + 1..4).map(move |q| (p, q)))
            .map(|(p, q)| a[p][q].abs())
            .fold(0.0, f64::max);
        if off == 0.0 {
            break;
        }
        for p in 0..4 {
            for q in p + 1..4 {
                let apq = a[p][q];
                if apq == 0.0 {
                    continue;
                }
                // Below rounding of both diagonal entries the entry changes nothing: drop it.
                if apq.abs() <= f64::EPSILON * 1e-3 * (a[p][p].abs() + a[q][q].abs()) {
                    a[p][q] = 0.0;
                    a[q][p] = 0.0;
                    continue;
                }
                // t = tan φ, the smaller root of t² + 2θt − 1 = 0 (|φ| ≤ 45°, the stable choice).
                let theta = (a[q][q] - a[p][p]) / (2.0 * apq);
                let t = if theta.abs() > 1e150 {
                    0.5 / theta
                } else {
                    theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt())
                };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for row in a.iter_mut() {
                    let (kp, kq) = (row[p], row[q]);
                    row[p] = c * kp - s * kq;
                    row[q] = s * kp + c * kq;
                }
                for k in 0..4 {
                    let (pk, qk) = (a[p][k], a[q][k]);
                    a[p][k] = c * pk - s * qk;
                    a[q][k] = s * pk + c * qk;
                }
                a[p][q] = 0.0;
                a[q][p] = 0.0;
                for row in v.iter_mut() {
                    let (kp, kq) = (row[p], row[q]);
                    row[p] = c * kp - s * kq;
                    row[q] = s * kp + c * kq;
                }
            }
        }
    }
    let mut order = [0, 1, 2, 3];
    order.sort_by(|&i, &j| a[j][j].total_cmp(&a[i][i]));
    (
        order.map(|k| a[k][k]),
        order.map(|k| [v[0][k], v[1][k], v[2][k], v[3][k]]),
    )
}
