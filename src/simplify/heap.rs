//! The simplifier's priority queue of 16-byte entries. On a million-triangle mesh it holds
//! millions of entries, far beyond the caches, and a binary heap of them all took a quarter of
//! the run; here only the cheap end is ordered (a sorted run and a small 4-ary heap, whose
//! node's children share one or two cache lines), the rest waits unordered (see [`Queue`]).

use super::compact::compact;

/// A queued collapse: its cost as an ordered integer, the edge's ends, and the number of
/// collapses made when it was priced (it is out of date once either end changed after that).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub(super) struct Entry {
    key: u32,
    pub a: u32,
    pub b: u32,
    pub time: u32,
}

impl Entry {
    /// An entry for edge (a, b) priced at `cost` (not negative, not NaN) after `time`
    /// collapses. The cost keeps single precision in the order: collapses whose costs agree to
    /// seven digits are taken in either order.
    pub fn new(cost: f64, a: u32, b: u32, time: u32) -> Self {
        debug_assert!(cost >= 0.0 || cost.is_infinite(), "cost {cost}");
        // Non-negative floats order as their bits do.
        let key = (cost.max(0.0) as f32).to_bits();
        Entry { key, a, b, time }
    }

    /// The entry's place in the queue's order: its cost in single precision, as ordered bits.
    pub fn key(&self) -> u32 {
        self.key
    }

    /// Whether this entry comes no later than `o` in the queue's order.
    pub fn no_dearer_than(&self, o: &Entry) -> bool {
        self.key <= o.key
    }
}

const ARITY: usize = 4;

/// Where a queue's cheapest entry sits.
enum Front {
    Run,
    Heap,
}

/// Keeps the entries `keep` accepts, in their order.
fn retain_in(v: &mut Vec<Entry>, keep: impl FnMut(&Entry) -> bool) {
    let kept = compact(v, keep);
    v.truncate(kept);
}

/// The simplifier's queue: the cheap entries sorted, a small heap of the cheap ones pushed
/// since, and an unordered list of the rest.
///
/// Most entries never reach the front: they go stale first (an end collapses) or the run
/// stops before their cost. Kept in a heap, each would cost a sift on the way in and a share
/// of the passes that drop stale entries, in a heap too large for the caches. Here an entry
/// at or above the bound goes on the list; below it, into the heap. When both the sorted run
/// and the heap are empty, the list's current entries are kept and its cheapest eighth (by a
/// histogram of the keys' leading bits) is sorted into the run, which raises the bound.
/// Pops come in the same order as from one heap.
#[derive(Debug, Default)]
pub(super) struct Queue {
    /// Entries below the bound, sorted with the cheapest last.
    run: Vec<Entry>,
    /// Entries below the bound pushed since the last refill.
    heap: Heap,
    /// Entries whose keys are at least `bound`.
    rest: Vec<Entry>,
    bound: u32,
    /// The sort's second buffer, kept between refills.
    spare: Vec<Entry>,
}

/// A key's histogram bucket: its float's exponent and four leading mantissa bits (costs a
/// sixteenth of an octave apart share one).
fn bucket(key: u32) -> usize {
    (key >> 19) as usize
}

impl Queue {
    /// A queue of `entries`.
    pub fn new(entries: Vec<Entry>) -> Self {
        let mut q = Queue {
            run: Vec::new(),
            heap: Heap::default(),
            rest: entries,
            bound: 0,
            spare: Vec::new(),
        };
        q.refill(|_| true);
        q
    }

    /// The entry the next pop returns, where no refill comes first.
    pub fn peek(&self) -> Option<&Entry> {
        match self.front()? {
            Front::Heap => self.heap.peek(),
            Front::Run => self.run.last(),
        }
    }

    /// Which of the run and the heap holds the cheapest entry (the run on ties), if either
    /// holds any.
    fn front(&self) -> Option<Front> {
        match (self.run.last(), self.heap.peek()) {
            (Some(r), Some(h)) if h.key < r.key => Some(Front::Heap),
            (Some(_), _) => Some(Front::Run),
            (None, Some(_)) => Some(Front::Heap),
            (None, None) => None,
        }
    }

    /// An entry likely to pop soon after the next (a hint only: the run's next but one).
    pub fn peek_later(&self) -> Option<&Entry> {
        self.run.len().checked_sub(2).map(|i| &self.run[i])
    }

    /// Entries held, current or not.
    pub fn len(&self) -> usize {
        self.run.len() + self.heap.len() + self.rest.len()
    }

    pub fn push(&mut self, e: Entry) {
        if e.key < self.bound {
            self.heap.push(e);
        } else {
            self.rest.push(e);
        }
    }

    /// The cheapest entry, removed; `current` tells which of the list's entries are worth
    /// keeping when the run is refilled. Inline: out of line (as the compiler chose when the
    /// run grew), the call cost 1 % of the bunny's instructions.
    #[inline]
    pub fn pop(&mut self, mut current: impl FnMut(&Entry) -> bool) -> Option<Entry> {
        loop {
            match self.front() {
                Some(Front::Heap) => return self.heap.pop(),
                Some(Front::Run) => return self.run.pop(),
                None if self.rest.is_empty() => return None,
                None => self.refill(&mut current),
            }
        }
    }

    /// The cheapest entry that `current` accepts, removed with the stale ones before it.
    #[inline]
    pub fn pop_current(&mut self, current: impl Fn(&Entry) -> bool) -> Option<Entry> {
        std::iter::from_fn(|| self.pop(&current)).find(|e| current(e))
    }

    /// Appends to `out` the key of every `stride`th entry held (in the order they are stored)
    /// that `current` accepts: a sample of the queue's costs.
    pub fn sample_keys(&self, stride: usize, current: impl Fn(&Entry) -> bool, out: &mut Vec<u32>) {
        // Each part stepped through on its own, from where the stride lands in it: a step
        // through the three chained cost a hundred instructions a sample.
        let stride = stride.max(1);
        let mut skip = 0;
        for part in [&self.run[..], &self.heap.v[..], &self.rest[..]] {
            let Some(from) = part.get(skip..) else {
                skip -= part.len();
                continue;
            };
            for e in from.iter().step_by(stride) {
                if current(e) {
                    out.push(e.key);
                }
            }
            skip = (stride - from.len() % stride) % stride;
        }
    }

    /// Keeps only the entries `keep` accepts.
    pub fn retain(&mut self, mut keep: impl FnMut(&Entry) -> bool) {
        retain_in(&mut self.rest, &mut keep);
        retain_in(&mut self.run, &mut keep);
        self.heap.retain(keep);
    }

    /// Sorts the cheapest eighth of the list's current entries (at least a few thousand, so
    /// that small runs refill seldom) into the run, whole histogram buckets at a time.
    fn refill(&mut self, mut current: impl FnMut(&Entry) -> bool) {
        // Keys of non-negative floats fit in 31 bits.
        let mut hist = vec![0u32; bucket(u32::MAX >> 1) + 1];
        retain_in(&mut self.rest, |e| {
            let keep = current(e);
            hist[bucket(e.key)] += keep as u32;
            keep
        });
        let n = self.rest.len();
        if n == 0 {
            return;
        }
        let m = (n / 8).max(4096).min(n);
        let mut taken = 0;
        let mut last = 0;
        for (b, &c) in hist.iter().enumerate() {
            taken += c as usize;
            last = b;
            if taken >= m {
                break;
            }
        }
        // The list's order is free, so the moved entries are swapped to its end.
        let mut i = 0;
        let mut end = n;
        while i < end {
            if bucket(self.rest[i].key) <= last {
                end -= 1;
                self.rest.swap(i, end);
            } else {
                i += 1;
            }
        }
        // Into the run's own buffer: a fresh one each refill, above the allocator's threshold
        // for mapping pages, was mapped and unmapped each time (on a thread of a busy process,
        // each unmapping interrupts the others to flush their address translations).
        self.run.clear();
        self.run.extend(self.rest.drain(end..));
        sort_dearest_first(&mut self.run, &mut self.spare);
        self.bound = ((last + 1) << 19) as u32;
    }
}

/// The bits of a key each pass of [`sort_dearest_first`] sorts on.
const DIGIT: u32 = 11;

/// Sorts `v` by key, dearest first (ties in their order), by a least-significant-digit radix
/// sort of three 11-bit digits through `spare`, skipping a digit that all keys share (as the
/// exponent's mostly is: a refill takes a narrow band of costs). A comparison sort of the runs
/// took about 3 % of the bunny's instructions; this takes a few per entry and pass.
fn sort_dearest_first(v: &mut Vec<Entry>, spare: &mut Vec<Entry>) {
    const SIZE: usize = 1 << DIGIT;
    let digit = |e: &Entry, pass: u32| ((!e.key >> (pass * DIGIT)) as usize) & (SIZE - 1);
    // The three digits' histograms in one reading; the complement sorts dearest first.
    let mut counts = vec![[0u32; SIZE]; 3];
    for e in v.iter() {
        for (pass, c) in counts.iter_mut().enumerate() {
            c[digit(e, pass as u32)] += 1;
        }
    }
    let n = v.len();
    spare.clear();
    spare.resize(n, Entry::default());
    for (pass, c) in counts.iter_mut().enumerate() {
        if c.iter().any(|&k| k as usize == n) {
            continue;
        }
        let mut at = 0;
        for k in c.iter_mut() {
            let here = *k;
            *k = at;
            at += here;
        }
        for e in v.iter() {
            let slot = &mut c[digit(e, pass as u32)];
            spare[*slot as usize] = *e;
            *slot += 1;
        }
        std::mem::swap(v, spare);
    }
}

/// A min-heap of entries by cost.
#[derive(Debug, Default)]
pub(super) struct Heap {
    v: Vec<Entry>,
}

impl Heap {
    pub fn len(&self) -> usize {
        self.v.len()
    }

    /// The cheapest entry.
    pub fn peek(&self) -> Option<&Entry> {
        self.v.first()
    }

    pub fn push(&mut self, e: Entry) {
        self.v.push(e);
        let mut i = self.v.len() - 1;
        while i > 0 {
            let parent = (i - 1) / ARITY;
            if self.v[parent].key <= e.key {
                break;
            }
            self.v[i] = self.v[parent];
            i = parent;
        }
        self.v[i] = e;
    }

    /// The cheapest entry, removed.
    pub fn pop(&mut self) -> Option<Entry> {
        let last = self.v.pop()?;
        if self.v.is_empty() {
            return Some(last);
        }
        let top = self.v[0];
        self.sift_down(0, last);
        Some(top)
    }

    /// Keeps only the entries `keep` accepts, and rebuilds the heap.
    pub fn retain(&mut self, keep: impl FnMut(&Entry) -> bool) {
        retain_in(&mut self.v, keep);
        self.heapify();
    }

    fn heapify(&mut self) {
        let n = self.v.len();
        if n < 2 {
            return;
        }
        for i in (0..=(n - 2) / ARITY).rev() {
            let e = self.v[i];
            self.sift_down(i, e);
        }
    }

    /// Places `e` at `i` or below, moving smaller children up.
    fn sift_down(&mut self, mut i: usize, e: Entry) {
        let n = self.v.len();
        loop {
            let first = ARITY * i + 1;
            if first >= n {
                break;
            }
            // The children as one slice: one bounds check for the node, not one a child.
            let kids = &self.v[first..(first + ARITY).min(n)];
            let (mut best, mut key) = (0, kids[0].key);
            for (c, kid) in kids.iter().enumerate().skip(1) {
                if kid.key < key {
                    (best, key) = (c, kid.key);
                }
            }
            if key >= e.key {
                break;
            }
            self.v[i] = kids[best];
            i = first + best;
        }
        self.v[i] = e;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cmp::Reverse;
    use std::collections::BinaryHeap;

    /// Pops come out by cost whatever the pushes, pops and retains in between, against a
    /// sorted list of the same costs.
    #[test]
    fn pops_come_by_cost() {
        let mut seed = 12345u64;
        let mut rand = move || (crate::test_rng::lcg(&mut seed) * 4096.0) as u64;
        let first: Vec<Entry> = (0..1000)
            .map(|i| Entry::new((rand() % 500) as f64 * 0.25, i, 0, 0))
            .collect();
        let mut reference: Vec<u32> = first.iter().map(|e| e.key).collect();
        let mut h = Heap::default();
        for e in first {
            h.push(e);
        }
        let mut popped = Vec::new();
        for round in 0..3000u32 {
            match rand() % 3 {
                0 => {
                    let e = Entry::new((rand() % 700) as f64 * 0.5, round, 1, 0);
                    reference.push(e.key);
                    h.push(e);
                }
                _ => {
                    reference.sort_unstable();
                    let want = (!reference.is_empty()).then(|| reference.remove(0));
                    let got = h.pop().map(|e| e.key);
                    assert_eq!(got, want);
                    popped.extend(got);
                }
            }
            if round % 500 == 0 {
                h.retain(|e| e.a % 3 != 0);
                reference = h.v.iter().map(|e| e.key).collect();
            }
        }
        assert_eq!(h.len(), reference.len());
        // Costs order as the floats do, infinity last.
        assert!(Entry::new(1e-300, 0, 0, 0).key < Entry::new(1e-30, 0, 0, 0).key);
        assert!(Entry::new(3.0, 0, 0, 0).key < Entry::new(f64::INFINITY, 0, 0, 0).key);
        assert!(!popped.is_empty());
    }

    /// The radix sort orders as a stable comparison sort, dearest first, on keys spread over
    /// all three digits, on keys that share their top digit (which that pass skips), and on
    /// no entries.
    #[test]
    fn radix_sort_orders_dearest_first_and_stably() {
        let mut seed = 4242u64;
        let mut rand = move || crate::test_rng::lcg(&mut seed);
        for spread in [1e30, 1.0, 1e-3] {
            let mut v: Vec<Entry> = (0..5000)
                .map(|i| Entry::new((rand() * 50.0).floor() * spread + 1.0, i, 0, 0))
                .collect();
            let mut want = v.clone();
            want.sort_by_key(|e| std::cmp::Reverse(e.key));
            let mut spare = Vec::new();
            sort_dearest_first(&mut v, &mut spare);
            assert_eq!(v, want, "spread {spread}");
        }
        let (mut v, mut spare) = (Vec::new(), Vec::new());
        sort_dearest_first(&mut v, &mut spare);
        assert!(v.is_empty());
    }

    /// The samples are every `stride`th entry of the run, the heap and the rest read as one
    /// list, the current ones, whatever the parts' lengths against the stride.
    #[test]
    fn samples_step_through_the_parts_as_one_list() {
        let mut seed = 99u64;
        let mut rand = move || (crate::test_rng::lcg(&mut seed) * 65536.0) as u64;
        let stale = |e: &Entry| e.time % 3 == 0;
        for case in 0..40u32 {
            let n = (rand() % 9000) as u32;
            let first: Vec<Entry> = (0..n)
                .map(|i| Entry::new((rand() % 5000) as f64, i, 0, (rand() % 5) as u32))
                .collect();
            let mut q = Queue::new(first);
            // Pops fill the run from the rest, pushes below its bound the heap.
            for i in 0..(rand() % 400) as u32 {
                q.pop(|e| !stale(e));
                q.push(Entry::new((rand() % 300) as f64, i, 1, (rand() % 5) as u32));
            }
            let stride = 1 + (rand() % 12) as usize;
            let mut got = Vec::new();
            q.sample_keys(stride, |e| !stale(e), &mut got);
            let want: Vec<u32> = q
                .run
                .iter()
                .chain(&q.heap.v)
                .chain(&q.rest)
                .step_by(stride)
                .filter(|e| !stale(e))
                .map(|e| e.key)
                .collect();
            assert_eq!(got, want, "case {case}, stride {stride}");
        }
    }

    /// The queue pops what a sorted list of its current entries gives first, through pushes
    /// above and below its bound, refills that drop stale entries, and retains.
    #[test]
    fn queue_pops_like_a_sorted_list() {
        let mut seed = 777u64;
        let mut rand = move || (crate::test_rng::lcg(&mut seed) * 65536.0) as u64;
        // An entry is stale when its `time` is odd; the reference never holds those.
        let stale = |e: &Entry| e.time % 2 == 1;
        let first: Vec<Entry> = (0..20000)
            .map(|i| Entry::new((rand() % 5000) as f64, i, 0, (rand() % 4 == 0) as u32))
            .collect();
        let mut reference: BinaryHeap<Reverse<u32>> = first
            .iter()
            .filter(|e| !stale(e))
            .map(|e| Reverse(e.key))
            .collect();
        let mut q = Queue::new(first);
        let mut pops = 0;
        for round in 0..60000u32 {
            if rand() % 2 == 0 {
                // Costs drift upwards, as collapse costs do, with some below the bound.
                let cost = (rand() % 5000 + u64::from(round) / 8) as f64;
                let e = Entry::new(cost, round, 1, (rand() % 5 == 0) as u32);
                if !stale(&e) {
                    reference.push(Reverse(e.key));
                }
                q.push(e);
            } else {
                // What peek shows (when no refill must come first) is what pops.
                let peeked = q.peek().copied();
                let mut first = None;
                let got = loop {
                    let e = q.pop(|e| !stale(e));
                    first.get_or_insert(e);
                    match e {
                        Some(e) if stale(&e) => continue,
                        other => break other.map(|e| e.key),
                    }
                };
                if peeked.is_some() {
                    assert_eq!(first.flatten(), peeked, "pop {pops}");
                }
                assert_eq!(got, reference.pop().map(|r| r.0), "pop {pops}");
                pops += 1;
            }
            if round % 20000 == 19999 {
                let keep = |e: &Entry| !stale(e) && e.a % 7 != 0;
                let all = |q: &Queue| -> Vec<Entry> {
                    q.heap
                        .v
                        .iter()
                        .chain(&q.run)
                        .chain(&q.rest)
                        .copied()
                        .collect()
                };
                let kept = all(&q).iter().filter(|e| keep(e)).count();
                q.retain(keep);
                assert!(all(&q).iter().all(keep));
                assert_eq!(q.len(), kept);
                reference = q
                    .heap
                    .v
                    .iter()
                    .chain(&q.run)
                    .chain(&q.rest)
                    .map(|e| Reverse(e.key))
                    .collect();
            }
        }
        assert!(q.len() >= reference.len());
        assert!(pops > 20000);
        // An empty queue gives nothing, then what is pushed into it; an infinite cost comes last.
        let mut q = Queue::new(Vec::new());
        assert_eq!(q.pop(|_| true), None);
        q.push(Entry::new(f64::INFINITY, 1, 2, 0));
        q.push(Entry::new(0.0, 3, 4, 0));
        assert_eq!(q.pop(|_| true).map(|e| e.a), Some(3));
        assert_eq!(q.pop(|_| true).map(|e| e.a), Some(1));
        assert_eq!(q.pop(|_| true), None);
    }
}
