//! Applying a vertex order to a mesh.

use super::{Ordering, order};
use crate::error::Result;
use crate::graph::csr::{check_permutation, inverse_permutation};
use crate::graph::{Graph, MeshGraph};
use crate::mesh::TriMesh;

/// A renumbered mesh and the two permutations that made it.
#[derive(Debug, Clone)]
pub struct Reordered {
    /// The renumbered mesh: same geometry and topology.
    pub mesh: TriMesh,
    /// New→old vertex numbers: new vertex `i` is old vertex `vertex_perm[i]`.
    pub vertex_perm: Vec<u32>,
    /// New→old triangle numbers.
    pub triangle_perm: Vec<u32>,
}

/// `mesh` with its vertices in the order of `method` applied to its vertex graph (Hilbert uses
/// the coordinates); see [`reordered`] for the triangles.
pub fn reorder_mesh(mesh: &TriMesh, method: Ordering) -> Result<Reordered> {
    let g = Graph::of_mesh(mesh, MeshGraph::Vertex);
    let perm = order(&g, method, Some((mesh.coords(), mesh.dim())))?;
    reordered(mesh, perm)
}

/// `mesh` with new vertex `i` = old vertex `vertex_perm[i]`. Each triangle keeps its corners'
/// cyclic order (so its orientation); triangles are sorted by their lowest new vertex, then
/// the other two, which keeps a banded vertex order banded for the triangles too.
///
/// Errors: `InvalidInput` when `vertex_perm` is not a permutation of the vertices.
pub fn reordered(mesh: &TriMesh, vertex_perm: Vec<u32>) -> Result<Reordered> {
    let nv = mesh.num_vertices();
    check_permutation(&vertex_perm, nv)?;
    let inv = inverse_permutation(&vertex_perm);
    let dim = mesh.dim();
    let mut coords = Vec::with_capacity(mesh.coords().len());
    for &old in &vertex_perm {
        coords.extend_from_slice(mesh.point(old as usize));
    }
    let relabelled: Vec<[u32; 3]> = mesh
        .triangles()
        .iter()
        .map(|t| t.map(|v| inv[v as usize]))
        .collect();
    let key = |t: &[u32; 3]| {
        let mut s = *t;
        s.sort_unstable();
        s
    };
    let mut triangle_perm: Vec<u32> = (0..relabelled.len() as u32).collect();
    triangle_perm.sort_by_key(|&t| key(&relabelled[t as usize]));
    let tris = triangle_perm
        .iter()
        .map(|&t| relabelled[t as usize])
        .collect();
    Ok(Reordered {
        mesh: TriMesh::from_parts_unchecked(dim, coords, tris),
        vertex_perm,
        triangle_perm,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::bandwidth;

    #[test]
    fn renumbering_keeps_the_mesh() {
        let mut pts = Vec::new();
        let mut s = 3u64;
        for _ in 0..300 {
            pts.push(crate::test_rng::lcg(&mut s));
            pts.push(crate::test_rng::lcg(&mut s));
        }
        let m = crate::delaunay::delaunay(&pts, &Default::default())
            .unwrap()
            .mesh;
        for method in [
            Ordering::CuthillMcKee,
            Ordering::ReverseCuthillMcKee,
            Ordering::Rosen,
            Ordering::Sloan,
            Ordering::Hilbert,
        ] {
            let r = reorder_mesh(&m, method).unwrap();
            assert_eq!(r.mesh.num_triangles(), m.num_triangles());
            for (new, &old) in r.triangle_perm.iter().enumerate() {
                let a = r.mesh.triangles()[new].map(|v| r.vertex_perm[v as usize]);
                assert_eq!(a, m.triangles()[old as usize]);
            }
            for (new, &old) in r.vertex_perm.iter().enumerate() {
                assert_eq!(r.mesh.point(new), m.point(old as usize));
            }
            assert_eq!(crate::topology(&r.mesh), crate::topology(&m));
            let g = Graph::of_mesh(&r.mesh, MeshGraph::Vertex);
            if method == Ordering::Sloan {
                let g0 = Graph::of_mesh(&m, MeshGraph::Vertex);
                let rcm = crate::graph::ordering::reverse_cuthill_mckee(&g0);
                let pr = crate::graph::ordering_metrics(&g0, Some(&rcm), 0).profile;
                let ps = crate::graph::ordering_metrics(&g, None, 0).profile;
                assert!(ps <= pr, "Sloan profile {ps}, RCM {pr}");
            } else if method != Ordering::Hilbert {
                let g0 = Graph::of_mesh(&m, MeshGraph::Vertex);
                let (b, b0) = (bandwidth(&g, None), bandwidth(&g0, None));
                assert!(b * 3 < b0, "{method:?}: {b0} -> {b}");
            }
        }
    }
}
