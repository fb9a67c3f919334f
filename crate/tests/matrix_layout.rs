//! The one display/storage conversion (rows as on paper vs glam's columns).
mod support;

use glam::{DMat4, DVec3};
use xform3d::base::matrix::{from_rows, rows};

test_everywhere! {
    fn translation_column_is_the_last_column_on_paper() {
        // The lecture's T has dx, dy, dz in the last column.
        let r = rows(&DMat4::from_translation(DVec3::new(4.0, 5.0, 6.0)));
        assert_eq!(r[0], [1.0, 0.0, 0.0, 4.0]);
        assert_eq!(r[1], [0.0, 1.0, 0.0, 5.0]);
        assert_eq!(r[2], [0.0, 0.0, 1.0, 6.0]);
        assert_eq!(r[3], [0.0, 0.0, 0.0, 1.0]);
    }
}

test_everywhere! {
    fn rows_and_from_rows_are_inverse() {
        let r = [[1.0, 2.0, 3.0, 4.0], [5.0, 6.0, 7.0, 8.0], [9.0, 10.0, 11.0, 12.0], [13.0, 14.0, 15.0, 16.0]];
        assert_eq!(rows(&from_rows(&r)), r);
        // Row 0, column 1 on paper is glam's column 1 (y_axis), component x.
        assert_eq!(from_rows(&r).y_axis.x, 2.0);
    }
}

test_everywhere! {
    fn latex_matrix_is_row_by_row() {
        let cell = |c: &'static str| xform3d::steps::math::Node::from(c);
        let s = xform3d::steps::math::Node::matrix(vec![vec![cell("a"), cell("b")], vec![cell("c"), cell("d")]]).latex();
        assert_eq!(s, "\\begin{bmatrix} a & b \\\\ c & d \\end{bmatrix}");
    }
}
