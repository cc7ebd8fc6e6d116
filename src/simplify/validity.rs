//! The checks a collapse must pass: the link condition (the two ends share exactly the neighbours
//! opposite the edge, and no edge between those two bounds a triangle with each end, so the graph
//! stays simple and manifold), no triangle whose normal turns by more than the bound or that
//! becomes degenerate (in 3D: whose normal is lost in the rounding of its cross product, so that no
//! test could tell where it faces; in 2D, by exact orientation tests), none facing against the
//! input (the input triangle whose slot it holds, or the input's normals gathered at its corners),
//! no two neighbours around the merged vertex folding sharper than 100 degrees where they did not
//! before, no boundary loop shrinking to a triangle, and the constraints: boundary and feature
//! vertices stay on their lines (or never move when locked), two constrained vertices are joined
//! only along a constrained edge, corners and the caller's locked vertices never move, and an open
//! feature line's ends move only along it (so that it may shorten, and a short one vanish); the
//! pricing keeps those of the constraints that decide which end may move, by offering no collapse
//! that breaks them. Genus and boundary loops are therefore kept, but for one exception the caller
//! asks for (`close_holes`): a hole whose boundary has shrunk to three edges may close, its two
//! other sides joined into one interior edge.

use super::collapse::{State, corner_of, has, key};
use super::prefetch::prefetch;
use super::pricing::Plan;
use crate::geom::predicates::orient2d;
use crate::geom::vec3::{clear_of_angle, cross, dot, norm, sharper_than, smallest_angle_cos, sub};

/// The sharpest fold, degrees between the normals, at which two neighbouring triangles around
/// a merged vertex may come to meet, unless they met past it before. The normal-deviation
/// bound holds each triangle alone, so two neighbours may turn apart by twice it: the
/// rocker-arm at 10 % got a needle folded back at 124 degrees against its neighbour, facing
/// away from the input surface there. Above right-angled creases: fandisk's reach 92 degrees,
/// and at a 90-degree bound rounding on them turns collapses away (its Hausdorff error at 1 %
/// grows from 0.93 % to 2.45 % of the diagonal).
pub(super) const MAX_FOLD_DEG: f64 = 100.0;

/// The largest cosine of the normal-deviation bound at which a triangle that does not turn
/// passes its test for sure: the test then compares a normal's squared length with its length
/// times itself, which rounding may make a little smaller, so that at a bound within rounding
/// of 0 degrees (cosine 1) even an unmoved triangle may fail it.
const UNTURNED_PASSES_TO: f64 = 1.0 - 1e-12;

/// A triangle around the merged vertex, seen from it: its far edge (`from`, `to`) in the
/// triangle's order, and its normals before and after the collapse, with their lengths.
struct Turned {
    from: u32,
    to: u32,
    old: [f64; 3],
    new: [f64; 3],
    lo: f64,
    ln: f64,
}

/// The triangles around a merged vertex, as they turn.
type Ring = smallvec::SmallVec<[Turned; 16]>;

/// The refusals met by the positions of one collapse tried so far.
pub(super) type Refusals = smallvec::SmallVec<[Refusal; 4]>;

/// Why a collapse was refused: by the checks of its edge alone, which no other position of
/// it can pass; by an edge that would come out too long (remeshing); at a triangle, of the fan
/// of the edge's end `.0`, with its index `.1`; or by the fold between two neighbours.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Refusal {
    Edge,
    Length,
    Triangle(u32, u32),
    Fold,
}

/// Whether normal `n` has a positive component along the gathered orientation `g`.
pub(super) fn faces_along(n: [f64; 3], g: [f32; 3]) -> bool {
    let n = n.map(|c| c as f32);
    n[0] * g[0] + n[1] * g[1] + n[2] * g[2] > 0.0
}

impl State<'_> {
    /// Whether moving triangle `tri`'s first corner to `to` leaves its smallest angle under
    /// the shape guard's bound, and smaller than it was. Angles compared by their cosines,
    /// which fall as the angles grow; the triangle before is looked at only when the new one
    /// is under the bound.
    fn sharpens(&self, tri: [[f64; 3]; 3], to: [f64; 3]) -> bool {
        let moved = [to, tri[1], tri[2]];
        sharper_than(moved, self.cos_min_angle)
            && smallest_angle_cos(moved) > smallest_angle_cos(tri)
    }

    /// How many triangles hold both `a` and `b`, counted up to three.
    pub(super) fn shared_count(&self, a: u32, b: u32) -> usize {
        let mut n = 0;
        for &t in &self.vt[a as usize] {
            if has(self.tris[t as usize], b) {
                n += 1;
                if n == 3 {
                    break;
                }
            }
        }
        n
    }

    /// The vertices both `a` and `b` are joined to, counted with the per-vertex marks (no
    /// allocation: this runs for every candidate collapse).
    fn common_neighbours(&self, a: u32, b: u32) -> usize {
        let marks = &self.marks;
        // Two fresh epochs, both at most the newest, so that no later use mistakes a mark of
        // these for its own: one for a's neighbours, the next for those already counted.
        // Every corner is marked and tested; `a` and `b` are unmarked between the passes (no
        // epoch is 0), so that neither counts.
        let epoch = marks.fresh(2) - 1;
        // The corners' positions are asked for on the way: the fold checks read them next.
        for &t in &self.vt[a as usize] {
            for x in self.tris[t as usize] {
                marks.set(x, epoch);
                prefetch(&self.v[x as usize].pos);
            }
        }
        marks.set(a, 0);
        marks.set(b, 0);
        let mut common = 0;
        for &t in &self.vt[b as usize] {
            for x in self.tris[t as usize] {
                prefetch(&self.v[x as usize].pos);
                let m = marks.get(x);
                let hit = (m == epoch) as u32;
                marks.set(x, m + hit);
                common += hit as usize;
            }
        }
        common
    }

    /// Where holes may close and boundary edge (k, r), of the one triangle `shared`, is a side
    /// of a hole of three edges: the hole's third corner. The collapse then joins the hole's
    /// other two sides into one edge with a triangle on each side, so the surface stays
    /// manifold and only the boundary loop goes. No corner may be a pinch point: at a vertex of
    /// one fan its two boundary edges are of one surface and one loop, so the three sides are
    /// a whole loop of one surface; past a pinch point they may be of two surfaces touching
    /// there, which the collapse would join along the new edge.
    fn closing_hole(&self, k: u32, r: u32, shared: &[u32]) -> Option<u32> {
        let &[t] = shared else { return None };
        if !self.o.close_holes || self.pinched[k as usize] || self.pinched[r as usize] {
            return None;
        }
        let x = self.across(t, k, r);
        let around_k = self.neighbours(k);
        let w = self
            .neighbours(r)
            .into_iter()
            .find(|&y| y != k && y != r && y != x && around_k.contains(&y))?;
        (!self.pinched[w as usize] && self.shared_count(k, w) == 1 && self.shared_count(r, w) == 1)
            .then_some(w)
    }

    /// Whether collapse `p` keeps the mesh valid, and if not, why; where it closes a hole,
    /// the hole's third corner goes into `p.closes` for the collapse to take the hole's sides
    /// off the lines.
    pub(super) fn check(&self, p: &mut Plan) -> Result<(), Refusal> {
        if !self.edge_allows(p) {
            return Err(Refusal::Edge);
        }
        self.placing_allows(p)
    }

    /// [`check`](Self::check) for another position of a collapse whose edge passed (`p.closes`
    /// as its check found it), refused so far for `refused` (its positions'): the checks of the
    /// edge alone are not made again, and the triangles that failed are looked at first (a
    /// triangle that folds under one position of the merged vertex often folds under the
    /// others). A new refusal at a triangle joins them.
    pub(super) fn check_again(&self, p: &Plan, refused: &mut Refusals) -> bool {
        debug_assert!(!refused.contains(&Refusal::Edge));
        let gkr = self.gathered_by(p.keep, p.remove);
        for &r in refused.iter() {
            if let Refusal::Triangle(c, t) = r {
                let other = if c == p.keep { p.remove } else { p.keep };
                if !self.turned(c, other, t, p.pos, gkr, &mut Ring::new()) {
                    return false;
                }
            }
        }
        match self.placing_allows(p) {
            Ok(()) => true,
            Err(r) => {
                // A triangle refused before passed above, so this one is new.
                if matches!(r, Refusal::Triangle(..)) {
                    debug_assert!(!refused.contains(&r));
                    refused.push(r);
                }
                false
            }
        }
    }

    /// The checks of collapse `p` that do not depend on where the merged vertex goes: the link
    /// condition, the non-manifold edges, the boundary loops.
    fn edge_allows(&self, p: &mut Plan) -> bool {
        let (k, r) = (p.keep, p.remove);
        // The triangles of the edge: each of k's is written to the next slot, which advances
        // past those that hold r (a third would be a non-manifold edge: no collapse there).
        let mut held = [0u32; 3];
        let mut num_shared = 0;
        for &t in &self.vt[k as usize] {
            held[num_shared.min(2)] = t;
            num_shared += has(self.tris[t as usize], r) as usize;
        }
        if num_shared > 2 {
            return false;
        }
        let shared = &held[..num_shared];
        if shared.is_empty() {
            return false;
        }
        // The fans across the edge each lose a triangle when the collapse is made: asked for
        // now, their misses overlap the checks (read unasked, they were a fifth of the
        // collapse loop's time on the bunny).
        for &t in shared {
            prefetch(&self.vt[self.across(t, k, r) as usize]);
        }
        // Link condition: the common neighbours are exactly the vertices opposite the edge,
        // or, where holes may close, those and the third corner of a three-edge hole.
        let common = self.common_neighbours(k, r);
        if common != shared.len() {
            p.closes = if common == 2 {
                self.closing_hole(k, r, shared)
            } else {
                None
            };
            if p.closes.is_none() {
                return false;
            }
        }
        // And on edges: with triangles (k, w1, w2) and (r, w1, w2) both there, across the two
        // triangles of the edge, the collapse would make one triangle twice (a tetrahedron).
        if let &[s1, s2] = shared {
            let (w1, w2) = (self.across(s1, k, r), self.across(s2, k, r));
            let spans = |v: u32| {
                self.vt[v as usize].iter().any(|&t| {
                    let tri = self.tris[t as usize];
                    has(tri, w1) & has(tri, w2)
                })
            };
            if spans(k) && spans(r) {
                return false;
            }
        }
        // A dying triangle on a non-manifold edge would change how the sheets there join (no
        // collapse makes such an edge, so a mesh with twins has none).
        if !self.two_per_edge {
            for &t in shared {
                let tri = self.tris[t as usize];
                for i in 0..3 {
                    let (a, b) = (tri[i], tri[(i + 1) % 3]);
                    if key(a, b) != key(k, r) && self.shared_count(a, b) > 2 {
                        return false;
                    }
                }
            }
        }
        // A boundary loop of three edges would vanish.
        if shared.len() == 1 {
            let w = self.across(shared[0], k, r);
            if self.shared_count(k, w) == 1 && self.shared_count(r, w) == 1 {
                return false;
            }
        }
        true
    }

    /// The checks of collapse `p` that depend on where the merged vertex goes: remeshing's
    /// length bound, each triangle that stays (see [`turned`](Self::turned)), then the folds
    /// between neighbours.
    fn placing_allows(&self, p: &Plan) -> Result<(), Refusal> {
        let (k, r) = (p.keep, p.remove);
        // Remeshing: no edge may come out longer than the bound.
        if let Some((_, longest)) = self.lengths {
            for x in self.neighbours(k).into_iter().chain(self.neighbours(r)) {
                if x != k && x != r {
                    let d = sub(self.v[x as usize].pos, p.pos);
                    if dot(d, d) > longest * longest {
                        return Err(Refusal::Length);
                    }
                }
            }
        }
        let mut ring = Ring::new();
        let gkr = self.gathered_by(k, r);
        // The end that moves farther first: its triangles turn the most, and a refusal found
        // sooner checks fewer triangles (fandisk to 1 %: 41 % fewer triangles checked in the
        // collapses refused). Only which triangle refuses first changes, and the ring's order:
        // the fold test finds each triangle's follower by its vertices, wherever it sits (on a
        // consistently oriented surface there is one).
        let (dk, dr) = (
            sub(self.v[k as usize].pos, p.pos),
            sub(self.v[r as usize].pos, p.pos),
        );
        let r_first = dot(dr, dr) > dot(dk, dk);
        let ends = if r_first {
            [(r, k), (k, r)]
        } else {
            [(k, r), (r, k)]
        };
        // The end checked second, the nearer, may be where the merged vertex goes: then its
        // triangles do not move (a third of fandisk's checks to 1 %, where flat regions price
        // most edges at an end). Each kind of check walks that fan in a loop of its own: one
        // loop asking which at each triangle, or one walk taking the check as a closure, cost
        // the rocker-arm and the bunny 0.15-0.3 % more instructions.
        let second_unmoved = !self.planar
            && self.cos_dev <= UNTURNED_PASSES_TO
            && (if r_first { dk } else { dr }) == [0.0; 3];
        let [(c, other), (c2, other2)] = ends;
        for &t in &self.vt[c as usize] {
            if !self.turned(c, other, t, p.pos, gkr, &mut ring) {
                return Err(Refusal::Triangle(c, t));
            }
        }
        if second_unmoved {
            for &t in &self.vt[c2 as usize] {
                if !self.unmoved(c2, other2, t, gkr, &mut ring) {
                    return Err(Refusal::Triangle(c2, t));
                }
            }
        } else {
            for &t in &self.vt[c2 as usize] {
                if !self.turned(c2, other2, t, p.pos, gkr, &mut ring) {
                    return Err(Refusal::Triangle(c2, t));
                }
            }
        }
        if self.folds(&ring) {
            return Err(Refusal::Fold);
        }
        Ok(())
    }

    /// Whether normal `n` of a triangle of the merged vertex (which gathers `gkr`) and corners
    /// `x`, `y` faces along the orientation gathered at its corners.
    #[inline(always)]
    fn faces_gathered(&self, n: [f64; 3], gkr: [f32; 3], x: u32, y: u32) -> bool {
        let (gx, gy) = (self.v[x as usize].gathered, self.v[y as usize].gathered);
        faces_along(n, [0, 1, 2].map(|i| gkr[i] + gx[i] + gy[i]))
    }

    /// Triangle `t` of `c`'s fan seen from `c`: its far edge's corners (x, y) in the
    /// triangle's order; None where it holds `other` (and dies when the edge (c, other)
    /// collapses).
    #[inline(always)]
    fn far_edge(&self, c: u32, other: u32, t: u32) -> Option<(u32, u32)> {
        let tri = self.tris[t as usize];
        // Every triangle of c's fan holds c.
        if has(tri, other) {
            return None;
        }
        let i = corner_of(tri, c);
        Some((tri[(i + 1) % 3], tri[(i + 2) % 3]))
    }

    /// Whether triangle `t` of `c`'s fan may have `c` moved to `pos`, where `other` is the
    /// edge's other end and `gkr` the orientation the merged vertex gathers: refused on a
    /// fold-over, a degeneracy, a turn against the input or a lost shape; in 3D, how it turns
    /// goes on `ring`. Its other two corners stay; it dies if it holds `other` (and passes).
    #[inline(always)]
    fn turned(
        &self,
        c: u32,
        other: u32,
        t: u32,
        pos: [f64; 3],
        gkr: [f32; 3],
        ring: &mut Ring,
    ) -> bool {
        let Some((x, y)) = self.far_edge(c, other, t) else {
            return true;
        };
        let [pc, px, py] = [c, x, y].map(|v| self.v[v as usize].pos);
        if self.planar {
            let flat = |p: [f64; 3]| [p[0], p[1]];
            let before = orient2d(flat(pc), flat(px), flat(py));
            let now = orient2d(flat(pos), flat(px), flat(py));
            // A degenerate input triangle has no side to keep: its corners stay.
            if before == 0.0 || now == 0.0 || (now > 0.0) != (before > 0.0) {
                return false;
            }
            return !(self.o.min_angle_deg > 0.0 && self.sharpens([pc, px, py], pos));
        }
        let old = cross(sub(px, pc), sub(py, pc));
        let (u, v) = (sub(px, pos), sub(py, pos));
        let new = cross(u, v);
        let (nn, uu, vv) = (dot(new, new), dot(u, u), dot(v, v));
        let (ln, lo) = (nn.sqrt(), norm(old));
        // A new normal within rounding of zero has no direction to check: the triangle is
        // degenerate as far as these tests can tell.
        if ln.is_nan()
            || !crate::geom::vec3::apart_squared(nn, uu, vv)
            || dot(new, old) <= self.cos_dev * ln * lo
        {
            return false;
        }
        // Small turns add up: never past a right angle from the input either.
        if dot(new, self.input_normal[t as usize].map(f64::from)) <= 0.0 {
            return false;
        }
        // Nor against the input where it comes to lie, which at a hundredth of the input may
        // be far from its slot's triangle: the orientations gathered at its corners (on the
        // bunny with creases held, to a hundredth, two faces instead of three face the back of
        // the input triangle nearest them).
        if !self.faces_gathered(new, gkr, x, y) {
            return false;
        }
        // Most triangles are clear of the shape guard's bound by their area.
        if self.o.min_angle_deg > 0.0 {
            let w = sub(py, px);
            let longest = uu.max(vv).max(dot(w, w));
            if !clear_of_angle(ln, longest, self.sin_min_angle) && self.sharpens([pc, px, py], pos)
            {
                return false;
            }
        }
        ring.push(Turned {
            from: x,
            to: y,
            old,
            new,
            lo,
            ln,
        });
        true
    }

    /// [`turned`](Self::turned) for a triangle of the fan of an end `c` that the merged vertex
    /// does not move from, in 3D. The triangle keeps its shape and normal: it passed each test
    /// of them when it last changed (a collapse checks every triangle it moves), and an input
    /// triangle faces along its own input normal; a turn of none passes the deviation bound
    /// (see [`UNTURNED_PASSES_TO`]), and the shape guard finds the triangle no sharper than
    /// itself. Left are whether it is degenerate (an input triangle may be, never checked) and
    /// the test of the orientation the merged vertex gathers, which the collapse changes; the
    /// ring gets it unturned.
    #[inline(always)]
    fn unmoved(&self, c: u32, other: u32, t: u32, gkr: [f32; 3], ring: &mut Ring) -> bool {
        let Some((x, y)) = self.far_edge(c, other, t) else {
            return true;
        };
        let [pc, px, py] = [c, x, y].map(|v| self.v[v as usize].pos);
        let (u, v) = (sub(px, pc), sub(py, pc));
        let n = cross(u, v);
        let nn = dot(n, n);
        // False for a NaN normal too.
        let passes = crate::geom::vec3::apart_squared(nn, dot(u, u), dot(v, v))
            && self.faces_gathered(n, gkr, x, y);
        debug_assert_eq!(
            passes,
            self.turned(c, other, t, pc, gkr, &mut Ring::new()),
            "triangle {t} as it stands"
        );
        if passes {
            let l = nn.sqrt();
            ring.push(Turned {
                from: x,
                to: y,
                old: n,
                new: n,
                lo: l,
                ln: l,
            });
        }
        passes
    }

    /// Whether two neighbours around the merged vertex fold sharper than [`MAX_FOLD_DEG`]
    /// where they did not before. The triangle whose far edge starts where another's ends
    /// follows it round (where the surface is consistently oriented, the only pairs whose
    /// normals compare). A pair that was not adjacent (one from each end, meeting where a
    /// triangle of the edge died) is judged by its old normals all the same.
    fn folds(&self, ring: &[Turned]) -> bool {
        ring.iter().any(|a| {
            // The first triangle that follows, by a scan of the whole ring without a branch on
            // each: a search that stops where it finds mispredicts its exit at every triangle
            // (callgrind's branch simulation: fandisk to 1 %, 547 000 mispredictions in all
            // before, 482 000 after, for 2 % more instructions; the rocker-arm 648 000 and
            // 562 000).
            let mut next = None;
            for b in ring.iter().rev() {
                next = if b.from == a.to { Some(b) } else { next };
            }
            next.is_some_and(|b| {
                dot(a.new, b.new) < self.cos_fold * a.ln * b.ln
                    && dot(a.old, b.old) >= self.cos_fold * a.lo * b.lo
            })
        })
    }
}

/// Whether every live triangle that a collapse moved faces along the orientation gathered at
/// its corners, as each collapse checked it (up to the rounding of the sums' order): a
/// triangle is checked whenever one of its corners merges.
pub(super) fn faces_along_gathered(s: &State) -> bool {
    (0..s.tris.len()).all(|t| {
        let tri = s.tris[t];
        if !s.alive[t] || tri.iter().all(|&v| s.changed_at[v as usize] == 0) {
            return true;
        }
        // The normal from the corner where it is least rounded (the checks took it from the
        // merged vertex, where it was well above its rounding).
        let [a, b, c] = tri.map(|v| s.v[v as usize].pos);
        let n = [(a, b, c), (b, c, a), (c, a, b)]
            .map(|(p, q, r)| {
                let (u, v) = (sub(q, p), sub(r, p));
                let n = cross(u, v);
                (dot(n, n) / (dot(u, u) * dot(v, v)), n)
            })
            .into_iter()
            .max_by(|x, y| x.0.total_cmp(&y.0))
            .map_or([0.0; 3], |(_, n)| n)
            .map(|x| x as f32);
        let gs = tri.map(|v| s.v[v as usize].gathered);
        let g = [0, 1, 2].map(|i| gs[0][i] + gs[1][i] + gs[2][i]);
        let d = n[0] * g[0] + n[1] * g[1] + n[2] * g[2];
        // The sum's rounding is relative to its terms, not to itself: where the corners'
        // orientations cancel (a sheet covered twice, once each way), the sum is rounding
        // alone, and its sign follows the order of the terms.
        let length = |v: [f32; 3]| v.iter().map(|x| x * x).sum::<f32>().sqrt();
        d >= -1e-5 * length(n) * gs.iter().map(|&v| length(v)).sum::<f32>()
    })
}
