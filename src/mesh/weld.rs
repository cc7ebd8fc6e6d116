//! Consolidation of polygon soups: vertices at one position merged, triangles that collapse or
//! repeat removed, unused vertices dropped on request.

use super::{NONE, TriMesh};
use crate::error::{Error, Result};
use crate::graph::UnionFind;
use std::collections::HashMap;

/// What [`weld`] changed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct WeldReport {
    /// Vertices merged into another one (input vertices − distinct positions kept).
    pub merged_vertices: usize,
    /// Triangles removed because two of their corners became one vertex.
    pub degenerate_triangles: usize,
    /// Triangles removed because an earlier triangle has the same three vertices (in either
    /// orientation).
    pub duplicate_triangles: usize,
    /// Vertices removed because no triangle uses them (only when asked).
    pub isolated_vertices: usize,
}

/// A welded mesh and how it relates to the input.
#[derive(Debug, Clone)]
pub struct Welded {
    /// The consolidated mesh.
    pub mesh: TriMesh,
    /// Counts of what changed.
    pub report: WeldReport,
    /// For each input vertex, its vertex in `mesh` (`NONE` when it was isolated and removed).
    pub vertex_map: Vec<u32>,
    /// For each triangle of `mesh`, the input triangle it is.
    pub kept_triangles: Vec<u32>,
}

/// Merges vertices closer than `tolerance`, then removes the triangles that lose a corner and
/// the repeated ones.
///
/// `tolerance == 0` merges exactly equal positions (−0 and +0 are equal) in expected O(n) by
/// hashing. A positive tolerance merges every pair of vertices at distance below it, and
/// whatever chains of such pairs join (so a cluster may span more than `tolerance`); it runs
/// in expected O(n) on a grid of cells of that size. A merged vertex takes the position of the
/// lowest-numbered vertex of its cluster, so no coordinate is invented. Vertices are numbered
/// by their first input vertex and triangles keep their input order and corner order.
/// Triangles of zero area whose three corners stay distinct are kept: they are valid
/// topology, and the repair tools deal with them.
///
/// ```
/// use umesh::{TriMesh, mesh::weld};
/// // Two triangles of a soup sharing an edge by position only.
/// let soup = TriMesh::new(2, vec![0.,0., 1.,0., 0.,1.,  1.,0., 1.,1., 0.,1.],
///                         vec![[0,1,2], [3,4,5]]).unwrap();
/// let w = weld(&soup, 0.0, true).unwrap();
/// assert_eq!((w.mesh.num_vertices(), w.report.merged_vertices), (4, 2));
/// assert_eq!(w.mesh.triangles(), &[[0, 1, 2], [1, 3, 2]]);
/// ```
///
/// Errors: `InvalidArgument` for a negative or non-finite tolerance.
pub fn weld(mesh: &TriMesh, tolerance: f64, remove_isolated: bool) -> Result<Welded> {
    if !(tolerance >= 0.0 && tolerance.is_finite()) {
        return Err(Error::invalid_argument(format!(
            "tolerance is {tolerance}; it must be finite and >= 0"
        )));
    }
    let dim = mesh.dim();
    let nv = mesh.num_vertices();
    let rep = if tolerance == 0.0 {
        exact_representatives(mesh.coords(), dim)
    } else {
        near_representatives(mesh.coords(), dim, tolerance)
    };

    // Triangles after merging: collapsed ones go, then repeats of a vertex set go.
    let mut report = WeldReport::default();
    let mut tris: Vec<[u32; 3]> = Vec::with_capacity(mesh.num_triangles());
    let mut kept: Vec<u32> = Vec::with_capacity(mesh.num_triangles());
    for (t, tri) in mesh.triangles().iter().enumerate() {
        let r = tri.map(|v| rep[v as usize]);
        if r[0] == r[1] || r[1] == r[2] || r[0] == r[2] {
            report.degenerate_triangles += 1;
            continue;
        }
        tris.push(r);
        kept.push(t as u32);
    }
    let unique = first_of_each_vertex_set(&tris, nv);
    if unique.len() < tris.len() {
        report.duplicate_triangles = tris.len() - unique.len();
        tris = unique.iter().map(|&i| tris[i as usize]).collect();
        kept = unique.iter().map(|&i| kept[i as usize]).collect();
    }

    // Number the kept vertices in input order.
    let mut used = vec![!remove_isolated; nv];
    if remove_isolated {
        for t in &tris {
            for &v in t {
                used[v as usize] = true;
            }
        }
    }
    let mut new_index = vec![NONE; nv];
    let mut coords = Vec::with_capacity(mesh.coords().len());
    for v in 0..nv {
        if rep[v] as usize == v && used[v] {
            new_index[v] = (coords.len() / dim) as u32;
            coords.extend_from_slice(mesh.point(v));
        }
    }
    let num_new = coords.len() / dim;
    let distinct = (0..nv).filter(|&v| rep[v] as usize == v).count();
    report.merged_vertices = nv - distinct;
    report.isolated_vertices = distinct - num_new;
    for t in &mut tris {
        *t = t.map(|v| new_index[v as usize]);
    }
    let vertex_map: Vec<u32> = (0..nv).map(|v| new_index[rep[v] as usize]).collect();
    Ok(Welded {
        mesh: TriMesh::from_parts_unchecked(dim, coords, tris),
        report,
        vertex_map,
        kept_triangles: kept,
    })
}

/// Welds a triangle soup while it is read (STL): each corner is looked up by its exact
/// position as it arrives, so the soup itself is never stored. The result equals
/// [`weld`]`(soup, 0.0, true)` of the whole soup.
pub struct SoupWelder {
    coords: Vec<f64>,
    tris: Vec<[u32; 3]>,
    table: Vec<u32>,
    corners: usize,
    degenerate: usize,
}

impl SoupWelder {
    /// A welder expecting about `triangles` triangles (a hint, not a limit).
    pub fn with_capacity(triangles: usize) -> Self {
        // Closed surfaces have about half as many vertices as triangles.
        let vertices = triangles / 2 + 16;
        SoupWelder {
            coords: Vec::with_capacity(3 * vertices),
            tris: Vec::with_capacity(triangles),
            table: vec![NONE; (2 * vertices).next_power_of_two()],
            corners: 0,
            degenerate: 0,
        }
    }

    fn vertex(&mut self, p: &[f64; 3]) -> u32 {
        self.corners += 1;
        let (slot, w) = probe(&self.table, &self.coords, 3, p);
        if w != NONE {
            return w;
        }
        let id = (self.coords.len() / 3) as u32;
        self.coords.extend_from_slice(p);
        self.table[slot] = id;
        if 2 * (id as usize + 1) > self.table.len() {
            // Keep the load under one half: rebuild at twice the size.
            let mut table = vec![NONE; 2 * self.table.len()];
            for v in 0..=id as usize {
                let q = [
                    self.coords[3 * v],
                    self.coords[3 * v + 1],
                    self.coords[3 * v + 2],
                ];
                let (s, _) = probe(&table, &self.coords, 3, &q);
                table[s] = v as u32;
            }
            self.table = table;
        }
        id
    }

    /// The number of vertices so far.
    pub fn num_vertices(&self) -> usize {
        self.coords.len() / 3
    }

    /// Adds a triangle by its corner positions (finite, checked by the caller).
    pub fn push(&mut self, corners: [[f64; 3]; 3]) {
        let t = corners.map(|p| self.vertex(&p));
        if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
            self.degenerate += 1;
        } else {
            self.tris.push(t);
        }
    }

    /// The welded mesh (repeated triangles and vertices only collapsed triangles used removed)
    /// and what welding did.
    pub fn finish(self) -> (TriMesh, WeldReport) {
        let SoupWelder {
            mut coords,
            mut tris,
            corners,
            degenerate,
            ..
        } = self;
        drop(self.table);
        let nv = coords.len() / 3;
        let mut report = WeldReport {
            merged_vertices: corners - nv,
            degenerate_triangles: degenerate,
            ..WeldReport::default()
        };
        let unique = first_of_each_vertex_set(&tris, nv);
        if unique.len() < tris.len() {
            report.duplicate_triangles = tris.len() - unique.len();
            tris = unique.iter().map(|&i| tris[i as usize]).collect();
        }
        let used = super::edges::referenced_vertices(&tris, nv);
        if used.iter().any(|u| !u) {
            // Vertices that only collapsed triangles had: drop them, keeping the order.
            let mut new_index = vec![NONE; nv];
            let mut k = 0;
            for v in 0..nv {
                if used[v] {
                    new_index[v] = k as u32;
                    coords.copy_within(3 * v..3 * v + 3, 3 * k);
                    k += 1;
                }
            }
            coords.truncate(3 * k);
            for t in &mut tris {
                *t = t.map(|v| new_index[v as usize]);
            }
            report.isolated_vertices = nv - k;
        }
        (TriMesh::from_parts_unchecked(3, coords, tris), report)
    }
}

/// The bits of a coordinate with −0 taken as +0, so equal values hash alike.
fn key_bits(x: f64) -> u64 {
    if x == 0.0 { 0 } else { x.to_bits() }
}

/// The slot of position `p` in an open-addressing `table` of vertex indices into `coords`
/// (`dim` per vertex): where it is (and its vertex), or the empty slot where it would go
/// (and `NONE`).
fn probe(table: &[u32], coords: &[f64], dim: usize, p: &[f64]) -> (usize, u32) {
    let mask = table.len() - 1;
    let mut h: u64 = 0x9e37_79b9_7f4a_7c15;
    for &x in p {
        h = (h ^ key_bits(x)).wrapping_mul(0xff51_afd7_ed55_8ccd);
        h ^= h >> 29;
    }
    let mut slot = (h as usize) & mask;
    loop {
        let w = table[slot];
        if w == NONE || coords[dim * w as usize..dim * (w as usize + 1)] == *p {
            return (slot, w);
        }
        slot = (slot + 1) & mask;
    }
}

/// For each vertex, the lowest-numbered vertex at exactly its position.
fn exact_representatives(coords: &[f64], dim: usize) -> Vec<u32> {
    let nv = coords.len() / dim;
    let mut table = vec![NONE; (2 * nv).next_power_of_two().max(16)];
    let mut rep = vec![0u32; nv];
    for v in 0..nv {
        let (slot, w) = probe(&table, coords, dim, &coords[v * dim..(v + 1) * dim]);
        rep[v] = if w == NONE {
            table[slot] = v as u32;
            v as u32
        } else {
            w
        };
    }
    rep
}

/// For each vertex, the lowest-numbered vertex of its cluster: vertices joined by chains of
/// pairs closer than `tol`.
fn near_representatives(coords: &[f64], dim: usize, tol: f64) -> Vec<u32> {
    let nv = coords.len() / dim;
    let cell = |v: usize| -> [i64; 3] {
        let mut c = [0i64; 3];
        for (k, slot) in c.iter_mut().enumerate().take(dim) {
            // Saturating conversion: far-out cells merge, which costs time, never correctness.
            *slot = (coords[v * dim + k] / tol).floor() as i64;
        }
        c
    };
    let mut cells: HashMap<[i64; 3], Vec<u32>> = HashMap::with_capacity(nv);
    for v in 0..nv {
        cells.entry(cell(v)).or_default().push(v as u32);
    }
    let mut uf = UnionFind::new(nv);
    let tol2 = tol * tol;
    let close = |a: usize, b: usize| {
        let d2: f64 = (0..dim)
            .map(|k| coords[a * dim + k] - coords[b * dim + k])
            .map(|d| d * d)
            .sum();
        d2 < tol2
    };
    let span: &[i64] = &[-1, 0, 1];
    let zs: &[i64] = if dim == 3 { span } else { &[0] };
    for v in 0..nv {
        let c = cell(v);
        for &dx in span {
            for &dy in span {
                for &dz in zs {
                    let n = [
                        c[0].saturating_add(dx),
                        c[1].saturating_add(dy),
                        c[2].saturating_add(dz),
                    ];
                    if let Some(list) = cells.get(&n) {
                        for &w in list {
                            if (w as usize) < v && close(v, w as usize) {
                                uf.union(v as u32, w);
                            }
                        }
                    }
                }
            }
        }
    }
    let mut lowest = vec![NONE; nv];
    let mut rep = vec![0u32; nv];
    for (v, slot) in rep.iter_mut().enumerate() {
        let r = uf.find(v as u32) as usize;
        if lowest[r] == NONE {
            lowest[r] = v as u32;
        }
        *slot = lowest[r];
    }
    rep
}

/// Indices of the triangles whose vertex set no earlier triangle has, in order: a counting
/// sort by smallest vertex, then a scan of each (valence-sized) bucket.
pub(crate) fn first_of_each_vertex_set(tris: &[[u32; 3]], nv: usize) -> Vec<u32> {
    let sorted = |t: &[u32; 3]| {
        let mut s = *t;
        s.sort_unstable();
        s
    };
    let mut start = vec![0u32; nv + 1];
    for t in tris {
        start[sorted(t)[0] as usize + 1] += 1;
    }
    for v in 0..nv {
        start[v + 1] += start[v];
    }
    let mut fill = start.clone();
    let mut order = vec![0u32; tris.len()];
    for (i, t) in tris.iter().enumerate() {
        let s = &mut fill[sorted(t)[0] as usize];
        order[*s as usize] = i as u32;
        *s += 1;
    }
    let mut duplicate = vec![false; tris.len()];
    for v in 0..nv {
        let bucket = &order[start[v] as usize..start[v + 1] as usize];
        for (k, &i) in bucket.iter().enumerate() {
            let si = sorted(&tris[i as usize]);
            // Buckets are in increasing triangle order, so the first of a set comes first.
            if bucket[..k]
                .iter()
                .any(|&j| !duplicate[j as usize] && sorted(&tris[j as usize]) == si)
            {
                duplicate[i as usize] = true;
            }
        }
    }
    (0..tris.len() as u32)
        .filter(|&i| !duplicate[i as usize])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn soup(m: &TriMesh) -> TriMesh {
        let mut coords = Vec::new();
        let mut tris = Vec::new();
        for (t, tri) in m.triangles().iter().enumerate() {
            for &v in tri {
                coords.extend_from_slice(m.point(v as usize));
            }
            let b = 3 * t as u32;
            tris.push([b, b + 1, b + 2]);
        }
        TriMesh::new(m.dim(), coords, tris).unwrap()
    }

    #[test]
    fn exact_weld_restores_a_tetrahedron() {
        let m = TriMesh::new(
            3,
            vec![0., 0., 0., 1., 0., 0., 0., 1., 0., 0., 0., 1.],
            vec![[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]],
        )
        .unwrap();
        let w = weld(&soup(&m), 0.0, true).unwrap();
        assert_eq!(w.mesh.num_vertices(), 4);
        assert_eq!(w.report.merged_vertices, 8);
        assert_eq!(crate::mesh::topology(&w.mesh).genus, Some(0));
        assert_eq!(w.kept_triangles, vec![0, 1, 2, 3]);
    }

    #[test]
    fn the_streaming_welder_equals_weld() {
        let m = TriMesh::new(
            3,
            vec![0., 0., 0., 1., 0., 0., 0., 1., 0., 0., 0., 1., -0., 0., 0.],
            vec![
                [0, 2, 1],
                [0, 1, 3],
                [1, 2, 3],
                [0, 3, 2],
                [4, 2, 1],
                [0, 4, 3],
            ],
        )
        .unwrap();
        let s = soup(&m);
        let mut w = SoupWelder::with_capacity(0);
        for t in s.triangles() {
            w.push(t.map(|v| s.point3(v as usize)));
        }
        let (mesh, report) = w.finish();
        let reference = weld(&s, 0.0, true).unwrap();
        assert_eq!(mesh, reference.mesh);
        assert_eq!(report, reference.report);
        assert_eq!(
            (report.duplicate_triangles, report.degenerate_triangles),
            (1, 1)
        );
    }

    #[test]
    fn tolerance_collapses_and_duplicates() {
        // Vertex 3 is within 0.01 of vertex 1: triangle 1 collapses; triangle 2 repeats 0
        // reversed.
        let m = TriMesh::new(
            2,
            vec![0., 0., 1., 0., 0., 1., 1.005, 0., 5., 5.],
            vec![[0, 1, 2], [1, 3, 2], [2, 1, 0], [0, 1, 4]],
        )
        .unwrap();
        let w = weld(&m, 0.01, false).unwrap();
        assert_eq!(
            w.report,
            WeldReport {
                merged_vertices: 1,
                degenerate_triangles: 1,
                duplicate_triangles: 1,
                isolated_vertices: 0
            }
        );
        assert_eq!(w.mesh.triangles(), &[[0, 1, 2], [0, 1, 3]]);
        assert_eq!(w.vertex_map, vec![0, 1, 2, 1, 3]);
        assert_eq!(w.kept_triangles, vec![0, 3]);
        // Exact welding merges nothing here; negative zero equals zero.
        let z = TriMesh::new(2, vec![0., 0., -0., 0., 1., 1.], vec![]).unwrap();
        assert_eq!(weld(&z, 0.0, false).unwrap().report.merged_vertices, 1);
        assert_eq!(weld(&z, 0.0, true).unwrap().mesh.num_vertices(), 0);
        assert!(weld(&m, -1.0, false).is_err() && weld(&m, f64::NAN, false).is_err());
    }
}
