//! Copying results out: every matrix, vector and quaternion as LaTeX (bmatrix or pmatrix, exact
//! or decimal), plain text, a Markdown table, NumPy, MATLAB, Mathematica, CSV or JSON, and code
//! that reproduces a rotation in scipy, glam and three.js with the conventions mapped.
//!
//! Decimal exports carry 17 significant digits (every f64 reads back exactly) unless the caller
//! asks for the display precision; exact exports use the forms of [`crate::base::exact`].

use crate::base::format;
use crate::rotations::euler::Sequence;

/// The formats a value can be copied in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    LatexBmatrix,
    LatexPmatrix,
    Plain,
    Markdown,
    Numpy,
    Matlab,
    Mathematica,
    Csv,
    Json,
}

crate::json_names!(Format {
    "latex_bmatrix" => Format::LatexBmatrix,
    "latex_pmatrix" => Format::LatexPmatrix,
    "plain" => Format::Plain,
    "markdown" => Format::Markdown,
    "numpy" => Format::Numpy,
    "matlab" => Format::Matlab,
    "mathematica" => Format::Mathematica,
    "csv" => Format::Csv,
    "json" => Format::Json,
});

impl Format {
    pub const ALL: [Format; 9] = [
        Format::LatexBmatrix,
        Format::LatexPmatrix,
        Format::Plain,
        Format::Markdown,
        Format::Numpy,
        Format::Matlab,
        Format::Mathematica,
        Format::Csv,
        Format::Json,
    ];
}

/// How the numbers are written.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Numbers {
    /// Round-trip decimals (17 significant digits, noise below 1e-12 as 0, −0 as 0).
    #[default]
    Full,
    /// The display precision.
    Rounded,
    /// Exact forms where there are some (LaTeX, plain text and Markdown; code formats stay
    /// decimal); other entries at the display precision, as [`Numbers::Rounded`].
    Exact,
}

crate::json_names!(Numbers { "full" => Numbers::Full, "rounded" => Numbers::Rounded, "exact" => Numbers::Exact });

/// A number for export. Noise (within 1e-12 of an integer) is written as that integer, so
/// 6.1e-17 never ends up in homework.
fn num(x: f64, numbers: Numbers, precision: u32, code: bool, latex: bool) -> String {
    if numbers == Numbers::Exact && !code {
        // The exact value computed in the request just answered, else one recognised.
        let shown = format::Display {
            precision,
            exact: true,
        };
        if let Some(e) = shown.exact_form(x) {
            // Plain text separates entries by spaces: a form such as (3√2 − 2)/8 is written
            // without them, so that it pastes back as one entry.
            return if latex {
                e.latex
            } else {
                e.text.replace(' ', "").replace('−', "-")
            };
        }
    }
    let nearest = x.round();
    if (x - nearest).abs() <= format::INTEGER_TOLERANCE && nearest.abs() < 1e15 {
        return format!("{}", nearest + 0.0);
    }
    match numbers {
        Numbers::Rounded | Numbers::Exact => format::number(x, precision),
        Numbers::Full => short_decimal(x),
    }
}

/// Rust's shortest round-trip decimal, except that a value within 4 ulps of a decimal with at
/// most 12 digits after the point is written as that decimal: sin 30° in f64 is
/// 0.49999999999999994, one ulp from 0.5, and is exported as 0.5 (rounding noise, as 6e-17 is).
fn short_decimal(x: f64) -> String {
    let tol = 4.0 * f64::EPSILON * x.abs();
    for k in 1..=12 {
        let p = 10f64.powi(k);
        let y = (x * p).round() / p;
        if (y - x).abs() <= tol {
            return format!("{}", y + 0.0);
        }
    }
    format!("{x}")
}

/// Writes `rows` (a matrix; a vector is one column, given as n rows of 1) in `format`; a scalar
/// (one row of one) is written as a number, not as a 1×1 matrix.
pub fn grid(rows: &[Vec<f64>], format: Format, numbers: Numbers, precision: u32) -> String {
    let code = matches!(
        format,
        Format::Numpy | Format::Matlab | Format::Mathematica | Format::Csv | Format::Json
    );
    let latex = matches!(format, Format::LatexBmatrix | Format::LatexPmatrix);
    let cells: Vec<Vec<String>> = rows
        .iter()
        .map(|r| {
            r.iter()
                .map(|&x| num(x, numbers, precision, code, latex))
                .collect()
        })
        .collect();
    if let [row] = &cells[..] {
        if let [one] = &row[..] {
            return one.clone();
        }
    }
    let join = |sep: &str, open: &str, close: &str, row_sep: &str| {
        cells
            .iter()
            .map(|r| format!("{open}{}{close}", r.join(sep)))
            .collect::<Vec<_>>()
            .join(row_sep)
    };
    match format {
        Format::LatexBmatrix => format!(
            "\\begin{{bmatrix}} {} \\end{{bmatrix}}",
            join(" & ", "", "", " \\\\ ")
        ),
        Format::LatexPmatrix => format!(
            "\\begin{{pmatrix}} {} \\end{{pmatrix}}",
            join(" & ", "", "", " \\\\ ")
        ),
        Format::Plain => {
            let width = cells
                .iter()
                .flatten()
                .map(|c| c.chars().count())
                .max()
                .unwrap_or(1);
            cells
                .iter()
                .map(|r| {
                    r.iter()
                        .map(|c| format!("{c:>width$}"))
                        .collect::<Vec<_>>()
                        .join("  ")
                })
                .collect::<Vec<_>>()
                .join("\n")
        }
        Format::Markdown => {
            let n = cells.first().map_or(0, Vec::len);
            let header = format!(
                "|{}|",
                (1..=n)
                    .map(|j| format!(" c{j} "))
                    .collect::<Vec<_>>()
                    .join("|")
            );
            let rule = format!("|{}|", vec!["---:"; n].join("|"));
            let body = join(" | ", "| ", " |", "\n");
            format!("{header}\n{rule}\n{body}")
        }
        Format::Numpy => format!("np.array([{}])", join(", ", "[", "]", ", ")),
        Format::Matlab => format!("[{}]", join(" ", "", "", "; ")),
        Format::Mathematica => format!("{{{}}}", join(", ", "{", "}", ", ")),
        Format::Csv => join(",", "", "", "\n"),
        Format::Json => format!("[{}]", join(", ", "[", "]", ", ")),
    }
}

/// Code that reproduces a rotation given as a unit quaternion (x, y, z, w), and, when it came
/// from Euler angles, the same rotation from those angles in each library's convention.
#[derive(Clone, Debug)]
pub struct Snippets {
    pub scipy: String,
    pub glam: String,
    pub threejs: String,
}

impl crate::base::json::ToJson for Snippets {
    fn write_json(&self, out: &mut String) {
        crate::base::json::object(out)
            .field("scipy", &self.scipy)
            .field("glam", &self.glam)
            .field("threejs", &self.threejs)
            .end();
    }
}

fn r(x: f64) -> String {
    num(x, Numbers::Full, 17, true, false)
}

/// Snippets from a quaternion (any non-zero one: each library normalises it).
///
/// # Errors
/// The zero quaternion, which is no rotation (scipy's `from_quat` refuses it).
pub fn quaternion_snippets(q: [f64; 4]) -> Result<Snippets, crate::FieldError> {
    if q.iter().all(|&c| c == 0.0) {
        return Err(crate::FieldError::new(
            "quaternion",
            "The quaternion [0, 0, 0, 0] has norm 0, so it is no rotation",
        ));
    }
    let [x, y, z, w] = q.map(r);
    Ok(Snippets {
        scipy: format!(
            "from scipy.spatial.transform import Rotation\nR = Rotation.from_quat([{x}, {y}, {z}, {w}])  # scalar last: x, y, z, w\nR.as_matrix()"
        ),
        glam: format!("use glam::{{DMat3, DQuat}};\nlet q = DQuat::from_xyzw({x}, {y}, {z}, {w});\nlet m = DMat3::from_quat(q);"),
        threejs: format!(
            "import * as THREE from 'three';\nconst q = new THREE.Quaternion({x}, {y}, {z}, {w}); // x, y, z, w\nconst m = new THREE.Matrix4().makeRotationFromQuaternion(q);"
        ),
    })
}

/// Snippets from Euler angles (degrees, in the order of the sequence's letters).
pub fn euler_snippets(seq: Sequence, degrees: [f64; 3]) -> Snippets {
    let name = seq.name();
    let [a, b, c] = degrees.map(r);
    let glam = format!(
        "use glam::{{DQuat, EulerRot}};\n// {name}: angles in the order of the letters, in radians\nlet q = DQuat::from_euler(EulerRot::{:?}, ({a}f64).to_radians(), ({b}f64).to_radians(), ({c}f64).to_radians());",
        seq.glam()
    );
    let threejs = match seq.threejs() {
        Some(order) => {
            // three.js takes the angles by axis (x, y, z), whatever the order.
            let mut by_axis = ["0".to_string(), "0".to_string(), "0".to_string()];
            for (k, axis) in seq.axes.iter().enumerate() {
                by_axis[axis.index()] = format!("THREE.MathUtils.degToRad({})", r(degrees[k]));
            }
            format!(
                "import * as THREE from 'three';\n// {name} is three.js order '{order}'; the angles go in by axis (x, y, z)\nconst e = new THREE.Euler({}, {}, {}, '{order}');\nconst q = new THREE.Quaternion().setFromEuler(e);",
                by_axis[0], by_axis[1], by_axis[2]
            )
        }
        None => format!(
            "// three.js has no proper-Euler order such as {name}: build the turns one by one\nimport * as THREE from 'three';\nconst ax = {{ x: new THREE.Vector3(1, 0, 0), y: new THREE.Vector3(0, 1, 0), z: new THREE.Vector3(0, 0, 1) }};\nconst q = {};",
            {
                let turns: Vec<String> = seq
                    .product_order()
                    .iter()
                    .map(|&(axis, k)| format!("new THREE.Quaternion().setFromAxisAngle(ax.{}, THREE.MathUtils.degToRad({}))", axis.letter(), r(degrees[k])))
                    .collect();
                let mut s = turns[0].clone();
                for t in &turns[1..] {
                    s = format!("{s}.multiply({t})");
                }
                s
            }
        ),
    };
    Snippets {
        scipy: format!(
            "from scipy.spatial.transform import Rotation\n# '{name}': uppercase = intrinsic, lowercase = extrinsic\nR = Rotation.from_euler('{name}', [{a}, {b}, {c}], degrees=True)\nR.as_matrix()"
        ),
        glam,
        threejs,
    }
}
