//! The lecture's transformations as 4×4 matrices: translation, scale, shear, pivots, chains, the inverse and the decomposition, with the row/column conventions and the batch of points.

pub mod chain;
pub mod decompose;
pub mod inverse;
pub mod pivot;
pub mod points;
pub mod scale;
pub mod shear;
pub mod translation;
pub mod view;
