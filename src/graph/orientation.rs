//! Bounded out-degree orientations and the compact adjacency store they give.
//!
//! Every planar graph can be oriented with out-degree at most 3 (Chrobak and Eppstein, 1991),
//! in linear time by their reduction: keep a set S of "reached" vertices (the mesh boundary to
//! begin with), and repeatedly remove a reached vertex with at most two reached neighbours,
//! directing its edges to those (at most two) outwards and its other edges inwards, which
//! reaches the other ends. A vertex gets one out-edge when it is reached and at most two when
//! it is removed, so no vertex has more than three. On graphs where the reduction gets stuck
//! (surfaces of higher genus, non-manifold meshes), and always afterwards to confirm the
//! optimum, the orientation is improved by path reversal: while some vertex has more than d
//! out-edges, a breadth-first search along out-edges finds a vertex with fewer than d and the
//! path between them is reversed. When no such vertex can be reached, the reached set has more
//! than d edges per vertex, which proves that d is too small: the final maximum out-degree is
//! the graph's pseudo-arboricity, computed exactly.

use crate::graph::Graph;
use std::collections::VecDeque;

/// An orientation of a graph's edges: each edge is stored once, at its tail.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Orientation {
    xout: Vec<u32>,
    out: Vec<u32>,
    /// Whether the linear-time planar reduction oriented the whole graph by itself.
    pub reduction_completed: bool,
}

impl Orientation {
    /// The heads of `v`'s out-edges.
    pub fn out(&self, v: usize) -> &[u32] {
        &self.out[self.xout[v] as usize..self.xout[v + 1] as usize]
    }

    /// The largest out-degree: the pseudo-arboricity of the graph (3 or less when planar).
    pub fn max_out_degree(&self) -> usize {
        (0..self.xout.len() - 1)
            .map(|v| self.out(v).len())
            .max()
            .unwrap_or(0)
    }

    /// Whether `u` and `v` are adjacent, from the out-lists alone: O(max out-degree).
    pub fn adjacent(&self, u: usize, v: usize) -> bool {
        self.out(u).contains(&(v as u32)) || self.out(v).contains(&(u as u32))
    }

    /// The number of vertices.
    pub fn num_vertices(&self) -> usize {
        self.xout.len() - 1
    }

    /// Memory of the store in bytes (offsets and heads), against the CSR graph's.
    pub fn bytes(&self) -> usize {
        4 * (self.xout.len() + self.out.len())
    }
}

/// An orientation of `g` with the smallest possible maximum out-degree. `boundary`, when
/// given, marks the vertices that start the planar reduction (a mesh's boundary vertices);
/// otherwise it starts from the lowest vertex of each component.
pub fn orient(g: &Graph, boundary: Option<&[bool]>) -> Orientation {
    let n = g.num_vertices();
    // outgoing[i]: the edge of adjacency entry i (in v's row) points away from v.
    let (mut outgoing, completed) = reduce(g, boundary);
    improve(g, &mut outgoing);
    let mut xout = Vec::with_capacity(n + 1);
    let mut out = Vec::with_capacity(g.num_edges());
    xout.push(0);
    for v in 0..n {
        let start = g.xadj()[v] as usize;
        for (j, &u) in g.neighbours(v).iter().enumerate() {
            if outgoing[start + j] {
                out.push(u);
            }
        }
        xout.push(out.len() as u32);
    }
    Orientation {
        xout,
        out,
        reduction_completed: completed,
    }
}

/// [`orient`] on a mesh's vertex graph, the reduction starting in each component from one
/// boundary loop (or, for a closed component, one vertex). Holes are then faces of the
/// remaining graph like any other, so on every mesh of genus 0 the linear-time reduction
/// finishes by itself.
pub fn orient_mesh(mesh: &crate::TriMesh) -> Orientation {
    use crate::graph::{MeshGraph, UnionFind};
    use crate::mesh::edges::{EdgeGroups, origin, target};
    let g = Graph::of_mesh(mesh, MeshGraph::Vertex);
    let n = mesh.num_vertices();
    let tris = mesh.triangles();
    let mut component = UnionFind::new(n);
    let mut loops = UnionFind::new(n);
    let mut on_boundary = vec![false; n];
    for grp in EdgeGroups::new(mesh).iter() {
        let (a, b) = (origin(tris, grp[0]), target(tris, grp[0]));
        component.union(a, b);
        if grp.len() == 1 {
            loops.union(a, b);
            on_boundary[a as usize] = true;
            on_boundary[b as usize] = true;
        }
    }
    // The loop of each component's lowest boundary vertex.
    let mut chosen = vec![u32::MAX; n];
    for v in 0..n as u32 {
        if on_boundary[v as usize] {
            let c = component.find(v) as usize;
            if chosen[c] == u32::MAX {
                chosen[c] = loops.find(v);
            }
        }
    }
    let start: Vec<bool> = (0..n as u32)
        .map(|v| on_boundary[v as usize] && chosen[component.find(v) as usize] == loops.find(v))
        .collect();
    orient(&g, Some(&start))
}

/// The position of `v` in `u`'s neighbour list.
fn entry(g: &Graph, u: usize, v: u32) -> usize {
    let start = g.xadj()[u] as usize;
    start
        + g.neighbours(u)
            .iter()
            .position(|&x| x == v)
            .expect("the graph is symmetric")
}

/// The state of the Chrobak–Eppstein reduction.
struct Reduction<'a> {
    g: &'a Graph,
    outgoing: Vec<bool>,
    removed: Vec<bool>,
    reached: Vec<bool>,
    /// Reached, unremoved neighbours of each vertex.
    reached_nbrs: Vec<u32>,
    queue: VecDeque<u32>,
    in_queue: Vec<bool>,
    /// Reached vertices not yet removed.
    live: usize,
}

impl Reduction<'_> {
    fn offer(&mut self, u: usize) {
        if self.reached[u] && !self.removed[u] && self.reached_nbrs[u] <= 2 && !self.in_queue[u] {
            self.in_queue[u] = true;
            self.queue.push_back(u as u32);
        }
    }

    fn reach(&mut self, v: usize) {
        self.reached[v] = true;
        self.live += 1;
        for &u in self.g.neighbours(v) {
            let u = u as usize;
            if !self.removed[u] {
                self.reached_nbrs[u] += 1;
            }
        }
        self.offer(v);
    }

    fn remove(&mut self, v: usize) {
        self.removed[v] = true;
        self.live -= 1;
        let start = self.g.xadj()[v] as usize;
        let mut newly = Vec::new();
        for (j, &u) in self.g.neighbours(v).iter().enumerate() {
            let ui = u as usize;
            if self.removed[ui] {
                continue;
            }
            self.reached_nbrs[ui] -= 1;
            if self.reached[ui] {
                self.outgoing[start + j] = true;
                self.offer(ui);
            } else {
                self.outgoing[entry(self.g, ui, v as u32)] = true;
                newly.push(ui);
            }
        }
        for u in newly {
            self.reach(u);
        }
    }
}

/// The Chrobak–Eppstein reduction. Returns the direction of every adjacency entry and
/// whether every vertex was removed by the reduction; vertices left when it is stuck get
/// their remaining edges oriented from the lower to the higher number.
fn reduce(g: &Graph, boundary: Option<&[bool]>) -> (Vec<bool>, bool) {
    let n = g.num_vertices();
    let mut r = Reduction {
        g,
        outgoing: vec![false; g.adjncy().len()],
        removed: vec![false; n],
        reached: vec![false; n],
        reached_nbrs: vec![0; n],
        queue: VecDeque::new(),
        in_queue: vec![false; n],
        live: 0,
    };
    if let Some(b) = boundary {
        for v in 0..n {
            if b[v] {
                r.reach(v);
            }
        }
    }
    let mut done = 0usize;
    let mut next_start = 0usize;
    loop {
        while let Some(v) = r.queue.pop_front() {
            let v = v as usize;
            r.in_queue[v] = false;
            if r.removed[v] || r.reached_nbrs[v] > 2 {
                continue;
            }
            r.remove(v);
            done += 1;
        }
        if done == n {
            return (r.outgoing, true);
        }
        if r.live > 0 {
            break; // stuck
        }
        // A component never reached: start it from its lowest vertex.
        while next_start < n && r.reached[next_start] {
            next_start += 1;
        }
        r.reach(next_start);
    }
    let mut outgoing = r.outgoing;
    for v in 0..n {
        if r.removed[v] {
            continue;
        }
        let start = g.xadj()[v] as usize;
        for (j, &u) in g.neighbours(v).iter().enumerate() {
            if !r.removed[u as usize] && (u as usize) > v {
                outgoing[start + j] = true;
            }
        }
    }
    (outgoing, false)
}

/// Path reversal down to the optimum maximum out-degree.
fn improve(g: &Graph, outgoing: &mut [bool]) {
    let n = g.num_vertices();
    if n == 0 {
        return;
    }
    let mut outdeg: Vec<usize> = (0..n)
        .map(|v| {
            let s = g.xadj()[v] as usize;
            (0..g.degree(v)).filter(|&j| outgoing[s + j]).count()
        })
        .collect();
    // A lower bound: ceil(m / n) over each component would be sharper, but the search itself
    // proves every step, so the whole graph's bound suffices to start.
    let mut d = g
        .num_edges()
        .div_ceil(n)
        .max(if g.num_edges() > 0 { 1 } else { 0 });
    let mut parent = vec![u32::MAX; n];
    let mut seen = vec![0u32; n];
    let mut epoch = 0u32;
    loop {
        let mut changed = false;
        for s in 0..n {
            while outdeg[s] > d {
                // Breadth-first along out-edges for a vertex with spare capacity.
                epoch += 1;
                seen[s] = epoch;
                let mut q = VecDeque::from([s as u32]);
                let mut found = None;
                'bfs: while let Some(x) = q.pop_front() {
                    let x = x as usize;
                    let start = g.xadj()[x] as usize;
                    for (j, &u) in g.neighbours(x).iter().enumerate() {
                        if !outgoing[start + j] || seen[u as usize] == epoch {
                            continue;
                        }
                        seen[u as usize] = epoch;
                        parent[u as usize] = x as u32;
                        if outdeg[u as usize] < d {
                            found = Some(u as usize);
                            break 'bfs;
                        }
                        q.push_back(u);
                    }
                }
                match found {
                    Some(mut t) => {
                        outdeg[t] += 1;
                        outdeg[s] -= 1;
                        while t != s {
                            let p = parent[t] as usize;
                            outgoing[entry(g, p, t as u32)] = false;
                            outgoing[entry(g, t, p as u32)] = true;
                            t = p;
                        }
                        changed = true;
                    }
                    None => {
                        // The vertices reached from s have more than d out-edges each on
                        // average: d is infeasible.
                        d += 1;
                    }
                }
            }
        }
        if !changed {
            return;
        }
        if outdeg.iter().all(|&x| x <= d) {
            return;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::MeshGraph;

    fn check(g: &Graph, o: &Orientation) {
        let mut count = 0;
        for v in 0..g.num_vertices() {
            for &u in g.neighbours(v) {
                assert!(o.adjacent(v, u as usize));
                // Exactly one direction.
                assert!(o.out(v).contains(&u) != o.out(u as usize).contains(&(v as u32)));
                count += 1;
            }
        }
        assert_eq!(count / 2, o.out.len());
    }

    #[test]
    fn planar_mesh_gets_three() {
        let mut pts = Vec::new();
        let mut s = 2u64;
        for _ in 0..500 {
            pts.push(crate::test_rng::lcg(&mut s));
            pts.push(crate::test_rng::lcg(&mut s));
        }
        let m = crate::delaunay::delaunay(&pts, &Default::default())
            .unwrap()
            .mesh;
        let g = Graph::of_mesh(&m, MeshGraph::Vertex);
        let o = orient(&g, None);
        check(&g, &o);
        assert!(o.max_out_degree() <= 3);
        assert!(o.reduction_completed);
        assert!(!o.adjacent(0, 0) || g.neighbours(0).contains(&0));
    }

    #[test]
    fn complete_graph_k7_needs_three_and_k8_four() {
        for (n, want) in [(7u32, 3usize), (8, 4)] {
            let mut xadj = vec![0u32];
            let mut adj = Vec::new();
            for v in 0..n {
                for u in 0..n {
                    if u != v {
                        adj.push(u);
                    }
                }
                xadj.push(adj.len() as u32);
            }
            let g = Graph::new(xadj, adj, None, None).unwrap();
            let o = orient(&g, None);
            check(&g, &o);
            // K_n has n(n-1)/2 edges: ceil((n-1)/2) per vertex is both bound and optimum.
            assert_eq!(o.max_out_degree(), want);
        }
    }
}
