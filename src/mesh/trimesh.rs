//! `TriMesh`: the one mesh structure, vertices and triangles as flat arrays.

use crate::error::{Error, ErrorKind, Result};
use crate::mesh::edges::{EdgeGroups, origin, target};
use std::sync::OnceLock;

/// Marks "no such element" in index arrays (a boundary half-edge's twin, say).
pub const NONE: u32 = u32::MAX;

/// The largest vertex or triangle count a mesh may have: counts cross the C ABI as `int32_t`.
pub const MAX_COUNT: usize = i32::MAX as usize;

/// A triangle mesh in 2D or 3D, stored as structure of arrays.
///
/// `coords` holds `dim` doubles per vertex, interleaved; `tris` holds three vertex indices
/// per triangle (counter-clockwise in 2D by convention, not enforced). Every index is in
/// range and no triangle repeats a vertex: the constructors check it, so every algorithm can
/// rely on it. Vertices referenced by no triangle are allowed.
///
/// ```
/// use umesh::TriMesh;
/// let m = TriMesh::new(2, vec![0.0, 0.0, 1.0, 0.0, 0.0, 1.0], vec![[0, 1, 2]]).unwrap();
/// assert_eq!((m.num_vertices(), m.num_triangles()), (3, 1));
/// ```
#[derive(Debug, Clone)]
pub struct TriMesh {
    dim: usize,
    coords: Vec<f64>,
    tris: Vec<[u32; 3]>,
    /// The twin of each half-edge (`NONE` on the boundary), built on first use and kept up to
    /// date by the operations that edit the mesh in place.
    twin: OnceLock<Vec<u32>>,
    /// Whether the boundary of this planar mesh turns left or goes straight everywhere.
    convex: OnceLock<bool>,
    /// The first triangle of a 2D mesh that is clockwise or degenerate, if any.
    not_ccw: OnceLock<Option<u32>>,
}

impl PartialEq for TriMesh {
    /// Meshes are equal when their dimension, coordinates and triangles are; caches do not count.
    fn eq(&self, other: &Self) -> bool {
        self.dim == other.dim && self.coords == other.coords && self.tris == other.tris
    }
}

impl TriMesh {
    /// A mesh from its coordinates and triangles, after checking them all.
    ///
    /// Errors: `InvalidArgument` when `dim` is not 2 or 3 or `coords.len()` is not a multiple of
    /// `dim`; `InvalidInput` for a NaN or infinite coordinate, an index out of range, or a
    /// triangle that repeats a vertex (the message names the vertex or triangle and the value);
    /// `Limit` for more than `i32::MAX` vertices or triangles.
    pub fn new(dim: usize, coords: Vec<f64>, tris: Vec<[u32; 3]>) -> Result<Self> {
        if dim != 2 && dim != 3 {
            return Err(Error::invalid_argument(format!(
                "dim is {dim}; it must be 2 or 3"
            )));
        }
        if coords.len() % dim != 0 {
            return Err(Error::invalid_argument(format!(
                "coords has {} values, not a multiple of dim = {dim}",
                coords.len()
            )));
        }
        let nv = coords.len() / dim;
        check_counts(nv, tris.len())?;
        check_coords(dim, &coords)?;
        check_triangles(nv, &tris)?;
        Ok(TriMesh {
            dim,
            coords,
            tris,
            twin: OnceLock::new(),
            convex: OnceLock::new(),
            not_ccw: OnceLock::new(),
        })
    }

    /// An empty mesh of dimension `dim` (2 or 3).
    pub fn empty(dim: usize) -> Self {
        assert!(dim == 2 || dim == 3, "dim must be 2 or 3");
        TriMesh {
            dim,
            coords: Vec::new(),
            tris: Vec::new(),
            twin: OnceLock::new(),
            convex: OnceLock::new(),
            not_ccw: OnceLock::new(),
        }
    }

    /// For code inside the crate that has established the invariants itself.
    pub(crate) fn from_parts_unchecked(dim: usize, coords: Vec<f64>, tris: Vec<[u32; 3]>) -> Self {
        debug_assert!(dim == 2 || dim == 3);
        debug_assert_eq!(coords.len() % dim, 0);
        debug_assert!(check_triangles(coords.len() / dim, &tris).is_ok());
        TriMesh {
            dim,
            coords,
            tris,
            twin: OnceLock::new(),
            convex: OnceLock::new(),
            not_ccw: OnceLock::new(),
        }
    }

    /// For code inside the crate that built the twins along with the triangles.
    pub(crate) fn from_parts_with_twins(
        dim: usize,
        coords: Vec<f64>,
        tris: Vec<[u32; 3]>,
        twin: Vec<u32>,
    ) -> Self {
        debug_assert_eq!(twin.len(), 3 * tris.len());
        let m = Self::from_parts_unchecked(dim, coords, tris);
        let _ = m.twin.set(twin);
        m
    }

    /// The twin of every half-edge (`h = 3*t + i` runs from corner `i` to corner `i + 1` of
    /// triangle `t`), `NONE` on the boundary; built in linear time on first use.
    ///
    /// Errors: `Topology` when an edge has more than two triangles or two triangles that
    /// traverse it the same way (the message names the edge).
    pub fn twins(&self) -> Result<&[u32]> {
        if let Some(t) = self.twin.get() {
            return Ok(t);
        }
        let t = build_twins(self)?;
        Ok(self.twin.get_or_init(|| t))
    }

    /// The twins as [`TriMesh::twins`] gives them, from the cache or built without filling it
    /// (for a pass that needs them once and should leave no memory with the mesh); `None`
    /// where `twins` errs.
    pub(crate) fn twins_once(&self) -> Option<std::borrow::Cow<'_, [u32]>> {
        match self.twin.get() {
            Some(t) => Some(std::borrow::Cow::Borrowed(t)),
            None => build_twins(self).ok().map(std::borrow::Cow::Owned),
        }
    }

    /// The first triangle that is clockwise or degenerate by the exact orientation test, for a
    /// 2D mesh (always `None` in 3D); cached.
    pub fn first_non_ccw_triangle(&self) -> Option<u32> {
        *self.not_ccw.get_or_init(|| {
            if self.dim != 2 {
                return None;
            }
            let p = |v: u32| [self.coords[2 * v as usize], self.coords[2 * v as usize + 1]];
            self.tris
                .iter()
                .position(|t| crate::geom::orient2d(p(t[0]), p(t[1]), p(t[2])) <= 0.0)
                .map(|t| t as u32)
        })
    }

    /// True when this is a 2D mesh with twins whose boundary turns left or goes straight at
    /// every boundary vertex (so a triangulation of a convex region); cached.
    pub fn is_convex_planar(&self) -> bool {
        *self.convex.get_or_init(|| {
            let Ok(twin) = self.twins() else { return false };
            if self.dim != 2 {
                return false;
            }
            let flat = self.tris.as_flattened();
            let p = |v: u32| [self.coords[2 * v as usize], self.coords[2 * v as usize + 1]];
            let next = |h: usize| if h % 3 == 2 { h - 2 } else { h + 1 };
            (0..twin.len()).filter(|&h| twin[h] == NONE).all(|h| {
                let mut e = next(h);
                while twin[e] != NONE {
                    e = next(twin[e] as usize);
                }
                crate::geom::orient2d(p(flat[h]), p(flat[next(h)]), p(flat[next(e)])) >= 0.0
            })
        })
    }

    /// The mesh's arrays for an in-place edit: coordinates, triangles and the twin cache (which
    /// the editor must leave consistent, or clear). Editors keep a convex boundary convex
    /// and counter-clockwise triangles counter-clockwise.
    pub(crate) fn edit(&mut self) -> (&mut Vec<f64>, &mut Vec<[u32; 3]>, &mut OnceLock<Vec<u32>>) {
        (&mut self.coords, &mut self.tris, &mut self.twin)
    }

    /// 2 or 3.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The number of vertices, referenced or not.
    pub fn num_vertices(&self) -> usize {
        self.coords.len() / self.dim
    }

    /// The number of triangles.
    pub fn num_triangles(&self) -> usize {
        self.tris.len()
    }

    /// All coordinates, `dim` per vertex.
    pub fn coords(&self) -> &[f64] {
        &self.coords
    }

    /// The coordinates of vertex `v`, `dim` values.
    pub fn point(&self, v: usize) -> &[f64] {
        &self.coords[v * self.dim..(v + 1) * self.dim]
    }

    /// Vertex `v` as a 3D point (z = 0 in 2D).
    pub fn point3(&self, v: usize) -> [f64; 3] {
        let p = self.point(v);
        [p[0], p[1], if self.dim == 3 { p[2] } else { 0.0 }]
    }

    /// All triangles, three vertex indices each.
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.tris
    }

    /// Takes the mesh apart into `(dim, coords, triangles)`.
    pub fn into_parts(self) -> (usize, Vec<f64>, Vec<[u32; 3]>) {
        (self.dim, self.coords, self.tris)
    }
}

/// Twins by a counting sort of half the half-edges on their smaller endpoint, so the pairing
/// is a scan of short contiguous runs. Anything unusual (an edge of more than two half-edges,
/// or two the same way) falls back to the edge grouping, which names the edge.
fn build_twins(mesh: &TriMesh) -> Result<Vec<u32>> {
    // Only the half-edges running from the larger endpoint to the smaller ("down") go into
    // buckets, one per smaller endpoint; each "up" half-edge then looks for its twin in the
    // bucket of its origin. That halves the scatter and the memory of a sort of every
    // half-edge. Anything not two opposite half-edges (a third on an edge, or two the same
    // way round) shows as a taken match, as a down half-edge left unmatched beside a matched
    // one of its edge, or as a repeated edge among the few left unmatched, and goes to the
    // general grouping, which names the edge.
    let tris = mesh.triangles();
    let nv = mesh.num_vertices();
    let nh = 3 * tris.len();
    if nh >= 1 << 31 {
        // The tag bit below needs it free in every half-edge index.
        return build_twins_grouped(mesh);
    }
    // The half-edges of triangle t, h = 3t + i from corner i to corner i + 1, unrolled.
    let sides = |t: &[u32; 3]| [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])];
    // Whether a half-edge runs down is as good as random where the triangles' order follows
    // no strip (a branch on it mispredicted on the rocker-arm some 40 % of the time), so the
    // passes are branch-free: an up half-edge adds zero to the bucket counts and is written
    // to a spare entry past the end through the spare counter `start[nv + 1]`, and a down
    // one is written past the end of the list of up half-edges, which it does not lengthen.
    let mut start = vec![0u32; nv + 2];
    for t in tris {
        for (a, b) in sides(t) {
            start[b as usize + 1] += (a > b) as u32;
        }
    }
    for v in 0..nv {
        start[v + 1] += start[v];
    }
    let num_down = start[nv] as usize;
    start[nv + 1] = num_down as u32;
    // Entry: (origin of the down half-edge, the half-edge), in the bucket of its target.
    let mut down = vec![(0u32, 0u32); num_down + 1];
    // The up half-edges, in the triangles' order (their ends are read again from there).
    let mut up = vec![0u32; nh - num_down + 1];
    let mut num_up = 0;
    for (t, tri) in tris.iter().enumerate() {
        for (i, (a, b)) in sides(tri).into_iter().enumerate() {
            let is_down = a > b;
            let h = (3 * t + i) as u32;
            let slot = if is_down { b as usize } else { nv + 1 };
            let s = &mut start[slot];
            down[*s as usize] = (a, h);
            *s += is_down as u32;
            up[num_up] = h;
            num_up += !is_down as usize;
        }
    }
    down.truncate(num_down);
    up.truncate(num_up);
    // Each bucket's fill moved its start to the next bucket's; shift back.
    for v in (1..=nv).rev() {
        start[v] = start[v - 1];
    }
    start[0] = 0;
    // A matched down half-edge is tagged in its bucket entry, which the scan has just read,
    // rather than tested in `twin`, which would be a cache miss per edge.
    const TAKEN: u32 = 1 << 31;
    let mut twin = vec![NONE; nh];
    let mut unmatched: Vec<(u32, u32)> = Vec::new();
    for &h in &up {
        let (a, b) = (origin(tris, h), target(tris, h));
        let bucket = &mut down[start[a as usize] as usize..start[a as usize + 1] as usize];
        let Some(k) = bucket.iter().position(|e| e.0 == b) else {
            unmatched.push((a, b));
            continue;
        };
        let d = bucket[k].1;
        if d & TAKEN != 0 {
            return build_twins_grouped(mesh);
        }
        bucket[k].1 |= TAKEN;
        twin[h as usize] = d;
        twin[d as usize] = h;
    }
    for v in 0..nv {
        let bucket = &down[start[v] as usize..start[v + 1] as usize];
        for &(o, d) in bucket {
            if d & TAKEN == 0 {
                // Left unmatched where another down half-edge of its edge matched: the edge
                // has three half-edges or more.
                if bucket.iter().any(|e| e.0 == o && e.1 & TAKEN != 0) {
                    return build_twins_grouped(mesh);
                }
                unmatched.push((v as u32, o));
            }
        }
    }
    unmatched.sort_unstable();
    if unmatched.windows(2).any(|w| w[0] == w[1]) {
        return build_twins_grouped(mesh);
    }
    Ok(twin)
}

fn build_twins_grouped(mesh: &TriMesh) -> Result<Vec<u32>> {
    let tris = mesh.triangles();
    let mut twin = vec![NONE; 3 * tris.len()];
    for g in EdgeGroups::new(mesh).iter() {
        let named = |what: &str| {
            let (a, b) = (origin(tris, g[0]), target(tris, g[0]));
            Error::new(ErrorKind::Topology, format!("edge ({a}, {b}) {what}"))
        };
        match g.len() {
            1 => {}
            2 if origin(tris, g[0]) != origin(tris, g[1]) => {
                twin[g[0] as usize] = g[1];
                twin[g[1] as usize] = g[0];
            }
            2 => return Err(named("is traversed the same way by both of its triangles")),
            k => return Err(named(&format!("has {k} triangles"))),
        }
    }
    Ok(twin)
}

fn check_counts(nv: usize, nt: usize) -> Result<()> {
    if nv > MAX_COUNT {
        return Err(Error::limit(format!(
            "{nv} vertices exceed the limit of {MAX_COUNT}"
        )));
    }
    if nt > MAX_COUNT {
        return Err(Error::limit(format!(
            "{nt} triangles exceed the limit of {MAX_COUNT}"
        )));
    }
    Ok(())
}

/// Every coordinate finite; the message names the vertex and the axis.
pub(crate) fn check_coords(dim: usize, coords: &[f64]) -> Result<()> {
    // Folded without a branch (which vectorises), then searched only when something is not
    // finite.
    if !coords.iter().fold(false, |w, c| w | !c.is_finite()) {
        return Ok(());
    }
    if let Some(i) = coords.iter().position(|c| !c.is_finite()) {
        return Err(Error::invalid_input(format!(
            "vertex {} has a non-finite {} coordinate ({})",
            i / dim,
            ["x", "y", "z"][i % dim],
            coords[i]
        )));
    }
    Ok(())
}

/// Every index below `nv` and no triangle with a repeated vertex.
pub(crate) fn check_triangles(nv: usize, tris: &[[u32; 3]]) -> Result<()> {
    // One branch-free pass tells whether anything is wrong; only then is the first culprit
    // looked for, to be named.
    let wrong = tris.iter().fold(false, |w, t| {
        w | (t[0] as usize >= nv)
            | (t[1] as usize >= nv)
            | (t[2] as usize >= nv)
            | (t[0] == t[1])
            | (t[1] == t[2])
            | (t[0] == t[2])
    });
    if !wrong {
        return Ok(());
    }
    for (t, tri) in tris.iter().enumerate() {
        for (c, &v) in tri.iter().enumerate() {
            if v as usize >= nv {
                return Err(Error::invalid_input(format!(
                    "triangle {t} corner {c}: vertex index {v} is out of range (num_vertices = {nv})"
                )));
            }
        }
        if tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2] {
            return Err(Error::invalid_input(format!(
                "triangle {t} repeats a vertex: ({}, {}, {})",
                tri[0], tri[1], tri[2]
            )));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ErrorKind;

    #[test]
    fn rejects_bad_dim_and_lengths() {
        assert_eq!(
            TriMesh::new(4, vec![], vec![]).unwrap_err().kind(),
            ErrorKind::InvalidArgument
        );
        let e = TriMesh::new(3, vec![0.0; 4], vec![]).unwrap_err();
        assert_eq!(e.kind(), ErrorKind::InvalidArgument);
        assert!(e.message().contains("multiple"));
    }

    #[test]
    fn names_the_bad_coordinate() {
        let e = TriMesh::new(2, vec![0.0, 0.0, 1.0, f64::NAN], vec![]).unwrap_err();
        assert_eq!(e.kind(), ErrorKind::InvalidInput);
        assert!(
            e.message().contains("vertex 1") && e.message().contains(" y "),
            "{e}"
        );
        let e = TriMesh::new(3, vec![0.0, 0.0, f64::INFINITY], vec![]).unwrap_err();
        assert!(
            e.message().contains("vertex 0") && e.message().contains(" z "),
            "{e}"
        );
    }

    #[test]
    fn names_the_bad_triangle() {
        let c = vec![0.0; 6];
        let e = TriMesh::new(2, c.clone(), vec![[0, 1, 2], [0, 1, 3]]).unwrap_err();
        assert!(
            e.message().contains("triangle 1 corner 2") && e.message().contains('3'),
            "{e}"
        );
        let e = TriMesh::new(2, c, vec![[0, 2, 2]]).unwrap_err();
        assert!(e.message().contains("triangle 0 repeats"), "{e}");
    }

    /// Every way two, three or four triangles can meet on an edge, in both index orders: the
    /// fast pairing agrees with the general grouping, twins or error.
    #[test]
    fn pairing_agrees_with_the_grouping() {
        let c = vec![0.0; 3 * 8];
        // Triangles on the edge (0, 1): each is 0 1 x (up) or 1 0 x (down), x in 2..8.
        let mut cases = 0;
        for n in 1..=4usize {
            for mask in 0..1u32 << n {
                let mut tris: Vec<[u32; 3]> = (0..n)
                    .map(|k| {
                        let x = 2 + k as u32;
                        if mask >> k & 1 == 1 {
                            [0, 1, x]
                        } else {
                            [1, 0, x]
                        }
                    })
                    .collect();
                for swap in [false, true] {
                    if swap {
                        // The same meshes with the edge's endpoints exchanged in numbering.
                        for t in &mut tris {
                            for v in t.iter_mut() {
                                *v = match *v {
                                    0 => 1,
                                    1 => 0,
                                    x => x,
                                };
                            }
                        }
                    }
                    let m = TriMesh::new(3, c.clone(), tris.clone()).unwrap();
                    let fast = build_twins(&m);
                    let general = build_twins_grouped(&m);
                    match (&fast, &general) {
                        (Ok(a), Ok(b)) => assert_eq!(a, b, "{tris:?}"),
                        (Err(a), Err(b)) => assert_eq!(a.message(), b.message()),
                        _ => panic!("{tris:?}: {fast:?} against {general:?}"),
                    }
                    cases += 1;
                }
            }
        }
        assert_eq!(cases, 60);
        // Two opposite triangles are twins; two the same way round are not.
        let m = TriMesh::new(3, c.clone(), vec![[0, 1, 2], [1, 0, 3]]).unwrap();
        assert_eq!(m.twins().unwrap(), &[3, NONE, NONE, 0, NONE, NONE]);
        let m = TriMesh::new(3, c, vec![[0, 1, 2], [0, 1, 3]]).unwrap();
        assert_eq!(m.twins().unwrap_err().kind(), ErrorKind::Topology);
    }
}
