//! The weighted graph the partitioners work on, its induced subgraphs, and its coarsening by
//! heavy-edge matching (Karypis and Kumar, 1998).

use crate::graph::Graph;

/// A deterministic generator for the partitioners' random choices (SplitMix64).
#[derive(Debug, Clone)]
pub(crate) struct Rng(u64);

impl Rng {
    pub(crate) fn new(seed: u64) -> Self {
        Rng(seed ^ 0x5DEE_CE66_D1CE_4E5B)
    }

    pub(crate) fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `0..n` (n > 0).
    pub(crate) fn below(&mut self, n: usize) -> usize {
        (((self.next_u64() >> 32) * n as u64) >> 32) as usize
    }

    pub(crate) fn shuffle<T>(&mut self, v: &mut [T]) {
        for i in (1..v.len()).rev() {
            v.swap(i, self.below(i + 1));
        }
    }
}

/// A graph with vertex and edge weights on every entry.
#[derive(Debug, Clone, Default)]
pub(crate) struct WGraph {
    pub(crate) xadj: Vec<u32>,
    pub(crate) adj: Vec<u32>,
    pub(crate) ew: Vec<i64>,
    pub(crate) vw: Vec<i64>,
}

impl WGraph {
    pub(crate) fn from_graph(g: &Graph) -> Self {
        let n = g.num_vertices();
        WGraph {
            xadj: g.xadj().to_vec(),
            adj: g.adjncy().to_vec(),
            ew: (0..g.adjncy().len()).map(|i| g.edge_weight(i)).collect(),
            vw: (0..n).map(|v| g.vertex_weight(v)).collect(),
        }
    }

    #[inline]
    pub(crate) fn n(&self) -> usize {
        self.vw.len()
    }

    #[inline]
    pub(crate) fn range(&self, v: usize) -> std::ops::Range<usize> {
        self.xadj[v] as usize..self.xadj[v + 1] as usize
    }

    pub(crate) fn total_weight(&self) -> i64 {
        self.vw.iter().sum()
    }

    /// The subgraph induced by `verts` (local vertex `i` is `verts[i]`); `local` is scratch of
    /// length `self.n()` filled with `u32::MAX`, and is left so.
    pub(crate) fn induced(&self, verts: &[u32], local: &mut [u32]) -> WGraph {
        for (i, &v) in verts.iter().enumerate() {
            local[v as usize] = i as u32;
        }
        let mut s = WGraph {
            xadj: Vec::with_capacity(verts.len() + 1),
            adj: Vec::new(),
            ew: Vec::new(),
            vw: verts.iter().map(|&v| self.vw[v as usize]).collect(),
        };
        s.xadj.push(0);
        for &v in verts {
            for i in self.range(v as usize) {
                let l = local[self.adj[i] as usize];
                if l != u32::MAX {
                    s.adj.push(l);
                    s.ew.push(self.ew[i]);
                }
            }
            s.xadj.push(s.adj.len() as u32);
        }
        for &v in verts {
            local[v as usize] = u32::MAX;
        }
        s
    }

    /// The graph renumbered in breadth-first order (new→old order returned with it): the
    /// coarsening and refinement passes then walk memory mostly in sequence, which on a badly
    /// numbered input pays for the renumbering several times over.
    pub(crate) fn breadth_first(&self) -> (WGraph, Vec<u32>) {
        let n = self.n();
        let order = crate::graph::csr::breadth_first_order(&self.xadj, &self.adj);
        let mut inv = vec![0u32; n];
        for (i, &v) in order.iter().enumerate() {
            inv[v as usize] = i as u32;
        }
        let mut out = WGraph {
            xadj: Vec::with_capacity(n + 1),
            adj: Vec::with_capacity(self.adj.len()),
            ew: Vec::with_capacity(self.adj.len()),
            vw: order.iter().map(|&v| self.vw[v as usize]).collect(),
        };
        out.xadj.push(0);
        for &v in &order {
            for i in self.range(v as usize) {
                out.adj.push(inv[self.adj[i] as usize]);
                out.ew.push(self.ew[i]);
            }
            out.xadj.push(out.adj.len() as u32);
        }
        (out, order)
    }

    /// See [`crate::graph::csr::spread`].
    pub(crate) fn spread(&self) -> f64 {
        crate::graph::csr::spread(&self.xadj, &self.adj)
    }

    /// The total weight of the edges between different parts.
    pub(crate) fn cut(&self, part: &[u32]) -> i64 {
        let mut c = 0;
        for v in 0..self.n() {
            for i in self.range(v) {
                if part[self.adj[i] as usize] != part[v] {
                    c += self.ew[i];
                }
            }
        }
        c / 2
    }
}

/// One coarsening step: the coarse graph and the map from the finer graph's vertices to it.
pub(crate) struct Level {
    pub(crate) graph: WGraph,
    pub(crate) cmap: Vec<u32>,
}

/// Heavy-edge matching: each vertex, in a randomised order, is matched with its unmatched
/// neighbour across the heaviest edge, unless the pair would outweigh `max_vw` or (given
/// `part`) lie in different parts. Returns the fine→coarse map and the coarse vertex count.
///
/// The visiting order is shuffled only within blocks of consecutive vertices: a global shuffle
/// would make every access a cache miss, while a local one keeps the randomness that stops
/// matchings from lining up the same way at every level.
pub(crate) fn heavy_edge_matching(
    g: &WGraph,
    max_vw: i64,
    rng: &mut Rng,
    part: Option<&[u32]>,
) -> (Vec<u32>, usize) {
    const BLOCK: usize = 4096;
    let n = g.n();
    let mut sorted: Vec<u32> = (0..n as u32).collect();
    for block in sorted.chunks_mut(BLOCK) {
        rng.shuffle(block);
    }
    let mut mate = vec![u32::MAX; n];
    for &v in &sorted {
        let v = v as usize;
        if mate[v] != u32::MAX {
            continue;
        }
        let mut best = u32::MAX;
        let mut best_w = -1;
        for i in g.range(v) {
            let u = g.adj[i] as usize;
            if mate[u] == u32::MAX
                && g.ew[i] > best_w
                && g.vw[u] + g.vw[v] <= max_vw
                && part.is_none_or(|p| p[u] == p[v])
            {
                best = u as u32;
                best_w = g.ew[i];
            }
        }
        if best == u32::MAX {
            mate[v] = v as u32;
        } else {
            mate[v] = best;
            mate[best as usize] = v as u32;
        }
    }
    let mut cmap = vec![u32::MAX; n];
    let mut nc = 0u32;
    for v in 0..n {
        if cmap[v] == u32::MAX {
            cmap[v] = nc;
            cmap[mate[v] as usize] = nc;
            nc += 1;
        }
    }
    (cmap, nc as usize)
}

/// The graph of `g` with the vertices of each coarse vertex merged: weights add, parallel
/// edges merge, edges inside a coarse vertex vanish.
pub(crate) fn contract(g: &WGraph, cmap: &[u32], nc: usize) -> WGraph {
    let n = g.n();
    // The fine vertices of each coarse vertex, in order.
    let mut first = vec![u32::MAX; nc];
    let mut second = vec![u32::MAX; nc];
    for v in 0..n {
        let c = cmap[v] as usize;
        if first[c] == u32::MAX {
            first[c] = v as u32;
        } else {
            second[c] = v as u32;
        }
    }
    let mut out = WGraph {
        xadj: Vec::with_capacity(nc + 1),
        adj: Vec::with_capacity(g.adj.len() / 2),
        ew: Vec::with_capacity(g.adj.len() / 2),
        vw: vec![0; nc],
    };
    out.xadj.push(0);
    let mut slot = vec![u32::MAX; nc];
    for c in 0..nc {
        let start = out.adj.len();
        for v in [first[c], second[c]] {
            if v == u32::MAX {
                continue;
            }
            out.vw[c] += g.vw[v as usize];
            for i in g.range(v as usize) {
                let cu = cmap[g.adj[i] as usize];
                if cu as usize == c {
                    continue;
                }
                let s = slot[cu as usize];
                if s != u32::MAX && s as usize >= start {
                    out.ew[s as usize] += g.ew[i];
                } else {
                    slot[cu as usize] = out.adj.len() as u32;
                    out.adj.push(cu);
                    out.ew.push(g.ew[i]);
                }
            }
        }
        out.xadj.push(out.adj.len() as u32);
    }
    out
}

/// Coarsens `g` until it has at most `target` vertices or matching stops paying (fewer than
/// 5% of the vertices merge). Returns the levels, coarsest last.
pub(crate) fn coarsen(g: &WGraph, target: usize, rng: &mut Rng) -> Vec<Level> {
    coarsen_within(g, target, rng, None).0
}

/// [`coarsen`], matching only inside the parts of `part` when given; returns the levels and
/// each level's partition (the coarse vertices inherit their part).
pub(crate) fn coarsen_within(
    g: &WGraph,
    target: usize,
    rng: &mut Rng,
    part: Option<&[u32]>,
) -> (Vec<Level>, Vec<Vec<u32>>) {
    let mut levels: Vec<Level> = Vec::new();
    let mut parts: Vec<Vec<u32>> = Vec::new();
    let total = g.total_weight();
    let max_vw = (total as f64 * 1.5 / target.max(1) as f64).ceil() as i64;
    loop {
        let cur = levels.last().map_or(g, |l| &l.graph);
        if cur.n() <= target {
            break;
        }
        let cur_part = parts.last().map(|p| p.as_slice()).or(part);
        let (cmap, nc) = heavy_edge_matching(cur, max_vw.max(2), rng, cur_part);
        if nc as f64 > 0.95 * cur.n() as f64 {
            break;
        }
        let graph = contract(cur, &cmap, nc);
        if let Some(p) = cur_part {
            let mut coarse = vec![0u32; nc];
            for (v, &c) in cmap.iter().enumerate() {
                coarse[c as usize] = p[v];
            }
            parts.push(coarse);
        }
        levels.push(Level { graph, cmap });
    }
    (levels, parts)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn contraction_keeps_weights() {
        // A 4-cycle with unit weights, matched in pairs.
        let g = WGraph {
            xadj: vec![0, 2, 4, 6, 8],
            adj: vec![1, 3, 0, 2, 1, 3, 2, 0],
            ew: vec![1; 8],
            vw: vec![1; 4],
        };
        let c = contract(&g, &[0, 0, 1, 1], 2);
        assert_eq!(c.vw, vec![2, 2]);
        assert_eq!(c.adj, vec![1, 0]);
        assert_eq!(c.ew, vec![2, 2]);
        let mut rng = Rng::new(1);
        let (cmap, nc) = heavy_edge_matching(&g, 10, &mut rng, None);
        assert_eq!(nc, 2);
        assert_eq!(contract(&g, &cmap, nc).total_weight(), 4);
    }
}
