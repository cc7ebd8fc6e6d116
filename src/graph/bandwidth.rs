//! Measures of an ordering: bandwidth, profile and the edges outside a band.

use super::Graph;

/// How far an ordering spreads a graph's matrix from its diagonal.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct OrderingMetrics {
    /// The largest |new(u) - new(v)| over the edges.
    pub bandwidth: u32,
    /// The envelope size: the sum over rows i of i - (the smallest new index among i and its
    /// neighbours); the number of entries a profile (skyline) solver stores below the diagonal.
    pub profile: u64,
    /// The edges with |new(u) - new(v)| greater than the band asked for.
    pub edges_outside_band: u64,
}

/// The metrics of `graph` numbered by `perm` (new→old; `None` for the numbering as it is),
/// counting the edges farther than `band` from the diagonal.
pub fn ordering_metrics(graph: &Graph, perm: Option<&[u32]>, band: u32) -> OrderingMetrics {
    let n = graph.num_vertices();
    let pos: Vec<u32> = match perm {
        Some(p) => super::csr::inverse_permutation(p),
        None => (0..n as u32).collect(),
    };
    let mut m = OrderingMetrics::default();
    for v in 0..n {
        let pv = pos[v];
        let mut lowest = pv;
        for &u in graph.neighbours(v) {
            let pu = pos[u as usize];
            lowest = lowest.min(pu);
            let d = pv.abs_diff(pu);
            m.bandwidth = m.bandwidth.max(d);
            if pu < pv && d > band {
                m.edges_outside_band += 1;
            }
        }
        m.profile += (pv - lowest) as u64;
    }
    m
}

/// The bandwidth of `graph` numbered by `perm` (new→old; `None` for the numbering as it is).
pub fn bandwidth(graph: &Graph, perm: Option<&[u32]>) -> u32 {
    ordering_metrics(graph, perm, u32::MAX).bandwidth
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn path_metrics() {
        // The path 0-1-2-3, then with 1 and 2 exchanged.
        let g = Graph::new(vec![0, 1, 3, 5, 6], vec![1, 0, 2, 1, 3, 2], None, None).unwrap();
        let id = ordering_metrics(&g, None, 0);
        assert_eq!((id.bandwidth, id.profile, id.edges_outside_band), (1, 3, 3));
        let m = ordering_metrics(&g, Some(&[0, 2, 1, 3]), 1);
        // Old vertex 1 sits at 2 and 2 at 1: the edge spans are 2, 1, 2.
        assert_eq!((m.bandwidth, m.edges_outside_band), (2, 2));
        // Rows 0..3 reach back 0, 0, 2 and 2.
        assert_eq!(m.profile, 4);
    }
}
