//! A copied formula on paper: a display formula of the derivation set in lines that fit the text
//! width of an A4 page (LaTeX's article class at 10 pt, inside a list item), so that nothing is
//! cut at the margin.
//!
//! A formula that fits is one line, as before. One that does not is broken where the page
//! breaks it on a narrow screen ([`Node::pieces`]): first between clauses (after a separator,
//! `,\quad`), then before the second and later relations of a clause and between matrices
//! multiplied side by side, then — for a part still too wide — before the first relation and
//! before a binary + or −. The lines are set flush left in `align*` (in Markdown `aligned`), a
//! line that continues its clause indented by `\qquad`. A part that fits no line even alone (a
//! wide matrix) sets the whole formula in `\footnotesize`; a matrix too wide even then is split
//! into column blocks, one per line (`[` … and … `]`). Nothing is ever set smaller than
//! `\footnotesize`.
//!
//! Widths are estimated from Computer Modern's metrics (cmr10, cmmi10, cmsy10), a few percent
//! generous; crate/tests/paper.rs compiles every lecture example's and every homework problem's
//! copy with pdflatex and holds every line to the text width.

use crate::steps::math::{is_unary, Node, Style};

/// The width a formula's line may take, in points. The text of an A4 article at 10 pt is
/// 345 pt wide, a list item's 320 pt; the estimate below errs by a few percent, so a line is
/// held to a little less.
const LINE: f64 = 300.0;

/// `\footnotesize` is 8 pt against 10 pt.
const FOOTNOTE: f64 = 0.8;

/// Where a part of a formula starts: a clause of its own (the formula's start, after a
/// separator), or a continuation of the clause before it (before a relation, a factor, a sign).
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Start {
    Clause,
    Continued,
}

/// One line of the set formula: its nodes (or, for a block of a matrix's columns, its LaTeX),
/// and whether it continues the clause of the line before (indented).
struct Line {
    items: Vec<Node>,
    block: Option<String>,
    continued: bool,
    /// A later block of a matrix's columns: on the page of the block before it.
    kept: bool,
}

impl Line {
    fn of(items: &[Node], continued: bool) -> Line {
        Line {
            items: items.to_vec(),
            block: None,
            continued,
            kept: false,
        }
    }

    fn latex(&self) -> String {
        match &self.block {
            Some(latex) => latex.clone(),
            None => Node::Row(self.items.clone()).latex(),
        }
    }
}

/// The formula as display math that fits the line: `\[ … \]` when it fits on one line, else
/// `align*` (`markdown`: the `$$` block's body, `aligned` when broken).
pub fn display(f: &Node, markdown: bool) -> String {
    let layout = |scale: f64, blocks: bool| -> Option<Vec<Line>> {
        let mut lines = Vec::new();
        for row in rows(f) {
            lines.extend(set(&row, scale, blocks)?);
        }
        Some(lines)
    };
    let one_line = |scale: f64| width(f, scale, true) <= LINE;
    let (lines, small) = if one_line(1.0) {
        (None, false)
    } else if let Some(lines) = layout(1.0, false) {
        (Some(lines), false)
    } else if one_line(FOOTNOTE) {
        (None, true)
    } else {
        (
            layout(FOOTNOTE, false).or_else(|| layout(FOOTNOTE, true)),
            true,
        )
    };
    let body = match &lines {
        None => f.latex(),
        Some(lines) => {
            let mut rows = String::new();
            for (k, l) in lines.iter().enumerate() {
                if k > 0 {
                    // `\\*`: no page break inside a matrix set in blocks.
                    rows.push_str(if l.kept && !markdown {
                        " \\\\* "
                    } else {
                        " \\\\ "
                    });
                }
                rows.push_str(if l.continued { "&\\qquad " } else { "&" });
                rows.push_str(&l.latex());
            }
            let env = if markdown { "aligned" } else { "align*" };
            format!("\\begin{{{env}}} {rows} \\end{{{env}}}")
        }
    };
    match (markdown, lines.is_some(), small) {
        (true, _, false) => body,
        (true, _, true) => format!("\\footnotesize {body}"),
        (false, false, false) => format!("\\[ {body} \\]"),
        (false, false, true) => format!("{{\\footnotesize \\[ {body} \\]\\par}}"),
        (false, true, false) => body,
        (false, true, true) => format!("{{\\footnotesize {body}\\par}}"),
    }
}

/// The formula's lines: each line of a `gathered` block, or the formula itself.
fn rows(f: &Node) -> Vec<Vec<Node>> {
    match f {
        Node::Lines(lines) => lines.iter().flat_map(rows).collect(),
        Node::Row(items) => vec![items.clone()],
        other => vec![vec![other.clone()]],
    }
}

/// A relation that starts a part of a clause.
fn is_relation(n: &Node) -> bool {
    matches!(n, Node::Operator(o)
        if matches!(o.as_ref(), "=" | "⇒" | "⟺" | "⇔" | "≈" | ":=" | "≡" | "<" | ">" | "≤" | "≥"))
}

/// A separator between clauses: a space of a quad or more.
fn is_separator(n: &Node) -> bool {
    matches!(n, Node::Space(s) if *s >= 18)
}

/// The row cut at the places of `level`: 0 between clauses (the separator dropped), 1 also
/// before the later relations of a clause and between matrices side by side, 2 also before the
/// first relation and before a binary sign. A `\textstyle` stays in force in the parts after it.
fn cut(items: &[Node], level: u8) -> Vec<(Start, Vec<Node>)> {
    let mut parts: Vec<(Start, Vec<Node>)> = Vec::new();
    let mut current: Vec<Node> = Vec::new();
    let mut start = Start::Clause;
    let mut relations = 0;
    let mut textstyle = false;
    // Parentheses and brackets open around the item (nothing inside them is cut).
    let mut depth = 0_i32;
    for (k, item) in items.iter().enumerate() {
        let opens = matches!(item, Node::Operator(o) if matches!(o.as_ref(), "(" | "[" | "⟨"));
        let closes = match item {
            Node::Operator(o) => matches!(o.as_ref(), ")" | "]" | "⟩"),
            Node::Scripts { base, .. } => {
                matches!(&**base, Node::Operator(o) if matches!(o.as_ref(), ")" | "]" | "⟩"))
            }
            _ => false,
        };
        if depth > 0 {
            depth += i32::from(opens) - i32::from(closes);
            current.push(item.clone());
            continue;
        }
        if opens {
            depth += 1;
        }
        if is_separator(item) {
            if !current.is_empty() {
                parts.push((start, std::mem::take(&mut current)));
            }
            start = Start::Clause;
            relations = 0;
            continue;
        }
        let relation = is_relation(item);
        let factor = matches!(item, Node::Matrix(_))
            && k > 0
            && matches!(items[k - 1], Node::Matrix(_) | Node::Fenced { .. });
        let sign = matches!(item, Node::Operator(o) if matches!(o.as_ref(), "+" | "−"))
            && !is_unary(items, k);
        let here = match level {
            0 => false,
            1 => (relation && relations > 0) || factor,
            _ => relation || factor || sign,
        };
        if here && !current.is_empty() {
            parts.push((start, std::mem::take(&mut current)));
            start = Start::Continued;
            if textstyle {
                current.push(Node::TextStyle);
            }
        }
        if relation {
            relations += 1;
        }
        if matches!(item, Node::TextStyle) {
            textstyle = true;
        }
        current.push(item.clone());
    }
    if !current.is_empty() {
        parts.push((start, current));
    }
    parts
}

/// The row set in lines of at most [`LINE`] at `scale`, cutting only as finely as needed;
/// `None` when a part does not fit even at the finest cut.
fn set(items: &[Node], scale: f64, blocks: bool) -> Option<Vec<Line>> {
    /// The parts of `items` cut at `level` added to `out`, joined on a line while they fit.
    fn fill(
        items: &[Node],
        level: u8,
        scale: f64,
        blocks: bool,
        continued: bool,
        out: &mut Vec<Line>,
    ) -> Option<()> {
        let indent = |continued: bool| if continued { 20.0 * scale } else { 0.0 };
        let mut line: Option<(Vec<Node>, bool)> = None;
        for (start, part) in cut(items, level) {
            let continued = continued || start == Start::Continued;
            if row_width(&part, scale) + indent(continued) > LINE {
                if level >= 2 {
                    if !blocks {
                        return None;
                    }
                    // The line so far (`M`) opens the first block of the matrix after it.
                    let (mut before, c) = line.take().unwrap_or((Vec::new(), continued));
                    let joined =
                        start == Start::Continued && row_width(&before, scale) <= LINE / 3.0;
                    if !joined && !before.is_empty() {
                        out.push(Line::of(&before, c));
                        before.clear();
                    }
                    before.extend(part);
                    out.extend(columns(&before, scale, if joined { c } else { continued }));
                    continue;
                }
                if let Some((l, c)) = line.take() {
                    out.push(Line::of(&l, c));
                }
                fill(&part, level + 1, scale, blocks, continued, out)?;
                // The parts after it may join its last line.
                if out.last().is_some_and(|l| l.block.is_none()) {
                    line = out.pop().map(|l| (l.items, l.continued));
                }
                continue;
            }
            line = match line.take() {
                Some((mut l, c)) => {
                    let gap = if start == Start::Clause {
                        10.0 * scale
                    } else {
                        0.0
                    };
                    if row_width(&l, scale) + indent(c) + gap + row_width(&part, scale) <= LINE {
                        if start == Start::Clause {
                            l.push(Node::Space(18));
                        }
                        l.extend(part);
                        Some((l, c))
                    } else {
                        out.push(Line::of(&l, c));
                        Some((part, continued))
                    }
                }
                None => Some((part, continued)),
            };
        }
        if let Some((l, c)) = line {
            out.push(Line::of(&l, c));
        }
        Some(())
    }
    let mut out = Vec::new();
    fill(items, 0, scale, blocks, false, &mut out)?;
    Some(out)
}

/// A part too wide for a line at `scale` with its widest matrix split into blocks of columns,
/// one block per line (a part with no matrix is left as it is, the widest line there is).
fn columns(part: &[Node], scale: f64, continued: bool) -> Vec<Line> {
    let mut lines = Vec::new();
    let widest = part
        .iter()
        .enumerate()
        .filter(|(_, n)| matches!(n, Node::Matrix(_)))
        .max_by(|a, b| width(a.1, scale, false).total_cmp(&width(b.1, scale, false)));
    let Some((k, Node::Matrix(m))) = widest else {
        return vec![Line::of(part, continued)];
    };
    // What comes before the matrix opens its first block, what follows it closes the
    // last (or has a line of its own).
    let before = row_width(&part[..k], scale) + if continued { 20.0 * scale } else { 0.0 };
    let after = row_width(&part[k + 1..], scale);
    let columns = m.iter().map(Vec::len).max().unwrap_or(0);
    let column = |j: usize| {
        m.iter()
            .filter_map(|r| r.get(j))
            .map(|c| width(c, scale, false))
            .fold(0.0, f64::max)
            + 10.0 * scale
    };
    let mut groups = Vec::new();
    let (mut from, mut used) = (0, before + 6.0 * scale);
    for j in 0..columns {
        let w = column(j);
        if j > from && used + w > LINE {
            groups.push(from..j);
            from = j;
            used = 26.0 * scale;
        }
        used += w;
    }
    groups.push(from..columns);
    let last = groups.len() - 1;
    let tail_fits = used + after <= LINE;
    for (g, range) in groups.into_iter().enumerate() {
        let cells: Vec<String> = m
            .iter()
            .map(|r| {
                r.get(range.clone())
                    .unwrap_or(&[])
                    .iter()
                    .map(Node::latex)
                    .collect::<Vec<_>>()
                    .join(" & ")
            })
            .collect();
        let mut latex = if g == 0 {
            Node::Row(part[..k].to_vec()).latex()
        } else {
            String::new()
        };
        latex.push_str(&format!(
            "\\left{}\\begin{{matrix}} {} \\end{{matrix}}\\right{}",
            if g == 0 { "[" } else { "." },
            cells.join(" \\\\ "),
            if g == last { "]" } else { "." }
        ));
        if g == last && tail_fits {
            latex.push_str(&Node::Row(part[k + 1..].to_vec()).latex());
        }
        lines.push(Line {
            items: Vec::new(),
            block: Some(latex),
            continued: continued || g > 0,
            kept: g > 0,
        });
    }
    if !tail_fits && k + 1 < part.len() {
        lines.push(Line::of(&part[k + 1..], true));
    }
    lines
}

fn row_width(items: &[Node], scale: f64) -> f64 {
    items
        .iter()
        .enumerate()
        .map(|(k, n)| match n {
            Node::Operator(o) if matches!(o.as_ref(), "+" | "−") && is_unary(items, k) => {
                7.8 * scale
            }
            n => width(n, scale, true),
        })
        .sum()
}

/// A character's width in points at 10 pt (Computer Modern, rounded up).
fn char_width(c: char) -> f64 {
    match c {
        '0'..='9' => 5.0,
        '.' | ',' | ':' | ';' | '!' | '\'' | '′' => 2.8,
        '(' | ')' => 3.9,
        '[' | ']' | '|' => 2.8,
        'i' | 'j' | 'l' | 't' | 'f' => 3.6,
        'm' | 'w' | 'M' | 'W' => 8.8,
        'A'..='Z' => 7.6,
        '가'..='힣' => 10.0,
        c if c.is_ascii_lowercase() => 5.3,
        _ => 6.2,
    }
}

/// The node's width in points at 10 pt times `scale` (1 at text size, 0.7 in scripts, 0.5 in
/// second-level scripts); `display` while fractions keep the size of their surroundings.
fn width(n: &Node, scale: f64, display: bool) -> f64 {
    // Scripts: 7 pt under 10 pt text, and under \footnotesize 6 pt, in fonts drawn wider than
    // cmr10 (the digits of cmr7 are 0.57 em and of cmr6 0.61 em, against 0.5): 0.75 and 0.66
    // of 10 pt, measured on fractions such as (52√13 + 2√39 + 3√182)/364 (the operators'
    // spacing, which scripts do not have, is counted). Second-level scripts: 5 pt.
    let inner = if scale >= 1.0 {
        0.75 * scale
    } else if scale >= FOOTNOTE {
        0.66
    } else {
        0.5
    };
    let text = |s: &str| s.chars().map(char_width).sum::<f64>() * scale;
    match n {
        Node::Number(s) | Node::Text(s) => text(s),
        Node::Ident(s, Style::Operator) => text(s) + 1.7 * scale,
        Node::Ident(s, _) => text(s),
        Node::Operator(o) => match o.as_ref() {
            "=" | "≈" | "≡" | "⇒" | "⇔" | "⟺" | ":=" | "<" | ">" | "≤" | "≥" | "→" | "↦" => {
                13.4 * scale
            }
            "+" | "−" | "±" | "·" | "×" | "⋅" | "∘" | "⊗" => 12.3 * scale,
            "," | ";" => 4.5 * scale,
            o => text(o),
        },
        Node::Large(_) => 16.0 * scale,
        Node::Space(em) => *em as f64 / 18.0 * 10.0 * scale,
        Node::Row(items) => row_width(items, scale),
        Node::Fraction { num, den, small } => {
            let s = if display && !small { scale } else { inner };
            width(num, s, false).max(width(den, s, false)) + 3.0 * scale
        }
        Node::Sqrt(x) => width(x, scale, display) + 8.5 * scale,
        Node::Root { radicand, index } => {
            width(radicand, scale, display) + 8.5 * scale + width(index, inner, false)
        }
        Node::Scripts { base, sub, sup } => {
            let script = |x: &Option<Box<Node>>| x.as_ref().map_or(0.0, |x| width(x, inner, false));
            width(base, scale, display) + script(sub).max(script(sup)) + 0.6 * scale
        }
        Node::Accent { base, .. } => width(base, scale, display),
        // Parentheses that stretch around a fraction are wider than the text's (3.9 pt each).
        Node::Fenced { body, .. } => width(body, scale, display) + 14.0 * scale,
        Node::Big(_) => 4.6 * scale,
        Node::Matrix(rows) => {
            let columns = rows.iter().map(Vec::len).max().unwrap_or(0);
            let cells: f64 = (0..columns)
                .map(|j| {
                    rows.iter()
                        .filter_map(|r| r.get(j))
                        .map(|c| width(c, scale, false))
                        .fold(0.0, f64::max)
                })
                .sum();
            cells + columns.saturating_sub(1) as f64 * 10.0 * scale + 16.0 * scale
        }
        Node::Lines(lines) => lines
            .iter()
            .map(|l| width(l, scale, display))
            .fold(0.0, f64::max),
        Node::TextStyle | Node::Hole(_) => 0.0,
        Node::Error(_) => 200.0 * scale,
    }
}
