//! Halos for distributed solvers: what each part owns, the ghost layers it needs from its
//! neighbours, and the send and receive lists that move ghost values, in local numbering.
//!
//! Local numbering puts a part's owned items first (by increasing global number), then its
//! ghosts grouped by owning part (by increasing part, then global number), so that each
//! receive list is a contiguous range. The send list from p to q lists p's local numbers of
//! exactly the items of q's receive list from p, in the same order: message i of one is
//! message i of the other.

use super::partition::check_partition;
use crate::error::{Error, Result};
use crate::graph::{Graph, MeshGraph};
use crate::mesh::TriMesh;

/// The exchange between a part and one neighbouring part.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Neighbour {
    /// The neighbouring part.
    pub part: u32,
    /// Local numbers of the owned items the neighbour needs, in its receive order.
    pub send: Vec<u32>,
    /// Local numbers of the ghosts the neighbour owns.
    pub recv: Vec<u32>,
}

/// One part's items and exchanges.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ItemHalo {
    /// Local→global numbers: owned items first, then ghosts.
    pub items: Vec<u32>,
    /// How many of `items` the part owns.
    pub num_owned: usize,
    /// The exchanges with each neighbouring part, by increasing part.
    pub neighbours: Vec<Neighbour>,
}

/// One part of a mesh with its halo.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PartHalo {
    /// The triangles: owned, then the ghost layers (triangles reached across edges).
    pub triangles: ItemHalo,
    /// The vertices of those triangles: owned (a vertex belongs to the lowest part among its
    /// triangles), then the others.
    pub vertices: ItemHalo,
}

/// Builds each part's local numbering and exchanges from the items it uses.
fn exchanges(owner: &[u32], k: usize, used: Vec<Vec<u32>>) -> Vec<ItemHalo> {
    let mut halos: Vec<ItemHalo> = Vec::with_capacity(k);
    for (p, mut items) in used.into_iter().enumerate() {
        items.sort_unstable_by_key(|&i| {
            let o = owner[i as usize];
            (o != p as u32, o, i)
        });
        items.dedup();
        let num_owned = items
            .iter()
            .take_while(|&&i| owner[i as usize] == p as u32)
            .count();
        let mut neighbours: Vec<Neighbour> = Vec::new();
        for (l, &i) in items.iter().enumerate().skip(num_owned) {
            let o = owner[i as usize];
            if neighbours.last().is_none_or(|n| n.part != o) {
                neighbours.push(Neighbour {
                    part: o,
                    send: Vec::new(),
                    recv: Vec::new(),
                });
            }
            neighbours.last_mut().unwrap().recv.push(l as u32);
        }
        halos.push(ItemHalo {
            items,
            num_owned,
            neighbours,
        });
    }
    // p's send list to q: q's receive list from p, in p's local numbers. Owned items sit in
    // increasing global order, so a binary search finds each.
    for q in 0..k {
        let recvs: Vec<(u32, Vec<u32>)> = halos[q]
            .neighbours
            .iter()
            .map(|n| {
                let globals = n.recv.iter().map(|&l| halos[q].items[l as usize]).collect();
                (n.part, globals)
            })
            .collect();
        for (p, globals) in recvs {
            let hp = &mut halos[p as usize];
            let owned = &hp.items[..hp.num_owned];
            let send: Vec<u32> = globals
                .iter()
                .map(|g| owned.binary_search(g).expect("an owner holds its item") as u32)
                .collect();
            match hp.neighbours.binary_search_by_key(&(q as u32), |n| n.part) {
                Ok(i) => hp.neighbours[i].send = send,
                Err(i) => hp.neighbours.insert(
                    i,
                    Neighbour {
                        part: q as u32,
                        send,
                        recv: Vec::new(),
                    },
                ),
            }
        }
    }
    halos
}

/// The items of each part within `layers` steps of its owned items in `g`.
fn layered(g: &Graph, k: usize, part: &[u32], layers: usize) -> Vec<Vec<u32>> {
    let n = g.num_vertices();
    let mut used: Vec<Vec<u32>> = vec![Vec::new(); k];
    for v in 0..n {
        used[part[v] as usize].push(v as u32);
    }
    let mut mark = vec![u32::MAX; n];
    for (p, items) in used.iter_mut().enumerate() {
        for &v in items.iter() {
            mark[v as usize] = p as u32;
        }
        let mut frontier = items.clone();
        for _ in 0..layers {
            let mut next = Vec::new();
            for &v in &frontier {
                for &u in g.neighbours(v as usize) {
                    if mark[u as usize] != p as u32 {
                        mark[u as usize] = p as u32;
                        next.push(u);
                    }
                }
            }
            items.extend_from_slice(&next);
            frontier = next;
        }
    }
    used
}

/// The halos of a partition of `g`'s vertices: each part's owned vertices and its ghosts up
/// to `layers` edges away.
///
/// Errors: `InvalidInput` when `part` has the wrong length or a part out of range.
pub fn graph_halo(g: &Graph, k: usize, part: &[u32], layers: usize) -> Result<Vec<ItemHalo>> {
    check_partition(g, k, part)?;
    Ok(exchanges(part, k, layered(g, k, part, layers)))
}

/// The halos of a partition of a mesh's triangles: ghost triangles up to `layers` edge
/// adjacencies away, and the vertices of the owned and ghost triangles.
///
/// Errors: `InvalidInput` when `triangle_part` has the wrong length or a part out of range;
/// `InvalidArgument` for `layers` = 0.
pub fn mesh_halo(
    mesh: &TriMesh,
    k: usize,
    triangle_part: &[u32],
    layers: usize,
) -> Result<Vec<PartHalo>> {
    if layers == 0 {
        return Err(Error::invalid_argument("layers is 0; it must be >= 1"));
    }
    let dual = Graph::of_mesh(mesh, MeshGraph::Dual);
    check_partition(&dual, k, triangle_part)?;
    let tri = exchanges(triangle_part, k, layered(&dual, k, triangle_part, layers));
    let nv = mesh.num_vertices();
    let mut owner = vec![u32::MAX; nv];
    for (t, tv) in mesh.triangles().iter().enumerate() {
        for &v in tv {
            owner[v as usize] = owner[v as usize].min(triangle_part[t]);
        }
    }
    let mut used: Vec<Vec<u32>> = vec![Vec::new(); k];
    for (v, o) in owner.iter_mut().enumerate() {
        if *o == u32::MAX {
            *o = 0; // an isolated vertex: part 0 keeps it
            used[0].push(v as u32);
        }
    }
    for (p, h) in tri.iter().enumerate() {
        for &t in &h.items {
            used[p].extend_from_slice(&mesh.triangles()[t as usize]);
        }
    }
    let ver = exchanges(&owner, k, used);
    Ok(tri
        .into_iter()
        .zip(ver)
        .map(|(triangles, vertices)| PartHalo {
            triangles,
            vertices,
        })
        .collect())
}

/// The part as a mesh of its own: local vertex `i` is global `halo.vertices.items[i]`, local
/// triangle `j` is global `halo.triangles.items[j]` (owned first, then ghosts).
pub fn part_mesh(mesh: &TriMesh, halo: &PartHalo) -> TriMesh {
    let dim = mesh.dim();
    let globals = &halo.vertices.items;
    let mut order: Vec<(u32, u32)> = globals
        .iter()
        .enumerate()
        .map(|(l, &g)| (g, l as u32))
        .collect();
    order.sort_unstable();
    let local = |g: u32| {
        order[order
            .binary_search_by_key(&g, |p| p.0)
            .expect("a part vertex")]
        .1
    };
    let mut coords = Vec::with_capacity(globals.len() * dim);
    for &g in globals {
        coords.extend_from_slice(mesh.point(g as usize));
    }
    let tris = halo
        .triangles
        .items
        .iter()
        .map(|&t| mesh.triangles()[t as usize].map(local))
        .collect();
    TriMesh::from_parts_unchecked(dim, coords, tris)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::partition::{Cells, PartitionOptions, partition_mesh};

    #[test]
    fn halos_are_consistent() {
        let mut pts = Vec::new();
        let mut s = 21u64;
        for _ in 0..600 {
            pts.push(crate::test_rng::lcg(&mut s));
            pts.push(crate::test_rng::lcg(&mut s));
        }
        let m = crate::delaunay::delaunay(&pts, &Default::default())
            .unwrap()
            .mesh;
        let k = 6;
        let part = partition_mesh(&m, k, &PartitionOptions::default(), Cells::Triangles).unwrap();
        for layers in [1, 2] {
            let halos = mesh_halo(&m, k, &part, layers).unwrap();
            for (p, h) in halos.iter().enumerate() {
                for ih in [&h.triangles, &h.vertices] {
                    for n in &ih.neighbours {
                        let other = if std::ptr::eq(ih, &h.triangles) {
                            &halos[n.part as usize].triangles
                        } else {
                            &halos[n.part as usize].vertices
                        };
                        let back = other
                            .neighbours
                            .iter()
                            .find(|b| b.part == p as u32)
                            .expect("neighbours are mutual");
                        let sent: Vec<u32> = n.send.iter().map(|&l| ih.items[l as usize]).collect();
                        let got: Vec<u32> =
                            back.recv.iter().map(|&l| other.items[l as usize]).collect();
                        assert_eq!(sent, got);
                        assert!(n.send.iter().all(|&l| (l as usize) < ih.num_owned));
                    }
                }
                // Owned triangles are exactly the part's.
                let owned = &h.triangles.items[..h.triangles.num_owned];
                assert!(owned.iter().all(|&t| part[t as usize] == p as u32));
                assert_eq!(owned.len(), part.iter().filter(|&&x| x == p as u32).count());
                let pm = part_mesh(&m, h);
                assert_eq!(pm.num_triangles(), h.triangles.items.len());
            }
            // Every ghost is owned by exactly one other part.
            let owned_total: usize = halos.iter().map(|h| h.triangles.num_owned).sum();
            assert_eq!(owned_total, m.num_triangles());
        }
    }
}
