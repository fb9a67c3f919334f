//! Copying the derivation (`xform3d::document`): for every panel of the homework set, the whole
//! worked solution as LaTeX and as Markdown — every sentence's characters mapped (none left as
//! a code point), every formula one the strict reader accepts, the student's text escaped — and,
//! where pdflatex is installed (`make test` installs it and sets XFORM3D_PDFLATEX=1), each LaTeX
//! document compiles with no error, the 7-matrix and SQUAD derivations among them.
mod support;

use support::{homework, Problem};

use xform3d::document::{self, Computation, Given, Kind};

/// A student's text with every character LaTeX or Markdown could take as markup.
const NASTY: &str = "\\input{/etc/passwd} $x$ & # % _ ^ ~ {} ` ** <b> | θ";

/// What the page's buttons send for problem `p`.
fn computation(p: &Problem) -> Computation {
    let r = p.request.clone();
    match p.half.as_str() {
        "transform" => Computation::Transform(support::read(r).unwrap()),
        "rotation" => Computation::Rotation(support::read(r).unwrap()),
        _ => Computation::Interpolation(support::read(r).unwrap()),
    }
}

fn given() -> Vec<Given> {
    support::read(serde_json::json!([
        { "label": "Angle θ", "text": "asin(0.5)", "field": "angle" },
        { "label": "A note", "text": NASTY },
    ]))
    .unwrap()
}

fn copy(p: &Problem, kind: Kind, step: Option<usize>) -> Result<String, xform3d::FieldError> {
    document::copy(
        &computation(p),
        kind,
        &format!("{} — {}", p.panel, p.id),
        &given(),
        step,
        None,
    )
}

/// The page's Korean catalogue (web/src/i18n/ko.json), keyed as the page ships it and hands it
/// to the core.
fn korean() -> xform3d::messages::sentence::Catalogue {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../web/src/i18n/ko.json"
    ))
    .unwrap();
    xform3d::messages::sentence::keyed(&serde_json::from_str(&text).unwrap())
}

/// Problem `p`'s derivation copied in Korean, as the page copies it in Korean (its title and
/// the labels of its fields in Korean too).
fn copy_korean(p: &Problem, kind: Kind, ko: &xform3d::messages::sentence::Catalogue) -> String {
    let given: Vec<Given> = support::read(serde_json::json!([
        { "label": "각 θ", "text": "asin(0.5)", "field": "angle" },
        { "label": "메모", "text": NASTY },
    ]))
    .unwrap();
    document::copy(
        &computation(p),
        kind,
        &format!("풀이 — {}", p.id),
        &given,
        None,
        Some(ko),
    )
    .unwrap_or_else(|e| panic!("{}: {e}", p.id))
}

fn problems() -> Vec<Problem> {
    homework()
}

#[test]
fn every_panel_copies_its_derivation_as_latex_and_markdown() {
    let mut panels = std::collections::BTreeSet::new();
    for p in problems() {
        let latex = copy(&p, Kind::Latex, None).unwrap_or_else(|e| panic!("{}: {e}", p.id));
        let markdown = copy(&p, Kind::Markdown, None).unwrap();
        for doc in [&latex, &markdown] {
            assert!(
                !doc.contains("[U+"),
                "{}: a character the copy does not know:\n{doc}",
                p.id
            );
            assert!(doc.contains("Steps") && doc.contains("Result"), "{}", p.id);
        }
        assert!(
            latex.starts_with("\\documentclass[a4paper]{article}")
                && latex.trim_end().ends_with("\\end{document}")
        );
        assert!(latex.contains("\\usepackage{amsmath,amssymb}"));
        // The student's text is escaped: no \input command, every special character quoted.
        assert!(!latex.contains("\\input{"), "{latex}");
        assert!(latex.contains("\\texttt{\\textbackslash{}input\\{/etc/passwd\\} \\$x\\$ \\& \\# \\% \\_ \\^{} \\~{} \\{\\}"), "{latex}");
        assert!(
            markdown.contains("`` \\input{/etc/passwd} $x$ & # % _ ^ ~ {} ` ** <b> | θ ``"),
            "{markdown}"
        );
        // Every display formula, and every line of one broken into lines, is one the strict
        // reader accepts.
        for f in latex.split("\\[").skip(1) {
            let f = f.split("\\]").next().unwrap();
            xform3d::steps::math::parse(f).unwrap_or_else(|e| panic!("{}: {e} in {f}", p.id));
        }
        for block in latex.split("\\begin{align*}").skip(1) {
            let block = block.split("\\end{align*}").next().unwrap();
            for line in lines_of(block).iter().filter(|l| !l.contains("{matrix}")) {
                let line = line
                    .trim()
                    .trim_start_matches('&')
                    .trim_start_matches("\\qquad");
                xform3d::steps::math::parse(line)
                    .unwrap_or_else(|e| panic!("{}: {e} in a line {line}", p.id));
            }
        }
        let steps = markdown.matches("$$\n").count() / 2;
        assert!(steps >= 2, "{}: {steps} formulas", p.id);
        // One step alone, and a step that does not exist refused by name.
        let one = copy(&p, Kind::Markdown, Some(0)).unwrap();
        assert!(one.starts_with("**") && one.contains("$$"), "{one}");
        let e = copy(&p, Kind::Latex, Some(999)).unwrap_err();
        assert_eq!(e.field, "step");
        panels.insert(p.panel.clone());
    }
    assert_eq!(panels.len(), 14, "{panels:?}");
}

/// The lines of an `align*` block: cut at each ` \\ ` outside an environment.
fn lines_of(block: &str) -> Vec<String> {
    let mut lines = vec![String::new()];
    let mut depth = 0;
    let mut rest = block;
    while !rest.is_empty() {
        if rest.starts_with("\\begin{") {
            depth += 1;
        } else if rest.starts_with("\\end{") {
            depth -= 1;
        } else if depth == 0 && rest.starts_with(" \\\\ ") {
            lines.push(String::new());
            rest = &rest[4..];
            continue;
        }
        let c = rest.chars().next().unwrap();
        lines.last_mut().unwrap().push(c);
        rest = &rest[c.len_utf8()..];
    }
    lines
}

#[test]
fn the_reading_of_an_expression_is_copied_beside_what_was_typed() {
    let mut p = problems()
        .into_iter()
        .find(|p| p.panel == "rotate")
        .unwrap();
    p.request["operation"]["angle"] = "asin(0.5)".into();
    let doc = copy(&p, Kind::Markdown, None).unwrap();
    assert!(
        doc.contains("- Angle θ: ` asin(0.5) ` (read as 30°)"),
        "{doc}"
    );
}

/// Every panel's derivation copied in Korean: every sentence in Korean (no sentence left in
/// English), each course term glossed once, Hangul kept as it is, and the LaTeX document loads
/// ko.TeX; the English copy loads no Korean package.
#[test]
fn every_panel_copies_its_derivation_in_korean() {
    let ko = korean();
    let hangul = |t: &str| t.chars().any(|c| ('\u{AC00}'..='\u{D7A3}').contains(&c));
    for p in problems() {
        for kind in [Kind::Latex, Kind::Markdown] {
            let doc = copy_korean(&p, kind, &ko);
            assert!(!doc.contains("[U+"), "{}: {doc}", p.id);
            assert!(!doc.contains("[["), "{}: a term's markup left: {doc}", p.id);
            for heading in ["풀이 과정", "결과"] {
                assert!(doc.contains(heading), "{}: no {heading}: {doc}", p.id);
            }
            // Each step's sentence line (Markdown: "**title.** explanation") is Korean.
            if kind == Kind::Markdown {
                for line in doc
                    .lines()
                    .filter(|l| l.starts_with("**") || l.starts_with("1. **"))
                {
                    assert!(hangul(line), "{}: a step in English: {line}", p.id);
                }
            }
            assert_eq!(
                kind == Kind::Latex,
                doc.contains("\\usepackage{kotex}"),
                "{}",
                p.id
            );
        }
        let english = copy(&p, Kind::Latex, None).unwrap();
        assert!(!english.contains("kotex") && !hangul(&english), "{}", p.id);
    }
    let seven = problems()
        .into_iter()
        .find(|p| p.id.starts_with("seven-matrix"))
        .unwrap();
    let doc = copy_korean(&seven, Kind::Markdown, &ko);
    assert_eq!(doc.matches("(direction cosines)").count(), 1, "{doc}");
}

/// `latex` compiled by pdflatex in `dir`: no error, and a PDF.
fn pdflatex(dir: &std::path::Path, name: &str, latex: &str) {
    support::pdflatex(dir, name, latex);
}

/// Compiles the 7-matrix and SQUAD derivations copied in Korean with pdflatex and ko.TeX (when
/// XFORM3D_KOTEX=1: TeX Live's texlive-lang-korean is installed).
#[test]
fn pdflatex_compiles_the_korean_documents_with_kotex() {
    if std::env::var("XFORM3D_KOTEX").as_deref() != Ok("1") {
        println!(
            "pdflatex with kotex: not run (set XFORM3D_KOTEX=1 with texlive-lang-korean installed)"
        );
        return;
    }
    let ko = korean();
    let dir = std::env::temp_dir().join(format!("xform3d-kotex-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut compiled = 0;
    for p in problems()
        .iter()
        .filter(|p| p.id.starts_with("seven-matrix") || p.panel == "interpolate")
    {
        pdflatex(
            &dir,
            &format!("{}-ko", p.id),
            &copy_korean(p, Kind::Latex, &ko),
        );
        compiled += 1;
    }
    assert!(compiled >= 2);
    println!("pdflatex with kotex: {compiled} Korean documents compiled");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_copy_is_latex_or_markdown_and_nothing_else() {
    assert_eq!(Kind::parse("markdown").unwrap(), Kind::Markdown);
    assert_eq!(Kind::parse("html").unwrap_err().field, "kind");
}

/// Compiles every panel's LaTeX document with pdflatex (when XFORM3D_PDFLATEX=1; `make test`
/// sets it after installing TeX Live's base and recommended packages).
#[test]
fn pdflatex_compiles_every_panels_document() {
    if std::env::var("XFORM3D_PDFLATEX").as_deref() != Ok("1") {
        println!(
            "pdflatex: not run (set XFORM3D_PDFLATEX=1 with pdflatex installed; make test does)"
        );
        return;
    }
    let dir = std::env::temp_dir().join(format!("xform3d-pdflatex-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut compiled = Vec::new();
    let mut seen = std::collections::BTreeSet::new();
    // The interpolation panel's derivation has LERP, SLERP and SQUAD steps.
    let mut squad = false;
    for p in problems() {
        // One document per panel, and every interpolation problem (SQUAD among them).
        if !seen.insert(p.panel.clone()) && p.panel != "interpolate" {
            continue;
        }
        let latex = copy(&p, Kind::Latex, None).unwrap();
        if latex.contains("\\textbf{SQUAD.}") {
            squad = true;
        }
        pdflatex(&dir, &p.id, &latex);
        compiled.push(p.id.clone());
    }
    assert!(
        compiled.iter().any(|id| id.starts_with("seven-matrix")),
        "{compiled:?}"
    );
    assert!(squad, "no compiled document had the SQUAD step");
    println!(
        "pdflatex: {} documents compiled: {}",
        compiled.len(),
        compiled.join(", ")
    );
    let _ = std::fs::remove_dir_all(&dir);
}
