//! Copying the derivation: the whole worked solution — what was given, every step's sentence and
//! formulas, the results and the conventions — as a complete LaTeX document (article, amsmath and
//! amssymb only; pdflatex compiles it) or as Markdown with `$$…$$` formulas (KaTeX and MathJax
//! render it); or one step alone.
//!
//! Formulas are the core's own LaTeX (read by [`crate::steps::math::parse`] and written back by its
//! LaTeX renderer, so a copied formula is one the strict reader accepts). Sentences are the core's
//! own text; what the student typed appears only in the list of givens, escaped character by
//! character, so no text can become a command.

use crate::export::{self, Format, Numbers};
use crate::messages::sentence::{Catalogue, Sentence, Speaker};
use crate::say;
use crate::steps::math;
use crate::steps::{Derivation, Step, Value};

/// The two forms of a copied derivation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Latex,
    Markdown,
}

/// One input as the page shows it: the field's label, the text typed in it, and the field's id
/// (to add how the core read it: `asin(0.5)` as 30°).
#[derive(Clone, Debug)]
pub struct Given {
    pub label: String,
    pub text: String,
    pub field: Option<String>,
}

impl crate::base::json::FromJson for Given {
    fn from_json(v: &crate::base::json::Json) -> Result<Self, String> {
        let o = v.object()?;
        Ok(Given {
            label: o.get("label")?,
            text: o.get("text")?,
            field: o.opt("field")?,
        })
    }
}

/// How result values are written: the derivation's number mode and precision.
#[derive(Clone, Copy, Debug)]
pub struct Numbering {
    pub numbers: Numbers,
    pub precision: u32,
}

/// The whole derivation as a document, its sentences in the language of `catalogue` (none:
/// English). A Korean LaTeX document loads ko.TeX (`kotex`), which pdfLaTeX and XeLaTeX
/// installations with Korean support (TeX Live's texlive-lang-korean, Overleaf) have.
pub fn document(
    d: &Derivation,
    title: &str,
    given: &[Given],
    numbering: Numbering,
    kind: Kind,
    catalogue: Option<&Catalogue>,
) -> String {
    let mut out = String::new();
    let w = Writer::new(kind, catalogue);
    w.heading(&mut out, 1, title);
    if !given.is_empty() {
        w.heading(&mut out, 2, &w.say(&say!("Given")));
        let items: Vec<String> = given
            .iter()
            .map(|g| {
                let reading = d
                    .readings
                    .iter()
                    .find(|r| g.field.as_deref() == Some(r.field.as_str()));
                match reading {
                    Some(r) => {
                        let shown = match &r.say {
                            Some(s) => w.say(s),
                            None => r.shown.trim_start_matches("= ").to_owned(),
                        };
                        format!(
                            "{}: {} ({})",
                            w.text(&g.label),
                            w.typed(&g.text),
                            w.text(&w.say(&say!("read as {0}", shown)))
                        )
                    }
                    None => format!("{}: {}", w.text(&g.label), w.typed(&g.text)),
                }
            })
            .collect();
        w.list(&mut out, &items, false);
    }
    w.heading(&mut out, 2, &w.say(&say!("Steps")));
    let steps: Vec<String> = d.steps.iter().map(|s| w.step_body(s)).collect();
    w.list(&mut out, &steps, true);
    w.heading(&mut out, 2, &w.say(&say!("Result")));
    for r in &d.results {
        let value = value_latex(&r.value, numbering);
        // The result as Copy writes it (full precision or exact forms), read as a formula.
        out.push_str(&w.display(&math::read(&format!("{} = {}", r.label, value))));
    }
    if !d.warnings.is_empty() {
        w.heading(&mut out, 2, &w.say(&say!("Warnings")));
        let items: Vec<String> = d.warnings.iter().map(|t| w.text(&w.say(t))).collect();
        w.list(&mut out, &items, false);
    }
    if !d.conventions.is_empty() {
        w.heading(&mut out, 2, &w.say(&say!("Conventions")));
        let items: Vec<String> = d.conventions.iter().map(|t| w.text(&w.say(t))).collect();
        w.list(&mut out, &items, false);
    }
    if kind == Kind::Latex {
        let korean = out.chars().any(is_hangul);
        out = format!(
            "\\documentclass[a4paper]{{article}}\n\\usepackage[utf8]{{inputenc}}\n\\usepackage[T1]{{fontenc}}\n\\usepackage{{amsmath,amssymb}}\n{}\\allowdisplaybreaks\n\\setlength{{\\emergencystretch}}{{3em}}\n\\begin{{document}}\n{out}\\end{{document}}\n",
            if korean { "\\usepackage{kotex}\n" } else { "" }
        );
    }
    out
}

/// Step `k` (from 0) alone: its title, sentence and formulas.
pub fn step(d: &Derivation, k: usize, kind: Kind, catalogue: Option<&Catalogue>) -> Option<String> {
    let w = Writer::new(kind, catalogue);
    d.steps.get(k).map(|s| w.step_body(s))
}

/// A Hangul syllable or letter (written as it is in a Korean document).
fn is_hangul(c: char) -> bool {
    matches!(c, '\u{AC00}'..='\u{D7A3}' | '\u{1100}'..='\u{11FF}' | '\u{3130}'..='\u{318F}')
}

/// A result value in LaTeX, in the derivation's number mode (exact forms where it shows them).
fn value_latex(v: &Value, n: Numbering) -> String {
    let rows: Vec<Vec<f64>> = match v {
        Value::Matrix { rows, .. } => rows.clone(),
        Value::Vector { values, .. } => values.iter().map(|&x| vec![x]).collect(),
        Value::Quaternion { values, .. } => {
            let cells: Vec<String> = values
                .iter()
                .map(|&x| export::grid(&[vec![x]], Format::LatexBmatrix, n.numbers, n.precision))
                .collect();
            return format!("\\langle {} \\rangle", cells.join(",\\ "));
        }
        Value::Scalar { value, .. } => vec![vec![*value]],
    };
    export::grid(&rows, Format::LatexBmatrix, n.numbers, n.precision)
}

struct Writer<'a> {
    kind: Kind,
    speaker: Speaker<'a>,
}

impl<'a> Writer<'a> {
    fn new(kind: Kind, catalogue: Option<&'a Catalogue>) -> Self {
        Writer {
            kind,
            speaker: Speaker::new(catalogue),
        }
    }

    /// A sentence of the core's in the document's language (not yet escaped).
    fn say(&self, s: &Sentence) -> String {
        self.speaker.say(s)
    }

    fn heading(&self, out: &mut String, level: u8, title: &str) {
        match (self.kind, level) {
            (Kind::Latex, 1) => out.push_str(&format!("\\section*{{{}}}\n", self.text(title))),
            (Kind::Latex, _) => out.push_str(&format!("\\subsection*{{{}}}\n", self.text(title))),
            (Kind::Markdown, _) => out.push_str(&format!(
                "{} {}\n\n",
                "#".repeat(level as usize),
                self.text(title)
            )),
        }
    }

    fn list(&self, out: &mut String, items: &[String], numbered: bool) {
        match self.kind {
            Kind::Latex => {
                let env = if numbered { "enumerate" } else { "itemize" };
                out.push_str(&format!("\\begin{{{env}}}\n"));
                for item in items {
                    out.push_str("\\item ");
                    out.push_str(item.trim_end());
                    out.push('\n');
                }
                out.push_str(&format!("\\end{{{env}}}\n"));
            }
            Kind::Markdown => {
                for (k, item) in items.iter().enumerate() {
                    let mark = if numbered {
                        format!("{}. ", k + 1)
                    } else {
                        "- ".to_string()
                    };
                    // Continuation lines indented under the item.
                    let indent = " ".repeat(mark.len());
                    let body = item
                        .trim_end()
                        .lines()
                        .enumerate()
                        .map(|(i, l)| {
                            if i == 0 || l.is_empty() {
                                l.to_string()
                            } else {
                                format!("{indent}{l}")
                            }
                        })
                        .collect::<Vec<_>>()
                        .join("\n");
                    out.push_str(&format!("{mark}{body}\n"));
                }
                out.push('\n');
            }
        }
    }

    /// A formula on its own line, broken into lines that fit the page's width.
    fn display(&self, f: &math::Node) -> String {
        match self.kind {
            Kind::Latex => format!("{}\n", crate::paper::display(f, false)),
            Kind::Markdown => format!("\n$$\n{}\n$$\n", crate::paper::display(f, true)),
        }
    }

    fn step_body(&self, s: &Step) -> String {
        let mut body = match self.kind {
            Kind::Latex => format!(
                "\\textbf{{{}.}} {}\n",
                self.text(&self.say(&s.title)),
                self.text(&self.say(&s.explanation))
            ),
            Kind::Markdown => format!(
                "**{}.** {}\n",
                self.text(&self.say(&s.title)),
                self.text(&self.say(&s.explanation))
            ),
        };
        for f in [&s.symbolic, &s.numeric] {
            if !f.is_empty() {
                body.push_str(&self.display(f));
            }
        }
        body
    }

    /// The core's own sentence: LaTeX's special characters escaped, and the Unicode the
    /// sentences use (θ, ², ₁, ·, −, →, …) written as LaTeX math, which pdflatex's utf8 input
    /// does not know; in Markdown only Markdown's own marks are escaped.
    fn text(&self, t: &str) -> String {
        match self.kind {
            Kind::Latex => latex_text(t),
            Kind::Markdown => markdown_text(t),
        }
    }

    /// What the student typed: every character that could mean something escaped.
    fn typed(&self, t: &str) -> String {
        match self.kind {
            Kind::Latex => format!("\\texttt{{{}}}", latex_text(t)),
            Kind::Markdown => {
                // A code span with a fence longer than any run of backticks inside.
                let longest = t.split(|c| c != '`').map(str::len).max().unwrap_or(0);
                let fence = "`".repeat(longest + 1);
                format!("{fence} {} {fence}", t.replace(['\n', '\r'], " "))
            }
        }
    }
}

/// The Unicode characters of the core's sentences that pdflatex's utf8 input does not know, as
/// LaTeX (text mode); Greek letters and the symbols of [`math`] come from its table.
const TEXT_CHARS: &[(char, &str)] = &[
    ('·', "$\\cdot$\\allowbreak{}"),
    ('Σ', "$\\Sigma$"),
    ('½', "$\\frac{1}{2}$"),
    ('−', "$-$"),
    ('×', "$\\times$"),
    ('÷', "$\\div$"),
    ('°', "$^\\circ$"),
    ('′', "$'$"),
    ('…', "\\dots{}"),
    ('⋯', "\\dots{}"),
    ('“', "``"),
    ('”', "''"),
    ('‘', "`"),
    ('’', "'"),
    ('–', "--"),
    ('—', "---"),
    ('→', "$\\to$"),
    ('⟂', "$\\perp$"),
    ('√', "$\\surd$"),
    ('∏', "$\\prod$"),
    ('∑', "$\\sum$"),
    ('∂', "$\\partial$"),
    ('ᵢ', "$_i$"),
    ('ₙ', "$_n$"),
    ('ₖ', "$_k$"),
    ('₊', "$_+$"),
    ('₋', "$_-$"),
    ('⁻', "$^-$"),
    ('ᵀ', "$^T$"),
];

/// Letters with a circumflex or a macron written as one character (û, ā), beside the letter
/// under the accent and the accent's command.
const ACCENTED: &[(&str, &str, &str)] = &[
    ("âĉêĝĥîĵôŝûŵŷẑ", "acegh\u{131}\u{237}osuwyz", "hat"),
    ("āēīōū", "ae\u{131}ou", "bar"),
];

/// A character of the core's sentences as LaTeX (text mode); `None` for one it does not know.
fn latex_char(c: char) -> Option<String> {
    for (accented, letters, accent) in ACCENTED {
        if let Some(k) = accented.chars().position(|l| l == c) {
            let letter = letters.chars().nth(k)?;
            let letter = match letter {
                '\u{131}' => "\\imath".to_string(),
                '\u{237}' => "\\jmath".to_string(),
                l => l.to_string(),
            };
            return Some(format!("$\\{accent}{{{letter}}}$"));
        }
    }
    if let Some((_, s)) = TEXT_CHARS.iter().find(|(t, _)| *t == c) {
        return Some((*s).to_string());
    }
    if let Some(k) = "₀₁₂₃₄₅₆₇₈₉".chars().position(|d| d == c) {
        return Some(format!("$_{k}$"));
    }
    if let Some(k) = "⁰¹²³⁴⁵⁶⁷⁸⁹".chars().position(|d| d == c) {
        return Some(format!("$^{k}$"));
    }
    math::symbol_name(c).map(|name| format!("$\\{name}$"))
}

fn latex_text(t: &str) -> String {
    let mut out = String::with_capacity(t.len());
    let mut chars = t.chars().peekable();
    while let Some(c) = chars.next() {
        // A letter with a combining circumflex (v̂) or macron (q̄) is \hat or \bar in math.
        if let Some(accent) = chars.peek().and_then(|a| match a {
            '\u{0302}' => Some("hat"),
            '\u{0304}' => Some("bar"),
            _ => None,
        }) {
            chars.next();
            let base = latex_char(c).unwrap_or_else(|| c.to_string());
            out.push_str(&format!("$\\{accent}{{{}}}$", base.trim_matches('$')));
            continue;
        }
        match c {
            '\\' => out.push_str("\\textbackslash{}"),
            '{' | '}' | '$' | '&' | '#' | '%' | '_' => {
                out.push('\\');
                out.push(c);
            }
            '^' => out.push_str("\\^{}"),
            '~' => out.push_str("\\~{}"),
            '<' => out.push_str("$<$"),
            '>' => out.push_str("$>$"),
            '|' => out.push_str("$|$"),
            '\n' | '\r' | '\t' => out.push(' '),
            // A name with a dot inside (qr.Quaternion2Euler) may break after the dot.
            '.' if chars.peek().is_some_and(|n| n.is_ascii_alphabetic()) => {
                out.push_str(".\\allowbreak{}")
            }
            c if c.is_ascii() || is_hangul(c) => out.push(c),
            c => match latex_char(c) {
                Some(s) => out.push_str(&s),
                // Not in the core's sentences (the tests check every one): its code point, so
                // the document still compiles.
                None => out.push_str(&format!("[U+{:04X}]", c as u32)),
            },
        }
    }
    out
}

fn markdown_text(t: &str) -> String {
    let mut out = String::with_capacity(t.len());
    for c in t.chars() {
        if matches!(
            c,
            '\\' | '`' | '*' | '_' | '[' | ']' | '<' | '>' | '#' | '|' | '$'
        ) {
            out.push('\\');
        }
        out.push(if c == '\n' { ' ' } else { c });
    }
    out
}

/// The computation whose derivation is copied: a request of one of the three halves, as the
/// panel computes it.
#[derive(Clone, Debug)]
pub enum Computation {
    Transform(crate::operation::Request),
    Rotation(crate::operation::RotationRequest),
    Interpolation(crate::operation::InterpolationRequest),
}

impl Kind {
    /// `latex` or `markdown`.
    ///
    /// # Errors
    /// Any other name.
    pub fn parse(name: &str) -> Result<Kind, crate::FieldError> {
        match name {
            "latex" => Ok(Kind::Latex),
            "markdown" => Ok(Kind::Markdown),
            _ => Err(crate::FieldError::new(
                "kind",
                "A derivation is copied as latex or markdown",
            )),
        }
    }
}

/// The derivation of `c`, copied as `kind`: the whole document, or step `step` (from 0) alone.
///
/// # Errors
/// The computation's own errors, or a step that does not exist.
pub fn copy(
    c: &Computation,
    kind: Kind,
    title: &str,
    given: &[Given],
    step: Option<usize>,
    catalogue: Option<&Catalogue>,
) -> Result<String, crate::FieldError> {
    use crate::operation;
    let (d, options) = match c {
        Computation::Transform(r) => (operation::compute(r)?, &r.options),
        Computation::Rotation(r) => (operation::compute_rotation(r)?, &r.options),
        Computation::Interpolation(r) => {
            (operation::compute_interpolation(r)?.derivation, &r.options)
        }
    };
    let numbering = Numbering {
        numbers: if options.exact {
            Numbers::Exact
        } else {
            Numbers::Rounded
        },
        precision: options
            .precision
            .unwrap_or(crate::base::format::DEFAULT_PRECISION),
    };
    match step {
        Some(k) => self::step(&d, k, kind, catalogue).ok_or_else(|| {
            crate::FieldError::new(
                "step",
                crate::say!("This derivation has no step {0}", k + 1),
            )
        }),
        None => Ok(document(&d, title, given, numbering, kind, catalogue)),
    }
}
