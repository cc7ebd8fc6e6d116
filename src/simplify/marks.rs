//! Per-vertex marks for neighbour sets, stamped with epochs so that clearing them is O(1).
//!
//! The marks are relaxed atomics: their loads and stores compile to plain ones (on x86-64 and
//! AArch64), and as atomics they let the run's state be shared by the threads that price the
//! first queue entries. Those never mark the state's; only the run's own thread does, one query
//! at a time (the two that price the seam's strip once the halves are back bring marks of their
//! own).

use std::sync::atomic::{AtomicU32, Ordering::Relaxed};

/// A mark per vertex and the newest epoch handed out.
pub(super) struct Marks {
    mark: Vec<AtomicU32>,
    newest: AtomicU32,
}

impl Marks {
    /// Marks for `n` vertices, none set (epoch 0 is never handed out).
    pub(super) fn new(n: usize) -> Self {
        Marks {
            mark: (0..n).map(|_| AtomicU32::new(0)).collect(),
            newest: AtomicU32::new(0),
        }
    }

    /// Takes `n` fresh epochs and returns the newest; before the counter would wrap (some 4e9
    /// queries, on meshes of about 1e8 triangles), every mark is cleared, so that no old mark
    /// can meet a new epoch.
    pub(super) fn fresh(&self, n: u32) -> u32 {
        let mut newest = self.newest.load(Relaxed);
        if newest > u32::MAX - n {
            for m in &self.mark {
                m.store(0, Relaxed);
            }
            newest = 0;
        }
        newest += n;
        self.newest.store(newest, Relaxed);
        newest
    }

    /// Vertex `v`'s mark.
    #[inline]
    pub(super) fn get(&self, v: u32) -> u32 {
        self.mark[v as usize].load(Relaxed)
    }

    /// Sets vertex `v`'s mark to `epoch`.
    #[inline]
    pub(super) fn set(&self, v: u32, epoch: u32) {
        self.mark[v as usize].store(epoch, Relaxed);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Near the end of the counter every mark is cleared, so the next epochs meet no old
    /// mark; elsewhere epochs only grow and marks stay.
    #[test]
    fn epochs_never_wrap_onto_old_marks() {
        let m = Marks::new(3);
        m.newest.store(u32::MAX - 1, Relaxed);
        m.set(0, u32::MAX - 1);
        m.set(1, 7);
        assert_eq!(m.fresh(2), 2);
        assert_eq!([0, 1, 2].map(|v| m.get(v)), [0, 0, 0]);
        assert_eq!(m.fresh(1), 3);
        let m = Marks::new(1);
        m.newest.store(10, Relaxed);
        m.set(0, 5);
        assert_eq!(m.fresh(2), 12);
        assert_eq!(m.get(0), 5);
    }
}
