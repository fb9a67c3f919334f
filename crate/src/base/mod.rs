//! The base every layer stands on: the JSON reader and writer, number digits and their exact
//! forms, exact numbers (sums of rational multiples of square roots), the 4×4 matrix layout,
//! angle units and the seeded random numbers; with the core's string cut and its caches.

pub mod exact;
pub mod format;
pub mod json;
pub mod matrix;
pub mod random;
pub mod surd;
pub mod units;

/// `s[range]`, or `""` where `range` does not fall on character boundaries of `s` (every
/// caller's range was found by reading `s`, so it always does): `str::get`, which has no panic
/// path. Indexing a `str` can panic, and its message formats a `char` with `Debug`, which
/// brings core's Unicode tables and its slicing message into every build: with the substring
/// searcher (which slices too; hence `matches!` for sets of chars), ~5 KB gzip of a lean one.
pub fn cut<I: std::slice::SliceIndex<str, Output = str>>(s: &str, range: I) -> &str {
    s.get(range).unwrap_or_default()
}

/// A hash map for the core's caches, whose keys are numbers it made (an f64's bits, a
/// template's address): hashed by one multiply instead of SipHash, which guards against keys
/// chosen by an attacker, and which these caches have none of.
pub type BitsMap<K, V> = std::collections::HashMap<K, V, std::hash::BuildHasherDefault<BitsHasher>>;

/// Puts `value` in a cache of the last few thousand answers, which is emptied when it holds more
/// than 4,096 (a derivation asks for a few hundred; the oldest answers are the least likely to
/// be asked for again).
pub fn remember<K: std::hash::Hash + Eq, V>(cache: &mut BitsMap<K, V>, key: K, value: V) {
    if cache.len() > 4096 {
        cache.clear();
    }
    cache.insert(key, value);
}

/// The hasher of [`BitsMap`]: each word mixed in by a multiply and a shift.
#[derive(Clone, Copy, Default)]
pub struct BitsHasher(u64);

impl std::hash::Hasher for BitsHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(b as u64);
        }
    }
    fn write_u64(&mut self, n: u64) {
        let x = (self.0.rotate_left(26) ^ n).wrapping_mul(0x9e37_79b9_7f4a_7c15);
        self.0 = x ^ (x >> 32);
    }
    fn write_usize(&mut self, n: usize) {
        self.write_u64(n as u64);
    }
    fn write_u32(&mut self, n: u32) {
        self.write_u64(n as u64);
    }
    fn write_u8(&mut self, n: u8) {
        self.write_u64(n as u64);
    }
}
