//! The uniform pseudo-random numbers of the seeded samples: Knuth's 64-bit
//! linear congruential generator, so that a sample is the same on every
//! machine and needs no crate.

/// Numbers in `[0, 1)` from `seed`, one per call.
pub fn uniform(seed: u64) -> impl FnMut() -> f64 {
    let mut state = seed;
    move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    }
}
