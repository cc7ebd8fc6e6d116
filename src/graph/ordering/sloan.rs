//! Sloan's profile-reducing ordering (Sloan, 1986; the weights of Kumfert and Pothen, 1997).
//!
//! Vertices are numbered from one end of a pseudo-diameter towards the other; the next vertex
//! is the eligible one of highest priority `w2 * dist(v, end) - w1 * incr(v)`, where `incr` is
//! how much numbering `v` would grow the current front. The priorities live in a binary heap
//! with lazy deletion, so a run costs O(m log n). Two weight pairs are tried (Sloan's own
//! (2, 1) and the distance-heavy (1, 2)) and the smaller profile kept, since neither wins on
//! every mesh.

use super::cuthill_mckee::{Marks, levels, pseudo_peripheral};
use crate::graph::Graph;
use std::collections::BinaryHeap;

#[derive(Clone, Copy, PartialEq, Eq)]
enum State {
    Inactive,
    Preactive,
    Active,
    Numbered,
}

/// Sloan's order (new→old) of every component, components by their lowest vertex.
pub fn sloan(g: &Graph) -> Vec<u32> {
    let mut best: Option<(u64, Vec<u32>)> = None;
    for (w1, w2) in [(2, 1), (1, 2)] {
        let order = sloan_weighted(g, w1, w2);
        let profile = crate::graph::bandwidth::ordering_metrics(g, Some(&order), u32::MAX).profile;
        if best.as_ref().is_none_or(|(p, _)| profile < *p) {
            best = Some((profile, order));
        }
    }
    best.map(|(_, o)| o).unwrap_or_default()
}

/// Sloan's order with the weights `w1` (front growth) and `w2` (distance to the end).
pub fn sloan_weighted(g: &Graph, w1: i64, w2: i64) -> Vec<u32> {
    let n = g.num_vertices();
    let mut marks = Marks::new(n);
    let mut state = vec![State::Inactive; n];
    let mut prio = vec![0i64; n];
    let mut out = Vec::with_capacity(n);
    let mut heap: BinaryHeap<(i64, std::cmp::Reverse<u32>)> = BinaryHeap::new();
    for s in 0..n as u32 {
        if state[s as usize] != State::Inactive {
            continue;
        }
        let (start, lv) = pseudo_peripheral(g, s, &mut marks);
        let end = *lv
            .last()
            .iter()
            .min_by_key(|&&v| (g.degree(v as usize), v))
            .expect("a level is never empty");
        let dl = levels(g, end, &mut marks);
        for (l, w) in dl.starts.windows(2).enumerate() {
            for &v in &dl.order[w[0]..w[1]] {
                prio[v as usize] = w2 * l as i64 - w1 * (g.degree(v as usize) as i64 + 1);
            }
        }
        state[start as usize] = State::Preactive;
        heap.clear();
        heap.push((prio[start as usize], std::cmp::Reverse(start)));
        while let Some((p, std::cmp::Reverse(v))) = heap.pop() {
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
                    heap.push((prio[ui], std::cmp::Reverse(u)));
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
                heap.push((prio[ui], std::cmp::Reverse(u)));
                for &x in g.neighbours(ui) {
                    let xi = x as usize;
                    if state[xi] == State::Numbered {
                        continue;
                    }
                    prio[xi] += w1;
                    if state[xi] == State::Inactive {
                        state[xi] = State::Preactive;
                    }
                    heap.push((prio[xi], std::cmp::Reverse(x)));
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
