//! Refinement of an existing planar mesh, driven by a per-triangle area bound (a solver's error
//! estimate): its vertices stay (vertex i of the result is vertex i of the input), its boundary
//! and constrained edges stay as unions of edges, and quality refinement runs with each
//! triangle's bound taken where it lies.

use super::Pslg;
use super::cdt::{CdtOptions, triangulate_pslg};
use super::quality::{QualityOptions, Refined, refine_pslg_with};
use crate::error::{Error, Result};
use crate::geom::orient2d;
use crate::mesh::{NONE, TriMesh};
use std::collections::HashSet;

/// Which triangle of a planar mesh holds a point: a uniform grid of the triangles' boxes, then
/// exact orientation tests.
struct Locator<'a> {
    mesh: &'a TriMesh,
    lo: [f64; 2],
    cell: f64,
    nx: usize,
    ny: usize,
    start: Vec<u32>,
    items: Vec<u32>,
}

impl<'a> Locator<'a> {
    fn new(mesh: &'a TriMesh) -> Self {
        let p = |v: u32| [mesh.point(v as usize)[0], mesh.point(v as usize)[1]];
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for t in mesh.triangles() {
            for &v in t {
                let q = p(v);
                for k in 0..2 {
                    lo[k] = lo[k].min(q[k]);
                    hi[k] = hi[k].max(q[k]);
                }
            }
        }
        let nt = mesh.num_triangles().max(1);
        let (w, h) = ((hi[0] - lo[0]).max(0.0), (hi[1] - lo[1]).max(0.0));
        // About one triangle per cell.
        let cell = ((w * h) / nt as f64)
            .sqrt()
            .max(w.max(h) / 4096.0)
            .max(f64::MIN_POSITIVE);
        let nx = ((w / cell) as usize + 1).min(4096);
        let ny = ((h / cell) as usize + 1).min(4096);
        let cell_of = |x: f64, k: usize, n: usize| (((x - lo[k]) / cell) as usize).min(n - 1);
        let mut count = vec![0u32; nx * ny + 1];
        let boxes: Vec<[usize; 4]> = mesh
            .triangles()
            .iter()
            .map(|t| {
                let q = t.map(p);
                let (x0, x1) = (
                    q[0][0].min(q[1][0]).min(q[2][0]),
                    q[0][0].max(q[1][0]).max(q[2][0]),
                );
                let (y0, y1) = (
                    q[0][1].min(q[1][1]).min(q[2][1]),
                    q[0][1].max(q[1][1]).max(q[2][1]),
                );
                [
                    cell_of(x0, 0, nx),
                    cell_of(x1, 0, nx),
                    cell_of(y0, 1, ny),
                    cell_of(y1, 1, ny),
                ]
            })
            .collect();
        for b in &boxes {
            for j in b[2]..=b[3] {
                for i in b[0]..=b[1] {
                    count[j * nx + i + 1] += 1;
                }
            }
        }
        for c in 0..nx * ny {
            count[c + 1] += count[c];
        }
        let mut fill = count.clone();
        let mut items = vec![0u32; count[nx * ny] as usize];
        for (t, b) in boxes.iter().enumerate() {
            for j in b[2]..=b[3] {
                for i in b[0]..=b[1] {
                    let s = &mut fill[j * nx + i];
                    items[*s as usize] = t as u32;
                    *s += 1;
                }
            }
        }
        Locator {
            mesh,
            lo,
            cell,
            nx,
            ny,
            start: count,
            items,
        }
    }

    /// A triangle holding `q` (on its boundary counts), or `None` outside the mesh.
    fn find(&self, q: [f64; 2]) -> Option<u32> {
        let fx = (q[0] - self.lo[0]) / self.cell;
        let fy = (q[1] - self.lo[1]) / self.cell;
        if !(fx >= 0.0 && fy >= 0.0) {
            return None;
        }
        let (i, j) = (
            (fx as usize).min(self.nx - 1),
            (fy as usize).min(self.ny - 1),
        );
        let c = j * self.nx + i;
        let m = self.mesh;
        let p = |v: u32| [m.point(v as usize)[0], m.point(v as usize)[1]];
        self.items[self.start[c] as usize..self.start[c + 1] as usize]
            .iter()
            .copied()
            .find(|&t| {
                let [a, b, d] = m.triangles()[t as usize].map(p);
                orient2d(a, b, q) >= 0.0 && orient2d(b, d, q) >= 0.0 && orient2d(d, a, q) >= 0.0
            })
    }
}

/// A refined mesh and how it relates to the input.
#[derive(Debug, Clone)]
pub struct Adapted {
    /// The refinement: the mesh, its constrained edges (`edge_segment` indexes `segments`), and
    /// how refinement ended.
    pub refined: Refined,
    /// The segments refinement kept: the input's boundary edges, then its constrained edges
    /// not on the boundary.
    pub segments: Vec<[u32; 2]>,
    /// For each of `segments`, the index of the constrained edge it is, or `None` for a
    /// boundary edge that was not listed.
    pub segment_source: Vec<Option<usize>>,
    /// For each output triangle, the input triangle it lies in.
    pub triangle_origin: Vec<u32>,
}

/// Refines `mesh` (planar, counter-clockwise) so that every triangle lying in input triangle
/// `t` has at most `max_area[t]` (≤ 0: no bound there; an empty slice: no bounds), and to the
/// quality `q` asks (its own `max_area` applies everywhere too). `constrained` edges (vertex
/// pairs) stay as unions of output edges, as do the boundary edges. Vertex i of the result is
/// vertex i of the input; Steiner points follow.
///
/// Errors: `InvalidArgument` for a 3D mesh or a `max_area` of the wrong length; `InvalidInput`
/// for a clockwise or degenerate triangle, a NaN bound, or a constrained pair that is not an
/// edge of the mesh; `Topology` for a non-manifold mesh; and those of quality refinement.
pub fn refine_mesh(
    mesh: &TriMesh,
    constrained: &[[u32; 2]],
    max_area: &[f64],
    q: &QualityOptions,
    user_size: Option<&dyn Fn([f64; 2]) -> f64>,
    progress: Option<&mut dyn FnMut(f64) -> bool>,
) -> Result<Adapted> {
    if mesh.dim() != 2 {
        return Err(Error::invalid_argument(
            "refinement needs a planar (2D) mesh",
        ));
    }
    if max_area.len() != mesh.num_triangles() && !max_area.is_empty() {
        return Err(Error::invalid_argument(format!(
            "max_area has {} values for {} triangles",
            max_area.len(),
            mesh.num_triangles()
        )));
    }
    if let Some(t) = max_area.iter().position(|a| a.is_nan()) {
        return Err(Error::invalid_input(format!("max_area[{t}] is NaN")));
    }
    if let Some(t) = mesh.first_non_ccw_triangle() {
        return Err(Error::invalid_input(format!(
            "triangle {t} is clockwise or degenerate"
        )));
    }
    let twin = mesh.twins()?;
    let tris = mesh.triangles();
    let key = |a: u32, b: u32| (a.min(b), a.max(b));
    let mut edges: HashSet<(u32, u32)> = HashSet::new();
    for t in tris {
        for i in 0..3 {
            edges.insert(key(t[i], t[(i + 1) % 3]));
        }
    }
    let mut segments: Vec<[u32; 2]> = Vec::new();
    let mut source: Vec<Option<usize>> = Vec::new();
    let mut seen = std::collections::HashMap::new();
    for (h, &g) in twin.iter().enumerate() {
        if g == NONE {
            let t = tris[h / 3];
            let (a, b) = (t[h % 3], t[(h % 3 + 1) % 3]);
            seen.entry(key(a, b)).or_insert_with(|| {
                segments.push([a, b]);
                source.push(None);
                segments.len() - 1
            });
        }
    }
    for (i, e) in constrained.iter().enumerate() {
        if !edges.contains(&key(e[0], e[1])) {
            return Err(Error::invalid_input(format!(
                "constrained edge {i} ({}, {}) is not an edge of the mesh",
                e[0], e[1]
            )));
        }
        match seen.get(&key(e[0], e[1])) {
            Some(&k) => source[k] = source[k].or(Some(i)),
            None => {
                seen.insert(key(e[0], e[1]), segments.len());
                segments.push(*e);
                source.push(Some(i));
            }
        }
    }
    let mut pslg = Pslg {
        points: (0..mesh.num_vertices())
            .map(|v| [mesh.point(v)[0], mesh.point(v)[1]])
            .collect(),
        segments: segments.clone(),
        ..Pslg::default()
    };
    // The domain is the union of the input triangles: triangulate everything once, and seed a
    // hole in every triangle that lies outside the input (its centroid is in no input triangle).
    let locator = Locator::new(mesh);
    let all = triangulate_pslg(
        &pslg,
        &CdtOptions {
            convex_hull: true,
            auto_holes: Some(false),
            ..CdtOptions::default()
        },
    )?;
    let centroid = |t: &[u32; 3]| {
        let p = |v: u32| all.mesh.point(v as usize);
        let [a, b, c] = t.map(p);
        [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0]
    };
    // One seed per region of the full triangulation bounded by segments: such a region is
    // wholly in or wholly out of the input.
    let walls: HashSet<(u32, u32)> = all
        .constrained_edges
        .iter()
        .map(|e| key(e[0], e[1]))
        .collect();
    let at = all.mesh.triangles();
    let mut regions = crate::graph::UnionFind::new(at.len());
    for g in crate::mesh::edges::EdgeGroups::new(&all.mesh).iter() {
        if g.len() == 2 {
            let (a, b) = (
                crate::mesh::edges::origin(at, g[0]),
                crate::mesh::edges::target(at, g[0]),
            );
            if !walls.contains(&key(a, b)) {
                regions.union(g[0] / 3, g[1] / 3);
            }
        }
    }
    let mut seeded = HashSet::new();
    for (t, tri) in at.iter().enumerate() {
        let root = regions.find(t as u32);
        if !seeded.contains(&root) {
            seeded.insert(root);
            let c = centroid(tri);
            if locator.find(c).is_none() {
                pslg.holes.push(c);
            }
        }
    }
    // Each input triangle's bound, where it lies, and the caller's size where it is smaller.
    let size = |c: [f64; 2]| -> f64 {
        let own = match locator.find(c) {
            Some(t) if !max_area.is_empty() && max_area[t as usize] > 0.0 => {
                (4.0 * max_area[t as usize] / 3f64.sqrt()).sqrt()
            }
            _ => 0.0,
        };
        let theirs = user_size.map_or(0.0, |f| f(c));
        let theirs = if theirs > 0.0 && theirs.is_finite() {
            theirs
        } else {
            0.0
        };
        match (own > 0.0, theirs > 0.0) {
            (true, true) => own.min(theirs),
            (true, false) => own,
            _ => theirs,
        }
    };
    let options = CdtOptions {
        auto_holes: Some(false),
        ..CdtOptions::default()
    };
    let refined = refine_pslg_with(&pslg, &options, q, Some(&size), progress)?;
    let out = &refined.cdt.mesh;
    let triangle_origin = out
        .triangles()
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|v| out.point(v as usize));
            let g = [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0];
            // A domain triangle's centroid is strictly inside the domain.
            locator.find(g).unwrap_or(0)
        })
        .collect();
    Ok(Adapted {
        refined,
        segments,
        segment_source: source,
        triangle_origin,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refines_where_asked_and_keeps_the_vertices() {
        // A square with a square hole, as 8 triangles; the left half is to be fine.
        let m = TriMesh::new(
            2,
            vec![
                0., 0., 4., 0., 4., 4., 0., 4., 1., 1., 3., 1., 3., 3., 1., 3.,
            ],
            vec![
                [0, 1, 5],
                [0, 5, 4],
                [1, 2, 6],
                [1, 6, 5],
                [2, 3, 7],
                [2, 7, 6],
                [3, 0, 4],
                [3, 4, 7],
            ],
        )
        .unwrap();
        let bound: Vec<f64> = m
            .triangles()
            .iter()
            .map(|t| {
                let x: f64 = t.iter().map(|&v| m.point(v as usize)[0]).sum::<f64>() / 3.0;
                if x < 2.0 { 0.01 } else { 0.0 }
            })
            .collect();
        let a = refine_mesh(&m, &[], &bound, &QualityOptions::default(), None, None).unwrap();
        assert_eq!(a.segments.len(), 8);
        assert_eq!(a.triangle_origin.len(), a.refined.cdt.mesh.num_triangles());
        let r = a.refined;
        let out = &r.cdt.mesh;
        for v in 0..m.num_vertices() {
            assert_eq!(out.point(v), m.point(v));
        }
        let locator = Locator::new(&m);
        let (mut area, mut fine) = (0.0, 0);
        for t in out.triangles() {
            let p = |v: u32| [out.point(v as usize)[0], out.point(v as usize)[1]];
            let [a, b, c] = t.map(p);
            let ar = orient2d(a, b, c) / 2.0;
            area += ar;
            let g = [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0];
            let s = locator.find(g).expect("inside the input");
            if bound[s as usize] > 0.0 {
                assert!(ar <= bound[s as usize] * (1.0 + 1e-12));
                fine += 1;
            }
        }
        assert!((area - 12.0).abs() < 1e-12, "{area}");
        assert!(fine > 50);
        assert!(
            refine_mesh(
                &m,
                &[[0, 2]],
                &bound,
                &QualityOptions::default(),
                None,
                None
            )
            .is_err()
        );
        assert!(refine_mesh(&m, &[], &[1.0], &QualityOptions::default(), None, None).is_err());
    }
}
