//! Isotropic remeshing (Botsch and Kobbelt, 2004): repeatedly split edges longer than 4/3 of
//! the target length, collapse edges shorter than 4/5 of it (unless that makes an edge longer
//! than 4/3), swap edges towards valence 6, relax vertices tangentially and project them back
//! onto the input surface. Boundary and feature vertices stay; boundary and feature lines are
//! split and collapsed only along themselves.

use super::smooth::{Smoothing, smooth};
use super::swap::{SwapCriterion, swap_edges};
use crate::error::{Error, Result};
use crate::mesh::TriMesh;
use crate::mesh::edges::{EdgeGroups, origin, target};
use std::collections::HashMap;

type P3 = [f64; 3];

fn sub(a: P3, b: P3) -> P3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: P3, b: P3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Splits every manifold edge longer than `longest` at its midpoint; each triangle is cut by
/// the pattern of its split edges (one: two triangles; two: three, across the shorter
/// diagonal; three: four), so both sides of an edge agree and orientations are kept.
fn split_long_edges(mesh: &TriMesh, longest: f64) -> (TriMesh, usize) {
    let dim = mesh.dim();
    let tris = mesh.triangles();
    let mut coords = mesh.coords().to_vec();
    let mut pos: Vec<P3> = (0..mesh.num_vertices()).map(|v| mesh.point3(v)).collect();
    let mut mid: HashMap<(u32, u32), u32> = HashMap::new();
    for g in EdgeGroups::new(mesh).iter() {
        if g.len() > 2 {
            continue;
        }
        let (a, b) = (origin(tris, g[0]), target(tris, g[0]));
        let d = sub(pos[a as usize], pos[b as usize]);
        if dot(d, d) > longest * longest {
            let m: P3 = std::array::from_fn(|i| 0.5 * (pos[a as usize][i] + pos[b as usize][i]));
            let id = pos.len() as u32;
            pos.push(m);
            coords.extend_from_slice(&m[..dim]);
            mid.insert((a.min(b), a.max(b)), id);
        }
    }
    let split = mid.len();
    let m = |a: u32, b: u32| mid.get(&(a.min(b), a.max(b))).copied();
    let len2 = |a: u32, b: u32| {
        let d = sub(pos[a as usize], pos[b as usize]);
        dot(d, d)
    };
    let mut out = Vec::with_capacity(tris.len() + 3 * split);
    for t in tris {
        let ms = [m(t[0], t[1]), m(t[1], t[2]), m(t[2], t[0])];
        match ms.iter().filter(|x| x.is_some()).count() {
            0 => out.push(*t),
            1 => {
                let i = ms.iter().position(|x| x.is_some()).unwrap();
                let (a, b, c, x) = (t[i], t[(i + 1) % 3], t[(i + 2) % 3], ms[i].unwrap());
                out.push([a, x, c]);
                out.push([x, b, c]);
            }
            2 => {
                // Rotate so that the unsplit edge is (c, a): splits x on (a, b), y on (b, c).
                let i = (0..3).find(|&i| ms[(i + 2) % 3].is_none()).unwrap();
                let (a, b, c) = (t[i], t[(i + 1) % 3], t[(i + 2) % 3]);
                let (x, y) = (ms[i].unwrap(), ms[(i + 1) % 3].unwrap());
                out.push([x, b, y]);
                if len2(a, y) <= len2(x, c) {
                    out.push([a, x, y]);
                    out.push([a, y, c]);
                } else {
                    out.push([a, x, c]);
                    out.push([x, y, c]);
                }
            }
            _ => {
                let [x, y, z] = ms.map(|v| v.unwrap());
                out.push([t[0], x, z]);
                out.push([x, t[1], y]);
                out.push([z, y, t[2]]);
                out.push([x, y, z]);
            }
        }
    }
    (TriMesh::from_parts_unchecked(dim, coords, out), split)
}

/// Nearest points on a fixed triangle surface, through a uniform grid of triangle boxes.
struct Surface {
    p: Vec<P3>,
    t: Vec<[u32; 3]>,
    lo: P3,
    cell: f64,
    dims: [usize; 3],
    grid: Vec<Vec<u32>>,
}

impl Surface {
    fn new(m: &TriMesh) -> Self {
        let p: Vec<P3> = (0..m.num_vertices()).map(|v| m.point3(v)).collect();
        let t = m.triangles().to_vec();
        let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
        for q in &p {
            for a in 0..3 {
                lo[a] = lo[a].min(q[a]);
                hi[a] = hi[a].max(q[a]);
            }
        }
        let n = ((t.len() as f64 / 2.0).cbrt() as usize).max(1);
        let cell = (0..3)
            .map(|a| (hi[a] - lo[a]) / n as f64)
            .fold(0.0, f64::max)
            .max(f64::MIN_POSITIVE);
        let dims = [0, 1, 2].map(|a| (((hi[a] - lo[a]) / cell).ceil() as usize + 1).max(1));
        let mut grid = vec![Vec::new(); dims[0] * dims[1] * dims[2]];
        let coord = |x: f64, a: usize| (((x - lo[a]) / cell).max(0.0) as usize).min(dims[a] - 1);
        for (i, tri) in t.iter().enumerate() {
            let (mut mn, mut mx) = ([0; 3], [0; 3]);
            for a in 0..3 {
                let v = tri.map(|x| p[x as usize][a]);
                mn[a] = coord(v[0].min(v[1]).min(v[2]), a);
                mx[a] = coord(v[0].max(v[1]).max(v[2]), a);
            }
            for k in mn[2]..=mx[2] {
                for j in mn[1]..=mx[1] {
                    for ii in mn[0]..=mx[0] {
                        grid[(k * dims[1] + j) * dims[0] + ii].push(i as u32);
                    }
                }
            }
        }
        Surface {
            p,
            t,
            lo,
            cell,
            dims,
            grid,
        }
    }

    fn nearest(&self, q: P3) -> P3 {
        let c = [0, 1, 2]
            .map(|a| (((q[a] - self.lo[a]) / self.cell).max(0.0) as usize).min(self.dims[a] - 1));
        let mut best = (f64::INFINITY, q);
        for r in 0..=self.dims.iter().sum::<usize>() {
            for k in c[2].saturating_sub(r)..=(c[2] + r).min(self.dims[2] - 1) {
                for j in c[1].saturating_sub(r)..=(c[1] + r).min(self.dims[1] - 1) {
                    for i in c[0].saturating_sub(r)..=(c[0] + r).min(self.dims[0] - 1) {
                        if i.abs_diff(c[0]).max(j.abs_diff(c[1])).max(k.abs_diff(c[2])) != r {
                            continue;
                        }
                        for &t in &self.grid[(k * self.dims[1] + j) * self.dims[0] + i] {
                            let [a, b, cc] = self.t[t as usize].map(|v| self.p[v as usize]);
                            let x = super::smooth::closest_on_triangle(q, a, b, cc);
                            let d = sub(x, q);
                            if dot(d, d) < best.0 {
                                best = (dot(d, d), x);
                            }
                        }
                    }
                }
            }
            if best.0 <= (r as f64 * self.cell).powi(2) {
                break;
            }
        }
        best.1
    }
}

/// Remeshes `mesh` (manifold, consistently oriented) towards edges of `target_edge_length`
/// in `iterations` rounds.
///
/// Errors: `InvalidArgument` for a target length that is not positive and finite, or a
/// negative or non-finite feature angle; `Topology` for a non-manifold or inconsistently
/// oriented mesh (named).
pub fn remesh(
    mesh: &TriMesh,
    target_edge_length: f64,
    iterations: usize,
    feature_angle_deg: f64,
) -> Result<TriMesh> {
    remesh_with_progress(
        mesh,
        target_edge_length,
        iterations,
        feature_angle_deg,
        &mut |_| true,
    )
}

/// [`remesh`], calling `progress` with the fraction of rounds done after each round; when it
/// returns false the run stops with `Cancelled`.
pub fn remesh_with_progress(
    mesh: &TriMesh,
    target_edge_length: f64,
    iterations: usize,
    feature_angle_deg: f64,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<TriMesh> {
    if !(target_edge_length.is_finite() && target_edge_length > 0.0) {
        return Err(Error::invalid_argument(format!(
            "target_edge_length is {target_edge_length}; it must be finite and > 0"
        )));
    }
    if !(feature_angle_deg.is_finite() && feature_angle_deg >= 0.0) {
        return Err(Error::invalid_argument(format!(
            "feature_angle_deg is {feature_angle_deg}; it must be finite and >= 0"
        )));
    }
    mesh.twins()?;
    let (longest, shortest) = (4.0 / 3.0 * target_edge_length, 0.8 * target_edge_length);
    let input = Surface::new(mesh);
    let mut m = mesh.clone();
    for round in 0..iterations {
        if !progress(round as f64 / iterations as f64) {
            return Err(Error::new(
                crate::ErrorKind::Cancelled,
                "the progress callback cancelled the remeshing",
            ));
        }
        // Splitting repeats until no edge is too long: one pass halves them.
        for _ in 0..32 {
            let (next, n) = split_long_edges(&m, longest);
            m = next;
            if n == 0 {
                break;
            }
        }
        m = crate::simplify::collapse::collapse_short_edges(
            &m,
            shortest,
            longest,
            feature_angle_deg,
        );
        swap_edges(
            &mut m,
            SwapCriterion::Valence,
            feature_angle_deg,
            60.0,
            100,
            &|_, _| false,
        )?;
        smooth(&mut m, Smoothing::Tangential, 1, feature_angle_deg, &[])?;
        // Every vertex back onto the input: collapses along curved boundary and feature lines
        // leave midpoints a little off them too.
        if m.dim() == 3 {
            let coords: Vec<f64> = (0..m.num_vertices())
                .flat_map(|v| input.nearest(m.point3(v)))
                .collect();
            let tris = m.triangles().to_vec();
            m = TriMesh::from_parts_unchecked(3, coords, tris);
        }
    }
    Ok(m)
}
