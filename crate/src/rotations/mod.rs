//! The lecture's rotations: about the coordinate axes, Euler angles, Rodrigues, the 7-matrix method about an arbitrary axis, quaternions and their algebra, the conversions between them, LERP/SLERP/SQUAD, the mean of several rotations, the best rotation between two sets of vectors, and seeded uniform random rotations.

#[cfg(feature = "extra")]
pub mod align;
pub mod arbitrary_axis;
pub mod conversions;
pub mod euler;
pub mod interpolation;
#[cfg(feature = "extra")]
pub mod mean;
pub mod quaternion;
pub mod rodrigues;
pub mod rotation;
