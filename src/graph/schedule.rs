//! Communication schedules of a partition: the parts that must exchange data, and rounds in
//! which every part exchanges with at most one other (a proper edge colouring of the
//! communication graph).

use super::colouring::colour_edges;
use super::partition::check_partition;
use crate::error::Result;
use crate::graph::Graph;

/// Two parts that exchange data, and how much.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Exchange {
    /// The lower part.
    pub a: u32,
    /// The higher part.
    pub b: u32,
    /// Vertices of `a` with a neighbour in `b` (what `a` sends `b`).
    pub a_to_b: u32,
    /// Vertices of `b` with a neighbour in `a`.
    pub b_to_a: u32,
}

impl Exchange {
    /// The larger of the two messages: what the exchange costs when both go at once.
    pub fn size(&self) -> u32 {
        self.a_to_b.max(self.b_to_a)
    }
}

/// The communication graph of a partition and its rounds.
#[derive(Debug, Clone, PartialEq)]
pub struct Schedule {
    /// The number of parts.
    pub num_parts: usize,
    /// Every pair of parts joined by an edge of the graph, by increasing (a, b).
    pub exchanges: Vec<Exchange>,
    /// The exchanges of each round (indices into `exchanges`); no part twice in a round.
    pub rounds: Vec<Vec<u32>>,
    /// The largest number of parts one part exchanges with (Δ, a lower bound on the rounds).
    pub max_degree: u32,
}

impl Schedule {
    /// The part that `part` exchanges with in `round`, if any.
    pub fn partner(&self, round: usize, part: u32) -> Option<u32> {
        self.rounds[round].iter().find_map(|&x| {
            let e = &self.exchanges[x as usize];
            if e.a == part {
                Some(e.b)
            } else if e.b == part {
                Some(e.a)
            } else {
                None
            }
        })
    }

    /// The estimated time of one exchange of all halos: the sum over rounds of
    /// `latency + inverse_bandwidth * (largest message of the round)`.
    pub fn exchange_time(&self, latency: f64, inverse_bandwidth: f64) -> f64 {
        self.rounds
            .iter()
            .map(|r| {
                let m = r
                    .iter()
                    .map(|&x| self.exchanges[x as usize].size())
                    .max()
                    .unwrap_or(0);
                latency + inverse_bandwidth * m as f64
            })
            .sum()
    }
}

/// The schedule of `part` (one part in `0..k` per vertex of `g`).
///
/// Errors: `InvalidInput` when `part` has the wrong length or a part out of range.
pub fn schedule(g: &Graph, k: usize, part: &[u32]) -> Result<Schedule> {
    check_partition(g, k, part)?;
    // (p, q, v): vertex v of part p has a neighbour in part q.
    let mut touches: Vec<(u32, u32, u32)> = Vec::new();
    for v in 0..g.num_vertices() {
        let p = part[v];
        for &u in g.neighbours(v) {
            let q = part[u as usize];
            if q != p {
                touches.push((p, q, v as u32));
            }
        }
    }
    touches.sort_unstable();
    touches.dedup();
    let mut sends: Vec<(u32, u32, u32)> = Vec::new();
    for t in &touches {
        match sends.last_mut() {
            Some(s) if s.0 == t.0 && s.1 == t.1 => s.2 += 1,
            _ => sends.push((t.0, t.1, 1)),
        }
    }
    let count = |p: u32, q: u32| {
        sends
            .binary_search_by_key(&(p, q), |s| (s.0, s.1))
            .map_or(0, |i| sends[i].2)
    };
    let exchanges: Vec<Exchange> = sends
        .iter()
        .filter(|s| s.0 < s.1)
        .map(|s| Exchange {
            a: s.0,
            b: s.1,
            a_to_b: s.2,
            b_to_a: count(s.1, s.0),
        })
        .collect();
    let pairs: Vec<(u32, u32)> = exchanges.iter().map(|e| (e.a, e.b)).collect();
    let c = colour_edges(k, &pairs);
    let mut rounds = vec![Vec::new(); c.num_colours as usize];
    for (i, &col) in c.colour.iter().enumerate() {
        rounds[col as usize].push(i as u32);
    }
    rounds.retain(|r| !r.is_empty());
    Ok(Schedule {
        num_parts: k,
        exchanges,
        rounds,
        max_degree: c.max_degree,
    })
}
