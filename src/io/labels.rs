//! What mesh files carry beside vertices and triangles: markers of vertices, triangles and
//! edges (Triangle's boundary markers and region attributes, Gmsh's physical tags, CGNS
//! boundary conditions).

use crate::error::{Error, Result};
use crate::mesh::TriMesh;

/// Integer markers of a mesh's vertices, triangles and marked edges. Each array is empty
/// (no markers of that kind) or has one entry per vertex, triangle or listed edge.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Labels {
    /// One marker per vertex (Triangle's boundary markers), or empty.
    pub vertex_markers: Vec<i32>,
    /// One marker per triangle (Gmsh physical tags, Triangle region attributes, CGNS
    /// sections), or empty.
    pub triangle_markers: Vec<i32>,
    /// Marked edges as vertex pairs (Gmsh 2-node lines, Triangle segments, CGNS BAR_2
    /// boundary sections).
    pub edges: Vec<[u32; 2]>,
    /// One marker per entry of `edges`.
    pub edge_markers: Vec<i32>,
}

impl Labels {
    /// True when there is nothing beside the mesh.
    pub fn is_empty(&self) -> bool {
        self.vertex_markers.is_empty() && self.triangle_markers.is_empty() && self.edges.is_empty()
    }

    /// Checks the sizes and edge indices against `mesh`.
    pub fn check(&self, mesh: &TriMesh) -> Result<()> {
        let size = |len: usize, n: usize, what: &str| {
            if len != 0 && len != n {
                Err(Error::invalid_input(format!(
                    "{len} {what} markers for {n} {what}s"
                )))
            } else {
                Ok(())
            }
        };
        size(self.vertex_markers.len(), mesh.num_vertices(), "vertex")?;
        size(
            self.triangle_markers.len(),
            mesh.num_triangles(),
            "triangle",
        )?;
        if self.edge_markers.len() != self.edges.len() {
            return Err(Error::invalid_input(format!(
                "{} edge markers for {} edges",
                self.edge_markers.len(),
                self.edges.len()
            )));
        }
        let nv = mesh.num_vertices() as u32;
        if let Some(i) = self
            .edges
            .iter()
            .position(|e| e[0] >= nv || e[1] >= nv || e[0] == e[1])
        {
            return Err(Error::invalid_input(format!(
                "marked edge {i} ({}, {}) is not an edge between two of the {nv} vertices",
                self.edges[i][0], self.edges[i][1]
            )));
        }
        Ok(())
    }

    /// The labels after vertices are renumbered by `vertex_map` (old → new, `NONE` for a removed
    /// vertex) and triangles are kept by `kept_triangles` (new → old). Edges losing a vertex or
    /// collapsing to a point are dropped.
    pub fn remap(
        &self,
        vertex_map: &[u32],
        num_new_vertices: usize,
        kept_triangles: &[u32],
    ) -> Self {
        use crate::mesh::NONE;
        let mut vertex_markers = Vec::new();
        if !self.vertex_markers.is_empty() {
            vertex_markers = vec![0; num_new_vertices];
            // The first old vertex mapped to a new one gives its marker, unless a later one
            // has a non-zero marker where the first had none (a boundary marker wins).
            let mut set = vec![false; num_new_vertices];
            for (old, &new) in vertex_map.iter().enumerate() {
                if new == NONE {
                    continue;
                }
                let m = self.vertex_markers[old];
                let n = new as usize;
                if !set[n] || (vertex_markers[n] == 0 && m != 0) {
                    vertex_markers[n] = m;
                    set[n] = true;
                }
            }
        }
        let triangle_markers = if self.triangle_markers.is_empty() {
            Vec::new()
        } else {
            kept_triangles
                .iter()
                .map(|&t| self.triangle_markers[t as usize])
                .collect()
        };
        let mut edges = Vec::new();
        let mut edge_markers = Vec::new();
        for (e, &m) in self.edges.iter().zip(&self.edge_markers) {
            let (a, b) = (vertex_map[e[0] as usize], vertex_map[e[1] as usize]);
            if a != NONE && b != NONE && a != b {
                edges.push([a, b]);
                edge_markers.push(m);
            }
        }
        Labels {
            vertex_markers,
            triangle_markers,
            edges,
            edge_markers,
        }
    }

    /// The labels of a mesh made from this one by a repair: `vertex_origin` and
    /// `triangle_origin` give each new vertex and triangle its old one (new → old). A vertex
    /// split into copies gives each its marker; a marked edge goes to the first copies of its
    /// endpoints.
    pub fn gather(&self, vertex_origin: &[u32], triangle_origin: &[u32]) -> Labels {
        use crate::mesh::NONE;
        let pick = |m: &[i32], origin: &[u32]| -> Vec<i32> {
            if m.is_empty() {
                Vec::new()
            } else {
                origin.iter().map(|&o| m[o as usize]).collect()
            }
        };
        let num_old = vertex_origin
            .iter()
            .map(|&o| o as usize + 1)
            .max()
            .unwrap_or(0);
        let mut first = vec![NONE; num_old];
        for (new, &old) in vertex_origin.iter().enumerate().rev() {
            first[old as usize] = new as u32;
        }
        let at = |v: u32| first.get(v as usize).copied().unwrap_or(NONE);
        let mut edges = Vec::new();
        let mut edge_markers = Vec::new();
        for (e, &m) in self.edges.iter().zip(&self.edge_markers) {
            let (a, b) = (at(e[0]), at(e[1]));
            if a != NONE && b != NONE && a != b {
                edges.push([a, b]);
                edge_markers.push(m);
            }
        }
        Labels {
            vertex_markers: pick(&self.vertex_markers, vertex_origin),
            triangle_markers: pick(&self.triangle_markers, triangle_origin),
            edges,
            edge_markers,
        }
    }
}

/// A mesh as read from a file, with its markers and what the reader skipped.
#[derive(Debug, Clone)]
pub struct MeshFile {
    /// The triangles and their vertices.
    pub mesh: TriMesh,
    /// Vertex, triangle and edge markers found in the file.
    pub labels: Labels,
    /// Elements of other kinds (quads, tetrahedra, points …) that the reader skipped.
    pub skipped_elements: usize,
}

impl MeshFile {
    /// A file holding `mesh` alone.
    pub fn plain(mesh: TriMesh) -> Self {
        MeshFile {
            mesh,
            labels: Labels::default(),
            skipped_elements: 0,
        }
    }
}

/// Checks a triangle read from an element list: its vertices exist (`0..nv`) and are distinct,
/// as a `TriMesh` needs; the error names the element through `at`.
pub(crate) fn check_element(t: [u32; 3], nv: usize, at: impl Fn() -> String) -> Result<()> {
    if t.iter().any(|&v| v as usize >= nv) {
        return Err(Error::parse(format!(
            "{}: triangle ({}, {}, {}) names a vertex outside 0..{nv}",
            at(),
            t[0],
            t[1],
            t[2]
        )));
    }
    if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
        return Err(Error::parse(format!(
            "{}: triangle ({}, {}, {}) repeats a vertex",
            at(),
            t[0],
            t[1],
            t[2]
        )));
    }
    Ok(())
}
