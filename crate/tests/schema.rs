//! The page's schema (crate/src/schema.rs) held to the core: the committed web/src/schema.json is
//! the one the core writes; every form computes with its defaults; every field id is the one
//! the core reads (a bad value there is named by that id); every choice's value is read; every
//! lecture example computes. (Native only: the schema is read by the page at build time.)
#![cfg(not(target_arch = "wasm32"))]

mod forms;

use forms::{default, example_operation, form, one_point, operation, read_json, run, values};
use serde_json::{json, Map, Value};
use xform3d::schema::{self, Field, Half, Kind, SCHEMA};

#[test]
fn the_committed_schema_is_the_one_the_core_writes() {
    let written = schema::json().expect("schema");
    let committed = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../web/src/schema.json"
    ))
    .unwrap_or_default();
    assert!(
        committed == written,
        "web/src/schema.json is not the core's schema: run\n  cargo run -p xform3d --example schema > web/src/schema.json"
    );
}

#[test]
fn every_form_computes_with_its_defaults_under_every_choice() {
    let forms = SCHEMA.transforms.iter().chain(SCHEMA.rotations);
    for form in forms {
        let mut tried = 0;
        // Each choice of each select, the others at their defaults.
        let choices: Vec<(Option<&str>, &str)> = std::iter::once((None, ""))
            .chain(
                form.fields
                    .iter()
                    .filter(|f| f.kind == Kind::Select)
                    .flat_map(|f| f.options.iter().map(move |(value, _)| (Some(f.id), *value))),
            )
            .collect();
        for (id, value) in choices {
            let mut over = Map::new();
            if let Some(id) = id {
                over.insert(id.into(), json!(value));
            }
            let v = values(form, &over);
            let r = run(form.half, operation(form, &v), one_point());
            assert!(r.is_ok(), "{} with {:?} = {value}: {r:?}", form.tag, id);
            tried += 1;
        }
        assert!(tried >= 1);
    }
    for k in SCHEMA.keyframes {
        let keys: Vec<Value> = [k, k]
            .iter()
            .map(|f| operation(f, &values(f, &Map::new())))
            .collect();
        let op =
            json!({ "keys": keys, "t": SCHEMA.interpolation.t, "sequence": "ZYX", "samples": 11 });
        let r = run(Half::Interpolation, op, Value::Null);
        assert!(r.is_ok(), "keyframes {}: {r:?}", k.tag);
    }
}

/// The leaves of a value, by their ids under `id` (`d.x`, `rows.1.2`, `angles.0`, `q.w`).
fn leaves(f: &Field, v: &Value) -> Vec<(String, Vec<usize>)> {
    let xyz = |i: usize| ["x", "y", "z", "w"][i].to_owned();
    match (f.kind, v) {
        (Kind::Vec3 | Kind::Quat4, Value::Array(a)) => (0..a.len())
            .map(|i| (format!("{}.{}", f.id, xyz(i)), vec![i]))
            .collect(),
        (Kind::Angles3, Value::Array(a)) => (0..a.len())
            .map(|i| (format!("{}.{i}", f.id), vec![i]))
            .collect(),
        (Kind::Matrix3 | Kind::Matrix4, Value::Array(rows)) => rows
            .iter()
            .enumerate()
            .flat_map(|(i, r)| {
                (0..r.as_array().map_or(0, Vec::len))
                    .map(move |j| (format!("{}.{i}.{j}", f.id), vec![i, j]))
            })
            .collect(),
        _ => vec![(f.id.to_owned(), vec![])],
    }
}

fn set(v: &mut Value, path: &[usize], to: &str) {
    match path.split_first() {
        None => *v = json!(to),
        Some((i, rest)) => set(&mut v[*i], rest, to),
    }
}

#[test]
fn every_field_id_is_the_one_the_core_reads_and_names() {
    for form in SCHEMA.transforms.iter().chain(SCHEMA.rotations) {
        // Every condition that shows the field, so that it is sent.
        for f in form.fields {
            let mut over = Map::new();
            if let Some(w) = &f.when {
                over.insert(w.field.into(), json!(w.is[0]));
            }
            let mut v = values(form, &over);
            if f.kind == Kind::Select {
                v.insert(f.id.into(), json!("no_such_choice"));
                let r = run(form.half, operation(form, &v), one_point());
                assert!(
                    matches!(&r, Err(e) if e.starts_with("request")),
                    "{}.{}: an unknown choice must not be accepted: {r:?}",
                    form.tag,
                    f.id
                );
                // …and every value the core reads is offered (serde lists them in its error).
                let said = r.unwrap_err();
                assert_eq!(
                    offered(f),
                    choices_read(&said),
                    "{}.{}: the choices offered",
                    form.tag,
                    f.id
                );
                continue;
            }
            for (leaf, path) in leaves(f, &v[f.id].clone()) {
                let mut w = v.clone();
                set(w.get_mut(f.id).unwrap(), &path, "2*/");
                let r = run(form.half, operation(form, &w), one_point());
                // A paste box names itself; every other leaf is named by its own id.
                let named = r.as_ref().err().map(String::as_str);
                assert!(
                    named == Some(leaf.as_str()) || named == Some(f.id),
                    "{}: {leaf} set to “2*/” was named {named:?}",
                    form.tag
                );
            }
        }
    }
}

#[test]
fn every_panel_is_in_a_group_and_every_lecture_example_computes() {
    let mut examples = 0;
    for p in SCHEMA.panels {
        assert!(SCHEMA.groups.iter().any(|(g, _)| *g == p.group), "{}", p.id);
        let (_, list) = SCHEMA
            .examples
            .iter()
            .find(|(id, _)| *id == p.id)
            .unwrap_or_else(|| panic!("panel {} has no lecture example", p.id));
        for (name, state) in *list {
            let state: Value = serde_json::from_str(state).expect(name);
            let points = state.get("points").cloned().unwrap_or_else(one_point);
            let r = run(p.half, example_operation(p, &state["editor"]), points);
            assert!(r.is_ok(), "{}: “{name}”: {r:?}", p.id);
            examples += 1;
        }
    }
    for (id, _) in SCHEMA.examples {
        assert!(
            SCHEMA.panels.iter().any(|p| p.id == *id),
            "examples for no panel {id}"
        );
    }
    // None of the lecture's 58 examples is lost, and every example ran: each list belongs to a
    // panel, and each panel ran its list.
    assert!(examples >= 58, "{examples} lecture examples");
    assert_eq!(
        examples,
        SCHEMA
            .examples
            .iter()
            .map(|(_, list)| list.len())
            .sum::<usize>()
    );
}

#[test]
fn a_scale_about_the_origin_ignores_the_fixed_point_and_about_a_point_needs_one() {
    let origin = run(
        Half::Transform,
        json!({ "op": "scale", "s": ["2", "2", "2"], "about": "origin", "fixed": ["x", "y", "z"] }),
        one_point(),
    );
    assert_eq!(origin, Ok(()));
    let fixed = run(
        Half::Transform,
        json!({ "op": "scale", "s": ["2", "2", "2"], "about": "fixed" }),
        one_point(),
    );
    assert_eq!(fixed, Err("fixed.x".to_owned()));
}

/// The values a serde enum accepts, from its error for an unknown one ("…, expected `a` or `b`").
fn choices_read(said: &str) -> Vec<&str> {
    let expected = said.split(", expected").nth(1).unwrap_or("");
    let mut read: Vec<&str> = expected.split('`').skip(1).step_by(2).collect();
    read.sort_unstable();
    read
}

fn offered(f: &Field) -> Vec<&'static str> {
    let mut v: Vec<&str> = f.options.iter().map(|(o, _)| *o).collect();
    v.sort_unstable();
    v
}

#[test]
fn the_conventions_bar_offers_what_the_core_reads_and_starts_at_its_defaults() {
    use xform3d::export::Format;
    use xform3d::operation::Options;
    let c = &SCHEMA.conventions;
    for f in c.options {
        match f.kind {
            Kind::Select => {
                let e = read_json::<Options>(json!({ f.id: "no_such_choice" }))
                    .unwrap_err()
                    .to_string();
                assert_eq!(offered(f), choices_read(&e), "options.{}", f.id);
                // The default is what the core assumes when the page sends nothing.
                let read = read_json::<Options>(json!({ f.id: default(f) })).unwrap();
                assert_eq!(
                    format!("{read:?}"),
                    format!("{:?}", Options::default()),
                    "options.{}",
                    f.id
                );
            }
            Kind::Checkbox => {
                assert!(read_json::<Options>(json!({ f.id: default(f) })).is_ok());
            }
            Kind::Number => {
                let v = default(f).as_u64().unwrap();
                assert!(
                    (1..=SCHEMA.limits.precision_max as u64).contains(&v),
                    "options.{}",
                    f.id
                );
                let o: Options = read_json(json!({ f.id: v })).unwrap();
                assert_eq!(o.display().precision as u64, v);
            }
            other => panic!("options.{} is a {other:?}", f.id),
        }
    }
    let e = read_json::<Format>(json!("no_such_format"))
        .unwrap_err()
        .to_string();
    assert_eq!(offered(&c.copy), choices_read(&e), "the copy formats");
    // The bar's product: Hamilton's p·q, or the lecture's qq′ (the algebra panel's two products).
    let algebra = form("algebra");
    let kinds = offered(&algebra.fields[0]);
    assert!(kinds.contains(&"product") && kinds.contains(&"lecture_product"));
    let product = c.ui.iter().find(|f| f.id == "product").unwrap();
    assert_eq!(offered(product), ["hamilton", "lecture"]);
    // The bar's Euler sequence is one the core reads.
    let sequence = c.ui.iter().find(|f| f.id == "sequence").unwrap();
    let v = values(
        form("euler"),
        &Map::from_iter([("sequence".to_owned(), default(sequence))]),
    );
    assert_eq!(
        run(Half::Transform, operation(form("euler"), &v), one_point()),
        Ok(())
    );
}

/// Each panel's first load is the lean build of its menu group, a Cargo feature of the group's
/// name that holds the panel's operation (with its half's export), and for a composite every
/// operation of the example it opens with. The full build (`extra`) holds every group, so the
/// second module computes whatever a lean build leaves to it.
#[test]
fn every_panel_first_loads_a_build_that_computes_it() {
    let manifest = include_str!("../Cargo.toml");
    let features: Vec<(&str, &str)> = manifest
        .split("[features]")
        .nth(1)
        .expect("[features]")
        .split("\n[")
        .next()
        .unwrap_or("")
        .lines()
        .filter_map(|l| l.split_once(" = "))
        .collect();
    let feature = |name: &str| {
        features
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| *v)
            .unwrap_or_else(|| panic!("no Cargo feature {name}"))
    };
    let quoted = |name: &str| format!("\"{name}\"");
    let transform = feature("transform");
    let rotation = feature("rotation");
    let interpolation = feature("interpolation");
    let extra = feature("extra");
    for half in ["transform", "rotation", "interpolation"] {
        assert!(extra.contains(&quoted(half)), "extra lacks {half}");
    }
    for p in SCHEMA.panels {
        let group = feature(p.group);
        let (op, export, half) = match p.half {
            Half::Transform => (p.op, "compute", transform),
            Half::Rotation => (p.op, "compute-rotation", rotation),
            Half::Interpolation => ("interpolate", "", interpolation),
        };
        assert!(
            group.contains(&quoted(op)),
            "{}: feature {} = {group} lacks {op}",
            p.id,
            p.group
        );
        if !export.is_empty() {
            let own = feature(op);
            assert!(
                own.contains(&quoted(export)),
                "{}: feature {op} = {own}",
                p.id
            );
        }
        assert!(half.contains(&quoted(op)), "{}: its half lacks {op}", p.id);
        // A composite's first load holds every operation of the example it opens with: as an
        // item (its matrix), or with its steps.
        let Some((_, examples)) = SCHEMA.examples.iter().find(|(id, _)| *id == p.id) else {
            continue;
        };
        let opening: Value = serde_json::from_str(examples[0].1).unwrap();
        let mut ops = Vec::new();
        fn collect(v: &Value, ops: &mut Vec<String>) {
            match v {
                Value::Object(o) => {
                    if let Some(Value::String(op)) = o.get("op") {
                        ops.push(op.clone());
                    }
                    o.values().for_each(|v| collect(v, ops));
                }
                Value::Array(a) => a.iter().for_each(|v| collect(v, ops)),
                _ => {}
            }
        }
        collect(&opening, &mut ops);
        for op in ops {
            let item = format!("item-{op}");
            assert!(
                group.contains(&quoted(&op)) || group.contains(&quoted(&item)),
                "{}: its group's build {} lacks {op}, which the example it opens with holds",
                p.id,
                p.group
            );
            // An operation's own feature holds it as an item too.
            assert!(feature(&op).contains(&quoted(&item)), "{op}");
        }
    }
    // Every item feature is some operation's, and in the transformation half through it.
    for (name, _) in &features {
        if let Some(op) = name.strip_prefix("item-") {
            assert!(transform.contains(&quoted(op)), "{name}");
        }
    }
    assert!(rotation.contains(&quoted("convert-inputs")));
    // One lean build per menu group, and no more.
    assert_eq!(SCHEMA.groups.len(), 6);
    for (group, _) in SCHEMA.groups {
        assert!(SCHEMA.panels.iter().any(|p| p.group == *group), "{group}");
    }
}

/// The keys the page reads off a derivation (the schema's `keys`) are on the values it reads on
/// the panels' first examples: the 3D view's axis, P0, pivot and points, and the Euler angles of
/// the snippets; a panel with snippets has what they are written from.
#[test]
fn the_keys_the_page_reads_are_on_the_derivations() {
    let first = |id: &str| {
        let p = SCHEMA.panels.iter().find(|p| p.id == id).unwrap();
        let (_, list) = SCHEMA.examples.iter().find(|(i, _)| *i == id).unwrap();
        let state: Value = serde_json::from_str(list[0].1).unwrap();
        let points = state.get("points").cloned().unwrap_or_else(one_point);
        forms::derive(
            p.half,
            example_operation(p, &state["editor"]),
            points,
            json!({ "angle_unit": "deg" }),
        )
        .unwrap_or_else(|_| panic!("{id}"))
    };
    let step_keys = |d: &xform3d::steps::Derivation| -> Vec<String> {
        d.steps
            .iter()
            .flat_map(|s| s.values.iter().map(|n| n.key.clone()))
            .filter(|k| !k.is_empty())
            .collect()
    };
    let k = SCHEMA.keys;
    for (panel, keys) in [
        ("arbitrary_axis", vec![k.axis, k.p0]),
        ("rodrigues", vec![k.axis]),
        ("pivot", vec![k.pivot]),
        ("euler", vec![k.euler_angles]),
    ] {
        let d = first(panel);
        for key in keys {
            assert!(step_keys(&d).iter().any(|s| s == key), "{panel}: {key}");
        }
        assert!(
            d.results.iter().any(|r| r.key.starts_with(k.point)),
            "{panel}: its points"
        );
    }
    for p in SCHEMA.panels.iter().filter(|p| p.snippets.is_some()) {
        let d = first(p.id);
        match p.snippets {
            Some("euler") => assert!(step_keys(&d).iter().any(|s| s == k.euler_angles)),
            Some("quaternion") => assert!(matches!(
                d.results[0].value,
                xform3d::steps::Value::Quaternion { .. }
            )),
            other => panic!("{}: snippets {other:?}", p.id),
        }
    }
}

/// The schema's forms of each half are its registry's operations, name for name
/// (transformations/mod.rs and rotations/mod.rs), and its practice panels the exercise
/// registry's.
#[test]
fn the_schema_names_the_registry_s_operations() {
    let mut forms: Vec<&str> = SCHEMA
        .transforms
        .iter()
        .chain(SCHEMA.composites)
        .map(|f| f.tag)
        .collect();
    let mut registry: Vec<&str> = xform3d::operation::VARIANTS.to_vec();
    forms.sort_unstable();
    registry.sort_unstable();
    assert_eq!(forms, registry);
    let mut forms: Vec<&str> = SCHEMA.rotations.iter().map(|f| f.tag).collect();
    let mut registry: Vec<&str> = xform3d::operation::ROTATION_VARIANTS.to_vec();
    forms.sort_unstable();
    registry.sort_unstable();
    assert_eq!(forms, registry);
    assert_eq!(SCHEMA.practice, xform3d::exercises::PANELS);
}

/// Each of the bar's rewrites names a choice of the bar and two choices of a form's select, so
/// the page never sends a value the core does not read.
#[test]
fn the_bar_s_rewrites_name_real_choices() {
    assert!(!SCHEMA.conventions.rewrites.is_empty());
    for r in SCHEMA.conventions.rewrites {
        let ui = SCHEMA
            .conventions
            .ui
            .iter()
            .find(|f| f.id == r.ui)
            .expect("the bar's field");
        assert!(
            ui.options.iter().any(|(v, _)| *v == r.is),
            "{} = {}",
            r.ui,
            r.is
        );
        let form = SCHEMA
            .transforms
            .iter()
            .chain(SCHEMA.rotations)
            .find(|f| f.tag == r.op)
            .expect("the form");
        let field = form
            .fields
            .iter()
            .find(|f| f.id == r.field)
            .expect("the form's field");
        for v in [r.from, r.to] {
            assert!(
                field.options.iter().any(|(o, _)| *o == v),
                "{}.{} = {v}",
                r.op,
                r.field
            );
        }
    }
}

/// The values of `d` without a key, or sharing one within their step (or among the results).
fn unkeyed(d: &xform3d::steps::Derivation, what: &str) -> Vec<String> {
    d.steps
        .iter()
        .map(|s| (s.title.to_string(), &s.values))
        .chain(std::iter::once(("results".to_owned(), &d.results)))
        .filter_map(|(title, named)| {
            let mut keys: Vec<&str> = named.iter().map(|n| n.key.as_str()).collect();
            keys.sort_unstable();
            let twice = keys.windows(2).any(|w| w[0] == w[1]);
            (keys.iter().any(|k| k.is_empty()) || twice)
                .then(|| format!("{what}: {title}: {keys:?}"))
        })
        .collect()
}

/// Every step value of every lecture example, and of every form under each of its choices, has
/// a stable key, unique within its step, and so does every result within its derivation: the
/// checker, practice, the page and the tests find values by key, never by label or position.
#[test]
fn every_value_has_a_key() {
    let mut wrong = Vec::new();
    for p in SCHEMA.panels {
        let (_, list) = SCHEMA.examples.iter().find(|(id, _)| *id == p.id).unwrap();
        for (name, state) in *list {
            let state: Value = serde_json::from_str(state).expect(name);
            let points = state.get("points").cloned().unwrap_or_else(one_point);
            let op = example_operation(p, &state["editor"]);
            let d = forms::derive(p.half, op, points, json!({ "exact": true }))
                .unwrap_or_else(|e| panic!("{}: {name}: {e:?}", p.id));
            wrong.extend(unkeyed(&d, &format!("{}: {name}", p.id)));
        }
    }
    for form in SCHEMA.transforms.iter().chain(SCHEMA.rotations) {
        for f in form.fields.iter().filter(|f| f.kind == Kind::Select) {
            for (value, _) in f.options {
                let over: Map<String, Value> =
                    [(f.id.to_owned(), json!(value))].into_iter().collect();
                let op = operation(form, &values(form, &over));
                if let Ok(d) = forms::derive(form.half, op, one_point(), json!({})) {
                    wrong.extend(unkeyed(&d, &format!("{} {} = {value}", form.tag, f.id)));
                }
            }
        }
    }
    wrong.sort();
    wrong.dedup();
    assert!(
        wrong.is_empty(),
        "values without a key, or two with one:\n{}",
        wrong.join("\n")
    );
}
