//! Mesh simplification by edge collapse with quadric error (Garland and Heckbert, 1997).
//!
//! Every edge gets the cost of collapsing it: the error quadric of its two ends, evaluated at
//! the best position (the quadric's minimiser, or the better end or midpoint when that is
//! ill-conditioned), or at the kept end for half-edge collapses. A queue (the cheapest entries
//! in order, the rest unordered: see the `heap` module) holds the costs; an entry is stale when
//! either end has changed since it was pushed (each vertex remembers when it last changed), and
//! after a collapse only the edges of the kept vertex are priced again, so the whole run costs
//! O(N log N).
//!
//! A collapse happens only when it keeps the mesh valid: the link condition (the two ends share
//! exactly the neighbours opposite the edge, and no edge between those two bounds a triangle
//! with each end, so the graph stays simple and manifold), no triangle whose normal turns by
//! more than the bound or that becomes degenerate (in 2D, exact orientation tests), none facing
//! against the input (the input triangle whose slot it holds, or the input's normals gathered
//! at its corners), no two neighbours around the merged vertex folding sharper than 100 degrees
//! where they did not before, no boundary loop shrinking to a triangle, and the constraints:
//! boundary and feature vertices stay on their lines (or never move when locked), two
//! constrained vertices are joined only along a constrained edge, corners and the caller's
//! locked vertices never move, and an open feature line's ends move only along it (so that it
//! may shorten, and a short one vanish). Genus and boundary loops are therefore kept.

// Several arrays indexed by the same vertex are walked together.
#![allow(clippy::needless_range_loop)]

use super::compact::compact;
use super::heap::{Entry, Queue};
use super::prefetch::prefetch;
use super::quadric::{ErrorQuadrics, Quadric};
use crate::error::{Error, Result};
use crate::geom::predicates::orient2d;
use crate::geom::vec3::{
    closest_on_triangle, cross, div, dot, is_crease, norm, smallest_angle_cos, sub,
};
use crate::graph::UnionFind;
use crate::mesh::TriMesh;
use crate::mesh::edges::{EdgeGroups, origin, target};
use std::collections::HashSet;

/// The weight of an edge's squared length in its cost: negligible against any real quadric
/// error, decisive between equal ones.
const TIE_BREAK: f64 = 1e-6;

/// The sharpest fold, degrees between the normals, at which two neighbouring triangles around
/// a merged vertex may come to meet, unless they met past it before. The normal-deviation
/// bound holds each triangle alone, so two neighbours may turn apart by twice it: the
/// rocker-arm at 10 % got a needle folded back at 124 degrees against its neighbour, facing
/// away from the input surface there. Above right-angled creases: fandisk's reach 92 degrees,
/// and at a 90-degree bound rounding on them turns collapses away (its Hausdorff error at 1 %
/// grows from 0.93 % to 2.45 % of the diagonal).
const MAX_FOLD_DEG: f64 = 100.0;

/// The weight of the planes that hold boundary and feature lines, against a triangle's plane:
/// heavier, so that the lines move less than the surface around them (with equal weights the
/// largest errors sit on the boundary: the bunny's Hausdorff error at 10 % falls from 0.38 % to
/// 0.23 % of the diagonal with this weight, its RMS stays the same).
const BOUNDARY_WEIGHT: f64 = 10.0;

/// The weight of a boundary edge's triangle's own plane through the edge, against the plane
/// across it ([`BOUNDARY_WEIGHT`]). The plane across holds the boundary within the surface,
/// the triangle's plane holds it to the surface. Where a scan's rim curls round into a hole,
/// the triangles there stand across the hole's opening and the plane across is the opening's
/// own plane: held by it alone, the boundary cut straight over the holes as it coarsened. The
/// bunny to 1 %, farthest point of its boundary from the input (test
/// `boundaries_stay_on_the_surface`): 1.25 % of the diagonal without the triangle's plane, at
/// weights 1, 2, 4, 10 and 30 1.07, 1.06, 0.92, 0.69 and 0.71 %, against 0.95 % for the
/// farthest input vertex from the result. At this weight its Hausdorff error falls from 1.19 %
/// to 0.96 %, bunny-loop2's to 1 % from 0.123 % to 0.105 % (both the same at 10 %). At 10 the
/// boundary holds tighter still, but rough height fields then fold past [`MAX_FOLD_DEG`]
/// across the far edges of the triangles around a merged vertex, which the fold check does not
/// compare (test `simplification_makes_no_sharp_fold` passes at 2, 3 and 4, fails at 1, 5, 6,
/// 8 and 10). Even at 4, one of 400 such fields (seed 141) folds to 101.8 degrees, none without
/// the triangle's plane: checking the far edges too keeps all 400, but costs a quarter of the
/// run, or (past a 10-degree turn only) leaves the bunny to 1 % a face turned 107 degrees from
/// the input beside it.
const LIFT_WEIGHT: f64 = 4.0;

/// How an edge is collapsed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Operator {
    /// Both ends merge at the position of least quadric error.
    #[default]
    EdgeCollapse,
    /// One end moves onto the other: the output's vertices are input vertices, unmoved.
    HalfEdgeCollapse,
    /// A vertex is removed and its hole triangulated for the largest smallest angle; only
    /// interior vertices go, so the boundary stays exactly (see [`super::removal`]).
    VertexRemoval,
}

/// What a collapse costs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Criterion {
    /// The quadric error of the merged vertex (Garland–Heckbert).
    #[default]
    Quadric,
    /// The one-sided distance from the input: the largest distance from the input vertices
    /// gathered into the two ends to the triangles around the merged vertex. Slower, and its
    /// error bound is a true distance.
    Distance,
}

/// What to simplify to and what to keep.
#[derive(Debug, Clone, PartialEq)]
pub struct SimplifyOptions {
    /// Stop at this many triangles (0: unused).
    pub target_triangles: usize,
    /// Stop at this fraction of the input's triangles (0: unused).
    pub target_ratio: f64,
    /// Stop before a collapse whose error exceeds this, relative to the bounding-box diagonal
    /// (0: unused). The error is the root of the collapse's quadric error with unit weights:
    /// at least the largest distance of the new vertex to the planes of the merged triangles.
    pub max_error: f64,
    /// The collapse operator.
    pub operator: Operator,
    /// Weight each triangle's plane by its area in the priority, counted in mean triangles so
    /// that the result does not depend on the mesh's units (the error bound stays
    /// unweighted).
    pub area_weighted: bool,
    /// The cost of a collapse (edge and half-edge collapse; vertex removal prices by plane
    /// distance).
    pub criterion: Criterion,
    /// Boundary vertices never move (true), or slide along the boundary held by boundary
    /// quadrics (false).
    pub lock_boundary: bool,
    /// Edges whose two triangles meet at more than this dihedral angle, degrees, are features
    /// kept like the boundary (0: no features): their vertices stay on them, corners where
    /// three or more meet never move, and an open line's ends move only along it.
    pub feature_angle_deg: f64,
    /// No triangle's normal may turn by more than this, degrees (default 60).
    pub max_normal_deviation_deg: f64,
    /// No collapse may make a triangle's smallest angle fall below this, degrees, unless it was
    /// already smaller (0: no shape constraint).
    pub min_angle_deg: f64,
    /// Vertices that must stay exactly where they are.
    pub locked: Vec<u32>,
}

impl Default for SimplifyOptions {
    fn default() -> Self {
        SimplifyOptions {
            target_triangles: 0,
            target_ratio: 0.0,
            max_error: 0.0,
            operator: Operator::EdgeCollapse,
            area_weighted: false,
            criterion: Criterion::Quadric,
            lock_boundary: false,
            feature_angle_deg: 0.0,
            max_normal_deviation_deg: 60.0,
            min_angle_deg: 0.0,
            locked: Vec::new(),
        }
    }
}

/// A simplified mesh.
#[derive(Debug, Clone)]
pub struct Simplified {
    /// The mesh; its vertices are the surviving input vertices in input order.
    pub mesh: TriMesh,
    /// The input vertex each output vertex comes from.
    pub vertex_origin: Vec<u32>,
    /// The input triangle each output triangle descends from (it kept that triangle's place and
    /// orientation through the collapses): per-triangle data such as region markers carry over.
    pub triangle_origin: Vec<u32>,
    /// The largest error of a collapse made, relative to the bounding-box diagonal.
    pub error: f64,
    /// Collapses made.
    pub num_collapses: usize,
}

/// A priced collapse: `remove` merges into `keep`, which goes to `pos`.
#[derive(Debug, Clone, Copy)]
struct Plan {
    keep: u32,
    remove: u32,
    pos: [f64; 3],
    cost: f64,
    error: f64,
}

/// What pricing a collapse reads of a vertex, in one place: two vertices' cache lines per
/// price rather than eight (on a million-triangle mesh the prices wait on memory).
/// In this order and aligned to a cache line, the second line holds the quadric's tail, the
/// orientation and the position: the checks, which read a neighbour's position and
/// orientation, read one line of it (a separate array of orientations made the bunny's run
/// 7 % slower, this 2-4 %).
#[derive(Debug, Clone, Copy)]
#[repr(C, align(64))]
struct Vert {
    q: Quadric,
    /// The input surface's orientation around the vertex: the input triangles' normals, by
    /// area, summed at their corners and, through the collapses, over the input vertices the
    /// vertex gathered. Single precision: only the sign of a dot product is read.
    gathered: [f32; 3],
    pos: [f64; 3],
    locked: bool,
    /// On the boundary or on a feature line now (free again once its last line edge collapsed).
    constrained: bool,
    /// Holds a line's planes, now or since an earlier collapse: its error quadric is kept apart
    /// from its pricing one (see [`ErrorQuadrics`]).
    lined: bool,
}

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

/// A vertex's triangles, held inline up to a valence of twelve, so that walking a fan reads one
/// list where it sits rather than through a pointer. A kept vertex briefly holds both fans
/// (eight and more triangles at a valence of six); at eight inline, the spills to the
/// allocator cost 2 % of the bunny's instructions, and the run took more memory than at twelve.
type Fan = smallvec::SmallVec<[u32; FAN_INLINE]>;
/// The triangles a [`Fan`] holds inline.
const FAN_INLINE: usize = 12;

struct State<'a> {
    o: &'a SimplifyOptions,
    planar: bool,
    /// Each vertex's pricing data, together.
    v: Vec<Vert>,
    tris: Vec<[u32; 3]>,
    alive: Vec<bool>,
    /// The triangles around each vertex.
    vt: Vec<Fan>,
    qe: ErrorQuadrics,
    /// The number of collapses made when each vertex last moved or went; a queue entry priced
    /// before that is out of date.
    changed_at: Vec<u32>,
    /// Collapses made.
    time: u32,
    /// Boundary and feature edges, (low, high).
    lines: HashSet<(u32, u32)>,
    /// The lines at each vertex: it is constrained while there is one.
    line_count: Vec<u32>,
    /// Every edge has one or two triangles (the input had twins).
    two_per_edge: bool,
    /// Edge collapse by quadric cost, outside remeshing: the common case `plan` takes first.
    plain_pricing: bool,
    cos_dev: f64,
    /// The cosine of the smallest angle a collapse may make.
    cos_min_angle: f64,
    /// The cosine of [`MAX_FOLD_DEG`].
    cos_fold: f64,
    /// The input normal of each triangle slot: a triangle keeps its slot through collapses, so
    /// this is the input surface's orientation where it lies.
    /// Unit length in single precision: it only ever gives the sign of a dot product with a
    /// turned normal, and half the memory is half the cache misses on a large mesh.
    input_normal: Vec<[f32; 3]>,
    /// The collapses made, when a progressive record is wanted.
    log: Option<Vec<Record>>,
    /// Per-vertex marks for neighbour sets (epoch-stamped, so clearing is O(1)).
    marks: std::cell::RefCell<(Vec<u32>, u32)>,
    /// The input vertices gathered into each vertex (for the distance criterion).
    absorbed: Vec<Vec<u32>>,
    /// The input positions.
    input_pos: Vec<[f64; 3]>,
    /// Remeshing mode (shortest, longest): only edges shorter than the first collapse, shortest
    /// first, to their midpoint, and no edge may come out longer than the second.
    lengths: Option<(f64, f64)>,
}

/// One collapse, as the progressive record keeps it: enough to undo it.
#[derive(Debug, Clone, PartialEq)]
struct Record {
    keep: u32,
    remove: u32,
    keep_before: [f64; 3],
    remove_at: [f64; 3],
    /// Triangle slots where `remove` became `keep`.
    changed: Vec<u32>,
    /// Triangle slots that died, with their corners then.
    dead: Vec<(u32, [u32; 3])>,
    /// Live triangles after this collapse.
    count_after: usize,
}

/// Whether normal `n` has a positive component along the gathered orientation `g`.
fn faces_along(n: [f64; 3], g: [f32; 3]) -> bool {
    let n = n.map(|c| c as f32);
    n[0] * g[0] + n[1] * g[1] + n[2] * g[2] > 0.0
}

/// The cheapest of an edge's ends and midpoint under `q` (plus `tie`), the first on ties:
/// where the quadric has no least point. Apart, so that the common path stays small.
#[inline(never)]
fn cheapest_on_edge(q: &Quadric, a: [f64; 3], b: [f64; 3], tie: f64) -> ([f64; 3], f64) {
    let mut best = (a, q.eval(a) + tie);
    for p in [b, midpoint(a, b)] {
        let cost = q.eval(p) + tie;
        if cost < best.1 {
            best = (p, cost);
        }
    }
    best
}

/// The area of the equilateral triangle on a unit edge.
const EQUILATERAL: f64 = 0.433_012_701_892_219_3;

/// The mean area of the non-degenerate triangles with these (unnormalised) normals, 1 for
/// none.
fn mean_area(normals: &[[f64; 3]]) -> f64 {
    let (sum, count) = normals
        .iter()
        .map(|&n| 0.5 * norm(n))
        .filter(|&a| a > 0.0)
        .fold((0.0, 0usize), |(s, c), a| (s + a, c + 1));
    if count > 0 { sum / count as f64 } else { 1.0 }
}

fn midpoint(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        0.5 * (a[0] + b[0]),
        0.5 * (a[1] + b[1]),
        0.5 * (a[2] + b[2]),
    ]
}

fn key(a: u32, b: u32) -> (u32, u32) {
    (a.min(b), a.max(b))
}

// Fan walks test every triangle of a fan for a corner, and which corner matches (if any) is as
// good as random: tested with early exits, these tests and the marks below made a third of the
// run's mispredicted branches (the bunny to 10 %). The helpers below decide without branching.

/// Whether triangle `t` has corner `v`.
#[inline]
fn has(t: [u32; 3], v: u32) -> bool {
    (t[0] == v) | (t[1] == v) | (t[2] == v)
}

/// The index of corner `v` in `t`, which holds it.
#[inline]
fn corner_of(t: [u32; 3], v: u32) -> usize {
    debug_assert!(has(t, v));
    (t[1] == v) as usize | ((t[2] == v) as usize) << 1
}

/// Keeps the triangles of `fan` that are alive, in their order.
fn keep_alive(fan: &mut Fan, alive: &[bool]) {
    let kept = compact(fan, |&t| alive[t as usize]);
    fan.truncate(kept);
}

/// Takes `n` fresh epochs of the per-vertex marks and returns the newest; before the counter
/// would wrap (some 4e9 queries, on meshes of about 1e8 triangles), every mark is cleared, so
/// that no old mark can meet a new epoch.
fn fresh_epochs(marks: &mut (Vec<u32>, u32), n: u32) -> u32 {
    if marks.1 > u32::MAX - n {
        marks.0.fill(0);
        marks.1 = 0;
    }
    marks.1 += n;
    marks.1
}

impl State<'_> {
    /// The corner of triangle `t` (which holds edge (k, r)) across that edge: its corners are
    /// distinct, so the other two cancel out of their exclusive or.
    fn across(&self, t: u32, k: u32, r: u32) -> u32 {
        let tri = self.tris[t as usize];
        debug_assert!(has(tri, k) && has(tri, r) && k != r);
        tri[0] ^ tri[1] ^ tri[2] ^ k ^ r
    }

    /// Asks for what checking and pricing edge (a, b) reads first: its ends' change times,
    /// records and fans.
    fn prefetch_edge(&self, a: u32, b: u32) {
        for v in [a, b] {
            prefetch(&self.changed_at[v as usize]);
            self.prefetch_record(v);
            prefetch(&self.vt[v as usize]);
        }
    }

    /// Asks for vertex `v`'s record (its two cache lines: the quadric, then the position).
    fn prefetch_record(&self, v: u32) {
        prefetch(&self.v[v as usize].q);
        prefetch(&self.v[v as usize].pos);
    }

    /// Asks for the triangles around edge (a, b)'s ends, and their input normals, which
    /// checking its collapse reads.
    fn prefetch_fans(&self, a: u32, b: u32) {
        for v in [a, b] {
            for &t in &self.vt[v as usize] {
                prefetch(&self.tris[t as usize]);
                prefetch(&self.input_normal[t as usize]);
            }
        }
    }

    /// Whether a queue entry still prices its edge: neither end changed since (a removed
    /// vertex changed as it went, and no entry names it after).
    fn is_current(&self, e: &Entry) -> bool {
        (self.changed_at[e.a as usize] <= e.time) & (self.changed_at[e.b as usize] <= e.time)
    }

    /// The vertices joined to `v`, held inline up to sixteen (this runs after every collapse).
    fn neighbours(&self, v: u32) -> smallvec::SmallVec<[u32; 16]> {
        let mut marks = self.marks.borrow_mut();
        let epoch = fresh_epochs(&mut marks, 1);
        let fan = &self.vt[v as usize];
        marks.0[v as usize] = epoch;
        // Every corner is written, and counted only where it is new (`v` counts as seen). At
        // most two new corners a triangle: the last write is at most at twice the fan's size
        // (inline up to a fan of FAN_INLINE).
        let mut buf: smallvec::SmallVec<[u32; 2 * FAN_INLINE + 1]> =
            smallvec::smallvec![0; 2 * fan.len() + 1];
        let slots: &mut [u32] = &mut buf;
        let mut len = 0;
        for &t in fan {
            for x in self.tris[t as usize] {
                let fresh = marks.0[x as usize] != epoch;
                marks.0[x as usize] = epoch;
                slots[len] = x;
                len += fresh as usize;
            }
        }
        smallvec::SmallVec::from_slice(&slots[..len])
    }

    /// How many triangles hold both `a` and `b`, counted up to three.
    fn shared_count(&self, a: u32, b: u32) -> usize {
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
        let mut marks = self.marks.borrow_mut();
        // Two fresh epochs, both at most the newest, so that no later use mistakes a mark of
        // these for its own: one for a's neighbours, the next for those already counted.
        // Every corner is marked and tested; `a` and `b` are unmarked between the passes (no
        // epoch is 0), so that neither counts.
        let epoch = fresh_epochs(&mut marks, 2) - 1;
        // The corners' positions are asked for on the way: the fold checks read them next.
        for &t in &self.vt[a as usize] {
            for x in self.tris[t as usize] {
                marks.0[x as usize] = epoch;
                prefetch(&self.v[x as usize].pos);
            }
        }
        marks.0[a as usize] = 0;
        marks.0[b as usize] = 0;
        let mut common = 0;
        for &t in &self.vt[b as usize] {
            for x in self.tris[t as usize] {
                prefetch(&self.v[x as usize].pos);
                let hit = (marks.0[x as usize] == epoch) as u32;
                marks.0[x as usize] += hit;
                common += hit as usize;
            }
        }
        common
    }

    /// The cost of the best collapse of edge (a, b), if any may happen there: what a queue
    /// entry holds, without the error a plan carries.
    fn cost(&self, a: u32, b: u32) -> Option<f64> {
        match self.plain_plan(a, b) {
            Some((_, cost)) => Some(cost),
            None => self.general_plan(a, b).map(|p| p.cost),
        }
    }

    /// The best collapse of edge (a, b), if any may happen there, with its error.
    fn plan(&self, a: u32, b: u32) -> Option<Plan> {
        let mut plan = match self.plain_plan(a, b) {
            Some((pos, cost)) => Plan {
                keep: a,
                remove: b,
                pos,
                cost,
                error: 0.0,
            },
            None => self.general_plan(a, b)?,
        };
        // The distance criterion's plan carries its distance.
        if !self.distance_priced() {
            let (va, vb) = (&self.v[a as usize], &self.v[b as usize]);
            let qa = self.qe.get(a, &va.q, va.lined);
            plan.error = qa
                .add(self.qe.get(b, &vb.q, vb.lined))
                .eval(plan.pos)
                .sqrt();
        }
        Some(plan)
    }

    /// Whether collapses are priced by their distance from the input (outside remeshing,
    /// which prices by length).
    fn distance_priced(&self) -> bool {
        self.o.criterion == Criterion::Distance && self.lengths.is_none()
    }

    /// Most edges, most of the run: two free ends under plain quadric pricing. The best
    /// position and its cost, as `general_plan` finds them (the quadric's least point,
    /// or the cheapest of the ends and the midpoint where it has none) with fewer tests on the
    /// way; None where `general_plan` must decide.
    fn plain_plan(&self, a: u32, b: u32) -> Option<([f64; 3], f64)> {
        let (va, vb) = (&self.v[a as usize], &self.v[b as usize]);
        if !self.plain_pricing || va.constrained | vb.constrained | va.locked | vb.locked {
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
        let (ca, cb) = (self.v[ai].constrained, self.v[bi].constrained);
        // Both ends of a line are constrained (a collapse carries a line only to a kept end
        // that is), so most edges spare the set its hashing.
        let line = ca && cb && self.lines.contains(&key(a, b));
        if ca && cb && !line {
            return None; // would join two constrained lines, or pinch the boundary
        }
        if self.v[ai].locked && self.v[bi].locked {
            return None;
        }
        // Which end may be removed, and which may move. An open line's end goes onto the
        // line's next vertex, which stays: the line shortens along itself (a locked end stays,
        // and the next vertex may go onto it; remeshing locks every end).
        let end = |v: usize| self.line_count[v] == 1 && !self.v[v].locked;
        let fixed_a = self.v[ai].locked || (ca && !cb) || (line && end(bi) && !end(ai));
        let fixed_b = self.v[bi].locked || (cb && !ca) || (line && end(ai) && !end(bi));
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
                (false, false) => (a, b, midpoint(pa, pb)),
            };
            return Some(Plan {
                keep,
                remove,
                pos,
                cost: len2,
                error: 0.0,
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
                });
            }
        };
        match self.o.operator {
            Operator::HalfEdgeCollapse => {
                if !self.v[bi].locked && (!cb || ca) {
                    consider(a, b, pa);
                }
                if !self.v[ai].locked && (!ca || cb) {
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
        let moved = |t: u32| {
            self.tris[t as usize].map(|v| {
                if v == k || v == r {
                    pos
                } else {
                    self.v[v as usize].pos
                }
            })
        };
        let dies = |t: u32| {
            let tri = self.tris[t as usize];
            has(tri, k) & has(tri, r)
        };
        let worst_of = |points: &[u32], fan: &[[[f64; 3]; 3]]| -> f64 {
            let mut worst = 0.0f64;
            for &q in points {
                let p = self.input_pos[q as usize];
                let nearest = fan
                    .iter()
                    .map(|t| {
                        let c = closest_on_triangle(p, t[0], t[1], t[2]);
                        let d = sub(c, p);
                        dot(d, d)
                    })
                    .fold(f64::INFINITY, f64::min);
                worst = worst.max(nearest);
            }
            worst
        };
        let merged: Vec<[[f64; 3]; 3]> = self.vt[k as usize]
            .iter()
            .chain(&self.vt[r as usize])
            .filter(|&&t| !dies(t))
            .map(|&t| moved(t))
            .collect();
        let mut worst = worst_of(&self.absorbed[k as usize], &merged)
            .max(worst_of(&self.absorbed[r as usize], &merged));
        let mut ring = self.neighbours(k);
        ring.extend(self.neighbours(r));
        ring.sort_unstable();
        ring.dedup();
        for x in ring {
            if x == k || x == r {
                continue;
            }
            let fan: Vec<[[f64; 3]; 3]> = self.vt[x as usize]
                .iter()
                .filter(|&&t| !dies(t))
                .map(|&t| moved(t))
                .collect();
            worst = worst.max(worst_of(&self.absorbed[x as usize], &fan));
        }
        if worst.is_finite() {
            worst.sqrt()
        } else {
            f64::INFINITY
        }
    }

    fn valid(&self, p: &Plan) -> bool {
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
        // Link condition: the common neighbours are exactly the vertices opposite the edge.
        if self.common_neighbours(k, r) != shared.len() {
            return false;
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
        // Remeshing: no edge may come out longer than the bound.
        if let Some((_, longest)) = self.lengths {
            for x in self.neighbours(k).into_iter().chain(self.neighbours(r)) {
                if x != k && x != r {
                    let d = sub(self.v[x as usize].pos, p.pos);
                    if dot(d, d) > longest * longest {
                        return false;
                    }
                }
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
        // The triangles that stay: no fold-over, no degeneracy, shape kept. Each is walked from
        // its corner at the end whose fan holds it, which moves to `p.pos`; its other two
        // corners stay (a triangle with both ends dies).
        let mut ring: smallvec::SmallVec<[Turned; 16]> = smallvec::SmallVec::new();
        let gkr = self.gathered_by(k, r);
        for (c, other) in [(k, r), (r, k)] {
            let pc = self.v[c as usize].pos;
            for &t in &self.vt[c as usize] {
                let tri = self.tris[t as usize];
                // Every triangle of c's fan holds c: it dies if it holds the other end.
                if has(tri, other) {
                    continue;
                }
                let i = corner_of(tri, c);
                let (x, y) = (tri[(i + 1) % 3], tri[(i + 2) % 3]);
                let (px, py) = (self.v[x as usize].pos, self.v[y as usize].pos);
                if self.planar {
                    let flat = |p: [f64; 3]| [p[0], p[1]];
                    let before = orient2d(flat(pc), flat(px), flat(py));
                    let now = orient2d(flat(p.pos), flat(px), flat(py));
                    // A degenerate input triangle has no side to keep: its corners stay.
                    if before == 0.0 || now == 0.0 || (now > 0.0) != (before > 0.0) {
                        return false;
                    }
                } else {
                    let old = cross(sub(px, pc), sub(py, pc));
                    let new = cross(sub(px, p.pos), sub(py, p.pos));
                    let (ln, lo) = (norm(new), norm(old));
                    if ln.is_nan() || ln == 0.0 || dot(new, old) <= self.cos_dev * ln * lo {
                        return false;
                    }
                    // Small turns add up: never past a right angle from the input either.
                    if dot(new, self.input_normal[t as usize].map(f64::from)) <= 0.0 {
                        return false;
                    }
                    // Nor against the input where it comes to lie, which at a hundredth of the
                    // input may be far from its slot's triangle: the orientations gathered at
                    // its corners (on the bunny with creases held, to a hundredth, two faces
                    // instead of three face the back of the input triangle nearest them).
                    let (gx, gy) = (self.v[x as usize].gathered, self.v[y as usize].gathered);
                    if !faces_along(new, [0, 1, 2].map(|i| gkr[i] + gx[i] + gy[i])) {
                        return false;
                    }
                    ring.push(Turned {
                        from: x,
                        to: y,
                        old,
                        new,
                        lo,
                        ln,
                    });
                }
                if self.o.min_angle_deg > 0.0 {
                    // Angles compared by their cosines, which fall as the angles grow; the
                    // triangle before is looked at only when the new one is under the bound.
                    let now = smallest_angle_cos([p.pos, px, py]);
                    if now > self.cos_min_angle && now > smallest_angle_cos([pc, px, py]) {
                        return false;
                    }
                }
            }
        }
        // No new sharp fold between neighbours around the merged vertex: the triangle whose far
        // edge starts where another's ends follows it round (where the surface is consistently
        // oriented, the only pairs whose normals compare). A pair that was not adjacent (one
        // from each end, meeting where a triangle of the edge died) is judged by its old
        // normals all the same.
        for a in &ring {
            if let Some(b) = ring.iter().find(|b| b.from == a.to) {
                let folds = dot(a.new, b.new) < self.cos_fold * a.ln * b.ln;
                if folds && dot(a.old, b.old) >= self.cos_fold * a.lo * b.lo {
                    return false;
                }
            }
        }
        true
    }

    /// The orientation the merged vertex gathers from `k` and `r`.
    fn gathered_by(&self, k: u32, r: u32) -> [f32; 3] {
        let (gk, gr) = (self.v[k as usize].gathered, self.v[r as usize].gathered);
        [0, 1, 2].map(|i| gk[i] + gr[i])
    }

    fn apply(&mut self, p: &Plan) -> usize {
        let (k, r) = (p.keep, p.remove);
        // Constrained edges of the removed vertex will run from the kept one (only a
        // constrained vertex has any, and only to constrained ones).
        let carried: Vec<u32> = if self.v[r as usize].constrained {
            self.neighbours(r)
                .into_iter()
                .filter(|&x| self.v[x as usize].constrained && self.lines.contains(&key(r, x)))
                .collect()
        } else {
            Vec::new()
        };
        let mut died = 0;
        let moved: Fan = std::mem::take(&mut self.vt[r as usize]);
        let logging = self.log.is_some();
        let (mut changed, mut dead) = (Vec::new(), Vec::new());
        self.vt[k as usize].reserve(moved.len());
        for &t in &moved {
            let tri = &mut self.tris[t as usize];
            if has(*tri, k) {
                if self.alive[t as usize] {
                    self.alive[t as usize] = false;
                    died += 1;
                    if logging {
                        dead.push((t, *tri));
                    }
                }
            } else {
                *tri = tri.map(|v| if v == r { k } else { v });
                self.vt[k as usize].push(t);
                if logging {
                    changed.push(t);
                }
            }
        }
        // Put back for the neighbour pass below; cleared after it.
        self.vt[r as usize] = moved;
        if let Some(log) = self.log.as_mut() {
            log.push(Record {
                keep: k,
                remove: r,
                keep_before: self.v[k as usize].pos,
                remove_at: self.v[r as usize].pos,
                changed,
                dead,
                count_after: 0,
            });
        }

        // Only the corners of the triangles that died list them: k, r and the vertices across
        // the edge.
        let across: smallvec::SmallVec<[u32; 2]> = self.vt[r as usize]
            .iter()
            .filter(|&&t| !self.alive[t as usize])
            .map(|&t| self.across(t, k, r))
            .collect();
        for x in across {
            keep_alive(&mut self.vt[x as usize], &self.alive);
        }
        keep_alive(&mut self.vt[k as usize], &self.alive);
        self.vt[r as usize].clear();
        for x in carried {
            self.lines.remove(&key(r, x));
            self.line_count[x as usize] -= 1;
            if x != k && self.lines.insert(key(k, x)) {
                self.line_count[k as usize] += 1;
                self.line_count[x as usize] += 1;
            }
        }
        self.v[k as usize].pos = p.pos;
        let (vk, vr) = (&self.v[k as usize], &self.v[r as usize]);
        self.qe.merge((k, &vk.q, vk.lined), (r, &vr.q, vr.lined));
        let (q, lined) = (vk.q.add(&vr.q), vk.lined | vr.lined);
        self.v[k as usize].gathered = self.gathered_by(k, r);
        self.v[k as usize].q = q;
        self.v[k as usize].lined = lined;
        // Only a collapse along a line changes the kept end's lines: an open line's end that
        // went along it leaves the line shorter, and the last edge's leaves a free vertex.
        self.v[k as usize].constrained = self.line_count[k as usize] > 0;
        if !self.absorbed.is_empty() {
            let moved = std::mem::take(&mut self.absorbed[r as usize]);
            self.absorbed[k as usize].extend(moved);
        }
        self.time += 1;
        self.changed_at[k as usize] = self.time;
        self.changed_at[r as usize] = self.time;
        died
    }
}

/// Simplifies `mesh` (2D or 3D) by edge collapses until the target triangle count, ratio or
/// error is reached, whichever comes first.
///
/// Errors: `InvalidArgument` for no stop criterion, a ratio outside [0, 1], a negative or
/// non-finite error or angle, a normal deviation outside (0, 180], a locked vertex out of range.
pub fn simplify(mesh: &TriMesh, o: &SimplifyOptions) -> Result<Simplified> {
    simplify_with_progress(mesh, o, &mut |_| true)
}

/// [`simplify`], calling `progress` with the fraction done (by triangles removed towards the
/// target) about a hundred times; when it returns false the run stops with `Cancelled` and no
/// result.
pub fn simplify_with_progress(
    mesh: &TriMesh,
    o: &SimplifyOptions,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<Simplified> {
    check_options(mesh, o)?;
    if o.operator == Operator::VertexRemoval {
        return super::removal::simplify_by_removal(mesh, o, progress)?.ok_or_else(|| {
            Error::new(
                crate::ErrorKind::Cancelled,
                "the progress callback cancelled the simplification",
            )
        });
    }
    let (result, _, cancelled) = run(mesh, o, progress, false, None);
    if cancelled {
        return Err(Error::new(
            crate::ErrorKind::Cancelled,
            "the progress callback cancelled the simplification",
        ));
    }
    Ok(result)
}

/// A progressive mesh (Hoppe, 1996): the coarsest simplification of an input and the
/// collapses that lead there, from which every level in between is extracted.
#[derive(Debug, Clone)]
pub struct Progressive {
    dim: usize,
    input_triangles: usize,
    /// The coarsest level: live slots with their triangles, and the vertex positions.
    coarse_tris: Vec<(u32, [u32; 3])>,
    coarse_pos: Vec<(u32, [f64; 3])>,
    records: Vec<Record>,
}

impl Progressive {
    /// The fewest triangles a level has (the coarsest level's).
    pub fn min_triangles(&self) -> usize {
        self.coarse_tris.len()
    }

    /// The input's triangle count.
    pub fn max_triangles(&self) -> usize {
        self.input_triangles
    }

    /// The number of collapses recorded.
    pub fn num_collapses(&self) -> usize {
        self.records.len()
    }

    /// The level [`simplify`] with the same options and `target_triangles = num_triangles`
    /// gives (the input for `num_triangles` at or above its count, the coarsest level below
    /// that), in time linear in the level's size: the collapses after it are undone from the
    /// coarsest level.
    pub fn extract(&self, num_triangles: usize) -> TriMesh {
        use std::collections::HashMap;
        // The direct run stops after the first collapse that leaves at most num_triangles.
        let kept = if num_triangles >= self.input_triangles {
            0
        } else {
            let first = self
                .records
                .partition_point(|r| r.count_after > num_triangles);
            (first + 1).min(self.records.len())
        };
        let mut tris: HashMap<u32, [u32; 3]> = self.coarse_tris.iter().copied().collect();
        let mut pos: HashMap<u32, [f64; 3]> = self.coarse_pos.iter().copied().collect();
        for r in self.records[kept..].iter().rev() {
            for &t in &r.changed {
                if let Some(tri) = tris.get_mut(&t) {
                    for v in tri.iter_mut() {
                        if *v == r.keep {
                            *v = r.remove;
                        }
                    }
                }
            }
            for &(t, tri) in &r.dead {
                tris.insert(t, tri);
            }
            pos.insert(r.keep, r.keep_before);
            pos.insert(r.remove, r.remove_at);
        }
        // Slots and vertices in input order, as the direct run numbers them.
        let mut slots: Vec<(u32, [u32; 3])> = tris.into_iter().collect();
        slots.sort_unstable_by_key(|s| s.0);
        let mut used: Vec<u32> = slots.iter().flat_map(|s| s.1).collect();
        used.sort_unstable();
        used.dedup();
        let index: HashMap<u32, u32> = used
            .iter()
            .enumerate()
            .map(|(i, &v)| (v, i as u32))
            .collect();
        let mut coords = Vec::with_capacity(used.len() * self.dim);
        for v in &used {
            coords.extend_from_slice(&pos[v][..self.dim]);
        }
        let out = slots.into_iter().map(|s| s.1.map(|v| index[&v])).collect();
        TriMesh::from_parts_unchecked(self.dim, coords, out)
    }
}

/// Simplifies `mesh` as far as the options allow (their targets are ignored: the run goes to
/// the coarsest valid mesh, or to `max_error` when set) and records every collapse, so that
/// any level in between can be extracted with [`Progressive::extract`].
///
/// Errors: as [`simplify`], except that no stop criterion is needed.
pub fn simplify_progressive(mesh: &TriMesh, o: &SimplifyOptions) -> Result<Progressive> {
    let all = SimplifyOptions {
        target_triangles: 0,
        target_ratio: 0.0,
        // A stop criterion for the checks; the run itself goes as far as it can.
        max_error: if o.max_error > 0.0 {
            o.max_error
        } else {
            f64::MAX
        },
        ..o.clone()
    };
    check_options(mesh, &all)?;
    if o.operator == Operator::VertexRemoval {
        return Err(Error::invalid_argument(
            "a progressive record is made of edge collapses: use EdgeCollapse or HalfEdgeCollapse",
        ));
    }
    let (coarse, records, _) = run(mesh, &all, &mut |_| true, true, None);
    let records = records.unwrap_or_default();
    let coarse_tris = coarse
        .triangle_origin
        .iter()
        .zip(coarse.mesh.triangles())
        .map(|(&slot, t)| (slot, t.map(|v| coarse.vertex_origin[v as usize])))
        .collect();
    let coarse_pos = coarse
        .vertex_origin
        .iter()
        .enumerate()
        .map(|(i, &v)| (v, coarse.mesh.point3(i)))
        .collect();
    Ok(Progressive {
        dim: mesh.dim(),
        input_triangles: mesh.num_triangles(),
        coarse_tris,
        coarse_pos,
        records,
    })
}

/// Collapses every edge shorter than `shortest` (shortest first, to its midpoint; boundary and
/// feature lines kept as in [`simplify`]) unless that makes an edge longer than `longest`:
/// the collapse step of isotropic remeshing.
pub(crate) fn collapse_short_edges(
    mesh: &TriMesh,
    shortest: f64,
    longest: f64,
    feature_angle_deg: f64,
) -> TriMesh {
    let o = SimplifyOptions {
        // A stop criterion for the checks; the run ends when no short edge is left.
        max_error: f64::MAX,
        feature_angle_deg,
        ..Default::default()
    };
    run(mesh, &o, &mut |_| true, false, Some((shortest, longest)))
        .0
        .mesh
}

/// The whole run; with `record`, the collapses are logged for a progressive mesh. Returns the
/// result, the log, and whether the progress callback cancelled.
fn run(
    mesh: &TriMesh,
    o: &SimplifyOptions,
    progress: &mut dyn FnMut(f64) -> bool,
    record: bool,
    lengths: Option<(f64, f64)>,
) -> (Simplified, Option<Vec<Record>>, bool) {
    let nv = mesh.num_vertices();
    let nt = mesh.num_triangles();
    let dim = mesh.dim();
    let pos: Vec<[f64; 3]> = (0..nv).map(|v| mesh.point3(v)).collect();
    let planar = dim == 2;
    let diag = super::run::bbox_diagonal(&pos);
    let tris: Vec<[u32; 3]> = mesh.triangles().to_vec();
    let mut vt: Vec<Fan> = vec![Fan::new(); nv];
    for (t, tri) in tris.iter().enumerate() {
        for &v in tri {
            vt[v as usize].push(t as u32);
        }
    }
    // Per-vertex quadrics of the triangles' planes, accumulated where pricing reads them.
    let mut verts: Vec<Vert> = pos
        .iter()
        .map(|&pos| Vert {
            q: Quadric::default(),
            pos,
            locked: false,
            constrained: false,
            lined: false,
            gathered: [0.0; 3],
        })
        .collect();
    let mut qe = ErrorQuadrics::new(nv, o.area_weighted);
    let normals: Vec<[f64; 3]> = tris
        .iter()
        .map(|t| {
            cross(
                sub(pos[t[1] as usize], pos[t[0] as usize]),
                sub(pos[t[2] as usize], pos[t[0] as usize]),
            )
        })
        .collect();
    // Area weights count in mean triangles: the costs keep the scale of unit weights, against
    // which the tie-break is set, whatever the mesh's units (in its own units, the bunny's
    // areas of some 1e-6 made the tie-break outweigh most errors, so that shorter edges went
    // first: to 10 %, Hausdorff and RMS errors of 0.26 % and 0.037 % of the diagonal, against
    // 0.20 % and 0.032 % now).
    let unit_area = if o.area_weighted {
        mean_area(&normals)
    } else {
        1.0
    };
    for (t, tri) in tris.iter().enumerate() {
        let n = normals[t];
        let l = norm(n);
        if l == 0.0 {
            continue;
        }
        let unit = div(n, l);
        let plane = Quadric::plane(unit, pos[tri[0] as usize], 1.0);
        let weighted = if o.area_weighted {
            Quadric::plane(unit, pos[tri[0] as usize], 0.5 * l / unit_area)
        } else {
            plane
        };
        for &v in tri {
            let q = &mut verts[v as usize].q;
            *q = q.add(&weighted);
            qe.add_triangle(v, &plane);
            let g = &mut verts[v as usize].gathered;
            *g = [0, 1, 2].map(|i| g[i] + n[i] as f32);
        }
    }
    // Boundary, feature and non-manifold edges.
    let mut locked = vec![false; nv];
    for &v in &o.locked {
        locked[v as usize] = true;
    }
    let mut lines: HashSet<(u32, u32)> = HashSet::new();
    let mut line_count = vec![0u32; nv];
    let mut on_boundary = vec![false; nv];
    let twins = mesh.twins_once();
    for_each_edge(mesh, twins.as_deref(), |a, b, g| {
        let is_line = match g.len() {
            1 => {
                on_boundary[a as usize] = true;
                on_boundary[b as usize] = true;
                true
            }
            2 => is_crease(
                normals[(g[0] / 3) as usize],
                normals[(g[1] / 3) as usize],
                o.feature_angle_deg,
            ),
            _ => {
                locked[a as usize] = true;
                locked[b as usize] = true;
                false
            }
        };
        if is_line {
            lines.insert(key(a, b));
            line_count[a as usize] += 1;
            line_count[b as usize] += 1;
            // Planes through the edge, across its triangle(s), hold the line.
            let e = sub(pos[b as usize], pos[a as usize]);
            for &h in g {
                let n = normals[(h / 3) as usize];
                let across = cross(e, n);
                let l = norm(across);
                if l > 0.0 {
                    let unit = div(across, l);
                    // Under area weighting, an edge's planes weigh as the equilateral
                    // triangle on it.
                    let w = BOUNDARY_WEIGHT
                        * if o.area_weighted {
                            EQUILATERAL * dot(e, e) / unit_area
                        } else {
                            1.0
                        };
                    let c = Quadric::plane(unit, pos[a as usize], w);
                    let ce = Quadric::plane(unit, pos[a as usize], 1.0);
                    // A boundary edge's triangle's own plane holds it too, in pricing only
                    // (the error quadric has that plane already, from the triangle). The
                    // normal is not zero: the plane across exists.
                    let lift = (g.len() == 1)
                        .then(|| Quadric::plane(div(n, norm(n)), pos[a as usize], LIFT_WEIGHT * w));
                    for v in [a, b] {
                        let q = &mut verts[v as usize].q;
                        qe.add_line(v, &ce, q);
                        *q = q.add(&c);
                        if let Some(lift) = &lift {
                            *q = q.add(lift);
                        }
                    }
                }
            }
        }
    });
    for v in 0..nv {
        // Corners of feature lines stay. The ends of open ones move along them, each step
        // priced by its quadric, so that a line may shorten and a short one vanish: scan noise
        // makes hundreds of one- and two-edge creases (the bunny at 40 degrees has 380 ends and
        // 61 corners), and with their ends locked the simplification stalled with its largest
        // error a tenth of the diagonal.
        // Remeshing prices by length alone, which would wear the ends away: there they stay.
        if line_count[v] > 2 || (lengths.is_some() && line_count[v] == 1) {
            locked[v] = true;
        }
        if o.lock_boundary && on_boundary[v] {
            locked[v] = true;
        }
    }
    lock_pinched(&tris, twins.as_deref(), &vt, &mut locked);
    // A vertex is constrained when a boundary or feature line runs through it.
    for (v, (&l, &n)) in verts.iter_mut().zip(locked.iter().zip(&line_count)) {
        v.locked = l;
        v.constrained = n > 0;
        v.lined = n > 0;
    }

    let goal = super::run::goal(o, nt);
    let max_error = super::run::max_error(o, diag);
    // The normals stay in single precision, and only the distance criterion reads the input
    // positions again: neither double-precision copy lives through the run (40 MB on a
    // million-triangle mesh; bunny-loop2's peak at 10 % falls from 248 MB to 235 MB).
    let input_normal: Vec<[f32; 3]> = normals
        .iter()
        .map(|&n| {
            let l = norm(n);
            if l > 0.0 {
                n.map(|x| (x / l) as f32)
            } else {
                [0.0; 3]
            }
        })
        .collect();
    drop(normals);
    let input_pos = if o.criterion == Criterion::Distance {
        pos
    } else {
        drop(pos);
        Vec::new()
    };
    let mut s = State {
        o,
        planar,
        v: verts,
        tris,
        alive: vec![true; nt],
        vt,
        qe,
        changed_at: vec![0; nv],
        time: 0,
        lines,
        line_count,
        two_per_edge: twins.is_some(),
        plain_pricing: o.operator == Operator::EdgeCollapse
            && o.criterion == Criterion::Quadric
            && lengths.is_none(),
        cos_dev: o.max_normal_deviation_deg.to_radians().cos(),
        cos_min_angle: o.min_angle_deg.to_radians().cos(),
        cos_fold: MAX_FOLD_DEG.to_radians().cos(),
        input_normal,
        log: record.then(Vec::new),
        marks: std::cell::RefCell::new((vec![0; nv], 0)),
        absorbed: if o.criterion == Criterion::Distance {
            (0..nv as u32).map(|v| vec![v]).collect()
        } else {
            Vec::new()
        },
        input_pos,
        lengths,
    };
    // Costs relative to the squared diagonal, for the queue's single-precision order at any
    // scale of coordinates.
    let inv_diag = if diag > 0.0 { 1.0 / diag } else { 1.0 };
    let entry = |s: &State, a: u32, b: u32| {
        let (a, b) = key(a, b);
        s.cost(a, b)
            .map(|c| Entry::new(c * inv_diag * inv_diag, a, b, s.time))
    };
    let mut first = Vec::with_capacity(3 * nt / 2 + 3);
    for_each_edge(mesh, twins.as_deref(), |a, b, _| {
        first.extend(entry(&s, a, b))
    });
    drop(twins);
    let mut queue = Queue::new(first);
    let push = |s: &State, queue: &mut Queue, a: u32, b: u32| {
        if let Some(e) = entry(s, a, b) {
            queue.push(e);
        }
    };
    let mut count = nt;
    let mut error = 0.0f64;
    let mut collapses = 0;
    // The queue's size after its last pass that dropped stale entries.
    let mut kept = queue.len();
    let mut reporter = super::run::Reporter::new(nt, goal);
    let mut cancelled = false;
    while count > goal {
        if !reporter.keep_going(count, progress) {
            cancelled = true;
            break;
        }
        let Some(e) = queue.pop(|e| s.is_current(e)) else {
            break;
        };
        if !s.is_current(&e) {
            continue;
        }
        // The next entry's ends are read after this collapse: asked for now, their misses
        // overlap this one's work.
        if let Some(later) = queue.peek_later() {
            s.prefetch_edge(later.a, later.b);
        }
        if let Some(next) = queue.peek() {
            s.prefetch_edge(next.a, next.b);
            s.prefetch_fans(next.a, next.b);
        }
        let (a, b) = (e.a, e.b);
        let Some(plan) = s.plan(a, b) else {
            continue;
        };
        if plan.error > max_error {
            // The errors grow along the queue only roughly (costs may be weighted): skip this
            // one and keep looking.
            continue;
        }
        if !s.valid(&plan) {
            continue;
        }
        count -= s.apply(&plan);
        if let Some(last) = s.log.as_mut().and_then(|l| l.last_mut()) {
            last.count_after = count;
        }
        collapses += 1;
        error = error.max(plan.error);
        let k = plan.keep;
        let around = s.neighbours(k);
        for &x in &around {
            s.prefetch_record(x);
        }
        for x in around {
            push(&s, &mut queue, k, x);
        }
        // Every collapse leaves the entries of its edges stale in the queue. Dropping them
        // all once it holds two entries per remaining triangle keeps it near the mesh's size
        // (a fifth faster on the bunny than at four), and changes nothing popped. At least
        // count / 2 pushes between two passes, against at most some 3 * count live entries
        // kept, bound their cost per push.
        if queue.len() > 2 * count.max(4096) && queue.len() >= kept + count / 2 {
            queue.retain(|e| s.is_current(e));
            kept = queue.len();
        }
    }
    // The queue keeps the capacity of its largest moment: freed before the output is made,
    // where a light simplification peaks (bunny-loop2 at 99.9999 %: 272 MB to 229 MB, with the
    // copies above).
    drop(queue);
    debug_assert!(planar || faces_along_gathered(&s));
    let pos: Vec<[f64; 3]> = s.v.iter().map(|v| v.pos).collect();
    let result = super::run::assemble(
        dim,
        &pos,
        &s.tris,
        &s.alive,
        &s.vt,
        super::run::relative(error, diag),
        collapses,
    );
    (result, s.log, cancelled)
}

/// Whether every live triangle that a collapse moved faces along the orientation gathered at
/// its corners, as each collapse checked it (up to the rounding of the sums' order): a
/// triangle is checked whenever one of its corners merges.
fn faces_along_gathered(s: &State) -> bool {
    (0..s.tris.len()).all(|t| {
        let tri = s.tris[t];
        if !s.alive[t] || tri.iter().all(|&v| s.changed_at[v as usize] == 0) {
            return true;
        }
        let [a, b, c] = tri.map(|v| s.v[v as usize].pos);
        let n = cross(sub(b, a), sub(c, a)).map(|x| x as f32);
        let g = tri.map(|v| s.v[v as usize].gathered);
        let g = [0, 1, 2].map(|i| g[0][i] + g[1][i] + g[2][i]);
        let d = n[0] * g[0] + n[1] * g[1] + n[2] * g[2];
        let scale =
            (n.iter().map(|x| x * x).sum::<f32>() * g.iter().map(|x| x * x).sum::<f32>()).sqrt();
        d >= -1e-5 * scale
    })
}

/// Locks the vertices whose triangles form more than one fan (pinch points): the link
/// condition assumes a disk or half-disk around each vertex.
fn lock_pinched<F: std::ops::Deref<Target = [u32]>>(
    tris: &[[u32; 3]],
    twins: Option<&[u32]>,
    vt: &[F],
    locked: &mut [bool],
) {
    let fans =
        twins.map(|t| crate::mesh::connectivity::Connectivity::from_twins(tris, vt.len(), t));
    for (v, ts) in vt.iter().enumerate() {
        if ts.len() < 2 || locked[v] {
            continue;
        }
        if let Some(c) = &fans {
            locked[v] |= !c.is_one_fan(v);
            continue;
        }
        let mut uf = UnionFind::new(ts.len());
        for i in 0..ts.len() {
            for j in i + 1..ts.len() {
                let (a, b) = (tris[ts[i] as usize], tris[ts[j] as usize]);
                let share = a
                    .iter()
                    .filter(|&&x| x != v as u32 && b.contains(&x))
                    .count();
                if share > 0 {
                    uf.union(i as u32, j as u32);
                }
            }
        }
        let root = uf.find(0);
        if (1..ts.len() as u32).any(|i| uf.find(i) != root) {
            locked[v] = true;
        }
    }
}

/// Calls `f` with the ends of every undirected edge (as its first half-edge runs) and its
/// half-edges: from the twins (one or two, by half-edge), or from the edge grouping where the
/// mesh has none (a non-manifold edge, or two triangles that turn the same way across one).
fn for_each_edge(mesh: &TriMesh, twins: Option<&[u32]>, mut f: impl FnMut(u32, u32, &[u32])) {
    let tris = mesh.triangles();
    match twins {
        Some(twin) => {
            // By triangle and side, so that the ends come without dividing half-edge indices.
            for (t, (tri, tw)) in tris.iter().zip(twin.chunks_exact(3)).enumerate() {
                for i in 0..3 {
                    let h = (3 * t + i) as u32;
                    let (a, b) = (tri[i], tri[(i + 1) % 3]);
                    if tw[i] == crate::mesh::NONE {
                        f(a, b, &[h]);
                    } else if h < tw[i] {
                        f(a, b, &[h, tw[i]]);
                    }
                }
            }
        }
        None => EdgeGroups::new(mesh)
            .iter()
            .for_each(|g| f(origin(tris, g[0]), target(tris, g[0]), g)),
    }
}

fn check_options(mesh: &TriMesh, o: &SimplifyOptions) -> Result<()> {
    if o.target_triangles == 0 && o.target_ratio == 0.0 && o.max_error == 0.0 {
        return Err(Error::invalid_argument(
            "no stop criterion: set target_triangles, target_ratio or max_error",
        ));
    }
    if o.criterion == Criterion::Distance && o.operator == Operator::VertexRemoval {
        return Err(Error::invalid_argument(
            "the distance criterion prices collapses; vertex removal prices by plane distance",
        ));
    }
    if o.target_triangles > mesh.num_triangles() {
        return Err(Error::invalid_argument(format!(
            "target_triangles is {}, more than the input's {} triangles",
            o.target_triangles,
            mesh.num_triangles()
        )));
    }
    if !(0.0..=1.0).contains(&o.target_ratio) {
        return Err(Error::invalid_argument(format!(
            "target_ratio is {}; it must be in [0, 1]",
            o.target_ratio
        )));
    }
    for (name, v) in [
        ("max_error", o.max_error),
        ("feature_angle_deg", o.feature_angle_deg),
        ("min_angle_deg", o.min_angle_deg),
    ] {
        if !(v.is_finite() && v >= 0.0) {
            return Err(Error::invalid_argument(format!(
                "{name} is {v}; it must be finite and >= 0"
            )));
        }
    }
    if !(o.max_normal_deviation_deg > 0.0 && o.max_normal_deviation_deg <= 180.0) {
        return Err(Error::invalid_argument(format!(
            "max_normal_deviation_deg is {}; it must be in (0, 180]",
            o.max_normal_deviation_deg
        )));
    }
    if o.min_angle_deg >= 60.0 {
        return Err(Error::invalid_argument(format!(
            "min_angle_deg is {}; it must be below 60",
            o.min_angle_deg
        )));
    }
    if let Some(&v) = o
        .locked
        .iter()
        .find(|&&v| v as usize >= mesh.num_vertices())
    {
        return Err(Error::invalid_argument(format!(
            "locked vertex {v} is out of range (the mesh has {} vertices)",
            mesh.num_vertices()
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The branch-free corner tests answer as the searches they replace, and the fan
    /// compaction keeps the live triangles in their order.
    #[test]
    fn corner_tests_agree_with_searches() {
        let t = [7, 3, 9];
        for v in 0..12 {
            assert_eq!(has(t, v), t.contains(&v), "{v}");
        }
        for (i, &v) in t.iter().enumerate() {
            assert_eq!(corner_of(t, v), i);
        }
        let mut fan: Fan = [4, 0, 5, 2, 1].into_iter().collect();
        keep_alive(&mut fan, &[true, false, true, false, true, false]);
        assert_eq!(fan.as_slice(), &[4, 0, 2]);
    }

    /// Near the end of the counter every mark is cleared, so the next epochs meet no old
    /// mark; elsewhere epochs only grow.
    #[test]
    fn epochs_never_wrap_onto_old_marks() {
        let mut marks = (vec![u32::MAX - 1, 7, 0], u32::MAX - 1);
        assert_eq!(fresh_epochs(&mut marks, 2), 2);
        assert_eq!(marks.0, vec![0, 0, 0]);
        assert_eq!(fresh_epochs(&mut marks, 1), 3);
        let mut marks = (vec![5], 10);
        assert_eq!(fresh_epochs(&mut marks, 2), 12);
        assert_eq!(marks.0, vec![5]);
    }

    /// The fan walk through twins and the grouping of a vertex's triangles by shared edges lock
    /// the same vertices: the apex where two fans touch, and no other, on closed, open and
    /// pinched surfaces.
    #[test]
    fn pinch_points_by_fan_walk_agree_with_the_grouping() {
        // Two square pyramids without bases, sharing their apex 0: a pinch point.
        let mut c = vec![0.0, 0.0, 0.0];
        let mut t = Vec::new();
        for (side, z) in [(0u32, 1.0), (1, -1.0)] {
            let base = 1 + 4 * side;
            for i in 0..4u32 {
                let a = std::f64::consts::FRAC_PI_2 * i as f64;
                c.extend([a.cos(), a.sin(), z]);
                let (p, q) = (base + i, base + (i + 1) % 4);
                t.push(if side == 0 { [0, p, q] } else { [0, q, p] });
            }
        }
        let pinched = TriMesh::new(3, c, t).unwrap();
        let open = grid(4, 4, 0.3);
        let octahedron = octahedron();
        for (m, expect) in [(&pinched, Some(0)), (&open, None), (&octahedron, None)] {
            let tris = m.triangles();
            let vt = crate::mesh::edges::vertex_triangles(tris, m.num_vertices());
            let twins = m.twins_once().expect("consistent surfaces have twins");
            let mut by_walk = vec![false; m.num_vertices()];
            let mut by_grouping = vec![false; m.num_vertices()];
            lock_pinched(tris, Some(&twins), &vt, &mut by_walk);
            lock_pinched(tris, None, &vt, &mut by_grouping);
            assert_eq!(by_walk, by_grouping);
            let locked: Vec<usize> = (0..by_walk.len()).filter(|&v| by_walk[v]).collect();
            assert_eq!(locked, expect.into_iter().collect::<Vec<_>>());
        }
    }

    /// A tetrahedron's edges pass the link condition on vertices, but any collapse would fold
    /// it to one triangle twice: nothing collapses, with either operator; an octahedron loses
    /// vertices down to a tetrahedron and no further.
    #[test]
    fn a_tetrahedron_is_as_simple_as_a_closed_surface_gets() {
        let tetrahedron = TriMesh::new(
            3,
            vec![0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
            vec![[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]],
        )
        .unwrap();
        for operator in [Operator::EdgeCollapse, Operator::HalfEdgeCollapse] {
            let o = SimplifyOptions {
                target_triangles: 2,
                operator,
                ..Default::default()
            };
            let s = simplify(&tetrahedron, &o).unwrap();
            assert_eq!(s.num_collapses, 0);
            assert_eq!(s.mesh.num_triangles(), 4);
        }
        let octahedron = octahedron();
        let o = SimplifyOptions {
            target_triangles: 2,
            max_normal_deviation_deg: 180.0,
            ..Default::default()
        };
        let s = simplify(&octahedron, &o).unwrap();
        let t = crate::topology(&s.mesh);
        assert!(s.mesh.num_triangles() >= 4, "{}", s.mesh.num_triangles());
        assert!(t.is_manifold && t.genus == Some(0) && t.num_boundary_loops == 0);
    }

    fn octahedron() -> TriMesh {
        TriMesh::new(
            3,
            vec![
                1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0,
                0.0, -1.0,
            ],
            vec![
                [0, 2, 4],
                [2, 1, 4],
                [1, 3, 4],
                [3, 0, 4],
                [2, 0, 5],
                [1, 2, 5],
                [3, 1, 5],
                [0, 3, 5],
            ],
        )
        .unwrap()
    }

    fn grid(w: usize, h: usize, bump: f64) -> TriMesh {
        let mut c = Vec::new();
        for j in 0..=h {
            for i in 0..=w {
                let (x, y) = (i as f64 / w as f64, j as f64 / h as f64);
                c.extend([x, y, bump * (x * 3.0).sin() * (y * 2.0).cos()]);
            }
        }
        let mut t = Vec::new();
        for j in 0..h as u32 {
            for i in 0..w as u32 {
                let a = j * (w as u32 + 1) + i;
                let (b, cc, d) = (a + 1, a + w as u32 + 2, a + w as u32 + 1);
                t.push([a, b, cc]);
                t.push([a, cc, d]);
            }
        }
        TriMesh::new(3, c, t).unwrap()
    }

    #[test]
    fn flat_grid_simplifies_without_error() {
        let m = grid(20, 20, 0.0);
        let o = SimplifyOptions {
            target_triangles: 50,
            ..Default::default()
        };
        let s = simplify(&m, &o).unwrap();
        assert!(s.mesh.num_triangles() <= 60, "{}", s.mesh.num_triangles());
        assert!(s.error < 1e-12);
        let t0 = crate::topology(&m);
        let t1 = crate::topology(&s.mesh);
        assert_eq!(
            (t1.num_boundary_loops, t1.genus, t1.is_manifold),
            (t0.num_boundary_loops, t0.genus, t0.is_manifold)
        );
        // The square's corners survive (they are ends of boundary lines meeting at an angle
        // only through the quadrics; with the boundary locked they stay exactly).
        let locked = SimplifyOptions {
            lock_boundary: true,
            ..o
        };
        let s = simplify(&m, &locked).unwrap();
        let b0: usize = crate::mesh::boundary_vertices(&m)
            .iter()
            .filter(|&&b| b)
            .count();
        let b1: usize = crate::mesh::boundary_vertices(&s.mesh)
            .iter()
            .filter(|&&b| b)
            .count();
        assert_eq!(b0, b1);
    }

    #[test]
    fn half_edge_collapse_keeps_input_positions() {
        let m = grid(15, 12, 0.2);
        let o = SimplifyOptions {
            target_ratio: 0.3,
            operator: Operator::HalfEdgeCollapse,
            ..Default::default()
        };
        let s = simplify(&m, &o).unwrap();
        for (v, &orig) in s.vertex_origin.iter().enumerate() {
            assert_eq!(s.mesh.point(v), m.point(orig as usize));
        }
        assert!(s.mesh.num_triangles() as f64 <= 0.3 * m.num_triangles() as f64 + 4.0);
    }

    #[test]
    fn error_bound_stops_early_and_bad_options_fail() {
        let m = grid(20, 20, 0.3);
        let o = SimplifyOptions {
            max_error: 1e-4,
            ..Default::default()
        };
        let s = simplify(&m, &o).unwrap();
        assert!(s.error <= 1e-4);
        assert!(s.mesh.num_triangles() > 100);
        assert!(simplify(&m, &SimplifyOptions::default()).is_err());
        let bad = SimplifyOptions {
            target_ratio: 1.5,
            ..Default::default()
        };
        assert!(
            simplify(&m, &bad)
                .unwrap_err()
                .message()
                .contains("target_ratio")
        );
        let bad = SimplifyOptions {
            target_ratio: 0.5,
            locked: vec![100_000],
            ..Default::default()
        };
        assert!(
            simplify(&m, &bad)
                .unwrap_err()
                .message()
                .contains("locked vertex")
        );
    }
}
