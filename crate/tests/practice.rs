//! Practice exercises held to the panels: for every panel with exercises and every level, 1,000
//! seeds each give an exercise whose state, read as the page's editor reads it and computed by
//! the panel, gives the exercise's answer (written by the generator from exact cosines and
//! closed forms, an independent path); every entry of the answer has an exact form; no exercise
//! is degenerate unless its level asks for it (the identity, a gimbal lock, d = 0 outside the
//! 7-matrix method's level 3); the same seed gives the same exercise, in either angle unit.
//! (Native only, as the schema tests.)
#![cfg(not(target_arch = "wasm32"))]

mod forms;

use forms::{derive, example_operation};
use serde_json::{json, Value};
use xform3d::base::exact::exact;
use xform3d::base::units::AngleUnit;
use xform3d::exercises::{exercise, PANELS};
use xform3d::practice::LEVELS;
use xform3d::schema::SCHEMA;
use xform3d::steps::{Derivation, Value as Shown};

const SEEDS: u32 = 1000;

/// The panel's first result, row by row (a quaternion as x, y, z, w).
fn first(d: &Derivation) -> Vec<Vec<f64>> {
    rows_of(&d.results[0].value)
}

/// The result an exercise is checked against, by its key.
fn asked(d: &Derivation, key: &str) -> Vec<Vec<f64>> {
    rows_of(d.by_key(key).unwrap_or_else(|| panic!("no result {key}")))
}

fn rows_of(v: &Shown) -> Vec<Vec<f64>> {
    match v {
        Shown::Matrix { rows, .. } => rows.clone(),
        Shown::Quaternion { xyzw, .. } => vec![xyzw.to_vec()],
        Shown::Vector { values, .. } => values.iter().map(|&v| vec![v]).collect(),
        Shown::Scalar { value, .. } => vec![vec![*value]],
    }
}

fn computed(panel: &str, state: &Value, unit: &str) -> Derivation {
    let p = SCHEMA.panels.iter().find(|p| p.id == panel).unwrap();
    let op = example_operation(p, &state["editor"]);
    derive(
        p.half,
        op.clone(),
        state["points"].clone(),
        json!({ "angle_unit": unit, "exact": true }),
    )
    .unwrap_or_else(|e| panic!("{panel}: {op} does not compute: {e:?}"))
}

/// The step values of a derivation by key (`d` of the 7-matrix method).
fn value(d: &Derivation, key: &str) -> Option<Vec<f64>> {
    d.steps
        .iter()
        .flat_map(|s| s.values.iter())
        .find(|n| n.key == key)
        .map(|n| match &n.value {
            Shown::Scalar { value, .. } => vec![*value],
            Shown::Vector { values, .. } | Shown::Quaternion { values, .. } => values.clone(),
            Shown::Matrix { rows, .. } => rows.iter().flatten().copied().collect(),
        })
}

fn is_identity(rows: &[Vec<f64>]) -> bool {
    rows.iter().enumerate().all(|(i, r)| {
        r.iter()
            .enumerate()
            .all(|(j, &x)| x == f64::from(u8::from(i == j)))
    })
}

#[test]
fn every_exercise_computes_to_its_answer_with_an_exact_form() {
    // The generator's answer and the panel's result are two computations of the same exact
    // value: each entry is a sum of at most 7 products of entries ≤ 5 in size, every operation
    // rounding once, so they differ by far less than 64 ε·max(1, |x|).
    let tol = |x: f64| 64.0 * f64::EPSILON * x.abs().max(1.0);
    let mut checked = 0;
    let mut worst = 0.0f64;
    for panel in PANELS {
        for level in 1..=LEVELS {
            for seed in 0..SEEDS {
                let e = exercise(panel, level, seed, AngleUnit::Deg, false).unwrap();
                let state: Value = serde_json::from_str(&e.state).unwrap();
                let d = computed(panel, &state, "deg");
                let got = asked(&d, &e.key);
                let want = &e.answer;
                let said = e.statement.text();
                assert_eq!(got.len(), want.len(), "{panel} {level} {seed}: {said}");
                for (g, w) in got.iter().flatten().zip(want.iter().flatten()) {
                    assert!((g - w).abs() <= tol(*w), "{panel} level {level} seed {seed}: {said}\n panel {got:?}\n answer {want:?}");
                    worst = worst.max((g - w).abs() / (f64::EPSILON * w.abs().max(1.0)));
                    let whole = (w - w.round()).abs() <= 1e-12;
                    assert!(whole || exact(*w).is_some(), "{panel} level {level} seed {seed}: {said}: {w} has no exact form ({want:?})");
                }
                assert!(
                    !is_identity(want),
                    "{panel} level {level} seed {seed}: the identity ({said})"
                );
                for piece in e.formula.iter().flatten() {
                    let doc = roxmltree::Document::parse(piece).unwrap_or_else(|err| {
                        panic!("{panel} {level} {seed}: the givens' MathML: {err}")
                    });
                    assert_eq!(doc.root_element().tag_name().name(), "math");
                }
                assert!(
                    !d.warnings.iter().any(|w| w.text().contains("gimbal")),
                    "{panel} level {level} seed {seed}: gimbal lock ({said})"
                );
                if *panel == "arbitrary_axis" {
                    let zero = value(&d, "d").is_some_and(|v| v[0].abs() < 1e-12);
                    assert_eq!(
                        zero,
                        level == 3,
                        "{panel} level {level} seed {seed}: d = 0 is level 3's case ({said})"
                    );
                }
                checked += 1;
            }
        }
    }
    println!("practice: {checked} exercises of {} panels computed to their answers; worst {worst:.2} ε (tolerance 64 ε)", PANELS.len());
    assert_eq!(checked, PANELS.len() * usize::from(LEVELS) * SEEDS as usize);
}

#[test]
fn the_same_seed_gives_the_same_exercise_and_radians_give_the_same_answer() {
    for panel in PANELS {
        for level in 1..=LEVELS {
            let mut states = std::collections::BTreeSet::new();
            for seed in 0..50 {
                let a = exercise(panel, level, seed, AngleUnit::Deg, false).unwrap();
                let b = exercise(panel, level, seed, AngleUnit::Deg, false).unwrap();
                assert_eq!(
                    (&a.state, a.statement.text(), &a.answer),
                    (&b.state, b.statement.text(), &b.answer)
                );
                states.insert(a.state.clone());
                // In radians: pi/3 where degrees have 60; the same answer.
                let r = exercise(panel, level, seed, AngleUnit::Rad, false).unwrap();
                // The same answer, except angles asked for, which are in the unit.
                if r.key.starts_with("euler.") {
                    let deg: Vec<f64> = r.answer.iter().flatten().map(|x| x.to_degrees()).collect();
                    assert!(
                        deg.iter()
                            .zip(a.answer.iter().flatten())
                            .all(|(x, y)| (x - y).abs() < 1e-9),
                        "{panel} {level} {seed}"
                    );
                } else {
                    assert_eq!(r.answer, a.answer, "{panel} {level} {seed}");
                }
                let d = computed(panel, &serde_json::from_str(&r.state).unwrap(), "rad");
                for (g, w) in asked(&d, &r.key)
                    .iter()
                    .flatten()
                    .zip(r.answer.iter().flatten())
                {
                    assert!(
                        (g - w).abs() <= 64.0 * f64::EPSILON * w.abs().max(1.0),
                        "{panel} {level} {seed} in radians: {}: {:?} vs {:?}",
                        r.state,
                        first(&d),
                        r.answer
                    );
                }
            }
            // Fresh exercises: 50 seeds give many different ones.
            assert!(
                states.len() >= 10,
                "{panel} level {level}: only {} different exercises in 50 seeds",
                states.len()
            );
        }
    }
}

#[test]
fn a_bad_level_or_panel_is_refused_by_name() {
    for level in [0, 4, 255] {
        let e = exercise("rotate", level, 1, AngleUnit::Deg, false).unwrap_err();
        assert_eq!(e.field, "level");
    }
    let e = exercise("nowhere", 1, 1, AngleUnit::Deg, false).unwrap_err();
    assert_eq!(e.field, "panel");
    assert!(
        SCHEMA
            .panels
            .iter()
            .filter(|p| PANELS.contains(&p.id))
            .count()
            == PANELS.len()
    );
}

#[test]
fn where_order_is_the_lesson_the_other_order_gives_another_answer() {
    // The chain with its items reversed, Euler angles composed the other way (intrinsic ↔
    // extrinsic), a quaternion product's factors swapped: computed by the panels, never the
    // exercise's answer (nor −q), so that the checker can name the mistake.
    let differs = |a: &[Vec<f64>], b: &[Vec<f64>]| {
        a.iter()
            .flatten()
            .zip(b.iter().flatten())
            .any(|(x, y)| (x - y).abs() > 1e-9)
    };
    for seed in 0..300 {
        for level in 1..=LEVELS {
            let e = exercise("chain", level, seed, AngleUnit::Deg, false).unwrap();
            let mut state: Value = serde_json::from_str(&e.state).unwrap();
            state["editor"]["items"].as_array_mut().unwrap().reverse();
            assert!(
                differs(&first(&computed("chain", &state, "deg")), &e.answer),
                "chain {level} {seed}"
            );
            if level > 1 {
                let e = exercise("euler", level, seed, AngleUnit::Deg, false).unwrap();
                let mut state: Value = serde_json::from_str(&e.state).unwrap();
                let seq = state["editor"]["sequence"].as_str().unwrap().to_string();
                let other: String = seq
                    .chars()
                    .map(|c| {
                        if c.is_ascii_uppercase() {
                            c.to_ascii_lowercase()
                        } else {
                            c.to_ascii_uppercase()
                        }
                    })
                    .collect();
                state["editor"]["sequence"] = json!(other);
                assert!(
                    differs(&first(&computed("euler", &state, "deg")), &e.answer),
                    "euler {level} {seed}"
                );
            }
        }
        for level in [1, 3] {
            let e = exercise("algebra", level, seed, AngleUnit::Deg, false).unwrap();
            let mut state: Value = serde_json::from_str(&e.state).unwrap();
            let (p, q) = (state["editor"]["p"].clone(), state["editor"]["q"].clone());
            state["editor"]["p"] = q;
            state["editor"]["q"] = p;
            let swapped = first(&computed("algebra", &state, "deg"));
            let negated: Vec<Vec<f64>> = swapped
                .iter()
                .map(|r| r.iter().map(|x| -x).collect())
                .collect();
            assert!(
                differs(&swapped, &e.answer) && differs(&negated, &e.answer),
                "algebra {level} {seed}"
            );
        }
    }
}
