//! The nearest point of a triangle surface to a query point, through a bounding-box tree.
//!
//! A uniform grid (its cells sized by the triangle count, as the first version here had) holds
//! some dozens of triangles a cell on a fine surface and visits 27 cells for most queries:
//! remeshing the bunny spent four fifths of its time in them. The tree splits the triangles at
//! the median of their centroids along the longest axis down to a few a leaf, so that its
//! boxes follow the surface however its triangles are spread, and a query descends nearer
//! child first and leaves every box farther than the nearest triangle found.

use super::vec3::{P3, closest_on_triangle, dot, sub};
use crate::mesh::TriMesh;

/// What [`SurfaceTree::nearest`] finds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nearest {
    /// The nearest triangle (the lowest index among equally near ones).
    pub triangle: u32,
    /// Its point nearest to the query.
    pub point: P3,
    /// The squared distance.
    pub dist2: f64,
}

/// Triangles a leaf holds at most.
const LEAF: usize = 4;

/// A box of the tree: a leaf lists `count` triangles from `first` in the tree's order; an inner
/// node (`count` 0) has its first child next to it and its second at `first`.
#[derive(Debug, Clone, Copy)]
struct Node {
    lo: P3,
    hi: P3,
    first: u32,
    count: u32,
}

/// Nearest points on a fixed triangle surface, through a tree of triangle boxes.
///
/// The answer is exact for the distances as [`closest_on_triangle`] computes them: the least of
/// them over every triangle, as a search of all would find it. Each box is widened by some
/// rounding units of the largest coordinate, so that it holds every point the computation
/// finds on its triangles, and a box is left only when it is farther than the nearest
/// distance so far by more than the rounding of the two squared distances.
#[derive(Debug, Clone)]
pub struct SurfaceTree {
    p: Vec<P3>,
    t: Vec<[u32; 3]>,
    /// The triangles in the leaves' order.
    order: Vec<u32>,
    nodes: Vec<Node>,
}

/// Squared distance from `q` to the box (`lo`, `hi`): 0 inside.
#[inline]
fn box_dist2(q: P3, lo: P3, hi: P3) -> f64 {
    let mut d2 = 0.0;
    for a in 0..3 {
        let d = (lo[a] - q[a]).max(q[a] - hi[a]).max(0.0);
        d2 += d * d;
    }
    d2
}

/// Whether a box at squared distance `box_d2` may hold a triangle computed no farther than
/// `best`: a point in the box is computed at least `box_d2` less some rounding units of it
/// (a squared distance is a sum of three rounded squares of rounded differences).
#[inline]
fn may_hold(box_d2: f64, best: f64) -> bool {
    box_d2 * (1.0 - 16.0 * f64::EPSILON) <= best
}

impl SurfaceTree {
    /// The tree of `m`'s triangles (2D meshes lie at z = 0).
    pub fn new(m: &TriMesh) -> Self {
        let p: Vec<P3> = (0..m.num_vertices()).map(|v| m.point3(v)).collect();
        let t = m.triangles().to_vec();
        // The computed closest points stray from their triangle by a few rounding units of
        // its coordinates: the boxes are widened by more.
        let largest = p
            .iter()
            .flatten()
            .filter(|c| c.is_finite())
            .fold(0.0f64, |m, c| m.max(c.abs()));
        let widen = 64.0 * f64::EPSILON * largest;
        let boxes: Vec<(P3, P3)> = t
            .iter()
            .map(|tri| {
                let [a, b, c] = tri.map(|v| p[v as usize]);
                let lo = [0, 1, 2].map(|k| a[k].min(b[k]).min(c[k]) - widen);
                let hi = [0, 1, 2].map(|k| a[k].max(b[k]).max(c[k]) + widen);
                (lo, hi)
            })
            .collect();
        let mut order: Vec<u32> = (0..t.len() as u32).collect();
        let mut nodes = Vec::with_capacity(2 * t.len().div_ceil(LEAF));
        if !t.is_empty() {
            build(&boxes, &mut order, 0, &mut nodes);
        }
        SurfaceTree { p, t, order, nodes }
    }

    /// The triangle nearest to `q`, the point of it nearest to `q`, and their squared
    /// distance; `None` for a surface without triangles.
    pub fn nearest(&self, q: P3) -> Option<Nearest> {
        let mut best: Option<Nearest> = None;
        // Depth first, each inner node pushing at most its two children: the stack holds at
        // most one entry a level and one more (the tree's depth is the binary logarithm of
        // the leaves, well under 60 for any mesh that fits in memory).
        let mut stack = [(0u32, 0.0f64); 64];
        let mut top = usize::from(!self.nodes.is_empty());
        while top > 0 {
            top -= 1;
            let (i, d2) = stack[top];
            if best.is_some_and(|b| !may_hold(d2, b.dist2)) {
                continue;
            }
            let n = &self.nodes[i as usize];
            if n.count > 0 {
                let leaf = &self.order[n.first as usize..(n.first + n.count) as usize];
                for &t in leaf {
                    let [a, b, c] = self.t[t as usize];
                    let (a, b, c) = (self.p[a as usize], self.p[b as usize], self.p[c as usize]);
                    let x = closest_on_triangle(q, a, b, c);
                    let d = sub(x, q);
                    let dd = dot(d, d);
                    if best.is_none_or(|n| dd < n.dist2 || dd == n.dist2 && t < n.triangle) {
                        best = Some(Nearest {
                            triangle: t,
                            point: x,
                            dist2: dd,
                        });
                    }
                }
                continue;
            }
            // The nearer child is searched first: pushed last.
            let (l, r) = (i + 1, n.first);
            let (nl, nr) = (&self.nodes[l as usize], &self.nodes[r as usize]);
            let (dl, dr) = (box_dist2(q, nl.lo, nl.hi), box_dist2(q, nr.lo, nr.hi));
            let (far, near) = if dl <= dr {
                ((r, dr), (l, dl))
            } else {
                ((l, dl), (r, dr))
            };
            for (c, dc) in [far, near] {
                if best.is_none_or(|b| may_hold(dc, b.dist2)) {
                    stack[top] = (c, dc);
                    top += 1;
                }
            }
        }
        // NaN coordinates compare with nothing: such a query finds no triangle.
        best.filter(|b| !b.dist2.is_nan())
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

/// Builds the subtree of the triangles `order` (whose first is at `offset` in the whole
/// order) into `nodes`, depth first: split at the median of their boxes' centres along the
/// longest axis of those centres' extent (ties by index, so that the tree depends on the mesh
/// alone).
fn build(boxes: &[(P3, P3)], order: &mut [u32], offset: usize, nodes: &mut Vec<Node>) {
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    let (mut clo, mut chi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    let centre = |t: u32, a: usize| {
        let (l, h) = boxes[t as usize];
        0.5 * (l[a] + h[a])
    };
    for &t in order.iter() {
        let (l, h) = boxes[t as usize];
        for a in 0..3 {
            lo[a] = lo[a].min(l[a]);
            hi[a] = hi[a].max(h[a]);
            let c = centre(t, a);
            clo[a] = clo[a].min(c);
            chi[a] = chi[a].max(c);
        }
    }
    let me = nodes.len();
    nodes.push(Node {
        lo,
        hi,
        first: offset as u32,
        count: order.len() as u32,
    });
    if order.len() <= LEAF {
        return;
    }
    let axis = (0..3)
        .max_by(|&a, &b| (chi[a] - clo[a]).total_cmp(&(chi[b] - clo[b])))
        .unwrap_or(0);
    let mid = order.len() / 2;
    order.select_nth_unstable_by(mid, |&x, &y| {
        centre(x, axis).total_cmp(&centre(y, axis)).then(x.cmp(&y))
    });
    let (left, right) = order.split_at_mut(mid);
    build(boxes, left, offset, nodes);
    let second = nodes.len() as u32;
    build(boxes, right, offset + mid, nodes);
    nodes[me].first = second;
    nodes[me].count = 0;
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The least distance of all triangles, the lowest index among equals.
    fn brute(m: &TriMesh, q: P3) -> (f64, u32) {
        (0..m.num_triangles())
            .map(|t| {
                let [a, b, c] = m.triangles()[t].map(|v| m.point3(v as usize));
                let d = sub(closest_on_triangle(q, a, b, c), q);
                (dot(d, d), t as u32)
            })
            .fold((f64::INFINITY, u32::MAX), |x, y| {
                if y.0 < x.0 || y.0 == x.0 && y.1 < x.1 {
                    y
                } else {
                    x
                }
            })
    }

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
        let g = SurfaceTree::new(&m);
        let mut seed = 7u64;
        let mut rand = move || crate::test_rng::lcg(&mut seed);
        // Points off the surface, on it, at its vertices (where several triangles are equally
        // near), and far away.
        let mut queries = vec![
            [3.3, 4.1, 2.0],
            [-2.0, 5.0, 0.0],
            [9.9, 0.2, -1.0],
            [1e6, -3e5, 7.0],
        ];
        queries.extend(
            (0..300).map(|_| [12.0 * rand() - 1.0, 12.0 * rand() - 1.0, 3.0 * rand() - 1.0]),
        );
        queries.extend((0..40).map(|v| m.point3(v * 3)));
        for q in queries {
            let n = g.nearest(q).unwrap();
            assert_eq!((n.dist2, n.triangle), brute(&m, q), "{q:?}");
        }
    }

    /// A surface of triangles of very different sizes, clustered: a fine patch beside coarse
    /// ones, as CAD meshes have them, and a sliver; every query agrees with the full search.
    #[test]
    fn nearest_on_uneven_triangles_equals_brute_force() {
        let mut seed = 11u64;
        let mut rand = move || crate::test_rng::lcg(&mut seed);
        let mut c = Vec::new();
        let mut t = Vec::new();
        for k in 0..400u32 {
            let scale = if k % 10 == 0 { 50.0 } else { 0.01 };
            let o = [rand() * 3.0, rand() * 3.0, rand()];
            for _ in 0..3 {
                c.extend([0, 1, 2].map(|a| o[a] + scale * (rand() - 0.5)));
            }
            t.push([3 * k, 3 * k + 1, 3 * k + 2]);
        }
        c.extend([0.0, 0.0, 0.0, 100.0, 0.0, 0.0, 50.0, 1e-9, 0.0]);
        t.push([1200, 1201, 1202]);
        let m = TriMesh::new(3, c, t).unwrap();
        let g = SurfaceTree::new(&m);
        for _ in 0..500 {
            let q = [rand() * 4.0 - 0.5, rand() * 4.0 - 0.5, rand() * 2.0 - 0.5];
            let n = g.nearest(q).unwrap();
            assert_eq!((n.dist2, n.triangle), brute(&m, q), "{q:?}");
        }
    }

    #[test]
    fn an_empty_surface_has_no_nearest_triangle() {
        let m = TriMesh::new(3, vec![0.0; 9], Vec::new()).unwrap();
        assert!(SurfaceTree::new(&m).nearest([0.0; 3]).is_none());
    }
}
