//! Cuthill–McKee ordering from pseudo-peripheral vertices (George and Liu, 1979).
//!
//! Each connected component is numbered by a breadth-first search that visits the neighbours
//! of every vertex by increasing degree. The root is found by George and Liu's iteration
//! (restart from a vertex of least degree in the last level while the eccentricity grows);
//! both ends of the pseudo-diameter it finds, and the least-degree vertices of the last level,
//! are tried as roots, and the one giving the narrowest band is kept. The extra searches cost
//! a few linear passes and are what makes the band no wider than the usual single-root codes.

use crate::graph::Graph;

/// Roots tried from the last level of the pseudo-peripheral root's level structure, by
/// increasing degree.
const LAST_LEVEL_ROOTS: usize = 6;

/// Marks that are reset in O(1) by moving to a new epoch.
pub(crate) struct Marks {
    stamp: Vec<u32>,
    epoch: u32,
}

impl Marks {
    pub(crate) fn new(n: usize) -> Self {
        Marks {
            stamp: vec![0; n],
            epoch: 0,
        }
    }

    pub(crate) fn clear(&mut self) {
        self.epoch = self.epoch.wrapping_add(1);
        if self.epoch == 0 {
            self.stamp.fill(0);
            self.epoch = 1;
        }
    }

    #[inline]
    pub(crate) fn set(&mut self, v: u32) -> bool {
        let s = &mut self.stamp[v as usize];
        if *s == self.epoch {
            false
        } else {
            *s = self.epoch;
            true
        }
    }

    #[inline]
    #[allow(dead_code)]
    pub(crate) fn is_set(&self, v: u32) -> bool {
        self.stamp[v as usize] == self.epoch
    }
}

/// A breadth-first level structure: `order` by levels, level `l` is
/// `order[starts[l]..starts[l + 1]]`.
pub(crate) struct Levels {
    pub(crate) order: Vec<u32>,
    pub(crate) starts: Vec<usize>,
}

impl Levels {
    pub(crate) fn last(&self) -> &[u32] {
        let l = self.starts.len() - 2;
        &self.order[self.starts[l]..self.starts[l + 1]]
    }

    pub(crate) fn eccentricity(&self) -> usize {
        self.starts.len() - 2
    }
}

/// The level structure rooted at `root` within its component.
pub(crate) fn levels(g: &Graph, root: u32, marks: &mut Marks) -> Levels {
    marks.clear();
    marks.set(root);
    let mut order = vec![root];
    let mut starts = vec![0, 1];
    let mut head = 0;
    while head < order.len() {
        let end = order.len();
        while head < end {
            let v = order[head] as usize;
            head += 1;
            for &u in g.neighbours(v) {
                if marks.set(u) {
                    order.push(u);
                }
            }
        }
        if order.len() > end {
            starts.push(order.len());
        }
    }
    Levels { order, starts }
}

fn least_degree(g: &Graph, vs: &[u32]) -> u32 {
    *vs.iter()
        .min_by_key(|&&v| (g.degree(v as usize), v))
        .expect("a level is never empty")
}

/// The first vertex of least degree in `vs`'s own order.
fn first_least_degree(g: &Graph, vs: &[u32]) -> u32 {
    let mut best = vs[0];
    for &v in vs {
        if g.degree(v as usize) < g.degree(best as usize) {
            best = v;
        }
    }
    best
}

/// A pseudo-peripheral vertex of `start`'s component and the far end of its pseudo-diameter,
/// with the far end's level structure's last level.
pub(crate) fn pseudo_peripheral(g: &Graph, start: u32, marks: &mut Marks) -> (u32, Levels) {
    pseudo_peripheral_by(g, start, marks, least_degree)
}

fn pseudo_peripheral_by(
    g: &Graph,
    start: u32,
    marks: &mut Marks,
    pick: fn(&Graph, &[u32]) -> u32,
) -> (u32, Levels) {
    let mut root = start;
    let mut lv = levels(g, root, marks);
    loop {
        let x = pick(g, lv.last());
        let lx = levels(g, x, marks);
        if lx.eccentricity() > lv.eccentricity() {
            root = x;
            lv = lx;
        } else {
            return (root, lv);
        }
    }
}

/// Cuthill–McKee numbering of `root`'s component, appended to `out`; returns its bandwidth.
/// `pos` receives each numbered vertex's position in `out`.
fn number_component(
    g: &Graph,
    root: u32,
    marks: &mut Marks,
    pos: &mut [u32],
    out: &mut Vec<u32>,
) -> u32 {
    let base = out.len();
    marks.clear();
    marks.set(root);
    out.push(root);
    let mut head = base;
    let mut fresh: Vec<u32> = Vec::new();
    while head < out.len() {
        let v = out[head] as usize;
        head += 1;
        fresh.clear();
        for &u in g.neighbours(v) {
            if marks.set(u) {
                fresh.push(u);
            }
        }
        fresh.sort_unstable_by_key(|&u| (g.degree(u as usize), u));
        out.extend_from_slice(&fresh);
    }
    for (i, &v) in out[base..].iter().enumerate() {
        pos[v as usize] = (base + i) as u32;
    }
    let mut band = 0;
    for &v in &out[base..] {
        let pv = pos[v as usize];
        for &u in g.neighbours(v as usize) {
            band = band.max(pv.abs_diff(pos[u as usize]));
        }
    }
    band
}

/// The Cuthill–McKee order of every component (new→old), components by their lowest vertex.
pub fn cuthill_mckee(g: &Graph) -> Vec<u32> {
    let n = g.num_vertices();
    let mut marks = Marks::new(n);
    let mut done = vec![false; n];
    let mut pos = vec![0u32; n];
    let mut out = Vec::with_capacity(n);
    let mut trial = Vec::new();
    for s in 0..n as u32 {
        if done[s as usize] {
            continue;
        }
        let (root, lv) = pseudo_peripheral(g, s, &mut marks);
        let mut candidates = vec![root];
        let mut last: Vec<u32> = lv.last().to_vec();
        last.sort_unstable_by_key(|&v| (g.degree(v as usize), v));
        candidates.extend(last.iter().take(LAST_LEVEL_ROOTS));
        // And the component's vertex of least degree, where the common single-root codes
        // start.
        candidates.push(least_degree(g, &lv.order));
        // And the roots the same iteration reaches when ties in degree go to the first
        // vertex of the level, from this start and from the least-degree vertex.
        let least = least_degree(g, &lv.order);
        for from in [s, least] {
            candidates.push(pseudo_peripheral_by(g, from, &mut marks, first_least_degree).0);
        }
        candidates.sort_unstable();
        candidates.dedup();
        let base = out.len();
        let mut best: Option<(u32, Vec<u32>)> = None;
        for &c in &candidates {
            trial.clear();
            let band = number_component(g, c, &mut marks, &mut pos, &mut trial);
            if best.as_ref().is_none_or(|(b, _)| band < *b) {
                best = Some((band, trial.clone()));
            }
        }
        let (_, order) = best.expect("at least one candidate");
        for &v in &order {
            done[v as usize] = true;
        }
        out.extend_from_slice(&order);
        debug_assert!(out.len() > base);
    }
    out
}

/// The reverse Cuthill–McKee order (new→old): the Cuthill–McKee order backwards, which keeps
/// the band and never enlarges the profile.
pub fn reverse_cuthill_mckee(g: &Graph) -> Vec<u32> {
    let mut p = cuthill_mckee(g);
    p.reverse();
    p
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::bandwidth;

    fn grid(w: usize, h: usize) -> Graph {
        let id = |i: usize, j: usize| (j * w + i) as u32;
        let mut xadj = vec![0u32];
        let mut adj = Vec::new();
        for j in 0..h {
            for i in 0..w {
                if i > 0 {
                    adj.push(id(i - 1, j));
                }
                if i + 1 < w {
                    adj.push(id(i + 1, j));
                }
                if j > 0 {
                    adj.push(id(i, j - 1));
                }
                if j + 1 < h {
                    adj.push(id(i, j + 1));
                }
                xadj.push(adj.len() as u32);
            }
        }
        Graph::new(xadj, adj, None, None).unwrap()
    }

    #[test]
    fn grid_band_is_its_width() {
        // Scramble a 30 x 7 grid; RCM must find the band of the short side.
        let g = grid(30, 7);
        let mut perm: Vec<u32> = (0..210).collect();
        let mut s = 5u64;
        for i in (1..perm.len()).rev() {
            let j = (crate::test_rng::lcg(&mut s) * (i + 1) as f64) as usize;
            perm.swap(i, j);
        }
        let shuffled = g.permuted(&perm);
        let rcm = reverse_cuthill_mckee(&shuffled);
        crate::graph::csr::check_permutation(&rcm, 210).unwrap();
        assert!(
            bandwidth(&shuffled, Some(&rcm)) <= 7,
            "{}",
            bandwidth(&shuffled, Some(&rcm))
        );
        assert!(bandwidth(&shuffled, None) > 50);
    }

    #[test]
    fn components_and_isolated_vertices() {
        // Two edges and an isolated vertex.
        let g = Graph::new(vec![0, 1, 2, 2, 3, 4], vec![1, 0, 4, 3], None, None).unwrap();
        let p = cuthill_mckee(&g);
        crate::graph::csr::check_permutation(&p, 5).unwrap();
        assert_eq!(bandwidth(&g, Some(&p)), 1);
    }
}
