//! Triangulating one polygonal face of a mesh without inverted triangles and without
//! duplicate edges.
//!
//! Faces read from files may be non-convex and non-planar. The face is projected to the
//! coordinate plane its Newell normal is most aligned with, where exact orientation tests
//! decide which ears are convex and empty. A diagonal that joins two vertices already joined by
//! an edge of the mesh is never chosen, since it would make the mesh a multigraph (two quads
//! sharing a diagonal pair become a non-manifold edge).

use super::predicates::orient2d;
use std::collections::HashSet;

/// An undirected edge key.
#[inline]
pub fn edge_key(a: u32, b: u32) -> u64 {
    let (lo, hi) = if a < b { (a, b) } else { (b, a) };
    ((lo as u64) << 32) | hi as u64
}

/// How a face was triangulated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// Ears only: convex, empty, every diagonal new.
    Ears,
    /// The ears ran out; the rest is a fan around a new vertex at its centroid.
    CentroidFan,
    /// The face is degenerate (zero area or self-intersecting): some triangle may be flat or
    /// inverted, or a diagonal may repeat an edge.
    Degenerate,
}

/// Projects 3D points onto the plane dropping the axis of the largest Newell-normal component,
/// oriented so that the polygon's own winding is counter-clockwise when it is non-degenerate.
pub fn project(points: &[[f64; 3]]) -> Vec<[f64; 2]> {
    let mut n = [0.0f64; 3];
    for (i, p) in points.iter().enumerate() {
        let q = points[(i + 1) % points.len()];
        n[0] += (p[1] - q[1]) * (p[2] + q[2]);
        n[1] += (p[2] - q[2]) * (p[0] + q[0]);
        n[2] += (p[0] - q[0]) * (p[1] + q[1]);
    }
    let k = (0..3)
        .max_by(|&a, &b| n[a].abs().total_cmp(&n[b].abs()))
        .unwrap_or(2);
    let (u, v) = ((k + 1) % 3, (k + 2) % 3);
    if n[k] >= 0.0 {
        points.iter().map(|p| [p[u], p[v]]).collect()
    } else {
        points.iter().map(|p| [p[v], p[u]]).collect()
    }
}

fn min_angle_score(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    // sin of the smallest angle up to a common factor: 2*area / (longest two sides' product).
    let d = |p: [f64; 2], q: [f64; 2]| ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)).sqrt();
    let (ab, bc, ca) = (d(a, b), d(b, c), d(c, a));
    let area2 = orient2d(a, b, c).abs();
    let longest = ab.max(bc).max(ca);
    let others = ab * bc * ca / longest.max(f64::MIN_POSITIVE);
    area2 / others.max(f64::MIN_POSITIVE)
}

fn inside_closed(p: [f64; 2], a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> bool {
    p != a
        && p != b
        && p != c
        && orient2d(a, b, p) >= 0.0
        && orient2d(b, c, p) >= 0.0
        && orient2d(c, a, p) >= 0.0
}

/// One corner of the polygon being clipped: index, projected and 3D position.
#[derive(Clone, Copy)]
struct Corner {
    id: u32,
    xy: [f64; 2],
    p: [f64; 3],
}

/// Ear clipping of `poly` (no vertex repeated). Triangles keep the polygon's winding and go to
/// `out`; their new diagonals go to `edges`. With `strict`, only convex, empty ears with new
/// diagonals are cut, and false is returned (with `poly` what is left) when none remains;
/// otherwise the best available ear is always cut, preferring a new diagonal.
fn clip_ears(
    poly: &mut Vec<Corner>,
    edges: &mut HashSet<u64>,
    out: &mut Vec<[u32; 3]>,
    strict: bool,
) -> bool {
    while poly.len() > 3 {
        let n = poly.len();
        let mut best: Option<(usize, u8, f64)> = None;
        for i in 0..n {
            let (p, q) = (poly[(i + n - 1) % n], poly[(i + 1) % n]);
            let c = poly[i];
            let new_diagonal = !edges.contains(&edge_key(p.id, q.id));
            let convex = orient2d(p.xy, c.xy, q.xy) > 0.0;
            let empty = convex
                && (0..n)
                    .filter(|&j| j != i && j != (i + n - 1) % n && j != (i + 1) % n)
                    .all(|j| !inside_closed(poly[j].xy, p.xy, c.xy, q.xy));
            let rank = match (convex && empty, new_diagonal) {
                (true, true) => 2,
                (_, true) => 1,
                _ => 0,
            };
            if strict && rank < 2 {
                continue;
            }
            let score = min_angle_score(p.xy, c.xy, q.xy);
            if best.is_none_or(|(_, r, s)| (rank, score) > (r, s)) {
                best = Some((i, rank, score));
            }
        }
        let Some((i, _, _)) = best else { return false };
        let (p, q) = (poly[(i + n - 1) % n], poly[(i + 1) % n]);
        out.push([p.id, poly[i].id, q.id]);
        edges.insert(edge_key(p.id, q.id));
        poly.remove(i);
    }
    out.push([poly[0].id, poly[1].id, poly[2].id]);
    true
}

/// Triangulates the face `ids` (vertex indices, no repeats, at least 3) whose 3D positions are
/// `points`. `edges` holds every edge of the mesh so far and receives the new diagonals.
/// When a centroid vertex is needed, `new_vertex` is called with its position and returns its
/// index.
pub fn triangulate_face(
    ids: &[u32],
    points: &[[f64; 3]],
    edges: &mut HashSet<u64>,
    out: &mut Vec<[u32; 3]>,
    new_vertex: impl FnOnce([f64; 3]) -> u32,
) -> Outcome {
    let xy = project(points);
    let mut poly: Vec<Corner> = (0..ids.len())
        .map(|i| Corner {
            id: ids[i],
            xy: xy[i],
            p: points[i],
        })
        .collect();
    if clip_ears(&mut poly, edges, out, true) {
        return Outcome::Ears;
    }
    // No good ear is left. A fan from the centroid of what remains is valid when the centroid
    // sees every edge from the inside (exactly tested at the rounded centroid).
    let n = poly.len() as f64;
    let mut c3 = [0.0; 3];
    let mut c2 = [0.0; 2];
    for k in &poly {
        for (c, p) in c3.iter_mut().zip(k.p) {
            *c += p / n;
        }
        for (c, p) in c2.iter_mut().zip(k.xy) {
            *c += p / n;
        }
    }
    let star =
        (0..poly.len()).all(|i| orient2d(poly[i].xy, poly[(i + 1) % poly.len()].xy, c2) > 0.0);
    if star {
        let c = new_vertex(c3);
        for i in 0..poly.len() {
            out.push([poly[i].id, poly[(i + 1) % poly.len()].id, c]);
        }
        return Outcome::CentroidFan;
    }
    clip_ears(&mut poly, edges, out, false);
    Outcome::Degenerate
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(ids: &[u32], pts: &[[f64; 3]], edges: &mut HashSet<u64>) -> (Vec<[u32; 3]>, Outcome) {
        let mut out = Vec::new();
        let mut next = 100;
        let o = triangulate_face(ids, pts, edges, &mut out, |_| {
            next += 1;
            next
        });
        (out, o)
    }

    fn signed_area(t: [u32; 3], pts: &[[f64; 3]]) -> f64 {
        let (a, b, c) = (pts[t[0] as usize], pts[t[1] as usize], pts[t[2] as usize]);
        orient2d([a[0], a[1]], [b[0], b[1]], [c[0], c[1]])
    }

    #[test]
    fn non_convex_face_gives_no_inverted_triangle() {
        // An arrow head (reflex vertex 2), counter-clockwise.
        let pts = [
            [0., 0., 0.],
            [4., 0., 0.],
            [2., 1., 0.],
            [4., 4., 0.],
            [0., 4., 0.],
        ];
        for rot in 0..5 {
            let ids: Vec<u32> = (0..5).map(|i| ((i + rot) % 5) as u32).collect();
            let p: Vec<[f64; 3]> = ids.iter().map(|&i| pts[i as usize]).collect();
            let (tris, o) = run(&ids, &p, &mut HashSet::new());
            assert_eq!((tris.len(), o), (3, Outcome::Ears));
            assert!(tris.iter().all(|&t| signed_area(t, &pts) > 0.0), "{tris:?}");
        }
    }

    #[test]
    fn clockwise_face_keeps_its_winding() {
        let pts = [[0., 0., 0.], [0., 1., 0.], [1., 1., 0.], [1., 0., 0.]];
        let (tris, _) = run(&[0, 1, 2, 3], &pts, &mut HashSet::new());
        assert!(tris.iter().all(|&t| signed_area(t, &pts) < 0.0));
    }

    #[test]
    fn avoids_an_existing_diagonal() {
        let pts = [[0., 0., 0.], [1., 0., 0.], [1., 1., 0.], [0., 1., 0.]];
        for (a, b) in [(0u32, 2u32), (1, 3)] {
            let mut edges: HashSet<u64> = [edge_key(a, b)].into_iter().collect();
            let (tris, o) = run(&[0, 1, 2, 3], &pts, &mut edges);
            assert_eq!(o, Outcome::Ears);
            assert!(
                tris.iter().all(|t| !(t.contains(&a) && t.contains(&b))),
                "{tris:?}"
            );
        }
        // Both diagonals taken: a centroid fan.
        let mut edges: HashSet<u64> = [edge_key(0, 2), edge_key(1, 3)].into_iter().collect();
        let (tris, o) = run(&[0, 1, 2, 3], &pts, &mut edges);
        assert_eq!((tris.len(), o), (4, Outcome::CentroidFan));
    }

    #[test]
    fn projects_faces_in_any_plane() {
        // A quad in the y-z plane, facing -x.
        let pts = [[0., 0., 0.], [0., 0., 1.], [0., 1., 1.], [0., 1., 0.]];
        let (tris, o) = run(&[0, 1, 2, 3], &pts, &mut HashSet::new());
        assert_eq!((tris.len(), o), (2, Outcome::Ears));
    }
}
