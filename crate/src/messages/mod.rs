//! What the core says: sentences in a student's words (translated by the page) and the error
//! that names the field and the cause.

pub mod errors;
pub mod sentence;
