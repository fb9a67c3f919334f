//! Math as data: the formula tree ([`Node`]) and its three renderers — MathML Core for the page
//! ([`Node::mathml`]), LaTeX (amsmath) for copying ([`Node::latex`]) and plain text
//! ([`Node::text`]).
//!
//! The operations build their formulas through one small vocabulary: `formula!` /
//! [`formula_static`] (a constant LaTeX template of the core's own, whose `#` holes take nodes in
//! order), the numbers of
//! [`crate::base::format::Display::node`] (built as nodes, never as text: a tiny angle is a number node
//! under a degree sign, so `1×10⁻⁷°` cannot become a double superscript), and the matrices,
//! vectors and lists below. The template is read by [`parse`], strictly: an unknown command, an
//! unbalanced brace, a `\left` without its `\right`, a double superscript, or a template whose holes
//! and nodes do not match, is an error, not a guess, and the tests render every operation to find one. The renderers cannot produce
//! malformed output: every element is opened and closed by the same match arm and every text is
//! escaped. The vocabulary is the one the lecture's formulas need: numbers, identifiers with sub-
//! and superscripts, operators, fractions, roots, fences, matrices, lines, text and spaces.

use crate::base::cut;

/// What the MathML writer ([`Node::mathml`]) may write: elements of MathML Core (`merror` only
/// for a template that did not parse, which the tests look for) and the attributes it sets. The
/// page's sanitizer keeps exactly these (web/src/render.js, from the schema); crate/tests/math.rs
/// checks every formula of every panel against them.
pub const MATHML_ELEMENTS: &[&str] = &[
    "math",
    "mi",
    "mn",
    "mo",
    "mtext",
    "mspace",
    "mrow",
    "mfrac",
    "msqrt",
    "mroot",
    "mstyle",
    "msub",
    "msup",
    "msubsup",
    "mover",
    "munder",
    "munderover",
    "mtable",
    "mtr",
    "mtd",
    "mpadded",
    "mphantom",
    "merror",
];
/// The attributes the MathML writer sets (the `xmlns` declaration aside).
pub const MATHML_ATTRIBUTES: &[&str] = &[
    "display",
    "displaystyle",
    "mathvariant",
    "fence",
    "stretchy",
    "largeop",
    "lspace",
    "rspace",
    "minsize",
    "maxsize",
    "accent",
    "width",
    "class",
];

/// A node's text: borrowed from the core's templates and tables (most of them, and free to
/// copy), or made for it (a number).
pub type Str = std::borrow::Cow<'static, str>;

/// One node of a formula.
#[derive(Clone, Debug, PartialEq)]
pub enum Node {
    /// A number as shown (`0.707107`, `12`).
    Number(Str),
    /// An identifier: a letter (italic), a word such as `cos` or `slerp` (upright), or a bold
    /// vector name.
    Ident(Str, Style),
    /// An operator, a separator or a fence character.
    Operator(Str),
    /// An operator drawn large (Σ).
    Large(Str),
    /// Words inside a formula.
    Text(Str),
    /// Horizontal space in eighteenths of an em (negative: a thin back-space).
    Space(i32),
    Row(Vec<Node>),
    /// Numerator over denominator; `small` for the lecture's inline ½ (`\tfrac`).
    Fraction {
        num: Box<Node>,
        den: Box<Node>,
        small: bool,
    },
    Sqrt(Box<Node>),
    Root {
        radicand: Box<Node>,
        index: Box<Node>,
    },
    Scripts {
        base: Box<Node>,
        sub: Option<Box<Node>>,
        sup: Option<Box<Node>>,
    },
    /// An accent over its base (v̂).
    Accent {
        base: Box<Node>,
        accent: Str,
    },
    /// A pair of fences that stretch to their content (`\left( … \right)`); an empty string is no
    /// fence on that side.
    Fenced {
        open: Str,
        close: Str,
        body: Box<Node>,
    },
    /// A fixed, slightly enlarged fence (`\big(`).
    Big(String),
    /// A matrix between brackets, row by row.
    Matrix(Vec<Vec<Node>>),
    /// Formulas one per line, centred (`gathered`).
    Lines(Vec<Node>),
    /// The rest of the group in text style (`\textstyle`).
    TextStyle,
    /// A template of the core's that did not parse (a bug the tests look for): drawn as an
    /// error with the template's text, never as a broken page.
    Error(Str),
    /// The k-th `#` of a template as it is kept between uses ([`formula_static`]), before its
    /// node fills it; never drawn (drawn as an error if it were).
    Hole(usize),
}

/// How an identifier is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// Single letters (the MathML default for a one-character `mi`).
    Italic,
    /// Words and function names.
    Upright,
    Bold,
    /// A word through `\operatorname` (spaced as a function).
    Operator,
}

/// Why a LaTeX string is not a formula of the core's vocabulary.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParseError {
    pub at: usize,
    pub message: String,
}

impl std::fmt::Display for ParseError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} at byte {}", self.message, self.at)
    }
}

/// Greek letters and symbols: the command, its character, and whether it is an identifier
/// (`true`) or an operator.
const SYMBOLS: &[(&str, &str, bool)] = &[
    ("alpha", "α", true),
    ("beta", "β", true),
    ("gamma", "γ", true),
    ("delta", "δ", true),
    ("zeta", "ζ", true),
    ("epsilon", "ϵ", true),
    ("varepsilon", "ε", true),
    ("theta", "θ", true),
    ("kappa", "κ", true),
    ("lambda", "λ", true),
    ("mu", "μ", true),
    ("pi", "π", true),
    ("sigma", "σ", true),
    ("tau", "τ", true),
    ("phi", "ϕ", true),
    ("varphi", "φ", true),
    ("psi", "ψ", true),
    ("omega", "ω", true),
    ("Delta", "Δ", true),
    ("Theta", "Θ", true),
    ("Phi", "Φ", true),
    ("Psi", "Ψ", true),
    ("Omega", "Ω", true),
    ("infty", "∞", true),
    ("ldots", "…", true),
    ("dots", "…", true),
    ("cdots", "⋯", true),
    ("angle", "∠", true),
    ("cdot", "·", false),
    ("times", "×", false),
    ("circ", "∘", false),
    ("pm", "±", false),
    ("mp", "∓", false),
    ("ne", "≠", false),
    ("neq", "≠", false),
    ("le", "≤", false),
    ("leq", "≤", false),
    ("ge", "≥", false),
    ("geq", "≥", false),
    ("approx", "≈", false),
    ("equiv", "≡", false),
    ("perp", "⊥", false),
    ("parallel", "∥", false),
    ("to", "→", false),
    ("mapsto", "↦", false),
    ("Rightarrow", "⇒", false),
    ("Leftarrow", "⇐", false),
    ("Leftrightarrow", "⇔", false),
    ("Longleftrightarrow", "⟺", false),
    ("in", "∈", false),
    ("langle", "⟨", false),
    ("rangle", "⟩", false),
    ("lVert", "‖", false),
    ("rVert", "‖", false),
    ("Vert", "‖", false),
    ("lvert", "|", false),
    ("rvert", "|", false),
    ("{", "{", false),
    ("}", "}", false),
];

/// Function names written `\cos` and drawn upright.
const FUNCTIONS: &[&str] = &[
    "sin", "cos", "tan", "cot", "sec", "csc", "arcsin", "arccos", "arctan", "log", "ln", "exp",
    "det", "max", "min", "lim", "arg",
];

/// Spaces in eighteenths of an em.
const SPACES: &[(&str, i32)] = &[
    (",", 3),
    (":", 4),
    (">", 4),
    (";", 5),
    ("!", -3),
    (" ", 6),
    ("quad", 18),
    ("qquad", 36),
];

fn symbol(name: &str) -> Option<(&'static str, bool)> {
    SYMBOLS
        .iter()
        .find(|(n, _, _)| *n == name)
        .map(|&(_, c, ident)| (c, ident))
}

/// The LaTeX command of a Greek letter or symbol character (`θ` → `theta`), for text that
/// must become LaTeX.
pub fn symbol_name(c: char) -> Option<&'static str> {
    let mut buf = [0u8; 4];
    symbol_command(c.encode_utf8(&mut buf))
}

fn symbol_command(c: &str) -> Option<&'static str> {
    SYMBOLS
        .iter()
        .find(|(_, ch, _)| *ch == c)
        .map(|&(n, _, _)| n)
}

/// Parses the core's LaTeX into a formula tree (see the module documentation).
///
/// # Errors
/// Anything outside the vocabulary, or not well formed.
pub fn parse(latex: &str) -> Result<Node, ParseError> {
    Parser {
        s: latex,
        statik: None,
        i: 0,
        marks: None,
    }
    .whole()
}

impl Parser<'_> {
    /// The whole text as one row.
    fn whole(&mut self) -> Result<Node, ParseError> {
        let node = self.row(&[])?;
        self.skip_space();
        if self.i < self.s.len() {
            return Err(self.error("unexpected input"));
        }
        Ok(node)
    }
}

/// The core's LaTeX as a formula, or (outside the vocabulary: a bug the tests look for) an error
/// node that shows the text rather than a blank or a broken page.
pub fn read(latex: &str) -> Node {
    parse(latex).unwrap_or_else(|_| Node::Error(latex.to_string().into()))
}

/// A formula from one of the core's templates: `template` is LaTeX in the vocabulary of
/// [`parse`] whose every `#` is filled, in order, by the next of `holes` (a number, a matrix, a
/// label). Nothing typed by a user is ever a template.
///
/// Each template is read once and kept (with its holes marked, [`Node::Hole`]); a use copies
/// the kept tree, whose text is borrowed from the template, and puts the nodes in.
pub fn formula_static(template: &'static str, holes: Vec<Node>) -> Node {
    /// Each template's tree (or its refusal) and its count of holes, by its address.
    type Templates = crate::base::BitsMap<(usize, usize), Option<(Node, usize)>>;
    thread_local! {
        static TEMPLATES: std::cell::RefCell<Templates> =
            std::cell::RefCell::new(Default::default());
    }
    let key = (template.as_ptr() as usize, template.len());
    TEMPLATES.with(|t| {
        let mut t = t.borrow_mut();
        let kept = t.entry(key).or_insert_with(|| {
            let mut p = Parser {
                s: template,
                statik: Some(template),
                i: 0,
                marks: Some(0),
            };
            p.whole().ok().map(|n| (n, p.marks.unwrap_or(0)))
        });
        match kept {
            Some((tree, count)) if *count == holes.len() => {
                let mut holes: Vec<Option<Node>> = holes.into_iter().map(Some).collect();
                tree.filled(&mut holes)
            }
            _ => Node::Error(template.into()),
        }
    })
}

/// `formula!("T = #", a, b)`: [`formula_static`] with its holes converted by [`Node::from`].
#[macro_export]
macro_rules! formula {
    ($template:expr $(, $hole:expr)* $(,)?) => {
        $crate::steps::math::formula_static($template, vec![$($crate::steps::math::Node::from($hole)),*])
    };
}

impl From<&'static str> for Node {
    /// A constant LaTeX formula (or a symbol such as `T` or `R_z(\theta)`) of the core's own.
    fn from(latex: &'static str) -> Node {
        formula_static(latex, Vec::new())
    }
}

impl From<usize> for Node {
    /// An index or a count (`M_3`).
    fn from(n: usize) -> Node {
        Node::Number(n.to_string().into())
    }
}

impl From<&Node> for Node {
    fn from(n: &Node) -> Node {
        n.clone()
    }
}

impl Node {
    /// A copy of a kept template with its holes filled (one pass: the kept tree stays as it
    /// is): a hole standing in a row takes its node's items when the node is a row (as the
    /// reader splices it), anywhere else the node itself.
    fn filled(&self, holes: &mut [Option<Node>]) -> Node {
        let take = |k: usize, holes: &mut [Option<Node>]| {
            holes
                .get_mut(k)
                .and_then(Option::take)
                .unwrap_or_else(|| Node::Error("a hole filled twice".into()))
        };
        let boxed = |b: &Node, holes: &mut [Option<Node>]| Box::new(b.filled(holes));
        match self {
            Node::Hole(k) => take(*k, holes),
            Node::Row(items) => {
                let mut out = Vec::with_capacity(items.len());
                let mut filled = false;
                for item in items {
                    match item {
                        Node::Hole(k) => {
                            filled = true;
                            match take(*k, holes) {
                                Node::Row(inner) => out.extend(inner),
                                n => out.push(n),
                            }
                        }
                        other => out.push(other.filled(holes)),
                    }
                }
                if filled {
                    stretch_parentheses(&mut out);
                }
                Node::Row(out)
            }
            Node::Lines(lines) => Node::Lines(lines.iter().map(|l| l.filled(holes)).collect()),
            Node::Matrix(rows) => Node::Matrix(
                rows.iter()
                    .map(|r| r.iter().map(|c| c.filled(holes)).collect())
                    .collect(),
            ),
            Node::Fraction { num, den, small } => Node::Fraction {
                num: boxed(num, holes),
                den: boxed(den, holes),
                small: *small,
            },
            Node::Sqrt(x) => Node::Sqrt(boxed(x, holes)),
            Node::Root { radicand, index } => Node::Root {
                radicand: boxed(radicand, holes),
                index: boxed(index, holes),
            },
            Node::Scripts { base, sub, sup } => Node::Scripts {
                base: boxed(base, holes),
                sub: sub.as_deref().map(|b| boxed(b, holes)),
                sup: sup.as_deref().map(|b| boxed(b, holes)),
            },
            Node::Accent { base, accent } => Node::Accent {
                base: boxed(base, holes),
                accent: accent.clone(),
            },
            Node::Fenced { open, close, body } => Node::Fenced {
                open: open.clone(),
                close: close.clone(),
                body: boxed(body, holes),
            },
            leaf => leaf.clone(),
        }
    }

    /// No formula (a step with nothing to substitute).
    pub fn none() -> Node {
        Node::Row(Vec::new())
    }

    /// No number in it is ∞ or NaN (the formatter's only ways of writing a non-finite value).
    pub fn is_finite(&self) -> bool {
        match self {
            Node::Number(n) => n != "NaN",
            Node::Ident(t, _) => t != "∞",
            Node::Row(items) | Node::Lines(items) => items.iter().all(Node::is_finite),
            Node::Matrix(rows) => rows.iter().flatten().all(Node::is_finite),
            Node::Fraction { num, den, .. } => num.is_finite() && den.is_finite(),
            Node::Sqrt(x) => x.is_finite(),
            Node::Root { radicand, index } => radicand.is_finite() && index.is_finite(),
            Node::Scripts { base, sub, sup } => {
                base.is_finite()
                    && sub.as_ref().is_none_or(|b| b.is_finite())
                    && sup.as_ref().is_none_or(|p| p.is_finite())
            }
            Node::Accent { base, .. } => base.is_finite(),
            Node::Fenced { body, .. } => body.is_finite(),
            _ => true,
        }
    }

    /// The formula cut where a narrow screen may wrap it: lines (of a `gathered` block), each a
    /// list of pieces that the page lays out side by side and wraps. A top-level row is cut
    /// after a separator (`,\quad`: the comma stays, the space goes), before every relation
    /// after the first of a clause (`x' = a = b` is cut before `= b`, so a left side stays with
    /// its first right side) and before a first one whose right side is a matrix when the left
    /// side is long (`R_y(θ_y)R_x(θ_x)T(−P_0)` may then sit above `= [matrix]`), and between two
    /// matrices multiplied side by side (one factor per piece); nothing inside a matrix, a
    /// fraction or a script is ever cut. Each piece is a run
    /// of the formula's own nodes (nothing is copied).
    pub fn pieces(&self) -> Vec<Vec<&[Node]>> {
        match self {
            Node::Lines(lines) => lines.iter().flat_map(Node::pieces).collect(),
            Node::Row(items) if !items.iter().any(|i| matches!(i, Node::TextStyle)) => {
                let mut pieces = Vec::new();
                let mut start = 0;
                // Relations met in this clause (since the last separator).
                let mut relations = 0;
                for (k, item) in items.iter().enumerate() {
                    let relation = matches!(item, Node::Operator(o)
                        if matches!(o.as_ref(), "=" | "⇒" | "⟺" | "⇔" | "≈" | ":=" | "≡"));
                    let factor = matches!(item, Node::Matrix(_))
                        && k > start
                        && matches!(items[k - 1], Node::Matrix(_) | Node::Fenced { .. });
                    // A long left side (a product of three factors, `R_y(θ_y)R_x(θ_x)T(−P_0)`)
                    // may sit above `= [matrix]`; a short one (`R_x(−θ_x)`) stays with it.
                    let before_matrix =
                        matches!(items.get(k + 1), Some(Node::Matrix(_))) && k - start >= 10;
                    match item {
                        Node::Space(n) if *n >= 18 => {
                            if k > start {
                                pieces.push(&items[start..k]);
                            }
                            start = k + 1;
                            relations = 0;
                        }
                        _ if ((relation && (relations > 0 || before_matrix)) || factor)
                            && k > start =>
                        {
                            pieces.push(&items[start..k]);
                            start = k;
                        }
                        _ => {}
                    }
                    if relation {
                        relations += 1;
                    }
                }
                if start < items.len() {
                    pieces.push(&items[start..]);
                }
                vec![pieces]
            }
            other => vec![vec![std::slice::from_ref(other)]],
        }
    }

    /// A run of nodes (a piece of [`Node::pieces`]) as one MathML Core formula.
    pub fn mathml_of(items: &[Node], display: bool) -> String {
        // Most pieces are a few hundred bytes to 2 KB (a 4×4 matrix of exact forms): room for
        // them from the start instead of five or six doublings.
        let mut out = String::with_capacity(1024);
        out.push_str(if display {
            "<math xmlns='http://www.w3.org/1998/Math/MathML' display='block'>"
        } else {
            "<math xmlns='http://www.w3.org/1998/Math/MathML'>"
        });
        match items {
            [one] => one.mathml_into(&mut out),
            _ => Node::row_mathml_into(items, &mut out),
        }
        out.push_str("</math>");
        out
    }

    pub fn is_empty(&self) -> bool {
        matches!(self, Node::Row(items) if items.is_empty())
    }

    /// A number as the formatter shows it (`0.5`, `-0.5`, `3.2e-9`, `∞`): the sign as an
    /// operator and scientific notation as m × 10^e.
    pub fn number(shown: &str) -> Node {
        let (sign, digits) = match shown.strip_prefix('-').or_else(|| shown.strip_prefix('−')) {
            Some(rest) => (true, rest),
            None => (false, shown),
        };
        let body = match digits.split_once('e') {
            Some((m, e)) => {
                let exp = match e.strip_prefix('-') {
                    Some(k) => Node::Row(vec![
                        Node::Operator("−".into()),
                        Node::Number(k.trim_start_matches('+').to_string().into()),
                    ]),
                    None => Node::Number(e.trim_start_matches('+').to_string().into()),
                };
                vec![
                    Node::Number(m.to_string().into()),
                    Node::Operator("×".into()),
                    Node::Scripts {
                        base: Box::new(Node::Number("10".into())),
                        sub: None,
                        sup: Some(Box::new(exp)),
                    },
                ]
            }
            None if digits == "∞" => vec![Node::Ident("∞".into(), Style::Upright)],
            None => vec![Node::Number(digits.to_string().into())],
        };
        let mut items = Vec::with_capacity(body.len() + 1);
        if sign {
            items.push(Node::Operator("−".into()));
        }
        items.extend(body);
        if items.len() == 1 {
            items.pop().unwrap_or_else(Node::none)
        } else {
            Node::Row(items)
        }
    }

    /// Nodes side by side.
    pub fn row(items: Vec<Node>) -> Node {
        Node::Row(items)
    }

    /// Nodes with `separator` (LaTeX of the core's, such as `,\ `) between them.
    pub fn join(items: impl IntoIterator<Item = Node>, separator: &'static str) -> Node {
        let sep = Node::from(separator);
        let mut out = Vec::new();
        for (k, item) in items.into_iter().enumerate() {
            if k > 0 {
                match &sep {
                    Node::Row(s) => out.extend(s.iter().cloned()),
                    s => out.push(s.clone()),
                }
            }
            match item {
                Node::Row(inner) => out.extend(inner),
                other => out.push(other),
            }
        }
        Node::Row(out)
    }

    /// A label of the core's (`p'_{1}`, `R_z(\theta)`): LaTeX made from its own symbols and
    /// indices, never from a number it computed or a text it was given.
    pub fn label(latex: &str) -> Node {
        read(latex)
    }

    /// Formulas one per line (`gathered`, so that the line breaks survive any renderer).
    pub fn lines(lines: Vec<Node>) -> Node {
        Node::Lines(lines)
    }

    /// A matrix (or, with one entry per row, a column vector) between brackets.
    pub fn matrix(rows: Vec<Vec<Node>>) -> Node {
        Node::Matrix(rows)
    }
}

/// The core's LaTeX as MathML Core ([`read`], then drawn).
pub fn mathml(latex: &str, display: bool) -> String {
    read(latex).mathml(display)
}

struct Parser<'a> {
    s: &'a str,
    /// The same text when it lives as long as the program: nodes then borrow from it.
    statik: Option<&'static str>,
    i: usize,
    /// In a template, the count of its `#` holes so far (each marked [`Node::Hole`]); outside
    /// one, a `#` is an error.
    marks: Option<usize>,
}

/// What ends a row.
#[derive(Clone, Copy, PartialEq)]
enum Stop {
    Brace,
    Cell,
    Line,
    End,
    Right,
    Bracket,
}

impl<'a> Parser<'a> {
    fn error(&self, message: &str) -> ParseError {
        ParseError {
            at: self.i,
            message: message.to_string(),
        }
    }

    /// The text from `a` to `b`, borrowed where the template is static.
    fn text(&self, a: usize, b: usize) -> Str {
        match self.statik {
            Some(s) => Str::Borrowed(cut(s, a..b)),
            None => Str::Owned(cut(self.s, a..b).to_string()),
        }
    }

    /// An operator character (LaTeX's `-` is a minus sign).
    fn operator(&self, c: char) -> Str {
        if c == '-' {
            Str::Borrowed("−")
        } else {
            self.text(self.i - c.len_utf8(), self.i)
        }
    }

    fn peek(&self) -> Option<char> {
        cut(self.s, self.i..).chars().next()
    }

    fn skip_space(&mut self) {
        while let Some(c) = self.peek() {
            if c.is_whitespace() {
                self.i += c.len_utf8();
            } else {
                break;
            }
        }
    }

    /// The command after a backslash at `self.i` (letters, or one other character), without
    /// consuming it.
    fn command_at(&self, at: usize) -> Option<&'a str> {
        let rest = self.s.get(at..)?.strip_prefix('\\')?;
        let letters = rest
            .char_indices()
            .find(|(_, c)| !c.is_ascii_alphabetic())
            .map_or(rest.len(), |(k, _)| k);
        if letters > 0 {
            Some(cut(rest, ..letters))
        } else {
            rest.chars().next().map(|c| cut(rest, ..c.len_utf8()))
        }
    }

    /// What, if anything, ends the row at the current position.
    fn stop_here(&self) -> Option<Stop> {
        match self.peek()? {
            '}' => Some(Stop::Brace),
            '&' => Some(Stop::Cell),
            ']' => Some(Stop::Bracket),
            '\\' => match self.command_at(self.i)? {
                "\\" => Some(Stop::Line),
                "end" => Some(Stop::End),
                "right" => Some(Stop::Right),
                _ => None,
            },
            _ => None,
        }
    }

    /// Nodes up to one of `stops` (or the end of input); the stop itself is not consumed.
    fn row(&mut self, stops: &[Stop]) -> Result<Node, ParseError> {
        let mut items = Vec::new();
        loop {
            self.skip_space();
            if self.i >= self.s.len() {
                break;
            }
            if let Some(stop) = self.stop_here() {
                if stops.contains(&stop) {
                    break;
                }
                if stop != Stop::Bracket {
                    return Err(self.error("unexpected end of a group"));
                }
            }
            let atom = self.atom()?;
            let atom = self.scripts(atom)?;
            items.push(atom);
        }
        Ok(if items.len() == 1 {
            items.pop().unwrap_or(Node::Row(Vec::new()))
        } else {
            Node::Row(items)
        })
    }

    /// Sub- and superscripts (and primes) after a base.
    fn scripts(&mut self, base: Node) -> Result<Node, ParseError> {
        let mut sub = None;
        let mut sup: Option<Node> = None;
        loop {
            self.skip_space();
            match self.peek() {
                Some('_') => {
                    if sub.is_some() {
                        return Err(self.error("double subscript"));
                    }
                    self.i += 1;
                    sub = Some(self.argument()?);
                }
                Some('^') => {
                    if sup.is_some() {
                        return Err(self.error("double superscript"));
                    }
                    self.i += 1;
                    sup = Some(self.argument()?);
                }
                Some('\'') => {
                    if sup.is_some() {
                        return Err(self.error("a prime after a superscript"));
                    }
                    self.i += 1;
                    sup = Some(Node::Operator("′".into()));
                }
                _ => break,
            }
        }
        if sub.is_none() && sup.is_none() {
            return Ok(base);
        }
        Ok(Node::Scripts {
            base: Box::new(base),
            sub: sub.map(Box::new),
            sup: sup.map(Box::new),
        })
    }

    /// A braced group, or a single character or command (`\tfrac12`, `x^2`, `^\circ`).
    fn argument(&mut self) -> Result<Node, ParseError> {
        self.skip_space();
        match self.peek() {
            Some('{') => self.group(),
            Some('\\') | Some('#') => self.atom(),
            Some(c) if c.is_ascii_digit() => {
                self.i += 1;
                Ok(Node::Number(self.text(self.i - 1, self.i)))
            }
            Some(c) if c.is_alphabetic() => {
                self.i += c.len_utf8();
                Ok(Node::Ident(
                    self.text(self.i - c.len_utf8(), self.i),
                    Style::Italic,
                ))
            }
            Some(c) if matches!(c, '+' | '-' | '*') => {
                self.i += 1;
                Ok(Node::Operator(self.operator(c)))
            }
            _ => Err(self.error("a script or argument is missing")),
        }
    }

    fn group(&mut self) -> Result<Node, ParseError> {
        self.require('{')?;
        let inner = self.row(&[Stop::Brace])?;
        self.require('}')?;
        Ok(inner)
    }

    fn require(&mut self, c: char) -> Result<(), ParseError> {
        self.skip_space();
        if self.peek() == Some(c) {
            self.i += c.len_utf8();
            Ok(())
        } else {
            Err(self.error(&format!("expected {c}")))
        }
    }

    /// Where the raw text of a braced group lies (see [`Parser::raw_group`]).
    fn raw_span(&mut self) -> Result<(usize, usize), ParseError> {
        let t = self.raw_group()?;
        let end = self.i - 1;
        Ok((end - t.len(), end))
    }

    /// The raw text of a braced group (for `\text`, `\operatorname`, environment names).
    fn raw_group(&mut self) -> Result<&'a str, ParseError> {
        self.require('{')?;
        let start = self.i;
        let mut depth = 0usize;
        for (k, c) in cut(self.s, start..).char_indices() {
            match c {
                '{' => depth += 1,
                '}' if depth == 0 => {
                    self.i = start + k + 1;
                    return Ok(cut(self.s, start..start + k));
                }
                '}' => depth -= 1,
                '\\' | '$' | '^' | '_' | '&' | '#' | '%' | '~' => {
                    return Err(ParseError {
                        at: start + k,
                        message: "a special character inside text".into(),
                    })
                }
                _ => {}
            }
        }
        Err(self.error("unclosed brace"))
    }

    fn hole(&mut self) -> Result<Node, ParseError> {
        let k = self
            .marks
            .ok_or_else(|| self.error("a hole outside a template"))?;
        self.i += 1;
        self.marks = Some(k + 1);
        Ok(Node::Hole(k))
    }

    fn atom(&mut self) -> Result<Node, ParseError> {
        let c = self.peek().ok_or_else(|| self.error("unexpected end"))?;
        match c {
            '{' => self.group(),
            '#' => self.hole(),
            '\\' => self.command(),
            '0'..='9' | '.' => {
                let start = self.i;
                while let Some(d) = self.peek() {
                    if d.is_ascii_digit() || d == '.' {
                        self.i += 1;
                    } else {
                        break;
                    }
                }
                Ok(Node::Number(self.text(start, self.i)))
            }
            '^' | '_' => Err(self.error("a script without a base")),
            '$' | '%' | '~' => Err(self.error("a special character")),
            c if c.is_alphabetic() => {
                self.i += c.len_utf8();
                Ok(Node::Ident(
                    self.text(self.i - c.len_utf8(), self.i),
                    Style::Italic,
                ))
            }
            ':' if cut(self.s, self.i..).starts_with(":=") => {
                // One relation, as TeX spaces it (two would be spaced apart).
                self.i += 2;
                Ok(Node::Operator(":=".into()))
            }
            c => {
                self.i += c.len_utf8();
                Ok(Node::Operator(self.operator(c)))
            }
        }
    }

    fn command(&mut self) -> Result<Node, ParseError> {
        let name = self
            .command_at(self.i)
            .ok_or_else(|| self.error("a lone backslash"))?;
        let at = self.i;
        self.i += 1 + name.len();
        if let Some(&(_, em)) = SPACES.iter().find(|(n, _)| *n == name) {
            return Ok(Node::Space(em));
        }
        if let Some((c, ident)) = symbol(name) {
            return Ok(if ident {
                Node::Ident(c.into(), Style::Italic)
            } else {
                Node::Operator(c.into())
            });
        }
        if let Some(&f) = FUNCTIONS.iter().find(|&&f| f == name) {
            return Ok(Node::Ident(f.into(), Style::Operator));
        }
        match name {
            "frac" | "tfrac" | "dfrac" => {
                let num = self.argument()?;
                let den = self.argument()?;
                Ok(Node::Fraction {
                    num: Box::new(num),
                    den: Box::new(den),
                    small: name == "tfrac",
                })
            }
            "sqrt" => {
                self.skip_space();
                if self.peek() == Some('[') {
                    self.i += 1;
                    let index = self.row(&[Stop::Bracket])?;
                    self.require(']')?;
                    let radicand = self.argument()?;
                    Ok(Node::Root {
                        radicand: Box::new(radicand),
                        index: Box::new(index),
                    })
                } else {
                    Ok(Node::Sqrt(Box::new(self.argument()?)))
                }
            }
            "text" | "mathrm" => {
                let (a, b) = self.raw_span()?;
                Ok(Node::Text(self.text(a, b))).map(|t| match (name, t) {
                    ("mathrm", Node::Text(t)) => Node::Ident(t, Style::Upright),
                    (_, t) => t,
                })
            }
            "operatorname" => {
                let (a, b) = self.raw_span()?;
                Ok(Node::Ident(self.text(a, b), Style::Operator))
            }
            "mathbf" => {
                let t = self.raw_group()?;
                if t.chars().all(|c| c.is_alphanumeric()) && !t.is_empty() {
                    Ok(Node::Ident(t.to_string().into(), Style::Bold))
                } else {
                    Err(self.error("\\mathbf takes letters only"))
                }
            }
            "hat" => Ok(Node::Accent {
                base: Box::new(self.argument()?),
                accent: "^".into(),
            }),
            // The mean's bar (q̄, R̄): U+00AF, as MathML Core's accents are written.
            "bar" => Ok(Node::Accent {
                base: Box::new(self.argument()?),
                accent: "¯".into(),
            }),
            "textstyle" => Ok(Node::TextStyle),
            "sum" => Ok(Node::Large("∑".into())),
            "big" => {
                self.skip_space();
                let c = self
                    .peek()
                    .ok_or_else(|| self.error("\\big without a fence"))?;
                if !matches!(c, '(' | ')' | '[' | ']' | '|') {
                    return Err(self.error("\\big without a fence"));
                }
                self.i += 1;
                Ok(Node::Big(c.to_string()))
            }
            "left" => {
                let open = self.delimiter()?;
                let body = self.row(&[Stop::Right])?;
                if self.stop_here() != Some(Stop::Right) {
                    return Err(self.error("\\left without \\right"));
                }
                self.i += "\\right".len();
                let close = self.delimiter()?;
                Ok(Node::Fenced {
                    open: open.into(),
                    close: close.into(),
                    body: Box::new(body),
                })
            }
            "begin" => {
                let env = self.raw_group()?;
                let rows = self.environment_rows()?;
                let end = self.raw_group()?;
                if end != env {
                    return Err(self.error("\\end does not match its \\begin"));
                }
                match env {
                    "bmatrix" => Ok(Node::Matrix(rows)),
                    "gathered" => rows
                        .into_iter()
                        .map(|mut r| {
                            if r.len() == 1 {
                                Ok(r.pop().unwrap_or(Node::Row(Vec::new())))
                            } else {
                                Err(self.error("a line of gathered has an &"))
                            }
                        })
                        .collect::<Result<Vec<_>, _>>()
                        .map(Node::Lines),
                    _ => Err(ParseError {
                        at,
                        message: format!("unknown environment {env}"),
                    }),
                }
            }
            _ => Err(ParseError {
                at,
                message: format!("unknown command \\{name}"),
            }),
        }
    }

    /// The rows of an environment up to its `\end` (which is left for the caller, the `\end`
    /// consumed).
    fn environment_rows(&mut self) -> Result<Vec<Vec<Node>>, ParseError> {
        let mut rows = Vec::new();
        let mut row = Vec::new();
        loop {
            let cell = self.row(&[Stop::Cell, Stop::Line, Stop::End])?;
            row.push(cell);
            match self.stop_here() {
                Some(Stop::Cell) => self.i += 1,
                Some(Stop::Line) => {
                    self.i += 2;
                    rows.push(std::mem::take(&mut row));
                }
                Some(Stop::End) => {
                    self.i += "\\end".len();
                    rows.push(row);
                    break;
                }
                _ => return Err(self.error("an environment without \\end")),
            }
        }
        let width = rows.first().map_or(0, Vec::len);
        if rows.iter().any(|r| r.len() != width) {
            return Err(self.error("rows of different lengths"));
        }
        Ok(rows)
    }

    /// A fence after `\left` or `\right`.
    fn delimiter(&mut self) -> Result<String, ParseError> {
        self.skip_space();
        match self.peek() {
            Some(c) if matches!(c, '(' | ')' | '[' | ']' | '|' | '.') => {
                self.i += 1;
                Ok(if c == '.' {
                    String::new()
                } else {
                    c.to_string()
                })
            }
            Some('\\') => {
                let name = self.command_at(self.i).unwrap_or("");
                match symbol(name) {
                    Some((c, false)) if ["⟨", "⟩", "‖", "|", "{", "}"].contains(&c) => {
                        self.i += 1 + name.len();
                        Ok(c.to_string())
                    }
                    _ => Err(self.error("not a fence after \\left or \\right")),
                }
            }
            _ => Err(self.error("a fence is missing after \\left or \\right")),
        }
    }
}

/// Parentheses of a template around something taller than a line of text (a fraction, a
/// matrix) stretch to it: `(#)` filled with ½ becomes `\left( … \right)`, also when the
/// closing one carries a script (`(#)^2`).
fn stretch_parentheses(items: &mut Vec<Node>) {
    fn tall(n: &Node) -> bool {
        match n {
            Node::Fraction { small, .. } => !small,
            Node::Matrix(_) | Node::Lines(_) => true,
            Node::Row(items) => items.iter().any(tall),
            Node::Sqrt(x) | Node::Accent { base: x, .. } | Node::Fenced { body: x, .. } => tall(x),
            Node::Scripts { base, .. } => tall(base),
            _ => false,
        }
    }
    let is = |n: &Node, c: &str| matches!(n, Node::Operator(o) if o == c);
    let closing = |n: &Node| match n {
        Node::Scripts { base, .. } => is(base, ")"),
        n => is(n, ")"),
    };
    let mut k = 0;
    while k < items.len() {
        if !is(&items[k], "(") {
            k += 1;
            continue;
        }
        // The matching closing parenthesis.
        let mut depth = 0;
        let mut end = None;
        for (j, n) in items.iter().enumerate().skip(k + 1) {
            if is(n, "(") {
                depth += 1;
            } else if closing(n) {
                if depth == 0 {
                    end = Some(j);
                    break;
                }
                depth -= 1;
            }
        }
        let Some(j) = end else { break };
        if items[k + 1..j].iter().any(tall) {
            let body: Vec<Node> = items.drain(k + 1..j).collect();
            let fenced = Node::Fenced {
                open: "(".into(),
                close: ")".into(),
                body: Box::new(Node::Row(body)),
            };
            let close = items.remove(k + 1);
            items[k] = match close {
                Node::Scripts { sub, sup, .. } => Node::Scripts {
                    base: Box::new(fenced),
                    sub,
                    sup,
                },
                _ => fenced,
            };
        }
        k += 1;
    }
}

/// A sign at the start of a row or after another operator (not a closing fence), a space or a
/// function name is unary: drawn without the spaces of a binary operator (`(−θ)`, `⟨−½`).
pub(crate) fn is_unary(items: &[Node], k: usize) -> bool {
    let sign = matches!(&items[k], Node::Operator(o) if matches!(o.as_ref(), "−" | "+" | "±"));
    sign && (k == 0
        || match &items[k - 1] {
            Node::Operator(p) => !matches!(p.as_ref(), ")" | "]" | "|" | "‖" | "⟩" | "′" | "!"),
            Node::Space(_) | Node::Ident(_, Style::Operator) | Node::TextStyle => true,
            Node::Big(f) => matches!(f.as_ref(), "(" | "["),
            _ => false,
        })
}

/// Text as XML character data. Attribute values are the core's own and quoted with `'`, and a
/// `'` in text is escaped, so `='` only ever opens an attribute's value (the page counts them,
/// web/src/render.js `sanitized`); a `"` in text is escaped too, so that the JSON answer needs
/// no escapes in its MathML. The
/// characters escaped are ASCII, never inside a longer UTF-8 sequence, so the text between them
/// is copied whole.
fn escape(s: &str, out: &mut String) {
    let mut from = 0;
    for (i, b) in s.bytes().enumerate() {
        let entity = match b {
            b'<' => "&lt;",
            b'>' => "&gt;",
            b'&' => "&amp;",
            b'"' => "&quot;",
            b'\'' => "&apos;",
            _ => continue,
        };
        out.push_str(cut(s, from..i));
        out.push_str(entity);
        from = i + 1;
    }
    out.push_str(cut(s, from..));
}

/// Fences and separators, whose spacing MathML's operator dictionary would otherwise guess.
fn is_fence(s: &str) -> bool {
    matches!(s, "(" | ")" | "[" | "]" | "|" | "‖" | "⟨" | "⟩" | "{" | "}")
}

impl Node {
    /// The formula as MathML Core (`<math>` with `display="block"` when `display`).
    pub fn mathml(&self, display: bool) -> String {
        let mut out = String::from(if display {
            "<math xmlns='http://www.w3.org/1998/Math/MathML' display='block'>"
        } else {
            "<math xmlns='http://www.w3.org/1998/Math/MathML'>"
        });
        self.mathml_into(&mut out);
        out.push_str("</math>");
        out
    }

    fn element(out: &mut String, tag: &str, attrs: &str, text: &str) {
        out.push('<');
        out.push_str(tag);
        out.push_str(attrs);
        out.push('>');
        escape(text, out);
        out.push_str("</");
        out.push_str(tag);
        out.push('>');
    }

    fn wrapped(out: &mut String, tag: &str, attrs: &str, children: &[&Node]) {
        out.push('<');
        out.push_str(tag);
        out.push_str(attrs);
        out.push('>');
        for c in children {
            c.mathml_arg(out);
        }
        out.push_str("</");
        out.push_str(tag);
        out.push('>');
    }

    /// As an argument of a fraction or script: exactly one element.
    fn mathml_arg(&self, out: &mut String) {
        match self {
            Node::Row(items) if items.len() != 1 => {
                out.push_str("<mrow>");
                self.mathml_into(out);
                out.push_str("</mrow>");
            }
            Node::Space(_) | Node::TextStyle => {
                out.push_str("<mrow>");
                self.mathml_into(out);
                out.push_str("</mrow>");
            }
            // One element: the name without its function-application sign.
            Node::Ident(t, Style::Operator) => Self::element(out, "mi", "", t),
            _ => self.mathml_into(out),
        }
    }

    fn mathml_into(&self, out: &mut String) {
        match self {
            Node::Number(n) => Self::element(out, "mn", "", n),
            Node::Ident(t, style) => Self::ident(out, t, *style, None),
            Node::Operator(o) => {
                // Fences as TeX spaces them (none), not as MathML's dictionary guesses for
                // an operator in the middle of a row.
                let attrs = if is_fence(o) {
                    " stretchy='false' lspace='0' rspace='0'"
                } else {
                    ""
                };
                Self::element(out, "mo", attrs, o)
            }
            Node::Large(o) => Self::element(out, "mo", " largeop='true'", o),
            Node::Text(t) => Self::element(out, "mtext", "", t),
            Node::Space(n) => {
                out.push_str(&format!(
                    "<mspace width='{}em'></mspace>",
                    crate::base::format::number(*n as f64 / 18.0, 4)
                ));
            }
            Node::Row(items) => Node::row_mathml_into(items, out),
            Node::Fraction { num, den, small } => {
                if *small {
                    out.push_str("<mstyle displaystyle='false'>");
                }
                Self::wrapped(out, "mfrac", "", &[num, den]);
                if *small {
                    out.push_str("</mstyle>");
                }
            }
            Node::Sqrt(x) => {
                out.push_str("<msqrt>");
                x.mathml_into(out);
                out.push_str("</msqrt>");
            }
            Node::Root { radicand, index } => Self::wrapped(out, "mroot", "", &[radicand, index]),
            Node::Scripts { base, sub, sup } => match (sub, sup) {
                (Some(b), Some(p)) => Self::wrapped(out, "msubsup", "", &[base, b, p]),
                (Some(b), None) => Self::wrapped(out, "msub", "", &[base, b]),
                (None, Some(p)) => Self::wrapped(out, "msup", "", &[base, p]),
                (None, None) => base.mathml_into(out),
            },
            Node::Accent { base, accent } => {
                out.push_str("<mover accent='true'>");
                base.mathml_arg(out);
                Self::element(out, "mo", "", accent);
                out.push_str("</mover>");
            }
            Node::Fenced { open, close, body } => {
                out.push_str("<mrow>");
                if !open.is_empty() {
                    Self::element(out, "mo", " fence='true'", open);
                }
                body.mathml_into(out);
                if !close.is_empty() {
                    Self::element(out, "mo", " fence='true'", close);
                }
                out.push_str("</mrow>");
            }
            Node::Big(f) => Self::element(
                out,
                "mo",
                " fence='true' stretchy='true' minsize='1.2em' maxsize='1.2em' lspace='0' rspace='0'",
                f,
            ),
            Node::Matrix(rows) => {
                out.push_str("<mrow><mo fence='true'>[</mo>");
                Self::table(out, rows.iter().map(|r| r.as_slice()), "matrix");
                out.push_str("<mo fence='true'>]</mo></mrow>");
            }
            Node::Lines(lines) => {
                Self::table(out, lines.iter().map(std::slice::from_ref), "lines");
            }
            Node::TextStyle => {}
            Node::Error(t) => {
                out.push_str("<merror>");
                Self::element(out, "mtext", "", t);
                out.push_str("</merror>");
            }
            Node::Hole(_) => out.push_str("<merror><mtext>?</mtext></merror>"),
        }
    }

    fn row_mathml_into(items: &[Node], out: &mut String) {
        let mut skip = false;
        for (k, item) in items.iter().enumerate() {
            if std::mem::take(&mut skip) {
                continue;
            }
            match item {
                Node::TextStyle => {
                    // The rest of the row in text style.
                    out.push_str("<mstyle displaystyle='false'>");
                    Node::row_mathml_into(&items[k + 1..], out);
                    out.push_str("</mstyle>");
                    break;
                }
                // A negative number is one <mn> (the sign drawn as the unary minus is, with no
                // space): a number whose sign flips keeps its elements, so the page sets its text
                // instead of drawing the formula anew (web/src/render.js, retext).
                Node::Operator(o)
                    if o.as_ref() == "−"
                        && is_unary(items, k)
                        && matches!(items.get(k + 1), Some(Node::Number(_))) =>
                {
                    if let Some(Node::Number(n)) = items.get(k + 1) {
                        out.push_str("<mn>−");
                        escape(n, out);
                        out.push_str("</mn>");
                        skip = true;
                    }
                }
                Node::Operator(o) if is_unary(items, k) => {
                    Self::element(out, "mo", " lspace='0' rspace='0'", o)
                }
                Node::Ident(t, style) => Self::ident(out, t, *style, items.get(k + 1)),
                _ => item.mathml_into(out),
            }
        }
    }

    /// An identifier; after a function name the invisible function application, with TeX's
    /// thin space before an operand (`cos θ`, but `slerp(q₁, q₂, t)` and `Lerp =`).
    fn ident(out: &mut String, t: &str, style: Style, next: Option<&Node>) {
        let attrs = match (style, t.chars().count()) {
            (Style::Bold, _) => " mathvariant='bold'",
            (Style::Italic, _) | (Style::Upright | Style::Operator, 2..) => "",
            (Style::Upright | Style::Operator, _) => " mathvariant='normal'",
        };
        Self::element(out, "mi", attrs, t);
        if style == Style::Operator {
            // The thin space only before an operand written without parentheses.
            let operand = matches!(
                next,
                Some(
                    Node::Ident(..)
                        | Node::Number(_)
                        | Node::Scripts { .. }
                        | Node::Fraction { .. }
                        | Node::Sqrt(_)
                        | Node::Accent { .. }
                        | Node::Row(_)
                )
            );
            out.push_str(if operand {
                "<mo lspace='0' rspace='0.1667em'>\u{2061}</mo>"
            } else {
                "<mo>\u{2061}</mo>"
            });
        }
    }

    fn table<'a>(out: &mut String, rows: impl Iterator<Item = &'a [Node]>, class: &str) {
        out.push_str("<mtable class='");
        out.push_str(class);
        out.push_str("'>");
        for row in rows {
            out.push_str("<mtr>");
            for cell in row {
                out.push_str("<mtd>");
                cell.mathml_into(out);
                out.push_str("</mtd>");
            }
            out.push_str("</mtr>");
        }
        out.push_str("</mtable>");
    }

    /// The formula as LaTeX (amsmath), for copying.
    pub fn latex(&self) -> String {
        let mut out = String::new();
        self.latex_into(&mut out);
        out.trim().to_string()
    }

    fn latex_arg(&self, out: &mut String) {
        match self {
            Node::Number(n) if n.len() == 1 => out.push_str(n),
            Node::Ident(t, Style::Italic) if t.len() == 1 => out.push_str(t),
            _ => {
                out.push('{');
                self.latex_into(out);
                out.push('}');
            }
        }
    }

    fn latex_into(&self, out: &mut String) {
        let word = |out: &mut String, s: &str| {
            // A command followed by a letter needs a separating space.
            out.push_str(s);
            out.push(' ');
        };
        match self {
            Node::Number(n) => out.push_str(n),
            Node::Ident(t, style) => match (style, symbol_command(t)) {
                (Style::Italic, Some(cmd)) => word(out, &format!("\\{cmd}")),
                (Style::Italic, None) => out.push_str(t),
                (Style::Upright, _) => out.push_str(&format!("\\mathrm{{{t}}}")),
                (Style::Bold, _) => out.push_str(&format!("\\mathbf{{{t}}}")),
                (Style::Operator, _) if FUNCTIONS.contains(&t.as_ref()) => {
                    word(out, &format!("\\{t}"))
                }
                (Style::Operator, _) => out.push_str(&format!("\\operatorname{{{t}}}")),
            },
            Node::Operator(o) => match (o.as_ref(), symbol_command(o)) {
                ("−", _) => out.push('-'),
                ("′", _) => out.push('\''),
                ("{", _) => out.push_str("\\{"),
                // Bars as ordinary symbols, the same on both sides (|u| = 1 spaced as in print).
                ("|", _) => out.push('|'),
                ("‖", _) => word(out, "\\Vert"),
                ("}", _) => out.push_str("\\}"),
                (_, Some(cmd)) => word(out, &format!("\\{cmd}")),
                (o, None) => out.push_str(o),
            },
            Node::Large(o) => word(out, &format!("\\{}", large_command(o))),
            Node::Text(t) => out.push_str(&format!("\\text{{{t}}}")),
            Node::Space(n) => match SPACES.iter().find(|(_, em)| em == n) {
                Some((" ", _)) => out.push_str("\\ "),
                Some((name, _)) if name.len() > 1 => word(out, &format!("\\{name}")),
                Some((name, _)) => out.push_str(&format!("\\{name}")),
                None => out.push_str(&format!(
                    "\\hspace{{{}em}}",
                    crate::base::format::number(*n as f64 / 18.0, 4)
                )),
            },
            // A row inside a row came from a braced group: braced again, the same tree.
            Node::Row(items) => items.iter().for_each(|i| match i {
                Node::Row(_) => i.latex_arg_braced(out),
                _ => i.latex_into(out),
            }),
            Node::Fraction { num, den, small } => {
                out.push_str(if *small { "\\tfrac" } else { "\\frac" });
                num.latex_arg_braced(out);
                den.latex_arg_braced(out);
            }
            Node::Sqrt(x) => {
                out.push_str("\\sqrt");
                x.latex_arg_braced(out);
            }
            Node::Root { radicand, index } => {
                out.push_str("\\sqrt[");
                index.latex_into(out);
                out.push(']');
                radicand.latex_arg_braced(out);
            }
            Node::Scripts { base, sub, sup } => {
                base.latex_base(out);
                if let Some(b) = sub {
                    out.push('_');
                    b.latex_arg(out);
                }
                if let Some(p) = sup {
                    if **p == Node::Operator("′".into()) {
                        out.push('\'');
                    } else {
                        out.push('^');
                        p.latex_arg(out);
                    }
                }
            }
            Node::Accent { base, accent } => {
                out.push_str(if &**accent == "¯" { "\\bar" } else { "\\hat" });
                base.latex_arg_braced(out);
            }
            Node::Fenced { open, close, body } => {
                out.push_str("\\left");
                out.push_str(&latex_fence(open));
                body.latex_into(out);
                out.push_str("\\right");
                out.push_str(&latex_fence(close));
            }
            Node::Big(f) => out.push_str(&format!("\\big{f}")),
            Node::Matrix(rows) => {
                out.push_str("\\begin{bmatrix} ");
                Self::latex_rows(out, rows.iter().map(|r| r.as_slice()));
                out.push_str(" \\end{bmatrix}");
            }
            Node::Lines(lines) => {
                out.push_str("\\begin{gathered} ");
                Self::latex_rows(out, lines.iter().map(std::slice::from_ref));
                out.push_str(" \\end{gathered}");
            }
            Node::TextStyle => word(out, "\\textstyle"),
            Node::Error(_) | Node::Hole(_) => {
                out.push_str("\\text{(a formula the calculator could not write)}")
            }
        }
    }

    /// A base of scripts: braced unless it is one atom.
    fn latex_base(&self, out: &mut String) {
        match self {
            Node::Row(_) | Node::Scripts { .. } | Node::Fraction { .. } => {
                out.push('{');
                self.latex_into(out);
                out.push('}');
            }
            _ => self.latex_into(out),
        }
    }

    fn latex_arg_braced(&self, out: &mut String) {
        out.push('{');
        self.latex_into(out);
        out.push('}');
    }

    fn latex_rows<'a>(out: &mut String, rows: impl Iterator<Item = &'a [Node]>) {
        for (k, row) in rows.enumerate() {
            if k > 0 {
                out.push_str(" \\\\ ");
            }
            for (j, cell) in row.iter().enumerate() {
                if j > 0 {
                    out.push_str(" & ");
                }
                cell.latex_into(out);
            }
        }
    }

    /// The formula as plain text (Unicode), for a plain copy and for screen readers' fallbacks:
    /// fractions as (a)/(b), matrices as [[a, b], [c, d]], scripts with _ and ^.
    pub fn text(&self) -> String {
        let mut out = String::new();
        self.text_into(&mut out);
        out.split_whitespace().collect::<Vec<_>>().join(" ")
    }

    fn text_atom(&self, out: &mut String) {
        let simple = matches!(self, Node::Number(_) | Node::Ident(..) | Node::Operator(_))
            || matches!(self, Node::Row(items) if items.len() == 1);
        if simple {
            self.text_into(out);
        } else {
            out.push('(');
            self.text_into(out);
            out.push(')');
        }
    }

    fn text_into(&self, out: &mut String) {
        match self {
            Node::Number(n) => out.push_str(n),
            Node::Ident(t, Style::Operator) => {
                out.push_str(t);
                out.push(' ');
            }
            Node::Ident(t, _) | Node::Large(t) => out.push_str(t),
            Node::Operator(o) => match o.as_ref() {
                "=" | "+" | "−" | "×" | "·" | "⇒" | "⇔" | "⟺" | "≈" | "≠" | "≤" | "≥" | "≡"
                | "±" => {
                    out.push(' ');
                    out.push_str(o);
                    out.push(' ');
                }
                "," => out.push_str(", "),
                o => out.push_str(o),
            },
            Node::Text(t) => out.push_str(t),
            Node::Space(n) if *n >= 18 => out.push_str("   "),
            Node::Space(n) if *n > 0 => out.push(' '),
            Node::Space(_) | Node::TextStyle => {}
            Node::Error(t) => out.push_str(t),
            Node::Hole(_) => out.push('?'),
            Node::Row(items) => {
                for (k, item) in items.iter().enumerate() {
                    match item {
                        Node::Operator(o) if is_unary(items, k) => out.push_str(o),
                        _ => item.text_into(out),
                    }
                }
            }
            Node::Fraction { num, den, .. } => {
                num.text_atom(out);
                out.push('/');
                den.text_atom(out);
            }
            Node::Sqrt(x) => {
                out.push('√');
                x.text_atom(out);
            }
            Node::Root { radicand, index } => {
                out.push_str("root(");
                index.text_into(out);
                out.push_str(", ");
                radicand.text_into(out);
                out.push(')');
            }
            Node::Scripts { base, sub, sup } => {
                base.text_atom(out);
                if let Some(b) = sub {
                    out.push('_');
                    b.text_atom(out);
                }
                if let Some(p) = sup {
                    if **p == Node::Operator("′".into()) || **p == Node::Operator("∘".into()) {
                        out.push_str(if **p == Node::Operator("∘".into()) {
                            "°"
                        } else {
                            "′"
                        });
                    } else {
                        out.push('^');
                        p.text_atom(out);
                    }
                }
            }
            Node::Accent { base, accent } => {
                base.text_into(out);
                out.push(if &**accent == "¯" {
                    '\u{0304}'
                } else {
                    '\u{0302}'
                });
            }
            Node::Fenced { open, close, body } => {
                out.push_str(open);
                body.text_into(out);
                out.push_str(close);
            }
            Node::Big(f) => out.push_str(f),
            Node::Matrix(rows) => {
                out.push('[');
                for (k, row) in rows.iter().enumerate() {
                    if k > 0 {
                        out.push_str(", ");
                    }
                    out.push('[');
                    for (j, cell) in row.iter().enumerate() {
                        if j > 0 {
                            out.push_str(", ");
                        }
                        cell.text_into(out);
                    }
                    out.push(']');
                }
                out.push(']');
            }
            Node::Lines(lines) => {
                for (k, line) in lines.iter().enumerate() {
                    if k > 0 {
                        out.push_str(";  ");
                    }
                    line.text_into(out);
                }
            }
        }
    }
}

fn large_command(o: &str) -> &'static str {
    match o {
        "∑" => "sum",
        "∏" => "prod",
        _ => "sum",
    }
}

fn latex_fence(f: &str) -> String {
    match f {
        "" => ".".into(),
        "⟨" => "\\langle ".into(),
        "⟩" => "\\rangle ".into(),
        "‖" => "\\Vert ".into(),
        "{" => "\\{".into(),
        "}" => "\\}".into(),
        f => f.into(),
    }
}
