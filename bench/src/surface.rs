//! Distances between surfaces for the simplification benchmark: points sampled on each
//! triangle (centroid, an edge midpoint, a corner) and their distance to the nearest triangle
//! of the other surface (umesh's `SurfaceTree`); the Hausdorff distance also takes every
//! corner and edge midpoint, so that no vertex's spike goes unseen.

use umesh::TriMesh;

use umesh::geom::nearest::SurfaceTree;
use umesh::geom::vec3::{P3 as P, div, dot, min_angle, sub, triangle_normal};

/// The middle of segment (p, q) (the same whichever end comes first).
fn mid(p: P, q: P) -> P {
    div([p[0] + q[0], p[1] + q[1], p[2] + q[2]], 2.0)
}

/// A triangle surface with a tree for nearest-triangle queries.
pub struct Surface {
    tree: SurfaceTree,
    pub diag: f64,
}

impl Surface {
    pub fn new(m: &TriMesh) -> Self {
        let tree = SurfaceTree::new(m);
        let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
        for q in tree.points() {
            for a in 0..3 {
                lo[a] = lo[a].min(q[a]);
                hi[a] = hi[a].max(q[a]);
            }
        }
        let diag = dot(sub(hi, lo), sub(hi, lo)).sqrt();
        Surface { tree, diag }
    }

    /// The nearest triangle to q and its squared distance.
    pub fn nearest(&self, q: P) -> (u32, f64) {
        self.tree
            .nearest(q)
            .map_or((u32::MAX, f64::INFINITY), |n| (n.triangle, n.dist2))
    }

    /// Points on each triangle that the RMS figure averages over, alike for every triangle:
    /// its centroid, the middle of its first edge and its first corner.
    fn samples(&self) -> impl Iterator<Item = [P; 3]> + '_ {
        self.tree.triangles().iter().map(move |tri| {
            let [a, b, c] = tri.map(|v| self.tree.points()[v as usize]);
            let centroid = div(
                [a[0] + b[0] + c[0], a[1] + b[1] + c[1], a[2] + b[2] + c[2]],
                3.0,
            );
            [centroid, mid(a, b), a]
        })
    }

    /// Every corner and every edge's middle, once each, which the largest distance takes
    /// besides the samples (so that a spike at a vertex counts whichever triangle lists it
    /// first).
    fn corners_and_middles(&self) -> Vec<P> {
        let points = self.tree.points();
        let mut corner = vec![false; points.len()];
        let mut edges = std::collections::HashSet::new();
        for tri in self.tree.triangles() {
            for i in 0..3 {
                let (a, b) = (tri[i], tri[(i + 1) % 3]);
                corner[a as usize] = true;
                edges.insert((a.min(b), a.max(b)));
            }
        }
        let corners = (0..points.len()).filter(|&v| corner[v]).map(|v| points[v]);
        let middles = edges
            .into_iter()
            .map(|(a, b)| mid(points[a as usize], points[b as usize]));
        corners.chain(middles).collect()
    }

    fn normal(&self, t: u32) -> P {
        let [a, b, c] = self.tree.triangles()[t as usize].map(|v| self.tree.points()[v as usize]);
        triangle_normal(a, b, c)
    }

    /// The smallest angle of any triangle, degrees.
    pub fn min_angle_deg(&self) -> f64 {
        self.tree
            .triangles()
            .iter()
            .map(|tri| min_angle(tri.map(|v| self.tree.points()[v as usize])).to_degrees())
            .fold(180.0, f64::min)
    }

    /// Triangles of `other` with an angle under `bound_deg` where this surface has none: no
    /// triangle of this surface with such an angle has its centroid within the longest edge
    /// of the other's triangle from that triangle's centroid.
    pub fn new_slivers(&self, other: &Surface, bound_deg: f64) -> usize {
        let slivers = |s: &Surface| -> Vec<(P, f64)> {
            s.tree
                .triangles()
                .iter()
                .map(|tri| tri.map(|v| s.tree.points()[v as usize]))
                .filter(|&p| min_angle(p).to_degrees() < bound_deg)
                .map(|[a, b, c]| {
                    let centroid = [
                        (a[0] + b[0] + c[0]) / 3.0,
                        (a[1] + b[1] + c[1]) / 3.0,
                        (a[2] + b[2] + c[2]) / 3.0,
                    ];
                    let longest2 = [sub(a, b), sub(b, c), sub(c, a)]
                        .iter()
                        .map(|&e| dot(e, e))
                        .fold(0.0, f64::max);
                    (centroid, longest2)
                })
                .collect()
        };
        let here = slivers(self);
        slivers(other)
            .into_iter()
            .filter(|&(c, longest2)| {
                !here.iter().any(|&(h, _)| {
                    let d = sub(h, c);
                    dot(d, d) <= longest2
                })
            })
            .count()
    }

    /// Triangles of `other` facing against the triangle of this surface nearest their centroid.
    pub fn inverted(&self, other: &Surface) -> usize {
        other
            .tree
            .triangles()
            .iter()
            .enumerate()
            .filter(|(i, tri)| {
                let [a, b, c] = tri.map(|v| other.tree.points()[v as usize]);
                let centroid = [
                    (a[0] + b[0] + c[0]) / 3.0,
                    (a[1] + b[1] + c[1]) / 3.0,
                    (a[2] + b[2] + c[2]) / 3.0,
                ];
                let (t, _) = self.nearest(centroid);
                dot(self.normal(t), other.normal(*i as u32)) < 0.0
            })
            .count()
    }
}

/// Symmetric errors relative to `a`'s bounding-box diagonal.
pub struct Comparison {
    pub hausdorff: f64,
    pub rms: f64,
}

pub fn compare(a: &Surface, b: &Surface) -> Comparison {
    let one = |from: &Surface, to: &Surface| {
        let (mut mx, mut sum, mut count) = (0.0f64, 0.0, 0usize);
        for q in from.samples().flatten() {
            let d = to.nearest(q).1;
            mx = mx.max(d);
            sum += d;
            count += 1;
        }
        for q in from.corners_and_middles() {
            mx = mx.max(to.nearest(q).1);
        }
        (mx.sqrt(), (sum / count.max(1) as f64).sqrt())
    };
    let (h1, r1) = one(a, b);
    let (h2, r2) = one(b, a);
    Comparison {
        hausdorff: h1.max(h2) / a.diag,
        rms: r1.max(r2) / a.diag,
    }
}

/// Whether `result` keeps `input`'s genus, boundary loops and components, and makes no
/// non-manifold edge it did not have.
pub fn topology_kept(input: &TriMesh, result: &TriMesh) -> bool {
    let (t0, t1) = (umesh::topology(input), umesh::topology(result));
    t0.genus == t1.genus
        && t0.num_boundary_loops == t1.num_boundary_loops
        && t0.num_components == t1.num_components
        && t1.num_nonmanifold_edges <= t0.num_nonmanifold_edges
}
