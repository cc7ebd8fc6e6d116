//! Proper edge colourings: Misra and Gries's constructive proof of Vizing's theorem gives at
//! most Δ + 1 colours; Kempe-chain recolouring then tries to empty the last colour, which
//! gives the optimal Δ on the graphs that allow it in practice (all bipartite graphs, and the
//! communication graphs of mesh partitions).

const NONE: u32 = u32::MAX;

/// A proper colouring of the edges of a simple graph on `n` vertices: `colour[e]` in
/// `0..num_colours`, no two edges at a vertex share one.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct EdgeColouring {
    /// The colour of each edge.
    pub colour: Vec<u32>,
    /// The number of colours used: the maximum degree Δ, or Δ + 1.
    pub num_colours: u32,
    /// The maximum degree Δ.
    pub max_degree: u32,
}

struct State<'a> {
    edges: &'a [(u32, u32)],
    colours: usize,
    /// at[v * colours + c]: the edge of colour c at v, or NONE.
    at: Vec<u32>,
    colour: Vec<u32>,
}

impl State<'_> {
    fn other(&self, e: u32, v: u32) -> u32 {
        let (a, b) = self.edges[e as usize];
        if a == v { b } else { a }
    }

    fn edge_at(&self, v: u32, c: u32) -> u32 {
        self.at[v as usize * self.colours + c as usize]
    }

    fn is_free(&self, v: u32, c: u32) -> bool {
        self.edge_at(v, c) == NONE
    }

    fn free(&self, v: u32, limit: u32) -> Option<u32> {
        (0..limit).find(|&c| self.is_free(v, c))
    }

    fn set(&mut self, e: u32, c: u32) {
        let (a, b) = self.edges[e as usize];
        let old = self.colour[e as usize];
        if old != NONE {
            self.at[a as usize * self.colours + old as usize] = NONE;
            self.at[b as usize * self.colours + old as usize] = NONE;
        }
        self.colour[e as usize] = c;
        if c != NONE {
            self.at[a as usize * self.colours + c as usize] = e;
            self.at[b as usize * self.colours + c as usize] = e;
        }
    }

    /// The edges of the path from `v` whose colours alternate c, d, c, ... (starting with c).
    fn kempe_path(&self, v: u32, c: u32, d: u32) -> Vec<u32> {
        let mut path = Vec::new();
        let (mut x, mut want) = (v, c);
        loop {
            let e = self.edge_at(x, want);
            if e == NONE || path.contains(&e) {
                return path;
            }
            path.push(e);
            x = self.other(e, x);
            want = if want == c { d } else { c };
        }
    }

    /// Exchanges colours c and d along the path from `v` that starts with colour c.
    fn swap_path(&mut self, v: u32, c: u32, d: u32) {
        let path = self.kempe_path(v, c, d);
        let old: Vec<u32> = path.iter().map(|&e| self.colour[e as usize]).collect();
        for &e in &path {
            self.set(e, NONE);
        }
        for (&e, &o) in path.iter().zip(&old) {
            self.set(e, if o == c { d } else { c });
        }
    }

    /// Misra–Gries: colours edge `e` with one of the Δ + 1 colours, recolouring others.
    fn misra_gries(&mut self, e: u32) {
        let limit = self.colours as u32;
        let (x, f0) = self.edges[e as usize];
        // A maximal fan of x starting at f0: each next edge's colour is free on the previous.
        let mut fan = vec![f0];
        let mut fan_edges = vec![e];
        loop {
            let last = *fan.last().unwrap();
            let mut grew = false;
            for c in 0..limit {
                if !self.is_free(last, c) {
                    continue;
                }
                let ex = self.edge_at(x, c);
                if ex == NONE {
                    continue;
                }
                let w = self.other(ex, x);
                if !fan.contains(&w) {
                    fan.push(w);
                    fan_edges.push(ex);
                    grew = true;
                    break;
                }
            }
            if !grew {
                break;
            }
        }
        let c = self
            .free(x, limit)
            .expect("x has a free colour among Δ + 1");
        let d = self
            .free(*fan.last().unwrap(), limit)
            .expect("a vertex has a free colour among Δ + 1");
        if c != d {
            self.swap_path(x, d, c);
        }
        // The first fan vertex with d free, such that the prefix is still a fan.
        let mut w_index = fan.len() - 1;
        for (i, &f) in fan.iter().enumerate() {
            if self.is_free(f, d) {
                let prefix_ok = (1..=i).all(|j| {
                    let col = self.colour[fan_edges[j] as usize];
                    col != NONE && self.is_free(fan[j - 1], col)
                });
                if prefix_ok {
                    w_index = i;
                    break;
                }
            }
        }
        // Rotate the fan prefix: each edge takes the colour of the next one.
        let cols: Vec<u32> = (0..=w_index)
            .map(|j| {
                if j < w_index {
                    self.colour[fan_edges[j + 1] as usize]
                } else {
                    d
                }
            })
            .collect();
        for j in 0..=w_index {
            self.set(fan_edges[j], NONE);
        }
        for j in 0..=w_index {
            self.set(fan_edges[j], cols[j]);
        }
    }

    /// Tries to recolour edge `e` (now coloured `top`) with a colour below `top`.
    fn lower(&mut self, e: u32, top: u32) -> bool {
        let (u, v) = self.edges[e as usize];
        self.set(e, NONE);
        let free_u: Vec<u32> = (0..top).filter(|&c| self.is_free(u, c)).collect();
        let free_v: Vec<u32> = (0..top).filter(|&c| self.is_free(v, c)).collect();
        if let Some(&c) = free_u.iter().find(|&&c| self.is_free(v, c)) {
            self.set(e, c);
            return true;
        }
        for &a in &free_u {
            for &b in &free_v {
                // a is free at u, b at v. The a/b path from v starting with a: unless it ends
                // at u, swapping it frees a at v.
                let path = self.kempe_path(v, a, b);
                let ends_at_u = {
                    let mut x = v;
                    for &pe in &path {
                        x = self.other(pe, x);
                    }
                    x == u
                };
                if !ends_at_u {
                    self.swap_path(v, a, b);
                    if self.is_free(u, a) && self.is_free(v, a) {
                        self.set(e, a);
                        return true;
                    }
                }
            }
        }
        self.set(e, top);
        false
    }
}

/// A proper edge colouring of the simple graph with vertices `0..n` and `edges`.
pub fn colour_edges(n: usize, edges: &[(u32, u32)]) -> EdgeColouring {
    let mut degree = vec![0u32; n];
    for &(a, b) in edges {
        degree[a as usize] += 1;
        degree[b as usize] += 1;
    }
    let max_degree = degree.iter().copied().max().unwrap_or(0);
    if edges.is_empty() {
        return EdgeColouring {
            colour: Vec::new(),
            num_colours: 0,
            max_degree,
        };
    }
    let colours = max_degree as usize + 1;
    let mut s = State {
        edges,
        colours,
        at: vec![NONE; n * colours],
        colour: vec![NONE; edges.len()],
    };
    for e in 0..edges.len() as u32 {
        s.misra_gries(e);
    }
    // Empty the last colour if the graph lets us: Kempe swaps, with a deterministic
    // perturbation between rounds.
    let top = max_degree;
    let mut rng = 0x2545_F491_4F6C_DD1Du64;
    for _round in 0..64 {
        let stuck: Vec<u32> = (0..edges.len() as u32)
            .filter(|&e| s.colour[e as usize] == top)
            .collect();
        if stuck.is_empty() {
            break;
        }
        let mut progress = false;
        for &e in &stuck {
            progress |= s.lower(e, top);
        }
        if !progress {
            // Swap a random Kempe chain near a stuck edge to change the landscape.
            rng ^= rng << 13;
            rng ^= rng >> 7;
            rng ^= rng << 17;
            let e = stuck[(rng % stuck.len() as u64) as usize];
            let (u, _) = edges[e as usize];
            // A chain swap keeps the colouring proper only from an end of the chain: start
            // at u with a colour it uses and one it lacks.
            let used: Vec<u32> = (0..top).filter(|&c| !s.is_free(u, c)).collect();
            let free: Vec<u32> = (0..top).filter(|&c| s.is_free(u, c)).collect();
            if !used.is_empty() && !free.is_empty() {
                let a = used[((rng >> 20) % used.len() as u64) as usize];
                let b = free[((rng >> 40) % free.len() as u64) as usize];
                s.swap_path(u, a, b);
            }
        }
    }
    let used = if s.colour.contains(&top) {
        max_degree + 1
    } else {
        max_degree
    };
    EdgeColouring {
        colour: s.colour,
        num_colours: used,
        max_degree,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(n: usize, edges: &[(u32, u32)]) -> EdgeColouring {
        let c = colour_edges(n, edges);
        for v in 0..n as u32 {
            let mut seen = Vec::new();
            for (e, &(a, b)) in edges.iter().enumerate() {
                if a == v || b == v {
                    let col = c.colour[e];
                    assert!(col < c.num_colours);
                    assert!(!seen.contains(&col), "vertex {v} has colour {col} twice");
                    seen.push(col);
                }
            }
        }
        assert!(c.num_colours <= c.max_degree + 1);
        c
    }

    #[test]
    fn odd_cycle_needs_three_even_two() {
        let cycle = |n: u32| (0..n).map(|i| (i, (i + 1) % n)).collect::<Vec<_>>();
        assert_eq!(check(5, &cycle(5)).num_colours, 3);
        assert_eq!(check(6, &cycle(6)).num_colours, 2);
    }

    #[test]
    fn complete_graphs_and_grids() {
        let complete = |n: u32| {
            let mut e = Vec::new();
            for a in 0..n {
                for b in a + 1..n {
                    e.push((a, b));
                }
            }
            e
        };
        // K_n is class 1 for even n, class 2 for odd n.
        assert_eq!(check(6, &complete(6)).num_colours, 5);
        assert_eq!(check(7, &complete(7)).num_colours, 7);
        let mut grid = Vec::new();
        for j in 0..8u32 {
            for i in 0..8u32 {
                if i + 1 < 8 {
                    grid.push((j * 8 + i, j * 8 + i + 1));
                }
                if j + 1 < 8 {
                    grid.push((j * 8 + i, (j + 1) * 8 + i));
                }
            }
        }
        assert_eq!(check(64, &grid).num_colours, 4);
    }
}
