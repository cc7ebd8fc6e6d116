//! Work shared out over threads, where a mesh is large enough to pay for them.
//!
//! Each piece of work is cut into parts that do not depend on the number of threads (blocks
//! of [`BLOCK`] items, or single indices), every part computed as it would be alone, and the
//! answers put together in the parts' order: the result is the same, bit for bit, on any
//! number of threads. The threads are scoped to the call that starts them, so nothing lives on
//! in the caller's process (a thread pool kept between calls would hang a child the process
//! forks: the child inherits the pool but not its threads).

use std::ops::Range;
use std::sync::{Mutex, OnceLock};

/// The number of triangles from which the setup and the first pricing of a run in one queue
/// are shared out (a run cut in halves shares its setup from 8192). Starting threads costs
/// tens of microseconds; fandisk, of 13 thousand triangles, took 6 % longer to a tenth in one
/// queue with its setup shared out.
pub(super) const PARALLEL_FROM: usize = 50_000;

/// The items a block of shared-out work holds: enough that cutting the work up costs nothing
/// beside them.
pub(super) const BLOCK: usize = 8192;

/// Whether a run on `num_triangles` triangles shares its setup out.
pub(super) fn shared_out(num_triangles: usize) -> bool {
    num_triangles >= PARALLEL_FROM
}

/// The threads shared-out work runs on: `UMESH_NUM_THREADS` where it is a positive number,
/// else as many as the process may run at once (its cores, or its share of them). Read once.
pub(crate) fn threads() -> usize {
    static THREADS: OnceLock<usize> = OnceLock::new();
    *THREADS.get_or_init(|| {
        std::env::var("UMESH_NUM_THREADS")
            .ok()
            .and_then(|s| s.trim().parse::<usize>().ok())
            .filter(|&n| n > 0)
            .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
    })
}

#[cfg(test)]
thread_local! {
    /// The threads shared-out work started from this thread runs on, in place of [`threads`].
    static TEST_THREADS: std::cell::Cell<Option<usize>> = const { std::cell::Cell::new(None) };
    /// Whether threads started from this thread fail to start, as at the system's limit.
    static REFUSED: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// `f()` with the work it shares out on `n` threads (tests only).
#[cfg(test)]
pub(super) fn with_threads<R>(n: usize, f: impl FnOnce() -> R) -> R {
    let before = TEST_THREADS.replace(Some(n));
    let r = f();
    TEST_THREADS.set(before);
    r
}

/// `f()` with every thread it would start refused, as at the system's limit (tests only).
#[cfg(test)]
pub(super) fn with_threads_refused<R>(f: impl FnOnce() -> R) -> R {
    let before = REFUSED.replace(true);
    let r = f();
    REFUSED.set(before);
    r
}

/// The threads for `parts` parts of work: one when not `parallel`.
fn threads_for(parallel: bool, parts: usize) -> usize {
    #[cfg(test)]
    let threads = || TEST_THREADS.get().unwrap_or_else(threads);
    if parallel {
        threads().min(parts).max(1)
    } else {
        1
    }
}

/// Whether work shared out within one of two pieces that run side by side (see [`both`]) is
/// itself shared out: only where `parallel` and a third thread runs beside the two.
pub(super) fn inner(parallel: bool) -> bool {
    threads_for(parallel, 3) >= 3
}

/// Whether shared-out work has a second thread (under [`threads`], or a test's number).
pub(super) fn two_threads() -> bool {
    threads_for(true, 2) > 1
}

/// The `i`th of `t` runs of `0..n` as near equal as may be, in order.
fn run(n: usize, t: usize, i: usize) -> Range<usize> {
    i * n / t..(i + 1) * n / t
}

/// `f` started on a thread of scope `s`, or `None` where the system starts no more threads.
pub(super) fn spawn<'scope, R: Send + 'scope>(
    s: &'scope std::thread::Scope<'scope, '_>,
    f: impl FnOnce() -> R + Send + 'scope,
) -> Option<std::thread::ScopedJoinHandle<'scope, R>> {
    #[cfg(test)]
    if REFUSED.get() {
        return None;
    }
    std::thread::Builder::new().spawn_scoped(s, f).ok()
}

/// `f` of each of `parts`, the first on this thread and each other on a thread of its own;
/// the answers in the parts' order. A part whose thread cannot be started (the process at its
/// limit of threads) runs on this thread in its turn, so the answers are the same. A panic in
/// any part is raised again here.
fn on_threads<P: Send, R: Send>(parts: Vec<P>, f: impl Fn(P) -> R + Sync) -> Vec<R> {
    // Two parts go to the run's helper thread where it is free (see `helper`).
    let parts = match <[P; 2]>::try_from(parts) {
        Ok([p0, p1]) => match super::helper::free() {
            Some(h) => {
                let (r0, r1) = h.beside(|| f(p1), || f(p0));
                return vec![r0, r1];
            }
            None => vec![p0, p1],
        },
        Err(parts) => parts,
    };
    // Each part waits in a slot its thread takes it from: a thread that fails to start drops
    // its closure, and the part is then still there to run here.
    let slots: Vec<Mutex<Option<P>>> = parts.into_iter().map(|p| Mutex::new(Some(p))).collect();
    let take = |i: usize| {
        let mut slot = slots[i].lock().unwrap_or_else(|e| e.into_inner());
        slot.take().expect("each part is taken once")
    };
    let (f, take) = (&f, &take);
    std::thread::scope(|s| {
        let others: Vec<_> = (1..slots.len())
            .map(|i| spawn(s, move || f(take(i))))
            .collect();
        let mut out = Vec::with_capacity(slots.len());
        if !slots.is_empty() {
            out.push(f(take(0)));
        }
        for (i, h) in others.into_iter().enumerate() {
            out.push(match h {
                Some(h) => h.join().unwrap_or_else(|e| std::panic::resume_unwind(e)),
                None => f(take(i + 1)),
            });
        }
        out
    })
}

/// `a()` and `b()`, side by side when `parallel` (and there are two threads), else one after
/// the other (and so too where no thread can be started).
pub(super) fn both<A: Send, B: Send>(
    parallel: bool,
    a: impl FnOnce() -> A + Send,
    b: impl FnOnce() -> B + Send,
) -> (A, B) {
    if threads_for(parallel, 2) < 2 {
        return (a(), b());
    }
    if let Some(h) = super::helper::free() {
        return h.beside(b, a);
    }
    // `b` waits in a slot, as the parts of `on_threads` do.
    let slot = Mutex::new(Some(b));
    let take = || {
        let mut slot = slot.lock().unwrap_or_else(|e| e.into_inner());
        slot.take().expect("the second piece is taken once")
    };
    let take = &take;
    std::thread::scope(|s| {
        let hb = spawn(s, move || take()());
        let ra = a();
        let rb = match hb {
            Some(h) => h.join().unwrap_or_else(|e| std::panic::resume_unwind(e)),
            None => take()(),
        };
        (ra, rb)
    })
}

/// `f(i)` for each `i` below `n`, in order; shared out when `parallel`.
pub(super) fn map_indices<T: Send + Clone + Default>(
    parallel: bool,
    n: usize,
    f: impl Fn(usize) -> T + Sync,
) -> Vec<T> {
    let t = threads_for(parallel, n.div_ceil(BLOCK));
    if t == 1 {
        return (0..n).map(f).collect();
    }
    let mut out = vec![T::default(); n];
    let mut parts = Vec::with_capacity(t);
    let mut rest = out.as_mut_slice();
    for i in 0..t {
        let r = run(n, t, i);
        let (part, tail) = rest.split_at_mut(r.len());
        parts.push((r.start, part));
        rest = tail;
    }
    on_threads(parts, |(first, part)| {
        for (k, x) in part.iter_mut().enumerate() {
            *x = f(first + k);
        }
    });
    out
}

/// `f(first, a_block, b_block)` for the blocks of [`BLOCK`] items of `a` and `b` (of one
/// length), `first` the block's first index; its answers in the blocks' order, shared out
/// when `parallel`.
pub(super) fn in_blocks<A: Send, B: Sync, T: Send>(
    parallel: bool,
    a: &mut [A],
    b: &[B],
    f: impl Fn(usize, &mut [A], &[B]) -> T + Sync,
) -> Vec<T> {
    debug_assert_eq!(a.len(), b.len());
    let blocks = a.len().div_ceil(BLOCK);
    let t = threads_for(parallel, blocks);
    let mut parts = Vec::with_capacity(t);
    let (mut a, mut b) = (a, b);
    for i in 0..t {
        let r = run(blocks, t, i);
        let len = (r.len() * BLOCK).min(a.len());
        let (pa, ta) = a.split_at_mut(len);
        let (pb, tb) = b.split_at(len);
        parts.push((r.start * BLOCK, pa, pb));
        (a, b) = (ta, tb);
    }
    on_threads(parts, |(first, a, b)| {
        a.chunks_mut(BLOCK)
            .zip(b.chunks(BLOCK))
            .enumerate()
            .map(|(k, (a, b))| f(first + k * BLOCK, a, b))
            .collect::<Vec<T>>()
    })
    .into_iter()
    .flatten()
    .collect()
}

/// `f(i)` for each block index `i` below `blocks`, in order; shared out when `parallel`.
pub(super) fn map_blocks<T: Send>(
    parallel: bool,
    blocks: usize,
    f: impl Fn(usize) -> T + Sync,
) -> Vec<T> {
    let t = threads_for(parallel, blocks);
    on_threads((0..t).map(|i| run(blocks, t, i)).collect(), |r| {
        r.map(&f).collect::<Vec<T>>()
    })
    .into_iter()
    .flatten()
    .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Shared out or not, on one thread or several, the answers are the same and in the same
    /// order, over several blocks and a short last one; a panic in a part reaches the caller.
    #[test]
    fn shared_out_work_keeps_its_order() {
        for t in [1, 2, 3, 5] {
            with_threads(t, the_same_on_any_threads);
        }
        assert!(!with_threads(2, || inner(true)) && with_threads(3, || inner(true)));
    }

    /// Where no thread can be started, every part runs on the caller's thread, in its turn.
    #[test]
    fn work_runs_here_when_no_thread_starts() {
        REFUSED.set(true);
        for t in [2, 5] {
            with_threads(t, the_same_on_any_threads);
        }
        let here = std::thread::current().id();
        let ids = with_threads(3, || map_blocks(true, 3, |_| std::thread::current().id()));
        assert_eq!(ids, vec![here; 3]);
        let (a, b) = with_threads(2, || {
            both(
                true,
                || std::thread::current().id(),
                || std::thread::current().id(),
            )
        });
        assert_eq!((a, b), (here, here));
        REFUSED.set(false);
        // And with threads they do start elsewhere, so the test above tells something.
        let ids = with_threads(3, || map_blocks(true, 3, |_| std::thread::current().id()));
        assert!(ids[0] == here && ids[1] != here && ids[2] != here);
    }

    fn the_same_on_any_threads() {
        let n = 3 * BLOCK + 17;
        let f = |i: usize| (i as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15) >> 7;
        assert_eq!(map_indices(true, n, f), map_indices(false, n, f));
        assert_eq!(map_indices(true, n, f), (0..n).map(f).collect::<Vec<_>>());
        let b: Vec<u64> = (0..n).map(f).collect();
        let blocks = |parallel| {
            let mut a = vec![0u64; n];
            let firsts = in_blocks(parallel, &mut a, &b, |first, a, b| {
                for (x, y) in a.iter_mut().zip(b) {
                    *x = y ^ first as u64;
                }
                first
            });
            (a, firsts)
        };
        assert_eq!(blocks(true), blocks(false));
        assert_eq!(blocks(true).1, vec![0, BLOCK, 2 * BLOCK, 3 * BLOCK]);
        assert_eq!(map_blocks(true, 5, |i| i * i), vec![0, 1, 4, 9, 16]);
        assert_eq!(map_blocks(true, 0, |i| i), Vec::<usize>::new());
        assert_eq!(both(true, || 1, || "two"), (1, "two"));
        assert!(!inner(false));
        assert!(!shared_out(PARALLEL_FROM - 1) && shared_out(PARALLEL_FROM));
        // Every run of every split covers its share once, in order.
        for (n, t) in [(10, 3), (3, 3), (7, 1), (100, 7)] {
            let covered: Vec<usize> = (0..t).flat_map(|i| run(n, t, i)).collect();
            assert_eq!(covered, (0..n).collect::<Vec<_>>());
        }
        let caught = std::panic::catch_unwind(|| {
            map_blocks(true, 4, |i| assert!(i != 3, "part 3"));
        });
        assert!(caught.is_err());
    }
}
