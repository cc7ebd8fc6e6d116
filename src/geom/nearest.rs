//! The nearest point of a triangle surface to a query point, through a uniform grid.

use super::vec3::{P3, closest_on_triangle, dot, sub};
use crate::mesh::TriMesh;

/// What [`SurfaceGrid::nearest`] finds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nearest {
    /// The nearest triangle.
    pub triangle: u32,
    /// Its point nearest to the query.
    pub point: P3,
    /// The squared distance.
    pub dist2: f64,
}

/// Nearest points on a fixed triangle surface, through a uniform grid of triangle boxes
/// searched in growing shells.
#[derive(Debug, Clone)]
pub struct SurfaceGrid {
    p: Vec<P3>,
    t: Vec<[u32; 3]>,
    lo: P3,
    cell: f64,
    dims: [usize; 3],
    grid: Vec<Vec<u32>>,
}

impl SurfaceGrid {
    /// The grid of `m`'s triangles (2D meshes lie at z = 0).
    pub fn new(m: &TriMesh) -> Self {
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
        SurfaceGrid {
            p,
            t,
            lo,
            cell,
            dims,
            grid,
        }
    }

    /// The triangle nearest to `q`, the point of it nearest to `q`, and their squared
    /// distance; `None` for a surface without triangles.
    pub fn nearest(&self, q: P3) -> Option<Nearest> {
        let c = [0, 1, 2]
            .map(|a| (((q[a] - self.lo[a]) / self.cell).max(0.0) as usize).min(self.dims[a] - 1));
        let mut best: Option<Nearest> = None;
        for r in 0..=self.dims.iter().sum::<usize>() {
            for k in c[2].saturating_sub(r)..=(c[2] + r).min(self.dims[2] - 1) {
                for j in c[1].saturating_sub(r)..=(c[1] + r).min(self.dims[1] - 1) {
                    for i in c[0].saturating_sub(r)..=(c[0] + r).min(self.dims[0] - 1) {
                        if i.abs_diff(c[0]).max(j.abs_diff(c[1])).max(k.abs_diff(c[2])) != r {
                            continue;
                        }
                        for &t in &self.grid[(k * self.dims[1] + j) * self.dims[0] + i] {
                            let [a, b, cc] = self.t[t as usize].map(|v| self.p[v as usize]);
                            let x = closest_on_triangle(q, a, b, cc);
                            let d = sub(x, q);
                            if best.is_none_or(|n| dot(d, d) < n.dist2) {
                                best = Some(Nearest {
                                    triangle: t,
                                    point: x,
                                    dist2: dot(d, d),
                                });
                            }
                        }
                    }
                }
            }
            // Every triangle within r shells has been seen.
            if best.is_some_and(|n| n.dist2 <= (r as f64 * self.cell).powi(2)) {
                break;
            }
        }
        best
    }

    /// The surface's vertices.
    pub fn points(&self) -> &[P3] {
        &self.p
    }

    /// The surface's triangles.
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.t
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_on_a_grid_mesh_equals_brute_force() {
        let mut c = Vec::new();
        for j in 0..=10 {
            for i in 0..=10 {
                c.extend([i as f64, j as f64, ((i * j) % 3) as f64 * 0.3]);
            }
        }
        let mut t = Vec::new();
        for j in 0..10u32 {
            for i in 0..10u32 {
                let a = j * 11 + i;
                t.push([a, a + 1, a + 12]);
                t.push([a, a + 12, a + 11]);
            }
        }
        let m = TriMesh::new(3, c, t).unwrap();
        let g = SurfaceGrid::new(&m);
        for q in [[3.3, 4.1, 2.0], [-2.0, 5.0, 0.0], [9.9, 0.2, -1.0]] {
            let brute = (0..m.num_triangles())
                .map(|t| {
                    let [a, b, c] = m.triangles()[t].map(|v| m.point3(v as usize));
                    let d = sub(closest_on_triangle(q, a, b, c), q);
                    dot(d, d)
                })
                .fold(f64::INFINITY, f64::min);
            assert_eq!(g.nearest(q).unwrap().dist2, brute);
        }
    }
}
