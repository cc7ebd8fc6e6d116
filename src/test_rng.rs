//! A fixed-seed generator for the unit tests.

/// The next uniform double in [0, 1) of a 64-bit linear congruential sequence.
pub(crate) fn lcg(s: &mut u64) -> f64 {
    *s = s
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*s >> 11) as f64 / (1u64 << 53) as f64
}
