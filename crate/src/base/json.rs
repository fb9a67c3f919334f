//! JSON text in the core, both ways across the wasm boundary: what the page sends, read by a
//! small reader ([`Json::parse`]) and [`FromJson`], written out for each request type in a few
//! lines next to the type; and what the core answers, written by [`ToJson`] (through
//! [`object`] and the one string writer, [`write_string`]) next to each answer type.
//!
//! The page stringifies its request (`JSON.stringify`, one call) and the core reads the text.
//! This replaced serde's derived deserialisers, which compiled a reader per request type (and
//! serde-wasm-bindgen's, which asked JavaScript for each property): 43 KB of the first-load
//! module (11.7 KB gzipped). Errors keep serde's wording (`missing field `angle``, `unknown
//! variant `teleport`, expected one of …`) with the path to the field in front
//! (`operation: rotate: angle: …`).

use crate::base::cut;

/// `s` as a JSON string (RFC 8259), in ASCII: `"` and `\\` escaped, control characters as `\\n`
/// or `\\u00XX`, every character outside ASCII as `\\uXXXX` (a surrogate pair beyond U+FFFF),
/// everything else as it is. What the core writes as JSON text (a practice
/// exercise's panel state) goes through here, so that [`Json::parse`] and the page's
/// `JSON.parse` read it back.
pub fn write_string(out: &mut String, s: &str) {
    out.reserve(s.len() + 2);
    out.push('"');
    // Every character outside ASCII is written as \uXXXX (two for one beyond U+FFFF), so that the
    // answer is ASCII: the engine then makes its string without decoding UTF-8, the slower part
    // of reading an answer with characters outside ASCII. JSON.parse gives the same strings. The bytes escaped never occur inside a longer UTF-8 sequence except as its
    // lead, so the text between two of them is copied whole.
    let bytes = s.as_bytes();
    let mut from = 0;
    let mut i = 0;
    while i < bytes.len() {
        // Eight bytes at a time while none of them is escaped (SWAR: a byte below 0x20, equal to
        // '"' or '\\', or at or above 0x80 sets its high bit in `hit`).
        if let Some(word) = bytes.get(i..i + 8) {
            let x = u64::from_le_bytes([
                word[0], word[1], word[2], word[3], word[4], word[5], word[6], word[7],
            ]);
            const ONES: u64 = 0x0101_0101_0101_0101;
            const HIGH: u64 = 0x8080_8080_8080_8080;
            let zero_in = |v: u64| v.wrapping_sub(ONES) & !v & HIGH;
            let hit = (x.wrapping_sub(ONES * 0x20) & !x & HIGH)
                | zero_in(x ^ (ONES * b'"' as u64))
                | zero_in(x ^ (ONES * b'\\' as u64))
                | (x & HIGH);
            if hit == 0 {
                i += 8;
                continue;
            }
        }
        let b = bytes[i];
        let at = i;
        i += 1;
        let escape = match b {
            b'"' => "\\\"",
            b'\\' => "\\\\",
            b'\n' => "\\n",
            0..=0x1f | 0x80.. => "",
            _ => continue,
        };
        out.push_str(cut(s, from..at));
        if !escape.is_empty() {
            out.push_str(escape);
        } else if b < 0x80 {
            push_unit(out, b as u16);
        } else {
            // `at` is a character's first byte: the bytes that continue one (10xxxxxx) are
            // passed over below, never stopped at.
            let c = cut(s, at..).chars().next().unwrap_or('\u{fffd}');
            let mut units = [0u16; 2];
            for &u in c.encode_utf16(&mut units).iter() {
                push_unit(out, u);
            }
            i = at + c.len_utf8();
        }
        from = i;
    }
    out.push_str(cut(s, from..));
    out.push('"');
}

/// `\\u` and four hex digits.
fn push_unit(out: &mut String, u: u16) {
    const HEX: &[u8; 16] = b"0123456789abcdef";
    out.push_str("\\u");
    for shift in [12, 8, 4, 0] {
        out.push(HEX[(u >> shift & 0xf) as usize] as char);
    }
}

/// A JSON value as the page sent it (the request, stringified by the engine's `JSON.stringify`).
#[derive(Clone, Debug, PartialEq)]
pub enum Json {
    Null,
    Bool(bool),
    Number(f64),
    Text(String),
    List(Vec<Json>),
    /// The keys in the order sent (a request has a handful: a linear search is fastest), and
    /// the keys its reader asked for.
    Object(Vec<(String, Json)>, Asked),
}

/// The keys a reader asked an object for, present or not: after the reading, a key sent and
/// never asked for is one the reader does not know ([`read`] refuses it, naming the nearest
/// key asked for). Two objects compare equal whatever was asked of them.
#[derive(Default)]
pub struct Asked(std::cell::Cell<Vec<String>>);

impl std::fmt::Debug for Asked {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Asked")
    }
}

impl Clone for Asked {
    fn clone(&self) -> Asked {
        Asked::default()
    }
}

impl PartialEq for Asked {
    fn eq(&self, _: &Asked) -> bool {
        true
    }
}

impl Asked {
    fn note(&self, key: &str) {
        let mut keys = self.0.take();
        if !keys.iter().any(|k| k == key) {
            keys.push(key.to_owned());
        }
        self.0.set(keys);
    }
}

/// How deep a request may nest (a chain inside an inverse inside a decomposition is 6 deep): a
/// deeper text is refused before it could exhaust the stack.
pub const MAX_DEPTH: usize = 64;

struct Parser<'a> {
    text: &'a str,
    at: usize,
}

impl Parser<'_> {
    fn fail<T>(&self, what: &str) -> Result<T, String> {
        Err(format!("{what} at byte {}", self.at))
    }

    fn space(&mut self) {
        let rest = &self.text.as_bytes()[self.at..];
        self.at += rest
            .iter()
            .take_while(|b| matches!(b, b' ' | b'\t' | b'\n' | b'\r'))
            .count();
    }

    fn peek(&self) -> Option<u8> {
        self.text.as_bytes().get(self.at).copied()
    }

    fn eat(&mut self, word: &str) -> bool {
        if cut(self.text, self.at..).starts_with(word) {
            self.at += word.len();
            true
        } else {
            false
        }
    }

    fn value(&mut self, depth: usize) -> Result<Json, String> {
        if depth > MAX_DEPTH {
            return self.fail("nested too deeply");
        }
        self.space();
        match self.peek() {
            Some(b'{') => {
                self.at += 1;
                let mut fields = Vec::new();
                self.space();
                if self.eat("}") {
                    return Ok(Json::Object(fields, Asked::default()));
                }
                loop {
                    self.space();
                    if self.peek() != Some(b'"') {
                        return self.fail("expected a key");
                    }
                    let key = self.string()?;
                    self.space();
                    if !self.eat(":") {
                        return self.fail("expected :");
                    }
                    let v = self.value(depth + 1)?;
                    fields.push((key, v));
                    self.space();
                    if self.eat("}") {
                        return Ok(Json::Object(fields, Asked::default()));
                    }
                    if !self.eat(",") {
                        return self.fail("expected , or }");
                    }
                }
            }
            Some(b'[') => {
                self.at += 1;
                let mut items = Vec::new();
                self.space();
                if self.eat("]") {
                    return Ok(Json::List(items));
                }
                loop {
                    items.push(self.value(depth + 1)?);
                    self.space();
                    if self.eat("]") {
                        return Ok(Json::List(items));
                    }
                    if !self.eat(",") {
                        return self.fail("expected , or ]");
                    }
                }
            }
            Some(b'"') => self.string().map(Json::Text),
            Some(b't') if self.eat("true") => Ok(Json::Bool(true)),
            Some(b'f') if self.eat("false") => Ok(Json::Bool(false)),
            Some(b'n') if self.eat("null") => Ok(Json::Null),
            Some(b'-' | b'0'..=b'9') => self.number(),
            _ => self.fail("expected a value"),
        }
    }

    fn number(&mut self) -> Result<Json, String> {
        let start = self.at;
        let bytes = self.text.as_bytes();
        while self.at < bytes.len()
            && matches!(
                bytes[self.at],
                b'-' | b'+' | b'.' | b'e' | b'E' | b'0'..=b'9'
            )
        {
            self.at += 1;
        }
        // Correctly rounded, as the engine's JSON.parse.
        match crate::base::format::decimal(cut(self.text, start..self.at)) {
            Some(x) if x.is_finite() => Ok(Json::Number(x)),
            _ => {
                self.at = start;
                self.fail("expected a number")
            }
        }
    }

    fn hex4(&mut self) -> Result<u32, String> {
        let digits = self.text.get(self.at..self.at + 4).unwrap_or("");
        match u32::from_str_radix(digits, 16) {
            Ok(c) if digits.len() == 4 && digits.bytes().all(|b| b.is_ascii_hexdigit()) => {
                self.at += 4;
                Ok(c)
            }
            _ => self.fail("expected four hex digits"),
        }
    }

    fn string(&mut self) -> Result<String, String> {
        self.at += 1;
        let mut out = String::new();
        loop {
            let rest = cut(self.text, self.at..);
            let Some(stop) = rest.find(['"', '\\']) else {
                return self.fail("unterminated string");
            };
            if cut(rest, ..stop).bytes().any(|b| b < 0x20) {
                return self.fail("a control character in a string");
            }
            out.push_str(cut(rest, ..stop));
            self.at += stop + 1;
            if rest.as_bytes()[stop] == b'"' {
                return Ok(out);
            }
            let escape = self.peek();
            self.at += 1;
            match escape {
                Some(b'"') => out.push('"'),
                Some(b'\\') => out.push('\\'),
                Some(b'/') => out.push('/'),
                Some(b'b') => out.push('\u{8}'),
                Some(b'f') => out.push('\u{c}'),
                Some(b'n') => out.push('\n'),
                Some(b'r') => out.push('\r'),
                Some(b't') => out.push('\t'),
                Some(b'u') => {
                    let hi = self.hex4()?;
                    let c = if (0xd800..0xdc00).contains(&hi) && self.eat("\\u") {
                        let lo = self.hex4()?;
                        if !(0xdc00..0xe000).contains(&lo) {
                            return self.fail("an unpaired surrogate");
                        }
                        0x10000 + ((hi - 0xd800) << 10) + (lo - 0xdc00)
                    } else {
                        hi
                    };
                    match char::from_u32(c) {
                        Some(c) => out.push(c),
                        None => return self.fail("an unpaired surrogate"),
                    }
                }
                _ => {
                    self.at -= 1;
                    return self.fail("an unknown escape");
                }
            }
        }
    }
}

impl Json {
    /// The JSON text read (RFC 8259; numbers finite).
    ///
    /// # Errors
    /// Where and why the text is not JSON.
    pub fn parse(text: &str) -> Result<Json, String> {
        let mut p = Parser { text, at: 0 };
        let v = p.value(0)?;
        p.space();
        if p.at != text.len() {
            return p.fail("text after the value");
        }
        Ok(v)
    }

    fn kind(&self) -> &'static str {
        match self {
            Json::Null => "null",
            Json::Bool(_) => "a boolean",
            Json::Number(_) => "a number",
            Json::Text(_) => "a string",
            Json::List(_) => "a list",
            Json::Object(..) => "an object",
        }
    }

    fn expected<T>(&self, what: &str) -> Result<T, String> {
        Err(self.invalid_type(what))
    }

    /// What came, and what was expected. JSON has no NaN or ±∞: JSON.stringify writes them as
    /// null, so a null is said to be possibly one of them.
    #[inline(never)]
    fn invalid_type(&self, what: &str) -> String {
        let came = match self {
            Json::Null => String::from("null (NaN, ±Infinity and undefined become null in JSON)"),
            Json::Number(x) => format!("the number {}", x.to_json()),
            _ => String::from(self.kind()),
        };
        format!("invalid type: {came}, expected {what}")
    }

    /// The value of `key`, if this is an object that has it (null counts as absent). The key
    /// is noted as one the reader knows.
    pub fn field(&self, key: &str) -> Option<&Json> {
        match self {
            Json::Object(fields, asked) => {
                asked.note(key);
                fields
                    .iter()
                    .find(|(k, _)| k == key)
                    .map(|(_, v)| v)
                    .filter(|v| **v != Json::Null)
            }
            _ => None,
        }
    }

    /// Takes this value as read whole, every key of every object in it: what a lean build
    /// answers with [`crate::messages::errors::NOT_HERE`] is read again, key by key, in the second
    /// module.
    pub fn pass(&self) {
        match self {
            Json::Object(fields, asked) => {
                for (k, v) in fields {
                    asked.note(k);
                    v.pass();
                }
            }
            Json::List(items) => items.iter().for_each(Json::pass),
            _ => {}
        }
    }

    /// The first key sent that its reader never asked for, with the path to it
    /// (`operation: items: 0: unknown key `angel`, did you mean `angle`?`).
    pub fn unknown_key(&self) -> Result<(), String> {
        match self {
            Json::Object(fields, asked) => {
                let known = asked.0.take();
                let unknown = fields.iter().find(|(k, _)| !known.contains(k));
                let e = unknown.map(|(k, _)| unknown_key(k, &known));
                asked.0.set(known);
                if let Some(e) = e {
                    return Err(e);
                }
                fields
                    .iter()
                    .try_for_each(|(k, v)| v.unknown_key().map_err(|e| at(k, e)))
            }
            Json::List(items) => items
                .iter()
                .enumerate()
                .try_for_each(|(i, x)| x.unknown_key().map_err(|e| at(&i.to_string(), e))),
            _ => Ok(()),
        }
    }

    /// This value, checked to be an object (a request's or an operation's fields).
    ///
    /// # Errors
    /// Any other value.
    pub fn object(&self) -> Result<&Json, String> {
        match self {
            Json::Object(..) => Ok(self),
            _ => self.expected("an object"),
        }
    }

    /// The required field `key`, read as a `T`.
    ///
    /// # Errors
    /// A missing field, or one that is not a `T` (its key named first).
    pub fn get<T: FromJson>(&self, key: &str) -> Result<T, String> {
        match self.field(key) {
            Some(v) => T::from_json(v).map_err(|e| at(key, e)),
            None => Err(missing(key)),
        }
    }

    /// The optional field `key`: None when it is absent or null.
    ///
    /// # Errors
    /// A field that is there but is not a `T`.
    pub fn opt<T: FromJson>(&self, key: &str) -> Result<Option<T>, String> {
        self.field(key)
            .map(|v| T::from_json(v).map_err(|e| at(key, e)))
            .transpose()
    }

    /// The optional field `key`, or `T`'s default when it is absent.
    ///
    /// # Errors
    /// A field that is there but is not a `T`.
    pub fn or_default<T: FromJson + Default>(&self, key: &str) -> Result<T, String> {
        Ok(self.opt(key)?.unwrap_or_default())
    }
}

// The error texts, written once (not once per type read: a request reads some forty types).

/// An error inside `key` (a field's name, a list's index, an operation's tag), with the path in
/// front.
#[inline(never)]
pub fn at(key: &str, e: String) -> String {
    format!("{key}: {e}")
}

/// A key no reader asked for, with the nearest of those asked for where one is a slip of it
/// (at most a third of its letters, rounded up, changed), else every key asked for. The lean
/// builds (the page's first load, which sends only keys the core reads) name the key alone.
#[inline(never)]
fn unknown_key(key: &str, known: &[String]) -> String {
    #[cfg(feature = "extra")]
    {
        let near = known
            .iter()
            .map(|k| (edits(key, k), k))
            .min_by_key(|&(d, _)| d)
            .filter(|&(d, _)| d <= key.len().max(3).div_ceil(3));
        let list: Vec<String> = known.iter().map(|k| format!("`{k}`")).collect();
        match near {
            Some((_, k)) => format!("unknown key `{key}`, did you mean `{k}`?"),
            None if known.is_empty() => format!("unknown key `{key}`: this object has no keys"),
            None => format!("unknown key `{key}`, expected one of {}", list.join(", ")),
        }
    }
    #[cfg(not(feature = "extra"))]
    {
        let _ = known;
        format!("unknown key `{key}`")
    }
}

/// The edit distance between two keys (insertions, deletions and substitutions of bytes).
#[cfg(feature = "extra")]
fn edits(a: &str, b: &str) -> usize {
    let b = b.as_bytes();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, &x) in a.as_bytes().iter().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, &y) in b.iter().enumerate() {
            let above = row[j + 1];
            row[j + 1] = (diagonal + usize::from(x != y))
                .min(above + 1)
                .min(row[j] + 1);
            diagonal = above;
        }
    }
    row[b.len()]
}

#[inline(never)]
fn missing(key: &str) -> String {
    format!("missing field `{key}`")
}

#[inline(never)]
fn wrong_length(n: usize, expected: usize) -> String {
    format!("invalid length {n}, expected {expected} entries")
}

/// `x` as a whole number from `min` to `max` (both at most 2⁵³): NaN, ±∞, fractions and numbers
/// outside the range are refused, never wrapped, truncated or clamped.
///
/// # Errors
/// What came and the range expected.
pub fn whole_number(x: f64, min: u64, max: u64) -> Result<u64, String> {
    if x.fract() == 0.0 && x >= min as f64 && x <= max as f64 {
        Ok(x as u64)
    } else {
        let came = if x.is_nan() {
            String::from("NaN")
        } else if x.is_infinite() {
            String::from(if x > 0.0 { "Infinity" } else { "-Infinity" })
        } else {
            x.to_json()
        };
        Err(format!(
            "invalid value: {came}, expected a whole number from {min} to {max}"
        ))
    }
}

/// A value read from what the page sent.
pub trait FromJson: Sized {
    /// # Errors
    /// Why `v` is not one (in serde's words: `missing field `angle``, `invalid type: …`).
    fn from_json(v: &Json) -> Result<Self, String>;
}

impl FromJson for Json {
    fn from_json(v: &Json) -> Result<Self, String> {
        v.pass();
        Ok(v.clone())
    }
}

impl FromJson for String {
    fn from_json(v: &Json) -> Result<Self, String> {
        match v {
            Json::Text(s) => Ok(s.clone()),
            _ => v.expected("a string"),
        }
    }
}

impl FromJson for bool {
    fn from_json(v: &Json) -> Result<Self, String> {
        match v {
            Json::Bool(b) => Ok(*b),
            _ => v.expected("a boolean"),
        }
    }
}

impl FromJson for f64 {
    fn from_json(v: &Json) -> Result<Self, String> {
        match v {
            Json::Number(x) => Ok(*x),
            _ => v.expected("a number"),
        }
    }
}

macro_rules! read_integers {
    ($($t:ty),*) => {$(
        impl FromJson for $t {
            fn from_json(v: &Json) -> Result<Self, String> {
                match v {
                    Json::Number(x) => whole_number(*x, 0, <$t>::MAX as u64).map(|n| n as $t),
                    _ => v.expected("a whole number"),
                }
            }
        }
    )*};
}
read_integers!(u8, u32, usize);

impl<T: FromJson> FromJson for Option<T> {
    fn from_json(v: &Json) -> Result<Self, String> {
        match v {
            Json::Null => Ok(None),
            _ => T::from_json(v).map(Some),
        }
    }
}

impl<T: FromJson> FromJson for Box<T> {
    fn from_json(v: &Json) -> Result<Self, String> {
        T::from_json(v).map(Box::new)
    }
}

impl<T: FromJson> FromJson for Vec<T> {
    fn from_json(v: &Json) -> Result<Self, String> {
        match v {
            Json::List(items) => items
                .iter()
                .enumerate()
                .map(|(i, x)| T::from_json(x).map_err(|e| at(&i.to_string(), e)))
                .collect(),
            _ => v.expected("a list"),
        }
    }
}

impl<T: FromJson, const N: usize> FromJson for [T; N] {
    fn from_json(v: &Json) -> Result<Self, String> {
        let items: Vec<T> = Vec::from_json(v)?;
        let n = items.len();
        items.try_into().map_err(|_| wrong_length(n, N))
    }
}

impl FromJson for std::collections::HashMap<String, String> {
    fn from_json(v: &Json) -> Result<Self, String> {
        match v {
            Json::Object(fields, asked) => fields
                .iter()
                .map(|(k, x)| {
                    asked.note(k);
                    Ok((k.clone(), String::from_json(x).map_err(|e| at(k, e))?))
                })
                .collect(),
            _ => v.expected("an object"),
        }
    }
}

/// `FromJson` for an enum of names (`"xy"`, `"minus_one"`): each variant's name as the page
/// sends it, and serde's message for any other.
#[macro_export]
macro_rules! json_names {
    ($t:ty { $($name:literal => $variant:expr),+ $(,)? }) => {
        impl $crate::base::json::FromJson for $t {
            fn from_json(v: &$crate::base::json::Json) -> Result<Self, String> {
                let name: String = $crate::base::json::FromJson::from_json(v)?;
                match name.as_str() {
                    $($name => Ok($variant),)+
                    other => Err($crate::base::json::unknown_variant(other, &[$($name),+])),
                }
            }
        }
    };
}

/// The registry's name `op` (one of `variants`) of an operation this build does not read, its
/// fields passed over (the page computes it in the second module); else serde's words for a
/// name that is no variant.
///
/// # Errors
/// A name that is none of `variants`.
pub fn elsewhere(v: &Json, op: &str, variants: &[&'static str]) -> Result<&'static str, String> {
    let name = variants
        .iter()
        .find(|&&name| name == op)
        .ok_or_else(|| unknown_variant(op, variants))?;
    v.pass();
    Ok(name)
}

/// serde's words for a name that is no variant (the tests and the page's error line read them).
pub fn unknown_variant(name: &str, expected: &[&str]) -> String {
    let list: Vec<String> = expected.iter().map(|e| format!("`{e}`")).collect();
    format!(
        "unknown variant `{name}`, expected one of {}",
        list.join(", ")
    )
}

/// A value the core answers with, written as JSON text: the page gets one string per call and
/// parses it with the engine's `JSON.parse`, instead of one JavaScript call per property. It
/// costs the first-load module fewer bytes than serde-wasm-bindgen does, at a slightly slower
/// call (the README's performance section has the figures). Each answer type writes itself next
/// to its definition, in a few lines, through [`Object`]; the shapes are the page's (web/src),
/// and `crate/tests/json.rs` reads every panel's answers back with serde_json.
pub trait ToJson {
    fn write_json(&self, out: &mut String);

    fn to_json(&self) -> String {
        let mut out = String::new();
        self.write_json(&mut out);
        out
    }
}

/// The fields of one JSON object being written: `{`, then each `"name":value`, then `}`.
pub struct Object<'a> {
    out: &'a mut String,
    empty: bool,
}

/// Starts an object in `out`; [`Object::end`] closes it.
pub fn object(out: &mut String) -> Object<'_> {
    out.push('{');
    Object { out, empty: true }
}

impl Object<'_> {
    pub fn field<T: ToJson + ?Sized>(&mut self, name: &str, value: &T) -> &mut Self {
        if !self.empty {
            self.out.push(',');
        }
        self.empty = false;
        write_string(self.out, name);
        self.out.push(':');
        value.write_json(self.out);
        self
    }

    /// The field only where it holds something (`Vec`s, `String`s and `Option`s the page reads
    /// as absent when empty).
    pub fn some<T: ToJson + ?Sized + Empty>(&mut self, name: &str, value: &T) -> &mut Self {
        if !value.is_empty() {
            self.field(name, value);
        }
        self
    }

    pub fn end(&mut self) {
        self.out.push('}');
    }
}

/// What [`Object::some`] leaves out.
pub trait Empty {
    fn is_empty(&self) -> bool;
}

impl<T> Empty for Vec<T> {
    fn is_empty(&self) -> bool {
        Vec::is_empty(self)
    }
}

impl Empty for String {
    fn is_empty(&self) -> bool {
        String::is_empty(self)
    }
}

impl<T> Empty for Option<T> {
    fn is_empty(&self) -> bool {
        self.is_none()
    }
}

impl ToJson for str {
    fn write_json(&self, out: &mut String) {
        write_string(out, self);
    }
}

impl ToJson for String {
    fn write_json(&self, out: &mut String) {
        write_string(out, self);
    }
}

impl ToJson for bool {
    fn write_json(&self, out: &mut String) {
        out.push_str(if *self { "true" } else { "false" });
    }
}

impl ToJson for f64 {
    /// The shortest digits that read back as the same f64 (ryu's: `0.1`, `1e-7`, `-0.0`,
    /// `1.5e300`), all valid JSON numbers; a value that is not finite, which JSON cannot
    /// hold, as `null` (the core's answers have none: operation::finite checks them).
    fn write_json(&self, out: &mut String) {
        use std::fmt::Write;
        if !self.is_finite() {
            out.push_str("null");
        } else if self.fract() == 0.0
            && self.abs() < 1e15
            && (*self != 0.0 || self.is_sign_positive())
        {
            // Whole numbers (most of a matrix's entries) as integers: the same f64, and no
            // shortest-digits search. −0 keeps its sign below.
            let _ = write!(out, "{}", *self as i64);
        } else {
            out.push_str(ryu::Buffer::new().format_finite(*self));
        }
    }
}

macro_rules! write_integers {
    ($($t:ty),*) => {$(
        impl ToJson for $t {
            fn write_json(&self, out: &mut String) {
                use std::fmt::Write;
                let _ = write!(out, "{self}");
            }
        }
    )*};
}
write_integers!(u8, u32, usize);

impl<T: ToJson + ?Sized> ToJson for &T {
    fn write_json(&self, out: &mut String) {
        (**self).write_json(out);
    }
}

impl<T: ToJson> ToJson for Option<T> {
    fn write_json(&self, out: &mut String) {
        match self {
            Some(v) => v.write_json(out),
            None => out.push_str("null"),
        }
    }
}

impl<T: ToJson> ToJson for [T] {
    fn write_json(&self, out: &mut String) {
        out.push('[');
        for (i, v) in self.iter().enumerate() {
            if i > 0 {
                out.push(',');
            }
            v.write_json(out);
        }
        out.push(']');
    }
}

impl<T: ToJson> ToJson for Vec<T> {
    fn write_json(&self, out: &mut String) {
        self.as_slice().write_json(out);
    }
}

impl<T: ToJson, const N: usize> ToJson for [T; N] {
    fn write_json(&self, out: &mut String) {
        self.as_slice().write_json(out);
    }
}
