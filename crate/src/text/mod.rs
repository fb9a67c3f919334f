//! What a student types: numbers and expressions in fields, and pasted matrices and lists.

pub mod expression;
pub mod input;
pub mod paste;
