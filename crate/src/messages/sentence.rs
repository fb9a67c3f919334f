//! Sentences as data: every title, explanation, warning and convention of a derivation is a
//! [`Sentence`], a template with numbered slots (`"A rotation about the {0} axis leaves {0}
//! unchanged"`) and the arguments that fill them, so that a second language replaces the
//! template and keeps the arguments.
//!
//! The English template is the message's id (as in gettext): the page shows a sentence by
//! looking the id up in the language's catalogue, falling back to the id itself, and filling the
//! slots. Arguments are never English words: a number (through [`crate::base::format`]), a letter, a
//! label, a name such as `ZYX`, or another sentence's text chosen by the core.

use crate::base::cut;
use crate::base::json::{self, ToJson};

/// One sentence: its template (also its id) and the slots' arguments, then the sentences that
/// follow it in the same paragraph.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Sentence {
    pub id: &'static str,
    pub args: Vec<Part>,
    pub more: Vec<Sentence>,
    /// The English text, filled (for the core's own uses: a copied derivation, the tests).
    text: String,
}

/// `{ id, args?, more? }` (the page fills the template in its language).
impl ToJson for Sentence {
    fn write_json(&self, out: &mut String) {
        json::object(out)
            .field("id", self.id)
            .some("args", &self.args)
            .some("more", &self.more)
            .end();
    }
}

/// A slot's argument: text the core made (a number, a letter, a name), or a phrase that is
/// itself translated.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Part {
    Text(String),
    Say(Sentence),
}

/// A text as a string, a phrase as its sentence's object.
impl ToJson for Part {
    fn write_json(&self, out: &mut String) {
        match self {
            Part::Text(t) => t.write_json(out),
            Part::Say(s) => s.write_json(out),
        }
    }
}

impl Part {
    fn text(&self) -> &str {
        match self {
            Part::Text(t) => t,
            Part::Say(s) => &s.text,
        }
    }
}

impl Sentence {
    /// Whether this sentence, one of its arguments or a sentence after it is `template`'s.
    pub fn says(&self, template: &str) -> bool {
        self.id == template
            || self
                .args
                .iter()
                .any(|a| matches!(a, Part::Say(s) if s.says(template)))
            || self.more.iter().any(|s| s.says(template))
    }

    pub fn new(id: &'static str, args: Vec<Part>) -> Sentence {
        let text = fill(id, &args);
        Sentence {
            id,
            args,
            more: Vec::new(),
            text,
        }
    }

    /// The English text.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// This sentence, then `next` (one paragraph).
    pub fn and(mut self, next: Sentence) -> Sentence {
        if !next.id.is_empty() {
            if !self.text.is_empty() {
                self.text.push(' ');
            }
            self.text.push_str(&next.text);
            self.more.push(next);
        }
        self
    }

    /// No sentence (a paragraph that may get one).
    pub fn none() -> Sentence {
        Sentence::from("")
    }
}

impl From<&'static str> for Sentence {
    fn from(id: &'static str) -> Sentence {
        Sentence {
            id,
            args: Vec::new(),
            more: Vec::new(),
            text: id.to_string(),
        }
    }
}

impl std::ops::Deref for Sentence {
    type Target = str;
    fn deref(&self) -> &str {
        &self.text
    }
}

impl PartialEq<&str> for Sentence {
    /// Compares the English text.
    fn eq(&self, other: &&str) -> bool {
        self.text == *other
    }
}

impl std::fmt::Display for Sentence {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.text)
    }
}

/// An argument of a sentence: text the core made (a number through the formatter, a letter, a
/// label, a name) or a phrase ([`Sentence`]). Not implemented for `f64`, so that no number
/// reaches a sentence unformatted.
pub trait Arg {
    fn arg(self) -> Part;
}

impl Arg for &str {
    fn arg(self) -> Part {
        Part::Text(minus_signs(self.to_string()))
    }
}

impl Arg for String {
    fn arg(self) -> Part {
        Part::Text(minus_signs(self))
    }
}

/// A number, vector or list of numbers (`-0.5`, `(1, -2, 3)`, `1e-12`, `-(3√3 - 1)/9`) with its
/// minus signs the typographic one (U+2212), as values are shown on the page; text with a letter
/// in it (a label, a name, a typed word) is left as it is, hyphens and all.
fn minus_signs(text: String) -> String {
    // `matches!` rather than `str::contains`, whose substring searcher a lean build need not
    // carry (see `crate::base::cut`).
    let numeric = |c: char| {
        c.is_ascii_digit()
            || matches!(
                c,
                ' ' | '.' | ',' | ';' | '+' | '-' | '/' | '(' | ')' | '[' | ']' | 'e'
            )
            || matches!(c, '√' | 'π' | '°' | '×' | '·' | '∞' | '−')
    };
    let (mut minus, mut digit) = (false, false);
    for c in text.chars() {
        if !numeric(c) {
            return text;
        }
        minus |= c == '-';
        digit |= c.is_ascii_digit();
    }
    if minus && digit {
        text.replace('-', "−")
    } else {
        text
    }
}

impl<T: Arg + Clone> Arg for &T {
    fn arg(self) -> Part {
        self.clone().arg()
    }
}

impl Arg for char {
    fn arg(self) -> Part {
        Part::Text(self.to_string())
    }
}

impl Arg for usize {
    fn arg(self) -> Part {
        Part::Text(self.to_string())
    }
}

impl Arg for Sentence {
    fn arg(self) -> Part {
        Part::Say(self)
    }
}

/// A language's templates by [`message_key`] of their message id, as the page ships and hands
/// over its catalogue (web/src/i18n/ko.json, keyed at build time), for the text the core writes
/// itself (a copied derivation).
pub type Catalogue = std::collections::HashMap<String, String>;

/// A message's key in a [`Catalogue`]: its id (the English template) hashed with 32-bit FNV-1a
/// over its UTF-16 code units, in base 36 — the page's `messageKey` (web/src/i18n/key.js).
pub fn message_key(id: &str) -> String {
    let mut h: u32 = 0x811c_9dc5;
    for unit in id.encode_utf16() {
        h ^= u32::from(unit);
        h = h.wrapping_mul(0x0100_0193);
    }
    let mut digits = Vec::new();
    loop {
        digits.push(char::from_digit(h % 36, 36).unwrap_or('0'));
        h /= 36;
        if h == 0 {
            break;
        }
    }
    digits.iter().rev().collect()
}

/// A catalogue by English template (web/src/i18n/ko.json as translators write it), keyed as
/// the page ships it.
pub fn keyed(by_english: &std::collections::HashMap<String, String>) -> Catalogue {
    by_english
        .iter()
        .map(|(id, text)| (message_key(id), text.clone()))
        .collect()
}

/// Says sentences in a language: its catalogue (none: English, the ids themselves), and the
/// course terms already glossed. A Korean template marks a term as `[[켤레 사원수|conjugate]]`:
/// its first use reads “켤레 사원수 (conjugate)”, later ones “켤레 사원수” (as the page does).
pub struct Speaker<'a> {
    catalogue: Option<&'a Catalogue>,
    glossed: std::cell::RefCell<std::collections::HashSet<String>>,
}

impl<'a> Speaker<'a> {
    pub fn new(catalogue: Option<&'a Catalogue>) -> Self {
        Speaker {
            catalogue,
            glossed: Default::default(),
        }
    }

    /// The sentence in this language, with the sentences that follow it.
    pub fn say(&self, s: &Sentence) -> String {
        let Some(c) = self.catalogue else {
            return s.text.clone();
        };
        let template = c.get(&message_key(s.id)).map_or(s.id, String::as_str);
        let args: Vec<Part> = s
            .args
            .iter()
            .map(|a| match a {
                Part::Say(inner) => Part::Text(self.say(inner)),
                Part::Text(t) => Part::Text(t.clone()),
            })
            .collect();
        let mut text = self.terms(&particles(&fill(template, &args)));
        for next in &s.more {
            let t = self.say(next);
            if !t.is_empty() {
                if !text.is_empty() {
                    text.push(' ');
                }
                text.push_str(&t);
            }
        }
        text
    }

    fn terms(&self, text: &str) -> String {
        let mut out = String::with_capacity(text.len());
        let mut rest = text;
        while let Some(open) = rest.find("[[") {
            let Some(close) = cut(rest, open..).find("]]").map(|k| open + k) else {
                break;
            };
            out.push_str(cut(rest, ..open));
            let inner = cut(rest, open + 2..close);
            let (local, english) = inner.split_once('|').unwrap_or((inner, ""));
            out.push_str(local);
            // Korean writes the gloss against the word: 켤레 사원수(conjugate).
            if !english.is_empty() && self.glossed.borrow_mut().insert(english.to_owned()) {
                out.push('(');
                out.push_str(english);
                out.push(')');
            }
            rest = cut(rest, close + 2..);
        }
        out.push_str(rest);
        out
    }
}

/// How a text ends when read aloud in Korean: a vowel (`None`), ㄹ, or another consonant (받침).
/// A number or letter is read as Korean reads it (3 삼, 7 칠, x 엑스, l 엘); closing quotes are
/// passed over; a gloss in parentheses right after a word (`행렬(3×3)`, `θ₁(Z축에 대해)`) is
/// passed over to the word, a value in parentheses (`(0, 1, 0)`) is read to its last entry; a
/// fraction is read denominator first, so its numerator ends it (`1/2` 이분의 일, `π/6` 육분의
/// 파이); a power ends in 승 or 제곱 (`10⁻¹²`, `x²`), a consonant.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Final {
    Rieul,
    Consonant,
}

fn final_sound(before: &str) -> Option<Final> {
    let chars: Vec<char> = before.chars().collect();
    ends(&chars)
}

/// A character of a word or a number (what a gloss in parentheses follows directly).
fn in_word(c: char) -> bool {
    c.is_alphanumeric() || "₀₁₂₃₄₅₆₇₈₉′⁰¹²³⁴⁵⁶⁷⁸⁹".contains(c)
}

fn ends(chars: &[char]) -> Option<Final> {
    // A course term, [[켤레 사원수|conjugate]]: read as its Korean.
    if chars.ends_with(&[']', ']']) {
        if let Some(open) = (1..chars.len())
            .rev()
            .find(|&j| chars[j - 1] == '[' && chars[j] == '[')
        {
            let inner = &chars[open + 1..chars.len() - 2];
            let local = inner.split(|&c| c == '|').next().unwrap_or(inner);
            return ends(local);
        }
    }
    let mut i = chars.len();
    while i > 0
        && matches!(
            chars[i - 1],
            '”' | '’' | '"' | '\'' | ']' | '}' | '>' | '»' | '】' | ' '
        )
    {
        i -= 1;
    }
    let c = *chars.get(i.checked_sub(1)?)?;
    if c == ')' {
        // The parenthesis that opens it.
        let mut depth = 0;
        let mut open = None;
        for j in (0..i).rev() {
            match chars[j] {
                ')' => depth += 1,
                '(' => {
                    depth -= 1;
                    if depth == 0 {
                        open = Some(j);
                        break;
                    }
                }
                _ => {}
            }
        }
        return match open {
            Some(j) if j > 0 && in_word(chars[j - 1]) => ends(&chars[..j]),
            _ => ends(&chars[..i - 1]),
        };
    }
    if "⁰¹²³⁴⁵⁶⁷⁸⁹⁻⁺ⁿ".contains(c) {
        return Some(Final::Consonant);
    }
    // The last operand (a number, a name, √3), and a fraction bar before it.
    let mut k = i;
    while k > 0 && (in_word(chars[k - 1]) || matches!(chars[k - 1], '.' | '√' | 'π')) {
        k -= 1;
    }
    if k < i && k > 0 && chars[k - 1] == '/' {
        return ends(&chars[..k - 1]);
    }
    if ('\u{AC00}'..='\u{D7A3}').contains(&c) {
        return match (c as u32 - 0xAC00) % 28 {
            0 => None,
            8 => Some(Final::Rieul),
            _ => Some(Final::Consonant),
        };
    }
    let digit = c
        .to_digit(10)
        .or_else(|| "₀₁₂₃₄₅₆₇₈₉".chars().position(|d| d == c).map(|k| k as u32));
    match (digit, c.to_ascii_lowercase()) {
        (Some(1 | 7 | 8), _) => Some(Final::Rieul),
        (Some(0 | 3 | 6), _) => Some(Final::Consonant),
        (Some(_), _) => None,
        (None, 'l' | 'r') => Some(Final::Rieul),
        (None, 'm' | 'n' | '′') => Some(Final::Consonant),
        _ => None,
    }
}

/// Korean particles written with both forms after a slot — 을(를), 이(가), 은(는), 과(와),
/// (으)로 — chosen by how the word before them ends (as the page does, web/src/i18n.js).
pub fn particles(text: &str) -> String {
    const JOSA: [(&str, &str, &str); 5] = [
        ("을(를)", "을", "를"),
        ("이(가)", "이", "가"),
        ("은(는)", "은", "는"),
        ("과(와)", "과", "와"),
        ("(으)로", "으로", "로"),
    ];
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    'scan: while !rest.is_empty() {
        for (marker, after_consonant, after_vowel) in JOSA {
            if rest.starts_with(marker) {
                let end = final_sound(&out);
                let consonant = match (marker, end) {
                    ("(으)로", Some(Final::Rieul)) => false,
                    (_, e) => e.is_some(),
                };
                out.push_str(if consonant {
                    after_consonant
                } else {
                    after_vowel
                });
                rest = cut(rest, marker.len()..);
                continue 'scan;
            }
        }
        let c = rest.chars().next().unwrap_or_default();
        out.push(c);
        rest = cut(rest, c.len_utf8()..);
    }
    out
}

/// `{0}`, `{1}`, … in `template` replaced by the arguments; a slot without its argument is
/// left as it is (a bug the tests look for).
pub fn fill(template: &str, args: &[Part]) -> String {
    if args.is_empty() {
        return template.to_string();
    }
    let mut out = String::with_capacity(template.len() + 16);
    let mut rest = template;
    while let Some(open) = rest.find('{') {
        out.push_str(cut(rest, ..open));
        let after = cut(rest, open + 1..);
        let slot = after
            .find('}')
            .and_then(|close| Some((cut(after, ..close).parse::<usize>().ok()?, close)));
        match slot.and_then(|(k, close)| Some((args.get(k)?, close))) {
            Some((arg, close)) => {
                out.push_str(arg.text());
                rest = cut(after, close + 1..);
            }
            None => {
                out.push('{');
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
}

/// `say!("The {0} axis", a)`: a [`Sentence`] from a constant template and its arguments
/// (borrowed, as `format!` does).
#[macro_export]
macro_rules! say {
    ($template:expr $(, $arg:expr)* $(,)?) => {
        $crate::messages::sentence::Sentence::new($template, vec![$($crate::messages::sentence::Arg::arg(&$arg)),*])
    };
}
