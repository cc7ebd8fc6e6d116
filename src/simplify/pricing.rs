//! What a collapse costs, and where it puts the merged vertex.

use super::collapse::{State, Vert, has, key};
use super::options::{Criterion, Operator};
use super::quadric::Quadric;
use crate::geom::vec3::{closest_on_triangle, dot, sub};

/// Triangles by their corners' positions, as a fan after a collapse would have them.
type Fans = smallvec::SmallVec<[[[f64; 3]; 3]; 24]>;

/// The squared distance from `p` to triangle `t`.
fn squared_distance(p: [f64; 3], t: [[f64; 3]; 3]) -> f64 {
    let d = sub(closest_on_triangle(p, t[0], t[1], t[2]), p);
    dot(d, d)
}

/// The weight of an edge's squared length in its cost: negligible against any real quadric
/// error, decisive between equal ones.
pub(super) const TIE_BREAK: f64 = 1e-6;

/// A priced collapse: `remove` merges into `keep`, which goes to `pos`.
#[derive(Debug, Clone, Copy)]
pub(super) struct Plan {
    pub(super) keep: u32,
    pub(super) remove: u32,
    pub(super) pos: [f64; 3],
    pub(super) cost: f64,
    pub(super) error: f64,
    /// The third corner of the three-edge hole the collapse closes, as the checks found it
    /// (`close_holes` only).
    pub(super) closes: Option<u32>,
}

/// The cheapest of an edge's ends and midpoint under `q` (plus `tie`), the first on ties:
/// where the quadric has no least point. Apart, so that the common path stays small.
#[inline(never)]
fn cheapest_on_edge(q: &Quadric, a: [f64; 3], b: [f64; 3], tie: f64) -> ([f64; 3], f64) {
    // Flat regions price most of their edges here (over half of fandisk's): the three errors
    // in one pass.
    let points = [a, b, midpoint(a, b)];
    let costs = q.eval4([a, b, points[2], points[2]]).map(|c| c + tie);
    // The cheapest's index chosen without a branch: which of the three is cheapest follows
    // no pattern from one edge to the next.
    let first_two = (costs[1] < costs[0]) as usize;
    let i = if costs[2] < costs[first_two] {
        2
    } else {
        first_two
    };
    (points[i], costs[i])
}

/// The middle of segment (a, b).
fn midpoint(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        0.5 * (a[0] + b[0]),
        0.5 * (a[1] + b[1]),
        0.5 * (a[2] + b[2]),
    ]
}

impl State<'_> {
    /// The cost of the best collapse of edge (a, b), if any may happen there: what a queue
    /// entry holds, without the error a plan carries.
    pub(super) fn cost(&self, a: u32, b: u32) -> Option<f64> {
        match self.plain_plan(a, b) {
            Some((_, cost)) => Some(cost),
            None => self.general_plan(a, b).map(|p| p.cost),
        }
    }

    /// The best collapse of edge (a, b), if any may happen there, with its error.
    pub(super) fn plan(&self, a: u32, b: u32) -> Option<Plan> {
        let mut plan = match self.plain_plan(a, b) {
            Some((pos, cost)) => Plan {
                keep: a,
                remove: b,
                pos,
                cost,
                error: 0.0,
                closes: None,
            },
            None => self.general_plan(a, b)?,
        };
        // The distance criterion's plan carries its distance.
        if !self.distance_priced() {
            plan.error = self.quadric_error(a, b, plan.pos);
        }
        Some(plan)
    }

    /// The error of merging `a` and `b` at `pos`: the root of their error quadrics there.
    #[inline]
    fn quadric_error(&self, a: u32, b: u32, pos: [f64; 3]) -> f64 {
        let (va, vb) = (&self.v[a as usize], &self.v[b as usize]);
        let qa = self.qe.get(a, &va.q, va.lined);
        qa.add(self.qe.get(b, &vb.q, vb.lined)).eval(pos).sqrt()
    }

    /// Whether edge collapse by quadric cost prices this edge of free ends `plain_plan`'s way.
    #[inline]
    fn plainly_priced(&self, va: &Vert, vb: &Vert) -> bool {
        self.plain_pricing && !(va.constrained | vb.constrained | va.locked | vb.locked)
    }

    /// Where the checks refuse plan `p`, the other positions of the same collapse that the
    /// pricing would take, cheapest first: with both ends free under edge collapse, the edge's
    /// ends and midpoint (priced as the plan was, by quadric or by distance); under half-edge
    /// collapse, the other end, where the constraints let it stay. Without them a collapse
    /// whose best position folds a triangle is lost for good, and a small closed part, whose
    /// quadric's least point lies inside it, stalls the run short of its target (the cow to
    /// 1 % stopped at 150 triangles for 59 under half-edge collapse, at 154 by distance).
    /// Their quadric errors are left at 0: most fail the checks too, and
    /// [`with_error`](Self::with_error) sets the one taken. Remeshing's collapses have no
    /// other position.
    pub(super) fn other_positions(&self, p: &Plan) -> smallvec::SmallVec<[Plan; 3]> {
        let mut out: smallvec::SmallVec<[Plan; 3]> = smallvec::SmallVec::new();
        let (a, b) = (p.keep, p.remove);
        let (va, vb) = (&self.v[a as usize], &self.v[b as usize]);
        let mut placements: smallvec::SmallVec<[(u32, u32, [f64; 3]); 3]> =
            smallvec::SmallVec::new();
        match (self.o.operator, self.lengths, self.fixed_ends(a, b)) {
            (Operator::HalfEdgeCollapse, None, Some(_)) => {
                let [onto_a, onto_b] = self.half_edge_directions(a, b);
                if onto_a {
                    placements.push((a, b, va.pos));
                }
                if onto_b {
                    placements.push((b, a, vb.pos));
                }
            }
            (Operator::EdgeCollapse, None, Some((false, false))) => {
                let mid = midpoint(va.pos, vb.pos);
                placements.extend([va.pos, vb.pos, mid].map(|pos| (a, b, pos)));
            }
            _ => {}
        }
        let q = va.q.add(&vb.q);
        let d = sub(va.pos, vb.pos);
        let tie = TIE_BREAK * dot(d, d);
        for (keep, remove, pos) in placements {
            if pos != p.pos {
                let (cost, error) = if self.distance_priced() {
                    let d = self.distance_after(keep, remove, pos);
                    (d * d + tie, d)
                } else {
                    (q.eval(pos) + tie, 0.0)
                };
                out.push(Plan {
                    keep,
                    remove,
                    pos,
                    cost,
                    error,
                    ..*p
                });
            }
        }
        out.sort_by(|x, y| x.cost.total_cmp(&y.cost));
        out
    }

    /// Plan `p` (one of [`other_positions`](Self::other_positions)) with its error (the
    /// distance criterion's is set already).
    pub(super) fn with_error(&self, p: Plan) -> Plan {
        if self.distance_priced() {
            return p;
        }
        Plan {
            error: self.quadric_error(p.keep, p.remove, p.pos),
            ..p
        }
    }

    /// Whether edge (a, b) may collapse under the constraints (not across a frozen seam, nor
    /// joining two constrained lines or pinching the boundary, nor between two locked
    /// vertices), and if so which of its ends must stay where it is under edge collapse: a
    /// locked end, a constrained end whose partner is not, and the line's next vertex where an
    /// open line's end goes onto it (the line shortens along itself; a locked end stays, and
    /// the next vertex may go onto it; remeshing locks every end).
    fn fixed_ends(&self, a: u32, b: u32) -> Option<(bool, bool)> {
        let (ai, bi) = (a as usize, b as usize);
        if self.v[ai].frozen || self.v[bi].frozen {
            return None;
        }
        let (ca, cb) = (self.v[ai].constrained, self.v[bi].constrained);
        // Both ends of a line are constrained (a collapse carries a line only to a kept end
        // that is), so most edges spare the set its hashing.
        let line = ca && cb && self.lines.contains(&key(a, b));
        if ca && cb && !line {
            return None;
        }
        if self.v[ai].locked && self.v[bi].locked {
            return None;
        }
        let end = |v: usize| self.line_count[v] == 1 && !self.v[v].locked;
        Some((
            self.v[ai].locked || (ca && !cb) || (line && end(bi) && !end(ai)),
            self.v[bi].locked || (cb && !ca) || (line && end(ai) && !end(bi)),
        ))
    }

    /// Which half-edge collapses of edge (a, b) the constraints allow: b onto a (a stays), and
    /// a onto b. A locked vertex never goes, nor does a constrained one onto a free one.
    fn half_edge_directions(&self, a: u32, b: u32) -> [bool; 2] {
        let (va, vb) = (&self.v[a as usize], &self.v[b as usize]);
        let (ca, cb) = (va.constrained, vb.constrained);
        [!vb.locked && (!cb || ca), !va.locked && (!ca || cb)]
    }

    /// Whether collapses are priced by their distance from the input (outside remeshing,
    /// which prices by length).
    pub(super) fn distance_priced(&self) -> bool {
        self.o.criterion == Criterion::Distance && self.lengths.is_none()
    }

    /// Most edges, most of the run: two free ends under plain quadric pricing. The best
    /// position and its cost, as `general_plan` finds them (the quadric's least point,
    /// or the cheapest of the ends and the midpoint where it has none) with fewer tests on the
    /// way; None where `general_plan` must decide.
    fn plain_plan(&self, a: u32, b: u32) -> Option<([f64; 3], f64)> {
        let (va, vb) = (&self.v[a as usize], &self.v[b as usize]);
        if !self.plainly_priced(va, vb) {
            return None;
        }
        let q = va.q.add(&vb.q);
        let d = sub(va.pos, vb.pos);
        let tie = TIE_BREAK * dot(d, d);
        match q.minimiser() {
            Some(p) => Some((p, q.eval_at_minimiser(p) + tie)),
            None => Some(cheapest_on_edge(&q, va.pos, vb.pos, tie)),
        }
    }

    /// The best collapse of edge (a, b) where `plain_plan` does not decide, its error set only
    /// under the distance criterion (`plan` sets the quadric one).
    fn general_plan(&self, a: u32, b: u32) -> Option<Plan> {
        let (ai, bi) = (a as usize, b as usize);
        let (fixed_a, fixed_b) = self.fixed_ends(a, b)?;
        let q = self.v[ai].q.add(&self.v[bi].q);
        let mut best: Option<Plan> = None;
        let (pa, pb) = (self.v[ai].pos, self.v[bi].pos);
        if let Some((shortest, _)) = self.lengths {
            let d = sub(pa, pb);
            let len2 = dot(d, d);
            if len2 >= shortest * shortest {
                return None;
            }
            let (keep, remove, pos) = match (fixed_a, fixed_b) {
                (true, true) => return None,
                (true, false) => (a, b, pa),
                (false, true) => (b, a, pb),
                (false, false) => {
                    // The midpoint, unless an end lies nearer the planes around the edge: at
                    // a thin part's tip the midpoint cuts the tip off, and projecting it back
                    // onto the input does not bring the tip back (remeshed at its mean edge
                    // length, cheburashka's finger tips ended 2.0 % of the diagonal from the
                    // result with midpoints only, 1.45 % with this choice).
                    let m = midpoint(pa, pb);
                    let [cm, ca, cb] = [m, pa, pb].map(|p| q.eval(p));
                    if ca < cm && ca <= cb {
                        (a, b, pa)
                    } else if cb < cm {
                        (b, a, pb)
                    } else {
                        (a, b, m)
                    }
                }
            };
            return Some(Plan {
                keep,
                remove,
                pos,
                cost: len2,
                error: 0.0,
                closes: None,
            });
        }
        // Where quadrics tie (flat or uniformly curved regions), shorter edges go first: without
        // this, one vertex would swallow its whole flat neighbourhood in index order, growing a
        // fan of slivers whose checks cost its valence squared.
        let d = sub(pa, pb);
        let tie = TIE_BREAK * dot(d, d);
        let mut consider = |keep: u32, remove: u32, p: [f64; 3]| {
            let cost = q.eval(p) + tie;
            if best.is_none_or(|b| cost < b.cost) {
                best = Some(Plan {
                    keep,
                    remove,
                    pos: p,
                    cost,
                    // Set below, for the chosen point only.
                    error: 0.0,
                    closes: None,
                });
            }
        };
        match self.o.operator {
            Operator::HalfEdgeCollapse => {
                let [onto_a, onto_b] = self.half_edge_directions(a, b);
                if onto_a {
                    consider(a, b, pa);
                }
                if onto_b {
                    consider(b, a, pb);
                }
            }
            // Vertex removal runs elsewhere (super::removal); here it never comes.
            Operator::EdgeCollapse | Operator::VertexRemoval => {
                if fixed_a && fixed_b {
                    return None;
                }
                if fixed_a {
                    consider(a, b, pa);
                } else if fixed_b {
                    consider(b, a, pb);
                } else if let Some(p) = q.minimiser() {
                    // The quadric's least value: no point on the edge prices lower.
                    consider(a, b, p);
                } else {
                    consider(a, b, cheapest_on_edge(&q, pa, pb, tie).0);
                }
            }
        }
        if self.distance_priced() {
            if let Some(p) = best.as_mut() {
                let d = self.distance_after(p.keep, p.remove, p.pos);
                p.cost = d * d + tie;
                p.error = d;
            }
        }
        best
    }

    /// The largest distance from input vertices to the triangles around the vertex that
    /// gathered them, after `r` merges into `k` at `pos`. Every vertex's fan is checked whose
    /// triangles the collapse changes (the merged vertex's and its neighbours'), which keeps
    /// the invariant that each input vertex lies within the bound of its gatherer's fan.
    fn distance_after(&self, k: u32, r: u32, pos: [f64; 3]) -> f64 {
        let moved = |t: u32| self.moved_by(t, k, r, pos);
        let dies = |t: u32| self.dies_by(t, k, r);
        // The largest over `points` of the squared distance to the nearest triangle of the
        // fans of `owners` as they would lie, or `worst` if larger. A point no farther than the
        // largest so far from some triangle cannot raise it, so it is left at the first such
        // triangle, and first of all at its nearest before the collapse (where that one stays,
        // at the distance known): most points go at once. The fans' triangles are gathered
        // into `fan` for the first point that needs them, unless it holds them already (for
        // most neighbours, no point does). The result is the full search's, bit for bit.
        let worst_of = |mut worst: f64, points: &[u32], owners: &[u32], fan: &mut Fans| -> f64 {
            'points: for &q in points {
                let p = self.input_pos[q as usize];
                let (h, dh) = self.nearest[q as usize];
                let first = if h == u32::MAX {
                    f64::INFINITY
                } else if !(has(self.tris[h as usize], k) | has(self.tris[h as usize], r)) {
                    dh
                } else if dies(h) {
                    f64::INFINITY
                } else {
                    squared_distance(p, moved(h))
                };
                if first <= worst {
                    continue;
                }
                if fan.is_empty() {
                    for &x in owners {
                        let live = self.vt[x as usize].iter().filter(|&&t| !dies(t));
                        fan.extend(live.map(|&t| moved(t)));
                    }
                }
                let mut nearest = f64::INFINITY;
                for &t in fan.iter() {
                    let d2 = squared_distance(p, t);
                    if d2 <= worst {
                        continue 'points;
                    }
                    nearest = nearest.min(d2);
                }
                worst = worst.max(nearest);
            }
            worst
        };
        // The two ends' points share one gathering of the merged fan.
        let mut fan = Fans::new();
        let mut worst = worst_of(0.0, &self.absorbed[k as usize], &[k, r], &mut fan);
        worst = worst_of(worst, &self.absorbed[r as usize], &[k, r], &mut fan);
        let mut ring = self.neighbours(k);
        ring.extend(self.neighbours(r));
        ring.sort_unstable();
        ring.dedup();
        for x in ring {
            if x == k || x == r {
                continue;
            }
            fan.clear();
            worst = worst_of(worst, &self.absorbed[x as usize], &[x], &mut fan);
        }
        #[cfg(test)]
        assert_eq!(worst.to_bits(), self.searched_distance(k, r, pos).to_bits());
        if worst.is_finite() {
            worst.sqrt()
        } else {
            f64::INFINITY
        }
    }

    /// Triangle `t`'s corners once edge (k, r) has merged at `pos`.
    #[inline]
    fn moved_by(&self, t: u32, k: u32, r: u32, pos: [f64; 3]) -> [[f64; 3]; 3] {
        let at = |v: u32| {
            if v == k || v == r {
                pos
            } else {
                self.v[v as usize].pos
            }
        };
        let [a, b, c] = self.tris[t as usize];
        [at(a), at(b), at(c)]
    }

    /// Whether triangle `t` dies with the collapse of edge (k, r): it holds both ends.
    #[inline]
    fn dies_by(&self, t: u32, k: u32, r: u32) -> bool {
        let tri = self.tris[t as usize];
        has(tri, k) & has(tri, r)
    }

    /// [`distance_after`](Self::distance_after)'s squared distance by the full search, every
    /// point against every triangle of its gatherer's fan.
    #[cfg(test)]
    fn searched_distance(&self, k: u32, r: u32, pos: [f64; 3]) -> f64 {
        let tri_at = |t: u32| self.moved_by(t, k, r, pos);
        let live = |x: u32| {
            self.vt[x as usize]
                .iter()
                .copied()
                .filter(move |&t| !self.dies_by(t, k, r))
        };
        let farthest = |points: &[u32], fan: &[u32]| {
            points
                .iter()
                .map(|&q| {
                    let p = self.input_pos[q as usize];
                    fan.iter()
                        .map(|&t| squared_distance(p, tri_at(t)))
                        .fold(f64::INFINITY, f64::min)
                })
                .fold(0.0, f64::max)
        };
        let merged: Vec<u32> = live(k).chain(live(r)).collect();
        let mut worst = farthest(&self.absorbed[k as usize], &merged)
            .max(farthest(&self.absorbed[r as usize], &merged));
        for x in self.neighbours(k).into_iter().chain(self.neighbours(r)) {
            if x != k && x != r {
                let fan: Vec<u32> = live(x).collect();
                worst = worst.max(farthest(&self.absorbed[x as usize], &fan));
            }
        }
        worst
    }

    /// Finds again, after a collapse kept `k`, the nearest triangle of each input vertex whose
    /// nearest moved or died: those gathered into `k` (all of whose triangles moved) or into a
    /// neighbour of it (those of whose triangles that held `k` moved).
    pub(super) fn renew_nearest(&mut self, k: u32) {
        let mut around = self.neighbours(k);
        around.push(k);
        for x in around {
            let fan = &self.vt[x as usize];
            for &q in &self.absorbed[x as usize] {
                let (h, _) = self.nearest[q as usize];
                if x != k
                    && h != u32::MAX
                    && self.alive[h as usize]
                    && !has(self.tris[h as usize], k)
                {
                    continue;
                }
                let p = self.input_pos[q as usize];
                let mut best = (u32::MAX, f64::INFINITY);
                for &t in fan.iter() {
                    let d2 =
                        squared_distance(p, self.tris[t as usize].map(|v| self.v[v as usize].pos));
                    if d2 < best.1 || best.0 == u32::MAX {
                        best = (t, d2);
                    }
                }
                self.nearest[q as usize] = best;
            }
        }
    }
}
