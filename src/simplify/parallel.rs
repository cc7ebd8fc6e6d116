//! Work shared out over the thread pool, where a mesh is large enough to pay for it: handing
//! work to the pool's threads from outside it costs tens of microseconds a time (fandisk, of
//! 13 thousand triangles, took 6 % longer to a tenth with its setup shared out).

/// The number of triangles from which the setup and the first pricing run on all threads.
pub(super) const PARALLEL_FROM: usize = 50_000;

/// Whether a run on `num_triangles` triangles shares its setup out.
pub(super) fn shared_out(num_triangles: usize) -> bool {
    num_triangles >= PARALLEL_FROM
}

/// `a()` and `b()`, side by side on the thread pool when `parallel`, else one after the other.
pub(super) fn both<A: Send, B: Send>(
    parallel: bool,
    a: impl FnOnce() -> A + Send,
    b: impl FnOnce() -> B + Send,
) -> (A, B) {
    if parallel {
        rayon::join(a, b)
    } else {
        (a(), b())
    }
}

/// The items a block of shared-out work holds: enough that handing blocks out costs nothing
/// beside them.
pub(super) const BLOCK: usize = 8192;

/// `f(i)` for each `i` below `n`, in order; on all threads when `parallel`.
pub(super) fn map_indices<T: Send>(
    parallel: bool,
    n: usize,
    f: impl Fn(usize) -> T + Sync + Send,
) -> Vec<T> {
    use rayon::prelude::*;
    if parallel {
        (0..n).into_par_iter().with_min_len(BLOCK).map(f).collect()
    } else {
        (0..n).map(f).collect()
    }
}

/// `f(first, a_block, b_block)` for the blocks of [`BLOCK`] items of `a` and `b` (of one
/// length), `first` the block's first index; its answers in the blocks' order, on all
/// threads when `parallel`.
pub(super) fn in_blocks<A: Send, B: Sync, T: Send>(
    parallel: bool,
    a: &mut [A],
    b: &[B],
    f: impl Fn(usize, &mut [A], &[B]) -> T + Sync + Send,
) -> Vec<T> {
    use rayon::prelude::*;
    debug_assert_eq!(a.len(), b.len());
    if parallel {
        a.par_chunks_mut(BLOCK)
            .zip(b.par_chunks(BLOCK))
            .enumerate()
            .map(|(i, (a, b))| f(i * BLOCK, a, b))
            .collect()
    } else {
        a.chunks_mut(BLOCK)
            .zip(b.chunks(BLOCK))
            .enumerate()
            .map(|(i, (a, b))| f(i * BLOCK, a, b))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Shared out or not, the answers are the same and in the same order, over several
    /// blocks and a short last one.
    #[test]
    fn shared_out_work_keeps_its_order() {
        let n = 3 * BLOCK + 17;
        let f = |i: usize| (i as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15) >> 7;
        assert_eq!(map_indices(true, n, f), map_indices(false, n, f));
        assert_eq!(map_indices(true, n, f), (0..n).map(f).collect::<Vec<_>>());
        let b: Vec<u64> = (0..n).map(f).collect();
        let run = |parallel| {
            let mut a = vec![0u64; n];
            let firsts = in_blocks(parallel, &mut a, &b, |first, a, b| {
                for (x, y) in a.iter_mut().zip(b) {
                    *x = y ^ first as u64;
                }
                first
            });
            (a, firsts)
        };
        assert_eq!(run(true), run(false));
        assert_eq!(run(true).1, vec![0, BLOCK, 2 * BLOCK, 3 * BLOCK]);
        assert_eq!(both(true, || 1, || "two"), both(false, || 1, || "two"));
        assert!(!shared_out(PARALLEL_FROM - 1) && shared_out(PARALLEL_FROM));
    }
}
