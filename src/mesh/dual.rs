//! Dual control volumes for vertex-centred finite volumes, on planar meshes and surfaces.
//!
//! Each triangle `t` is cut by one dual-face segment per edge, from a point `Q` on the edge to
//! a point `P` inside (or, for the Voronoi dual, possibly outside) the triangle; the piece
//! `(a, Q, P)` goes to vertex `a` and `(Q, b, P)` to vertex `b`. The six pieces of a triangle
//! sum to its area whatever `P` and `Q` are, so the control volumes always sum to the mesh
//! area; areas are signed in the triangle's own plane, so an obtuse triangle's Voronoi
//! pieces may be negative, as the Voronoi dual of a non-Delaunay mesh is.

use super::connectivity::{EdgeList, edge_list};
use super::{NONE, TriMesh};
use crate::error::Result;
use crate::geom::vec3::{P3, cross, div, dot, norm, sub, triangle_normal};

/// Which dual.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DualKind {
    /// Edge midpoints joined to triangle centroids (the median dual of Barth).
    Median,
    /// Triangle centroids joined directly across each edge (the centroid dual): the dual face
    /// crosses the edge where the segment between the two centroids does (in the plane of
    /// the two triangles unfolded); boundary edges use their midpoints.
    Centroid,
    /// Circumcentres joined to edge midpoints (the Voronoi, or Dirichlet, dual).
    Voronoi,
}

/// Control volumes and dual faces.
#[derive(Debug, Clone)]
pub struct Dual {
    /// Control-volume area of each vertex (signed pieces summed).
    pub areas: Vec<f64>,
    /// The edges, as [`edge_list`] numbers them.
    pub edges: EdgeList,
    /// For each edge, the dual face's normal integrated over it (length × unit normal),
    /// pointing from the cell of `edges.vertices[e][0]` to that of `[1]`; 3 components.
    pub face_normals: Vec<P3>,
    /// For each edge, the length of its dual face.
    pub face_lengths: Vec<f64>,
    /// The polygon of each vertex's control volume as CSR: the points of vertex `v` are
    /// `polygon_points[polygon_offsets[v]..polygon_offsets[v + 1]]`, in order around it (the
    /// vertex itself is among them on the boundary).
    pub polygon_offsets: Vec<u32>,
    /// Polygon points, 3 coordinates each (z = 0 in 2D).
    pub polygon_points: Vec<P3>,
}

fn lerp(a: P3, b: P3, s: f64) -> P3 {
    [
        a[0] + s * (b[0] - a[0]),
        a[1] + s * (b[1] - a[1]),
        a[2] + s * (b[2] - a[2]),
    ]
}

fn centroid(a: P3, b: P3, c: P3) -> P3 {
    [
        (a[0] + b[0] + c[0]) / 3.0,
        (a[1] + b[1] + c[1]) / 3.0,
        (a[2] + b[2] + c[2]) / 3.0,
    ]
}

/// The circumcentre of a triangle in its plane (the centroid for a degenerate one, whose
/// circumcentre is at infinity).
fn circumcentre(a: P3, b: P3, c: P3) -> P3 {
    let u = sub(b, a);
    let v = sub(c, a);
    let w = cross(u, v);
    let w2 = dot(w, w);
    if w2 == 0.0 {
        return centroid(a, b, c);
    }
    let t1 = cross(w, u);
    let t2 = cross(v, w);
    let (uu, vv) = (dot(u, u), dot(v, v));
    let s = 0.5 / w2;
    [
        a[0] + s * (vv * t1[0] + uu * t2[0]),
        a[1] + s * (vv * t1[1] + uu * t2[1]),
        a[2] + s * (vv * t1[2] + uu * t2[2]),
    ]
}

/// Twice the signed area of (p, q, r) in the plane with unit normal `n`.
fn area2(p: P3, q: P3, r: P3, n: P3) -> f64 {
    dot(cross(sub(q, p), sub(r, p)), n)
}

/// The dual of `mesh`.
///
/// Errors: `Topology` for an edge of more than two triangles.
pub fn dual(mesh: &TriMesh, kind: DualKind) -> Result<Dual> {
    let edges = edge_list(mesh)?;
    let tris = mesh.triangles();
    let nv = mesh.num_vertices();
    let ne = edges.vertices.len();
    let p = |v: u32| mesh.point3(v as usize);
    let unit_normal = |t: usize| {
        let [a, b, c] = tris[t].map(p);
        let n = triangle_normal(a, b, c);
        let l = norm(n);
        if l > 0.0 { div(n, l) } else { [0.0, 0.0, 1.0] }
    };
    let inner: Vec<P3> = tris
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(p);
            match kind {
                DualKind::Median | DualKind::Centroid => centroid(a, b, c),
                DualKind::Voronoi => circumcentre(a, b, c),
            }
        })
        .collect();
    // The point on each edge.
    let on_edge: Vec<P3> = (0..ne)
        .map(|e| {
            let [a, b] = edges.vertices[e].map(p);
            let [t, s] = edges.triangles[e];
            if kind != DualKind::Centroid || s == NONE {
                return lerp(a, b, 0.5);
            }
            // Unfold: the centroids' distances from the edge line and positions along it.
            let ab = sub(b, a);
            let l2 = dot(ab, ab);
            let place = |g: P3| {
                let ag = sub(g, a);
                let along = dot(ag, ab) / l2;
                let off = norm(cross(ag, ab)) / l2.sqrt();
                (along, off)
            };
            let (lt, ht) = place(inner[t as usize]);
            let (ls, hs) = place(inner[s as usize]);
            let lam = if ht + hs > 0.0 {
                (lt * hs + ls * ht) / (ht + hs)
            } else {
                0.5
            };
            lerp(a, b, lam)
        })
        .collect();
    let mut areas = vec![0.0; nv];
    let mut face_normals = vec![[0.0; 3]; ne];
    let mut face_lengths = vec![0.0; ne];
    for (t, tri) in tris.iter().enumerate() {
        let n = unit_normal(t);
        let pt = inner[t];
        for i in 0..3 {
            let (a, b) = (tri[i], tri[(i + 1) % 3]);
            let e = edges.of_triangle[t][i] as usize;
            let q = on_edge[e];
            areas[a as usize] += 0.5 * area2(p(a), q, pt, n);
            areas[b as usize] += 0.5 * area2(q, p(b), pt, n);
            // The segment Q → P, its normal in the triangle's plane pointing from a to b.
            let d = sub(pt, q);
            let mut f = cross(d, n);
            if a != edges.vertices[e][0] {
                f = [-f[0], -f[1], -f[2]];
            }
            for k in 0..3 {
                face_normals[e][k] += f[k];
            }
            face_lengths[e] += norm(d);
        }
    }
    let (polygon_offsets, polygon_points) = polygons(mesh, &edges, &inner, &on_edge);
    Ok(Dual {
        areas,
        edges,
        face_normals,
        face_lengths,
        polygon_offsets,
        polygon_points,
    })
}

/// Each vertex's control-volume polygon: around the vertex, the point on each edge and the
/// inner point of each triangle; on the boundary it starts and ends at the vertex. Vertices
/// without a single fan (non-manifold or inconsistently oriented neighbourhoods) list their
/// pieces triangle by triangle.
fn polygons(mesh: &TriMesh, edges: &EdgeList, inner: &[P3], on_edge: &[P3]) -> (Vec<u32>, Vec<P3>) {
    let nv = mesh.num_vertices();
    let mut offsets = vec![0u32; nv + 1];
    let mut points = Vec::new();
    let conn = super::connectivity::Connectivity::new(mesh).ok();
    let tris = mesh.triangles();
    let edge_of = |t: u32, a: u32, b: u32| {
        let tri = tris[t as usize];
        (0..3)
            .find(|&i| {
                let (x, y) = (tri[i], tri[(i + 1) % 3]);
                (x == a && y == b) || (x == b && y == a)
            })
            .map(|i| edges.of_triangle[t as usize][i] as usize)
    };
    for v in 0..nv {
        let ring = conn.as_ref().and_then(|c| c.one_ring(v).ok());
        match ring {
            Some(r) if !r.triangles.is_empty() => {
                if r.boundary {
                    points.push(mesh.point3(v));
                }
                for (k, &t) in r.triangles.iter().enumerate() {
                    if let Some(e) = edge_of(t, v as u32, r.vertices[k]) {
                        points.push(on_edge[e]);
                    }
                    points.push(inner[t as usize]);
                }
                if r.boundary {
                    if let (Some(&t), Some(&w)) = (r.triangles.last(), r.vertices.last()) {
                        if let Some(e) = edge_of(t, v as u32, w) {
                            points.push(on_edge[e]);
                        }
                    }
                }
            }
            _ => {
                for (t, tri) in tris.iter().enumerate() {
                    if let Some(i) = tri.iter().position(|&x| x as usize == v) {
                        let prev = tri[(i + 2) % 3];
                        let nxt = tri[(i + 1) % 3];
                        if let Some(e) = edge_of(t as u32, v as u32, nxt) {
                            points.push(on_edge[e]);
                        }
                        points.push(inner[t]);
                        if let Some(e) = edge_of(t as u32, v as u32, prev) {
                            points.push(on_edge[e]);
                        }
                    }
                }
            }
        }
        offsets[v + 1] = points.len() as u32;
    }
    (offsets, points)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn areas_sum_to_the_mesh_area_and_faces_close_cells() {
        // A non-Delaunay, non-convex patch with an obtuse triangle.
        let m = TriMesh::new(
            2,
            vec![0., 0., 4., 0., 4.5, 3., 0., 3., 1.2, 0.5],
            vec![[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]],
        )
        .unwrap();
        let total: f64 = (0..4)
            .map(|t| crate::mesh::quality::triangle_quality(&m, t).area)
            .sum();
        for kind in [DualKind::Median, DualKind::Centroid, DualKind::Voronoi] {
            let d = dual(&m, kind).unwrap();
            let s: f64 = d.areas.iter().sum();
            assert!(
                (s - total).abs() <= 1e-12 * total,
                "{kind:?}: {s} vs {total}"
            );
            // The interior vertex 4's faces close: their normals sum to zero (divergence
            // theorem on its cell).
            let mut sum = [0.0; 3];
            for (e, v) in d.edges.vertices.iter().enumerate() {
                let sign = if v[0] == 4 {
                    1.0
                } else if v[1] == 4 {
                    -1.0
                } else {
                    0.0
                };
                for (s, n) in sum.iter_mut().zip(&d.face_normals[e]) {
                    *s += sign * n;
                }
            }
            assert!(norm(sum) < 1e-12, "{kind:?}: {sum:?}");
            assert_eq!(d.polygon_offsets.len(), 6);
            assert_eq!(d.polygon_offsets[5] - d.polygon_offsets[4], 8);
        }
    }
}
