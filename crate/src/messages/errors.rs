//! The error every reader and operation returns: which field, and what is wrong with it, in a
//! student's words; and the two readers of what a caller sends (a request's JSON text, an
//! exported function's argument), whose errors speak to the caller in the words of the API.

use crate::base::json::{self, at, FromJson, Json, ToJson};
use crate::messages::sentence::Sentence;
use crate::say;

/// An input error: which field, and what is wrong with it, in a student's words.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FieldError {
    /// The field's id as the page knows it (for example `angle` or `point.x`).
    pub field: String,
    /// One sentence for the student; it names the field. A [`Sentence`], so that the page says
    /// it in the student's language.
    pub message: Sentence,
    /// Another field the error is as much about (P1 beside P2 when they are the same point):
    /// the page shows the message at both. Boxed: a pointer, so that every `Result` carrying a
    /// `FieldError` stays small.
    pub beside: Option<Box<String>>,
}

impl ToJson for FieldError {
    /// `{ field, message, say, code? }`: the English text, the sentence to translate, and
    /// `code: "not_here"` where a lean build does not hold what was asked ([`NOT_HERE`], as such
    /// or inside a chain item's message), for the page to read instead of the words.
    fn write_json(&self, out: &mut String) {
        let code = self.message.says(NOT_HERE).then_some("not_here");
        json::object(out)
            .field("field", &self.field)
            .field("message", self.message.text())
            .field("say", &self.message)
            .some("beside", &self.beside.as_deref().map(String::as_str))
            .some("code", &code)
            .end();
    }
}

/// What a lean build (Cargo.toml: a menu group's first load, no feature `extra`) answers a
/// request it holds no code for: another operation, a conversion's other input, a paste. The
/// page computes such a request again in the second module, fetched then if it is not here yet
/// (web/src/core.js, `inSecondModule`), and shows this while it waits.
pub const NOT_HERE: &str = "Loading the rest of the calculator…";

impl FieldError {
    pub fn new(field: &str, message: impl Into<Sentence>) -> Self {
        FieldError {
            field: field.to_string(),
            message: message.into(),
            beside: None,
        }
    }

    /// The same error, shown at `other` too.
    pub fn beside(self, other: &str) -> Self {
        FieldError {
            beside: Some(Box::new(other.to_string())),
            ..self
        }
    }

    /// [`NOT_HERE`], for `field`.
    pub fn not_here(field: &str) -> Self {
        FieldError::new(field, NOT_HERE)
    }
}

impl FieldError {
    /// The same error for a field nested under `prefix` (for example the third item of a chain:
    /// `items.2.angle`), with `context` put before the message.
    pub fn within(self, prefix: &str, context: Option<Sentence>) -> Self {
        FieldError {
            field: format!("{prefix}.{}", self.field),
            message: match context {
                Some(c) => say!("{0}: {1}", c, self.message),
                None => self.message,
            },
            beside: self.beside.map(|b| Box::new(format!("{prefix}.{b}"))),
        }
    }
}

impl std::fmt::Display for FieldError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.field, self.message)
    }
}

impl std::error::Error for FieldError {}

/// An argument of an exported function (not a field of a request object), read as a field is:
/// its name in front of the error, which speaks to the caller as [`read`]'s do.
///
/// # Errors
/// A missing argument (undefined or null), or one that is not a `T`.
pub fn argument<T: FromJson>(
    name: &str,
    v: &Json,
) -> Result<T, crate::messages::errors::FieldError> {
    let read = match v {
        Json::Null => Err(format!("missing argument `{name}`")),
        _ => T::from_json(v).map_err(|e| at(name, e)),
    };
    read.map_err(|e| {
        crate::messages::errors::FieldError::new(
            name,
            crate::say!("The request does not fit the API: {0}", e),
        )
    })
}

/// A request read from its JSON text: every key known, every value of its type, or the path
/// to what is not and why, in the words of the API (the page sends only what the core reads, so
/// a student never causes one; a library caller does).
///
/// # Errors
/// Text that is not JSON, or not this request's shape, or a key its reader does not know.
pub fn read<T: FromJson>(text: &str) -> Result<T, crate::messages::errors::FieldError> {
    Json::parse(text)
        .and_then(|v| {
            let t = T::from_json(&v)?;
            v.unknown_key()?;
            Ok(t)
        })
        .map_err(|e| {
            crate::messages::errors::FieldError::new(
                "request",
                crate::say!("The request does not fit the API: {0}", e),
            )
        })
}
