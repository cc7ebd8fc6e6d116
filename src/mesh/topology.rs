//! The combinatorial topology of a triangle mesh: counts, manifoldness, orientation, genus.

use super::TriMesh;
use super::edges::{EdgeGroups, next, origin, referenced_vertices};
use crate::graph::UnionFind;

/// What [`topology`] reports. Counts are of the mesh as stored; no vertex is welded by position.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Topology {
    /// All vertices, referenced or not.
    pub num_vertices: usize,
    /// Vertices referenced by no triangle.
    pub num_isolated_vertices: usize,
    /// Distinct undirected edges.
    pub num_edges: usize,
    /// Triangles.
    pub num_triangles: usize,
    /// Edges with exactly one triangle.
    pub num_boundary_edges: usize,
    /// Closed chains of boundary edges, counted after each non-manifold vertex has been split
    /// into one copy per fan (the components of that boundary-edge graph).
    pub num_boundary_loops: usize,
    /// Edges with three or more triangles.
    pub num_nonmanifold_edges: usize,
    /// Vertices whose triangles form more than one fan (two triangles at a vertex are in one fan
    /// when a chain of triangles sharing edges at that vertex joins them).
    pub num_nonmanifold_vertices: usize,
    /// Components of triangles joined across edges shared by exactly two triangles: a
    /// non-manifold edge separates the sheets that meet there, as if they were cut apart.
    pub num_components: usize,
    /// Referenced vertices − edges + triangles.
    pub euler_characteristic: i64,
    /// Σ over components of (2 − χ − b) / 2, with χ and b taken after splitting non-manifold
    /// vertices into their fans (that split mesh is what OpenMesh builds from such a file).
    /// `None` when an edge is non-manifold or a component is not orientable, where genus has no
    /// meaning.
    pub genus: Option<u64>,
    /// No non-manifold edge and no non-manifold vertex.
    pub is_manifold: bool,
    /// Every component can be oriented so that each edge shared by two triangles is traversed
    /// once in each direction (edges of three or more triangles impose nothing).
    pub is_orientable: bool,
    /// Every edge shared by exactly two triangles is traversed once in each direction.
    pub is_consistently_oriented: bool,
    /// At least one triangle and no boundary edge.
    pub is_closed: bool,
}

/// The topology of `mesh`, in time linear in its size.
///
/// ```
/// use umesh::{TriMesh, mesh::topology};
/// // A tetrahedron: closed, genus 0.
/// let m = TriMesh::new(3, vec![0.,0.,0., 1.,0.,0., 0.,1.,0., 0.,0.,1.],
///                      vec![[0,2,1], [0,1,3], [1,2,3], [0,3,2]]).unwrap();
/// let t = topology(&m);
/// assert_eq!((t.num_edges, t.euler_characteristic, t.genus), (6, 2, Some(0)));
/// assert!(t.is_closed && t.is_manifold && t.is_consistently_oriented);
/// ```
pub fn topology(mesh: &TriMesh) -> Topology {
    let tris = mesh.triangles();
    let nv = mesh.num_vertices();
    let nt = tris.len();
    let groups = EdgeGroups::new(mesh);

    let referenced = referenced_vertices(tris, nv);
    let num_referenced = referenced.iter().filter(|&&r| r).count();

    // Triangles joined across edges, corners joined into fans, and the partner of each half-edge
    // on a two-triangle edge (for orientation).
    let mut comps = UnionFind::new(nt);
    let mut fans = UnionFind::new(3 * nt);
    let mut partner = vec![u32::MAX; 3 * nt];
    let mut num_boundary_edges = 0;
    let mut num_nonmanifold_edges = 0;
    let mut consistent = true;
    for g in groups.iter() {
        match g.len() {
            1 => num_boundary_edges += 1,
            2 => {
                partner[g[0] as usize] = g[1];
                partner[g[1] as usize] = g[0];
            }
            _ => num_nonmanifold_edges += 1,
        }
        let h0 = g[0];
        let (mut forward, mut backward) = (0, 0);
        for &h in g {
            let same = origin(tris, h) == origin(tris, h0);
            if same {
                forward += 1
            } else {
                backward += 1
            }
            if g.len() == 2 && h != h0 {
                comps.union(h0 / 3, h / 3);
                if same {
                    fans.union(h0, h);
                    fans.union(next(h0), next(h));
                } else {
                    fans.union(h0, next(h));
                    fans.union(next(h0), h);
                }
            }
        }
        if g.len() == 2 && (forward > 1 || backward > 1) {
            consistent = false;
        }
    }

    // Each fan is one vertex of the split mesh: number them and count them per vertex.
    let mut fan_id = vec![u32::MAX; 3 * nt];
    let mut fans_at = vec![0u32; nv];
    let mut num_fans = 0u32;
    for c in 0..3 * nt as u32 {
        let r = fans.find(c) as usize;
        if fan_id[r] == u32::MAX {
            fan_id[r] = num_fans;
            num_fans += 1;
            fans_at[origin(tris, c) as usize] += 1;
        }
    }
    let fan_of = |fans: &mut UnionFind, c: u32| fan_id[fans.find(c) as usize];
    let num_nonmanifold_vertices = fans_at.iter().filter(|&&k| k > 1).count();

    // Boundary loops: components of the boundary edges between fans.
    let mut loops = UnionFind::new(num_fans as usize);
    let mut on_boundary = vec![false; num_fans as usize];
    for g in groups.iter().filter(|g| g.len() == 1) {
        let (a, b) = (fan_of(&mut fans, g[0]), fan_of(&mut fans, next(g[0])));
        loops.union(a, b);
        on_boundary[a as usize] = true;
        on_boundary[b as usize] = true;
    }

    // Orientability: propagate a flip flag across two-triangle edges.
    let mut flip = vec![u8::MAX; nt];
    let mut orientable = true;
    let mut stack = Vec::new();
    for seed in 0..nt {
        if flip[seed] != u8::MAX {
            continue;
        }
        flip[seed] = 0;
        stack.push(seed as u32);
        while let Some(t) = stack.pop() {
            for h in 3 * t..3 * t + 3 {
                let p = partner[h as usize];
                if p == u32::MAX {
                    continue;
                }
                let same = origin(tris, h) == origin(tris, p);
                let want = flip[t as usize] ^ same as u8;
                let u = (p / 3) as usize;
                if flip[u] == u8::MAX {
                    flip[u] = want;
                    stack.push(u as u32);
                } else if flip[u] != want {
                    orientable = false;
                }
            }
        }
    }

    // Per component: split vertices, edges, triangles and loops, for the genus.
    let mut comp_id = vec![u32::MAX; nt];
    let mut num_components = 0usize;
    for t in 0..nt as u32 {
        let r = comps.find(t) as usize;
        if comp_id[r] == u32::MAX {
            comp_id[r] = num_components as u32;
            num_components += 1;
        }
    }
    let comp_of = |comps: &mut UnionFind, t: u32| comp_id[comps.find(t) as usize] as usize;
    let mut chi = vec![0i64; num_components];
    let mut holes = vec![0i64; num_components];
    for t in 0..nt as u32 {
        chi[comp_of(&mut comps, t)] += 1;
    }
    for g in groups.iter() {
        chi[comp_of(&mut comps, g[0] / 3)] -= 1;
    }
    let mut fan_seen = vec![false; num_fans as usize];
    let mut loop_seen = vec![false; num_fans as usize];
    for c in 0..3 * nt as u32 {
        let f = fan_of(&mut fans, c) as usize;
        if !fan_seen[f] {
            fan_seen[f] = true;
            let k = comp_of(&mut comps, c / 3);
            chi[k] += 1;
            if on_boundary[f] {
                let l = loops.find(f as u32) as usize;
                if !loop_seen[l] {
                    loop_seen[l] = true;
                    holes[k] += 1;
                }
            }
        }
    }
    let num_boundary_loops = holes.iter().sum::<i64>() as usize;
    let genus = if num_nonmanifold_edges == 0 && orientable {
        let twice: i64 = chi.iter().zip(&holes).map(|(c, b)| 2 - c - b).sum();
        Some((twice / 2) as u64)
    } else {
        None
    };

    Topology {
        num_vertices: nv,
        num_isolated_vertices: nv - num_referenced,
        num_edges: groups.len(),
        num_triangles: nt,
        num_boundary_edges,
        num_boundary_loops,
        num_nonmanifold_edges,
        num_nonmanifold_vertices,
        num_components,
        euler_characteristic: num_referenced as i64 - groups.len() as i64 + nt as i64,
        genus,
        is_manifold: num_nonmanifold_edges == 0 && num_nonmanifold_vertices == 0,
        is_orientable: orientable,
        is_consistently_oriented: consistent,
        is_closed: nt > 0 && num_boundary_edges == 0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mesh(coords_len: usize, tris: Vec<[u32; 3]>) -> TriMesh {
        TriMesh::new(3, vec![0.0; coords_len * 3], tris).unwrap()
    }

    /// A grid of `nx` by `ny` quads on vertices `(i, j) -> i + (nx + 1) * j`, two triangles each.
    fn grid_tris(nx: u32, ny: u32) -> Vec<[u32; 3]> {
        let id = |i: u32, j: u32| i + (nx + 1) * j;
        let mut t = Vec::new();
        for j in 0..ny {
            for i in 0..nx {
                t.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
                t.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
            }
        }
        t
    }

    #[test]
    fn disc() {
        let t = topology(&mesh(16, grid_tris(3, 3)));
        assert_eq!(t.num_edges, 33);
        assert_eq!((t.num_boundary_edges, t.num_boundary_loops), (12, 1));
        assert_eq!((t.euler_characteristic, t.genus), (1, Some(0)));
        assert!(t.is_manifold && t.is_orientable && t.is_consistently_oriented && !t.is_closed);
    }

    #[test]
    fn torus_from_a_periodic_grid() {
        let (nx, ny) = (4u32, 3u32);
        let wrap = |v: u32| {
            let (i, j) = (v % (nx + 1), v / (nx + 1));
            (i % nx) + nx * (j % ny)
        };
        let tris = grid_tris(nx, ny).into_iter().map(|t| t.map(wrap)).collect();
        let t = topology(&mesh((nx * ny) as usize, tris));
        assert_eq!(
            (t.euler_characteristic, t.genus, t.num_boundary_loops),
            (0, Some(1), 0)
        );
        assert!(t.is_closed && t.is_manifold && t.is_consistently_oriented);
    }

    #[test]
    fn mobius_strip_is_not_orientable() {
        // A strip of 4 quads whose ends are glued with a half twist.
        let n = 4u32;
        let top = |i: u32| if i == n { n } else { i }; // 0..n, the last glued twisted
        let mut tris = Vec::new();
        for i in 0..n {
            let (a, b) = (top(i), i + 1);
            let (c, d) = (i + n + 1, i + n + 2);
            let (b, d) = if i + 1 == n { (n + 1, 0) } else { (b, d) };
            tris.push([a, b, d]);
            tris.push([a, d, c]);
        }
        let t = topology(&mesh((2 * n + 2) as usize, tris));
        assert!(!t.is_orientable);
        assert_eq!(t.genus, None);
        assert_eq!(t.num_boundary_loops, 1);
    }

    #[test]
    fn bowtie_vertex_and_fin_edge() {
        // Two triangles sharing only vertex 0.
        let t = topology(&mesh(5, vec![[0, 1, 2], [0, 3, 4]]));
        assert_eq!((t.num_nonmanifold_vertices, t.num_components), (1, 2));
        assert_eq!(t.num_boundary_loops, 2);
        assert_eq!(t.genus, Some(0));
        assert!(!t.is_manifold);
        // Three triangles on edge 0-1.
        let t = topology(&mesh(5, vec![[0, 1, 2], [1, 0, 3], [0, 1, 4]]));
        assert_eq!((t.num_nonmanifold_edges, t.num_components), (1, 3));
        assert_eq!(t.genus, None);
        assert!(t.is_consistently_oriented && !t.is_manifold);
        // Two triangles on one edge traversed the same way.
        let t = topology(&mesh(4, vec![[0, 1, 2], [0, 1, 3]]));
        assert!(!t.is_consistently_oriented && t.is_orientable && t.is_manifold);
    }

    #[test]
    fn flipped_triangle_breaks_consistency_only() {
        let mut tris = grid_tris(2, 2);
        tris[3] = [tris[3][0], tris[3][2], tris[3][1]];
        let t = topology(&mesh(9, tris));
        assert!(!t.is_consistently_oriented && t.is_orientable);
    }

    #[test]
    fn isolated_vertices_and_empty_mesh() {
        let t = topology(&mesh(5, vec![[0, 1, 2]]));
        assert_eq!((t.num_isolated_vertices, t.euler_characteristic), (2, 1));
        let t = topology(&TriMesh::empty(2));
        assert_eq!((t.num_components, t.num_edges, t.genus), (0, 0, Some(0)));
        assert!(!t.is_closed && t.is_manifold);
    }
}
