//! Sloan's profile-reducing ordering (Sloan, 1986; the weights of Kumfert and Pothen, 1997).
//!
//! Vertices are numbered from one end of a pseudo-diameter towards the other; the next vertex
//! is the eligible one of highest priority `w2 * dist(v, end) - w1 * incr(v)`, where `incr` is
//! how much numbering `v` would grow the current front. The priorities are small integers that
//! only grow, so they live in a bucket queue with lazy deletion and a run costs O(m) plus the
//! priority range. Two weight pairs (Sloan's own (2, 1) and
//! the distance-heavy (1, 2)), each from both ends of the pseudo-diameter, are tried and the
//! smallest profile kept, since no one of them wins on every mesh.

use super::cuthill_mckee::{Marks, levels, pseudo_peripheral, with_locality};
use crate::graph::Graph;

/// A bucket priority queue for Sloan's integer priorities, which only grow: O(1) pushes,
/// pops amortised over the range. Stale entries are skipped by the caller; equal priorities
/// come out last in, first out.
struct Buckets {
    offset: i64,
    buckets: Vec<Vec<u32>>,
    top: usize,
}

impl Buckets {
    /// A queue for priorities of at least `lowest`.
    fn new(lowest: i64) -> Self {
        Buckets {
            offset: lowest,
            buckets: Vec::new(),
            top: 0,
        }
    }

    fn push(&mut self, priority: i64, v: u32) {
        let i = (priority - self.offset) as usize;
        if i >= self.buckets.len() {
            self.buckets.resize_with(i + 1, Vec::new);
        }
        self.buckets[i].push(v);
        self.top = self.top.max(i);
    }

    fn pop(&mut self) -> Option<(i64, u32)> {
        loop {
            if let Some(v) = self.buckets.get_mut(self.top).and_then(|b| b.pop()) {
                return Some((self.top as i64 + self.offset, v));
            }
            if self.top == 0 {
                return None;
            }
            self.top -= 1;
        }
    }
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum State {
    Inactive,
    Preactive,
    Active,
    Numbered,
}

/// Sloan's order (new→old) of every component, components by their lowest vertex.
pub fn sloan(g: &Graph) -> Vec<u32> {
    with_locality(g, sloan_in_place)
}

fn sloan_in_place(g: &Graph, id: &[u32]) -> Vec<u32> {
    let mut best: Option<(u64, Vec<u32>)> = None;
    for (w1, w2, swap) in [(2, 1, false), (1, 2, false), (2, 1, true), (1, 2, true)] {
        let order = sloan_from(g, w1, w2, swap, id);
        let profile = crate::graph::bandwidth::ordering_metrics(g, Some(&order), u32::MAX).profile;
        if best.as_ref().is_none_or(|(p, _)| profile < *p) {
            best = Some((profile, order));
        }
    }
    best.map(|(_, o)| o).unwrap_or_default()
}

/// Sloan's order with the weights `w1` (front growth) and `w2` (distance to the end).
pub fn sloan_weighted(g: &Graph, w1: i64, w2: i64) -> Vec<u32> {
    let id: Vec<u32> = (0..g.num_vertices() as u32).collect();
    sloan_from(g, w1, w2, false, &id)
}

/// Sloan's order, numbering each component from the far end of its pseudo-diameter instead
/// when `swap` is set.
fn sloan_from(g: &Graph, w1: i64, w2: i64, swap: bool, id: &[u32]) -> Vec<u32> {
    let n = g.num_vertices();
    let mut marks = Marks::new(n);
    let mut state = vec![State::Inactive; n];
    let mut prio = vec![0i64; n];
    let mut out = Vec::with_capacity(n);
    let max_degree = (0..n).map(|v| g.degree(v)).max().unwrap_or(0) as i64;
    let mut heap = Buckets::new(-w1 * (max_degree + 1));
    for s in 0..n as u32 {
        if state[s as usize] != State::Inactive {
            continue;
        }
        let (start, lv) = pseudo_peripheral(g, s, &mut marks, id);
        let end = *lv
            .last()
            .iter()
            .min_by_key(|&&v| (g.degree(v as usize), id[v as usize]))
            .expect("a level is never empty");
        let (start, end) = if swap { (end, start) } else { (start, end) };
        let dl = levels(g, end, &mut marks);
        for (l, w) in dl.starts.windows(2).enumerate() {
            for &v in &dl.order[w[0]..w[1]] {
                prio[v as usize] = w2 * l as i64 - w1 * (g.degree(v as usize) as i64 + 1);
            }
        }
        state[start as usize] = State::Preactive;
        heap.push(prio[start as usize], start);
        while let Some((p, v)) = heap.pop() {
            let vi = v as usize;
            if state[vi] == State::Numbered || p != prio[vi] {
                continue;
            }
            if state[vi] == State::Preactive {
                for &u in g.neighbours(vi) {
                    let ui = u as usize;
                    if state[ui] == State::Numbered {
                        continue;
                    }
                    prio[ui] += w1;
                    if state[ui] == State::Inactive {
                        state[ui] = State::Preactive;
                    }
                    heap.push(prio[ui], u);
                }
            }
            state[vi] = State::Numbered;
            out.push(v);
            for &u in g.neighbours(vi) {
                let ui = u as usize;
                if state[ui] != State::Preactive {
                    continue;
                }
                state[ui] = State::Active;
                prio[ui] += w1;
                heap.push(prio[ui], u);
                for &x in g.neighbours(ui) {
                    let xi = x as usize;
                    if state[xi] == State::Numbered {
                        continue;
                    }
                    prio[xi] += w1;
                    if state[xi] == State::Inactive {
                        state[xi] = State::Preactive;
                    }
                    heap.push(prio[xi], x);
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::bandwidth::ordering_metrics;
    use crate::graph::{Graph, MeshGraph};

    #[test]
    fn sloan_is_a_permutation_with_a_small_profile() {
        let mut pts = Vec::new();
        let mut s = 11u64;
        for _ in 0..400 {
            pts.push(crate::test_rng::lcg(&mut s));
            pts.push(crate::test_rng::lcg(&mut s));
        }
        let d = crate::delaunay::delaunay(&pts, &Default::default()).unwrap();
        let g = Graph::of_mesh(&d.mesh, MeshGraph::Vertex);
        let order = sloan(&g);
        crate::graph::csr::check_permutation(&order, g.num_vertices()).unwrap();
        let before = ordering_metrics(&g, None, 0).profile;
        let after = ordering_metrics(&g, Some(&order), 0).profile;
        assert!(after * 4 < before, "{before} -> {after}");
    }
}
