//! Undirected graphs in compressed sparse row form, as METIS takes them: the neighbours of
//! vertex `v` are `adjncy[xadj[v]..xadj[v + 1]]`, every edge stored in both directions, with
//! optional vertex and edge weights.

use crate::error::{Error, Result};
use crate::mesh::TriMesh;
use crate::mesh::edges::{EdgeGroups, origin, target};

/// An undirected simple graph (no self-loops, no repeated edges), stored symmetrically.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Graph {
    xadj: Vec<u32>,
    adjncy: Vec<u32>,
    vertex_weights: Option<Vec<i32>>,
    edge_weights: Option<Vec<i32>>,
}

/// Which graph of a mesh to build.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MeshGraph {
    /// Vertices joined by the mesh's edges.
    Vertex,
    /// Triangles joined when they share an edge (every pair of the triangles around a
    /// non-manifold edge is joined).
    Dual,
}

impl Graph {
    /// A graph from its CSR arrays, after checking them.
    ///
    /// Errors (`InvalidInput`, naming the vertex or position): `xadj` empty, not starting at
    /// 0, decreasing, or not ending at `adjncy.len()`; a neighbour out of range, a self-loop, a
    /// repeated neighbour, an edge stored in one direction only or with different weights in
    /// the two; a weight array of the wrong length or a negative weight.
    pub fn new(
        xadj: Vec<u32>,
        adjncy: Vec<u32>,
        vertex_weights: Option<Vec<i32>>,
        edge_weights: Option<Vec<i32>>,
    ) -> Result<Self> {
        let g = Graph {
            xadj,
            adjncy,
            vertex_weights,
            edge_weights,
        };
        g.check()?;
        Ok(g)
    }

    /// For code inside the crate that built a valid graph itself.
    pub(crate) fn from_parts_unchecked(
        xadj: Vec<u32>,
        adjncy: Vec<u32>,
        vertex_weights: Option<Vec<i32>>,
        edge_weights: Option<Vec<i32>>,
    ) -> Self {
        let g = Graph {
            xadj,
            adjncy,
            vertex_weights,
            edge_weights,
        };
        debug_assert!(g.check().is_ok(), "{:?}", g.check());
        g
    }

    fn check(&self) -> Result<()> {
        let xadj = &self.xadj;
        if xadj.is_empty() {
            return Err(Error::invalid_input(
                "xadj is empty; it must hold num_vertices + 1 offsets",
            ));
        }
        if xadj.len() - 1 > crate::mesh::MAX_COUNT {
            return Err(Error::limit("more than 2^31 - 1 vertices"));
        }
        if xadj[0] != 0 {
            return Err(Error::invalid_input(format!(
                "xadj[0] is {}; it must be 0",
                xadj[0]
            )));
        }
        let n = xadj.len() - 1;
        for v in 0..n {
            if xadj[v + 1] < xadj[v] {
                return Err(Error::invalid_input(format!(
                    "xadj decreases at vertex {v}: xadj[{v}] = {}, xadj[{}] = {}",
                    xadj[v],
                    v + 1,
                    xadj[v + 1]
                )));
            }
        }
        if xadj[n] as usize != self.adjncy.len() {
            return Err(Error::invalid_input(format!(
                "xadj[{n}] is {} but adjncy has {} entries",
                xadj[n],
                self.adjncy.len()
            )));
        }
        if let Some(w) = &self.vertex_weights {
            if w.len() != n {
                return Err(Error::invalid_input(format!(
                    "vertex_weights has {} entries for {n} vertices",
                    w.len()
                )));
            }
            if let Some(v) = w.iter().position(|&x| x < 0) {
                return Err(Error::invalid_input(format!(
                    "vertex_weights[{v}] is {}; weights must be >= 0",
                    w[v]
                )));
            }
        }
        if let Some(w) = &self.edge_weights {
            if w.len() != self.adjncy.len() {
                return Err(Error::invalid_input(format!(
                    "edge_weights has {} entries for {} adjacency entries",
                    w.len(),
                    self.adjncy.len()
                )));
            }
            if let Some(i) = w.iter().position(|&x| x < 0) {
                return Err(Error::invalid_input(format!(
                    "edge_weights[{i}] is {}; weights must be >= 0",
                    w[i]
                )));
            }
        }
        // Sorted copies of the rows make the duplicate and symmetry checks O(m log d).
        let mut sorted: Vec<(u32, i32)> = Vec::with_capacity(self.adjncy.len());
        for v in 0..n {
            let start = sorted.len();
            for i in xadj[v] as usize..xadj[v + 1] as usize {
                let u = self.adjncy[i];
                if u as usize >= n {
                    return Err(Error::invalid_input(format!(
                        "adjncy[{i}] (a neighbour of vertex {v}) is {u}; it must be < {n}"
                    )));
                }
                if u as usize == v {
                    return Err(Error::invalid_input(format!(
                        "adjncy[{i}]: vertex {v} is its own neighbour (self-loops are not allowed)"
                    )));
                }
                sorted.push((u, self.edge_weights.as_ref().map_or(1, |w| w[i])));
            }
            let row = &mut sorted[start..];
            row.sort_unstable();
            if let Some(k) = row.windows(2).position(|p| p[0].0 == p[1].0) {
                return Err(Error::invalid_input(format!(
                    "vertex {v} lists neighbour {} twice",
                    row[k].0
                )));
            }
        }
        for v in 0..n {
            let row = &sorted[xadj[v] as usize..xadj[v + 1] as usize];
            for &(u, w) in row {
                let back = &sorted[xadj[u as usize] as usize..xadj[u as usize + 1] as usize];
                match back.binary_search_by_key(&(v as u32), |p| p.0) {
                    Err(_) => {
                        return Err(Error::invalid_input(format!(
                            "adjacency is not symmetric: vertex {v} lists {u} but {u} does not list {v}"
                        )));
                    }
                    Ok(k) if back[k].1 != w => {
                        return Err(Error::invalid_input(format!(
                            "edge {v}-{u} has weight {w} one way and {} the other",
                            back[k].1
                        )));
                    }
                    Ok(_) => {}
                }
            }
        }
        Ok(())
    }

    /// The vertex or dual graph of a mesh, built in linear time.
    pub fn of_mesh(mesh: &TriMesh, kind: MeshGraph) -> Graph {
        match kind {
            MeshGraph::Vertex => vertex_graph(mesh),
            MeshGraph::Dual => dual_graph(mesh),
        }
    }

    /// The number of vertices.
    pub fn num_vertices(&self) -> usize {
        self.xadj.len() - 1
    }

    /// The number of undirected edges.
    pub fn num_edges(&self) -> usize {
        self.adjncy.len() / 2
    }

    /// The neighbours of `v`.
    #[inline]
    pub fn neighbours(&self, v: usize) -> &[u32] {
        &self.adjncy[self.xadj[v] as usize..self.xadj[v + 1] as usize]
    }

    /// The number of neighbours of `v`.
    #[inline]
    pub fn degree(&self, v: usize) -> usize {
        (self.xadj[v + 1] - self.xadj[v]) as usize
    }

    /// The weight of `v` (1 without vertex weights).
    #[inline]
    pub fn vertex_weight(&self, v: usize) -> i64 {
        self.vertex_weights.as_ref().map_or(1, |w| w[v] as i64)
    }

    /// The weight of adjacency entry `i` (1 without edge weights).
    #[inline]
    pub fn edge_weight(&self, i: usize) -> i64 {
        self.edge_weights.as_ref().map_or(1, |w| w[i] as i64)
    }

    /// The offsets `xadj`.
    pub fn xadj(&self) -> &[u32] {
        &self.xadj
    }

    /// The neighbour lists `adjncy`.
    pub fn adjncy(&self) -> &[u32] {
        &self.adjncy
    }

    /// The vertex weights, if any.
    pub fn vertex_weights(&self) -> Option<&[i32]> {
        self.vertex_weights.as_deref()
    }

    /// The edge weights (one per adjacency entry), if any.
    pub fn edge_weights(&self) -> Option<&[i32]> {
        self.edge_weights.as_deref()
    }

    /// The sum of the vertex weights.
    pub fn total_vertex_weight(&self) -> i64 {
        match &self.vertex_weights {
            Some(w) => w.iter().map(|&x| x as i64).sum(),
            None => self.num_vertices() as i64,
        }
    }

    /// The same graph renumbered: new vertex `i` is old vertex `perm[i]` (`perm` is new→old and
    /// must be a permutation).
    pub fn permuted(&self, perm: &[u32]) -> Graph {
        let n = self.num_vertices();
        debug_assert_eq!(perm.len(), n);
        let inv = inverse_permutation(perm);
        let mut xadj = Vec::with_capacity(n + 1);
        let mut adjncy = Vec::with_capacity(self.adjncy.len());
        let mut ew = self.edge_weights.as_ref().map(|_| Vec::new());
        xadj.push(0);
        for &old in perm {
            let old = old as usize;
            for i in self.xadj[old] as usize..self.xadj[old + 1] as usize {
                adjncy.push(inv[self.adjncy[i] as usize]);
                if let (Some(e), Some(w)) = (ew.as_mut(), &self.edge_weights) {
                    e.push(w[i]);
                }
            }
            xadj.push(adjncy.len() as u32);
        }
        let vw = self
            .vertex_weights
            .as_ref()
            .map(|w| perm.iter().map(|&o| w[o as usize]).collect());
        Graph::from_parts_unchecked(xadj, adjncy, vw, ew)
    }
}

/// All vertices of a CSR graph in breadth-first order (each component from its lowest vertex,
/// neighbours in row order): renumbering by it puts neighbours at near numbers.
pub(crate) fn breadth_first_order(xadj: &[u32], adjncy: &[u32]) -> Vec<u32> {
    let n = xadj.len() - 1;
    let mut order: Vec<u32> = Vec::with_capacity(n);
    let mut seen = vec![false; n];
    for s in 0..n {
        if seen[s] {
            continue;
        }
        seen[s] = true;
        let mut head = order.len();
        order.push(s as u32);
        while head < order.len() {
            let v = order[head] as usize;
            head += 1;
            for &u in &adjncy[xadj[v] as usize..xadj[v + 1] as usize] {
                if !seen[u as usize] {
                    seen[u as usize] = true;
                    order.push(u);
                }
            }
        }
    }
    order
}

/// The mean |u - v| over a CSR graph's edges, relative to the vertex count: near 0 for a
/// well-numbered mesh graph, about 1/3 for a random numbering.
pub(crate) fn spread(xadj: &[u32], adjncy: &[u32]) -> f64 {
    let n = xadj.len() - 1;
    let total: f64 = (0..n)
        .flat_map(|v| {
            adjncy[xadj[v] as usize..xadj[v + 1] as usize]
                .iter()
                .map(move |&u| (u as f64 - v as f64).abs())
        })
        .sum();
    total / adjncy.len().max(1) as f64 / n.max(1) as f64
}

/// The inverse of a permutation: `inv[perm[i]] = i`.
pub fn inverse_permutation(perm: &[u32]) -> Vec<u32> {
    let mut inv = vec![0u32; perm.len()];
    for (i, &p) in perm.iter().enumerate() {
        inv[p as usize] = i as u32;
    }
    inv
}

/// Checks that `perm` holds each of `0..n` once; the message names the first offending entry.
pub fn check_permutation(perm: &[u32], n: usize) -> Result<()> {
    if perm.len() != n {
        return Err(Error::invalid_input(format!(
            "the permutation has {} entries for {n} vertices",
            perm.len()
        )));
    }
    let mut seen = vec![false; n];
    for (i, &p) in perm.iter().enumerate() {
        if p as usize >= n {
            return Err(Error::invalid_input(format!(
                "permutation[{i}] is {p}; it must be < {n}"
            )));
        }
        if std::mem::replace(&mut seen[p as usize], true) {
            return Err(Error::invalid_input(format!(
                "permutation[{i}] repeats {p}"
            )));
        }
    }
    Ok(())
}

fn vertex_graph(mesh: &TriMesh) -> Graph {
    let n = mesh.num_vertices();
    let groups = EdgeGroups::new(mesh);
    let tris = mesh.triangles();
    let ends = |g: &[u32]| {
        let (a, b) = (origin(tris, g[0]), target(tris, g[0]));
        (a.min(b), a.max(b))
    };
    let mut xadj = vec![0u32; n + 1];
    for g in groups.iter() {
        let (a, b) = ends(g);
        xadj[a as usize + 1] += 1;
        xadj[b as usize + 1] += 1;
    }
    for v in 0..n {
        xadj[v + 1] += xadj[v];
    }
    // Groups come by increasing (low, high), so filling in group order leaves every row sorted.
    let mut fill = xadj.clone();
    let mut adjncy = vec![0u32; xadj[n] as usize];
    for g in groups.iter() {
        let (a, b) = ends(g);
        adjncy[fill[a as usize] as usize] = b;
        fill[a as usize] += 1;
        adjncy[fill[b as usize] as usize] = a;
        fill[b as usize] += 1;
    }
    Graph::from_parts_unchecked(xadj, adjncy, None, None)
}

fn dual_graph(mesh: &TriMesh) -> Graph {
    let nt = mesh.num_triangles();
    let groups = EdgeGroups::new(mesh);
    let mut pairs: Vec<(u32, u32)> = Vec::with_capacity(3 * nt);
    for g in groups.iter() {
        for i in 0..g.len() {
            for j in i + 1..g.len() {
                let (a, b) = (g[i] / 3, g[j] / 3);
                if a != b {
                    pairs.push((a, b));
                }
            }
        }
    }
    let mut xadj = vec![0u32; nt + 1];
    for &(a, b) in &pairs {
        xadj[a as usize + 1] += 1;
        xadj[b as usize + 1] += 1;
    }
    for t in 0..nt {
        xadj[t + 1] += xadj[t];
    }
    let mut fill = xadj.clone();
    let mut adjncy = vec![0u32; xadj[nt] as usize];
    for &(a, b) in &pairs {
        adjncy[fill[a as usize] as usize] = b;
        fill[a as usize] += 1;
        adjncy[fill[b as usize] as usize] = a;
        fill[b as usize] += 1;
    }
    // Two triangles on the same three vertices share three edges; keep one entry per pair.
    let mut out_x = vec![0u32; nt + 1];
    let mut w = 0usize;
    for t in 0..nt {
        let (lo, hi) = (xadj[t] as usize, xadj[t + 1] as usize);
        adjncy[lo..hi].sort_unstable();
        let mut last = u32::MAX;
        for k in lo..hi {
            let u = adjncy[k];
            if u != last {
                last = u;
                adjncy[w] = u;
                w += 1;
            }
        }
        out_x[t + 1] = w as u32;
    }
    adjncy.truncate(w);
    Graph::from_parts_unchecked(out_x, adjncy, None, None)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> TriMesh {
        TriMesh::new(
            2,
            vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0],
            vec![[0, 1, 2], [0, 2, 3]],
        )
        .unwrap()
    }

    #[test]
    fn mesh_graphs() {
        let v = Graph::of_mesh(&square(), MeshGraph::Vertex);
        assert_eq!(v.num_edges(), 5);
        assert_eq!(v.neighbours(0), &[1, 2, 3]);
        assert_eq!(v.neighbours(1), &[0, 2]);
        let d = Graph::of_mesh(&square(), MeshGraph::Dual);
        assert_eq!(d.num_edges(), 1);
        assert_eq!(d.neighbours(1), &[0]);
    }

    #[test]
    fn rejects_bad_csr() {
        let e = |x: Vec<u32>, a: Vec<u32>| Graph::new(x, a, None, None).unwrap_err();
        assert!(
            e(vec![0, 1, 1], vec![1])
                .message()
                .contains("not symmetric")
        );
        assert!(e(vec![0, 1, 2], vec![5, 0]).message().contains("adjncy[0]"));
        assert!(e(vec![0, 1, 2], vec![0, 0]).message().contains("self-loop"));
        assert!(e(vec![0, 2, 2], vec![1, 1]).message().contains("twice"));
        assert!(e(vec![1, 2], vec![0]).message().contains("xadj[0]"));
        assert!(e(vec![0, 2, 1], vec![1, 0]).message().contains("decreases"));
        let w = Graph::new(vec![0, 1, 2], vec![1, 0], None, Some(vec![2, 3])).unwrap_err();
        assert!(w.message().contains("weight 2 one way"));
        let w = Graph::new(vec![0, 1, 2], vec![1, 0], Some(vec![1, -1]), None).unwrap_err();
        assert!(w.message().contains("vertex_weights[1]"));
    }

    #[test]
    fn permuting_keeps_edges() {
        let g = Graph::of_mesh(&square(), MeshGraph::Vertex);
        let p = g.permuted(&[3, 2, 1, 0]);
        assert_eq!(p.neighbours(3), &[2, 1, 0]);
        assert_eq!(p.num_edges(), g.num_edges());
        assert!(check_permutation(&[0, 0, 1], 3).is_err());
    }
}
