//! Rosen's iterative bandwidth reduction (Rosen, 1968) as a post-pass on any ordering.
//!
//! While the bandwidth is B, every edge of span B is removed by exchanging one of its ends
//! with another vertex such that no edge touched by the exchange spans B or more afterwards.
//! When every edge of span B is gone the bandwidth has dropped and the next round starts; when
//! one cannot be removed the pass stops. No exchange ever creates an edge of span B, so the
//! bandwidth never grows.

use crate::graph::Graph;
use crate::graph::csr::inverse_permutation;

/// How many exchange partners are tried for one critical edge: enough to find the partners
/// that exist in mesh graphs, and a bound on the work when none does.
const TRIES_PER_EDGE: usize = 256;
/// Band reductions per call. Each costs a pass over the edges; from a good ordering (Cuthill–
/// McKee's) Rosen's method stops long before, while from a poor one a bandwidth method should
/// come first. Calling again continues.
const MAX_ROUNDS: usize = 64;

/// Improves `order` (new→old) in place; the bandwidth never increases. At most 64 band
/// reductions are made per call.
pub fn rosen(g: &Graph, order: &mut [u32]) {
    let n = g.num_vertices();
    if n < 3 {
        return;
    }
    let mut pos = inverse_permutation(order);
    for _ in 0..MAX_ROUNDS {
        let band = (0..n)
            .flat_map(|v| g.neighbours(v).iter().map(move |&u| (v, u)))
            .map(|(v, u)| pos[v].abs_diff(pos[u as usize]))
            .max()
            .unwrap_or(0);
        if band <= 1 {
            return;
        }
        let critical: Vec<(u32, u32)> = (0..n as u32)
            .flat_map(|v| g.neighbours(v as usize).iter().map(move |&u| (v, u)))
            .filter(|&(v, u)| pos[v as usize] < pos[u as usize])
            .filter(|&(v, u)| pos[u as usize] - pos[v as usize] == band)
            .collect();
        for &(a, b) in &critical {
            if pos[b as usize] - pos[a as usize] != band {
                continue; // an earlier exchange already shortened it
            }
            if !shorten(g, order, &mut pos, a, b, band) {
                return;
            }
        }
    }
}

/// Whether the vertex at `from` may move to `to` with every edge spanning less than `band`,
/// given that the vertex now at `to` moves to `from`.
fn fits(g: &Graph, pos: &[u32], v: u32, to: u32, partner: u32, band: u32) -> bool {
    g.neighbours(v as usize).iter().all(|&x| {
        let px = if x == partner {
            pos[v as usize]
        } else {
            pos[x as usize]
        };
        px.abs_diff(to) < band
    })
}

/// Removes the critical edge (a, b), pos[a] < pos[b], by one exchange; false when none works.
fn shorten(g: &Graph, order: &mut [u32], pos: &mut [u32], a: u32, b: u32, band: u32) -> bool {
    let (p, q) = (pos[a as usize], pos[b as usize]);
    // Move b down or a up, nearest positions first, alternating so that neither end is
    // favoured.
    let mut tries = 0;
    for step in 1..band {
        for (v, from, to) in [(b, q, q - step), (a, p, p + step)] {
            let w = order[to as usize];
            if fits(g, pos, v, to, w, band) && fits(g, pos, w, from, v, band) {
                order.swap(from as usize, to as usize);
                pos[v as usize] = to;
                pos[w as usize] = from;
                return true;
            }
            tries += 1;
        }
        if tries >= TRIES_PER_EDGE {
            break;
        }
    }
    false
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::bandwidth;

    #[test]
    fn never_widens_and_fixes_a_bad_path_order() {
        // A path 0-1-...-9 numbered with two ends exchanged: band 8 drops.
        let n = 10u32;
        let mut xadj = vec![0u32];
        let mut adj = Vec::new();
        for v in 0..n {
            if v > 0 {
                adj.push(v - 1);
            }
            if v + 1 < n {
                adj.push(v + 1);
            }
            xadj.push(adj.len() as u32);
        }
        let g = Graph::new(xadj, adj, None, None).unwrap();
        let mut order: Vec<u32> = (0..n).collect();
        order.swap(1, 8);
        let before = bandwidth(&g, Some(&order));
        rosen(&g, &mut order);
        crate::graph::csr::check_permutation(&order, 10).unwrap();
        let after = bandwidth(&g, Some(&order));
        assert!(after < before, "{before} -> {after}");
        assert!(after <= 2);
    }
}
