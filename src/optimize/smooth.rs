//! Vertex smoothing with the boundary and features fixed: Laplacian, Taubin's λ|μ
//! (shrink-free), and tangential smoothing projected back onto the input surface.
//!
//! On planar meshes a move that would turn a triangle over or flatten it (exact orientation
//! test) is not made, so smoothing never breaks a valid triangulation.

use crate::error::{Error, Result};
use crate::geom::predicates::orient2d;
use crate::geom::vec3::{P3, closest_on_triangle, cross, dot, norm, sub};
use crate::mesh::TriMesh;

/// A smoothing method.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Smoothing {
    /// Each free vertex moves halfway to the mean of its neighbours.
    Laplacian,
    /// Alternating Laplacian steps of +0.5 and -0.53 (Taubin, 1995): smooth without shrinking.
    Taubin,
    /// Laplacian steps within each vertex's tangent plane, then back onto the input surface;
    /// the shape stays, the triangles even out. A vertex with a triangle facing at a right
    /// angle or more from its normal (a bent tip; triangles under a quarter of the fan's mean
    /// area aside) stays.
    Tangential,
}

/// The share of its fan's mean area from which a triangle facing away from a vertex's normal
/// makes the vertex a bent tip, which tangential smoothing leaves.
const TIP_AREA_SHARE: f64 = 0.25;

/// Whether a vertex with fan normals `normals` (not normalised) summing to `n` is a bent tip:
/// a triangle around it faces at a right angle or more from `n`, so that its fan is no height
/// field over the tangent plane (the tip of a bent finger, cheburashka's), where a step in that
/// plane carries the vertex off the tip and the projection brings it back lower down, a little
/// more each round. Triangles under [`TIP_AREA_SHARE`] of the fan's mean area do not count: a
/// cap's or a needle's normal follows its corners' noise more than the surface, and counted,
/// they held cheburashka's caps of the input in place (five triangles under 5 degrees; a tenth
/// gives the same result, a half lets tips sink).
fn bent_tip(normals: &[P3], n: P3) -> bool {
    let area = normals.iter().map(|&x| norm(x)).sum::<f64>();
    let small = TIP_AREA_SHARE * area / normals.len() as f64;
    normals
        .iter()
        .any(|&x| dot(x, n) <= 0.0 && norm(x) >= small)
}

/// Smooths the free vertices of `mesh` for `iterations` rounds. Fixed: boundary vertices,
/// vertices on edges sharper than `feature_angle_deg` (0: no features), vertices of
/// non-manifold edges, and `locked`.
///
/// Errors: `InvalidArgument` for a feature angle outside [0, 180] or a locked vertex out
/// of range.
pub fn smooth(
    mesh: &mut TriMesh,
    method: Smoothing,
    iterations: usize,
    feature_angle_deg: f64,
    locked: &[u32],
) -> Result<()> {
    smooth_projected(mesh, method, iterations, feature_angle_deg, locked, true)
}

/// [`smooth`], with tangential steps projected back onto the mesh's own surface only where
/// `project`: a caller that projects every vertex onto a surface of its own next (remeshing,
/// onto its input) spares the search of two rings of triangles around each vertex.
pub(crate) fn smooth_projected(
    mesh: &mut TriMesh,
    method: Smoothing,
    iterations: usize,
    feature_angle_deg: f64,
    locked: &[u32],
    project: bool,
) -> Result<()> {
    crate::mesh::edges::check_feature_angle(feature_angle_deg)?;
    let nv = mesh.num_vertices();
    if let Some(&v) = locked.iter().find(|&&v| v as usize >= nv) {
        return Err(Error::invalid_argument(format!(
            "locked vertex {v} is out of range (the mesh has {nv} vertices)"
        )));
    }
    let dim = mesh.dim();
    let tris = mesh.triangles().to_vec();
    let input: Vec<P3> = (0..nv).map(|v| mesh.point3(v)).collect();
    let normal = |p: &[P3], t: usize| {
        let [a, b, c] = tris[t].map(|v| p[v as usize]);
        cross(sub(b, a), sub(c, a))
    };
    let mut fixed = vec![false; nv];
    for &v in locked {
        fixed[v as usize] = true;
    }
    for (v, on) in crate::mesh::edges::line_vertices(mesh, feature_angle_deg)
        .into_iter()
        .enumerate()
    {
        fixed[v] |= on;
    }
    let graph = crate::graph::Graph::of_mesh(mesh, crate::graph::MeshGraph::Vertex);
    let vt = crate::mesh::edges::vertex_triangles(&tris, nv);
    let mut pos = input.clone();
    let steps: Vec<f64> = match method {
        Smoothing::Laplacian | Smoothing::Tangential => vec![0.5; iterations],
        Smoothing::Taubin => (0..2 * iterations)
            .map(|i| if i % 2 == 0 { 0.5 } else { -0.53 })
            .collect(),
    };
    let projector = (project && method == Smoothing::Tangential && dim == 3)
        .then(|| Projector::new(&vt, &tris));
    for lambda in steps {
        let old = pos.clone();
        for v in 0..nv {
            if fixed[v] || graph.degree(v) == 0 {
                continue;
            }
            let k = graph.degree(v) as f64;
            let mut mean = [0.0; 3];
            for &u in graph.neighbours(v) {
                for a in 0..3 {
                    mean[a] += old[u as usize][a] / k;
                }
            }
            let mut step = sub(mean, old[v]);
            if method == Smoothing::Tangential && dim == 3 {
                let normals: smallvec::SmallVec<[P3; 16]> =
                    vt[v].iter().map(|&t| normal(&old, t as usize)).collect();
                let n = normals
                    .iter()
                    .fold([0.0; 3], |s, x| [s[0] + x[0], s[1] + x[1], s[2] + x[2]]);
                if bent_tip(&normals, n) {
                    continue;
                }
                let nn = dot(n, n);
                if nn > 0.0 {
                    let s = dot(step, n) / nn;
                    for a in 0..3 {
                        step[a] -= s * n[a];
                    }
                }
            }
            let mut p = [
                old[v][0] + lambda * step[0],
                old[v][1] + lambda * step[1],
                old[v][2] + lambda * step[2],
            ];
            if let Some(pr) = &projector {
                p = pr.project(p, v, &input, &tris);
            }
            if dim == 2 {
                // Keep every triangle around v counter-clockwise and proper.
                let q = |x: usize| {
                    if x == v {
                        [p[0], p[1]]
                    } else {
                        [pos[x][0], pos[x][1]]
                    }
                };
                let ok = vt[v].iter().all(|&t| {
                    let [a, b, c] = tris[t as usize].map(|x| x as usize);
                    orient2d(q(a), q(b), q(c)) > 0.0
                });
                if !ok {
                    continue;
                }
            }
            pos[v] = p;
        }
    }
    let coords: Vec<f64> = pos.iter().flat_map(|p| p[..dim].to_vec()).collect();
    *mesh = TriMesh::from_parts_unchecked(dim, coords, tris);
    Ok(())
}

/// Projection onto the input surface: the nearest point of the input triangles within two
/// rings of the vertex, as far as a smoothing step can carry it.
struct Projector {
    ring: Vec<Vec<u32>>,
}

impl Projector {
    /// From each vertex's triangles `vt`.
    fn new(vt: &[Vec<u32>], tris: &[[u32; 3]]) -> Self {
        let ring = (0..vt.len())
            .map(|v| {
                let mut r: Vec<u32> = Vec::new();
                for &t in &vt[v] {
                    for &u in &tris[t as usize] {
                        for &s in &vt[u as usize] {
                            if !r.contains(&s) {
                                r.push(s);
                            }
                        }
                    }
                }
                r
            })
            .collect();
        Projector { ring }
    }

    fn project(&self, p: P3, v: usize, input: &[P3], tris: &[[u32; 3]]) -> P3 {
        let mut best = (f64::INFINITY, p);
        for &t in &self.ring[v] {
            let [a, b, c] = tris[t as usize].map(|x| input[x as usize]);
            let q = closest_on_triangle(p, a, b, c);
            let d = sub(q, p);
            let d2 = dot(d, d);
            if d2 < best.0 {
                best = (d2, q);
            }
        }
        best.1
    }
}
