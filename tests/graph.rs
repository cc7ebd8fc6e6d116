//! Orderings, partitions, schedules, halos and orientations on the shared meshes, each checked
//! against facts recomputed here independently of the library.

mod meshes;

use meshes::{SHARED_MESHES, mesh};
use umesh::graph::{
    Cells, Graph, MeshGraph, Ordering, PartitionMethod, PartitionOptions, check_permutation,
    mesh_halo, order, ordering_metrics, orient_mesh, partition_mesh, partition_metrics, schedule,
};

fn band(g: &Graph, perm: &[u32]) -> u32 {
    let mut pos = vec![0usize; perm.len()];
    for (i, &v) in perm.iter().enumerate() {
        pos[v as usize] = i;
    }
    let mut b = 0;
    for v in 0..g.num_vertices() {
        for &u in g.neighbours(v) {
            b = b.max(pos[v].abs_diff(pos[u as usize]));
        }
    }
    b as u32
}

/// SciPy's reverse_cuthill_mckee, re-implemented: components started from the vertices in
/// order of increasing degree, breadth-first with neighbours by increasing degree, reversed.
fn scipy_rcm(g: &Graph) -> Vec<u32> {
    let n = g.num_vertices();
    let mut by_degree: Vec<usize> = (0..n).collect();
    by_degree.sort_by_key(|&v| g.degree(v));
    let mut seen = vec![false; n];
    let mut order = Vec::with_capacity(n);
    for &s in &by_degree {
        if seen[s] {
            continue;
        }
        seen[s] = true;
        let mut head = order.len();
        order.push(s as u32);
        while head < order.len() {
            let v = order[head] as usize;
            head += 1;
            let mut next: Vec<u32> = g
                .neighbours(v)
                .iter()
                .copied()
                .filter(|&u| !seen[u as usize])
                .collect();
            next.sort_by_key(|&u| g.degree(u as usize));
            for &u in &next {
                seen[u as usize] = true;
            }
            order.extend(next);
        }
    }
    order.reverse();
    order
}

#[test]
fn rcm_is_no_wider_than_scipy_and_rosen_never_widens() {
    for name in SHARED_MESHES {
        let m = mesh(name);
        for kind in [MeshGraph::Vertex, MeshGraph::Dual] {
            let g = Graph::of_mesh(&m, kind);
            let rcm = order(&g, Ordering::ReverseCuthillMcKee, None).unwrap();
            check_permutation(&rcm, g.num_vertices()).unwrap();
            let ours = band(&g, &rcm);
            let theirs = band(&g, &scipy_rcm(&g));
            assert!(
                ours <= theirs,
                "{name} {kind:?}: RCM band {ours}, SciPy's {theirs}"
            );
            let rosen = order(&g, Ordering::Rosen, None).unwrap();
            check_permutation(&rosen, g.num_vertices()).unwrap();
            assert!(
                band(&g, &rosen) <= ours,
                "{name} {kind:?}: Rosen widened the band"
            );
            // Rosen as a post-pass on the numbering as it is never widens it either.
            let mut id: Vec<u32> = (0..g.num_vertices() as u32).collect();
            let before = band(&g, &id);
            umesh::graph::ordering::rosen(&g, &mut id);
            check_permutation(&id, g.num_vertices()).unwrap();
            assert!(band(&g, &id) <= before);
            let sloan = order(&g, Ordering::Sloan, None).unwrap();
            check_permutation(&sloan, g.num_vertices()).unwrap();
            let p_sloan = ordering_metrics(&g, Some(&sloan), 0).profile;
            let p_rcm = ordering_metrics(&g, Some(&rcm), 0).profile;
            assert!(
                p_sloan <= p_rcm + p_rcm / 10,
                "{name} {kind:?}: Sloan profile {p_sloan}, RCM {p_rcm}"
            );
        }
    }
}

#[test]
fn renumbered_meshes_keep_geometry_and_topology() {
    for name in ["stanford-bunny", "suzanne", "cow"] {
        let m = mesh(name);
        for method in [
            Ordering::ReverseCuthillMcKee,
            Ordering::Sloan,
            Ordering::Hilbert,
        ] {
            let r = umesh::graph::ordering::reorder_mesh(&m, method).unwrap();
            assert_eq!(umesh::topology(&r.mesh), umesh::topology(&m), "{name}");
            for (t, &old) in r.triangle_perm.iter().enumerate() {
                let back = r.mesh.triangles()[t].map(|v| r.vertex_perm[v as usize]);
                assert_eq!(back, m.triangles()[old as usize]);
            }
        }
    }
}

/// The edge cut and the communication volume of a partition, counted directly.
fn recount(g: &Graph, part: &[u32]) -> (i64, i64) {
    let mut cut = 0;
    let mut volume = 0;
    for v in 0..g.num_vertices() {
        let mut others: Vec<u32> = Vec::new();
        for &u in g.neighbours(v) {
            if part[u as usize] != part[v] {
                if (u as usize) < v {
                    cut += 1;
                }
                others.push(part[u as usize]);
            }
        }
        others.sort_unstable();
        others.dedup();
        volume += others.len() as i64;
    }
    (cut, volume)
}

#[test]
fn partitions_of_the_shared_meshes() {
    for name in ["stanford-bunny", "fandisk", "beetle", "teapot"] {
        let m = mesh(name);
        let g = Graph::of_mesh(&m, MeshGraph::Dual);
        for method in [
            PartitionMethod::Multilevel,
            PartitionMethod::CoordinateBisection,
            PartitionMethod::InertialBisection,
            PartitionMethod::LevelSet,
        ] {
            for k in [2, 8, 32] {
                let o = PartitionOptions {
                    method,
                    ..Default::default()
                };
                let part = partition_mesh(&m, k, &o, Cells::Triangles).unwrap();
                let mut size = vec![0usize; k];
                for &p in &part {
                    size[p as usize] += 1;
                }
                assert!(
                    size.iter().all(|&s| s > 0),
                    "{name} {method:?} {k}: empty part"
                );
                let max = *size.iter().max().unwrap() as f64;
                let avg = part.len() as f64 / k as f64;
                assert!(max <= avg * 1.03 + 1.0, "{name} {method:?} {k}: {size:?}");
                let pm = partition_metrics(&g, k, &part).unwrap();
                assert_eq!((pm.edge_cut, pm.communication_volume), recount(&g, &part));
                assert!((pm.imbalance - (max / avg - 1.0)).abs() < 1e-12);
            }
        }
    }
}

#[test]
fn schedules_are_proper_and_use_the_fewest_rounds() {
    for name in ["stanford-bunny", "cheburashka"] {
        let m = mesh(name);
        let g = Graph::of_mesh(&m, MeshGraph::Dual);
        for k in [4, 8, 16, 64] {
            let part =
                partition_mesh(&m, k, &PartitionOptions::default(), Cells::Triangles).unwrap();
            let s = schedule(&g, k, &part).unwrap();
            // Exchanges are exactly the pairs of parts joined by an edge.
            let mut pairs: Vec<(u32, u32)> = Vec::new();
            for v in 0..g.num_vertices() {
                for &u in g.neighbours(v) {
                    let (a, b) = (part[v], part[u as usize]);
                    if a < b {
                        pairs.push((a, b));
                    }
                }
            }
            pairs.sort_unstable();
            pairs.dedup();
            let listed: Vec<(u32, u32)> = s.exchanges.iter().map(|e| (e.a, e.b)).collect();
            assert_eq!(listed, pairs);
            let mut degree = vec![0u32; k];
            for &(a, b) in &pairs {
                degree[a as usize] += 1;
                degree[b as usize] += 1;
            }
            let delta = *degree.iter().max().unwrap();
            assert_eq!(s.max_degree, delta);
            // Each part at most once per round, every exchange in exactly one round.
            let mut count = vec![0; pairs.len()];
            for r in &s.rounds {
                let mut busy = vec![false; k];
                for &x in r {
                    count[x as usize] += 1;
                    let e = s.exchanges[x as usize];
                    assert!(!busy[e.a as usize] && !busy[e.b as usize]);
                    busy[e.a as usize] = true;
                    busy[e.b as usize] = true;
                }
            }
            assert!(count.iter().all(|&c| c == 1));
            assert!(s.rounds.len() as u32 <= delta + 1);
            assert_eq!(
                s.rounds.len() as u32,
                delta,
                "{name} k={k}: {} rounds for maximum degree {delta}",
                s.rounds.len()
            );
        }
    }
}

#[test]
fn halos_match_between_neighbours() {
    let m = mesh("fandisk");
    let k = 8;
    let part = partition_mesh(&m, k, &PartitionOptions::default(), Cells::Triangles).unwrap();
    let halos = mesh_halo(&m, k, &part, 2).unwrap();
    // Every triangle owned once; every ghost owned by exactly one other part.
    let mut owned = vec![0; m.num_triangles()];
    for (p, h) in halos.iter().enumerate() {
        for &t in &h.triangles.items[..h.triangles.num_owned] {
            owned[t as usize] += 1;
            assert_eq!(part[t as usize], p as u32);
        }
        for &t in &h.triangles.items[h.triangles.num_owned..] {
            assert_ne!(part[t as usize], p as u32);
        }
        for n in &h.triangles.neighbours {
            let back = halos[n.part as usize]
                .triangles
                .neighbours
                .iter()
                .find(|b| b.part == p as u32)
                .unwrap();
            let sent: Vec<u32> = n
                .send
                .iter()
                .map(|&l| h.triangles.items[l as usize])
                .collect();
            let got: Vec<u32> = back
                .recv
                .iter()
                .map(|&l| halos[n.part as usize].triangles.items[l as usize])
                .collect();
            assert_eq!(sent, got);
        }
    }
    assert!(owned.iter().all(|&c| c == 1));
}

#[test]
fn orientations_are_bounded_and_answer_adjacency() {
    for name in SHARED_MESHES {
        let m = mesh(name);
        let g = Graph::of_mesh(&m, MeshGraph::Vertex);
        let o = orient_mesh(&m);
        let mut stored = 0;
        for v in 0..g.num_vertices() {
            stored += o.out(v).len();
            for &u in g.neighbours(v) {
                assert!(o.adjacent(v, u as usize));
            }
        }
        assert_eq!(stored, g.num_edges());
        // Every mesh here has at most 3 edges per vertex in every subgraph (genus <= 1), so 3
        // is reachable; and m / n > 2 on each, so 3 is also needed.
        assert_eq!(o.max_out_degree(), 3, "{name}");
        let t = umesh::topology(&m);
        if t.genus == Some(0) && t.is_manifold {
            assert!(
                o.reduction_completed,
                "{name}: the planar reduction stalled"
            );
        }
    }
}
