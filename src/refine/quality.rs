//! Quality refinement of a constrained Delaunay triangulation (Ruppert's algorithm, with
//! Shewchuk's precedence of encroached segments and concentric-shell splitting): every triangle
//! of the domain reaches a minimum angle and a maximum area, unless it sits in a small input
//! angle that no point can fix, or the point budget runs out; both are reported.

use super::cdt::{
    Builder, Built, Cdt, CdtOptions, build, domain_labels, finish, key, region_max_area,
};
use super::pslg::Pslg;
use crate::delaunay::triangulation::{Location, next, prev};
use crate::error::{Error, Result};
use crate::geom::constructions::{angle_at, circumcentre};
use crate::geom::predicates::orient2d;
use crate::geom::vec3::shortest_first;
use crate::mesh::{MAX_COUNT, NONE};

/// The most smoothing passes the C API and the command line accept
/// ([`QualityOptions::smoothing_passes`]).
pub const MAX_SMOOTHING_PASSES: u32 = 100;

/// What to refine to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QualityOptions {
    /// Smallest angle allowed, degrees (0: none). Ruppert's algorithm provably ends up to about
    /// 20.7 degrees for input angles of 60 degrees or more; in practice it goes to 33 or so.
    pub min_angle_deg: f64,
    /// Largest triangle area allowed everywhere (0: none); region seeds add their own.
    pub max_area: f64,
    /// How many points refinement may add (`None`: no limit).
    pub max_steiner: Option<usize>,
    /// Conforming Delaunay: split segments until none has a vertex in its diametral circle, so
    /// that the whole mesh is Delaunay, not only constrained Delaunay.
    pub conforming: bool,
    /// Add no point on boundary segments (those with the domain on one side only): their
    /// encroachment is tolerated, and a triangle whose new point would need such a split is
    /// left, counted among the bad ones (Triangle's `-Y`).
    pub no_boundary_steiner: bool,
    /// Frontal point placement (Rebay's frontal Delaunay idea): a bad triangle next to a good
    /// one (or to a segment) gets its new point on the bisector of that shared edge, where it
    /// makes a near-equilateral triangle of the local size on it, never past the triangle's
    /// circumcentre; triangles with no such edge get the usual off-centre. The mesh grows
    /// inward from the boundary in rows of well-shaped triangles. Above a 30-degree bound
    /// only triangles too big and not skinny get frontal points.
    pub frontal: bool,
    /// Passes of smoothing of the added interior points once the bounds are met (0: none):
    /// each point moves to the mean of its neighbours (Laplacian) when that inverts nothing,
    /// makes no triangle bad, encroaches no segment, raises the mean smallest angle of its
    /// triangles and keeps their smallest angle at least the lesser of its old value and the
    /// bound; Lawson flips then restore the constrained Delaunay property.
    pub smoothing_passes: u32,
}

impl Default for QualityOptions {
    /// No bound, no budget, no conforming, Steiner points allowed everywhere.
    fn default() -> Self {
        QualityOptions {
            min_angle_deg: 0.0,
            max_area: 0.0,
            max_steiner: None,
            conforming: false,
            no_boundary_steiner: false,
            frontal: false,
            smoothing_passes: 0,
        }
    }
}

/// Why refinement stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// Every triangle meets the bounds, but those in small input angles (counted apart).
    Complete,
    /// The point budget ran out.
    Budget,
}

/// A refined triangulation.
#[derive(Debug, Clone)]
pub struct Refined {
    /// The mesh and what comes with it.
    pub cdt: Cdt,
    /// Points added by refinement (beyond those where segments cross).
    pub num_added: usize,
    /// Why it stopped.
    pub outcome: Outcome,
    /// Domain triangles still below the angle bound or above the area bound.
    pub num_bad: usize,
    /// Of those, triangles in small input angles: their smallest angle lies between two
    /// segments meeting at an input point, or their shortest edge joins points on two such
    /// segments at equal distance from it, or it is below the size floor (the input's shortest
    /// edge over 64) that keeps refinement finite; refinement leaves them.
    pub num_small_input_angle: usize,
}

/// The segment index recorded for hull edges that bound a convex-hull domain.
pub const HULL_EDGE: u32 = u32::MAX;

struct Refiner<'a> {
    /// The edge length wanted at a point; triangles with more area than the equilateral one
    /// of that edge are refined.
    size: Option<&'a dyn Fn([f64; 2]) -> f64>,
    b: Builder,
    label: Vec<i32>,
    pslg: &'a Pslg,
    min_angle: f64,
    /// The squared cosine of `min_angle`.
    cos2_min: f64,
    max_area: f64,
    /// Input points where two or more segments meet.
    junction: Vec<bool>,
    /// For each point added on a segment, the input segment; `NONE` for other points.
    on_segment: Vec<u32>,
    /// Per vertex: whether it lies on a segment (or a constrained hull edge), so that its
    /// edges may be constrained; see [`Self::on_segments`].
    segment_vertex: Vec<bool>,
    /// No triangle with a shorter edge is split and no shorter segment piece: the input's
    /// shortest edge over 64. It bounds how fine refinement can go, so it always ends.
    floor: f64,
    added: usize,
    no_boundary_steiner: bool,
    frontal: bool,
    /// Input points: vertices below this index never move.
    num_input: usize,
    /// The half-edges leaving the last inserted vertex.
    star: Vec<u32>,
}

impl Refiner<'_> {
    /// Whether the constrained edge of half-edge h may be split: not when it bounds the domain
    /// and boundary Steiner points are off.
    fn may_split(&self, h: u32) -> bool {
        if !self.no_boundary_steiner {
            return true;
        }
        let g = self.b.t.twin[h as usize];
        let inside = |t: u32| self.label[t as usize] >= 0;
        g != NONE && inside(h / 3) && inside(g / 3)
    }

    #[inline(always)]
    fn p(&self, v: u32) -> [f64; 2] {
        self.b.p(v)
    }

    /// The corners of three vertices (`array::map` does not inline here, and this is hot).
    /// Always inlined: called, it returns the corners through the stack in 8-byte stores
    /// that the caller's 16-byte loads cannot forward from, a stall per triangle tested.
    #[inline(always)]
    fn points(&self, [a, b, c]: [u32; 3]) -> [[f64; 2]; 3] {
        [self.p(a), self.p(b), self.p(c)]
    }

    /// The corners of triangle t.
    #[inline(always)]
    fn corners(&self, t: u32) -> [[f64; 2]; 3] {
        self.points(self.b.t.tris[t as usize])
    }

    /// Whether the edge of half-edge h may be constrained: both ends lie on segments. Checked
    /// before the map is asked, which most edges of a refined mesh spare it.
    #[inline]
    fn maybe_constrained(&self, h: u32) -> bool {
        self.on_segments(self.b.t.vert(h))
            && self.on_segments(self.b.t.vert(next(h)))
            && self.b.is_constrained(h)
    }

    /// Whether vertex v lies on a segment or a constrained hull edge (input point or split).
    #[inline]
    fn on_segments(&self, v: u32) -> bool {
        flag(&self.segment_vertex, v)
    }

    fn area_bound(&self, t: u32) -> f64 {
        let r = region_max_area(self.pslg, self.label[t as usize]);
        match (r > 0.0, self.max_area > 0.0) {
            (true, true) => r.min(self.max_area),
            (true, false) => r,
            (false, _) => self.max_area,
        }
    }

    /// The smallest angle of triangle t and the corner it is at.
    fn smallest(&self, t: u32) -> (f64, usize) {
        let [a, b, c] = self.corners(t);
        let angles = [angle_at(c, a, b), angle_at(a, b, c), angle_at(b, c, a)];
        let k = (0..3)
            .min_by(|&i, &j| angles[i].total_cmp(&angles[j]))
            .unwrap();
        (angles[k], k)
    }

    /// Whether triangle t's smallest angle is below the bound. The smallest angle A is opposite
    /// the shortest edge a, and A < bound exactly when cos A > cos bound; with the law of
    /// cosines and both sides squared (A is at most 60 degrees, so cos A > 0), no root and no
    /// arc tangent.
    fn skinny(&self, t: u32) -> bool {
        if self.min_angle <= 0.0 {
            return false;
        }
        let [p, q, r] = self.corners(t);
        let d2 = |u: [f64; 2], v: [f64; 2]| (u[0] - v[0]).powi(2) + (u[1] - v[1]).powi(2);
        let (a, b, c) = shortest_first(d2(q, r), d2(r, p), d2(p, q));
        let num = b + c - a;
        num > 0.0 && num * num > 4.0 * self.cos2_min * b * c
    }

    /// Whether frontal placement suits bad triangle t: always up to a 30-degree bound; above
    /// it only for triangles too big but not too skinny. Where two fronts of near-equilateral
    /// rows meet they leave triangles that a bound above 30 degrees finds skinny, and frontal
    /// points for those chase ever shorter front edges (measured on the shared graphs: two to
    /// ten times the triangles at 32 to 34 degrees, frontal for all or for those under 30
    /// degrees alike), while off-centres fix them with a few points.
    fn frontal_fits(&self, t: u32) -> bool {
        self.min_angle <= 30f64.to_radians() || !self.skinny(t)
    }

    fn area(&self, t: u32) -> f64 {
        let [a, b, c] = self.corners(t);
        orient2d(a, b, c) / 2.0
    }

    fn is_bad(&self, t: u32) -> bool {
        if self.label[t as usize] < 0 {
            return false;
        }
        let bound = self.area_bound(t);
        if self.skinny(t) || (bound > 0.0 && self.area(t) > bound) {
            return true;
        }
        self.size.is_some_and(|f| {
            let [a, b, c] = self.corners(t);
            let h = f([(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0]);
            h > 0.0 && self.area(t) > h * h * 3f64.sqrt() / 4.0
        })
    }

    /// A triangle whose smallest angle is between two segments at an input point.
    fn in_small_input_angle(&self, t: u32) -> bool {
        let junction = |v: u32| flag(&self.junction, v);
        if !self.b.t.tris[t as usize].into_iter().any(junction) {
            // No corner at a junction of segments (most triangles): no angle to measure.
            return false;
        }
        let (angle, k) = self.smallest(t);
        if angle >= self.min_angle {
            return false;
        }
        let tri = self.b.t.tris[t as usize];
        let (v, a, c) = (tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]);
        (v as usize) < self.junction.len()
            && self.junction[v as usize]
            && self.b.constrained.contains_key(&key(v, a))
            && self.b.constrained.contains_key(&key(v, c))
    }

    /// Shewchuk's terminator: a skinny triangle whose shortest edge joins points on two
    /// segments that meet at an input point, at about the same distance from it (the
    /// concentric shells put them there), lies in a small input angle: splitting it would only
    /// chase the angle down to the apex.
    fn in_shell_of_small_angle(&self, t: u32) -> bool {
        let tri = self.b.t.tris[t as usize];
        let on = |v: u32| self.on_segment.get(v as usize).is_some_and(|&s| s != NONE);
        if tri.into_iter().filter(|&v| on(v)).count() < 2 {
            // The shortest edge cannot join two points on segments.
            return false;
        }
        let len = |a: u32, b: u32| {
            let (p, q) = (self.p(a), self.p(b));
            (p[0] - q[0]).hypot(p[1] - q[1])
        };
        let k = (0..3)
            .min_by(|&i, &j| {
                len(tri[i], tri[(i + 1) % 3]).total_cmp(&len(tri[j], tri[(j + 1) % 3]))
            })
            .unwrap();
        let (u, w) = (tri[k], tri[(k + 1) % 3]);
        let seg = |v: u32| self.on_segment.get(v as usize).copied().unwrap_or(NONE);
        let (su, sw) = (seg(u), seg(w));
        if su == NONE || sw == NONE || su == sw || su == HULL_EDGE || sw == HULL_EDGE {
            return false;
        }
        let (a, b) = (
            self.pslg.segments[su as usize],
            self.pslg.segments[sw as usize],
        );
        let Some(apex) = a.iter().copied().find(|v| b.contains(v)) else {
            return false;
        };
        let (du, dw) = (len(u, apex), len(w, apex));
        // Only a small angle (under 60 degrees) traps refinement.
        let small = angle_at(self.p(u), self.p(apex), self.p(w)) < std::f64::consts::FRAC_PI_3;
        small && (du - dw).abs() <= 0.05 * du.max(dw)
    }

    fn shortest_edge_squared(&self, t: u32) -> f64 {
        let [a, b, c] = self.corners(t);
        let d2 = |p: [f64; 2], q: [f64; 2]| (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2);
        d2(a, b).min(d2(b, c)).min(d2(c, a))
    }

    /// Whether triangle t is lower than the size floor over its longest side: a sliver between
    /// two segments within rounding of one line (a segment and a hull edge some 1e-13 apart
    /// along a side 3.7 long took points until memory ran out), whose circumcentre only asks for
    /// the next split of one of them.
    fn below_floor(&self, t: u32) -> bool {
        let [a, b, c] = self.corners(t);
        let d2 = |p: [f64; 2], q: [f64; 2]| (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2);
        let longest = d2(a, b).max(d2(b, c)).max(d2(c, a)).sqrt();
        orient2d(a, b, c).abs() < self.floor * longest
    }

    /// A bad triangle that refinement leaves alone.
    fn unfixable(&self, t: u32) -> bool {
        self.shortest_edge_squared(t) < self.floor * self.floor
            || self.below_floor(t)
            || self.in_small_input_angle(t)
            || self.in_shell_of_small_angle(t)
    }

    /// Where a bad triangle's point goes: its circumcentre, or, when that is farther from the
    /// triangle's shortest edge than needed, Üngör's off-centre: the point on the edge's
    /// bisector that sees it under just over the angle bound, which makes the new triangle on
    /// that edge good at once and refines with fewer points.
    fn steiner_point(&self, a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> [f64; 2] {
        let centre = circumcentre(a, b, c);
        if self.min_angle <= 0.0 {
            return centre;
        }
        let d2 = |p: [f64; 2], q: [f64; 2]| (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2);
        let (p, q) = [(a, b), (b, c), (c, a)]
            .into_iter()
            .min_by(|x, y| d2(x.0, x.1).total_cmp(&d2(y.0, y.1)))
            .unwrap();
        let m = [(p[0] + q[0]) / 2.0, (p[1] + q[1]) / 2.0];
        let half = d2(p, q).sqrt() / 2.0;
        // Seen from this distance, the edge subtends the bound (a little more: 0.95).
        let reach = 0.95 * half / (self.min_angle / 2.0).tan();
        let (dx, dy) = (centre[0] - m[0], centre[1] - m[1]);
        let dist = dx.hypot(dy);
        if dist > reach && dist > 0.0 {
            [m[0] + dx * reach / dist, m[1] + dy * reach / dist]
        } else {
            centre
        }
    }

    /// The edge length wanted near p from the area bound of t's region, the global one and
    /// the sizing function (the equilateral triangle of that edge has the bound's area);
    /// `None` when nothing bounds the size there.
    fn local_size(&self, t: u32, p: [f64; 2]) -> Option<f64> {
        let area = self.area_bound(t);
        let from_area = (area > 0.0).then(|| (4.0 * area / 3f64.sqrt()).sqrt());
        let from_size = self
            .size
            .map(|f| f(p))
            .filter(|h| *h > 0.0 && h.is_finite());
        match (from_area, from_size) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }

    /// Frontal placement for bad triangle t: on the bisector of its shortest front edge (one
    /// shared with a good domain triangle, or constrained, or on the hull), at the apex of
    /// the near-equilateral triangle of the local size on that edge (no taller than the
    /// off-centre, which keeps the angle bound, and no farther than t's circumcentre, so the
    /// point lies in t's circumcircle and t goes). `None` when t has no front edge or its
    /// circumcentre is not on t's side of it.
    fn frontal_point(&self, t: u32) -> Option<[f64; 2]> {
        let mut best: Option<(f64, u32)> = None;
        for h in 3 * t..3 * t + 3 {
            let g = self.b.t.twin[h as usize];
            let front = g == NONE
                || self.maybe_constrained(h)
                || self.label[(g / 3) as usize] < 0
                || !self.is_bad(g / 3);
            if !front {
                continue;
            }
            let len = seg_len(self, h);
            if best.is_none_or(|(l, _)| len < l) {
                best = Some((len, h));
            }
        }
        let (e, h) = best?;
        let (a, b) = (self.p(self.b.t.vert(h)), self.p(self.b.t.vert(next(h))));
        let c = self.p(self.b.t.vert(prev(h)));
        let m = [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0];
        // The unit normal of a->b into t (t is counter-clockwise, so to the left).
        let n = [-(b[1] - a[1]) / e, (b[0] - a[0]) / e];
        let centre = circumcentre(a, b, c);
        let q = (centre[0] - m[0]) * n[0] + (centre[1] - m[1]) * n[1];
        if q.is_nan() || q <= 0.0 {
            return None;
        }
        let half = e / 2.0;
        // Nine tenths of the size asked for: a triangle of just the bound lands, by rounding
        // or by the size varying across it, above it as often as not and is split again
        // (measured: at 1.0 the mean smallest angle is 9 degrees lower, at 0.8 the count 10 %
        // higher). With no size asked for, a gentle growth of 1.2 per row (1.0 never ends on
        // fine boundaries; 1.5 and more lose most of the gain in quality).
        let size = self.local_size(t, m).map(|h| 0.9 * h).unwrap_or(1.2 * e);
        // The circle through a and b of the equilateral triangle of edge `size`, but no
        // smaller than the one on ab as diameter; its far point on the bisector.
        let rho = (size / 3f64.sqrt()).max(half);
        let mut d = rho + (rho * rho - half * half).max(0.0).sqrt();
        if self.min_angle > 0.0 {
            d = d.min(0.95 * half / (self.min_angle / 2.0).tan());
        }
        let d = d.min(q);
        Some([m[0] + d * n[0], m[1] + d * n[1]])
    }

    /// The smallest and the mean smallest angle (radians) of the triangles of a star.
    fn star_angles(&self, star: &[u32]) -> (f64, f64) {
        let (mut min, mut sum) = (f64::INFINITY, 0.0);
        for &h in star {
            let a = self.smallest(h / 3).0;
            min = min.min(a);
            sum += a;
        }
        (min, sum / star.len() as f64)
    }

    /// Smoothing passes over the interior points refinement added: each goes to the mean of
    /// its neighbours when the move is harmless and helps (see
    /// [`QualityOptions::smoothing_passes`]); then Lawson flips make the mesh constrained
    /// Delaunay again. Returns how many moves were made.
    fn smooth(&mut self, passes: u32) -> usize {
        let mut moved = 0;
        let mut touched: Vec<(u32, u32)> = Vec::new();
        let nv = self.b.t.pts.len() / 2;
        let mut star = Vec::new();
        for _ in 0..passes {
            let before = moved;
            for v in self.num_input as u32..nv as u32 {
                if self.on_segments(v) {
                    continue;
                }
                self.b.around_into(v, &mut star);
                if !self.smooth_vertex(v, &star) {
                    continue;
                }
                moved += 1;
                for &h in &star {
                    for e in [h, next(h)] {
                        touched.push((self.b.t.vert(e), self.b.t.vert(next(e))));
                    }
                }
            }
            if moved == before {
                break;
            }
        }
        self.b.restore_delaunay(touched);
        moved
    }

    /// Moves interior vertex v (its star given) to its neighbours' mean when that is harmless
    /// and helps; whether it moved.
    fn smooth_vertex(&mut self, v: u32, star: &[u32]) -> bool {
        // Interior of the domain only: a closed star of domain triangles.
        let closed = star
            .iter()
            .all(|&h| self.b.t.twin[prev(h) as usize] != NONE && self.label[(h / 3) as usize] >= 0);
        if !closed {
            return false;
        }
        let (mut lx, mut ly) = (0.0, 0.0);
        for &h in star {
            let w = self.p(self.b.t.vert(next(h)));
            lx += w[0];
            ly += w[1];
        }
        let target = [lx / star.len() as f64, ly / star.len() as f64];
        let old = self.p(v);
        if target == old {
            return false;
        }
        let (min_before, mean_before) = self.star_angles(star);
        let was_bad: Vec<bool> = star.iter().map(|&h| self.is_bad(h / 3)).collect();
        let set = |r: &mut Self, p: [f64; 2]| {
            r.b.t.pts[2 * v as usize] = p[0];
            r.b.t.pts[2 * v as usize + 1] = p[1];
        };
        set(self, target);
        let harmless = star.iter().zip(&was_bad).all(|(&h, &bad)| {
            let [a, b, c] = self.corners(h / 3);
            // The link edge opposite v, if constrained, must not be encroached.
            let e = next(h);
            orient2d(a, b, c) > 0.0
                && (bad || !self.is_bad(h / 3))
                && !(self.maybe_constrained(e) && self.encroached(e))
        });
        let helps = harmless && {
            let (min_after, mean_after) = self.star_angles(star);
            min_after >= min_before.min(self.min_angle) && mean_after > mean_before
        };
        if !helps {
            set(self, old);
        }
        helps
    }

    /// Whether the constrained edge of half-edge h has a vertex in its diametral circle
    /// (an apex of its triangles strictly inside), farther than the size floor from its line.
    /// Nearer, splitting does not end: two segments within rounding of one line, crossing
    /// once, encroached on each other's pieces all along, each split making the next, down to
    /// the floor (a jittered PSLG took points until memory ran out).
    fn encroached(&self, h: u32) -> bool {
        let (a, b) = (self.p(self.b.t.vert(h)), self.p(self.b.t.vert(next(h))));
        let inside = |q: [f64; 2]| {
            in_diametral_circle(q, a, b)
                && orient2d(a, b, q).abs() >= self.floor * (b[0] - a[0]).hypot(b[1] - a[1])
        };
        let g = self.b.t.twin[h as usize];
        inside(self.p(self.b.t.vert(prev(h))))
            || (g != NONE && inside(self.p(self.b.t.vert(prev(g)))))
    }

    /// Keeps the labels right for triangles made by an insertion at `at`: the kernel appends
    /// the new triangles, each split from the one at its location.
    fn label_new(&mut self, at: Location, before: usize, twin_before: u32) {
        let nt = self.b.t.tris.len();
        let parents: Vec<i32> = match at {
            Location::Inside(t) => vec![self.label[t as usize]; 2],
            Location::OnEdge(h) => {
                let mut v = vec![self.label[(h / 3) as usize]];
                if twin_before != NONE {
                    v.push(self.label[(twin_before / 3) as usize]);
                }
                v
            }
            _ => vec![-1; nt - before],
        };
        self.label.extend(parents.into_iter().take(nt - before));
    }

    /// Inserts a point; returns its vertex (its star is in `self.star`).
    fn insert(&mut self, q: [f64; 2], at: Location) -> u32 {
        let placed = self.place(q, at);
        self.settle(placed, at)
    }

    /// Inserts a point unless it lies in the diametral circle of a constrained edge it would
    /// see (one of its star's link edges: those of the cavity it opens); then nothing is left
    /// changed and those edges are returned.
    fn insert_unless_encroaching(
        &mut self,
        q: [f64; 2],
        at: Location,
    ) -> std::result::Result<u32, Vec<Piece>> {
        self.b.t.begin_undoable();
        let placed = self.place(q, at);
        let hit: Vec<Piece> = self
            .star
            .iter()
            .map(|&h| next(h))
            .filter(|&e| {
                // The geometry first: it rules out almost every edge without a map look-up.
                let (a, b) = (self.p(self.b.t.vert(e)), self.p(self.b.t.vert(next(e))));
                in_diametral_circle(q, a, b) && self.maybe_constrained(e)
            })
            .map(|e| pair(self.b.t.vert(e), self.b.t.vert(next(e))))
            .collect();
        if !hit.is_empty() {
            self.b.t.undo();
            self.b.t.pts.truncate(2 * placed.0 as usize);
            self.b.vt.truncate(placed.0 as usize);
            return Err(hit);
        }
        self.b.t.commit();
        Ok(self.settle(placed, at))
    }

    /// The kernel's part of an insertion: the point as a vertex, its star in `self.star`.
    /// Returns the vertex, the triangle count before and the twin of a split edge.
    fn place(&mut self, q: [f64; 2], at: Location) -> (u32, usize, u32) {
        let i = (self.b.t.pts.len() / 2) as u32;
        self.b.t.pts.extend_from_slice(&q);
        let before = self.b.t.tris.len();
        let twin_before = match at {
            Location::OnEdge(h) => self.b.t.twin[h as usize],
            _ => NONE,
        };
        let constrained = &self.b.constrained;
        let on = &self.segment_vertex;
        // Both ends on segments first: most links of a refined mesh spare the map.
        let on = |v: u32| flag(on, v);
        self.b.t.insert_at(i, at, |x, y| {
            on(x) && on(y) && constrained.contains_key(&key(x, y))
        });
        self.b
            .vt
            .push((before as u32).min(self.b.t.tris.len() as u32 - 1));
        let t = self.b.triangle_of(i);
        self.b.vt[i as usize] = t;
        let mut star = std::mem::take(&mut self.star);
        self.b.around_into(i, &mut star);
        self.star = star;
        (i, before, twin_before)
    }

    /// The refiner's part of an insertion: labels of the new triangles, remembered triangles.
    fn settle(&mut self, (i, before, twin_before): (u32, usize, u32), at: Location) -> u32 {
        self.label_new(at, before, twin_before);
        // Every triangle the insertion changed is in the new vertex's star, so pointing its
        // link vertices at star triangles keeps every remembered triangle valid, and
        // `triangle_of` never has to walk.
        for k in 0..self.star.len() {
            let t = self.star[k] / 3;
            for v in self.b.t.tris[t as usize] {
                self.b.vt[v as usize] = t;
            }
        }
        self.added += 1;
        i
    }

    /// Splits the constrained edge of half-edge h, at its midpoint or, next to a junction of
    /// segments, where a circle of power-of-two radius around the junction crosses it (so that
    /// splits near a small angle meet on concentric circles instead of chasing each other).
    /// None, and nothing changed, when the rounded point would turn a triangle over: an apex
    /// within rounding of the edge's line, where the point may land on its far side.
    fn split_segment(&mut self, h: u32) -> Option<u32> {
        let (a, b) = (self.b.t.vert(h), self.b.t.vert(next(h)));
        let (pa, pb) = (self.p(a), self.p(b));
        let len = (pb[0] - pa[0]).hypot(pb[1] - pa[1]);
        let is_junction = |v: u32| (v as usize) < self.junction.len() && self.junction[v as usize];
        let t = match (is_junction(a), is_junction(b)) {
            (true, false) => shell(len) / len,
            (false, true) => 1.0 - shell(len) / len,
            _ => 0.5,
        };
        let q = [pa[0] + t * (pb[0] - pa[0]), pa[1] + t * (pb[1] - pa[1])];
        // The split's triangles before any flip; the flips keep triangles counter-clockwise.
        let keeps_turn = |e: u32| {
            let (x, y, c) = (
                self.p(self.b.t.vert(e)),
                self.p(self.b.t.vert(next(e))),
                self.p(self.b.t.vert(prev(e))),
            );
            orient2d(x, q, c) > 0.0 && orient2d(q, y, c) > 0.0
        };
        let g = self.b.t.twin[h as usize];
        if !keeps_turn(h) || (g != NONE && !keeps_turn(g)) {
            return None;
        }
        let s = self
            .b
            .constrained
            .remove(&key(a, b))
            .expect("a constrained edge");
        let m = self.insert(q, Location::OnEdge(h));
        self.on_segment.resize(m as usize + 1, NONE);
        self.on_segment[m as usize] = s;
        self.segment_vertex.resize(m as usize + 1, false);
        self.segment_vertex[m as usize] = true;
        self.b.constrained.insert(key(a, m), s);
        self.b.constrained.insert(key(m, b), s);
        Some(m)
    }

    /// The first constrained edge crossed walking from inside triangle t to point c, or, when
    /// none is, the triangle where the walk ends: it holds c, so that locating c from there
    /// costs no second walk.
    fn blocking_segment(&self, t: u32, c: [f64; 2]) -> std::result::Result<u32, u32> {
        let [a, b, d] = self.corners(t);
        let start = [(a[0] + b[0] + d[0]) / 3.0, (a[1] + b[1] + d[1]) / 3.0];
        let (mut u, mut came) = (t, NONE);
        for _ in 0..self.b.t.tris.len() + 8 {
            let mut exit = NONE;
            for h in 3 * u..3 * u + 3 {
                if h == came {
                    continue;
                }
                let (p, q) = (self.p(self.b.t.vert(h)), self.p(self.b.t.vert(next(h))));
                // The walk leaves through the edge that separates the triangle from c and that
                // the line start->c crosses.
                if orient2d(p, q, c) < 0.0 && orient2d(start, c, p) * orient2d(start, c, q) <= 0.0 {
                    exit = h;
                    break;
                }
            }
            if exit == NONE {
                return Ok(u);
            }
            if self.maybe_constrained(exit) || self.b.t.twin[exit as usize] == NONE {
                return Err(exit);
            }
            came = self.b.t.twin[exit as usize];
            u = came / 3;
        }
        Ok(t)
    }
}

/// Bad triangles in Shewchuk's order: by the squared length of the shortest edge, smallest
/// first, in buckets half a power of two wide and first come first served within a bucket.
/// Small triangles first keeps the points refinement adds from landing in regions that later
/// splits would make finer anyway; it needs markedly fewer points at bounds above 30 degrees
/// than worst-angle-first or largest-first (measured in bench/run_mesh.sh), and a bucket queue
/// costs O(1) per operation.
struct BadQueue {
    /// Each entry: the triangle's slot and its vertices then, to tell whether it still is.
    buckets: Vec<std::collections::VecDeque<(u32, [u32; 3])>>,
    /// No bucket below this one holds anything.
    first: usize,
    len: usize,
}

impl Default for BadQueue {
    fn default() -> Self {
        BadQueue {
            buckets: (0..BUCKETS).map(|_| Default::default()).collect(),
            first: BUCKETS,
            len: 0,
        }
    }
}

/// Two buckets per binary exponent of a double, and one for zero and subnormals.
const BUCKETS: usize = 2 * 2048 + 1;

/// The bucket of a squared length: twice its binary exponent, plus one in the upper half
/// (mantissa at least sqrt 2) of its octave.
fn bucket(short2: f64) -> usize {
    let bits = short2.to_bits();
    let exponent = ((bits >> 52) & 0x7ff) as usize;
    if exponent == 0 {
        return 0;
    }
    let mantissa = f64::from_bits((bits & ((1u64 << 52) - 1)) | (1023u64 << 52));
    (2 * exponent - 1 + usize::from(mantissa >= std::f64::consts::SQRT_2)).min(BUCKETS - 1)
}

impl BadQueue {
    /// Queues triangle t. A triangle the kernel keeps keeps its slot, so a slot holding other
    /// vertices when popped means the triangle is gone.
    fn push(&mut self, r: &Refiner, t: u32) {
        let tri = r.b.t.tris[t as usize];
        let [a, b, c] = r.points(tri);
        let d2 = |p: [f64; 2], q: [f64; 2]| (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2);
        let k = bucket(d2(a, b).min(d2(b, c)).min(d2(c, a)));
        self.buckets[k].push_back((t, tri));
        self.first = self.first.min(k);
        self.len += 1;
    }

    fn pop(&mut self) -> Option<(u32, [u32; 3])> {
        while self.first < BUCKETS {
            if let Some(t) = self.buckets[self.first].pop_front() {
                self.len -= 1;
                return Some(t);
            }
            self.first += 1;
        }
        None
    }

    fn is_empty(&self) -> bool {
        self.len == 0
    }

    fn len(&self) -> usize {
        self.len
    }
}

/// A piece of a segment to check: its end vertices and, when known, one of its half-edges
/// (`NONE` otherwise; checked before it is trusted).
type Piece = (u32, u32, u32);

fn pair(a: u32, b: u32) -> Piece {
    (a.min(b), a.max(b), NONE)
}

fn piece(r: &Refiner, h: u32) -> Piece {
    let (a, b) = (r.b.t.vert(h), r.b.t.vert(next(h)));
    (a.min(b), a.max(b), h)
}

/// A half-edge of a piece that is still a constrained edge of the mesh.
fn find_piece(r: &Refiner, (a, c, h): Piece) -> Option<u32> {
    let ends = |h: u32| key(r.b.t.vert(h), r.b.t.vert(next(h)));
    if h != NONE && (h as usize) < r.b.t.twin.len() && ends(h) == (a, c) {
        return r.b.is_constrained(h).then_some(h);
    }
    if !r.b.constrained.contains_key(&(a, c)) {
        return None;
    }
    r.b.find_edge(a, c).or_else(|| r.b.find_edge(c, a))
}

/// A per-vertex flag, false past the end (vertices added since the flags were sized).
#[inline(always)]
fn flag(flags: &[bool], v: u32) -> bool {
    flags.get(v as usize).copied().unwrap_or(false)
}

/// Whether q lies strictly inside the circle with diameter ab (the angle aqb is obtuse).
#[inline(always)]
fn in_diametral_circle(q: [f64; 2], a: [f64; 2], b: [f64; 2]) -> bool {
    (q[0] - a[0]) * (q[0] - b[0]) + (q[1] - a[1]) * (q[1] - b[1]) < 0.0
}

/// Whether a bad triangle is beyond repair: in a small input angle or at the size floor, or
/// given up because its point would land where nothing can be done.
fn beyond_repair(r: &Refiner, given_up: &std::collections::HashSet<[u32; 3]>, t: u32) -> bool {
    r.unfixable(t) || given_up.contains(&canonical(r.b.t.tris[t as usize]))
}

/// After a point `v` went in: its bad triangles to the queue and, when asked, the
/// constrained edges around it to be checked for encroachment.
fn revisit(r: &Refiner, v: u32, bad: &mut BadQueue, segments: Option<&mut Vec<Piece>>) {
    let mut segments = segments;
    debug_assert!(r.star.first().is_some_and(|&h| r.b.t.vert(h) == v));
    // Only the link edges, and the edges at v when v lies on a segment, can be constrained.
    let on_segment = r.on_segments(v);
    for &h in &r.star {
        let t = h / 3;
        if r.is_bad(t) {
            bad.push(r, t);
        }
        if let Some(segs) = segments.as_deref_mut() {
            let link = next(h);
            if r.maybe_constrained(link) {
                segs.push(piece(r, link));
            }
            for e in [h, prev(h)] {
                if on_segment && r.maybe_constrained(e) {
                    segs.push(piece(r, e));
                }
            }
        }
    }
}

/// A triangle's vertices rotated to start at the smallest (orientation kept).
fn canonical(t: [u32; 3]) -> [u32; 3] {
    let k = (0..3).min_by_key(|&k| t[k]).unwrap();
    [t[k], t[(k + 1) % 3], t[(k + 2) % 3]]
}

fn seg_len(r: &Refiner, h: u32) -> f64 {
    let (a, b) = (r.p(r.b.t.vert(h)), r.p(r.b.t.vert(next(h))));
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// The power of two nearest to half of `len` (Ruppert's concentric shells).
fn shell(len: f64) -> f64 {
    let half = len / 2.0;
    let p = 2f64.powi(half.log2().round() as i32);
    // Stay strictly inside the segment, away from its ends.
    p.clamp(len / 4.0, 3.0 * len / 4.0)
}

/// The constrained Delaunay triangulation of `pslg`, refined to the quality `q` asks.
///
/// Errors: as for [`super::cdt::triangulate_pslg`], and `InvalidArgument` for a minimum angle
/// outside [0, 60) degrees, a negative or non-finite area bound, (without a `max_steiner`
/// budget to stop them) area bounds that ask for more than [`MAX_COUNT`] triangles (the
/// domain's area over them), or a budget, `no_boundary_steiner`, `frontal` or smoothing
/// passes where nothing asks for a refinement.
pub fn refine_pslg(pslg: &Pslg, options: &CdtOptions, q: &QualityOptions) -> Result<Refined> {
    refine_pslg_sized(pslg, options, q, None)
}

/// [`refine_pslg`] with a sizing function: the edge length wanted at a point (≤ 0 or not
/// finite: no bound there); a triangle with more area than the equilateral triangle of the
/// size at its centroid is refined. Graded meshes come from sizes that grow away from a
/// feature.
pub fn refine_pslg_sized(
    pslg: &Pslg,
    options: &CdtOptions,
    q: &QualityOptions,
    size: Option<&dyn Fn([f64; 2]) -> f64>,
) -> Result<Refined> {
    refine_pslg_with(pslg, options, q, size, None)
}

/// [`refine_pslg_sized`] with a progress callback, called with a fraction in [0, 1] (an
/// estimate from the bad triangles left; never decreasing) every 1024 added points; returning
/// false cancels with `Cancelled` and nothing is returned.
pub fn refine_pslg_with(
    pslg: &Pslg,
    options: &CdtOptions,
    q: &QualityOptions,
    size: Option<&dyn Fn([f64; 2]) -> f64>,
    mut progress: Option<&mut dyn FnMut(f64) -> bool>,
) -> Result<Refined> {
    if !(0.0..60.0).contains(&q.min_angle_deg) {
        return Err(Error::invalid_argument(format!(
            "min_angle_deg is {}; it must be in [0, 60)",
            q.min_angle_deg
        )));
    }
    if !(q.max_area >= 0.0 && q.max_area.is_finite()) {
        return Err(Error::invalid_argument(format!(
            "max_area is {}; it must be finite and >= 0",
            q.max_area
        )));
    }
    if q.min_angle_deg == 0.0
        && q.max_area == 0.0
        && !q.conforming
        && size.is_none()
        && pslg.regions.iter().all(|r| r.max_area <= 0.0)
    {
        // Nothing to refine to: the constrained triangulation itself. Options that shape a
        // refinement would go unused, which is refused rather than ignored.
        let shaping = [
            ("max_steiner", q.max_steiner.is_some()),
            ("no_boundary_steiner", q.no_boundary_steiner),
            ("frontal", q.frontal),
            ("smoothing_passes", q.smoothing_passes > 0),
        ];
        if let Some((name, _)) = shaping.iter().find(|(_, set)| *set) {
            return Err(Error::invalid_argument(format!(
                "{name} shapes a refinement, and nothing asks for one: set min_angle_deg, \
                 max_area, conforming, a size or a region's area bound"
            )));
        }
        let cdt = super::cdt::triangulate_pslg(pslg, options)?;
        return Ok(Refined {
            cdt,
            num_added: 0,
            outcome: Outcome::Complete,
            num_bad: 0,
            num_small_input_angle: 0,
        });
    }
    let (b, dup, steiner) = match build(pslg, options)? {
        Built::Empty(cdt) => {
            return Ok(Refined {
                cdt,
                num_added: 0,
                outcome: Outcome::Complete,
                num_bad: 0,
                num_small_input_angle: 0,
            });
        }
        Built::Ready(b, dup, steiner) => (b, dup, steiner),
    };
    let label = domain_labels(&b, pslg, options)?;
    let mut b = b;
    if options.convex_hull {
        // The hull bounds the domain: its edges are split when encroached, like segments
        // (they belong to no input segment).
        for h in 0..b.t.twin.len() as u32 {
            if b.t.twin[h as usize] == NONE {
                let (x, y) = (b.t.vert(h), b.t.vert(next(h)));
                b.constrained.entry(key(x, y)).or_insert(HULL_EDGE);
            }
        }
    }
    let mut degree = vec![0u32; pslg.points.len()];
    for s in &pslg.segments {
        degree[s[0] as usize] += 1;
        degree[s[1] as usize] += 1;
    }
    let shortest = (0..b.t.tris.len() as u32)
        .flat_map(|t| {
            let [x, y, z] = b.t.tris[t as usize].map(|v| b.p(v));
            let d = |p: [f64; 2], q: [f64; 2]| (p[0] - q[0]).hypot(p[1] - q[1]);
            [d(x, y), d(y, z), d(z, x)]
        })
        .fold(f64::INFINITY, f64::min);
    // The floor stops quality refinement where it cannot end (near small angles), but it must
    // stay well below the sizes the area bounds ask for, or it would stop them too.
    let smallest_bound = pslg
        .regions
        .iter()
        .map(|r| r.max_area)
        .chain([q.max_area])
        .filter(|&a| a > 0.0)
        .fold(f64::INFINITY, f64::min);
    // Nor may it go below what the coordinates resolve: some four thousand units in their last
    // place. Two segments within rounding of one line (or of a point) would otherwise ask for
    // points along their whole length at the width between them: a jittered PSLG with two such
    // segments a hundred-millionth of a millionth apart took points until memory ran out.
    let floor = (shortest / 64.0)
        .min(smallest_bound.sqrt() / 16.0)
        .max(b.resolution);
    let mut segment_vertex = vec![false; b.t.pts.len() / 2];
    for &(x, y) in b.constrained.keys() {
        segment_vertex[x as usize] = true;
        segment_vertex[y as usize] = true;
    }
    let mut r = Refiner {
        size,
        floor,
        b,
        label,
        pslg,
        min_angle: q.min_angle_deg.to_radians(),
        cos2_min: q.min_angle_deg.to_radians().cos().powi(2),
        max_area: q.max_area,
        junction: degree.iter().map(|&d| d >= 2).collect(),
        on_segment: Vec::new(),
        segment_vertex,
        added: 0,
        no_boundary_steiner: q.no_boundary_steiner,
        frontal: q.frontal,
        num_input: pslg.points.len(),
        star: Vec::new(),
    };
    // Area bounds far too small for the domain (a unit mistaken, say) would refine until memory
    // runs out: the least count of triangles they ask for, checked first.
    if q.max_steiner.is_none_or(|n| n > MAX_COUNT) {
        let least: f64 = (0..r.b.t.tris.len() as u32)
            .filter(|&t| r.label[t as usize] >= 0)
            .map(|t| (r.area(t), r.area_bound(t)))
            .filter(|&(_, bound)| bound > 0.0)
            .map(|(area, bound)| area / bound)
            .sum();
        if least > MAX_COUNT as f64 {
            return Err(Error::invalid_argument(format!(
                "the area bounds (max_area {:?} and the regions' own) ask for at least {least:.1e} \
                 triangles, more than the {MAX_COUNT} a mesh may hold",
                q.max_area
            )));
        }
    }
    let mut reported = 0.0f64;
    let mut first_bad = 0usize;
    let mut next_report = 1024usize;
    let mut check_progress = |r: &Refiner, bad: &BadQueue| -> Result<()> {
        if r.added < next_report {
            return Ok(());
        }
        next_report = r.added + 1024;
        let Some(cb) = progress.as_mut() else {
            return Ok(());
        };
        // The bad triangles still queued against the most ever queued: a rough, monotone
        // estimate (refinement adds bad triangles as it goes).
        first_bad = first_bad.max(bad.len() + r.added);
        let f = (r.added as f64 / first_bad.max(1) as f64).clamp(0.0, 1.0);
        reported = reported.max(f);
        if cb(reported) {
            Ok(())
        } else {
            Err(Error::new(
                crate::ErrorKind::Cancelled,
                format!(
                    "refinement cancelled by the progress callback after {} points",
                    r.added
                ),
            ))
        }
    };
    let budget = q.max_steiner.unwrap_or(usize::MAX);
    let mut outcome = Outcome::Complete;
    let mut segments: Vec<Piece> = r.b.constrained.keys().map(|&(a, c)| (a, c, NONE)).collect();
    segments.sort_unstable();
    let mut bad = BadQueue::default();
    for t in 0..r.b.t.tris.len() as u32 {
        if r.is_bad(t) {
            bad.push(&r, t);
        }
    }
    // Bad triangles whose centre would go where nothing can be done at the size floor.
    let mut given_up: std::collections::HashSet<[u32; 3]> = std::collections::HashSet::new();
    let mut smoothing_left = q.smoothing_passes > 0;
    // What the sweep that ended the refinement found left (bad beyond repair).
    let mut swept: Option<usize> = None;
    'refine: loop {
        // Encroached segments first.
        while let Some(p) = segments.pop() {
            let Some(h) = find_piece(&r, p) else {
                continue;
            };
            if !r.encroached(h) || seg_len(&r, h) < 2.0 * r.floor || !r.may_split(h) {
                continue;
            }
            if r.added >= budget {
                outcome = Outcome::Budget;
                break 'refine;
            }
            check_progress(&r, &bad)?;
            let (x, y) = (r.b.t.vert(h), r.b.t.vert(next(h)));
            let Some(m) = r.split_segment(h) else {
                continue;
            };
            segments.push(pair(x, m));
            segments.push(pair(m, y));
            revisit(&r, m, &mut bad, Some(&mut segments));
        }
        // Then one bad triangle.
        let Some((t, tri)) = bad.pop() else {
            // A last sweep catches triangles that turned bad out of sight of the queue.
            let mut left = 0;
            for t in 0..r.b.t.tris.len() as u32 {
                if r.is_bad(t) {
                    if beyond_repair(&r, &given_up, t) {
                        left += 1;
                    } else {
                        bad.push(&r, t);
                    }
                }
            }
            if bad.is_empty() {
                if smoothing_left && r.smooth(q.smoothing_passes) > 0 {
                    // Once; the sweep then catches what the moves and flips left bad.
                    smoothing_left = false;
                    continue;
                }
                swept = Some(left);
                break;
            }
            continue;
        };
        if r.b.t.tris[t as usize] != tri {
            continue;
        }
        if !r.is_bad(t) || r.unfixable(t) {
            continue;
        }
        if r.added >= budget {
            outcome = Outcome::Budget;
            break;
        }
        let [a, b2, c] = r.points(tri);
        let centre = (r.frontal && r.frontal_fits(t))
            .then(|| r.frontal_point(t))
            .flatten()
            .unwrap_or_else(|| r.steiner_point(a, b2, c));
        check_progress(&r, &bad)?;
        let near = match r.blocking_segment(t, centre) {
            Ok(u) => u,
            Err(h) => {
                let (u, w) = (r.b.t.vert(h), r.b.t.vert(next(h)));
                // Force the split: the centre lies beyond this segment.
                let split =
                    if r.b.is_constrained(h) && seg_len(&r, h) >= 2.0 * r.floor && r.may_split(h) {
                        r.split_segment(h)
                    } else {
                        None
                    };
                if let Some(m) = split {
                    segments.push(pair(u, w));
                    segments.push(pair(u, m));
                    segments.push(pair(m, w));
                    revisit(&r, m, &mut bad, None);
                    bad.push(&r, t);
                } else {
                    given_up.insert(canonical(tri));
                }
                continue;
            }
        };
        let at = r.b.t.locate(centre, near);
        if matches!(at, Location::Vertex(_) | Location::Outside(_)) {
            given_up.insert(canonical(tri));
            continue;
        }
        let inserted = match at {
            // On a constrained edge: that edge is encroached.
            Location::OnEdge(h) if r.maybe_constrained(h) => Err(vec![piece(&r, h)]),
            _ => r.insert_unless_encroaching(centre, at),
        };
        let hit = match inserted {
            Ok(v) => {
                revisit(&r, v, &mut bad, Some(&mut segments));
                continue;
            }
            Err(hit) => hit,
        };
        segments.extend(hit);
        // Split them now (they are encroached by the centre, not necessarily by a vertex).
        let mut split_any = false;
        while let Some(p) = segments.pop() {
            let Some(h) = find_piece(&r, p) else {
                continue;
            };
            let (u, w) = (r.b.t.vert(h), r.b.t.vert(next(h)));
            let inside = in_diametral_circle(centre, r.p(u), r.p(w));
            if (!inside && !r.encroached(h)) || seg_len(&r, h) < 2.0 * r.floor {
                continue;
            }
            if !r.may_split(h) {
                // The centre would encroach a boundary segment that must stay whole.
                continue;
            }
            if r.added >= budget {
                outcome = Outcome::Budget;
                break 'refine;
            }
            let Some(m) = r.split_segment(h) else {
                continue;
            };
            split_any = true;
            revisit(&r, m, &mut bad, None);
            segments.push(pair(u, m));
            segments.push(pair(m, w));
        }
        // Without a split (every encroached piece at the size floor) the triangle stays.
        if split_any {
            bad.push(&r, t);
        } else {
            given_up.insert(canonical(tri));
        }
    }
    // A sweep that ended the refinement has counted what is left, all of it beyond repair;
    // otherwise one pass counts (every pass over the triangles misses the cache on their
    // corners).
    let (mut num_bad, num_small) = swept.map_or_else(
        || {
            let (mut all, mut small) = (0, 0);
            for t in 0..r.b.t.tris.len() as u32 {
                if r.is_bad(t) {
                    all += 1;
                    if beyond_repair(&r, &given_up, t) {
                        small += 1;
                    }
                }
            }
            (all, small)
        },
        |n| (n, n),
    );
    if q.conforming {
        // Segments still encroached (at the size floor, or on the boundary with boundary
        // Steiner points off) keep the mesh from being Delaunay there: count their triangles.
        num_bad += (0..r.b.t.twin.len() as u32)
            .filter(|&h| {
                r.b.is_constrained(h)
                    && r.label[(h / 3) as usize] >= 0
                    && r.encroached(h)
                    && r.may_split(h)
            })
            .count();
    }
    let added = r.added;
    let Refiner { b, label, .. } = r;
    let cdt = finish(b, &label, pslg, dup, steiner);
    Ok(Refined {
        cdt,
        num_added: added,
        outcome,
        num_bad,
        num_small_input_angle: num_small,
    })
}
