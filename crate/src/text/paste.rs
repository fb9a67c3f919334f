//! Reading pasted matrices and vectors in every common format, entries being expressions:
//!
//! * LaTeX `bmatrix`, `pmatrix`, `matrix`, `array` (rows `\\`, entries `&`; `\frac`, `\sqrt`,
//!   `\pi`, `^\circ`, `\cdot`, `\sin`… inside entries);
//! * a Markdown table (its header and `---` rule are skipped when not numeric);
//! * Mathematica `{{a, b}, {c, d}}`;
//! * NumPy / JSON nested lists `[[a, b], [c, d]]`, also inside `np.array(…)` or `array(…)`, and
//!   NumPy's `print` output without commas (`[[ 0. -1.  0.]  [ 1.  0.  0.] …]`);
//! * sympy `Matrix([[…], […]])` and PyTorch `tensor([[…]], dtype=…)`;
//! * MATLAB `[a b; c d]` or `[a, b; c, d]`;
//! * plain rows: one per line or separated by `;`, entries separated by commas, tabs or spaces.
//!
//! The detected format is reported back. The work is bounded: at most [`MAX_BYTES`] of text and
//! [`MAX_ENTRIES`] entries.
#![cfg_attr(not(feature = "paste"), allow(dead_code))]

use crate::base::json::{self, ToJson};
use crate::messages::sentence::Sentence;
use crate::say;

use crate::base::units::AngleUnit;
use crate::text::expression;

pub const MAX_BYTES: usize = 200_000;
pub const MAX_ENTRIES: usize = 4096;

/// The format a paste was read as; the page gets its name for the student (`NumPy array`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Detected {
    Latex,
    Markdown,
    Mathematica,
    Nested,
    Numpy,
    Sympy,
    Torch,
    Matlab,
    Plain,
}

impl Detected {
    pub fn name(self) -> &'static str {
        match self {
            Detected::Latex => "LaTeX matrix",
            Detected::Markdown => "Markdown table",
            Detected::Mathematica => "Mathematica list",
            Detected::Nested => "nested list (JSON, Python)",
            Detected::Numpy => "NumPy array",
            Detected::Sympy => "sympy Matrix",
            Detected::Torch => "PyTorch tensor",
            Detected::Matlab => "MATLAB matrix",
            Detected::Plain => "plain rows",
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Pasted {
    pub rows: Vec<Vec<f64>>,
    /// Each entry as an expression the fields read (`sqrt(3)/2`, `0.5`), for filling a grid.
    pub cells: Vec<Vec<String>>,
    pub format: Detected,
}

/// `{ rows, cells, format }`, the format by its name (`NumPy array`).
impl ToJson for Pasted {
    fn write_json(&self, out: &mut String) {
        json::object(out)
            .field("rows", &self.rows)
            .field("cells", &self.cells)
            .field("format", self.format.name())
            .end();
    }
}

impl Pasted {
    /// The numbers in reading order.
    pub fn flat(&self) -> Vec<f64> {
        self.rows.iter().flatten().copied().collect()
    }

    pub fn shape(&self) -> (usize, usize) {
        (self.rows.len(), self.rows.first().map_or(0, Vec::len))
    }
}

/// A LaTeX entry as an expression the reader understands.
fn latex_to_expression(s: &str) -> String {
    let mut t = s.to_string();
    for (from, to) in [
        ("\\left", ""),
        ("\\right", ""),
        ("\\cdot", "*"),
        ("\\times", "*"),
        ("\\pi", "pi"),
        ("^\\circ", "°"),
        ("^{\\circ}", "°"),
        ("\\text{rad}", " rad"),
        ("\\mathrm{rad}", " rad"),
        ("\\,", ""),
        ("\\;", ""),
        ("\\!", ""),
        ("\\dfrac", "\\frac"),
        ("\\tfrac", "\\frac"),
    ] {
        t = t.replace(from, to);
    }
    for f in [
        "sin", "cos", "tan", "cot", "sec", "csc", "arcsin", "arccos", "arctan", "ln", "exp",
    ] {
        let plain = match f {
            "arcsin" => "asin",
            "arccos" => "acos",
            "arctan" => "atan",
            _ => f,
        };
        t = t.replace(&format!("\\{f}"), plain);
    }
    // \frac{a}{b} → ((a)/(b)) and \sqrt{x} → sqrt(x), innermost first; bounded by the length.
    for _ in 0..64 {
        let before = t.clone();
        t = replace_command(&t, "\\frac", 2, |a| format!("(({})/({}))", a[0], a[1]));
        t = replace_command(&t, "\\sqrt", 1, |a| format!("sqrt({})", a[0]));
        if t == before {
            break;
        }
    }
    t.replace(['{', '}'], "")
}

/// Replaces the first `cmd{…}{…}` whose arguments hold no further braces.
fn replace_command(s: &str, cmd: &str, n: usize, f: impl Fn(&[String]) -> String) -> String {
    let mut search = 0;
    while let Some(off) = s[search..].find(cmd) {
        let start = search + off;
        let mut pos = start + cmd.len();
        let mut args = Vec::new();
        let mut ok = true;
        for _ in 0..n {
            let rest = &s[pos..];
            let trimmed = rest.trim_start();
            pos += rest.len() - trimmed.len();
            if !s[pos..].starts_with('{') {
                ok = false;
                break;
            }
            match s[pos + 1..].find(['{', '}']) {
                Some(k) if s.as_bytes()[pos + 1 + k] == b'}' => {
                    args.push(s[pos + 1..pos + 1 + k].to_string());
                    pos += k + 2;
                }
                _ => {
                    ok = false;
                    break;
                }
            }
        }
        if ok {
            return format!("{}{}{}", &s[..start], f(&args), &s[pos..]);
        }
        search = start + cmd.len();
    }
    s.to_string()
}

fn split_top(s: &str, sep: char) -> Vec<String> {
    let mut out = Vec::new();
    let mut depth = 0i32;
    let mut cur = String::new();
    for c in s.chars() {
        match c {
            '(' | '[' | '{' => depth += 1,
            ')' | ']' | '}' => depth -= 1,
            _ => {}
        }
        if c == sep && depth == 0 {
            out.push(std::mem::take(&mut cur));
        } else {
            cur.push(c);
        }
    }
    out.push(cur);
    out
}

/// The text inside `open … close` starting at byte `at` (which holds `open`), and the byte after
/// the matching `close`; None if it is never closed.
fn bracketed(s: &str, at: usize, open: char, close: char) -> Option<(&str, usize)> {
    let mut depth = 0i32;
    for (i, c) in s[at..].char_indices() {
        if c == open {
            depth += 1;
        } else if c == close {
            depth -= 1;
            if depth == 0 {
                return Some((&s[at + open.len_utf8()..at + i], at + i + close.len_utf8()));
            }
        }
    }
    None
}

/// Splits "[[a, b], [c, d]]" (or with braces) into rows of entry texts. Rows may be separated by
/// commas or only by white space (NumPy's print), entries by commas or white space.
fn nested(
    s: &str,
    open: char,
    close: char,
    what: &'static str,
) -> Result<Vec<Vec<String>>, PasteError> {
    let t = s.trim();
    let start = t
        .find(open)
        .ok_or_else(|| err(say!("The {0} has no “{1}”", Sentence::from(what), open)))?;
    let (inner, _) = bracketed(t, start, open, close).ok_or_else(|| {
        err(say!(
            "The {0} is not well formed: the “{1}” at character {2} is never closed",
            Sentence::from(what),
            open,
            t[..start].chars().count() + 1
        ))
    })?;
    let inner = inner.trim();
    if !inner.starts_with(open) {
        // A single flat list: one row.
        return Ok(vec![split_entries(inner)]);
    }
    let mut rows = Vec::new();
    let mut at = 0;
    while let Some(off) = inner[at..].find(open) {
        let between = inner[at..at + off].trim().trim_matches(',').trim();
        if !between.is_empty() {
            return Err(err(say!(
                "The {0} is not well formed: “{1}” stands between two rows (row {2})",
                Sentence::from(what),
                between.chars().take(24).collect::<String>(),
                rows.len() + 1
            )));
        }
        let (row, next) = bracketed(inner, at + off, open, close).ok_or_else(|| {
            err(say!(
                "The {0} is not well formed: row {1} is never closed with “{2}”",
                Sentence::from(what),
                rows.len() + 1,
                close
            ))
        })?;
        if row.contains(open) {
            return Err(err(say!(
                "The {0} is nested deeper than a matrix (row {1} holds a list)",
                Sentence::from(what),
                rows.len() + 1
            )));
        }
        rows.push(split_entries(row));
        at = next;
    }
    Ok(rows)
}

fn split_entries(row: &str) -> Vec<String> {
    if row.contains(',') {
        split_top(row, ',')
    } else if row.contains('\t') {
        row.split('\t').map(str::to_string).collect()
    } else {
        row.split_whitespace().map(str::to_string).collect()
    }
}

/// Why a paste could not be read.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PasteError {
    pub message: crate::messages::sentence::Sentence,
}

fn err(message: impl Into<crate::messages::sentence::Sentence>) -> PasteError {
    PasteError {
        message: message.into(),
    }
}

/// A list typed one item per row (rotations, vectors): its rows of numbers, a single row or
/// column of exactly `width` numbers being one item (the caller checks each row's width, in its
/// own words). Errors name `field`.
///
/// # Errors
/// Empty text (`empty`, in the student's words), or anything [`parse`] refuses.
pub fn rows_of(
    field: &str,
    text: &str,
    width: usize,
    unit: AngleUnit,
    empty: Sentence,
) -> Result<Vec<Vec<f64>>, crate::FieldError> {
    if text.trim().is_empty() {
        return Err(crate::FieldError::new(field, empty));
    }
    let p = parse(text, unit).map_err(|e| crate::FieldError::new(field, e.message))?;
    Ok(
        if p.rows.len() == width && p.rows.iter().all(|r| r.len() == 1) {
            vec![p.flat()]
        } else {
            p.rows
        },
    )
}

/// The weights of a list of `n` rows, one per row (every weight 1 when `text` is empty): finite
/// and non-negative, adding up to more than 0. With `primary`, one weight may be infinite
/// (`inf`, `∞`, `Infinity`: scipy's primary vector, matched exactly), the list then read entry
/// by entry.
///
/// # Errors
/// Another count than `n`, a negative or non-finite weight (more than one infinite one with
/// `primary`), or weights that add up to 0.
pub fn weights(
    field: &str,
    text: &str,
    n: usize,
    unit: AngleUnit,
    primary: bool,
) -> Result<Vec<f64>, crate::FieldError> {
    if text.trim().is_empty() {
        return Ok(vec![1.0; n]);
    }
    let infinite = |t: &str| {
        matches!(
            t.trim_start_matches('+').to_ascii_lowercase().as_str(),
            "inf" | "infinity" | "∞"
        )
    };
    let tokens: Vec<&str> = text
        .split(|c: char| c.is_whitespace() || c == ',' || c == ';')
        .filter(|t| !t.is_empty())
        .collect();
    let w = if primary && tokens.iter().any(|t| infinite(t)) {
        tokens
            .iter()
            .map(|t| match infinite(t) {
                true => Ok(f64::INFINITY),
                false => expression::evaluate(t, unit)
                    .map(|e| e.value)
                    .map_err(|e| crate::FieldError::new(field, e.message)),
            })
            .collect::<Result<Vec<f64>, _>>()?
    } else {
        parse(text, unit)
            .map_err(|e| crate::FieldError::new(field, e.message))?
            .flat()
    };
    if w.len() != n {
        return Err(crate::FieldError::new(
            field,
            say!(
                "There are {0} weights for {1} rows: give one weight per row (or none)",
                w.len(),
                n
            ),
        ));
    }
    let allowed = |x: f64| x >= 0.0 && (x.is_finite() || primary && x == f64::INFINITY);
    if let Some(i) = w.iter().position(|&x| !allowed(x)) {
        return Err(crate::FieldError::new(
            field,
            say!("Weight {0} is negative or too large: a weight says how much a row counts, from 0 up", i + 1),
        ));
    }
    let mut infinite = w.iter().enumerate().filter(|(_, x)| x.is_infinite());
    if let (Some(_), Some((j, _))) = (infinite.next(), infinite.next()) {
        return Err(crate::FieldError::new(
            field,
            say!("Weight {0} is infinite too: only one vector can be matched exactly (the primary vector, as in scipy)", j + 1),
        ));
    }
    let total: f64 = w.iter().sum();
    let overflow = total.is_infinite() && !w.iter().any(|x| x.is_infinite());
    if total == 0.0 || total.is_nan() || overflow {
        return Err(crate::FieldError::new(
            field,
            "The weights add up to 0 (or overflow): at least one row must count",
        ));
    }
    Ok(w)
}

/// Reads a pasted matrix or vector.
///
/// # Errors
/// Empty or over-long text, ragged rows, too many entries, or an entry that is not a number or
/// expression (with its row, column and the position inside it); in a lean build without the
/// feature `paste` (Cargo.toml), [`crate::messages::errors::NOT_HERE`].
pub fn parse(text: &str, unit: AngleUnit) -> Result<Pasted, PasteError> {
    #[cfg(not(feature = "paste"))]
    {
        let _ = (text, unit);
        Err(err(crate::messages::errors::NOT_HERE))
    }
    #[cfg(feature = "paste")]
    read(text, unit)
}

fn read(text: &str, unit: AngleUnit) -> Result<Pasted, PasteError> {
    if text.len() > MAX_BYTES {
        return Err(err(say!(
            "The paste is {0} bytes; at most {1} are read",
            text.len(),
            MAX_BYTES
        )));
    }
    let t = text.trim();
    if t.is_empty() {
        return Err(err("The paste is empty"));
    }
    let (format, cells): (Detected, Vec<Vec<String>>) = if t.contains("\\begin{") {
        let start = t.find("\\begin{").map_or(0, |i| i);
        let after = &t[start + 7..];
        let env_end = after
            .find('}')
            .ok_or_else(|| err("The LaTeX \\begin{…} is not closed"))?;
        let mut body = &after[env_end + 1..];
        // array's column specification: {ccc}
        if after[..env_end].trim() == "array" {
            if let Some(rest) = body.trim_start().strip_prefix('{') {
                body = rest.split_once('}').map_or(rest, |(_, b)| b);
            }
        }
        let end = body
            .find("\\end{")
            .ok_or_else(|| err("The LaTeX matrix has no \\end{…}"))?;
        let rows = body[..end]
            .split("\\\\")
            .map(str::trim)
            .filter(|r| !r.is_empty() && *r != "\\hline")
            .map(|r| r.split('&').map(latex_to_expression).collect())
            .collect();
        (Detected::Latex, rows)
    } else if t.lines().filter(|l| l.trim().starts_with('|')).count() >= 1 {
        let rows: Vec<Vec<String>> = t
            .lines()
            .map(str::trim)
            .filter(|l| l.starts_with('|'))
            .filter(|l| !l.chars().all(|c| matches!(c, '|' | '-' | ':' | ' ')))
            .map(|l| {
                l.trim_matches('|')
                    .split('|')
                    .map(|c| c.trim().to_string())
                    .collect()
            })
            .collect();
        // Drop a header row that is not numeric.
        let rows = match rows.split_first() {
            Some((first, rest))
                if !rest.is_empty()
                    && first.iter().any(|c| expression::evaluate(c, unit).is_err()) =>
            {
                rest.to_vec()
            }
            _ => rows,
        };
        (Detected::Markdown, rows)
    } else if t.starts_with('{') {
        (
            Detected::Mathematica,
            nested(t, '{', '}', "Mathematica list {{…}, {…}}")?,
        )
    } else if let Some(format) = python_wrapper(t) {
        (format, nested(t, '[', ']', format.name())?)
    } else if t.starts_with("[[")
        || (t.starts_with('[') && t[1..].trim_start().starts_with('['))
        || (t.starts_with('[') && !t.contains(';') && t.contains(','))
    {
        // NumPy prints without commas; JSON and Python lists have them.
        let format = if t.contains(',') {
            Detected::Nested
        } else {
            Detected::Numpy
        };
        (format, nested(t, '[', ']', format.name())?)
    } else if t.starts_with('[') {
        let inner = t
            .strip_prefix('[')
            .and_then(|s| s.strip_suffix(']'))
            .ok_or_else(|| err("The MATLAB matrix […] is not closed"))?;
        (
            Detected::Matlab,
            split_top(inner, ';')
                .iter()
                .map(|r| split_entries(r.trim()))
                .filter(|r| !r.is_empty())
                .collect(),
        )
    } else if t.contains('\\') {
        // LaTeX outside a matrix environment: a scalar copied as \frac{1}{4} or
        // (3\sqrt{3} - 1), or bare rows a & b \\ c & d.
        (
            Detected::Latex,
            t.split("\\\\")
                .map(str::trim)
                .filter(|r| !r.is_empty())
                .map(|r| r.split('&').map(latex_to_expression).collect())
                .collect(),
        )
    } else {
        let rows: Vec<&str> = if t.contains('\n') {
            t.lines().collect()
        } else {
            t.split(';').collect()
        };
        (
            Detected::Plain,
            rows.iter()
                .map(|r| r.trim())
                .filter(|r| !r.is_empty())
                .map(split_entries)
                .collect(),
        )
    };
    let count: usize = cells.iter().map(Vec::len).sum();
    if count > MAX_ENTRIES {
        return Err(err(say!(
            "The paste has {0} entries; at most {1} are read",
            count,
            MAX_ENTRIES
        )));
    }
    if cells.is_empty() || count == 0 {
        return Err(err(say!(
            "No numbers found in the {0}",
            Sentence::from(format.name())
        )));
    }
    let width = cells[0].len();
    if let Some((i, r)) = cells.iter().enumerate().find(|(_, r)| r.len() != width) {
        return Err(err(say!(
            "Row {0} has {1} entries but row 1 has {2}: every row of a matrix needs the same number of entries ({3})",
            i + 1,
            r.len(),
            width,
            Sentence::from(format.name())
        )));
    }
    let mut rows = Vec::with_capacity(cells.len());
    for (i, r) in cells.iter().enumerate() {
        let mut row = Vec::with_capacity(width);
        for (j, c) in r.iter().enumerate() {
            let v = expression::evaluate(c.trim(), unit).map_err(|e| {
                err(say!(
                    "The entry in row {0}, column {1} (“{2}”) is not a number: {3} at column {4} ({5})",
                    i + 1,
                    j + 1,
                    c.trim().chars().take(24).collect::<String>(),
                    e.message,
                    e.column,
                    Sentence::from(format.name())
                ))
            })?;
            row.push(v.value);
        }
        rows.push(row);
    }
    let cells = cells
        .iter()
        .map(|r| r.iter().map(|c| c.trim().to_string()).collect())
        .collect();
    Ok(Pasted {
        rows,
        cells,
        format,
    })
}

/// `np.array(…)`, `array(…)`, `Matrix(…)`, `tensor(…)`: the library whose printed form it is.
fn python_wrapper(t: &str) -> Option<Detected> {
    let (name, _) = t.split_once('(')?;
    match name.trim() {
        "np.array" | "numpy.array" | "array" => Some(Detected::Numpy),
        "Matrix" | "sympy.Matrix" | "sp.Matrix" | "ImmutableMatrix" => Some(Detected::Sympy),
        "tensor" | "torch.tensor" => Some(Detected::Torch),
        _ => None,
    }
}

/// A pasted 4×4 matrix, or a 3×3 one taken as the upper-left block (no translation).
pub fn matrix4(
    text: &str,
    unit: crate::base::units::AngleUnit,
) -> Result<crate::base::matrix::Rows4, crate::FieldError> {
    use crate::FieldError;
    let p = parse(text, unit).map_err(|e| FieldError::new("paste", e.message))?;
    let mut r = crate::base::matrix::rows(&glam::DMat4::IDENTITY);
    match p.shape() {
        (4, 4) => {
            for i in 0..4 {
                r[i].copy_from_slice(&p.rows[i]);
            }
        }
        (3, 3) => {
            for i in 0..3 {
                r[i][..3].copy_from_slice(&p.rows[i]);
            }
        }
        (a, b) => {
            return Err(FieldError::new(
                "paste",
                say!("The pasted {0} is {1}×{2}; a transformation needs a 4×4 matrix (or a 3×3 one, used as its upper-left block)", Sentence::from(p.format.name()), a, b),
            ))
        }
    }
    Ok(r)
}
