//! Multilevel bisection: coarsen, grow a region greedily from several seeds on the coarsest
//! graph, and refine with Fiduccia–Mattheyses at every level on the way back; and recursive
//! bisection into k parts built on any bisector.

use super::wgraph::{Rng, WGraph, coarsen};
use std::collections::BinaryHeap;

/// Seeds tried by the greedy region growing on the coarsest graph.
const GROWING_TRIES: usize = 4;
/// Fiduccia–Mattheyses stops a pass after this many moves without a better cut.
const FM_PATIENCE: usize = 60;
/// Fiduccia–Mattheyses passes per level.
const FM_PASSES: usize = 6;

/// Side weight bounds: side 0 should weigh about `target0`, and neither side more than its
/// `max`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Balance {
    pub(crate) target0: i64,
    pub(crate) total: i64,
    pub(crate) max: [i64; 2],
}

impl Balance {
    /// Side 0 gets `frac` of the weight; each side may exceed its share by `tol` (relative),
    /// and by at least the heaviest vertex so that a feasible split exists.
    pub(crate) fn new(g: &WGraph, frac: f64, tol: f64) -> Self {
        let total = g.total_weight();
        let heaviest = g.vw.iter().copied().max().unwrap_or(1);
        let t0 = (total as f64 * frac).round() as i64;
        let m0 = t0 + ((t0 as f64 * tol).floor() as i64).max(heaviest - 1).max(0);
        let t1 = total - t0;
        let m1 = t1 + ((t1 as f64 * tol).floor() as i64).max(heaviest - 1).max(0);
        Balance {
            target0: t0,
            total,
            max: [m0, m1],
        }
    }

    fn excess(&self, w: [i64; 2]) -> i64 {
        (w[0] - self.max[0]).max(0) + (w[1] - self.max[1]).max(0)
    }
}

/// A bisection of `g`: side (0 or 1) of every vertex.
pub(crate) fn multilevel_bisect(g: &WGraph, bal: Balance, rng: &mut Rng) -> Vec<u8> {
    let levels = coarsen(g, 80, rng);
    let coarsest = levels.last().map_or(g, |l| &l.graph);
    let cb = bal;
    let mut best: Option<(i64, i64, Vec<u8>)> = None;
    for _ in 0..GROWING_TRIES {
        let mut side = grow(coarsest, cb, rng);
        fm_refine(coarsest, &mut side, cb, FM_PASSES);
        let w = side_weights(coarsest, &side);
        let key = (cb.excess(w), cut2(coarsest, &side));
        if best.as_ref().is_none_or(|(e, c, _)| key < (*e, *c)) {
            best = Some((key.0, key.1, side));
        }
    }
    let mut side = best.map(|b| b.2).unwrap_or_default();
    for i in (0..levels.len()).rev() {
        let finer = if i == 0 { g } else { &levels[i - 1].graph };
        let cmap = &levels[i].cmap;
        side = (0..finer.n()).map(|v| side[cmap[v] as usize]).collect();
        fm_refine(finer, &mut side, bal, FM_PASSES);
    }
    if levels.is_empty() && g.n() > 0 && side.is_empty() {
        side = vec![0; g.n()];
    }
    side
}

pub(crate) fn side_weights(g: &WGraph, side: &[u8]) -> [i64; 2] {
    let mut w = [0i64; 2];
    for v in 0..g.n() {
        w[side[v] as usize] += g.vw[v];
    }
    w
}

fn cut2(g: &WGraph, side: &[u8]) -> i64 {
    let mut c = 0;
    for v in 0..g.n() {
        for i in g.range(v) {
            if side[g.adj[i] as usize] != side[v] {
                c += g.ew[i];
            }
        }
    }
    c / 2
}

/// Greedy graph growing: side 0 grows from a random seed, always taking the frontier vertex
/// that adds the least cut, until it reaches its target weight.
fn grow(g: &WGraph, bal: Balance, rng: &mut Rng) -> Vec<u8> {
    let n = g.n();
    let mut side = vec![1u8; n];
    if n == 0 {
        return side;
    }
    let mut w0 = 0i64;
    // gain[v] = (weight to side 0) - (weight to side 1) for a side-1 vertex.
    let mut gain = vec![0i64; n];
    for v in 0..n {
        gain[v] = -g.range(v).map(|i| g.ew[i]).sum::<i64>();
    }
    let mut heap: BinaryHeap<(i64, u32)> = BinaryHeap::new();
    while w0 < bal.target0 {
        let v = loop {
            match heap.pop() {
                Some((gn, v)) if side[v as usize] == 1 && gn == gain[v as usize] => break Some(v),
                Some(_) => continue,
                None => break None,
            }
        };
        // A new seed when the frontier is empty: the graph may be disconnected.
        let v = match v {
            Some(v) => v as usize,
            None => {
                let rest: Vec<usize> = (0..n).filter(|&v| side[v] == 1).collect();
                if rest.is_empty() {
                    break;
                }
                rest[rng.below(rest.len())]
            }
        };
        if w0 + g.vw[v] > bal.max[0] && w0 > 0 {
            // Too heavy to take whole; leave it and look for lighter frontier vertices.
            side[v] = 2;
            continue;
        }
        side[v] = 0;
        w0 += g.vw[v];
        for i in g.range(v) {
            let u = g.adj[i] as usize;
            if side[u] == 1 {
                gain[u] += 2 * g.ew[i];
                heap.push((gain[u], u as u32));
            }
        }
    }
    for s in &mut side {
        if *s == 2 {
            *s = 1;
        }
    }
    side
}

/// Fiduccia–Mattheyses refinement of a bisection: moves of best gain, each vertex once per
/// pass, then the best prefix of the pass is kept (fewest weight above the bounds first, then
/// smallest cut).
pub(crate) fn fm_refine(g: &WGraph, side: &mut [u8], bal: Balance, passes: usize) {
    let n = g.n();
    if n < 2 {
        return;
    }
    let mut gain = vec![0i64; n];
    let mut moved = vec![false; n];
    for _ in 0..passes {
        let mut w = side_weights(g, side);
        let mut cut = 0i64;
        let mut heaps: [BinaryHeap<(i64, u32)>; 2] = [BinaryHeap::new(), BinaryHeap::new()];
        for v in 0..n {
            let (mut internal, mut external) = (0, 0);
            for i in g.range(v) {
                if side[g.adj[i] as usize] == side[v] {
                    internal += g.ew[i];
                } else {
                    external += g.ew[i];
                }
            }
            gain[v] = external - internal;
            cut += external;
            if external > 0 || w[side[v] as usize] > bal.max[side[v] as usize] {
                heaps[side[v] as usize].push((gain[v], v as u32));
            }
        }
        cut /= 2;
        moved.fill(false);
        let start = (bal.excess(w), cut);
        let mut best = start;
        let mut best_len = 0usize;
        let mut log: Vec<u32> = Vec::new();
        let mut since_best = 0;
        loop {
            // The side to move from: the one over its bound, else the better top gain among
            // moves that keep the other side within its bound.
            let mut top = [None, None];
            for s in 0..2 {
                while let Some(&(gn, v)) = heaps[s].peek() {
                    let vi = v as usize;
                    if moved[vi] || side[vi] as usize != s || gn != gain[vi] {
                        heaps[s].pop();
                        continue;
                    }
                    top[s] = Some((gn, v));
                    break;
                }
            }
            let over = [w[0] > bal.max[0], w[1] > bal.max[1]];
            let feasible = |s: usize, v: u32| w[1 - s] + g.vw[v as usize] <= bal.max[1 - s];
            let from = if over[0] && top[0].is_some() {
                0
            } else if over[1] && top[1].is_some() {
                1
            } else {
                match (top[0], top[1]) {
                    (Some((g0, v0)), Some((g1, v1))) => {
                        match (feasible(0, v0), feasible(1, v1)) {
                            (true, true) => {
                                if g0 > g1
                                    || (g0 == g1
                                        && w[0] - bal.target0 > w[1] - (bal.total - bal.target0))
                                {
                                    0
                                } else {
                                    1
                                }
                            }
                            (true, false) => 0,
                            (false, true) => 1,
                            (false, false) => {
                                // Both tops are blocked; drop them for this pass.
                                heaps[0].pop();
                                heaps[1].pop();
                                continue;
                            }
                        }
                    }
                    (Some((_, v0)), None) => {
                        if feasible(0, v0) {
                            0
                        } else {
                            heaps[0].pop();
                            continue;
                        }
                    }
                    (None, Some((_, v1))) => {
                        if feasible(1, v1) {
                            1
                        } else {
                            heaps[1].pop();
                            continue;
                        }
                    }
                    (None, None) => break,
                }
            };
            let Some((gn, v)) = heaps[from].pop() else {
                break;
            };
            let vi = v as usize;
            moved[vi] = true;
            side[vi] = 1 - from as u8;
            w[from] -= g.vw[vi];
            w[1 - from] += g.vw[vi];
            cut -= gn;
            gain[vi] = -gn;
            log.push(v);
            for i in g.range(vi) {
                let u = g.adj[i] as usize;
                if side[u] == side[vi] {
                    gain[u] -= 2 * g.ew[i];
                } else {
                    gain[u] += 2 * g.ew[i];
                }
                if !moved[u] {
                    heaps[side[u] as usize].push((gain[u], u as u32));
                }
            }
            let here = (bal.excess(w), cut);
            if here < best {
                best = here;
                best_len = log.len();
                since_best = 0;
            } else {
                since_best += 1;
                if since_best > FM_PATIENCE {
                    break;
                }
            }
        }
        for &v in &log[best_len..] {
            side[v as usize] ^= 1;
        }
        if best >= start {
            break;
        }
    }
}

/// A bisector: the induced subgraph, its vertices' numbers in the whole graph, the weight
/// fraction of side 0 and the tolerance; returns the side of every vertex.
pub(crate) type Bisector<'a> = dyn FnMut(&WGraph, &[u32], f64, f64) -> Vec<u8> + 'a;

/// Recursive bisection into `k` parts: each step splits its vertex set in the ratio of the
/// parts on each side, with the tolerance spread over the levels so that the whole stays
/// within `tol`. `bisect` gets the induced subgraph, the weight fraction of side 0 and the
/// per-level tolerance, and returns the sides.
pub(crate) fn recursive_bisection(
    g: &WGraph,
    k: usize,
    tol: f64,
    bisect: &mut Bisector<'_>,
) -> Vec<u32> {
    let n = g.n();
    let mut part = vec![0u32; n];
    let depth = (k as f64).log2().ceil().max(1.0);
    let level_tol = (1.0 + tol).powf(1.0 / depth) - 1.0;
    let mut local = vec![u32::MAX; n];
    let mut stack: Vec<(Vec<u32>, u32, usize)> = vec![((0..n as u32).collect(), 0, k)];
    while let Some((verts, first, parts)) = stack.pop() {
        if parts == 1 || verts.is_empty() {
            for &v in &verts {
                part[v as usize] = first;
            }
            continue;
        }
        let k0 = parts / 2;
        let sub = g.induced(&verts, &mut local);
        let side = bisect(&sub, &verts, k0 as f64 / parts as f64, level_tol);
        let (mut a, mut b) = (Vec::new(), Vec::new());
        for (i, &v) in verts.iter().enumerate() {
            if side[i] == 0 {
                a.push(v);
            } else {
                b.push(v);
            }
        }
        stack.push((a, first, k0));
        stack.push((b, first + k0 as u32, parts - k0));
    }
    part
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(w: usize, h: usize) -> WGraph {
        let mut g = WGraph::default();
        g.xadj.push(0);
        for j in 0..h {
            for i in 0..w {
                let mut push = |a: usize, b: usize| {
                    g.adj.push((b * w + a) as u32);
                    g.ew.push(1);
                };
                if i > 0 {
                    push(i - 1, j);
                }
                if i + 1 < w {
                    push(i + 1, j);
                }
                if j > 0 {
                    push(i, j - 1);
                }
                if j + 1 < h {
                    push(i, j + 1);
                }
                g.xadj.push(g.adj.len() as u32);
                g.vw.push(1);
            }
        }
        g
    }

    #[test]
    fn grid_bisection_cuts_the_short_way() {
        // The best cut of a 40 x 20 grid is the 20 edges across its middle; grids are full of
        // ties, so look at several seeds.
        let g = grid(40, 20);
        let bal = Balance::new(&g, 0.5, 0.03);
        let mut cuts = Vec::new();
        for seed in 1..=5 {
            let side = multilevel_bisect(&g, bal, &mut Rng::new(seed));
            let w = side_weights(&g, &side);
            assert!(w[0] <= bal.max[0] && w[1] <= bal.max[1], "{w:?}");
            cuts.push(cut2(&g, &side));
        }
        cuts.sort_unstable();
        assert!(cuts[0] <= 21 && cuts[4] <= 30, "{cuts:?}");
    }
}
