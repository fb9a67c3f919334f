//! The lecture's rotations: about the coordinate axes, Euler angles, Rodrigues, the 7-matrix method about an arbitrary axis, quaternions and their algebra, the conversions between them, LERP/SLERP/SQUAD, the mean of several rotations, and the best rotation between two sets of vectors.

pub mod align;
pub mod arbitrary_axis;
pub mod conversions;
pub mod euler;
pub mod interpolation;
pub mod mean;
pub mod quaternion;
pub mod rodrigues;
pub mod rotation;
