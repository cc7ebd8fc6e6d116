//! Polygonal faces as read from a file, and their conversion to a triangle mesh.

use crate::error::{Error, Result};
use crate::geom::polygon::{Outcome, edge_key, triangulate_face};
use crate::mesh::{MAX_COUNT, TriMesh};
use std::collections::HashSet;

/// Vertices and polygonal faces (CSR), with the file line of each face for messages.
#[derive(Debug, Default)]
pub struct FaceSoup {
    /// 2 or 3.
    pub dim: usize,
    /// `dim` values per vertex.
    pub coords: Vec<f64>,
    /// Vertex indices of all faces, checked to be in range; a reader pushes a face's indices
    /// here, then calls [`end_face`](Self::end_face).
    pub indices: Vec<u32>,
    /// Face `f` is `indices[offsets[f]..offsets[f + 1]]`; empty while every face is a
    /// triangle (face `f` is then `indices[3 * f..3 * f + 3]`), which spares a word per face
    /// of the common all-triangle file.
    offsets: Vec<usize>,
    /// Faces ended so far.
    num_faces: usize,
}

impl FaceSoup {
    /// An empty soup of dimension `dim`.
    pub fn new(dim: usize) -> Self {
        FaceSoup {
            dim,
            coords: Vec::new(),
            indices: Vec::new(),
            offsets: Vec::new(),
            num_faces: 0,
        }
    }

    /// The number of vertices so far.
    pub fn num_vertices(&self) -> usize {
        self.coords.len() / self.dim
    }

    /// Appends a vertex, or fails when the vertex count would pass the ABI's limit.
    pub fn push_vertex(&mut self, p: &[f64], line: usize) -> Result<()> {
        if self.num_vertices() >= MAX_COUNT {
            return Err(Error::limit(format!(
                "line {line}: more than {MAX_COUNT} vertices"
            )));
        }
        self.coords.extend_from_slice(p);
        Ok(())
    }

    /// Closes the face made of the indices pushed since the last one: consecutive repeats are
    /// dropped (a closing vertex equal to the first, say); fewer than three distinct vertices or
    /// a vertex met twice is a parse error on `line`.
    pub fn end_face(&mut self, line: usize) -> Result<()> {
        let start = self.offsets.last().copied().unwrap_or(3 * self.num_faces);
        let mut k = start;
        for i in start..self.indices.len() {
            if k > start && self.indices[k - 1] == self.indices[i] {
                continue;
            }
            self.indices[k] = self.indices[i];
            k += 1;
        }
        while k - start > 1 && self.indices[k - 1] == self.indices[start] {
            k -= 1;
        }
        self.indices.truncate(k);
        let face = &self.indices[start..];
        if face.len() < 3 {
            return Err(Error::parse(format!(
                "line {line}: a face needs at least 3 distinct vertices, this one has {}",
                face.len()
            )));
        }
        if face.len() > 3 {
            let mut seen: Vec<u32> = face.to_vec();
            seen.sort_unstable();
            if let Some(w) = seen.windows(2).find(|w| w[0] == w[1]) {
                return Err(Error::parse(format!(
                    "line {line}: the face visits vertex {} twice",
                    w[0]
                )));
            }
        }
        if face.len() > 3 && self.offsets.is_empty() {
            self.offsets = (0..=self.num_faces).map(|f| 3 * f).collect();
        }
        self.close_face();
        Ok(())
    }

    /// Appends a triangle known to have three distinct vertices in range.
    pub fn push_triangle(&mut self, t: [u32; 3]) {
        self.indices.extend_from_slice(&t);
        self.close_face();
    }

    /// Counts the face whose indices end the list (and records where it ends, once a polygon
    /// made the offsets necessary).
    fn close_face(&mut self) {
        if !self.offsets.is_empty() {
            self.offsets.push(self.indices.len());
        }
        self.num_faces += 1;
    }

    /// The triangle mesh: triangles stay as they are; larger faces are split into triangles
    /// that keep the face's winding, are not inverted, and add no edge between two vertices
    /// that are already joined (a centroid vertex is appended in the rare face where that
    /// needs one).
    pub fn into_mesh(self) -> Result<TriMesh> {
        self.build(false).map(|(m, _)| m)
    }

    /// [`into_mesh`](Self::into_mesh), with the face each triangle comes from.
    pub fn into_mesh_tracked(self) -> Result<(TriMesh, Vec<u32>)> {
        self.build(true)
    }

    fn build(mut self, track: bool) -> Result<(TriMesh, Vec<u32>)> {
        let nf = self.num_faces;
        let face = |s: &FaceSoup, f: usize| s.offsets[f]..s.offsets[f + 1];
        let polygons = !self.offsets.is_empty();
        let num_tris: usize = if polygons {
            (0..nf).map(|f| face(&self, f).len() - 2).sum()
        } else {
            nf
        };
        if num_tris > MAX_COUNT {
            return Err(Error::limit(format!(
                "{num_tris} triangles exceed the limit of {MAX_COUNT}"
            )));
        }
        let mut tris: Vec<[u32; 3]> = Vec::with_capacity(num_tris);
        if !polygons {
            tris.extend(self.indices.chunks_exact(3).map(|c| [c[0], c[1], c[2]]));
            let from = if track {
                (0..nf as u32).collect()
            } else {
                Vec::new()
            };
            return Ok((
                TriMesh::from_parts_unchecked(self.dim, self.coords, tris),
                from,
            ));
        }
        let mut from: Vec<u32> = Vec::with_capacity(num_tris);
        let mut edges: HashSet<u64> = HashSet::with_capacity(self.indices.len());
        for f in 0..nf {
            let ids = &self.indices[face(&self, f)];
            for i in 0..ids.len() {
                edges.insert(edge_key(ids[i], ids[(i + 1) % ids.len()]));
            }
        }
        let dim = self.dim;
        for f in 0..nf {
            let r = face(&self, f);
            if r.len() == 3 {
                let c = &self.indices[r];
                tris.push([c[0], c[1], c[2]]);
                if track {
                    from.push(f as u32);
                }
                continue;
            }
            let ids: Vec<u32> = self.indices[r].to_vec();
            let pts: Vec<[f64; 3]> = ids
                .iter()
                .map(|&v| {
                    let p = &self.coords[v as usize * dim..][..dim];
                    [p[0], p[1], if dim == 3 { p[2] } else { 0.0 }]
                })
                .collect();
            let coords = &mut self.coords;
            let outcome = triangulate_face(&ids, &pts, &mut edges, &mut tris, |c| {
                let id = (coords.len() / dim) as u32;
                coords.extend_from_slice(&c[..dim]);
                id
            });
            if outcome == Outcome::CentroidFan && self.coords.len() / dim > MAX_COUNT {
                return Err(Error::limit(format!("more than {MAX_COUNT} vertices")));
            }
            if track {
                from.resize(tris.len(), f as u32);
            }
        }
        if tris.len() > MAX_COUNT {
            return Err(Error::limit(format!(
                "{} triangles exceed the limit of {MAX_COUNT}",
                tris.len()
            )));
        }
        Ok((
            TriMesh::from_parts_unchecked(self.dim, self.coords, tris),
            from,
        ))
    }
}

/// The triangles of a triangle strip, every other one reversed so that all keep the strip's
/// orientation; those naming a vertex twice (strips use them to turn) are left out.
pub fn strip_triangles(strip: &[u32]) -> impl Iterator<Item = [u32; 3]> + '_ {
    (2..strip.len()).filter_map(move |k| {
        let (a, b, c) = (strip[k - 2], strip[k - 1], strip[k]);
        if a == b || b == c || a == c {
            None
        } else if k % 2 == 0 {
            Some([a, b, c])
        } else {
            Some([b, a, c])
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::topology;

    /// A closed cube of six quads, which fan triangulation keeps simple but whose diagonals a
    /// careless splitter could duplicate when two faces are told to share one.
    #[test]
    fn quad_cube_has_the_polygon_euler_characteristic() {
        let mut s = FaceSoup::new(3);
        for i in 0..8 {
            s.push_vertex(
                &[(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64],
                1,
            )
            .unwrap();
        }
        for f in [
            [0, 2, 3, 1],
            [4, 5, 7, 6],
            [0, 1, 5, 4],
            [2, 6, 7, 3],
            [0, 4, 6, 2],
            [1, 3, 7, 5],
        ] {
            s.indices.extend_from_slice(&f);
            s.end_face(1).unwrap();
        }
        let m = s.into_mesh().unwrap();
        let t = topology(&m);
        assert_eq!(
            (
                m.num_triangles(),
                t.euler_characteristic,
                t.num_nonmanifold_edges
            ),
            (12, 2, 0)
        );
        assert!(t.is_closed && t.is_consistently_oriented);
    }

    #[test]
    fn faces_sharing_a_would_be_diagonal() {
        // The quad 0-1-2-3 may not take diagonal 1-3: the triangle 1-5-3 has it as an edge.
        let mut s = FaceSoup::new(2);
        for p in [[0., 0.], [2., 0.], [2., 2.], [0., 2.], [-1., 3.], [1., 1.]] {
            s.push_vertex(&p, 1).unwrap();
        }
        s.indices.extend_from_slice(&[0, 1, 2, 3]);
        s.end_face(1).unwrap();
        s.indices.extend_from_slice(&[1, 5, 3]);
        s.end_face(2).unwrap();
        let m = s.into_mesh().unwrap();
        assert!(
            m.triangles()[..2]
                .iter()
                .all(|t| !(t.contains(&1) && t.contains(&3)))
        );
    }

    #[test]
    fn bad_faces() {
        let mut s = FaceSoup::new(2);
        s.indices.extend_from_slice(&[0, 1, 1]);
        assert!(s.end_face(4).unwrap_err().message().starts_with("line 4"));
        let mut s = FaceSoup::new(2);
        s.indices.extend_from_slice(&[0, 1, 2, 1, 3]);
        assert!(s.end_face(5).unwrap_err().message().contains("twice"));
        let mut s = FaceSoup::new(2);
        s.indices.extend_from_slice(&[0, 1, 2, 0]);
        s.end_face(6).unwrap();
        assert_eq!(s.indices, vec![0, 1, 2]);
    }
}
