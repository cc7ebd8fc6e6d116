//! Angle-optimal triangulations of convex polygons: the triangulation whose sorted sequence of
//! angles is lexicographically largest (the Delaunay side: its smallest angles as large as
//! possible) or smallest (the farthest-point side), for any strictly convex polygon, cocircular
//! vertices included (Eppstein, "The farthest point Delaunay triangulation minimizes angles").
//!
//! Angles are constructions: two angles within a relative 1e-12 of each other count as equal
//! when sequences are compared (cocircular vertices see a chord under angles that are equal
//! in exact arithmetic but may differ in their last bits).

use super::farthest::{Criterion, convex_polygon, triangulate_convex};
use crate::error::{Error, Result};
use crate::geom::constructions::angle_at;
use crate::geom::predicates::incircle;
use std::cmp::Ordering;

/// Which end of the lexicographic order of sorted angle sequences.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Objective {
    /// Lexicographically largest: the Delaunay side (max-min angle, then the next, ...).
    MaxMin,
    /// Lexicographically smallest: the farthest-point side.
    LexMin,
}

/// The largest polygon the exact dynamic program takes (it is O(n⁴)); only polygons with
/// cocircular vertices that the faster methods cannot settle need it.
pub const MAX_DP_VERTICES: usize = 96;

/// The sorted angles (radians) of the triangles `tris` over the points `xy`.
pub fn angle_sequence(xy: &[f64], tris: &[[u32; 3]]) -> Vec<f64> {
    let p = |v: u32| [xy[2 * v as usize], xy[2 * v as usize + 1]];
    let mut a: Vec<f64> = tris
        .iter()
        .flat_map(|t| {
            let [x, y, z] = t.map(p);
            [angle_at(z, x, y), angle_at(x, y, z), angle_at(y, z, x)]
        })
        .collect();
    a.sort_by(f64::total_cmp);
    a
}

fn same(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * a.abs().max(b.abs()).max(1.0)
}

/// Lexicographic comparison of two sorted angle sequences, angles within a relative 1e-12
/// counting as equal; a proper prefix is smaller.
pub fn compare_sequences(a: &[f64], b: &[f64]) -> Ordering {
    for (x, y) in a.iter().zip(b) {
        if !same(*x, *y) {
            return x.total_cmp(y);
        }
    }
    a.len().cmp(&b.len())
}

fn merge3(a: &[f64], b: &[f64], t: [f64; 3], out: &mut Vec<f64>) {
    out.clear();
    let mut t = t;
    t.sort_by(f64::total_cmp);
    let (mut i, mut j, mut k) = (0, 0, 0);
    while i < a.len() || j < b.len() || k < 3 {
        let va = a.get(i).copied().unwrap_or(f64::INFINITY);
        let vb = b.get(j).copied().unwrap_or(f64::INFINITY);
        let vt = if k < 3 { t[k] } else { f64::INFINITY };
        if va <= vb && va <= vt {
            out.push(va);
            i += 1;
        } else if vb <= vt {
            out.push(vb);
            j += 1;
        } else {
            out.push(vt);
            k += 1;
        }
    }
}

/// The exact optimum by dynamic programming over sub-polygons: the best triangulation of the
/// chain i..j closed by the diagonal (i, j) is the best over the apex k of the merge of the two
/// sides' best sequences with the triangle (i, k, j); merging with a common sequence keeps the
/// lexicographic order, so the choice is optimal. O(n⁴).
fn dynamic_program(xy: &[f64], poly: &[u32], objective: Objective) -> Vec<[u32; 3]> {
    let m = poly.len();
    let p = |i: usize| [xy[2 * poly[i] as usize], xy[2 * poly[i] as usize + 1]];
    let idx = |i: usize, j: usize| i * m + j;
    let mut seq: Vec<Vec<f64>> = vec![Vec::new(); m * m];
    let mut choice = vec![usize::MAX; m * m];
    let mut cand = Vec::new();
    for len in 2..m {
        for i in 0..m - len {
            let j = i + len;
            let mut best: Option<Vec<f64>> = None;
            for k in i + 1..j {
                let (a, b, c) = (p(i), p(k), p(j));
                let tri = [angle_at(c, a, b), angle_at(a, b, c), angle_at(b, c, a)];
                merge3(&seq[idx(i, k)], &seq[idx(k, j)], tri, &mut cand);
                let better = match &best {
                    None => true,
                    Some(bs) => {
                        let o = compare_sequences(&cand, bs);
                        match objective {
                            Objective::LexMin => o == Ordering::Less,
                            Objective::MaxMin => o == Ordering::Greater,
                        }
                    }
                };
                if better {
                    best = Some(cand.clone());
                    choice[idx(i, j)] = k;
                }
            }
            seq[idx(i, j)] = best.unwrap_or_default();
        }
    }
    let mut tris = Vec::with_capacity(m - 2);
    let mut stack = vec![(0, m - 1)];
    while let Some((i, j)) = stack.pop() {
        if j < i + 2 {
            continue;
        }
        let k = choice[idx(i, j)];
        tris.push([poly[i], poly[k], poly[j]]);
        stack.push((i, k));
        stack.push((k, j));
    }
    tris
}

/// Cocircular vertices with all pairwise distances distinct, lexicographically smallest: each
/// triangle's angles are half the arcs its edges cut off, so the sequence is led by the
/// diagonals' shorter arcs, and the shortest diagonal still possible, always an ear's, must be
/// taken (Eppstein's Lemmas 3 and 4). Cutting ears shortest first, with a heap: O(n log n).
fn cocircular_greedy(xy: &[f64], poly: &[u32]) -> Vec<[u32; 3]> {
    use std::collections::BinaryHeap;
    let m = poly.len();
    let p = |i: usize| [xy[2 * poly[i] as usize], xy[2 * poly[i] as usize + 1]];
    let d2 = |a: usize, b: usize| {
        let (u, v) = (p(a), p(b));
        (u[0] - v[0]).powi(2) + (u[1] - v[1]).powi(2)
    };
    let mut prv: Vec<usize> = (0..m).map(|i| (i + m - 1) % m).collect();
    let mut nxt: Vec<usize> = (0..m).map(|i| (i + 1) % m).collect();
    let mut alive = vec![true; m];
    // Min-heap on the ear diagonal's squared length, stamped to drop stale entries.
    let mut stamp = vec![0u32; m];
    let mut heap: BinaryHeap<std::cmp::Reverse<(u64, usize, u32)>> = BinaryHeap::new();
    let key = |l: f64| l.to_bits(); // non-negative doubles order like their bits
    for i in 0..m {
        heap.push(std::cmp::Reverse((key(d2(prv[i], nxt[i])), i, 0)));
    }
    let mut tris = Vec::with_capacity(m - 2);
    let mut left = m;
    while left > 3 {
        let std::cmp::Reverse((_, i, s)) = heap.pop().expect("ears remain");
        if !alive[i] || s != stamp[i] {
            continue;
        }
        let (a, b) = (prv[i], nxt[i]);
        tris.push([poly[a], poly[i], poly[b]]);
        alive[i] = false;
        nxt[a] = b;
        prv[b] = a;
        left -= 1;
        for v in [a, b] {
            stamp[v] += 1;
            heap.push(std::cmp::Reverse((key(d2(prv[v], nxt[v])), v, stamp[v])));
        }
    }
    let a = (0..m).find(|&i| alive[i]).expect("three vertices remain");
    tris.push([poly[a], poly[nxt[a]], poly[nxt[nxt[a]]]]);
    tris
}

/// The angle-optimal triangulation of the strictly convex polygon `xy` (x0 y0 ..., in order,
/// either orientation), counter-clockwise triangles in vertex indices.
///
/// Without four cocircular vertices in a quadrilateral of the result, the optimum is unique:
/// the Delaunay (MaxMin) or farthest-point Delaunay (LexMin) triangulation, by Chew's
/// algorithm in expected O(n). With all vertices cocircular and all pairwise distances
/// distinct, LexMin is the shortest-ear greedy. Otherwise the exact dynamic program decides.
///
/// Errors: `InvalidInput` for fewer than 3 vertices, a non-finite coordinate, a reflex,
/// straight or repeated vertex (named); `Limit` when only the dynamic program can decide and
/// the polygon has more than [`MAX_DP_VERTICES`] vertices.
pub fn optimal_angle_triangulation(xy: &[f64], objective: Objective) -> Result<Vec<[u32; 3]>> {
    let poly = convex_polygon(xy)?;
    let criterion = match objective {
        Objective::MaxMin => Criterion::Delaunay,
        Objective::LexMin => Criterion::Farthest,
    };
    let tris = triangulate_convex(xy, &poly, criterion);
    let p = |v: u32| [xy[2 * v as usize], xy[2 * v as usize + 1]];
    // Any interior edge whose quadrilateral is cocircular makes the optimum a matter of ties.
    let mesh = crate::mesh::TriMesh::from_parts_unchecked(2, xy.to_vec(), tris.clone());
    let twin = mesh.twins()?;
    let flat = tris.as_flattened();
    let tied = (0..flat.len()).any(|h| {
        let g = twin[h];
        if g == crate::mesh::NONE {
            return false;
        }
        let nx = |h: usize| if h % 3 == 2 { h - 2 } else { h + 1 };
        let (a, b, c, d) = (
            flat[h],
            flat[nx(h)],
            flat[nx(nx(h))],
            flat[nx(nx(g as usize))],
        );
        incircle(p(a), p(b), p(c), p(d)) == 0.0
    });
    if !tied {
        return Ok(tris);
    }
    let m = poly.len();
    let cocircular =
        (3..m).all(|i| incircle(p(poly[0]), p(poly[1]), p(poly[2]), p(poly[i])) == 0.0);
    if cocircular && objective == Objective::LexMin {
        let mut d: Vec<u64> = Vec::with_capacity(m * (m - 1) / 2);
        for i in 0..m {
            for j in i + 1..m {
                let (u, v) = (p(poly[i]), p(poly[j]));
                d.push(((u[0] - v[0]).powi(2) + (u[1] - v[1]).powi(2)).to_bits());
            }
        }
        d.sort_unstable();
        if d.windows(2).all(|w| w[0] != w[1]) {
            return Ok(cocircular_greedy(xy, &poly));
        }
    }
    if m > MAX_DP_VERTICES {
        return Err(Error::limit(format!(
            "the polygon's {m} vertices have cocircular ties that only the O(n^4) dynamic program settles; it takes at most {MAX_DP_VERTICES}"
        )));
    }
    Ok(dynamic_program(xy, &poly, objective))
}
