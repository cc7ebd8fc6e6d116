//! Half-edge connectivity and the views derived from it: one-rings, triangle neighbours,
//! boundary loops, the edge list with its triangles, vertex → triangle lists.

use super::edges::{EdgeGroups, next, origin, target};
use super::{NONE, TriMesh};
use crate::error::{Error, ErrorKind, Result};
use std::borrow::Cow;

/// The implicit half-edge structure of a mesh (DESIGN.md): half-edge `h = 3t + i` runs from
/// corner `i` to corner `i + 1` of triangle `t`; `twin` (the mesh's own cache) and one outgoing
/// half-edge per vertex are the only arrays. Built in O(n); it borrows the mesh.
#[derive(Debug, Clone)]
pub struct Connectivity<'a> {
    tris: &'a [[u32; 3]],
    twin: &'a [u32],
    /// One outgoing half-edge per vertex (`NONE` when isolated): the boundary one (whose twin
    /// is `NONE`) when the vertex is on the boundary, so a counter-clockwise walk from it
    /// visits the whole fan.
    vertex_out: Cow<'a, [u32]>,
    /// Triangles at each vertex, to tell a vertex of several fans.
    degree: Cow<'a, [u32]>,
}

/// The one-ring of a vertex, counter-clockwise (in 2D, or by the triangles' orientation).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Ring {
    /// The neighbours in order; on the boundary the first and last are the two boundary
    /// neighbours, so there is one more vertex than triangles.
    pub vertices: Vec<u32>,
    /// The triangles in order: triangle `k` lies between `vertices[k]` and `vertices[k + 1]`
    /// (cyclically for an interior vertex).
    pub triangles: Vec<u32>,
    /// True when the vertex is on the boundary.
    pub boundary: bool,
}

impl<'a> Connectivity<'a> {
    /// The connectivity of `mesh`.
    ///
    /// Errors: `Topology` for an edge of more than two triangles or two triangles that traverse
    /// it the same way (the message names the edge): half-edges need a manifold, consistently
    /// oriented mesh (see `repair`).
    pub fn new(mesh: &'a TriMesh) -> Result<Self> {
        Ok(Self::from_twins(
            mesh.triangles(),
            mesh.num_vertices(),
            mesh.twins()?,
        ))
    }

    /// The connectivity of triangles on `nv` vertices whose twins the caller holds (built
    /// with [`TriMesh::twins`] or without filling its cache).
    pub(crate) fn from_twins(tris: &'a [[u32; 3]], nv: usize, twin: &'a [u32]) -> Self {
        let mut vertex_out = vec![NONE; nv];
        let mut degree = vec![0u32; nv];
        for (h, &v) in tris.as_flattened().iter().enumerate() {
            let v = v as usize;
            degree[v] += 1;
            if vertex_out[v] == NONE || twin[h] == NONE {
                vertex_out[v] = h as u32;
            }
        }
        Connectivity {
            tris,
            twin,
            vertex_out: Cow::Owned(vertex_out),
            degree: Cow::Owned(degree),
        }
    }

    /// The connectivity of `mesh` from the arrays an earlier [`Connectivity::new`] of the same
    /// mesh made (see [`into_arrays`](Self::into_arrays)), in O(1).
    ///
    /// Errors: `Topology` as `new`; `InvalidArgument` when the arrays do not fit the mesh.
    pub fn with_arrays(
        mesh: &'a TriMesh,
        vertex_out: &'a [u32],
        degree: &'a [u32],
    ) -> Result<Self> {
        let nv = mesh.num_vertices();
        if vertex_out.len() != nv || degree.len() != nv {
            return Err(Error::invalid_argument(
                "connectivity arrays of another mesh",
            ));
        }
        Ok(Connectivity {
            tris: mesh.triangles(),
            twin: mesh.twins()?,
            vertex_out: Cow::Borrowed(vertex_out),
            degree: Cow::Borrowed(degree),
        })
    }

    /// The per-vertex arrays (outgoing half-edge, triangle count), to rebuild with
    /// [`with_arrays`](Self::with_arrays).
    pub fn into_arrays(self) -> (Vec<u32>, Vec<u32>) {
        (self.vertex_out.into_owned(), self.degree.into_owned())
    }

    /// The twin of every half-edge, `NONE` on the boundary.
    pub fn twins(&self) -> &[u32] {
        self.twin
    }

    /// One outgoing half-edge per vertex (`NONE` for an isolated vertex); on the boundary, the
    /// boundary half-edge.
    pub fn vertex_out(&self) -> &[u32] {
        &self.vertex_out
    }

    /// The number of vertices.
    pub fn num_vertices(&self) -> usize {
        self.vertex_out.len()
    }

    /// The triangle across each edge of each triangle (edge `i` from corner `i` to `i + 1`),
    /// `NONE` on the boundary.
    pub fn neighbors(&self) -> Vec<[u32; 3]> {
        self.twin
            .chunks_exact(3)
            .map(|c| [c[0], c[1], c[2]].map(|h| if h == NONE { NONE } else { h / 3 }))
            .collect()
    }

    /// The one-ring of `v`.
    ///
    /// Errors: `InvalidArgument` for a vertex out of range; `Topology` when `v`'s triangles form
    /// more than one fan (a non-manifold vertex has no single ring).
    pub fn one_ring(&self, v: usize) -> Result<Ring> {
        let nv = self.num_vertices();
        if v >= nv {
            return Err(Error::invalid_argument(format!(
                "vertex {v} is out of range (0..{nv})"
            )));
        }
        let mut ring = Ring::default();
        let tris = self.tris;
        let mut last = NONE;
        for h in self.fan(v) {
            ring.vertices.push(target(tris, h));
            ring.triangles.push(h / 3);
            last = h;
        }
        if last != NONE && turn(self.twin, last) == NONE {
            ring.boundary = true;
            ring.vertices.push(origin(tris, next(next(last))));
        }
        if ring.triangles.len() != self.degree[v] as usize {
            return Err(Error::new(
                ErrorKind::Topology,
                format!(
                    "vertex {v} is non-manifold: its {} triangles form more than one fan",
                    self.degree[v]
                ),
            ));
        }
        Ok(ring)
    }

    /// Whether `v`'s triangles form one fan (an isolated vertex's none do too).
    pub fn is_one_fan(&self, v: usize) -> bool {
        let start = self.vertex_out[v];
        start == NONE || walks_one_fan(self.twin, start, self.degree[v] as usize)
    }

    /// The half-edges out of `v` counter-clockwise from its first one, through the fan that
    /// holds it: until the fan closes or meets the boundary, and never more than `v`'s
    /// triangles (a vertex of several fans walks one of them).
    fn fan(&self, v: usize) -> impl Iterator<Item = u32> + '_ {
        let start = self.vertex_out[v];
        let mut h = start;
        let mut left = self.degree[v] as usize;
        std::iter::from_fn(move || {
            if h == NONE || left == 0 {
                return None;
            }
            let out = h;
            left -= 1;
            let t = turn(self.twin, h);
            h = if t == start { NONE } else { t };
            Some(out)
        })
    }

    /// Every boundary loop as its vertices in order (the mesh's interior on the left of each
    /// step); a vertex where several fans meet appears once in each loop through it.
    pub fn boundary_loops(&self) -> Vec<Vec<u32>> {
        let tris = self.tris;
        let mut seen = vec![false; self.twin.len()];
        let mut loops = Vec::new();
        for h0 in 0..self.twin.len() as u32 {
            if self.twin[h0 as usize] != NONE || seen[h0 as usize] {
                continue;
            }
            let mut lp = Vec::new();
            let mut h = h0;
            while !seen[h as usize] {
                seen[h as usize] = true;
                lp.push(origin(tris, h));
                // The next boundary half-edge leaves target(h): turn around it until the
                // boundary.
                let mut e = next(h);
                while self.twin[e as usize] != NONE {
                    e = next(self.twin[e as usize]);
                }
                h = e;
            }
            loops.push(lp);
        }
        loops
    }
}

/// The edge list of the finite-volume edge structure: each undirected edge with its one or
/// two triangles, and each triangle's three edges.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct EdgeList {
    /// Endpoints, smaller first, edges sorted by them.
    pub vertices: Vec<[u32; 2]>,
    /// The triangle on the left of `vertices[0] → vertices[1]` (or the only one) first, the
    /// other second (`NONE` on the boundary).
    pub triangles: Vec<[u32; 2]>,
    /// For triangle `t`, the edge of each of its half-edges (corner `i` to `i + 1`).
    pub of_triangle: Vec<[u32; 3]>,
}

/// The edges of `mesh` with their triangles, in O(n).
///
/// Errors: `Topology` for an edge with more than two triangles (named).
pub fn edge_list(mesh: &TriMesh) -> Result<EdgeList> {
    let tris = mesh.triangles();
    let groups = EdgeGroups::new(mesh);
    let mut vertices = Vec::with_capacity(groups.len());
    let mut triangles = Vec::with_capacity(groups.len());
    let mut of_triangle = vec![[NONE; 3]; tris.len()];
    for (e, g) in groups.iter().enumerate() {
        let (a, b) = (origin(tris, g[0]), target(tris, g[0]));
        let (lo, hi) = (a.min(b), a.max(b));
        if g.len() > 2 {
            return Err(Error::new(
                ErrorKind::Topology,
                format!("edge ({lo}, {hi}) has {} triangles", g.len()),
            ));
        }
        let left = g.iter().position(|&h| origin(tris, h) == lo).unwrap_or(0);
        let first = g[left];
        let second = g.get(1 - left).copied().filter(|_| g.len() == 2);
        vertices.push([lo, hi]);
        triangles.push([first / 3, second.map_or(NONE, |h| h / 3)]);
        for &h in g {
            of_triangle[(h / 3) as usize][(h % 3) as usize] = e as u32;
        }
    }
    Ok(EdgeList {
        vertices,
        triangles,
        of_triangle,
    })
}

/// The half-edge that leaves the vertex half-edge `h` leaves next counter-clockwise (`NONE` at
/// the boundary): the twin of the previous half-edge of `h`'s triangle, which ends there.
fn turn(twin: &[u32], h: u32) -> u32 {
    twin[next(next(h)) as usize]
}

/// Whether the `degree` triangles around the vertex that half-edge `start` leaves form one fan
/// (edge to edge, round the vertex or from one boundary edge to another): walked from `start`
/// counter-clockwise, and where that meets the boundary, clockwise from it too. Without the
/// connectivity's arrays: for a caller that holds each vertex's triangles already.
pub(crate) fn walks_one_fan(twin: &[u32], start: u32, degree: usize) -> bool {
    let mut walked = 1;
    let mut h = start;
    loop {
        let t = turn(twin, h);
        if t == start {
            return walked == degree;
        }
        if t == NONE || walked > degree {
            break;
        }
        h = t;
        walked += 1;
    }
    // Clockwise: the twin ends at the vertex, and the next half-edge of its triangle leaves it.
    h = start;
    while twin[h as usize] != NONE && walked <= degree {
        h = next(twin[h as usize]);
        walked += 1;
    }
    walked == degree
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A square split into four triangles around a centre vertex 4.
    fn fan() -> TriMesh {
        TriMesh::new(
            2,
            vec![0., 0., 1., 0., 1., 1., 0., 1., 0.5, 0.5],
            vec![[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]],
        )
        .unwrap()
    }

    #[test]
    fn rings_loops_and_edges() {
        let m = fan();
        let c = Connectivity::new(&m).unwrap();
        let r = c.one_ring(4).unwrap();
        assert!(!r.boundary);
        assert_eq!(r.triangles.len(), 4);
        // Counter-clockwise: each next vertex is the following corner of the square.
        for k in 0..4 {
            assert_eq!((r.vertices[k] + 1) % 4, r.vertices[(k + 1) % 4]);
        }
        let r = c.one_ring(0).unwrap();
        assert!(r.boundary);
        assert_eq!(r.vertices, vec![1, 4, 3]);
        assert_eq!(r.triangles, vec![0, 3]);
        assert_eq!(c.boundary_loops(), vec![vec![0, 1, 2, 3]]);
        assert_eq!(c.neighbors()[0], [NONE, 1, 3]);
        let e = edge_list(&fan()).unwrap();
        assert_eq!(e.vertices.len(), 8);
        let k = e.vertices.iter().position(|&v| v == [0, 4]).unwrap();
        assert_eq!(e.triangles[k], [3, 0]);
        assert_eq!(e.of_triangle[0][2], k as u32);
        let vt = crate::mesh::edges::vertex_triangles(fan().triangles(), 5);
        assert_eq!(vt[4], vec![0, 1, 2, 3]);
        assert!(c.one_ring(9).is_err());
    }

    #[test]
    fn a_pinch_vertex_has_no_ring() {
        // Two triangles touching at vertex 0 only.
        let m = TriMesh::new(
            2,
            vec![0., 0., 1., 0., 1., 1., -1., 0., -1., -1.],
            vec![[0, 1, 2], [0, 3, 4]],
        )
        .unwrap();
        let c = Connectivity::new(&m).unwrap();
        assert_eq!(c.one_ring(0).unwrap_err().kind(), ErrorKind::Topology);
        assert_eq!(c.boundary_loops().len(), 2);
    }
}
