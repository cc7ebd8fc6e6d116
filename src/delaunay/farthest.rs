//! Triangulations of convex polygons by Chew's randomized linear-time algorithm, with the
//! Delaunay or the farthest-point Delaunay criterion, and what rests on the latter: the
//! farthest-point Delaunay triangulation of a point set and its farthest-point Voronoi diagram,
//! and the sharpest angle of a convex polygon (Eppstein, 1990).
//!
//! Lifting the points to the paraboloid z = x² + y², the lower hull projects to the Delaunay
//! triangulation and the upper hull to the farthest-point one: an edge is locally
//! farthest-point Delaunay when the apex across it lies inside the circle of the triangle on
//! this side. Ties between cocircular points are broken by the same symbolic perturbation as
//! the Delaunay triangulation's, so both results are unique.

use super::triangulation::{Triangulation, next, prev};
use crate::error::{Error, Result};
use crate::geom::predicates::orient2d;
use crate::mesh::{NONE, TriMesh};

/// Which triangulation of a convex polygon to build.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Criterion {
    /// Every edge locally Delaunay: maximises the sorted angle sequence lexicographically.
    Delaunay,
    /// Every edge locally farthest-point Delaunay: minimises it lexicographically.
    Farthest,
}

fn mix(i: u64) -> u64 {
    let mut z = i.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Triangulates the strictly convex polygon `poly` (vertex indices into `xy`, counter-clockwise,
/// at least 3) by Chew's algorithm: delete the vertices in a random order remembering their
/// neighbours, then put them back in
/// reverse order, each as an ear on the edge its neighbours then share, legalising by flips.
/// Expected O(n). The order is a pseudo-random permutation fixed by the input. Returns counter-clockwise triangles in the indices of `xy`.
pub fn triangulate_convex(xy: &[f64], poly: &[u32], criterion: Criterion) -> Vec<[u32; 3]> {
    let m = poly.len();
    debug_assert!(m >= 3);
    // Work on local indices 0..m (coordinates copied in order), ranks are input indices.
    let mut pts = Vec::with_capacity(2 * m);
    for &v in poly {
        pts.extend_from_slice(&xy[2 * v as usize..2 * v as usize + 2]);
    }
    let mut prv: Vec<u32> = (0..m as u32)
        .map(|i| if i == 0 { m as u32 - 1 } else { i - 1 })
        .collect();
    let mut nxt: Vec<u32> = (0..m as u32)
        .map(|i| if i as usize == m - 1 { 0 } else { i + 1 })
        .collect();
    // A Fisher-Yates shuffle driven by a fixed hash: uniformly random for the analysis,
    // deterministic for the result, linear in time.
    let mut order: Vec<u32> = (0..m as u32).collect();
    let seed = mix(m as u64 ^ poly[0] as u64);
    for i in (1..m).rev() {
        let j = (mix(seed ^ i as u64) % (i as u64 + 1)) as usize;
        order.swap(i, j);
    }
    let mut removed: Vec<(u32, u32, u32)> = Vec::with_capacity(m);
    for &v in &order[..m - 3] {
        let (p, q) = (prv[v as usize], nxt[v as usize]);
        nxt[p as usize] = q;
        prv[q as usize] = p;
        removed.push((v, p, q));
    }
    let a = order[m - 3];
    let (b, c) = (nxt[a as usize], nxt[nxt[a as usize] as usize]);
    let mut t = Triangulation::new(pts, Some(poly.to_vec()), a, b, c, m);
    // The boundary half-edge leaving each vertex.
    let mut bnd = vec![NONE; m];
    bnd[a as usize] = 0;
    bnd[b as usize] = 1;
    bnd[c as usize] = 2;
    let mut stack = Vec::new();
    for &(v, p, q) in removed.iter().rev() {
        let e = bnd[p as usize];
        debug_assert_eq!(t.vert(next(e)), q);
        let n = t.new_triangle(q, p, v);
        t.link(3 * n, e);
        bnd[p as usize] = 3 * n + 1;
        bnd[v as usize] = 3 * n + 2;
        stack.push(3 * n);
        while let Some(h) = stack.pop() {
            let g = t.twin[h as usize];
            if g == NONE {
                continue;
            }
            let (x, y, d) = (t.vert(h), t.vert(next(h)), t.vert(prev(g)));
            let inside = t.in_circle(x, y, v, d);
            let flip = match criterion {
                Criterion::Delaunay => inside,
                Criterion::Farthest => !inside,
            };
            if !flip {
                continue;
            }
            let (r, s) = t.flip(h);
            // Flips move boundary edges to other slots: keep the map right.
            for k in [3 * r, 3 * r + 2, 3 * s, 3 * s + 1] {
                if t.twin[k as usize] == NONE {
                    bnd[t.vert(k) as usize] = k;
                }
            }
            stack.push(3 * r);
            stack.push(3 * s);
        }
    }
    let (_, tris, _) = t.into_parts();
    tris.into_iter()
        .map(|tri| tri.map(|v| poly[v as usize]))
        .collect()
}

/// Checks that `xy` (x0 y0 ...) is a strictly convex polygon; returns it counter-clockwise
/// (reversed when given clockwise). Errors name the reflex, straight or repeated vertex.
pub fn convex_polygon(xy: &[f64]) -> Result<Vec<u32>> {
    let pts = super::points_from_xy(xy)?;
    let n = pts.len();
    if n < 3 {
        return Err(Error::invalid_input(format!(
            "a polygon needs at least 3 vertices, found {n}"
        )));
    }
    let turn = |i: usize| orient2d(pts[(i + n - 1) % n], pts[i], pts[(i + 1) % n]);
    let area: f64 = (0..n)
        .map(|i| pts[i][0] * pts[(i + 1) % n][1] - pts[i][1] * pts[(i + 1) % n][0])
        .sum();
    let sign = if area > 0.0 { 1.0 } else { -1.0 };
    for i in 0..n {
        let o = turn(i) * sign;
        if o < 0.0 {
            return Err(Error::invalid_input(format!(
                "the polygon is not convex: vertex {i} is reflex"
            )));
        }
        if o == 0.0 {
            return Err(Error::invalid_input(format!(
                "the polygon is not strictly convex: vertex {i} is straight or repeated"
            )));
        }
    }
    // A strictly convex turn at every vertex can still wind more than once (a star).
    let mut winding = 0.0;
    for i in 0..n {
        let (a, b, c) = (pts[(i + n - 1) % n], pts[i], pts[(i + 1) % n]);
        let (u, w) = ([b[0] - a[0], b[1] - a[1]], [c[0] - b[0], c[1] - b[1]]);
        winding += (u[0] * w[1] - u[1] * w[0]).atan2(u[0] * w[0] + u[1] * w[1]);
    }
    if (winding.abs() - std::f64::consts::TAU).abs() > 1e-6 {
        return Err(Error::invalid_input(
            "the polygon is not simple: it winds around more than once",
        ));
    }
    let mut order: Vec<u32> = (0..n as u32).collect();
    if sign < 0.0 {
        order.reverse();
    }
    Ok(order)
}

/// The farthest-point Delaunay triangulation of a point set.
#[derive(Debug, Clone)]
pub struct FarthestDelaunay {
    /// The triangulation of the hull's strictly convex vertices; every input point is a vertex,
    /// those not on the hull (and duplicates) unreferenced.
    pub mesh: TriMesh,
    /// The hull's strictly convex vertices, counter-clockwise.
    pub hull: Vec<u32>,
    /// How many points are not hull vertices (interior, inside hull edges, or duplicates).
    pub num_unused: usize,
}

/// The farthest-point Delaunay triangulation of `xy` (x0 y0 ...): the hull in O(n log n),
/// then Chew's algorithm on it in expected linear time.
///
/// Errors: `InvalidInput` for a NaN or infinite coordinate (named) or fewer than 3 hull
/// vertices (collinear input).
pub fn farthest_delaunay(xy: &[f64]) -> Result<FarthestDelaunay> {
    let hull = super::hull::convex_hull(xy, false)?;
    if hull.len() < 3 {
        return Err(Error::invalid_input(format!(
            "the points have {} hull vertices; a farthest-point triangulation needs 3",
            hull.len()
        )));
    }
    let tris = triangulate_convex(xy, &hull, Criterion::Farthest);
    let num_unused = xy.len() / 2 - hull.len();
    Ok(FarthestDelaunay {
        mesh: TriMesh::from_parts_unchecked(2, xy.to_vec(), tris),
        hull,
        num_unused,
    })
}

/// The sharpest angle determined by three vertices of a strictly convex polygon given in
/// order: `(a, b, c, angle)` with the angle at `b` in radians. Eppstein's Theorem 3: it is,
/// over the hull edges xz, the angle at the apex of the farthest-point Delaunay triangle on
/// xz; with Chew's algorithm, expected O(n). Cocircular vertices are fine: all apexes of a
/// chord then see it under the same angle.
///
/// Errors: `InvalidInput` for fewer than 3 vertices, a non-finite coordinate, a reflex,
/// straight or repeated vertex (named), or a polygon that winds more than once.
pub fn sharpest_angle(xy: &[f64]) -> Result<(u32, u32, u32, f64)> {
    let poly = convex_polygon(xy)?;
    let tris = triangulate_convex(xy, &poly, Criterion::Farthest);
    let p = |v: u32| [xy[2 * v as usize], xy[2 * v as usize + 1]];
    let m = poly.len() as u32;
    let hull_edge = |a: u32, b: u32| (a + 1) % m == b || (b + 1) % m == a;
    let mut best = (0, 0, 0, f64::INFINITY);
    for t in &tris {
        for k in 0..3 {
            let (x, y, z) = (t[k], t[(k + 1) % 3], t[(k + 2) % 3]);
            if hull_edge(z, x) {
                let a = crate::geom::constructions::angle_at(p(x), p(y), p(z));
                if a < best.3 {
                    best = (x, y, z, a);
                }
            }
        }
    }
    Ok(best)
}

/// The farthest-point Voronoi diagram: the dual of the farthest-point Delaunay triangulation.
/// Every hull vertex has an unbounded region, where it is the farthest point; other points
/// have none.
#[derive(Debug, Clone)]
pub struct FarthestVoronoi {
    /// The circumcentres of the farthest-point Delaunay triangles (vertex t is triangle t's).
    pub vertices: Vec<[f64; 2]>,
    /// One edge per triangulation edge: between two circumcentres, or a ray for a hull edge.
    pub edges: Vec<super::voronoi::VoronoiEdge>,
    /// The rays among the edges: (edge index, unit direction).
    pub rays: Vec<(u32, [f64; 2])>,
    /// Region of point i: `cell_vertices[cell_offsets[i]..cell_offsets[i + 1]]`, its finite
    /// vertices in counter-clockwise order along its boundary, from the ray of its outgoing
    /// hull edge to the ray of its incoming one; empty for points that are not hull vertices.
    pub cell_offsets: Vec<u32>,
    /// See `cell_offsets`.
    pub cell_vertices: Vec<u32>,
    /// The triangulation it is the dual of.
    pub triangulation: FarthestDelaunay,
}

/// The farthest-point Voronoi diagram of `xy`. Errors as for [`farthest_delaunay`].
pub fn farthest_voronoi(xy: &[f64]) -> Result<FarthestVoronoi> {
    use super::voronoi::VoronoiEdge;
    let fd = farthest_delaunay(xy)?;
    let p = |v: u32| [xy[2 * v as usize], xy[2 * v as usize + 1]];
    let tris = fd.mesh.triangles();
    let twin = fd.mesh.twins()?.to_vec();
    let flat = tris.as_flattened();
    let vertices: Vec<[f64; 2]> = tris
        .iter()
        .map(|t| crate::geom::constructions::circumcentre(p(t[0]), p(t[1]), p(t[2])))
        .collect();
    let (mut edges, mut rays) = (Vec::new(), Vec::new());
    let mut out_hull = vec![NONE; xy.len() / 2];
    for h in 0..flat.len() as u32 {
        let (a, b) = (flat[h as usize], flat[next(h) as usize]);
        let g = twin[h as usize];
        if g == NONE {
            // Far along the inward normal, a and b are the farthest points.
            let (pa, pb) = (p(a), p(b));
            let dir = [-(pb[1] - pa[1]), pb[0] - pa[0]];
            let len = dir[0].hypot(dir[1]);
            rays.push((edges.len() as u32, [dir[0] / len, dir[1] / len]));
            edges.push(VoronoiEdge {
                sites: [a, b],
                from: h / 3,
                to: NONE,
            });
            out_hull[a as usize] = h;
        } else if g > h {
            edges.push(VoronoiEdge {
                sites: [a, b],
                from: h / 3,
                to: g / 3,
            });
        }
    }
    // A region's boundary meets the triangles around its site in their counter-clockwise order.
    let mut cell_offsets = vec![0u32; xy.len() / 2 + 1];
    let mut cell_vertices = Vec::with_capacity(flat.len());
    for v in 0..xy.len() / 2 {
        let start = out_hull[v];
        if start != NONE {
            let mut ring = Vec::new();
            let mut h = start;
            loop {
                ring.push(h / 3);
                let back = prev(h);
                let g = twin[back as usize];
                if g == NONE {
                    break;
                }
                h = g;
            }
            cell_vertices.extend_from_slice(&ring);
        }
        cell_offsets[v + 1] = cell_vertices.len() as u32;
    }
    Ok(FarthestVoronoi {
        vertices,
        edges,
        rays,
        cell_offsets,
        cell_vertices,
        triangulation: fd,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::test_rng::lcg;

    #[test]
    fn farthest_delaunay_circles_hold_every_point() {
        let mut s = 3;
        let xy: Vec<f64> = (0..4000).map(|_| lcg(&mut s)).collect();
        let fd = farthest_delaunay(&xy).unwrap();
        assert_eq!(fd.mesh.num_triangles(), fd.hull.len() - 2);
        assert_eq!(fd.num_unused, 2000 - fd.hull.len());
        let p = |v: u32| [xy[2 * v as usize], xy[2 * v as usize + 1]];
        for t in fd.mesh.triangles() {
            for i in 0..2000u32 {
                assert!(crate::geom::incircle(p(t[0]), p(t[1]), p(t[2]), p(i)) >= 0.0);
            }
        }
        assert!(farthest_delaunay(&[0.0, 0.0, 1.0, 1.0, 2.0, 2.0]).is_err());
    }

    #[test]
    fn farthest_voronoi_vertices_and_regions() {
        let mut s = 8;
        let xy: Vec<f64> = (0..600).map(|_| lcg(&mut s)).collect();
        let v = farthest_voronoi(&xy).unwrap();
        let h = v.triangulation.hull.len();
        assert_eq!((v.rays.len(), v.edges.len()), (h, 2 * h - 3));
        let d2 = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2);
        for site in 0..300 {
            let cell =
                &v.cell_vertices[v.cell_offsets[site] as usize..v.cell_offsets[site + 1] as usize];
            let on_hull = v.triangulation.hull.contains(&(site as u32));
            assert_eq!(!cell.is_empty(), on_hull);
            // Each region vertex is (within rounding) at least as far from its site as from any point.
            for &c in cell {
                let q = v.vertices[c as usize];
                let ds = d2(q, [xy[2 * site], xy[2 * site + 1]]);
                let far = (0..300)
                    .map(|i| d2(q, [xy[2 * i], xy[2 * i + 1]]))
                    .fold(0.0, f64::max);
                assert!(ds >= far * (1.0 - 1e-9), "site {site}");
            }
            // The chain turns one way: counter-clockwise.
            for w in cell.windows(3) {
                let [a, b, c] = [w[0], w[1], w[2]].map(|k| v.vertices[k as usize]);
                assert!(orient2d(a, b, c) >= -1e-12);
            }
        }
    }
}
