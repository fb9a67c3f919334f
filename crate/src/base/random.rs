//! Random rotations, uniform over all rotations and reproducible from a seed: SplitMix64 (Steele,
//! Lea and Flood, 2014; the generator of java.util.SplittableRandom) gives three numbers uniform in
//! [0, 1), and Shoemake's method (Graphics Gems III, 1992) turns them into a unit quaternion
//! uniform on the 4D sphere, which is a rotation uniform over all rotations (the Haar measure).
//! Three Euler angles drawn uniformly are not: they crowd the rotations near gimbal lock.

use glam::DQuat;

/// SplitMix64: a 64-bit state advanced by the golden-ratio increment and mixed; the same seed
/// gives the same numbers on every machine (integer arithmetic only).
#[derive(Clone, Copy, Debug)]
pub struct SplitMix64(pub u64);

impl SplitMix64 {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1): the top 53 bits, exactly representable.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

/// Shoemake's uniform unit quaternion from three numbers uniform in [0, 1): (x, y) on the circle
/// of radius √(1 − u₁) at the angle 2πu₂, (z, w) on the circle of radius √u₁ at 2πu₃.
pub fn shoemake(u: [f64; 3]) -> DQuat {
    let (r1, r2) = ((1.0 - u[0]).sqrt(), u[0].sqrt());
    let (s1, c1) = (std::f64::consts::TAU * u[1]).sin_cos();
    let (s2, c2) = (std::f64::consts::TAU * u[2]).sin_cos();
    DQuat::from_xyzw(r1 * s1, r1 * c1, r2 * s2, r2 * c2)
}

/// The seed's three uniform numbers and its rotation.
pub fn random_rotation(seed: u64) -> ([f64; 3], DQuat) {
    let mut g = SplitMix64(seed);
    let u = [g.next_f64(), g.next_f64(), g.next_f64()];
    (u, shoemake(u))
}
