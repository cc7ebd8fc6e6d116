//! Multilevel k-way partitioning (Karypis and Kumar, 1998): coarsen by heavy-edge matching to
//! a few dozen vertices per part, split the coarsest graph by recursive multilevel bisection,
//! then project back level by level, refining at each with a greedy boundary k-way pass
//! (Kernighan–Lin moves of positive gain, balance kept) and Fiduccia–Mattheyses passes, and
//! rebalancing where a level's heavier vertices left a part over its bound; then one more
//! V-cycle that coarsens within the parts and refines again.

use super::bisect::{Balance, multilevel_bisect, recursive_bisection};
use super::wgraph::{Rng, WGraph, coarsen, coarsen_within};
use std::collections::BinaryHeap;

/// Initial partitions tried on the coarsest graph.
const INITIAL_TRIES: usize = 4;
/// Refinement passes per level.
const PASSES: usize = 10;

/// The bound on a part's weight: (1 + tol) times the average, and never below the average
/// rounded up.
pub(crate) fn part_bound(total: i64, k: usize, tol: f64) -> i64 {
    let avg = total as f64 / k as f64;
    ((avg * (1.0 + tol)).floor() as i64).max(avg.ceil() as i64)
}

/// A k-way partition of `g`, deterministic for `seed`.
pub(crate) fn multilevel_kway(g: &WGraph, k: usize, tol: f64, seed: u64) -> Vec<u32> {
    let n = g.n();
    if k <= 1 || n == 0 {
        return vec![0; n];
    }
    if n > 50_000 && g.spread() > 0.01 {
        let (local, order) = g.breadth_first();
        let p = multilevel_kway(&local, k, tol, seed);
        let mut part = vec![0u32; n];
        for (i, &v) in order.iter().enumerate() {
            part[v as usize] = p[i];
        }
        return part;
    }
    let mut rng = Rng::new(seed);
    let log2k = (k as f64).log2().max(1.0);
    let target = ((n as f64 / (20.0 * log2k)) as usize).max(30 * k);
    let levels = coarsen(g, target, &mut rng);
    let coarsest = levels.last().map_or(g, |l| &l.graph);
    let bound = part_bound(g.total_weight(), k, tol);
    // The coarsest graph is small: several initial partitions cost little, and the best one's
    // cut carries through the levels.
    let mut best: Option<(i64, Vec<u32>)> = None;
    for _ in 0..INITIAL_TRIES {
        let mut p = recursive_bisection(coarsest, k, tol, &mut |sub, _, frac, level_tol| {
            multilevel_bisect(sub, Balance::new(sub, frac, level_tol), &mut rng)
        });
        refine(coarsest, &mut p, k, bound, &mut rng);
        fm(coarsest, &mut p, k, bound, &mut rng);
        let cut = coarsest.cut(&p);
        if best.as_ref().is_none_or(|(c, _)| cut < *c) {
            best = Some((cut, p));
        }
    }
    let mut part = best.map(|b| b.1).unwrap_or_default();
    for i in (0..levels.len()).rev() {
        let finer = if i == 0 { g } else { &levels[i - 1].graph };
        let cmap = &levels[i].cmap;
        part = (0..finer.n()).map(|v| part[cmap[v] as usize]).collect();
        refine(finer, &mut part, k, bound, &mut rng);
        fm(finer, &mut part, k, bound, &mut rng);
    }
    // A second V-cycle: coarsen again without merging across parts, so the coarse graphs
    // carry the partition, and refine on the way down; moves of whole clusters at the coarse
    // levels find cuts that single-vertex moves at the fine level cannot reach.
    let (levels, parts) = coarsen_within(g, target, &mut rng, Some(&part));
    if let Some(mut p) = parts.last().cloned() {
        let coarsest = &levels[levels.len() - 1].graph;
        refine(coarsest, &mut p, k, bound, &mut rng);
        fm(coarsest, &mut p, k, bound, &mut rng);
        for i in (0..levels.len()).rev() {
            let finer = if i == 0 { g } else { &levels[i - 1].graph };
            let cmap = &levels[i].cmap;
            p = (0..finer.n()).map(|v| p[cmap[v] as usize]).collect();
            refine(finer, &mut p, k, bound, &mut rng);
            fm(finer, &mut p, k, bound, &mut rng);
        }
        if g.cut(&p) <= g.cut(&part) {
            part = p;
        }
    }
    part
}

/// Per-vertex connectivity to the parts, gathered without clearing a k-sized array each time.
/// `touched[0]` is the vertex's own part, the rest the other parts it is adjacent to.
pub(crate) struct Connectivity {
    pub(crate) weight: Vec<i64>,
    present: Vec<bool>,
    pub(crate) touched: Vec<u32>,
}

impl Connectivity {
    pub(crate) fn new(k: usize) -> Self {
        Connectivity {
            weight: vec![0; k],
            present: vec![false; k],
            touched: Vec::new(),
        }
    }

    pub(crate) fn gather(&mut self, g: &WGraph, part: &[u32], v: usize) {
        for &p in &self.touched {
            self.weight[p as usize] = 0;
            self.present[p as usize] = false;
        }
        self.touched.clear();
        self.touched.push(part[v]);
        self.present[part[v] as usize] = true;
        for i in g.range(v) {
            let p = part[g.adj[i] as usize] as usize;
            if !self.present[p] {
                self.present[p] = true;
                self.touched.push(p as u32);
            }
            self.weight[p] += g.ew[i];
        }
    }
}

/// Greedy k-way refinement with balance: the `bound` on every part's weight is restored first
/// when it is exceeded, and no move breaks it.
pub(crate) fn refine(g: &WGraph, part: &mut [u32], k: usize, bound: i64, rng: &mut Rng) {
    let n = g.n();
    let mut pw = vec![0i64; k];
    let mut count = vec![0usize; k];
    for v in 0..n {
        pw[part[v] as usize] += g.vw[v];
        count[part[v] as usize] += 1;
    }
    let mut conn = Connectivity::new(k);
    let mut boundary: Vec<u32> = Vec::new();
    for _ in 0..PASSES {
        rebalance(g, part, &mut pw, &mut count, bound, &mut conn);
        boundary.clear();
        for v in 0..n {
            if g.range(v).any(|i| part[g.adj[i] as usize] != part[v]) {
                boundary.push(v as u32);
            }
        }
        rng.shuffle(&mut boundary);
        let mut moves = 0;
        for &v in &boundary {
            let v = v as usize;
            let p = part[v] as usize;
            if count[p] == 1 {
                continue;
            }
            conn.gather(g, part, v);
            let internal = conn.weight[p];
            let mut best: Option<(i64, i64, usize)> = None;
            for &q in &conn.touched[1..] {
                let q = q as usize;
                if pw[q] + g.vw[v] > bound {
                    continue;
                }
                let key = (conn.weight[q], -pw[q]);
                if best.is_none_or(|(c, w, _)| key > (c, w)) {
                    best = Some((key.0, key.1, q));
                }
            }
            let Some((c, _, q)) = best else { continue };
            let gain = c - internal;
            if gain > 0 || (gain == 0 && pw[q] + g.vw[v] < pw[p]) {
                part[v] = q as u32;
                pw[p] -= g.vw[v];
                pw[q] += g.vw[v];
                count[p] -= 1;
                count[q] += 1;
                moves += 1;
            }
        }
        if moves == 0 {
            break;
        }
    }
    rebalance(g, part, &mut pw, &mut count, bound, &mut conn);
}

/// Fiduccia–Mattheyses passes over more than two parts: boundary vertices move by their best
/// gain first, negative gains included, each vertex once per pass, and the pass is rolled back
/// to its best cut. This climbs out of the local minima where the greedy pass stops.
pub(crate) fn fm(g: &WGraph, part: &mut [u32], k: usize, bound: i64, rng: &mut Rng) {
    const PASSES: usize = 3;
    let n = g.n();
    let patience = (n / 100).clamp(50, 400);
    let mut pw = vec![0i64; k];
    let mut count = vec![0usize; k];
    for v in 0..n {
        pw[part[v] as usize] += g.vw[v];
        count[part[v] as usize] += 1;
    }
    let mut conn = Connectivity::new(k);
    let mut moved = vec![false; n];
    let mut heap: BinaryHeap<(i64, u32, u32)> = BinaryHeap::new();
    // The best feasible move of v: (gain, target part).
    let best_move = |conn: &mut Connectivity, part: &[u32], pw: &[i64], v: usize| {
        conn.gather(g, part, v);
        let p = part[v] as usize;
        let mut best: Option<(i64, usize)> = None;
        for &q in &conn.touched[1..] {
            let q = q as usize;
            if pw[q] + g.vw[v] > bound {
                continue;
            }
            let gain = conn.weight[q] - conn.weight[p];
            if best.is_none_or(|(bg, bq)| (gain, -pw[q]) > (bg, -pw[bq])) {
                best = Some((gain, q));
            }
        }
        best
    };
    for _ in 0..PASSES {
        heap.clear();
        moved.fill(false);
        for v in 0..n {
            if g.range(v).any(|i| part[g.adj[i] as usize] != part[v]) {
                if let Some((gain, _)) = best_move(&mut conn, part, &pw, v) {
                    heap.push((gain, (rng.next_u64() >> 40) as u32, v as u32));
                }
            }
        }
        let mut log: Vec<(u32, u32)> = Vec::new();
        let (mut delta, mut best_delta, mut best_len, mut since) = (0i64, 0i64, 0usize, 0usize);
        while let Some((gain, _, v)) = heap.pop() {
            let vi = v as usize;
            if moved[vi] {
                continue;
            }
            let p = part[vi] as usize;
            if count[p] == 1 {
                continue;
            }
            let Some((now, q)) = best_move(&mut conn, part, &pw, vi) else {
                continue;
            };
            if now != gain {
                heap.push((now, (rng.next_u64() >> 40) as u32, v));
                continue;
            }
            moved[vi] = true;
            part[vi] = q as u32;
            pw[p] -= g.vw[vi];
            pw[q] += g.vw[vi];
            count[p] -= 1;
            count[q] += 1;
            log.push((v, p as u32));
            delta -= gain;
            if delta < best_delta {
                best_delta = delta;
                best_len = log.len();
                since = 0;
            } else {
                since += 1;
                if since > patience {
                    break;
                }
            }
            for i in g.range(vi) {
                let u = g.adj[i] as usize;
                if !moved[u] {
                    if let Some((gu, _)) = best_move(&mut conn, part, &pw, u) {
                        heap.push((gu, (rng.next_u64() >> 40) as u32, u as u32));
                    }
                }
            }
        }
        for &(v, from) in log[best_len..].iter().rev() {
            let vi = v as usize;
            let q = part[vi] as usize;
            part[vi] = from;
            pw[q] -= g.vw[vi];
            pw[from as usize] += g.vw[vi];
            count[q] -= 1;
            count[from as usize] += 1;
        }
        if best_delta == 0 {
            break;
        }
    }
}

/// Moves vertices out of parts heavier than `bound`: boundary vertices to the adjacent part
/// that loses the least cut first, any vertex to the lightest part when no boundary move fits.
fn rebalance(
    g: &WGraph,
    part: &mut [u32],
    pw: &mut [i64],
    count: &mut [usize],
    bound: i64,
    conn: &mut Connectivity,
) {
    let n = g.n();
    for _round in 0..4 {
        if pw.iter().all(|&w| w <= bound) {
            return;
        }
        let mut cands: Vec<(i64, u32, u32)> = Vec::new();
        for v in 0..n {
            let p = part[v] as usize;
            if pw[p] <= bound {
                continue;
            }
            conn.gather(g, part, v);
            for &q in &conn.touched[1..] {
                cands.push((conn.weight[q as usize] - conn.weight[p], v as u32, q));
            }
        }
        cands.sort_unstable_by(|a, b| b.cmp(a));
        let mut moved_any = false;
        for (_, v, q) in cands {
            let (v, q) = (v as usize, q as usize);
            let p = part[v] as usize;
            if p == q || pw[p] <= bound || pw[q] + g.vw[v] > bound || count[p] == 1 {
                continue;
            }
            part[v] = q as u32;
            pw[p] -= g.vw[v];
            pw[q] += g.vw[v];
            count[p] -= 1;
            count[q] += 1;
            moved_any = true;
        }
        if !moved_any {
            break;
        }
    }
    // Whatever is still over its bound gives vertices to the lightest parts.
    for v in 0..n {
        let p = part[v] as usize;
        if pw[p] <= bound || count[p] == 1 {
            continue;
        }
        let q = (0..pw.len()).min_by_key(|&q| pw[q]).unwrap_or(p);
        if q != p && pw[q] + g.vw[v] <= bound {
            part[v] = q as u32;
            pw[p] -= g.vw[v];
            pw[q] += g.vw[v];
            count[p] -= 1;
            count[q] += 1;
        }
    }
}
