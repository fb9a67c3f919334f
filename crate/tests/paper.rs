//! Copied derivations on paper: every lecture example of every panel and every problem of the
//! homework set, copied as LaTeX in English and in Korean, compiled by pdflatex on A4 with the
//! document's own margins, and no line wider than the text by more than 1 pt (no `Overfull \hbox`
//! over 1 pt in the log). Runs where pdflatex is installed (XFORM3D_PDFLATEX=1, and XFORM3D_KOTEX=1
//! for the Korean documents; `make test` installs both and sets them).
#![cfg(not(target_arch = "wasm32"))]
mod forms;
mod support;

use std::path::Path;

use serde_json::{json, Value};
use xform3d::document::{self, Computation, Given, Kind};
use xform3d::messages::sentence::Catalogue;
use xform3d::schema::{Half, SCHEMA};

/// A derivation to copy: its name and what the page's Copy button sends.
struct Copy {
    name: String,
    computation: Computation,
}

fn computation(half: Half, operation: Value, points: Value) -> Computation {
    let options = json!({ "angle_unit": "deg", "exact": true });
    match half {
        Half::Transform => Computation::Transform(
            forms::read_json(
                json!({ "operation": operation, "options": options, "points": points }),
            )
            .unwrap(),
        ),
        Half::Rotation => Computation::Rotation(
            forms::read_json(json!({ "operation": operation, "options": options })).unwrap(),
        ),
        Half::Interpolation => Computation::Interpolation(
            forms::read_json(json!({ "operation": operation, "options": options })).unwrap(),
        ),
    }
}

/// Every lecture example, every homework problem, and the homework kind the lecture's numbers
/// do not cover: 30° about the axis through (1, 1, 1) and (2, 3, 4).
fn copies() -> Vec<Copy> {
    let mut all = Vec::new();
    for p in SCHEMA.panels {
        let (_, list) = SCHEMA.examples.iter().find(|(id, _)| *id == p.id).unwrap();
        for (k, (_, state)) in list.iter().enumerate() {
            let state: Value = serde_json::from_str(state).unwrap();
            let points = state
                .get("points")
                .cloned()
                .unwrap_or_else(forms::one_point);
            all.push(Copy {
                name: format!("{}-example-{}", p.id, k + 1),
                computation: computation(
                    p.half,
                    forms::example_operation(p, &state["editor"]),
                    points,
                ),
            });
        }
    }
    for p in support::homework() {
        let half = match p.half.as_str() {
            "transform" => Half::Transform,
            "rotation" => Half::Rotation,
            _ => Half::Interpolation,
        };
        let r = &p.request;
        all.push(Copy {
            name: format!("homework-{}", p.id),
            computation: computation(
                half,
                r["operation"].clone(),
                r.get("points").cloned().unwrap_or(json!([])),
            ),
        });
    }
    all.push(Copy {
        name: "homework-p1-p2-111-234".into(),
        computation: computation(
            Half::Transform,
            json!({ "op": "arbitrary_axis", "p1": ["1", "1", "1"], "p2": ["2", "3", "4"], "angle": "30" }),
            json!([["1", "0", "0"]]),
        ),
    });
    all
}

fn korean() -> Catalogue {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../web/src/i18n/ko.json"
    ))
    .unwrap();
    xform3d::messages::sentence::keyed(&serde_json::from_str(&text).unwrap())
}

fn latex(c: &Copy, catalogue: Option<&Catalogue>) -> String {
    let given: Vec<Given> = forms::read_json(json!([
        { "label": if catalogue.is_some() { "각 θ" } else { "Angle θ" }, "text": "30", "field": "angle" },
    ]))
    .unwrap();
    document::copy(
        &c.computation,
        Kind::Latex,
        &c.name,
        &given,
        None,
        catalogue,
    )
    .unwrap_or_else(|e| panic!("{}: {e}", c.name))
}

/// The lines pdflatex set wider than the text: how much wider (pt), and the log's excerpt.
fn overfull(dir: &Path, name: &str, tex: &str) -> Vec<(f64, String)> {
    let log = support::pdflatex(dir, name, tex);
    let mut found = Vec::new();
    let lines: Vec<&str> = log.lines().collect();
    for (k, line) in lines.iter().enumerate() {
        if let Some(rest) = line.strip_prefix("Overfull \\hbox (") {
            let pt: f64 = rest.split("pt").next().unwrap().parse().unwrap();
            let excerpt = lines[k..(k + 3).min(lines.len())].join(" ");
            found.push((pt, excerpt.chars().take(300).collect()));
        }
    }
    found
}

/// Compiles every copy in `language` on as many threads as the machine has: the copies with a
/// line over 1 pt too wide, with their widest line.
fn too_wide(language: &str, catalogue: Option<&Catalogue>) -> (usize, Vec<String>) {
    // XFORM3D_PAPER_DIR keeps the documents and their logs there, to read.
    let kept = std::env::var_os("XFORM3D_PAPER_DIR").map(std::path::PathBuf::from);
    let dir = kept.clone().unwrap_or_else(|| {
        std::env::temp_dir().join(format!("xform3d-paper-{language}-{}", std::process::id()))
    });
    std::fs::create_dir_all(&dir).unwrap();
    let docs: Vec<(String, String)> = copies()
        .iter()
        .map(|c| {
            let tex = latex(c, catalogue);
            assert!(
                !tex.contains("[U+"),
                "{}: a character the copy does not know:\n{tex}",
                c.name
            );
            (format!("{}-{language}", c.name), tex)
        })
        .collect();
    let threads = std::thread::available_parallelism().map_or(2, |n| n.get());
    let chunk = docs.len().div_ceil(threads);
    let mut wide = Vec::new();
    std::thread::scope(|s| {
        let handles: Vec<_> = docs
            .chunks(chunk)
            .map(|part| {
                let dir = &dir;
                s.spawn(move || {
                    part.iter()
                        .filter_map(|(name, tex)| {
                            let boxes: Vec<_> = overfull(dir, name, tex)
                                .into_iter()
                                .filter(|(pt, _)| *pt > 1.0)
                                .collect();
                            let worst = boxes.iter().cloned().fold((0.0, String::new()), |a, b| {
                                if b.0 > a.0 {
                                    b
                                } else {
                                    a
                                }
                            });
                            (!boxes.is_empty()).then(|| {
                                format!(
                                    "{name}: {} lines too wide, the widest by {:.1} pt: {}",
                                    boxes.len(),
                                    worst.0,
                                    worst.1
                                )
                            })
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        for h in handles {
            wide.extend(h.join().unwrap());
        }
    });
    if kept.is_none() {
        let _ = std::fs::remove_dir_all(&dir);
    }
    (docs.len(), wide)
}

#[test]
fn pdflatex_every_copied_derivation_fits_a4() {
    if std::env::var("XFORM3D_PDFLATEX").as_deref() != Ok("1") {
        println!("pdflatex on A4: not run (set XFORM3D_PDFLATEX=1 with pdflatex installed; make test does)");
        return;
    }
    let (n, wide) = too_wide("en", None);
    println!(
        "pdflatex on A4: {n} English documents compiled, {} with a line too wide",
        wide.len()
    );
    assert!(
        wide.is_empty(),
        "copies wider than A4's text:\n{}",
        wide.join("\n")
    );
}

#[test]
fn pdflatex_every_korean_copied_derivation_fits_a4() {
    if std::env::var("XFORM3D_KOTEX").as_deref() != Ok("1") {
        println!("pdflatex on A4 with kotex: not run (set XFORM3D_KOTEX=1 with texlive-lang-korean installed)");
        return;
    }
    let ko = korean();
    let (n, wide) = too_wide("ko", Some(&ko));
    println!(
        "pdflatex on A4 with kotex: {n} Korean documents compiled, {} with a line too wide",
        wide.len()
    );
    assert!(
        wide.is_empty(),
        "Korean copies wider than A4's text:\n{}",
        wide.join("\n")
    );
}

/// Without pdflatex: a formula that fits stays one display; one that does not is broken where
/// the page breaks it (between clauses, before a later relation), flush left, in LaTeX and in
/// Markdown alike; a matrix too wide even in `\footnotesize` is split into blocks of columns.
#[test]
fn a_long_formula_is_set_in_lines_and_a_short_one_is_not() {
    use xform3d::paper::display;
    use xform3d::steps::math::read;
    assert_eq!(display(&read("x' = x + 1"), false), "\\[ x'=x+1 \\]");
    assert_eq!(display(&read("x' = x + 1"), true), "x'=x+1");
    let row = "(0.420031)(1) + (0.646452)(0) + (-0.591572)(0) + (-0.248122)(1)";
    let long = read(&format!(
        "x' = {row} = 0.171909,\\quad y' = {row} = 0.171909"
    ));
    let latex = display(&long, false);
    assert!(latex.starts_with("\\begin{align*} &x'="), "{latex}");
    assert!(
        latex.contains(" \\\\ &y'="),
        "each clause starts a line: {latex}"
    );
    assert!(
        latex.contains(" \\\\ &\\qquad =0.171909") || latex.contains("=0.171909,"),
        "{latex}"
    );
    let markdown = display(&long, true);
    assert!(markdown.starts_with("\\begin{aligned} &x'="), "{markdown}");
    // Six columns of long decimals: too wide even in \footnotesize, so split into blocks.
    let cell = "-0.123456789012345";
    let wide = read(&format!(
        "M = \\begin{{bmatrix}} {} \\end{{bmatrix}}",
        [cell; 6].join(" & ")
    ));
    let latex = display(&wide, false);
    assert!(
        latex.starts_with("{\\footnotesize \\begin{align*} &M=\\left[\\begin{matrix}"),
        "{latex}"
    );
    assert!(
        latex.contains("\\right. \\\\* &\\qquad \\left.\\begin{matrix}"),
        "{latex}"
    );
    assert!(
        latex.contains("\\end{matrix}\\right] \\end{align*}\\par}"),
        "{latex}"
    );
}
