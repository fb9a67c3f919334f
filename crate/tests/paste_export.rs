//! Pasting matrices in every common format, exporting them in every format, and round trips.
mod support;

use support::*;
use xform3d::base::units::AngleUnit;
use xform3d::export::{euler_snippets, grid, quaternion_snippets, Format, Numbers};
use xform3d::rotations::euler::Sequence;
use xform3d::text::paste::{parse, Detected};

const M: [[f64; 3]; 2] = [[1.0, -2.5, 0.0], [3.0, 4.0, 0.125]];

fn rows() -> Vec<Vec<f64>> {
    M.iter().map(|r| r.to_vec()).collect()
}

test_everywhere! {
    fn every_input_format_is_detected() {
        let h = 3f64.sqrt() / 2.0;
        let cases: [(&str, Detected, Vec<Vec<f64>>); 15] = [
            ("1 -2.5 0\n3 4 0.125", Detected::Plain, rows()),
            ("1, -2.5, 0; 3, 4, 0.125", Detected::Plain, rows()),
            ("1\t-2.5\t0\n3\t4\t0.125", Detected::Plain, rows()),
            ("[[1, -2.5, 0], [3, 4, 0.125]]", Detected::Nested, rows()),
            ("np.array([[1, -2.5, 0],\n [3, 4, 0.125]])", Detected::Numpy, rows()),
            // NumPy's print (no commas), its repr, sympy, PyTorch.
            ("[[ 1.  -2.5   0.   ]\n [ 3.   4.    0.125]]", Detected::Numpy, rows()),
            ("array([[ 1.   , -2.5  ,  0.   ],\n       [ 3.   ,  4.   ,  0.125]])", Detected::Numpy, rows()),
            ("Matrix([\n[1, -5/2, 0],\n[3, 4, 1/8]])", Detected::Sympy, rows()),
            ("tensor([[ 1.0000, -2.5000,  0.0000],\n        [ 3.0000,  4.0000,  0.1250]], dtype=torch.float64)", Detected::Torch, rows()),
            ("[1 -2.5 0; 3 4 0.125]", Detected::Matlab, rows()),
            ("{{1, -2.5, 0}, {3, 4, 0.125}}", Detected::Mathematica, rows()),
            ("\\begin{bmatrix} 1 & -2.5 & 0 \\\\ 3 & 4 & 0.125 \\end{bmatrix}", Detected::Latex, rows()),
            ("\\begin{array}{ccc} 1 & -2.5 & 0 \\\\ 3 & 4 & 0.125 \\end{array}", Detected::Latex, rows()),
            ("| a | b | c |\n|---|---|---|\n| 1 | -2.5 | 0 |\n| 3 | 4 | 0.125 |", Detected::Markdown, rows()),
            ("\\begin{pmatrix} \\frac{\\sqrt{3}}{2} & -\\frac{1}{2} \\\\ \\sin 30^\\circ & \\cos(\\pi/6\\,\\text{rad}) \\end{pmatrix}", Detected::Latex, vec![vec![h, -0.5], vec![0.5, h]]),
        ];
        for (text, format, want) in cases {
            let p = parse(text, AngleUnit::Deg).unwrap_or_else(|e| panic!("{text}: {}", e.message));
            assert_eq!(p.format, format, "{text}");
            assert_eq!(p.rows.len(), want.len(), "{text}");
            for (a, b) in p.rows.iter().zip(&want) {
                assert_slice_close(a, b, 2.0 * EPS, text);
            }
        }
        // Entries may be expressions; a vector is one row.
        assert_eq!(parse("[1, sqrt(4), 2^3]", AngleUnit::Deg).unwrap().rows, vec![vec![1.0, 2.0, 8.0]]);
    }
}

test_everywhere! {
    fn bad_pastes_say_what_and_where() {
        let e = |t: &str| parse(t, AngleUnit::Deg).unwrap_err().message;
        assert!(e("").contains("empty"));
        assert!(e("1 2 3\n4 5").contains("Row 2 has 2 entries but row 1 has 3"));
        assert!(e("[[1, 2], [3, 4]").contains("not well formed"));
        assert!(e("1 2\n3 x").contains("row 2, column 2"));
        assert!(e(&"1 ".repeat(4097)).contains("at most 4096"));
        assert!(e(&"1".repeat(10_000_000)).contains("at most 200000"));
        assert!(e("\\begin{bmatrix} 1 & 2").contains("\\end"));
        assert!(e("{{1, 2}, {3, 4}").contains("not well formed"));
    }
}

test_everywhere! {
    fn every_output_format_reads_back() {
        let r = vec![vec![0.1 + 0.2, -1.0 / 3.0, 5.55e-17], vec![2.5e-9, 123456.789, -0.0]];
        for f in Format::ALL {
            let text = grid(&r, f, Numbers::Full, 6);
            let back = parse(&text, AngleUnit::Deg).unwrap_or_else(|e| panic!("{f:?}: {text}\n{}", e.message));
            // Full precision: a round trip within 4 ulps (rounding noise such as 0.1 + 0.2 =
            // 0.30000000000000004 is written 0.3), noise near integers (5.55e-17) as the
            // integer, and −0 as 0.
            let want = [[0.3, -1.0 / 3.0, 0.0], [2.5e-9, 123456.789, 0.0]];
            for i in 0..2 {
                for j in 0..3 {
                    let (a, w) = (back.rows[i][j], want[i][j]);
                    assert!((a - w).abs() <= 4.0 * EPS * w.abs(), "{f:?}: {text}");
                }
            }
            assert_eq!(back.rows[0][1], -1.0 / 3.0, "{f:?}: a value far from short decimals reads back exactly");
        }
    }
}

test_everywhere! {
    fn scipy_as_quat_and_numpy_print_vectors_are_read() {
        for (text, format) in [
            ("array([0.        , 0.        , 0.38268343, 0.92387953])", Detected::Numpy),
            ("[0.         0.         0.38268343 0.92387953]", Detected::Matlab),
        ] {
            let p = parse(text, AngleUnit::Deg).unwrap_or_else(|e| panic!("{text}: {}", e.message));
            assert_eq!(p.format, format, "{text}");
            assert_eq!(p.rows, vec![vec![0.0, 0.0, 0.38268343, 0.92387953]], "{text}");
        }
        // The cells come back as the expressions typed, for filling a grid.
        let p = parse("Matrix([[sqrt(3)/2, -1/2], [1/2, sqrt(3)/2]])", AngleUnit::Deg).unwrap();
        assert_eq!(p.cells, vec![vec!["sqrt(3)/2", "-1/2"], vec!["1/2", "sqrt(3)/2"]]);
        // A rejected paste names the format it tried and the place.
        let e = parse("[[1 2 3] [4 5]]", AngleUnit::Deg).unwrap_err().message;
        assert!(e.contains("Row 2") && e.contains("NumPy"), "{e}");
        let e = parse("tensor([[1, 2], [3, x]])", AngleUnit::Deg).unwrap_err().message;
        assert!(e.contains("row 2, column 2") && e.contains("PyTorch"), "{e}");
        let e = parse("[[1, 2], [3, 4]", AngleUnit::Deg).unwrap_err().message;
        assert!(e.contains("never closed") && e.contains("character 1"), "{e}");
    }
}

test_everywhere! {
    fn output_formats_look_right() {
        let r = vec![vec![0.5, 3f64.sqrt() / 2.0], vec![-(3f64.sqrt()) / 2.0, 0.5]];
        assert_eq!(grid(&r, Format::LatexBmatrix, Numbers::Exact, 6), "\\begin{bmatrix} \\frac{1}{2} & \\frac{\\sqrt{3}}{2} \\\\ -\\frac{\\sqrt{3}}{2} & \\frac{1}{2} \\end{bmatrix}");
        assert_eq!(grid(&r, Format::Plain, Numbers::Exact, 6), "  1/2   √3/2\n-√3/2    1/2");
        assert_eq!(grid(&r, Format::Matlab, Numbers::Rounded, 4), "[0.5 0.866; -0.866 0.5]");
        assert_eq!(grid(&r, Format::Mathematica, Numbers::Rounded, 3), "{{0.5, 0.866}, {-0.866, 0.5}}");
        assert_eq!(grid(&r, Format::Markdown, Numbers::Rounded, 3), "| c1 | c2 |\n|---:|---:|\n| 0.5 | 0.866 |\n| -0.866 | 0.5 |");
        assert_eq!(grid(&r, Format::Csv, Numbers::Rounded, 3), "0.5,0.866\n-0.866,0.5");
        // Exact forms never reach code formats; their decimals follow the Decimals setting.
        assert!(grid(&r, Format::Numpy, Numbers::Exact, 6).starts_with("np.array([[0.5, 0.866025]"));
        assert!(grid(&r, Format::Numpy, Numbers::Full, 6).starts_with("np.array([[0.5, 0.8660254037844386]"));
        // A scalar is a number, not a 1×1 matrix.
        assert_eq!(grid(&[vec![0.25]], Format::LatexBmatrix, Numbers::Exact, 6), "\\frac{1}{4}");
        assert_eq!(grid(&[vec![-2.0]], Format::Json, Numbers::Full, 6), "-2");
        // An exact form with a sum is written without spaces in plain text, so it pastes back,
        // and with ASCII minus signs, as every plain copy.
        let sum = vec![vec![(3.0 * 2f64.sqrt() - 2.0) / 8.0, 1.0], vec![0.0, 2.0]];
        assert_eq!(grid(&sum, Format::Plain, Numbers::Exact, 6), "(3√2-2)/8          1\n        0          2");
        let exact_back = parse(&grid(&r, Format::Plain, Numbers::Exact, 6), AngleUnit::Deg).unwrap();
        assert_slice_close(&exact_back.rows[1], &r[1], 2.0 * EPS, "exact text reads back");
    }
}

test_everywhere! {
    fn snippets_map_the_conventions() {
        let s = euler_snippets(Sequence::LECTURE, [30.0, 45.0, 60.0]);
        assert!(s.scipy.contains("Rotation.from_euler('ZYX', [30, 45, 60], degrees=True)"));
        assert!(s.glam.contains("EulerRot::ZYX"));
        // three.js: order 'ZYX' with the angles by axis: x = 60°, y = 45°, z = 30°.
        assert!(s.threejs.contains("new THREE.Euler(THREE.MathUtils.degToRad(60), THREE.MathUtils.degToRad(45), THREE.MathUtils.degToRad(30), 'ZYX')"), "{}", s.threejs);
        let ex = euler_snippets(Sequence::parse("s", "xyz").unwrap(), [60.0, 45.0, 30.0]);
        assert!(ex.threejs.contains("'ZYX'"), "extrinsic xyz is three.js 'ZYX'");
        assert!(euler_snippets(Sequence::parse("s", "ZXZ").unwrap(), [1.0, 2.0, 3.0]).threejs.contains("no proper-Euler order"));
        let q = quaternion_snippets([0.0, 0.0, 0.5, 0.8660254037844386]).unwrap();
        assert!(q.scipy.contains("from_quat([0, 0, 0.5, 0.8660254037844386])"));
        assert!(q.glam.contains("DQuat::from_xyzw(0, 0, 0.5, 0.8660254037844386)"));
        // scipy refuses the zero quaternion (its norm is 0): no snippet is written for it; a
        // tiny one is a rotation (each library normalises it).
        let e = quaternion_snippets([0.0; 4]).unwrap_err();
        assert_eq!(e.field, "quaternion");
        assert!(e.to_string().contains("norm 0"), "{e}");
        assert!(quaternion_snippets([0.0, 0.0, 0.0, 1e-300]).is_ok());
    }
}
