//! A second thread kept for the length of a run's setup and halves, which takes pieces of work
//! handed to it as they come.
//!
//! A run cut in halves shares out some four pieces of work, each a fraction of a millisecond to
//! a few milliseconds, with serial work between them. A thread started for each piece cost up to
//! a few hundred microseconds to get going on the virtual machines measured (a core idle for a
//! millisecond is woken first), against a millisecond or two of work; the helper is started
//! once, as the run starts, and then waits for work by yielding its core: a piece handed to it
//! starts within microseconds, and where both threads share one core, the one with work runs.
//!
//! The pieces borrow the caller's data. Each is run to its end, and its panic caught, before the
//! call that handed it over returns or unwinds, so nothing it borrows is gone while it runs.

use std::panic::{AssertUnwindSafe, catch_unwind, resume_unwind};
use std::sync::Mutex;
use std::sync::atomic::{AtomicU8, Ordering};

/// A piece of work for the helper, its borrows hidden (see [`Helper::beside`]).
type Job = Box<dyn FnOnce() + Send>;

/// What the helper is at.
const IDLE: u8 = 0;
const HANDED: u8 = 1;
const DONE: u8 = 2;
const STOP: u8 = 3;

/// The helper thread's side of the hand-over: a piece of work and where it stands.
pub(super) struct Helper {
    state: AtomicU8,
    job: Mutex<Option<Job>>,
}

impl Helper {
    fn new() -> Self {
        Helper {
            state: AtomicU8::new(IDLE),
            job: Mutex::new(None),
        }
    }

    /// The helper thread's loop: each piece handed over is run, then dropped, then told done;
    /// between pieces the core is yielded.
    fn serve(&self) {
        loop {
            match self.state.load(Ordering::Acquire) {
                HANDED => {
                    let job = self.job.lock().unwrap_or_else(|e| e.into_inner()).take();
                    if let Some(job) = job {
                        job();
                    }
                    self.state.store(DONE, Ordering::Release);
                }
                STOP => return,
                _ => std::thread::yield_now(),
            }
        }
    }

    /// `a()` here while `b()` runs on the helper, both answers returned; a panic in either is
    /// raised here once both have ended. The helper takes one piece at a time: `b` is not
    /// nested in another piece.
    pub(super) fn beside<A, B: Send>(
        &self,
        b: impl FnOnce() -> B + Send,
        a: impl FnOnce() -> A,
    ) -> (A, B) {
        debug_assert_eq!(self.state.load(Ordering::Acquire), IDLE);
        let mut out: Option<std::thread::Result<B>> = None;
        let slot = &mut out;
        let job: Box<dyn FnOnce() + Send + '_> = Box::new(move || {
            *slot = Some(catch_unwind(AssertUnwindSafe(b)));
        });
        // SAFETY: only the lifetime changes. The job borrows `out` and what `b` borrows, all of
        // which outlive this call; the helper runs and drops the job before it stores DONE, and
        // this call waits for DONE below before it returns or unwinds (`a`'s panic is caught
        // until then), so the job never outlives its borrows.
        let job: Job = unsafe {
            std::mem::transmute::<Box<dyn FnOnce() + Send + '_>, Box<dyn FnOnce() + Send + 'static>>(
                job,
            )
        };
        *self.job.lock().unwrap_or_else(|e| e.into_inner()) = Some(job);
        self.state.store(HANDED, Ordering::Release);
        let here = catch_unwind(AssertUnwindSafe(a));
        while self.state.load(Ordering::Acquire) != DONE {
            std::thread::yield_now();
        }
        self.state.store(IDLE, Ordering::Release);
        let there = out.expect("the helper ran the piece it was handed");
        let a = here.unwrap_or_else(|e| resume_unwind(e));
        (a, there.unwrap_or_else(|e| resume_unwind(e)))
    }
}

thread_local! {
    /// The helper of the run on this thread, while [`with_helper`] lends it.
    static CURRENT: std::cell::Cell<*const Helper> = const { std::cell::Cell::new(std::ptr::null()) };
}

/// The helper of the run on this thread, where there is one and it is free (not running a piece
/// handed over by a call that this one is nested in). The reference is for the caller's own
/// frame, which [`with_helper`]'s call encloses.
pub(super) fn free<'a>() -> Option<&'a Helper> {
    let p = CURRENT.get();
    // SAFETY: a pointer is set only by `with_helper`, on its own thread, to a helper that
    // outlives the setting, and cleared before that helper is dropped; the callers use the
    // reference within their frame, inside `with_helper`'s call.
    let h = unsafe { p.as_ref() }?;
    (h.state.load(Ordering::Acquire) == IDLE).then_some(h)
}

/// `f()` with a helper thread beside it where `wanted` and a second thread may run (see
/// [`parallel::threads`](super::parallel::threads)), else with none (and so where the system
/// starts no thread): the two-part work that `f` shares out on this thread (see
/// [`parallel::both`](super::parallel::both)) goes to the helper while it is free. The helper
/// ends with `f`, also when `f` panics.
pub(super) fn with_helper<R>(wanted: bool, f: impl FnOnce() -> R) -> R {
    // Within a run that has one already, that one serves.
    if !(wanted && super::parallel::two_threads() && CURRENT.get().is_null()) {
        return f();
    }
    let helper = Helper::new();
    let helper = &helper;
    std::thread::scope(|s| {
        if super::parallel::spawn(s, || helper.serve()).is_none() {
            return f();
        }
        /// Takes the helper back from this thread and tells it to stop when `f` ends, however
        /// it ends, so that the scope's join returns.
        struct Lent<'h>(&'h Helper);
        impl Drop for Lent<'_> {
            fn drop(&mut self) {
                CURRENT.set(std::ptr::null());
                self.0.state.store(STOP, Ordering::Release);
            }
        }
        CURRENT.set(helper);
        let _lent = Lent(helper);
        f()
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simplify::parallel::{with_threads, with_threads_refused};

    /// Pieces run on the helper thread, beside the caller, with what they borrow; several in
    /// turn on one helper.
    #[test]
    fn pieces_run_beside_the_caller() {
        let here = std::thread::current().id();
        let data: Vec<u64> = (0..1000).collect();
        with_threads(2, || {
            with_helper(true, || {
                let h = free().expect("a helper on two threads");
                for k in 0..5u64 {
                    let (mine, theirs) = h.beside(
                        || (std::thread::current().id(), data.iter().sum::<u64>() + k),
                        || data.len() as u64 + k,
                    );
                    assert_eq!(mine, 1000 + k);
                    assert_ne!(theirs.0, here);
                    assert_eq!(theirs.1, 499_500 + k);
                    // Busy with a piece, the helper is not free to take another.
                    let (busy, ()) = h.beside(|| (), || free().is_none());
                    assert!(busy);
                }
            })
        });
        assert!(free().is_none());
    }

    /// No helper on one thread, where none is wanted, or where no thread starts.
    #[test]
    fn no_helper_without_a_second_thread() {
        assert!(with_threads(1, || with_helper(true, || free().is_none())));
        assert!(with_threads(2, || with_helper(false, || free().is_none())));
        assert!(with_threads_refused(|| with_threads(2, || with_helper(
            true,
            || free().is_none()
        ))));
    }

    /// A panic on either side reaches the caller once both sides have ended, and the helper
    /// takes the next piece.
    #[test]
    fn panics_come_back_after_both_sides_end() {
        with_threads(2, || {
            with_helper(true, || {
                let h = free().unwrap();
                let ended = std::sync::atomic::AtomicBool::new(false);
                let caught = catch_unwind(AssertUnwindSafe(|| {
                    h.beside(
                        || {
                            std::thread::sleep(std::time::Duration::from_millis(20));
                            ended.store(true, Ordering::SeqCst);
                        },
                        || panic!("here"),
                    )
                }));
                assert!(caught.is_err() && ended.load(Ordering::SeqCst));
                let caught = catch_unwind(AssertUnwindSafe(|| h.beside(|| panic!("there"), || 1)));
                assert!(caught.is_err());
                assert_eq!(h.beside(|| 2, || 1), (1, 2));
            })
        });
        // A panic in the body stops the helper, and the call returns the panic.
        let caught = catch_unwind(|| with_threads(2, || with_helper(true, || panic!("body"))));
        assert!(caught.is_err() && free().is_none());
    }
}
