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

/// 16 numbers, row by row, as a matrix; refuses any other count and non-finite entries.
pub fn rows_from_slice(m: &[f64]) -> Result<Rows4, crate::FieldError> {
    if m.len() != 16 || m.iter().any(|e| !e.is_finite()) {
        return Err(crate::FieldError::new(
            "m",
            "The matrix must be 16 finite numbers, row by row",
        ));
    }
    let mut r = [[0.0; 4]; 4];
    for (k, e) in m.iter().enumerate() {
        r[k / 4][k % 4] = *e;
    }
    Ok(r)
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
