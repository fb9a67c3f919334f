//! The formula tree (`xform3d::steps::math`): every formula every panel builds — the homework set's
//! 46 problems across the 14 panels, in exact and decimal mode, x y z w and w x y z, at 6 and 15
//! digits, and again with every number in the request replaced by an extreme one (1e-7, 3.6e17,
//! 1e-300, −0, 1e15) — parses strictly, renders as well-formed MathML Core (the writer's elements
//! and attributes only, those the page's sanitizer keeps; no `merror`), and its LaTeX rendering reads back as the same tree.
mod forms;
mod support;

use support::*;
use xform3d::steps::math::{mathml, parse, Node, MATHML_ATTRIBUTES, MATHML_ELEMENTS};
use xform3d::steps::Derivation;

const MATHML_NS: &str = "http://www.w3.org/1998/Math/MathML";

/// The derivation as the page gets it (drawn as MathML at the boundary).
fn derive(half: &str, request: serde_json::Value) -> Option<Derivation> {
    match half {
        "transform" => compute(request).ok(),
        "rotation" => compute_rotation(request).ok(),
        _ => compute_interpolation(request).ok().map(|i| i.derivation),
    }
    .map(Derivation::draw)
}

/// Well-formed XML, in the MathML namespace, the writer's MathML Core elements and attributes
/// only (those the page's sanitizer keeps), no `merror`.
fn check_mathml(markup: &str) -> Result<(), String> {
    let doc = roxmltree::Document::parse(markup).map_err(|e| format!("not well formed: {e}"))?;
    for node in doc.descendants().filter(|n| n.is_element()) {
        let tag = node.tag_name();
        if tag.namespace() != Some(MATHML_NS)
            || tag.name() == "merror"
            || !MATHML_ELEMENTS.contains(&tag.name())
        {
            return Err(format!("<{}> is not MathML Core", tag.name()));
        }
        if let Some(a) = node
            .attributes()
            .find(|a| a.namespace().is_some() || !MATHML_ATTRIBUTES.contains(&a.name()))
        {
            return Err(format!(
                "<{}> has the attribute {}, which the sanitizer drops",
                tag.name(),
                a.name()
            ));
        }
    }
    if doc.root_element().tag_name().name() != "math" {
        return Err("the root is not <math>".into());
    }
    Ok(())
}

/// Parses strictly, renders valid MathML, and the LaTeX rendering reads back as the same tree.
fn check_formula(latex: &str) -> Result<Node, String> {
    let node = parse(latex).map_err(|e| format!("{e} in {latex}"))?;
    let again = node.latex();
    let back = parse(&again).map_err(|e| format!("its LaTeX {again} does not parse: {e}"))?;
    if back != node {
        return Err(format!("{latex} → {again} reads back as another tree"));
    }
    check_mathml(&node.mathml(true)).map_err(|e| format!("{e} in the MathML of {latex}"))?;
    if node.text().is_empty() {
        return Err(format!("{latex} has no text form"));
    }
    Ok(node)
}

/// A formula built by an operation: no template failed (no error node), its LaTeX parses
/// strictly and writes back the same (a fixed point), its MathML is valid MathML Core, and it has
/// a text form.
fn check_node(node: &Node) -> Result<(), String> {
    let mathml = node.mathml(true);
    if mathml.contains("<merror>") {
        return Err(format!("a template did not parse: {node:?}"));
    }
    let latex = node.latex();
    let back = parse(&latex).map_err(|e| format!("its LaTeX {latex} does not parse: {e}"))?;
    if back.latex() != latex {
        return Err(format!("{latex} → {} is not a fixed point", back.latex()));
    }
    check_mathml(&mathml).map_err(|e| format!("{e} in the MathML of {latex}"))?;
    if node.text().is_empty() {
        return Err(format!("{latex} has no text form"));
    }
    Ok(())
}

/// A sentence's every slot has its argument and every argument a slot (recursively).
fn check_sentence(s: &xform3d::messages::sentence::Sentence) -> Result<(), String> {
    let slots: std::collections::BTreeSet<usize> = (0..10)
        .filter(|k| s.id.contains(&format!("{{{k}}}")))
        .collect();
    if slots != (0..s.args.len()).collect() {
        return Err(format!(
            "{:?} has slots {slots:?} for {} arguments",
            s.id,
            s.args.len()
        ));
    }
    for a in &s.args {
        if let xform3d::messages::sentence::Part::Say(inner) = a {
            check_sentence(inner)?;
        }
    }
    s.more.iter().try_for_each(check_sentence)
}

/// Every formula and result label of a derivation; the count of formulas checked.
fn check_derivation(d: &Derivation) -> Result<usize, String> {
    let mut n = 0;
    for s in d.warnings.iter().chain(&d.conventions) {
        check_sentence(s)?;
    }
    for step in &d.steps {
        check_sentence(&step.title)?;
        check_sentence(&step.explanation)?;
        for f in [&step.symbolic, &step.numeric] {
            if !f.is_empty() {
                check_node(f).map_err(|e| format!("step {:?}: {e}", step.title))?;
                n += 1;
            }
        }
        for m in step.mathml.iter().flatten().flatten() {
            check_mathml(m).map_err(|e| format!("step {:?}: {e}", step.title))?;
        }
        // The pieces are the formula, cut only at the top level: their LaTeX, put back
        // together, reads as the formula's own (spaces aside).
        for f in [&step.symbolic, &step.numeric] {
            if f.is_empty() {
                continue;
            }
            let latex = |p: &&[Node]| match p {
                [one] => one.latex(),
                _ => Node::Row(p.to_vec()).latex(),
            };
            let joined: String = f.pieces().iter().flatten().map(latex).collect();
            let squeeze = |t: &str| {
                t.replace(['\\', ' '], "")
                    .replace("quad", "")
                    .replace("begin{gathered}", "")
                    .replace("end{gathered}", "")
            };
            if squeeze(&joined) != squeeze(&f.latex()) {
                return Err(format!(
                    "step {:?}: its pieces {joined} are not its formula {}",
                    step.title,
                    f.latex()
                ));
            }
        }
        if step.mathml.len() != 1 + usize::from(!step.numeric.is_empty()) {
            return Err(format!("step {:?} lacks its MathML", step.title));
        }
    }
    for r in &d.results {
        check_formula(&format!("{} =", r.label)).map_err(|e| format!("result label: {e}"))?;
        check_mathml(&r.mathml).map_err(|e| format!("result {}: {e}", r.label))?;
        n += 1;
    }
    Ok(n)
}

/// The request with every number-like text leaf replaced by `value`.
fn with_numbers(v: &serde_json::Value, value: &str) -> serde_json::Value {
    match v {
        serde_json::Value::String(s) if s.trim().parse::<f64>().is_ok() => value.into(),
        serde_json::Value::Array(a) => a.iter().map(|x| with_numbers(x, value)).collect(),
        serde_json::Value::Object(o) => o
            .iter()
            .map(|(k, x)| (k.clone(), with_numbers(x, value)))
            .collect(),
        other => other.clone(),
    }
}

fn with_options(
    v: &serde_json::Value,
    exact: bool,
    wxyz: bool,
    precision: u32,
) -> serde_json::Value {
    let mut v = v.clone();
    v["options"]["exact"] = exact.into();
    v["options"]["quat_order"] = (if wxyz { "wxyz" } else { "xyzw" }).into();
    v["options"]["precision"] = precision.into();
    v
}

#[test]
fn every_formula_of_every_panel_parses_and_renders_as_mathml_core() {
    let mut formulas = 0;
    let mut derivations = 0;
    let mut failures = Vec::new();
    for p in &homework() {
        let mut requests = Vec::new();
        for exact in [true, false] {
            for wxyz in [false, true] {
                for precision in [6, 15] {
                    requests.push(with_options(&p.request, exact, wxyz, precision));
                }
            }
        }
        for extreme in ["1e-7", "3.6e17", "1e-300", "-0", "1e15", "-123456.789"] {
            requests.push(with_numbers(&p.request, extreme));
            requests.push(with_options(
                &with_numbers(&p.request, extreme),
                false,
                true,
                15,
            ));
        }
        for request in requests {
            // Extreme inputs may be refused (P1 = P2, a zero quaternion): refused is fine here.
            let Some(d) = derive(&p.half, request) else {
                continue;
            };
            derivations += 1;
            match check_derivation(&d) {
                Ok(n) => formulas += n,
                Err(e) => failures.push(format!("{}: {e}", p.id)),
            }
        }
    }
    println!("math: {formulas} formulas of {derivations} derivations parsed and rendered");
    assert!(
        failures.is_empty(),
        "{} failures, first: {:#?}",
        failures.len(),
        &failures[..failures.len().min(5)]
    );
    assert!(
        derivations > 700 && formulas > 9_000,
        "too few checked: {derivations}, {formulas}"
    );
}

/// The same for every lecture example of the page's schema (the panels the homework set does not
/// cover, the viewing ones among them), in decimals and exact forms.
#[test]
fn every_formula_of_every_lecture_example_parses_and_renders_as_mathml_core() {
    use xform3d::schema::SCHEMA;
    let mut checked = 0;
    for p in SCHEMA.panels {
        let (_, list) = SCHEMA.examples.iter().find(|(id, _)| *id == p.id).unwrap();
        for (name, state) in *list {
            let state: serde_json::Value = serde_json::from_str(state).unwrap();
            let points = state
                .get("points")
                .cloned()
                .unwrap_or_else(forms::one_point);
            for exact in [true, false] {
                let op = forms::example_operation(p, &state["editor"]);
                let options = serde_json::json!({ "angle_unit": "deg", "exact": exact });
                let d = forms::derive(p.half, op, points.clone(), options)
                    .unwrap_or_else(|e| panic!("{}: “{name}”: {e:?}", p.id))
                    .draw();
                check_derivation(&d).unwrap_or_else(|e| panic!("{}: “{name}”: {e}", p.id));
                checked += 1;
            }
        }
    }
    assert!(checked >= 2 * 58, "{checked}");
}

#[test]
fn malformed_latex_is_refused_by_name() {
    for (latex, cause) in [
        ("x^2^3", "double superscript"),
        ("{1 \\times 10^{-7}^\\circ", "double superscript"),
        ("\\frac{1}", "missing"),
        ("\\left( x", "\\right"),
        ("x \\right)", "unexpected"),
        (
            "\\begin{bmatrix} 1 & 2 \\\\ 3 \\end{bmatrix}",
            "different lengths",
        ),
        ("\\begin{bmatrix} 1 \\end{pmatrix}", "does not match"),
        ("\\foo", "unknown command"),
        ("a}", "unexpected"),
        ("\\text{a$b}", "special character"),
        ("x_", "missing"),
    ] {
        let e = parse(latex).expect_err(latex);
        assert!(e.message.contains(cause), "{latex}: {e}");
    }
}

#[test]
fn an_unparsable_formula_is_shown_as_an_error_with_its_text_not_dropped() {
    let m = mathml("x^2^3 <b>", true);
    assert!(
        m.contains("<merror><mtext>x^2^3 &lt;b&gt;</mtext></merror>"),
        "{m}"
    );
    assert!(roxmltree::Document::parse(&m).is_ok());
}

#[test]
fn the_renderers_agree_on_a_lecture_formula() {
    let node = parse("R_x(\\theta) = \\begin{bmatrix} 1 & 0 \\\\ 0 & \\cos\\theta \\end{bmatrix},\\quad q^{-1} = \\frac{q^*}{\\lVert q \\rVert^2}").unwrap();
    assert_eq!(
        node.text(),
        "R_x(θ) = [[1, 0], [0, cos θ]], q^(−1) = (q^*)/(‖q‖^2)"
    );
    let m = node.mathml(true);
    assert!(m.starts_with("<math xmlns='http://www.w3.org/1998/Math/MathML' display='block'>"));
    // Quotes in text are escaped, so `='` only opens an attribute's value (the page counts them)
    // and the JSON answer needs no escapes in its MathML.
    let quoted = xform3d::steps::math::Node::Text("f='x' \"y\"".into()).mathml(false);
    assert!(
        quoted.contains("<mtext>f=&apos;x&apos; &quot;y&quot;</mtext>"),
        "{quoted}"
    );
    check_mathml(&quoted).unwrap();
    assert!(m.contains("<msub><mi>R</mi><mi>x</mi></msub>"), "{m}");
    assert!(
        m.contains(
            "<mrow><mo fence='true'>[</mo><mtable class='matrix'><mtr><mtd><mn>1</mn></mtd>"
        ),
        "{m}"
    );
    // cos θ with TeX's thin space after the function name; none before a parenthesis.
    assert!(
        m.contains("<mi>cos</mi><mo lspace='0' rspace='0.1667em'>\u{2061}</mo><mi>θ</mi>"),
        "{m}"
    );
    let slerp = parse("\\operatorname{slerp}(q_1, -q_2, t) - 1")
        .unwrap()
        .mathml(true);
    assert!(
        slerp.contains(
            "<mi>slerp</mi><mo>\u{2061}</mo><mo stretchy='false' lspace='0' rspace='0'>(</mo>"
        ),
        "{slerp}"
    );
    // The unary minus is drawn close to its operand, the binary one spaced.
    assert!(
        slerp.contains("<mo>,</mo><mo lspace='0' rspace='0'>−</mo><msub>"),
        "{slerp}"
    );
    assert!(slerp.contains("<mo>−</mo><mn>1</mn>"), "{slerp}");
    assert!(
        m.contains("<mfrac><msup><mi>q</mi><mo>*</mo></msup>"),
        "{m}"
    );
    assert_eq!(parse(&node.latex()).unwrap(), node);
}

#[test]
fn a_negative_number_is_one_mn_so_a_sign_flip_changes_only_text() {
    let show = |x: f64| {
        let number = xform3d::base::format::Display {
            precision: 6,
            exact: false,
        }
        .node(x);
        xform3d::formula!("\\cos\\theta = #", number)
    };
    let (minus, plus) = (show(-0.5373), show(0.5373));
    let (m, p) = (minus.mathml(true), plus.mathml(true));
    assert!(m.contains("<mo>=</mo><mn>−0.5373</mn></math>"), "{m}");
    assert!(p.contains("<mo>=</mo><mn>0.5373</mn></math>"), "{p}");
    // The same elements: the page (render.js, retext) sets the new text in place.
    fn skeleton(s: &str) -> Vec<&str> {
        s.split('<')
            .map(|t| t.split('>').next().unwrap_or(""))
            .collect()
    }
    assert_eq!(skeleton(&m), skeleton(&p));
    // Inside a matrix too, and in scientific notation; in the other renderers the tree is as
    // before (LaTeX's minus is `-`, and it reads back as the same tree).
    let tiny = xform3d::base::format::Display {
        precision: 6,
        exact: false,
    }
    .node(-3.2e-9);
    let node = xform3d::formula!("\\begin{bmatrix} # & 1 \\end{bmatrix}", tiny);
    let mm = node.mathml(true);
    assert!(
        mm.contains(
            "<mtd><mn>−3.2</mn><mo>×</mo><msup><mn>10</mn><mrow><mn>−9</mn></mrow></msup></mtd>"
        ) || mm.contains("<mtd><mn>−3.2</mn><mo>×</mo><msup><mn>10</mn><mn>−9</mn></msup></mtd>"),
        "{mm}"
    );
    assert!(!mm.contains("<mo lspace='0' rspace='0'>−</mo><mn>"), "{mm}");
    check_node(&node).unwrap();
    check_node(&minus).unwrap();
    assert_eq!(minus.text(), "cos θ = −0.5373");
    let latex = minus.latex();
    assert!(
        latex.ends_with("=-0.5373") && !latex.contains('−'),
        "{latex}"
    );
    // A unary minus before anything but a number stays an operator.
    let slerp = parse("\\operatorname{slerp}(q_1, -q_2, t)")
        .unwrap()
        .mathml(true);
    assert!(
        slerp.contains("<mo lspace='0' rspace='0'>−</mo><msub>"),
        "{slerp}"
    );
}

#[test]
fn a_tiny_angle_is_one_superscript_in_every_renderer() {
    // The scientific form is a node in a hole, so the degree sign is one script on all of it.
    let number = xform3d::base::format::Display {
        precision: 6,
        exact: false,
    }
    .node(1e-7);
    let node = xform3d::formula!("#^\\circ", number);
    check_node(&node).unwrap();
    assert_eq!(node.text(), "(1 × 10^(−7))°");
}
