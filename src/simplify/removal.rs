//! Simplification by vertex removal (Schroeder, Zarge and Lorensen, 1992): a vertex is taken
//! out and the polygon of its neighbours triangulated anew, by the triangulation of the hole
//! whose smallest angle is largest among those that keep the mesh valid (dynamic programming
//! over the polygon, O(k^3) for k neighbours). The cost of a removal is the squared distance
//! of the vertex to the area-weighted mean plane of its fan; the cheapest goes first, from a
//! heap with per-vertex version stamps.
//!
//! Only interior vertices with a single closed fan are removed; boundary, feature, locked and
//! non-manifold vertices stay, so the output's vertices are input vertices at their input
//! positions and genus and boundary loops are kept. A new triangle must not duplicate an edge
//! already in the mesh (the graph stays simple), must not be degenerate, and its normal must
//! stay within the normal-deviation bound of the fan's and of the input triangles it replaces.

// Several arrays indexed by the same vertex are walked together.
#![allow(clippy::needless_range_loop)]

use super::options::{Simplified, SimplifyOptions};
use crate::error::Result;
use crate::geom::vec3::{P3, cross, dot, min_angle, sub};
use crate::mesh::TriMesh;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

#[derive(Debug, Clone, Copy, PartialEq)]
struct Entry {
    cost: f64,
    v: u32,
    stamp: u32,
}
impl Eq for Entry {}
impl Ord for Entry {
    fn cmp(&self, o: &Self) -> Ordering {
        o.cost.total_cmp(&self.cost).then(o.v.cmp(&self.v))
    }
}
impl PartialOrd for Entry {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

struct State {
    pos: Vec<P3>,
    tris: Vec<[u32; 3]>,
    alive: Vec<bool>,
    vt: Vec<Vec<u32>>,
    removable: Vec<bool>,
    removed: Vec<bool>,
    stamp: Vec<u32>,
    input_normal: Vec<P3>,
    cos_dev: f64,
    min_angle: f64,
}

/// A planned removal: the ring, and the new triangles (ring positions) replacing the fan.
struct Removal {
    ring: Vec<u32>,
    fan: Vec<u32>,
    new: Vec<[u32; 3]>,
}

impl State {
    fn normal(&self, t: [u32; 3]) -> P3 {
        let [a, b, c] = t.map(|v| self.pos[v as usize]);
        cross(sub(b, a), sub(c, a))
    }

    /// The neighbours of `v` in the order of its fan, and the fan's triangles; `None` unless
    /// the fan is one closed disk.
    fn ring(&self, v: u32) -> Option<(Vec<u32>, Vec<u32>)> {
        let fan = &self.vt[v as usize];
        if fan.len() < 3 {
            return None;
        }
        // Each triangle (v, a, b) gives the ring step a -> b.
        let mut next: Vec<(u32, u32, u32)> = Vec::with_capacity(fan.len());
        for &t in fan {
            let tri = self.tris[t as usize];
            let i = tri.iter().position(|&x| x == v)?;
            next.push((tri[(i + 1) % 3], tri[(i + 2) % 3], t));
        }
        let mut ring = vec![next[0].0];
        let mut tris = vec![next[0].2];
        let mut cur = next[0].1;
        while cur != ring[0] {
            let step = next.iter().find(|s| s.0 == cur)?;
            ring.push(cur);
            tris.push(step.2);
            cur = step.1;
            if ring.len() > fan.len() {
                return None;
            }
        }
        (ring.len() == fan.len()).then_some((ring, tris))
    }

    /// The squared distance from `v` to the area-weighted mean plane of its fan.
    fn cost(&self, v: u32, fan: &[u32]) -> f64 {
        let (mut n, mut c, mut area) = ([0.0; 3], [0.0; 3], 0.0);
        for &t in fan {
            let tri = self.tris[t as usize];
            let tn = self.normal(tri);
            let a = dot(tn, tn).sqrt();
            for k in 0..3 {
                n[k] += tn[k];
                c[k] += a * tri.iter().map(|&x| self.pos[x as usize][k]).sum::<f64>() / 3.0;
            }
            area += a;
        }
        let l = dot(n, n).sqrt();
        if l == 0.0 || area == 0.0 {
            return f64::INFINITY;
        }
        let centre = c.map(|x| x / area);
        let d = dot(sub(self.pos[v as usize], centre), n) / l;
        d * d
    }

    fn edge_exists_outside(&self, a: u32, b: u32, fan: &[u32]) -> bool {
        self.vt[a as usize]
            .iter()
            .any(|&t| !fan.contains(&t) && self.tris[t as usize].contains(&b))
    }

    /// The best valid triangulation of the hole left by `v`.
    fn plan(&self, v: u32) -> Option<Removal> {
        if !self.removable[v as usize] || self.removed[v as usize] {
            return None;
        }
        let (ring, fan) = self.ring(v)?;
        let k = ring.len();
        let fan_normal = fan.iter().fold([0.0; 3], |acc, &t| {
            let n = self.normal(self.tris[t as usize]);
            [acc[0] + n[0], acc[1] + n[1], acc[2] + n[2]]
        });
        let fl = dot(fan_normal, fan_normal).sqrt();
        let ok = |i: usize, m: usize, j: usize| -> Option<f64> {
            let t = [ring[i], ring[m], ring[j]];
            let n = self.normal(t);
            let l = dot(n, n).sqrt();
            if l == 0.0 || dot(n, fan_normal) <= self.cos_dev * l * fl {
                return None;
            }
            for &f in &fan {
                let o = self.input_normal[f as usize];
                if dot(n, o) <= 0.0 {
                    return None;
                }
            }
            // A diagonal must not already be an edge of the mesh outside the fan.
            for (a, b) in [(i, m), (m, j), (i, j)] {
                let adjacent = b == a + 1 || (a == 0 && b == k - 1);
                if !adjacent && self.edge_exists_outside(ring[a], ring[b], &fan) {
                    return None;
                }
            }
            Some(min_angle(t.map(|x| self.pos[x as usize])))
        };
        // best[i][j]: the largest smallest angle over triangulations of ring[i..=j].
        let mut best = vec![vec![f64::NEG_INFINITY; k]; k];
        let mut split = vec![vec![usize::MAX; k]; k];
        for i in 0..k - 1 {
            best[i][i + 1] = f64::INFINITY;
        }
        for len in 2..k {
            for i in 0..k - len {
                let j = i + len;
                for m in i + 1..j {
                    let (l, r) = (best[i][m], best[m][j]);
                    if l == f64::NEG_INFINITY || r == f64::NEG_INFINITY {
                        continue;
                    }
                    let Some(q) = ok(i, m, j) else { continue };
                    let v = q.min(l).min(r);
                    if v > best[i][j] {
                        best[i][j] = v;
                        split[i][j] = m;
                    }
                }
            }
        }
        let worst = best[0][k - 1];
        if worst == f64::NEG_INFINITY {
            return None;
        }
        // As for a collapse, a hole may be filled under the bound only where the fan it
        // replaces was already as sharp: slivers of the input do not pin their vertices.
        if worst < self.min_angle {
            let sharpest = fan
                .iter()
                .map(|&t| min_angle(self.tris[t as usize].map(|x| self.pos[x as usize])))
                .fold(f64::INFINITY, f64::min);
            if worst < sharpest {
                return None;
            }
        }
        let mut new = Vec::with_capacity(k - 2);
        let mut stack = vec![(0usize, k - 1)];
        while let Some((i, j)) = stack.pop() {
            if j <= i + 1 {
                continue;
            }
            let m = split[i][j];
            new.push([ring[i], ring[m], ring[j]]);
            stack.push((i, m));
            stack.push((m, j));
        }
        Some(Removal { ring, fan, new })
    }

    /// Replaces the fan by the new triangles (reusing the fan's slots); returns the triangles
    /// removed (two).
    fn apply(&mut self, v: u32, r: &Removal) -> usize {
        for (slot, &t) in r.fan.iter().enumerate() {
            if slot < r.new.len() {
                self.tris[t as usize] = r.new[slot];
            } else {
                self.alive[t as usize] = false;
            }
        }
        for &x in &r.ring {
            let alive = &self.alive;
            let tris = &self.tris;
            let list = &mut self.vt[x as usize];
            list.retain(|&t| alive[t as usize] && tris[t as usize].contains(&x));
            for (slot, &t) in r.fan.iter().enumerate() {
                if slot < r.new.len() && self.tris[t as usize].contains(&x) && !list.contains(&t) {
                    list.push(t);
                }
            }
            self.stamp[x as usize] += 1;
        }
        self.vt[v as usize].clear();
        self.removed[v as usize] = true;
        r.fan.len() - r.new.len()
    }
}

/// Simplification by vertex removal; the options' stop criteria, locks, feature angle, normal
/// deviation and minimum angle apply as for edge collapse (the error is the removed vertex's
/// distance to its fan's mean plane, relative to the bounding-box diagonal).
pub(crate) fn simplify_by_removal(
    mesh: &TriMesh,
    o: &SimplifyOptions,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<Option<Simplified>> {
    let nv = mesh.num_vertices();
    let nt = mesh.num_triangles();
    let dim = mesh.dim();
    let pos: Vec<P3> = (0..nv).map(|v| mesh.point3(v)).collect();
    let tris = mesh.triangles().to_vec();
    let vt = crate::mesh::edges::vertex_triangles(&tris, nv);
    let normal = |t: &[u32; 3]| {
        let [a, b, c] = t.map(|v| pos[v as usize]);
        cross(sub(b, a), sub(c, a))
    };
    let input_normal: Vec<P3> = tris.iter().map(normal).collect();
    let mut removable = vec![true; nv];
    for &v in &o.locked {
        removable[v as usize] = false;
    }
    for (v, on) in crate::mesh::edges::line_vertices(mesh, o.feature_angle_deg)
        .into_iter()
        .enumerate()
    {
        if on {
            removable[v] = false;
        }
    }
    let diag = super::run::bbox_diagonal(&pos);
    let mut s = State {
        pos,
        tris,
        alive: vec![true; nt],
        vt,
        removable,
        removed: vec![false; nv],
        stamp: vec![0; nv],
        input_normal,
        cos_dev: o.max_normal_deviation_deg.to_radians().cos(),
        min_angle: o.min_angle_deg.to_radians(),
    };
    let goal = super::run::goal(o, nt);
    let max_error = super::run::max_error(o, diag);
    let mut heap = BinaryHeap::new();
    let price = |s: &State, v: u32| {
        s.ring(v).map(|(_, fan)| Entry {
            cost: s.cost(v, &fan),
            v,
            stamp: s.stamp[v as usize],
        })
    };
    for v in 0..nv as u32 {
        if s.removable[v as usize] {
            if let Some(e) = price(&s, v) {
                heap.push(e);
            }
        }
    }
    let (mut count, mut error, mut removals) = (nt, 0.0f64, 0usize);
    let mut reporter = super::run::Reporter::new(nt, goal);
    while count > goal {
        if !reporter.keep_going(count, progress) {
            return Ok(None);
        }
        let Some(e) = heap.pop() else { break };
        if s.removed[e.v as usize] || s.stamp[e.v as usize] != e.stamp {
            continue;
        }
        let distance = e.cost.sqrt();
        if distance > max_error {
            continue;
        }
        let Some(plan) = s.plan(e.v) else { continue };
        count -= s.apply(e.v, &plan);
        removals += 1;
        error = error.max(distance);
        for &x in &plan.ring {
            if let Some(n) = price(&s, x) {
                heap.push(n);
            }
        }
    }
    Ok(Some(super::run::assemble(
        dim,
        &s.pos,
        &s.tris,
        &s.alive,
        &s.vt,
        super::run::relative(error, diag),
        removals,
    )))
}
