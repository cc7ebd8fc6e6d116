//! What a partition costs a parallel run: cut, communication volume, balance, connectivity.

use crate::error::{Error, Result};
use crate::graph::{Graph, UnionFind};

/// Measures of a partition of a graph's vertices into `k` parts.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PartitionMetrics {
    /// The total weight of the edges whose ends are in different parts.
    pub edge_cut: i64,
    /// The sum over vertices of the number of other parts among their neighbours (METIS's
    /// total communication volume with unit vertex sizes).
    pub communication_volume: i64,
    /// The heaviest part's weight over the average part weight, minus 1 (0 is perfect).
    pub imbalance: f64,
    /// The largest number of other parts adjacent to one part.
    pub max_neighbour_parts: i32,
    /// Parts whose vertices do not form one connected subgraph.
    pub num_disconnected_parts: i32,
    /// Parts with no vertex.
    pub num_empty_parts: i32,
}

/// Checks that `part` gives each of `g`'s vertices a part in `0..k`.
pub fn check_partition(g: &Graph, k: usize, part: &[u32]) -> Result<()> {
    if part.len() != g.num_vertices() {
        return Err(Error::invalid_input(format!(
            "the partition has {} entries for {} vertices",
            part.len(),
            g.num_vertices()
        )));
    }
    if let Some(v) = part.iter().position(|&p| p as usize >= k) {
        return Err(Error::invalid_input(format!(
            "part[{v}] is {}; it must be in 0..{k}",
            part[v]
        )));
    }
    Ok(())
}

/// The metrics of `part` (one part in `0..k` per vertex of `g`).
///
/// Errors: `InvalidInput` when `part` has the wrong length or a part out of range.
pub fn partition_metrics(g: &Graph, k: usize, part: &[u32]) -> Result<PartitionMetrics> {
    check_partition(g, k, part)?;
    let n = g.num_vertices();
    let mut m = PartitionMetrics::default();
    let mut weight = vec![0i64; k];
    let mut count = vec![0usize; k];
    let mut adjacent: Vec<Vec<u32>> = vec![Vec::new(); k];
    let mut uf = UnionFind::new(n);
    let mut seen: Vec<u32> = Vec::new();
    for v in 0..n {
        let p = part[v];
        weight[p as usize] += g.vertex_weight(v);
        count[p as usize] += 1;
        seen.clear();
        let start = g.xadj()[v] as usize;
        for (j, &u) in g.neighbours(v).iter().enumerate() {
            let q = part[u as usize];
            if q == p {
                uf.union(v as u32, u);
                continue;
            }
            if (u as usize) > v {
                m.edge_cut += g.edge_weight(start + j);
            }
            if !seen.contains(&q) {
                seen.push(q);
            }
            adjacent[p as usize].push(q);
        }
        m.communication_volume += seen.len() as i64;
    }
    for a in &mut adjacent {
        a.sort_unstable();
        a.dedup();
        m.max_neighbour_parts = m.max_neighbour_parts.max(a.len() as i32);
    }
    let mut root: Vec<u32> = vec![u32::MAX; k];
    let mut split = vec![false; k];
    for v in 0..n {
        let p = part[v] as usize;
        let r = uf.find(v as u32);
        if root[p] == u32::MAX {
            root[p] = r;
        } else if root[p] != r {
            split[p] = true;
        }
    }
    m.num_disconnected_parts = split.iter().filter(|&&s| s).count() as i32;
    m.num_empty_parts = count.iter().filter(|&&c| c == 0).count() as i32;
    let total: i64 = weight.iter().sum();
    let max = weight.iter().copied().max().unwrap_or(0);
    m.imbalance = if total > 0 {
        max as f64 * k as f64 / total as f64 - 1.0
    } else {
        0.0
    };
    Ok(m)
}
