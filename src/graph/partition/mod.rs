//! Partitions of graphs and meshes into parts of equal weight with few edges between them.

mod bisect;
pub mod geometric;
mod kway;
pub mod metrics;
mod spectral;
mod wgraph;

pub use metrics::{PartitionMetrics, check_partition, partition_metrics};

use crate::error::{Error, Result};
use crate::graph::{Graph, MeshGraph};
use crate::mesh::TriMesh;
use wgraph::{Rng, WGraph};

/// A partitioning method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PartitionMethod {
    /// Multilevel k-way: heavy-edge-matching coarsening, recursive multilevel bisection of
    /// the coarsest graph, greedy k-way refinement at every level.
    #[default]
    Multilevel,
    /// Recursive coordinate bisection across the longest axis.
    CoordinateBisection,
    /// Recursive inertial bisection across the principal axis.
    InertialBisection,
    /// Cuthill–McKee level sets: the Cuthill–McKee order cut into runs of equal weight.
    LevelSet,
    /// Recursive spectral bisection by the Fiedler vector.
    Spectral,
}

impl PartitionMethod {
    /// Whether the method needs coordinates.
    pub fn is_geometric(self) -> bool {
        matches!(
            self,
            PartitionMethod::CoordinateBisection | PartitionMethod::InertialBisection
        )
    }
}

/// How to partition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PartitionOptions {
    /// The method.
    pub method: PartitionMethod,
    /// How much heavier than the average a part may be, relative (0.03 = 3%).
    pub imbalance: f64,
    /// The seed of the random choices: equal seeds give equal partitions.
    pub seed: u64,
}

impl Default for PartitionOptions {
    fn default() -> Self {
        PartitionOptions {
            method: PartitionMethod::Multilevel,
            imbalance: 0.03,
            seed: 1,
        }
    }
}

/// What the parts of a mesh partition are made of.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Cells {
    /// Triangles, joined across edges (the dual graph); geometric methods use centroids.
    #[default]
    Triangles,
    /// Vertices, joined by edges (the vertex graph).
    Vertices,
}

fn check_args(n: usize, k: usize, options: &PartitionOptions) -> Result<()> {
    if k == 0 {
        return Err(Error::invalid_argument("num_parts is 0; it must be >= 1"));
    }
    if k > n {
        return Err(Error::invalid_argument(format!(
            "num_parts is {k} but there are only {n} cells to share out"
        )));
    }
    if !(options.imbalance.is_finite() && options.imbalance >= 0.0) {
        return Err(Error::invalid_argument(format!(
            "imbalance is {}; it must be a finite number >= 0",
            options.imbalance
        )));
    }
    Ok(())
}

/// A partition of `g`'s vertices into `k` parts (part of each vertex, in `0..k`; every part
/// non-empty). `coords` (`dim` = 2 or 3 per vertex) is needed by the geometric methods only.
///
/// Errors: `InvalidArgument` for `k` = 0 or more than the vertices, a negative or non-finite
/// imbalance, a geometric method without coordinates or with the wrong number of them;
/// `InvalidInput` for a non-finite coordinate.
pub fn partition_graph(
    g: &Graph,
    k: usize,
    options: &PartitionOptions,
    coords: Option<(&[f64], usize)>,
) -> Result<Vec<u32>> {
    let n = g.num_vertices();
    check_args(n, k, options)?;
    let wg = WGraph::from_graph(g);
    let tol = options.imbalance;
    let mut part = match options.method {
        PartitionMethod::Multilevel => kway::multilevel_kway(&wg, k, tol, options.seed),
        PartitionMethod::CoordinateBisection | PartitionMethod::InertialBisection => {
            let (xy, dim) = coords.ok_or_else(|| {
                Error::invalid_argument(format!(
                    "{:?} needs the vertices' coordinates",
                    options.method
                ))
            })?;
            if (dim != 2 && dim != 3) || xy.len() != dim * n {
                return Err(Error::invalid_argument(format!(
                    "coordinates: {} values of dimension {dim} for {n} vertices",
                    xy.len()
                )));
            }
            if let Some(i) = xy.iter().position(|c| !c.is_finite()) {
                return Err(Error::invalid_input(format!(
                    "coordinate {i} (vertex {}) is {}",
                    i / dim,
                    xy[i]
                )));
            }
            let inertial = options.method == PartitionMethod::InertialBisection;
            geometric::bisection(xy, dim, &wg.vw, k, inertial)
        }
        PartitionMethod::LevelSet => level_sets(g, &wg, k),
        PartitionMethod::Spectral => {
            let mut rng = Rng::new(options.seed);
            bisect::recursive_bisection(&wg, k, tol, &mut |sub, _, frac, _| {
                spectral::spectral_bisect(sub, frac, &mut rng)
            })
        }
    };
    fill_empty_parts(&wg, &mut part, k);
    Ok(part)
}

/// A partition of a mesh's triangles (or vertices) into `k` parts; see [`partition_graph`].
pub fn partition_mesh(
    mesh: &TriMesh,
    k: usize,
    options: &PartitionOptions,
    cells: Cells,
) -> Result<Vec<u32>> {
    match cells {
        Cells::Triangles => {
            let g = Graph::of_mesh(mesh, MeshGraph::Dual);
            let c = centroids(mesh);
            partition_graph(&g, k, options, Some((&c, mesh.dim())))
        }
        Cells::Vertices => {
            let g = Graph::of_mesh(mesh, MeshGraph::Vertex);
            partition_graph(&g, k, options, Some((mesh.coords(), mesh.dim())))
        }
    }
}

/// The centroid of every triangle, `dim` values each.
pub fn centroids(mesh: &TriMesh) -> Vec<f64> {
    let dim = mesh.dim();
    let mut c = Vec::with_capacity(mesh.num_triangles() * dim);
    for t in mesh.triangles() {
        for a in 0..dim {
            c.push(t.iter().map(|&v| mesh.point(v as usize)[a]).sum::<f64>() / 3.0);
        }
    }
    c
}

/// The Cuthill–McKee order cut into `k` runs of about equal weight.
fn level_sets(g: &Graph, wg: &WGraph, k: usize) -> Vec<u32> {
    let order = crate::graph::ordering::cuthill_mckee(g);
    let total = wg.total_weight() as f64;
    let n = order.len();
    let mut part = vec![0u32; n];
    let mut acc = 0i64;
    let mut p = 0usize;
    for (i, &v) in order.iter().enumerate() {
        // Move on when this part has its share, keeping a vertex for each remaining part.
        let share = total * (p + 1) as f64 / k as f64;
        let w = wg.vw[v as usize];
        if p + 1 < k && (acc as f64 + w as f64 / 2.0 > share || n - i <= k - 1 - p) && i > 0 {
            p += 1;
        }
        part[v as usize] = p as u32;
        acc += w;
    }
    part
}

/// Gives every empty part a vertex of the largest part, preferring one on that part's
/// boundary, so that every part has at least one vertex (possible since k <= n).
fn fill_empty_parts(g: &WGraph, part: &mut [u32], k: usize) {
    let mut count = vec![0usize; k];
    for &p in part.iter() {
        count[p as usize] += 1;
    }
    for e in 0..k {
        if count[e] > 0 {
            continue;
        }
        let big = (0..k).max_by_key(|&p| count[p]).unwrap_or(0);
        let pick = (0..g.n())
            .filter(|&v| part[v] as usize == big)
            .min_by_key(|&v| {
                let inside = g
                    .range(v)
                    .filter(|&i| part[g.adj[i] as usize] as usize == big)
                    .count();
                (inside, v)
            });
        if let Some(v) = pick {
            part[v] = e as u32;
            count[big] -= 1;
            count[e] += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mesh(n: usize, seed: u64) -> TriMesh {
        let mut pts = Vec::new();
        let mut s = seed;
        for _ in 0..n {
            pts.push(crate::test_rng::lcg(&mut s));
            pts.push(crate::test_rng::lcg(&mut s));
        }
        crate::delaunay::delaunay(&pts, &Default::default())
            .unwrap()
            .mesh
    }

    #[test]
    fn every_method_balances_and_fills_every_part() {
        let m = mesh(2000, 9);
        let g = Graph::of_mesh(&m, MeshGraph::Dual);
        for method in [
            PartitionMethod::Multilevel,
            PartitionMethod::CoordinateBisection,
            PartitionMethod::InertialBisection,
            PartitionMethod::LevelSet,
            PartitionMethod::Spectral,
        ] {
            for k in [1, 2, 7, 16] {
                let o = PartitionOptions {
                    method,
                    ..Default::default()
                };
                let part = partition_mesh(&m, k, &o, Cells::Triangles).unwrap();
                let pm = partition_metrics(&g, k, &part).unwrap();
                assert_eq!(pm.num_empty_parts, 0, "{method:?} k={k}");
                assert!(pm.imbalance <= 0.03 + 1e-9, "{method:?} k={k}: {pm:?}");
                if k == 16 {
                    // A 16-way cut of ~4000 triangles in a square: about 4 * sqrt(4000 * 16).
                    assert!(pm.edge_cut < 1600, "{method:?}: {pm:?}");
                }
            }
        }
    }

    #[test]
    fn bad_arguments() {
        let m = mesh(20, 1);
        let o = PartitionOptions::default();
        assert!(partition_mesh(&m, 0, &o, Cells::Triangles).is_err());
        let nt = m.num_triangles();
        let e = partition_mesh(&m, nt + 1, &o, Cells::Triangles).unwrap_err();
        assert!(e.message().contains("num_parts"));
        let bad = PartitionOptions {
            imbalance: f64::NAN,
            ..o
        };
        assert!(partition_mesh(&m, 2, &bad, Cells::Vertices).is_err());
        let g = Graph::of_mesh(&m, MeshGraph::Vertex);
        let geo = PartitionOptions {
            method: PartitionMethod::CoordinateBisection,
            ..o
        };
        assert!(partition_graph(&g, 2, &geo, None).is_err());
        // k = n: one vertex per part.
        let part = partition_graph(&g, g.num_vertices(), &o, None).unwrap();
        let mut sorted = part.clone();
        sorted.sort_unstable();
        assert_eq!(sorted, (0..g.num_vertices() as u32).collect::<Vec<_>>());
    }

    #[test]
    fn deterministic_for_a_seed() {
        let m = mesh(1500, 4);
        let o = PartitionOptions::default();
        let a = partition_mesh(&m, 8, &o, Cells::Triangles).unwrap();
        let b = partition_mesh(&m, 8, &o, Cells::Triangles).unwrap();
        assert_eq!(a, b);
    }
}
