//! Repairs: consistent orientation per component, closed components turned outward, non-manifold
//! edges and vertices cut apart, small components removed.

use super::edges::{EdgeGroups, origin};
use super::{NONE, TriMesh};
use crate::graph::UnionFind;

/// What to repair; [`repair`] runs the steps in the order of the fields.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RepairOptions {
    /// Merge vertices closer than this first (`None`: no welding; `Some(0.0)`: equal
    /// positions).
    pub weld: Option<f64>,
    /// Cut non-manifold edges and vertices apart so that the result is a manifold.
    pub manifold: bool,
    /// Flip triangles so that each component is consistently oriented (breadth-first across
    /// edges shared by two triangles).
    pub orient: bool,
    /// Turn every closed, consistently oriented component outward (positive signed volume);
    /// needs a 3D mesh.
    pub outward: bool,
    /// Remove the components of fewer triangles than this (0: keep all).
    pub min_component_triangles: usize,
}

impl Default for RepairOptions {
    /// Everything but welding and component removal.
    fn default() -> Self {
        RepairOptions {
            weld: None,
            manifold: true,
            orient: true,
            outward: true,
            min_component_triangles: 0,
        }
    }
}

/// What [`repair`] did.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RepairReport {
    /// What welding merged and removed.
    pub weld: super::WeldReport,
    /// Edges of three or more triangles that were cut.
    pub cut_edges: usize,
    /// Vertex copies added to separate fans at non-manifold vertices (and cut edges).
    pub split_vertices: usize,
    /// Triangles flipped to make orientation consistent or outward.
    pub flipped_triangles: usize,
    /// Components that cannot be oriented (Möbius strips and the like); they are left with
    /// the orientation of a breadth-first sweep.
    pub non_orientable_components: usize,
    /// Closed components turned outward.
    pub reversed_components: usize,
    /// Components removed for having fewer triangles than asked.
    pub removed_components: usize,
    /// Triangles in the removed components.
    pub removed_triangles: usize,
}

/// A repaired mesh, its report, and where each triangle and vertex comes from.
#[derive(Debug, Clone)]
pub struct Repaired {
    /// The result.
    pub mesh: TriMesh,
    /// What changed.
    pub report: RepairReport,
    /// For each output triangle, its input triangle.
    pub triangle_origin: Vec<u32>,
    /// For each output vertex, its input vertex (a welded vertex: the first of its cluster).
    pub vertex_origin: Vec<u32>,
}

/// Repairs `mesh` as `options` say.
///
/// Errors: `InvalidArgument` for a negative or non-finite weld tolerance.
pub fn repair(mesh: &TriMesh, options: &RepairOptions) -> crate::Result<Repaired> {
    let mut report = RepairReport::default();
    let dim = mesh.dim();
    let (mut coords, mut tris, mut t_origin, mut v_origin);
    if let Some(tol) = options.weld {
        let w = super::weld(mesh, tol, false)?;
        report.weld = w.report;
        let mut first = vec![NONE; w.mesh.num_vertices()];
        for (old, &new) in w.vertex_map.iter().enumerate() {
            if new != NONE && first[new as usize] == NONE {
                first[new as usize] = old as u32;
            }
        }
        v_origin = first;
        t_origin = w.kept_triangles;
        (_, coords, tris) = w.mesh.into_parts();
    } else {
        coords = mesh.coords().to_vec();
        tris = mesh.triangles().to_vec();
        v_origin = (0..mesh.num_vertices() as u32).collect();
        t_origin = (0..tris.len() as u32).collect();
    }
    if options.manifold {
        let (cut, split) = make_manifold(dim, &mut coords, &mut tris, &mut v_origin);
        report.cut_edges = cut;
        report.split_vertices = split;
    }
    if options.orient {
        let (flipped, bad) = orient(&mut tris, coords.len() / dim);
        report.flipped_triangles += flipped;
        report.non_orientable_components = bad;
    }
    if options.outward && dim == 3 {
        let (flipped, comps) = outward(&coords, &mut tris);
        report.flipped_triangles += flipped;
        report.reversed_components = comps;
    }
    if options.min_component_triangles > 0 {
        let comp = components_of(&tris, coords.len() / dim);
        let mut size = vec![0usize; tris.len()];
        for &c in &comp {
            size[c as usize] += 1;
        }
        report.removed_components = size
            .iter()
            .filter(|&&s| s > 0 && s < options.min_component_triangles)
            .count();
        let t = std::mem::take(&mut tris);
        let keep: Vec<bool> = comp
            .iter()
            .map(|&c| size[c as usize] >= options.min_component_triangles)
            .collect();
        report.removed_triangles = keep.iter().filter(|&&k| !k).count();
        let t_all = t;
        tris = t_all
            .iter()
            .zip(&keep)
            .filter(|(_, k)| **k)
            .map(|(t, _)| *t)
            .collect();
        t_origin = t_origin
            .into_iter()
            .zip(&keep)
            .filter(|(_, k)| **k)
            .map(|(t, _)| t)
            .collect();
        // Vertices only the removed components used go too; isolated input vertices stay.
        let nv = coords.len() / dim;
        let mut used = vec![false; nv];
        let mut dropped = vec![false; nv];
        for (tri, &kept) in t_all.iter().zip(&keep) {
            for &v in tri {
                if kept {
                    used[v as usize] = true;
                } else {
                    dropped[v as usize] = true;
                }
            }
        }
        let mut new_index = vec![NONE; nv];
        let mut new_coords = Vec::with_capacity(coords.len());
        let mut new_origin = Vec::with_capacity(nv);
        for v in 0..nv {
            if used[v] || !dropped[v] {
                new_index[v] = new_origin.len() as u32;
                new_coords.extend_from_slice(&coords[v * dim..(v + 1) * dim]);
                new_origin.push(v_origin[v]);
            }
        }
        for t in &mut tris {
            *t = t.map(|v| new_index[v as usize]);
        }
        coords = new_coords;
        v_origin = new_origin;
    }
    Ok(Repaired {
        mesh: TriMesh::from_parts_unchecked(dim, coords, tris),
        report,
        triangle_origin: t_origin,
        vertex_origin: v_origin,
    })
}

/// Components of triangles joined across edges of exactly two triangles (as
/// [`topology()`](super::topology()) counts them), numbered by their smallest triangle.
pub fn components(mesh: &TriMesh) -> Vec<u32> {
    components_of(mesh.triangles(), mesh.num_vertices())
}

/// [`components`] of triangles on `nv` vertices.
fn components_of(tris: &[[u32; 3]], nv: usize) -> Vec<u32> {
    let nt = tris.len();
    let mut uf = UnionFind::new(nt);
    for g in EdgeGroups::of_triangles(tris, nv).iter() {
        if g.len() == 2 {
            uf.union(g[0] / 3, g[1] / 3);
        }
    }
    (0..nt as u32).map(|t| uf.find(t)).collect()
}

/// Cuts edges of three or more triangles (the first two triangles stay joined, preferring a
/// pair that traverses the edge in opposite directions), then gives every fan of a vertex its
/// own copy of the vertex. Returns (cut edges, vertex copies added).
fn make_manifold(
    dim: usize,
    coords: &mut Vec<f64>,
    tris: &mut [[u32; 3]],
    v_origin: &mut Vec<u32>,
) -> (usize, usize) {
    let mut cut_edges = 0;
    let mut split = 0;
    let mut first_pass = true;
    // Each pass separates fans; an edge whose extra triangles are still joined to the kept pair
    // around both ends then has those triangles detached there, which the next pass's fan split
    // settles. Non-manifold edges only decrease, so the loop ends.
    loop {
        let groups = EdgeGroups::of_triangles(tris, coords.len() / dim);
        let mut fans = UnionFind::new(3 * tris.len());
        let mut cut_now = 0;
        for g in groups.iter() {
            let pair = if g.len() == 2 {
                Some((g[0], g[1]))
            } else if g.len() > 2 {
                cut_now += 1;
                let a = g[0];
                let b = g
                    .iter()
                    .copied()
                    .skip(1)
                    .find(|&h| origin(tris, h) != origin(tris, a))
                    .unwrap_or(g[1]);
                Some((a, b))
            } else {
                None
            };
            if let Some((a, b)) = pair {
                // Corners at the edge's two ends: join the corners holding the same vertex.
                let (ta, tb) = ((a / 3) as usize, (b / 3) as usize);
                for k in 0..3 {
                    for l in 0..3 {
                        let (va, vb) = (tris[ta][k], tris[tb][l]);
                        let on_edge = va == origin(tris, a) || va == super::edges::target(tris, a);
                        if va == vb && on_edge {
                            fans.union((3 * ta + k) as u32, (3 * tb + l) as u32);
                        }
                    }
                }
            }
        }
        // The first fan of each vertex keeps it; each further fan gets a copy.
        let nv = coords.len() / dim;
        let mut owner = vec![NONE; nv];
        let mut copy_of_root: std::collections::HashMap<u32, u32> = Default::default();
        let mut added = 0;
        for (t, tri) in tris.iter_mut().enumerate() {
            for (k, corner) in tri.iter_mut().enumerate() {
                let v = *corner as usize;
                let root = fans.find((3 * t + k) as u32);
                if owner[v] == NONE {
                    owner[v] = root;
                } else if owner[v] != root {
                    let id = *copy_of_root.entry(root).or_insert_with(|| {
                        let id = (coords.len() / dim) as u32;
                        coords.extend_from_within(v * dim..(v + 1) * dim);
                        v_origin.push(v_origin[v]);
                        added += 1;
                        id
                    });
                    *corner = id;
                }
            }
        }
        // The input's non-manifold edges are those the first pass finds.
        if first_pass {
            cut_edges = cut_now;
            first_pass = false;
        }
        split += added;
        if added > 0 {
            continue;
        }
        // Fans are separate; detach what still crowds an edge.
        let crowded: Vec<Vec<u32>> = EdgeGroups::of_triangles(tris, coords.len() / dim)
            .iter()
            .filter(|g| g.len() > 2)
            .map(|g| g.to_vec())
            .collect();
        if crowded.is_empty() {
            break;
        }
        for g in crowded {
            let keep = g
                .iter()
                .copied()
                .skip(1)
                .find(|&h| origin(tris, h) != origin(tris, g[0]))
                .unwrap_or(g[1]);
            for &h in &g {
                if h == g[0] || h == keep {
                    continue;
                }
                let t = (h / 3) as usize;
                for k in [(h % 3) as usize, ((h % 3 + 1) % 3) as usize] {
                    let v = tris[t][k] as usize;
                    let id = (coords.len() / dim) as u32;
                    coords.extend_from_within(v * dim..(v + 1) * dim);
                    v_origin.push(v_origin[v]);
                    tris[t][k] = id;
                    split += 1;
                }
            }
        }
    }
    (cut_edges, split)
}

/// Flips triangles so that every edge of two triangles is traversed once each way, component
/// by component from its first triangle. Returns (flipped, non-orientable components).
fn orient(tris: &mut [[u32; 3]], nv: usize) -> (usize, usize) {
    let groups = EdgeGroups::of_triangles(tris, nv);
    let nt = tris.len();
    // Neighbours across two-triangle edges, and whether the pair agrees as stored.
    let mut adj: Vec<Vec<(u32, bool)>> = vec![Vec::new(); nt];
    for g in groups.iter() {
        if g.len() == 2 {
            let (a, b) = (g[0], g[1]);
            let agree = origin(tris, a) != origin(tris, b);
            adj[(a / 3) as usize].push((b / 3, agree));
            adj[(b / 3) as usize].push((a / 3, agree));
        }
    }
    let mut flip = vec![u8::MAX; nt];
    let mut bad = 0;
    let mut queue = std::collections::VecDeque::new();
    for s in 0..nt {
        if flip[s] != u8::MAX {
            continue;
        }
        flip[s] = 0;
        queue.push_back(s);
        let mut conflict = false;
        while let Some(t) = queue.pop_front() {
            for &(u, agree) in &adj[t] {
                let want = if agree { flip[t] } else { 1 - flip[t] };
                let u = u as usize;
                if flip[u] == u8::MAX {
                    flip[u] = want;
                    queue.push_back(u);
                } else if flip[u] != want {
                    conflict = true;
                }
            }
        }
        bad += conflict as usize;
    }
    let mut flipped = 0;
    for (t, &f) in flip.iter().enumerate() {
        if f == 1 {
            tris[t].swap(1, 2);
            flipped += 1;
        }
    }
    (flipped, bad)
}

/// Reverses closed, consistently oriented components of negative signed volume. Returns
/// (flipped triangles, reversed components).
fn outward(coords: &[f64], tris: &mut [[u32; 3]]) -> (usize, usize) {
    let nv = coords.len() / 3;
    let comp = components_of(tris, nv);
    let nt = tris.len();
    // A component is closed when each of its edges has two triangles traversing it oppositely.
    let mut closed = vec![true; nt];
    for g in EdgeGroups::of_triangles(tris, nv).iter() {
        let ok = g.len() == 2 && origin(tris, g[0]) != origin(tris, g[1]);
        if !ok {
            for &h in g {
                closed[comp[(h / 3) as usize] as usize] = false;
            }
        }
    }
    // Signed volumes about each component's first vertex, summed with compensation.
    let p = |v: u32| {
        let i = 3 * v as usize;
        [coords[i], coords[i + 1], coords[i + 2]]
    };
    let mut anchor = vec![NONE; nt];
    let mut vol = vec![(0.0f64, 0.0f64); nt];
    for (t, tri) in tris.iter().enumerate() {
        let c = comp[t] as usize;
        if !closed[c] {
            continue;
        }
        if anchor[c] == NONE {
            anchor[c] = tri[0];
        }
        let o = p(anchor[c]);
        let [a, b, d] = tri.map(|v| {
            let q = p(v);
            [q[0] - o[0], q[1] - o[1], q[2] - o[2]]
        });
        let x = crate::geom::vec3::dot(a, crate::geom::vec3::cross(b, d));
        // Kahan–Babuška summation of the six-fold volumes.
        let (s, e) = vol[c];
        let t2 = s + x;
        let err = if s.abs() >= x.abs() {
            (s - t2) + x
        } else {
            (x - t2) + s
        };
        vol[c] = (t2, e + err);
    }
    let mut flipped = 0;
    let mut reversed = 0;
    for c in 0..nt {
        if anchor[c] != NONE && vol[c].0 + vol[c].1 < 0.0 {
            reversed += 1;
        }
    }
    for (t, tri) in tris.iter_mut().enumerate() {
        let c = comp[t] as usize;
        if anchor[c] != NONE && vol[c].0 + vol[c].1 < 0.0 {
            tri.swap(1, 2);
            flipped += 1;
        }
    }
    (flipped, reversed)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::topology;

    fn tetra() -> TriMesh {
        TriMesh::new(
            3,
            vec![0., 0., 0., 1., 0., 0., 0., 1., 0., 0., 0., 1.],
            vec![[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]],
        )
        .unwrap()
    }

    #[test]
    fn orients_and_turns_outward() {
        let mut t = tetra().triangles().to_vec();
        t[1].swap(1, 2);
        t[2].swap(1, 2);
        for tri in &mut t {
            tri.swap(1, 2);
        }
        // Now triangles 0 and 3 are inward and 1, 2 outward.
        let m = TriMesh::new(3, tetra().coords().to_vec(), t).unwrap();
        assert!(!topology(&m).is_consistently_oriented);
        let r = repair(&m, &RepairOptions::default()).unwrap();
        assert!(topology(&r.mesh).is_consistently_oriented);
        let vol: f64 = r
            .mesh
            .triangles()
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|v| r.mesh.point3(v as usize));
                crate::geom::vec3::dot(a, crate::geom::vec3::cross(b, c))
            })
            .sum();
        assert!(vol > 0.0);
        assert_eq!(r.report.non_orientable_components, 0);
    }

    #[test]
    fn cuts_a_three_sheet_edge_and_a_pinch() {
        // Three triangles on edge 0-1, and a fourth touching vertex 0 alone.
        let m = TriMesh::new(
            3,
            vec![
                0., 0., 0., 1., 0., 0., 0., 1., 0., 0., -1., 0., 0., 0., 1., -1., 0., 0., -1., 0.,
                1.,
            ],
            vec![[0, 1, 2], [1, 0, 3], [0, 1, 4], [0, 5, 6]],
        )
        .unwrap();
        let before = topology(&m);
        assert!(before.num_nonmanifold_edges == 1 && !before.is_manifold);
        let r = repair(&m, &RepairOptions::default()).unwrap();
        let t = topology(&r.mesh);
        assert!(t.is_manifold, "{t:?}");
        assert_eq!(r.report.cut_edges, 1);
        assert!(r.report.split_vertices >= 3);
        assert_eq!(r.vertex_origin.len(), r.mesh.num_vertices());
        // Small components go.
        let o = RepairOptions {
            min_component_triangles: 2,
            ..RepairOptions::default()
        };
        let r = repair(&m, &o).unwrap();
        assert_eq!(r.mesh.num_triangles(), 2);
        assert_eq!(r.report.removed_triangles, 2);
    }
}
