//! Edge swaps that lower a chosen cost, repeated until none does.
//!
//! An interior edge (a, b) between triangles (a, b, c) and (b, a, d) is replaced by (c, d) when
//! the cost of the two new triangles is lower, the graph stays simple (c and d not already
//! joined), neither new triangle folds over (exact orientation in 2D; on surfaces no normal
//! turns past the bound) or degenerates, and the edge is not a constraint: a boundary, a
//! feature sharper than the feature angle, or one the caller protects.

use crate::error::{Error, Result};
use crate::geom::predicates::{incircle, orient2d};
use crate::geom::vec3::{P3, apart, cross, dot, is_crease, min_angle, norm, sub};
use crate::mesh::{NONE, TriMesh};

/// The smallest angle below which a valence swap may not bring either new triangle, unless the
/// pair's smallest angle grows. Remeshing the bunny, the rocker-arm and cheburashka at their
/// mean edge length with creases kept at 40 degrees, a swap for valence alone left 41, 59 and
/// 77 triangles under 20 degrees, this bound 17, 19 and 42 (CGAL's isotropic remeshing 22, 29
/// and 47).
pub const VALENCE_SWAP_MIN_ANGLE_DEG: f64 = 20.0;

/// What a swap must lower.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SwapCriterion {
    /// Planar meshes: the in-circle test (Lawson's flips to the Delaunay triangulation).
    Delaunay,
    /// The smaller of the two triangles' smallest angles must grow.
    MaxMinAngle,
    /// The angle between the two triangles' normals must shrink (smoother surfaces).
    DihedralSmoothness,
    /// The squared deviation of the four vertices' valences from 6 (4 on the boundary) must
    /// shrink, and neither new triangle's smallest angle may fall below
    /// [`VALENCE_SWAP_MIN_ANGLE_DEG`] unless the pair's smallest angle grows.
    Valence,
}

/// Swaps edges of `mesh` (2D or 3D, manifold, consistently oriented) until no swap lowers the
/// cost, or `max_passes` passes over the edges are done. `protected(a, b)` marks edges that
/// must stay; edges sharper than `feature_angle_deg` (0: none) stay too. Returns the number of
/// swaps.
///
/// Errors: `InvalidArgument` for the Delaunay criterion on a 3D mesh, a feature angle outside
/// [0, 180] or a normal deviation outside (0, 180]; `Topology` for a non-manifold or
/// inconsistently oriented mesh (named).
pub fn swap_edges(
    mesh: &mut TriMesh,
    criterion: SwapCriterion,
    feature_angle_deg: f64,
    max_normal_deviation_deg: f64,
    max_passes: usize,
    protected: &dyn Fn(u32, u32) -> bool,
) -> Result<u64> {
    if criterion == SwapCriterion::Delaunay && mesh.dim() != 2 {
        return Err(Error::invalid_argument(
            "the Delaunay swap criterion is for planar meshes; use max-min angle on surfaces",
        ));
    }
    if !(max_normal_deviation_deg > 0.0 && max_normal_deviation_deg <= 180.0) {
        return Err(Error::invalid_argument(format!(
            "max_normal_deviation_deg is {max_normal_deviation_deg}; it must be in (0, 180]"
        )));
    }
    crate::mesh::edges::check_feature_angle(feature_angle_deg)?;
    let mut twin = mesh.twins()?.to_vec();
    let nv = mesh.num_vertices();
    let pos: Vec<P3> = (0..nv).map(|v| mesh.point3(v)).collect();
    let planar = mesh.dim() == 2;
    let mut tris = mesh.triangles().to_vec();
    let mut vt = crate::mesh::edges::vertex_triangles(&tris, nv);
    let mut valence = vec![0i64; nv];
    let mut on_boundary = vec![false; nv];
    for (t, tri) in tris.iter().enumerate() {
        for (i, &v) in tri.iter().enumerate() {
            let h = 3 * t + i;
            if twin[h] == NONE {
                on_boundary[v as usize] = true;
                on_boundary[tri[(i + 1) % 3] as usize] = true;
            }
            // Each edge once: from its lower half-edge, or its only one.
            if twin[h] == NONE || twin[h] > h as u32 {
                valence[v as usize] += 1;
                valence[tri[(i + 1) % 3] as usize] += 1;
            }
        }
    }
    let cos_dev = max_normal_deviation_deg.to_radians().cos();
    let normal = |tris: &[[u32; 3]], t: usize| {
        let [a, b, c] = tris[t].map(|v| pos[v as usize]);
        cross(sub(b, a), sub(c, a))
    };
    // Feature edges are fixed by the input's dihedral angles.
    let mut feature = vec![false; twin.len()];
    if feature_angle_deg > 0.0 {
        for h in 0..twin.len() {
            let g = twin[h];
            if g != NONE {
                feature[h] = is_crease(
                    normal(&tris, h / 3),
                    normal(&tris, g as usize / 3),
                    feature_angle_deg,
                );
            }
        }
    }
    let target = |v: u32| if on_boundary[v as usize] { 4 } else { 6 };
    let mut swaps = 0u64;
    for _pass in 0..max_passes {
        let mut changed = false;
        for h in 0..twin.len() {
            let g = twin[h];
            if g == NONE || (g as usize) < h || feature[h] {
                continue;
            }
            let (t1, i) = (h / 3, h % 3);
            let (t2, j) = (g as usize / 3, g as usize % 3);
            let (a, b, c) = (tris[t1][i], tris[t1][(i + 1) % 3], tris[t1][(i + 2) % 3]);
            let d = tris[t2][(j + 2) % 3];
            if c == d || protected(a, b) {
                continue;
            }
            if vt[c as usize]
                .iter()
                .any(|&t| tris[t as usize].contains(&d))
            {
                continue; // (c, d) exists already: the graph would not stay simple
            }
            let (pa, pb, pc, pd) = (
                pos[a as usize],
                pos[b as usize],
                pos[c as usize],
                pos[d as usize],
            );
            // The new triangles (c, a, d) and (d, b, c) must be proper.
            if planar {
                let q = |p: P3| [p[0], p[1]];
                if orient2d(q(pc), q(pa), q(pd)) <= 0.0 || orient2d(q(pd), q(pb), q(pc)) <= 0.0 {
                    continue;
                }
            } else {
                let (o1, o2) = (normal(&tris, t1), normal(&tris, t2));
                let (u1, v1, u2, v2) = (sub(pa, pc), sub(pd, pc), sub(pb, pd), sub(pc, pd));
                let (n1, n2) = (cross(u1, v1), cross(u2, v2));
                // A normal within rounding of zero points anywhere: a swap across a straight
                // feature line's three vertices (which remeshing makes, splitting it) passed
                // on its rounding, and the next split put two vertices an ulp apart.
                if !(apart(n1, u1, v1) && apart(n2, u2, v2)) {
                    continue;
                }
                let ok = |n: P3, o: P3| dot(n, o) > cos_dev * norm(n) * norm(o);
                if !(ok(n1, o1) && ok(n1, o2) && ok(n2, o1) && ok(n2, o2)) {
                    continue;
                }
            }
            // The pair's smallest angle before and after the swap.
            let shapes = || {
                (
                    min_angle([pa, pb, pc]).min(min_angle([pb, pa, pd])),
                    min_angle([pc, pa, pd]).min(min_angle([pd, pb, pc])),
                )
            };
            let better = match criterion {
                SwapCriterion::Delaunay => {
                    incircle(
                        [pa[0], pa[1]],
                        [pb[0], pb[1]],
                        [pc[0], pc[1]],
                        [pd[0], pd[1]],
                    ) > 0.0
                }
                SwapCriterion::MaxMinAngle => {
                    let (before, after) = shapes();
                    after > before
                }
                SwapCriterion::DihedralSmoothness => {
                    let angle =
                        |x: P3, y: P3| (dot(x, y) / (norm(x) * norm(y))).clamp(-1.0, 1.0).acos();
                    let before = angle(normal(&tris, t1), normal(&tris, t2));
                    let after = angle(
                        cross(sub(pa, pc), sub(pd, pc)),
                        cross(sub(pb, pd), sub(pc, pd)),
                    );
                    after < before
                }
                SwapCriterion::Valence => {
                    let dev = |v: u32, delta: i64| (valence[v as usize] + delta - target(v)).pow(2);
                    let before = dev(a, 0) + dev(b, 0) + dev(c, 0) + dev(d, 0);
                    let after = dev(a, -1) + dev(b, -1) + dev(c, 1) + dev(d, 1);
                    // Regularity is not bought with shape: valence alone swaps across a curved
                    // feature line's three vertices into a sliver that no smoothing mends (the
                    // line's vertices stay on it), and elsewhere leaves needles for the
                    // smoothing to undo.
                    after < before && {
                        let (old, new) = shapes();
                        new >= old || new >= VALENCE_SWAP_MIN_ANGLE_DEG.to_radians()
                    }
                }
            };
            if !better {
                continue;
            }
            // Flip: (a, b, c), (b, a, d) -> (c, a, d), (d, b, c).
            let x1 = twin[3 * t1 + (i + 2) % 3]; // c -> a
            let x4 = twin[3 * t1 + (i + 1) % 3]; // b -> c
            let x2 = twin[3 * t2 + (j + 1) % 3]; // a -> d
            let x3 = twin[3 * t2 + (j + 2) % 3]; // d -> b
            tris[t1] = [c, a, d];
            tris[t2] = [d, b, c];
            let set = |twin: &mut Vec<u32>, h: usize, x: u32| {
                twin[h] = x;
                if x != NONE {
                    twin[x as usize] = h as u32;
                }
            };
            set(&mut twin, 3 * t1, x1);
            set(&mut twin, 3 * t1 + 1, x2);
            set(&mut twin, 3 * t2, x3);
            set(&mut twin, 3 * t2 + 1, x4);
            twin[3 * t1 + 2] = (3 * t2 + 2) as u32;
            twin[3 * t2 + 2] = (3 * t1 + 2) as u32;
            let (f1, f2, f3, f4) = (
                feature[3 * t1 + (i + 2) % 3],
                feature[3 * t2 + (j + 1) % 3],
                feature[3 * t2 + (j + 2) % 3],
                feature[3 * t1 + (i + 1) % 3],
            );
            feature[3 * t1] = f1;
            feature[3 * t1 + 1] = f2;
            feature[3 * t2] = f3;
            feature[3 * t2 + 1] = f4;
            feature[3 * t1 + 2] = false;
            feature[3 * t2 + 2] = false;
            vt[a as usize].retain(|&t| t as usize != t2);
            vt[b as usize].retain(|&t| t as usize != t1);
            vt[c as usize].push(t2 as u32);
            vt[d as usize].push(t1 as u32);
            valence[a as usize] -= 1;
            valence[b as usize] -= 1;
            valence[c as usize] += 1;
            valence[d as usize] += 1;
            swaps += 1;
            changed = true;
        }
        if !changed {
            break;
        }
    }
    let coords = mesh.coords().to_vec();
    *mesh = TriMesh::from_parts_with_twins(mesh.dim(), coords, tris, twin);
    Ok(swaps)
}
