//! The Korean catalogue (web/src/i18n/ko.json) held to what the core and the page say: every
//! message id has its Korean entry, and every entry is a message that exists.
//!
//! A message id is its English template (as in gettext). The ids come from two places:
//! - what the core says: every sentence (titles, explanations, warnings, conventions, the
//!   phrases inside them) of every lecture example and of every form under every choice, in
//!   both angle units, both quaternion orders, exact and decimal; every `say!` template in the
//!   core's source; and every error message the core gives for a bad value in any field;
//! - what the page says: every `t('…')` in web/src/*.js, every `data-i18n` text of
//!   web/index.html, and every label, hint and title of the schema.
//!
//! An entry is unused when its key is none of those strings nor a string literal of the core's
//! source (a phrase chosen by a condition, `if intrinsic { "intrinsic" } else { … }`).
//! Each Korean template has the same slots as its English one.
//! `CATALOGUE_MISSING=path cargo test --test catalogue` writes the missing ids there as JSON.
#![cfg(not(target_arch = "wasm32"))]

mod forms;

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use forms::{derive, example_operation, one_point, operation, values, Failed};
use serde_json::{json, Map, Value};
use xform3d::messages::sentence::{Part, Sentence};
use xform3d::schema::{Kind, SCHEMA};
use xform3d::steps::Derivation;

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
}

fn read(rel: &str) -> String {
    std::fs::read_to_string(root().join(rel)).unwrap_or_else(|e| panic!("{rel}: {e}"))
}

fn sentence_ids(s: &Sentence, into: &mut BTreeSet<String>) {
    if !s.id.is_empty() {
        into.insert(s.id.to_owned());
    }
    for a in &s.args {
        if let Part::Say(inner) = a {
            sentence_ids(inner, into);
        }
    }
    for m in &s.more {
        sentence_ids(m, into);
    }
}

fn derivation_ids(d: &Derivation, into: &mut BTreeSet<String>) {
    for s in &d.steps {
        sentence_ids(&s.title, into);
        sentence_ids(&s.explanation, into);
    }
    for s in d.warnings.iter().chain(&d.conventions) {
        sentence_ids(s, into);
    }
}

fn option_sets() -> Vec<Value> {
    let mut v = Vec::new();
    for unit in ["deg", "rad"] {
        for order in ["xyzw", "wxyz"] {
            for exact in [true, false] {
                v.push(json!({ "angle_unit": unit, "quat_order": order, "exact": exact }));
            }
        }
    }
    v
}

/// Every sentence the core says for the lecture examples and for every form under every choice,
/// and every message it gives for a bad value in a field.
fn said_by_the_core() -> BTreeSet<String> {
    let mut ids = BTreeSet::new();
    let keep = |r: Result<Derivation, Failed>, ids: &mut BTreeSet<String>| match r {
        Ok(d) => derivation_ids(&d, ids),
        Err(Failed::Field(e)) => sentence_ids(&e.message, ids),
        Err(Failed::Request(e)) => panic!("a request the page sends was not read: {e}"),
    };
    for options in option_sets() {
        for p in SCHEMA.panels {
            let (_, list) = SCHEMA.examples.iter().find(|(id, _)| *id == p.id).unwrap();
            for (_, state) in *list {
                let state: Value = serde_json::from_str(state).unwrap();
                let points = state.get("points").cloned().unwrap_or_else(one_point);
                let r = derive(
                    p.half,
                    example_operation(p, &state["editor"]),
                    points,
                    options.clone(),
                );
                keep(r, &mut ids);
            }
        }
        for form in SCHEMA.transforms.iter().chain(SCHEMA.rotations) {
            for f in form.fields.iter().filter(|f| f.kind == Kind::Select) {
                for (value, _) in f.options {
                    let over = Map::from_iter([(f.id.to_owned(), json!(value))]);
                    let v = values(form, &over);
                    let r = derive(form.half, operation(form, &v), one_point(), options.clone());
                    keep(r, &mut ids);
                }
            }
            // A bad value in each field, and an empty one.
            for f in form.fields {
                for bad in ["2*/", "", "0", "1e999"] {
                    let mut v = values(form, &Map::new());
                    if let Some(w) = &f.when {
                        v.insert(w.field.into(), json!(w.is[0]));
                    }
                    if f.kind == Kind::Select || f.kind == Kind::Checkbox {
                        continue;
                    }
                    set_all(v.get_mut(f.id).unwrap(), bad);
                    let r = derive(form.half, operation(form, &v), one_point(), options.clone());
                    if !matches!(r, Err(Failed::Request(_))) {
                        keep(r, &mut ids);
                    }
                }
            }
        }
    }
    ids
}

fn set_all(v: &mut Value, to: &str) {
    match v {
        Value::Array(a) => a.iter_mut().for_each(|x| set_all(x, to)),
        Value::String(_) => *v = json!(to),
        _ => {}
    }
}

/// The string literals of Rust source: their values (escapes read), comments skipped.
fn rust_literals(src: &str) -> Vec<String> {
    placed_literals(src)
        .into_iter()
        .map(|(_, _, v)| v)
        .collect()
}

/// The string literals of Rust source with where each starts and ends (in chars).
fn placed_literals(src: &str) -> Vec<(usize, usize, String)> {
    let mut out = Vec::new();
    let b: Vec<char> = src.chars().collect();
    let mut i = 0;
    while i < b.len() {
        let c = b[i];
        if c == '/' && b.get(i + 1) == Some(&'/') {
            while i < b.len() && b[i] != '\n' {
                i += 1;
            }
        } else if c == '\'' {
            // A char literal ('"', '\'', '\u{2212}') or a lifetime.
            if b.get(i + 1) == Some(&'\\') {
                i += 2;
                while i < b.len() && b[i] != '\'' {
                    i += 1;
                }
                i += 1;
            } else if b.get(i + 2) == Some(&'\'') {
                i += 3;
            } else {
                i += 1;
            }
        } else if c == 'r' && (b.get(i + 1) == Some(&'"') || b.get(i + 1) == Some(&'#')) {
            let mut j = i + 1;
            let mut hashes = 0;
            while b.get(j) == Some(&'#') {
                hashes += 1;
                j += 1;
            }
            if b.get(j) != Some(&'"') {
                i += 1;
                continue;
            }
            let close: String = std::iter::once('"')
                .chain("#".repeat(hashes).chars())
                .collect();
            let rest: String = b[j + 1..].iter().collect();
            let end = rest.find(&close).unwrap_or(rest.len());
            let start = i;
            i = j + 1 + rest[..end].chars().count() + close.chars().count();
            out.push((start, i, rest[..end].to_owned()));
        } else if c == '"' {
            let mut s = String::new();
            let start = i;
            i += 1;
            while i < b.len() && b[i] != '"' {
                if b[i] == '\\' {
                    i += 1;
                    match b.get(i) {
                        Some('n') => s.push('\n'),
                        Some('t') => s.push('\t'),
                        Some('\n') => {
                            while b.get(i + 1).is_some_and(|c| c.is_whitespace()) {
                                i += 1;
                            }
                        }
                        Some('u') => {
                            let close = (i..b.len()).find(|&k| b[k] == '}').unwrap();
                            let hex: String = b[i + 2..close].iter().collect();
                            s.extend(char::from_u32(u32::from_str_radix(&hex, 16).unwrap()));
                            i = close;
                        }
                        Some(&c) => s.push(c),
                        None => {}
                    }
                } else {
                    s.push(b[i]);
                }
                i += 1;
            }
            i += 1;
            out.push((start, i, s));
        } else {
            i += 1;
        }
    }
    out
}

fn rust_sources(dir: &Path, into: &mut Vec<(String, String)>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_sources(&p, into);
        } else if p.extension().is_some_and(|x| x == "rs") {
            into.push((
                p.display().to_string(),
                std::fs::read_to_string(&p).unwrap(),
            ));
        }
    }
}

/// Every `say!("…")` template of the core's source.
fn say_templates(sources: &[(String, String)]) -> BTreeSet<String> {
    let mut ids = BTreeSet::new();
    for (_, src) in sources {
        for (k, _) in src.match_indices("say!(") {
            if let Some(first) = rust_literals(&src[k + 5..]).into_iter().next() {
                let gap = &src[k + 5..];
                // Only a literal that is the macro's first argument.
                if gap.trim_start().starts_with('"') {
                    ids.insert(first);
                }
            }
        }
    }
    ids.remove("{0}");
    ids
}

/// The sentences of the core's source that no run above reaches (a diagnosis of the answer
/// checker, a rare error): a prose literal made into a sentence (`"…".into()`,
/// `Sentence::from("…")`, either phrase of `Sentence::from(if … { "…" } else { "…" })`) or given
/// to `FieldError::new(field, "…")`, to the checker's `verdict(kind, "…", format)` or to the
/// convert panel's `need(field, id, "…")`. The tests of a file (after `#[cfg(test)]`) are not read.
fn sentence_literals(sources: &[(String, String)]) -> BTreeSet<String> {
    let mut ids = BTreeSet::new();
    for (_, src) in sources {
        let src = src.split("#[cfg(test)]").next().unwrap_or("");
        let chars: Vec<char> = src.chars().collect();
        let text = |a: usize, b: usize| chars[a..b].iter().collect::<String>();
        for (start, end, value) in placed_literals(src) {
            let before = text(start.saturating_sub(400), start);
            let opened = |call: &str| before.rfind(call).map(|k| &before[k + call.len()..]);
            // A verdict of the answer checker (`verdict(kind, "…", format)`), "Correct." too.
            let verdict = opened("verdict(")
                .is_some_and(|between| between.len() < 40 && !between.contains(';'));
            let prose = (value.contains(' ') || verdict)
                && !value.contains('\\')
                && !value.contains('#')
                && value.chars().any(|c| c.is_lowercase());
            if !prose {
                continue;
            }
            let after = text(end, chars.len().min(end + 8));
            let into = after.trim_start().starts_with(".into()");
            let from = before.trim_end().ends_with("Sentence::from(")
                || opened("Sentence::from(").is_some_and(|between| {
                    let b = between.trim_start();
                    (b.starts_with("if ") || b.starts_with("match ")) && !b.contains(';')
                });
            let field_error = opened("FieldError::new(")
                .is_some_and(|between| between.len() < 160 && !between.contains(';'));
            // What a missing field is, for "Type {0} to convert from" (`need(field, id, "…")`).
            let need =
                opened("need(").is_some_and(|between| between.len() < 80 && !between.contains(';'));
            if into || from || field_error || verdict || need {
                ids.insert(value);
            }
        }
    }
    ids
}

/// The page's own texts: `t('…')` / `t("…")` in its scripts, `data-i18n` elements of its HTML
/// and the schema's labels, hints and titles.
fn said_by_the_page() -> BTreeSet<String> {
    let mut ids = BTreeSet::new();
    for e in std::fs::read_dir(root().join("web/src")).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "js") {
            js_t_calls(&std::fs::read_to_string(&p).unwrap(), &mut ids);
        }
    }
    let html = read("web/index.html");
    for (k, _) in html.match_indices("data-i18n") {
        let tag_start = html[..k].rfind('<').unwrap();
        let tag_end = k + html[k..].find('>').unwrap();
        if html[k..].starts_with("data-i18n-empty") {
            // The element's data-empty (what it says while it is empty).
            let tag = &html[tag_start..tag_end];
            let text = tag
                .split("data-empty=\"")
                .nth(1)
                .and_then(|r| r.split('"').next());
            ids.insert(unescape_html(
                text.expect("data-i18n-empty without a data-empty"),
            ));
        } else if html[k..].starts_with("data-i18n-label") {
            // The element's aria-label.
            let tag = &html[tag_start..tag_end];
            let label = tag
                .split("aria-label=\"")
                .nth(1)
                .and_then(|r| r.split('"').next());
            ids.insert(unescape_html(
                label.expect("data-i18n-label without an aria-label"),
            ));
        } else {
            // The element's text (it holds nothing else).
            let rest = &html[tag_end + 1..];
            let text = unescape_html(rest[..rest.find('<').unwrap()].trim());
            assert!(!text.is_empty(), "an empty data-i18n element");
            ids.insert(text);
        }
    }
    let title = html
        .split("<title>")
        .nth(1)
        .and_then(|r| r.split("</title>").next());
    ids.insert(unescape_html(title.unwrap()));
    let schema: Value = serde_json::from_str(&read("web/src/schema.json")).unwrap();
    schema_texts(&schema, None, &mut ids);
    ids
}

fn unescape_html(s: &str) -> String {
    s.replace("&amp;", "&")
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
}

/// The schema's words: every `label`, `hint`, `title`, `name`, `…_label` and `…_hint`, the second
/// element of every `options` pair, and group names. Ids, tags and values are not words.
fn schema_texts(v: &Value, key: Option<&str>, into: &mut BTreeSet<String>) {
    const WORDS: [&str; 10] = [
        "label",
        "hint",
        "title",
        "t_label",
        "name",
        "text",
        "labels",
        "note",
        "short",
        "shortest_label",
    ];
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                if k == "examples" {
                    // [[panel, [[name, state], …]], …]: the names are words, the states not.
                    for per_panel in x.as_array().into_iter().flatten() {
                        for e in per_panel
                            .get(1)
                            .and_then(Value::as_array)
                            .into_iter()
                            .flatten()
                        {
                            if let Some(n) = e.get(0).and_then(Value::as_str) {
                                into.insert(n.to_owned());
                            }
                        }
                    }
                    continue;
                }
                schema_texts(x, Some(k), into);
            }
        }
        Value::Array(a) => {
            if key == Some("options") || key == Some("groups") {
                for pair in a {
                    if let Some(w) = pair.get(1).and_then(Value::as_str) {
                        into.insert(w.to_owned());
                    } else {
                        schema_texts(pair, None, into);
                    }
                }
            } else {
                for x in a {
                    schema_texts(x, key, into);
                }
            }
        }
        Value::String(s)
            if key.is_some_and(|k| {
                WORDS.contains(&k) || k.ends_with("_label") || k.ends_with("_hint")
            }) && !s.is_empty() =>
        {
            into.insert(s.clone());
        }
        _ => {}
    }
}

fn js_t_calls(src: &str, into: &mut BTreeSet<String>) {
    let code: String = src
        .lines()
        .filter(|l| {
            let l = l.trim_start();
            !(l.starts_with("//") || l.starts_with('*') || l.starts_with("/*"))
        })
        .collect::<Vec<_>>()
        .join("\n");
    let src = code.as_str();
    for (k, _) in src.match_indices("t(") {
        let before = src[..k].chars().last();
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_' || c == '.' || c == '$') {
            continue;
        }
        let rest = &src[k + 2..];
        let Some(q) = rest.chars().next().filter(|c| *c == '\'' || *c == '"') else {
            continue;
        };
        let mut s = String::new();
        let mut it = rest[1..].chars();
        while let Some(c) = it.next() {
            if c == '\\' {
                match it.next() {
                    Some('n') => s.push('\n'),
                    Some(c) => s.push(c),
                    None => {}
                }
            } else if c == q {
                break;
            } else {
                s.push(c);
            }
        }
        into.insert(s);
    }
}

fn slots(t: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let mut rest = t;
    while let Some(o) = rest.find('{') {
        let after = &rest[o + 1..];
        match after.find('}') {
            Some(c) if after[..c].parse::<usize>().is_ok() => {
                out.insert(after[..c].to_owned());
                rest = &after[c + 1..];
            }
            _ => rest = after,
        }
    }
    out
}

#[test]
fn every_message_has_both_languages_and_every_entry_is_used() {
    let ko: BTreeMap<String, String> =
        serde_json::from_str(&read("web/src/i18n/ko.json")).expect("ko.json");
    let mut sources = Vec::new();
    rust_sources(&root().join("crate/src"), &mut sources);
    let mut needed = said_by_the_core();
    let from_core = needed.len();
    needed.extend(say_templates(&sources));
    needed.extend(sentence_literals(&sources));
    let page = said_by_the_page();
    let from_page = page.len();
    needed.extend(page.iter().cloned());
    assert!(
        from_core > 200 && from_page > 100,
        "{from_core} / {from_page}"
    );

    let missing: Vec<&String> = needed.iter().filter(|id| !ko.contains_key(*id)).collect();
    if let Ok(path) = std::env::var("CATALOGUE_MISSING") {
        std::fs::write(path, serde_json::to_string_pretty(&missing).unwrap()).unwrap();
    }
    let literals: BTreeSet<String> = sources.iter().flat_map(|(_, s)| rust_literals(s)).collect();
    let unused: Vec<&String> = ko
        .keys()
        .filter(|k| !needed.contains(*k) && !literals.contains(*k))
        .collect();
    let mut bad_slots = Vec::new();
    let mut untranslated = Vec::new();
    for (en, k) in &ko {
        if slots(en) != slots(k) {
            bad_slots.push(en);
        }
        if k.trim().is_empty() {
            untranslated.push(en);
        }
    }
    println!(
        "catalogue: {} entries; {} ids said by the core, {} by the page",
        ko.len(),
        from_core,
        from_page
    );
    assert!(
        missing.is_empty(),
        "{} messages have no Korean entry in web/src/i18n/ko.json, for example {:?}",
        missing.len(),
        &missing[..missing.len().min(50)]
    );
    assert!(
        unused.is_empty(),
        "entries of ko.json that nothing says: {unused:?}"
    );
    assert!(bad_slots.is_empty(), "slots differ: {bad_slots:?}");
    assert!(untranslated.is_empty(), "empty: {untranslated:?}");
}

/// Korean particles after a slot follow how the word before them is read: a final consonant
/// takes 을, 이, 은, 과, 으로 (ㄹ takes 로); numbers and letters as Korean reads them, a gloss
/// in parentheses passed over, a fraction read denominator first, a power ending in 승. The
/// cases are tests/reference/particles.json, which the page's particles are held to as well
/// (tests/e2e/korean.spec.js).
#[test]
fn korean_particles_follow_the_word_before_them() {
    use xform3d::messages::sentence::particles;
    #[derive(serde::Deserialize)]
    struct Cases {
        cases: Vec<(String, String)>,
    }
    let set: Cases = serde_json::from_str(&read("tests/reference/particles.json")).unwrap();
    assert!(set.cases.len() >= 25, "{} cases", set.cases.len());
    for (written, said) in &set.cases {
        assert_eq!(&particles(written), said, "{written}");
    }
}

/// The catalogue as the page ships it is keyed by `message_key` (the page's `messageKey`,
/// web/src/i18n/key.js): the same key for the same id in both (the vectors are the page
/// function's own results, including an id with a character outside the BMP), and no two
/// entries of ko.json share one (the page's build refuses that too).
#[test]
fn message_keys_are_the_pages_and_no_two_entries_share_one() {
    use xform3d::messages::sentence::message_key;
    // "" and "a" are FNV-1a's published 32-bit vectors (an ASCII id is one code unit a byte).
    assert_eq!(u32::from_str_radix(&message_key(""), 36), Ok(0x811c_9dc5));
    assert_eq!(u32::from_str_radix(&message_key("a"), 36), Ok(0xe40c_292c));
    for (id, key) in [
        ("", "ztntfp"),
        ("a", "1r9wi7g"),
        ("The angle", "120y2zz"),
        ("각 θ (도)", "t7s11v"),
        ("x₁ 𝑥 [[켤레 사원수|conjugate]]", "136au36"),
    ] {
        assert_eq!(message_key(id), key, "{id:?}");
    }
    let ko: BTreeMap<String, String> =
        serde_json::from_str(&read("web/src/i18n/ko.json")).expect("ko.json");
    let keys: BTreeSet<String> = ko.keys().map(|id| message_key(id)).collect();
    assert_eq!(keys.len(), ko.len(), "two entries of ko.json share a key");
}
