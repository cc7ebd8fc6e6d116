//! A hint to the processor that memory is about to be read.
//!
//! On a mesh beyond the caches, a collapse waits on memory more than it computes: each one
//! reads the records of its edge's ends and of their neighbours, scattered over the vertex
//! arrays. Asking for them ahead of the reads lets the misses overlap.

/// Asks for the cache line holding `x` (a no-op where the hint is not available).
#[inline(always)]
pub(super) fn prefetch<T>(x: &T) {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: a prefetch neither reads nor writes anything the program can see, and cannot
    // fault; the address comes from a live reference besides.
    unsafe {
        use std::arch::x86_64::{_MM_HINT_T0, _mm_prefetch};
        _mm_prefetch::<_MM_HINT_T0>((x as *const T).cast::<i8>());
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = x;
}
