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
/// at least 3) by Chew's algorithm: delete the vertices in a random order (a fixed hash of their
/// indices, so the result is deterministic) remembering their neighbours, then put them back in
/// reverse order, each as an ear on the edge its neighbours then share, legalising by flips.
/// Expected O(n). Returns counter-clockwise triangles in the indices of `xy`.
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
    let mut order: Vec<u32> = (0..m as u32).collect();
    order.sort_by_key(|&i| mix(poly[i as usize] as u64));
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
