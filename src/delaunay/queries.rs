//! Queries that rest on the Delaunay property: nearest neighbours (always a Delaunay edge), the
//! Euclidean minimum spanning tree (a subgraph of the triangulation), and interpolation of
//! vertex data, piecewise linear (Delaunay minimises its roughness) and natural neighbour
//! (Sibson).

use super::triangulation::{Location, View, next, prev};
use crate::error::{Error, Result};
use crate::geom::constructions::circumcentre;
use crate::geom::predicates::incircle;
use crate::graph::UnionFind;
use crate::mesh::NONE;
use crate::mesh::TriMesh;

fn dist2(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)
}

/// A Delaunay triangulation as these queries read it: the mesh (as [`super::delaunay`] made
/// it) and the duplicate map (empty when there are no duplicates).
#[derive(Clone, Copy)]
pub struct DelaunayRef<'a> {
    /// The triangulation; vertex i is point i.
    pub mesh: &'a TriMesh,
    /// Each point's exact duplicate of smaller index, or `NONE`; may be empty.
    pub duplicate_of: &'a [u32],
}

impl<'a> From<&'a super::Delaunay> for DelaunayRef<'a> {
    fn from(d: &'a super::Delaunay) -> Self {
        DelaunayRef {
            mesh: &d.mesh,
            duplicate_of: &d.duplicate_of,
        }
    }
}

/// The candidate edges: Delaunay edges, or the chain of a collinear set, plus a zero-length
/// edge from each duplicate to the point it repeats.
fn candidate_edges(d: DelaunayRef) -> Result<Vec<(u32, u32)>> {
    let tris = d.mesh.triangles();
    let mut e: Vec<(u32, u32)> = if tris.is_empty() {
        let chain = super::hull::convex_hull(d.mesh.coords(), true)?;
        chain
            .windows(2)
            .map(|w| (w[0].min(w[1]), w[0].max(w[1])))
            .collect()
    } else {
        let flat = tris.as_flattened();
        let twin = d.mesh.twins()?;
        (0..flat.len() as u32)
            .filter_map(|h| {
                let (a, b) = (flat[h as usize], flat[next(h) as usize]);
                // Each interior edge once (from its smaller tail), each hull edge once.
                (a < b || twin[h as usize] == NONE).then_some((a.min(b), a.max(b)))
            })
            .collect()
    };
    for (i, &k) in d.duplicate_of.iter().enumerate() {
        if k != NONE {
            e.push((k, i as u32));
        }
    }
    Ok(e)
}

fn require_planar(d: DelaunayRef) -> Result<()> {
    if d.mesh.dim() != 2 {
        return Err(Error::invalid_argument(
            "this needs a 2D Delaunay triangulation",
        ));
    }
    if !d.duplicate_of.is_empty() && d.duplicate_of.len() != d.mesh.num_vertices() {
        return Err(Error::invalid_argument(
            "the duplicate map does not have one entry per vertex",
        ));
    }
    Ok(())
}

/// The nearest other input point of every point (ties to the smaller index); a duplicate's is
/// the point it repeats, and that point's is its first duplicate. `NONE` for a lone point.
/// The mesh must be the Delaunay triangulation of its vertices.
///
/// Errors: `InvalidArgument` for a 3D mesh; `Topology` for a non-manifold edge.
pub fn nearest_neighbours<'a>(d: impl Into<DelaunayRef<'a>>) -> Result<Vec<u32>> {
    let d = d.into();
    require_planar(d)?;
    let xy = d.mesh.coords();
    let p = |v: u32| [xy[2 * v as usize], xy[2 * v as usize + 1]];
    let n = d.mesh.num_vertices();
    let mut best = vec![(f64::INFINITY, NONE); n];
    for (a, b) in candidate_edges(d)? {
        let l = dist2(p(a), p(b));
        for (u, w) in [(a, b), (b, a)] {
            let cur = &mut best[u as usize];
            if l < cur.0 || (l == cur.0 && w < cur.1) {
                *cur = (l, w);
            }
        }
    }
    Ok(best.into_iter().map(|(_, w)| w).collect())
}

/// The Euclidean minimum spanning tree of the points (duplicates joined to the point they
/// repeat by zero-length edges): `n - 1` edges for `n` points, by Kruskal's algorithm on the
/// Delaunay edges. Errors as for [`nearest_neighbours`].
pub fn euclidean_mst<'a>(d: impl Into<DelaunayRef<'a>>) -> Result<Vec<[u32; 2]>> {
    let d = d.into();
    require_planar(d)?;
    let xy = d.mesh.coords();
    let p = |v: u32| [xy[2 * v as usize], xy[2 * v as usize + 1]];
    let mut e: Vec<(f64, u32, u32)> = candidate_edges(d)?
        .into_iter()
        .map(|(a, b)| (dist2(p(a), p(b)), a, b))
        .collect();
    e.sort_by(|x, y| x.0.total_cmp(&y.0).then((x.1, x.2).cmp(&(y.1, y.2))));
    let mut uf = UnionFind::new(d.mesh.num_vertices());
    Ok(e.into_iter()
        .filter(|&(_, a, b)| uf.union(a, b))
        .map(|(_, a, b)| [a, b])
        .collect())
}

fn check_values(d: DelaunayRef, values: &[f64]) -> Result<()> {
    require_planar(d)?;
    if values.len() != d.mesh.num_vertices() {
        return Err(Error::invalid_argument(format!(
            "{} values for {} vertices",
            values.len(),
            d.mesh.num_vertices()
        )));
    }
    if d.mesh.num_triangles() == 0 {
        return Err(Error::invalid_input(
            "the triangulation has no triangles to interpolate over",
        ));
    }
    Ok(())
}

fn view<'a>(d: DelaunayRef<'a>) -> Result<View<'a>> {
    Ok(View {
        pts: d.mesh.coords(),
        tris: d.mesh.triangles(),
        twin: d.mesh.twins()?,
    })
}

/// Piecewise-linear interpolation of vertex `values` at each query point (x0 y0 x1 y1 ...):
/// NaN outside the triangulation.
///
/// Errors: `InvalidArgument` when `values` does not have one value per vertex,
/// `InvalidInput` for a non-finite query (named) or a triangulation without triangles.
pub fn interpolate_linear<'a>(
    d: impl Into<DelaunayRef<'a>>,
    values: &[f64],
    queries: &[f64],
) -> Result<Vec<f64>> {
    interpolate(d.into(), values, queries, |v, t, _, q| {
        linear_in(v, values, t, q)
    })
}

fn linear_in(v: &View, values: &[f64], t: u32, q: [f64; 2]) -> f64 {
    let b = v.barycentric(t, q);
    let [a, bb, c] = v.tris[t as usize];
    b[0] * values[a as usize] + b[1] * values[bb as usize] + b[2] * values[c as usize]
}

/// Locates every query point, walking from the last one's triangle, and lets `inside` value
/// the points in a triangle (`t`, with the edge `h` they lie on, or `NONE`); vertices take
/// their own value and points outside NaN.
fn interpolate(
    d: DelaunayRef,
    values: &[f64],
    queries: &[f64],
    inside: impl Fn(&View, u32, u32, [f64; 2]) -> f64,
) -> Result<Vec<f64>> {
    check_values(d, values)?;
    let v = view(d)?;
    let mut hint = 0;
    let mut out = Vec::with_capacity(queries.len() / 2);
    for (k, q) in queries.chunks_exact(2).enumerate() {
        let q = finite_query(q, k)?;
        let value = match v.locate(q, hint) {
            Location::Vertex(w) => values[w as usize],
            Location::Outside(_) => f64::NAN,
            Location::OnEdge(h) => {
                hint = h / 3;
                inside(&v, h / 3, h, q)
            }
            Location::Inside(t) => {
                hint = t;
                inside(&v, t, NONE, q)
            }
        };
        out.push(value);
    }
    Ok(out)
}

fn finite_query(q: &[f64], k: usize) -> Result<[f64; 2]> {
    if !q[0].is_finite() || !q[1].is_finite() {
        return Err(Error::invalid_input(format!(
            "query point {k} ({}, {}) is not finite",
            q[0], q[1]
        )));
    }
    Ok([q[0], q[1]])
}

/// Sibson's natural-neighbour coordinates of `q` strictly inside the hull, found in triangle
/// `t`: the neighbours and the areas their Voronoi cells would lose to `q`'s.
fn sibson_weights(v: &View, t: u32, q: [f64; 2]) -> Vec<(u32, f64)> {
    let p = |k: u32| [v.pts[2 * k as usize], v.pts[2 * k as usize + 1]];
    let flat = v.tris.as_flattened();
    let in_circle = |t: u32| {
        let [a, b, c] = v.tris[t as usize].map(p);
        incircle(a, b, c, q) > 0.0
    };
    // The cavity: triangles whose circumcircle holds q, grown from t.
    let mut cavity = vec![t];
    let mut member = std::collections::HashSet::from([t]);
    let mut k = 0;
    while k < cavity.len() {
        let u = cavity[k];
        k += 1;
        for h in 3 * u..3 * u + 3 {
            let g = v.twin[h as usize];
            if g != NONE && !member.contains(&(g / 3)) && in_circle(g / 3) {
                member.insert(g / 3);
                cavity.push(g / 3);
            }
        }
    }
    // Its boundary, counter-clockwise: half-edges of cavity triangles whose twin is outside.
    let boundary: Vec<u32> = cavity
        .iter()
        .flat_map(|&u| 3 * u..3 * u + 3)
        .filter(|&h| {
            let g = v.twin[h as usize];
            g == NONE || !member.contains(&(g / 3))
        })
        .collect();
    let mut after = std::collections::HashMap::new();
    for &h in &boundary {
        after.insert(flat[h as usize], h);
    }
    let mut ring = Vec::with_capacity(boundary.len());
    let mut h = boundary[0];
    for _ in 0..boundary.len() {
        ring.push(h);
        h = after[&flat[next(h) as usize]];
    }
    let cc = |t: u32| {
        let [a, b, c] = v.tris[t as usize].map(p);
        circumcentre(a, b, c)
    };
    let m = ring.len();
    let mut out = Vec::with_capacity(m);
    for i in 0..m {
        let e = ring[i]; // v_i -> v_{i+1}
        let e_prev = ring[(i + m - 1) % m]; // v_{i-1} -> v_i
        let vi = flat[e as usize];
        let (vn, vp) = (flat[next(e) as usize], flat[e_prev as usize]);
        let mut poly = vec![circumcentre(p(vi), p(vn), q)];
        // Cavity triangles around v_i, counter-clockwise from the one holding e.
        let mut g = e;
        loop {
            poly.push(cc(g / 3));
            let back = prev(g);
            if back == e_prev {
                break;
            }
            g = v.twin[back as usize];
        }
        poly.push(circumcentre(p(vp), p(vi), q));
        let area: f64 = (0..poly.len())
            .map(|k| {
                let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
                a[0] * b[1] - a[1] * b[0]
            })
            .sum::<f64>()
            / 2.0;
        out.push((vi, area.abs()));
    }
    out
}

/// Natural-neighbour (Sibson) interpolation of vertex `values` at each query point: the
/// weights are the areas the query's Voronoi cell would take from its neighbours'. Exact for
/// linear data; NaN outside the hull; piecewise linear on the hull's edges, where the
/// coordinates reduce to that.
///
/// Errors as for [`interpolate_linear`].
pub fn interpolate_natural<'a>(
    d: impl Into<DelaunayRef<'a>>,
    values: &[f64],
    queries: &[f64],
) -> Result<Vec<f64>> {
    interpolate(d.into(), values, queries, |v, t, h, q| {
        if h != NONE && v.twin[h as usize] == NONE {
            // On the hull: linear along the edge.
            return linear_in(v, values, t, q);
        }
        let w = sibson_weights(v, t, q);
        let total: f64 = w.iter().map(|x| x.1).sum();
        w.iter().map(|&(i, a)| a * values[i as usize]).sum::<f64>() / total
    })
}

#[cfg(test)]
mod tests {
    use super::super::voronoi::{Clip, voronoi};
    use super::super::{DelaunayOptions, delaunay};
    use super::*;

    use crate::test_rng::lcg;

    fn points(n: usize, seed: u64) -> Vec<f64> {
        let mut s = seed;
        (0..2 * n).map(|_| lcg(&mut s)).collect()
    }

    #[test]
    fn nearest_neighbours_match_brute_force() {
        let mut xy = points(700, 1);
        xy.extend_from_slice(&[xy[20], xy[21]]);
        let d = delaunay(&xy, &DelaunayOptions::default()).unwrap();
        let nn = nearest_neighbours(&d).unwrap();
        let n = xy.len() / 2;
        let p = |v: usize| [xy[2 * v], xy[2 * v + 1]];
        for (i, &got) in nn.iter().enumerate() {
            let best = (0..n)
                .filter(|&j| j != i)
                .min_by(|&a, &b| {
                    dist2(p(i), p(a))
                        .total_cmp(&dist2(p(i), p(b)))
                        .then(a.cmp(&b))
                })
                .unwrap();
            assert_eq!(
                dist2(p(i), p(got as usize)),
                dist2(p(i), p(best)),
                "point {i}"
            );
        }
        assert_eq!((nn[700], nn[10]), (10, 700));
    }

    #[test]
    fn mst_weight_matches_prim() {
        let xy = points(400, 2);
        let d = delaunay(&xy, &DelaunayOptions::default()).unwrap();
        let n = xy.len() / 2;
        let p = |v: usize| [xy[2 * v], xy[2 * v + 1]];
        let tree = euclidean_mst(&d).unwrap();
        assert_eq!(tree.len(), n - 1);
        let w: f64 = tree
            .iter()
            .map(|e| dist2(p(e[0] as usize), p(e[1] as usize)).sqrt())
            .sum();
        // Prim on the complete graph.
        let mut inside = vec![false; n];
        let mut key = vec![f64::INFINITY; n];
        key[0] = 0.0;
        let mut total = 0.0;
        for _ in 0..n {
            let u = (0..n)
                .filter(|&i| !inside[i])
                .min_by(|&a, &b| key[a].total_cmp(&key[b]))
                .unwrap();
            inside[u] = true;
            total += key[u];
            for v in 0..n {
                if !inside[v] {
                    key[v] = key[v].min(dist2(p(u), p(v)).sqrt());
                }
            }
        }
        assert!((w - total).abs() < 1e-9 * total, "{w} {total}");
    }

    #[test]
    fn interpolation_reproduces_linear_data() {
        let xy = points(500, 3);
        let d = delaunay(&xy, &DelaunayOptions::default()).unwrap();
        let f = |x: f64, y: f64| 3.0 * x - 2.0 * y + 0.5;
        let values: Vec<f64> = xy.chunks_exact(2).map(|c| f(c[0], c[1])).collect();
        let mut s = 77;
        let q: Vec<f64> = (0..400).map(|_| 0.2 + 0.6 * lcg(&mut s)).collect();
        for out in [
            interpolate_linear(&d, &values, &q).unwrap(),
            interpolate_natural(&d, &values, &q).unwrap(),
        ] {
            for (k, o) in out.iter().enumerate() {
                assert!((o - f(q[2 * k], q[2 * k + 1])).abs() < 1e-9, "{o}");
            }
        }
        let far = interpolate_natural(&d, &values, &[5.0, 5.0]).unwrap();
        assert!(far[0].is_nan());
        assert!(interpolate_linear(&d, &values, &[f64::NAN, 0.0]).is_err());
        assert!(interpolate_linear(&d, &values[1..], &[0.5, 0.5]).is_err());
    }

    #[test]
    fn sibson_weights_equal_stolen_voronoi_areas() {
        // Brute force: the area each neighbour's (box-clipped) Voronoi cell loses when q joins.
        let xy = points(200, 4);
        let q = [0.43, 0.57];
        let mut with_q = xy.clone();
        with_q.extend_from_slice(&q);
        let clip = Clip::Box([-3.0, -3.0, 4.0, 4.0]);
        let (before, after) = (
            voronoi(&xy, &clip).unwrap(),
            voronoi(&with_q, &clip).unwrap(),
        );
        let area = |v: &super::super::voronoi::Voronoi, i: usize| {
            let c: Vec<[f64; 2]> = v.cell_vertices
                [v.cell_offsets[i] as usize..v.cell_offsets[i + 1] as usize]
                .iter()
                .map(|&k| v.vertices[k as usize])
                .collect();
            (0..c.len())
                .map(|k| c[k][0] * c[(k + 1) % c.len()][1] - c[k][1] * c[(k + 1) % c.len()][0])
                .sum::<f64>()
                / 2.0
        };
        let d = delaunay(&xy, &DelaunayOptions::default()).unwrap();
        let v = view((&d).into()).unwrap();
        let Location::Inside(t) = v.locate(q, 0) else {
            panic!("q is inside")
        };
        let w = sibson_weights(&v, t, q);
        assert!(w.len() >= 3);
        for (i, a) in w {
            let stolen = area(&before, i as usize) - area(&after, i as usize);
            assert!((a - stolen).abs() < 1e-12, "neighbour {i}: {a} vs {stolen}");
        }
    }
}
