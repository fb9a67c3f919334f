//! Text in and out: what a student types (fields, expressions, pasted matrices), the one number formatter and its exact forms, and what is copied out (values, code, the whole derivation).

pub mod document;
pub mod exact;
pub mod export;
pub mod expression;
pub mod format;
pub mod input;
pub mod json;
pub mod paste;
