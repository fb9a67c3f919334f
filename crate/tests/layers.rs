//! The layers of crate/src (declared in lib.rs's docs, `## Layers`) hold: every module of the
//! source belongs to exactly one layer, every `crate::`, `$crate::` or `super::` path a module
//! names (in `use` trees, in code and in macro bodies) leads to its own layer or one below, and no
//! modules name each other in a circle.
//!
//! The paths are read as text: comments are dropped, `use` trees are expanded, a path is resolved
//! to the longest module it starts with, and a root name (`crate::say`, `crate::FieldError`) to
//! the module that defines or re-exports it.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// The layers, lowest first, as lib.rs declares them.
fn declared() -> Vec<(String, Vec<String>)> {
    let lib = std::fs::read_to_string(src().join("lib.rs")).unwrap_or_default();
    let mut layers = Vec::new();
    let mut inside = false;
    for line in lib.lines() {
        let line = line.trim_start_matches("//!").trim();
        if line.starts_with("## ") {
            inside = line == "## Layers";
            continue;
        }
        // `N. **name**: `a`, `b::c`, … (why)`
        if inside {
            if let Some((head, rest)) = line.split_once("**: ") {
                if let Some(name) = head.split("**").nth(1) {
                    let modules = rest
                        .split('`')
                        .enumerate()
                        .filter(|(i, _)| i % 2 == 1)
                        .map(|(_, m)| m.to_string())
                        .collect();
                    layers.push((name.to_string(), modules));
                }
            }
        }
    }
    layers
}

fn src() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

/// Every .rs file under `dir`, with its module path (`text::json`; "" for lib.rs).
fn modules(dir: &Path, prefix: &str, out: &mut BTreeMap<String, String>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .expect("crate/src is readable")
        .flatten()
        .collect();
    entries.sort_by_key(|e| e.path());
    for e in entries {
        let path = e.path();
        let name = path
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("")
            .to_string();
        let join = |n: &str| {
            if prefix.is_empty() {
                n.to_string()
            } else {
                format!("{prefix}::{n}")
            }
        };
        if path.is_dir() {
            modules(&path, &join(&name), out);
        } else if path.extension().is_some_and(|x| x == "rs") {
            let module = match name.as_str() {
                "lib" if prefix.is_empty() => String::new(),
                "mod" => prefix.to_string(),
                _ => join(&name),
            };
            out.insert(module, std::fs::read_to_string(&path).unwrap_or_default());
        }
    }
}

/// The text without comments and without the contents of string literals.
fn code(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut chars = text.chars().peekable();
    let mut in_string = false;
    while let Some(c) = chars.next() {
        if in_string {
            match c {
                '\\' => {
                    chars.next();
                }
                '"' => {
                    in_string = false;
                    out.push('"');
                }
                '\n' => out.push('\n'),
                _ => {}
            }
            continue;
        }
        match c {
            '/' if chars.peek() == Some(&'/') => {
                for d in chars.by_ref() {
                    if d == '\n' {
                        out.push('\n');
                        break;
                    }
                }
            }
            '\'' => {
                // A char literal ('"', '\\', 'x') or a lifetime ('a): copy a lifetime, skip a char.
                let rest: String = chars.clone().take(3).collect();
                let literal = rest.starts_with('\\')
                    || rest.chars().nth(1) == Some('\'')
                    || (rest.chars().next().is_some_and(|x| !x.is_ascii())
                        && rest.chars().nth(1) == Some('\''));
                if literal {
                    let mut prev = ' ';
                    for d in chars.by_ref() {
                        if d == '\'' && prev != '\\' {
                            break;
                        }
                        prev = if prev == '\\' && d == '\\' { ' ' } else { d };
                    }
                    out.push_str("' '");
                } else {
                    out.push(c);
                }
            }
            '"' => {
                in_string = true;
                out.push('"');
            }
            _ => out.push(c),
        }
    }
    out
}

fn ident_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// The paths of one `use` tree's text (`crate::{a::b, c::{d, e}}`), expanded.
fn expand(tree: &str, prefix: &str, out: &mut Vec<String>) {
    let tree = tree.trim();
    if let Some(open) = tree.find('{') {
        let head = tree[..open].trim().trim_end_matches("::");
        let inner = &tree[open + 1..tree.rfind('}').unwrap_or(tree.len())];
        let base = if head.is_empty() {
            prefix.to_string()
        } else if prefix.is_empty() {
            head.to_string()
        } else {
            format!("{prefix}::{head}")
        };
        let mut depth = 0;
        let mut start = 0;
        for (i, c) in inner.char_indices() {
            match c {
                '{' => depth += 1,
                '}' => depth -= 1,
                ',' if depth == 0 => {
                    expand(&inner[start..i], &base, out);
                    start = i + 1;
                }
                _ => {}
            }
        }
        expand(&inner[start..], &base, out);
    } else if !tree.is_empty() {
        let tree = tree.split(" as ").next().unwrap_or(tree).trim();
        out.push(if prefix.is_empty() {
            tree.to_string()
        } else {
            format!("{prefix}::{tree}")
        });
    }
}

/// Every path that starts with `crate`, `$crate` or `super` in one module's code, as written.
fn paths(code: &str) -> Vec<(String, bool)> {
    let mut out = Vec::new();
    // `use` trees (whose later segments have no `crate::` before them).
    let mut rest = code;
    while let Some(at) = rest.find("use ") {
        let before = rest[..at].chars().next_back();
        let after = &rest[at + 4..];
        rest = after;
        if before.is_some_and(ident_char) {
            continue;
        }
        let Some(end) = after.find(';') else { break };
        let tree = &after[..end];
        if tree.starts_with("crate::") || tree.starts_with("super::") || tree.starts_with("self::")
        {
            let mut expanded = Vec::new();
            expand(tree, "", &mut expanded);
            out.extend(expanded.into_iter().map(|p| (p, false)));
        }
    }
    // Paths in code and in macro bodies.
    let bytes: Vec<char> = code.chars().collect();
    let text: String = bytes.iter().collect();
    for start in ["crate::", "super::"] {
        let mut from = 0;
        while let Some(at) = text[from..].find(start) {
            let at = from + at;
            from = at + start.len();
            let before = text[..at].chars().next_back();
            if before.is_some_and(|c| ident_char(c) && c != '$') {
                continue;
            }
            let tail: String = text[at..]
                .chars()
                .take_while(|&c| ident_char(c) || c == ':')
                .collect();
            out.push((tail.trim_end_matches(':').to_string(), false));
        }
    }
    // Macros invoked by their bare name resolve through the root (`say!` after `use crate::say`).
    let mut from = 0;
    while let Some(at) = text[from..].find('!') {
        let at = from + at;
        from = at + 1;
        let name: String = text[..at]
            .chars()
            .rev()
            .take_while(|&c| ident_char(c))
            .collect::<Vec<_>>()
            .into_iter()
            .rev()
            .collect();
        if !name.is_empty() && text[at + 1..].starts_with(['(', '[', '{']) {
            out.push((format!("crate::{name}"), true));
        }
    }
    out
}

struct Graph {
    edges: BTreeMap<String, BTreeSet<String>>,
}

fn graph() -> Graph {
    let mut files = BTreeMap::new();
    modules(&src(), "", &mut files);
    let known: BTreeSet<String> = files.keys().cloned().collect();
    // Root names: exported macros and the root's re-exports.
    let mut roots: BTreeMap<String, String> = BTreeMap::new();
    for (module, text) in &files {
        let c = code(text);
        let mut rest = c.as_str();
        while let Some(at) = rest.find("#[macro_export]") {
            rest = &rest[at..];
            if let Some(m) = rest.find("macro_rules!") {
                let name: String = rest[m + 12..]
                    .trim_start()
                    .chars()
                    .take_while(|&c| ident_char(c))
                    .collect();
                roots.insert(name, module.clone());
                rest = &rest[m + 12..];
            } else {
                break;
            }
        }
    }
    let lib = code(&files[""]);
    for line in lib.lines() {
        if let Some(tree) = line.trim().strip_prefix("pub use ") {
            let mut expanded = Vec::new();
            expand(tree.trim_end_matches(';'), "", &mut expanded);
            for p in expanded {
                let segs: Vec<&str> = p.trim_start_matches("crate::").split("::").collect();
                if let Some((last, path)) = segs.split_last() {
                    roots.insert(last.to_string(), path.join("::"));
                }
            }
        }
    }
    let resolve = |from: &str, path: &str| -> Option<String> {
        let mut segs: Vec<&str> = path.split("::").collect();
        let mut base: Vec<String> = Vec::new();
        match segs.first().copied() {
            Some("crate") | Some("$crate") => {
                segs.remove(0);
            }
            Some("super") => {
                segs.remove(0);
                base = from.split("::").map(String::from).collect();
                base.pop();
            }
            Some("self") => {
                segs.remove(0);
                base = from.split("::").map(String::from).collect();
            }
            _ => return None,
        }
        if base.is_empty() {
            if let Some(first) = segs.first() {
                if let Some(home) = roots.get(*first) {
                    return Some(home.clone());
                }
            }
        }
        let mut best = base.join("::");
        let mut cur = base;
        for s in segs {
            cur.push(s.to_string());
            let m = cur.join("::");
            if known.contains(&m) {
                best = m;
            } else {
                break;
            }
        }
        Some(best)
    };
    let mut edges: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for (module, text) in &files {
        let c = code(text);
        // A `super::` inside an inline `mod tests { … }` names this module itself.
        let inline = c.find("mod tests {").unwrap_or(usize::MAX);
        let mut set = BTreeSet::new();
        for (path, bare_macro) in paths(&c) {
            let path = if path.starts_with("super::") && c.find(&path).is_some_and(|a| a > inline) {
                path.replacen("super", "self", 1)
            } else {
                path
            };
            if bare_macro {
                let name = path.trim_start_matches("crate::");
                if let Some(home) = roots.get(name) {
                    set.insert(home.clone());
                }
                continue;
            }
            if let Some(target) = resolve(module, &path) {
                if target != *module && !target.is_empty() {
                    set.insert(target);
                }
            }
        }
        edges.insert(module.clone(), set);
    }
    Graph { edges }
}

/// The modules that reach themselves again, as the shortest circle through each.
fn circles(g: &Graph) -> Vec<Vec<String>> {
    let mut found = Vec::new();
    let mut seen = BTreeSet::new();
    for start in g.edges.keys() {
        // Breadth-first from `start` back to `start`.
        let mut prev: BTreeMap<String, String> = BTreeMap::new();
        let mut queue = std::collections::VecDeque::from([start.clone()]);
        let mut back = None;
        while let Some(m) = queue.pop_front() {
            for n in g.edges.get(&m).into_iter().flatten() {
                if n == start {
                    back = Some(m.clone());
                    break;
                }
                if !prev.contains_key(n) {
                    prev.insert(n.clone(), m.clone());
                    queue.push_back(n.clone());
                }
            }
            if back.is_some() {
                break;
            }
        }
        if let Some(mut m) = back {
            let mut circle = vec![m.clone()];
            while m != *start {
                m = prev[&m].clone();
                circle.push(m.clone());
            }
            circle.reverse();
            let key: BTreeSet<String> = circle.iter().cloned().collect();
            if seen.insert(key) {
                found.push(circle);
            }
        }
    }
    found
}

#[test]
fn no_module_names_another_in_a_circle() {
    let g = graph();
    let circles = circles(&g);
    for c in &circles {
        eprintln!("circle: {} → {}", c.join(" → "), c[0]);
    }
    assert!(
        circles.is_empty(),
        "{} circles among crate/src's modules",
        circles.len()
    );
}

#[test]
fn every_module_names_only_its_layer_or_those_below() {
    let layers = declared();
    assert!(
        layers.len() >= 5,
        "lib.rs declares its layers under `## Layers`"
    );
    let g = graph();
    let mut layer_of = BTreeMap::new();
    for (i, (_, modules)) in layers.iter().enumerate() {
        for m in modules {
            // `folder::*`: every module directly in that folder.
            let matched: Vec<String> = match m.strip_suffix("::*") {
                Some(folder) => g
                    .edges
                    .keys()
                    .filter(|k| {
                        k.strip_prefix(folder)
                            .and_then(|r| r.strip_prefix("::"))
                            .is_some_and(|r| !r.contains("::"))
                    })
                    .cloned()
                    .collect(),
                None => vec![m.clone()],
            };
            assert!(!matched.is_empty(), "`{m}` names no module of crate/src");
            for n in matched {
                assert!(
                    layer_of.insert(n.clone(), i).is_none(),
                    "`{n}` is declared in two layers"
                );
            }
        }
    }
    let mut wrong = Vec::new();
    for m in g.edges.keys().filter(|m| !m.is_empty()) {
        if !layer_of.contains_key(m) {
            wrong.push(format!("`{m}` is in no layer"));
        }
    }
    for m in layer_of.keys() {
        if !g.edges.contains_key(m) {
            wrong.push(format!("`{m}` is declared but is no module of crate/src"));
        }
    }
    for (m, targets) in &g.edges {
        let Some(&from) = layer_of.get(m) else {
            continue;
        };
        for t in targets {
            if let Some(&to) = layer_of.get(t) {
                if to > from {
                    wrong.push(format!(
                        "`{m}` ({}) names `{t}` ({}), a layer above it",
                        layers[from].0, layers[to].0
                    ));
                }
            }
        }
    }
    for w in &wrong {
        eprintln!("{w}");
    }
    assert!(
        wrong.is_empty(),
        "{} edges or modules break the declared layers",
        wrong.len()
    );
}

#[test]
fn the_reader_sees_the_paths_it_must() {
    // The reader itself: a use tree, an inline path, a macro by its bare name, a comment ignored.
    let c = code("use crate::{a::b, c::{d, e as f}};\n// crate::z\nlet x = crate::g::h(\"crate::s\");\nsay!(1);");
    let p: Vec<String> = paths(&c).into_iter().map(|(p, _)| p).collect();
    for want in [
        "crate::a::b",
        "crate::c::d",
        "crate::c::e",
        "crate::g::h",
        "crate::say",
    ] {
        assert!(p.iter().any(|x| x == want), "{want} in {p:?}");
    }
    assert!(
        !p.iter().any(|x| x == "crate::z" || x == "crate::s"),
        "{p:?}"
    );
    // And it finds the crate's own modules and edges.
    let g = graph();
    assert!(g.edges.len() > 30, "{} modules", g.edges.len());
    assert!(g.edges.values().map(|s| s.len()).sum::<usize>() > 60);
}
