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
//! The parts, by module: `setup` builds the quadrics of the triangles' planes, of the vertices'
//! tangent planes (which price a needle's tip by how far it slides) and of the boundary and
//! feature lines, and finds the vertices that never move; `pricing` finds each
//! collapse's position and cost; `validity` refuses any collapse that would break the mesh
//! (the graph stays simple and manifold, no triangle folds over, flips or degenerates, lines
//! and locks hold, so genus and boundary loops are kept unless holes may close); this module
//! holds the state, makes the collapses and runs the queue; `progressive` records the
//! collapses for levels of detail. On a large mesh the setup and the first pricing are shared
//! out over the threads (`parallel`), each piece in a fixed order, and from some thousands of
//! triangles the mesh is cut in two halves that collapse side by side up to near the goal
//! (`halves`); the result never depends on the number of threads.

// Several arrays indexed by the same vertex are walked together.
#![allow(clippy::needless_range_loop)]

use super::compact::compact;
use super::heap::{Entry, Queue};
use super::helper::with_helper;
use super::marks::Marks;
use super::options::{Operator, Simplified, SimplifyOptions, check_options};
use super::prefetch::prefetch;
use super::pricing::Plan;
use super::progressive::Record;
use super::quadric::{ErrorQuadrics, Quadric};
use super::setup::{for_each_edge, map_edges};
use super::validity::{Refusal, Refusals, faces_along_gathered};
use crate::error::{Error, Result};
use crate::mesh::TriMesh;
use std::collections::HashSet;

/// What pricing a collapse reads of a vertex, in one place: two vertices' cache lines per
/// price rather than eight (on a million-triangle mesh the prices wait on memory).
/// In this order and aligned to a cache line, the second line holds the quadric's tail, the
/// orientation and the position: the checks, which read a neighbour's position and
/// orientation, read one line of it (a separate array of orientations made the bunny's run
/// 7 % slower, this 2-4 %).
#[derive(Debug, Clone, Copy)]
#[repr(C, align(64))]
pub(super) struct Vert {
    pub(super) q: Quadric,
    /// The input surface's orientation around the vertex: the input triangles' normals, by
    /// area, summed at their corners and, through the collapses, over the input vertices the
    /// vertex gathered. Single precision: only the sign of a dot product is read.
    pub(super) gathered: [f32; 3],
    pub(super) pos: [f64; 3],
    pub(super) locked: bool,
    /// On the boundary or on a feature line now (free again once its last line edge collapsed).
    pub(super) constrained: bool,
    /// Holds a line's planes, now or since an earlier collapse: its error quadric is kept apart
    /// from its pricing one (see [`ErrorQuadrics`]).
    pub(super) lined: bool,
    /// In a half of a cut mesh, on the seam or next to it: no edge of it collapses there (see
    /// `halves`).
    pub(super) frozen: bool,
}

/// A vertex's triangles, held inline up to fourteen, so that walking a fan reads one list
/// where it sits rather than through a pointer. A kept vertex briefly holds both fans (eight
/// and more triangles at a valence of six); at eight inline, the spills to the allocator cost
/// 2 % of the bunny's instructions. Fourteen fill one cache line with the length, and the
/// alignment puts each fan on a line of its own: at twelve, unaligned, most fans straddled two,
/// and reading them was a quarter of the collapse loop's time on the bunny.
#[derive(Debug, Clone, Default)]
#[repr(C, align(64))]
pub(super) struct Fan(smallvec::SmallVec<[u32; FAN_INLINE]>);
/// The triangles a [`Fan`] holds inline.
const FAN_INLINE: usize = 14;

impl Fan {
    pub(super) fn push(&mut self, t: u32) {
        self.0.push(t);
    }

    pub(super) fn reserve(&mut self, n: usize) {
        self.0.reserve(n);
    }

    pub(super) fn truncate(&mut self, n: usize) {
        self.0.truncate(n);
    }
}

impl std::ops::Deref for Fan {
    type Target = [u32];
    fn deref(&self) -> &[u32] {
        &self.0
    }
}

impl std::ops::DerefMut for Fan {
    fn deref_mut(&mut self) -> &mut [u32] {
        &mut self.0
    }
}

impl<'a> IntoIterator for &'a Fan {
    type Item = &'a u32;
    type IntoIter = std::slice::Iter<'a, u32>;
    fn into_iter(self) -> Self::IntoIter {
        self.0.iter()
    }
}

/// A run's working state: the mesh as the collapses leave it, each vertex's quadrics and
/// constraints, and what the checks compare with.
pub(super) struct State<'a> {
    pub(super) o: &'a SimplifyOptions,
    pub(super) planar: bool,
    /// Each vertex's pricing data, together.
    pub(super) v: Vec<Vert>,
    pub(super) tris: Vec<[u32; 3]>,
    pub(super) alive: Vec<bool>,
    /// The triangles around each vertex.
    pub(super) vt: Vec<Fan>,
    pub(super) qe: ErrorQuadrics,
    /// The number of collapses made when each vertex last moved or went; a queue entry priced
    /// before that is out of date.
    pub(super) changed_at: Vec<u32>,
    /// Collapses made.
    pub(super) time: u32,
    /// Boundary and feature edges, (low, high).
    pub(super) lines: HashSet<(u32, u32)>,
    /// The lines at each vertex: it is constrained while there is one.
    pub(super) line_count: Vec<u32>,
    /// Every edge has one or two triangles (the input had twins).
    pub(super) two_per_edge: bool,
    /// Edge collapse by quadric cost, outside remeshing: the common case `plan` takes first.
    pub(super) plain_pricing: bool,
    pub(super) cos_dev: f64,
    /// The cosine of the smallest angle a collapse may make.
    pub(super) cos_min_angle: f64,
    /// Its sine.
    pub(super) sin_min_angle: f64,
    /// The cosine of [`MAX_FOLD_DEG`](super::validity::MAX_FOLD_DEG).
    pub(super) cos_fold: f64,
    /// The input normal of each triangle slot: a triangle keeps its slot through collapses, so
    /// this is the input surface's orientation where it lies.
    /// Unit length in single precision: it only ever gives the sign of a dot product with a
    /// turned normal, and half the memory is half the cache misses on a large mesh.
    pub(super) input_normal: Vec<[f32; 3]>,
    /// The collapses made, when a progressive record is wanted.
    pub(super) log: Option<Vec<Record>>,
    /// Per-vertex marks for neighbour sets.
    pub(super) marks: Marks,
    /// The input vertices gathered into each vertex (for the distance criterion).
    pub(super) absorbed: Vec<Vec<u32>>,
    /// For each input vertex (under the distance criterion), a live triangle of its gatherer's
    /// fan (the nearest it when last looked for) and the squared distance to that triangle
    /// where it now lies. A collapse prices a point from there: where the triangle stays, no
    /// search can find the point farther from the fan.
    pub(super) nearest: Vec<(u32, f64)>,
    /// The input positions.
    pub(super) input_pos: Vec<[f64; 3]>,
    /// Remeshing mode (shortest, longest): only edges shorter than the first collapse, shortest
    /// first, to their midpoint, and no edge may come out longer than the second.
    pub(super) lengths: Option<(f64, f64)>,
    /// The input's pinch points (see `setup`), which stay where they are, and so stay pinch
    /// points: no collapse makes one.
    pub(super) pinched: Vec<bool>,
}

/// An undirected edge's key: its ends, lower first.
pub(super) fn key(a: u32, b: u32) -> (u32, u32) {
    (a.min(b), a.max(b))
}

// Fan walks test every triangle of a fan for a corner, and which corner matches (if any) is as
// good as random: tested with early exits, these tests and the marks below made a third of the
// run's mispredicted branches (the bunny to 10 %). The helpers below decide without branching.

/// Whether triangle `t` has corner `v`.
#[inline]
pub(super) fn has(t: [u32; 3], v: u32) -> bool {
    (t[0] == v) | (t[1] == v) | (t[2] == v)
}

/// The index of corner `v` in `t`, which holds it.
#[inline]
pub(super) fn corner_of(t: [u32; 3], v: u32) -> usize {
    debug_assert!(has(t, v));
    (t[1] == v) as usize | ((t[2] == v) as usize) << 1
}

/// Drops the triangles `gone` (one or two; `u32::MAX` for none) from `fan`, keeping the others
/// in their order.
fn drop_from(fan: &mut Fan, gone: [u32; 2]) {
    let kept = compact(fan, |&t| (t != gone[0]) & (t != gone[1]));
    fan.truncate(kept);
}

impl State<'_> {
    /// The corner of triangle `t` (which holds edge (k, r)) across that edge: its corners are
    /// distinct, so the other two cancel out of their exclusive or.
    pub(super) fn across(&self, t: u32, k: u32, r: u32) -> u32 {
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
    pub(super) fn is_current(&self, e: &Entry) -> bool {
        (self.changed_at[e.a as usize] <= e.time) & (self.changed_at[e.b as usize] <= e.time)
    }

    /// The vertices joined to `v`, held inline up to sixteen (this runs after every collapse).
    pub(super) fn neighbours(&self, v: u32) -> smallvec::SmallVec<[u32; 16]> {
        self.neighbours_by(v, &self.marks)
    }

    /// [`neighbours`](Self::neighbours) through the marks `marks`: a thread that reads the
    /// state beside another brings its own. The state's marks are its own thread's; two
    /// threads taking epochs from one set at once could take the same one, or overwrite each
    /// other's marks, and so miss a neighbour or list one twice.
    pub(super) fn neighbours_by(&self, v: u32, marks: &Marks) -> smallvec::SmallVec<[u32; 16]> {
        let epoch = marks.fresh(1);
        let fan = &self.vt[v as usize];
        marks.set(v, epoch);
        // Every corner is written, and counted only where it is new (`v` counts as seen). At
        // most two new corners a triangle: the last write is at most at twice the fan's size
        // (inline up to a fan of FAN_INLINE).
        let mut buf: smallvec::SmallVec<[u32; 2 * FAN_INLINE + 1]> =
            smallvec::smallvec![0; 2 * fan.len() + 1];
        let slots: &mut [u32] = &mut buf;
        let mut len = 0;
        for &t in fan {
            for x in self.tris[t as usize] {
                let fresh = marks.get(x) != epoch;
                marks.set(x, epoch);
                slots[len] = x;
                len += fresh as usize;
            }
        }
        smallvec::SmallVec::from_slice(&slots[..len])
    }

    /// The orientation the merged vertex gathers from `k` and `r`.
    pub(super) fn gathered_by(&self, k: u32, r: u32) -> [f32; 3] {
        let (gk, gr) = (self.v[k as usize].gathered, self.v[r as usize].gathered);
        [0, 1, 2].map(|i| gk[i] + gr[i])
    }

    pub(super) fn apply(&mut self, p: &Plan) -> usize {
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
        let moved: Fan = std::mem::take(&mut self.vt[r as usize]);
        let logging = self.log.is_some();
        let (mut changed, mut dead) = (Vec::new(), Vec::new());
        // A fan lists live triangles only (a triangle leaves its corners' fans as it dies), so
        // every triangle of r's that holds k dies now: one or two, as the checks let a collapse
        // through only there.
        let (mut gone, mut died) = ([u32::MAX; 2], 0);
        self.vt[k as usize].reserve(moved.len());
        for &t in &moved {
            let tri = &mut self.tris[t as usize];
            debug_assert!(self.alive[t as usize]);
            if has(*tri, k) {
                self.alive[t as usize] = false;
                gone[died] = t;
                died += 1;
                if logging {
                    dead.push((t, *tri));
                }
            } else {
                *tri = tri.map(|v| if v == r { k } else { v });
                self.vt[k as usize].push(t);
                if logging {
                    changed.push(t);
                }
            }
        }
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
        // Only the corners of the triangles that died list them: k, r (whose fan went) and the
        // vertices across the edge. They are dropped by name: testing each triangle of those
        // fans for life read a flag from memory for each.
        for &t in &gone[..died] {
            let x = self.across(t, k, r);
            drop_from(&mut self.vt[x as usize], gone);
        }
        drop_from(&mut self.vt[k as usize], gone);
        for x in carried {
            self.lines.remove(&key(r, x));
            self.line_count[x as usize] -= 1;
            if x != k && self.lines.insert(key(k, x)) {
                self.line_count[k as usize] += 1;
                self.line_count[x as usize] += 1;
            }
        }
        // The hole's two other sides are one interior edge now, a line no more.
        if let Some(w) = p.closes {
            if self.lines.remove(&key(k, w)) {
                self.line_count[k as usize] -= 1;
                self.line_count[w as usize] -= 1;
            }
            self.v[w as usize].constrained = self.line_count[w as usize] > 0;
        }
        self.v[k as usize].pos = p.pos;
        let (vk, vr) = (&self.v[k as usize], &self.v[r as usize]);
        self.qe.merge((k, &vk.q, vk.lined), (r, &vr.q, vr.lined));
        let (q, lined) = (vk.q.add(&vr.q), vk.lined | vr.lined);
        self.v[k as usize].gathered = self.gathered_by(k, r);
        self.v[k as usize].q = q;
        self.v[k as usize].lined = lined;
        // Only a collapse with a constrained end, or one that closes a hole, changes the kept
        // end's lines (elsewhere its line count, a cache miss on a large mesh, is not read): an
        // open line's end that went along it leaves the line shorter, and the last edge's
        // leaves a free vertex.
        if self.v[k as usize].constrained || self.v[r as usize].constrained || p.closes.is_some() {
            self.v[k as usize].constrained = self.line_count[k as usize] > 0;
        }
        if !self.absorbed.is_empty() {
            let moved = std::mem::take(&mut self.absorbed[r as usize]);
            self.absorbed[k as usize].extend(moved);
            self.renew_nearest(k);
        }
        self.time += 1;
        self.changed_at[k as usize] = self.time;
        self.changed_at[r as usize] = self.time;
        died
    }
}

/// How a run of collapses stands.
pub(super) struct Tally {
    /// Triangles left.
    pub(super) count: usize,
    /// The largest error of a collapse made.
    pub(super) error: f64,
    pub(super) collapses: usize,
    /// The queue's size after its last pass that dropped stale entries.
    pub(super) kept: usize,
}

impl Tally {
    /// Before any collapse of `count` triangles.
    pub(super) fn new(count: usize) -> Self {
        Tally {
            count,
            error: 0.0,
            collapses: 0,
            kept: 0,
        }
    }
}

/// Where a run of collapses stops, and how its costs are keyed.
#[derive(Debug, Clone, Copy)]
pub(super) struct Limits {
    /// The triangle count to stop at.
    pub(super) goal: usize,
    /// Entries keyed above this wait (for a later run).
    pub(super) bound: u32,
    /// No collapse of a larger error is made.
    pub(super) max_error: f64,
    /// One over the bounding box's diagonal, which costs are divided by twice.
    pub(super) inv_diag: f64,
}

impl Limits {
    /// The limits of a run under `o` on `count` triangles whose bounding box has diagonal
    /// `diag`: its goal and error bound, and no cost bound.
    pub(super) fn of_run(o: &SimplifyOptions, count: usize, diag: f64) -> Self {
        Limits {
            goal: o.target_count(count),
            bound: u32::MAX,
            max_error: super::run::max_error(o, diag),
            // Costs relative to the squared diagonal, for the queue's single-precision order
            // at any scale of coordinates.
            inv_diag: if diag > 0.0 { 1.0 / diag } else { 1.0 },
        }
    }

    /// The queue entry of edge (a, b) priced at `cost` after `time` collapses.
    pub(super) fn priced(&self, cost: f64, a: u32, b: u32, time: u32) -> Entry {
        Entry::new(cost * self.inv_diag * self.inv_diag, a, b, time)
    }

    /// The queue entry of edge (a, b) of `s`, if it may collapse.
    pub(super) fn entry(&self, s: &State, a: u32, b: u32) -> Option<Entry> {
        let (a, b) = key(a, b);
        s.cost(a, b).map(|c| self.priced(c, a, b, s.time))
    }
}

/// Collapses the cheapest edges of `queue` in turn until `t.count` is down to `lim.goal`, the
/// next entry is dearer than `lim.bound` or none is left; true when `keep_going`, asked with
/// the count before each collapse, said stop.
pub(super) fn drain(
    s: &mut State,
    queue: &mut Queue,
    t: &mut Tally,
    lim: &Limits,
    keep_going: &mut impl FnMut(usize) -> bool,
) -> bool {
    while t.count > lim.goal {
        if !keep_going(t.count) {
            return true;
        }
        // Stale entries come off without a word to `keep_going`: the count is the same
        // (late in a run, up to fifteen of them a collapse).
        let Some(e) = queue.pop_current(|e| s.is_current(e)) else {
            break;
        };
        if e.key() > lim.bound {
            queue.push(e);
            break;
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
        let Some(mut plan) = s.plan(a, b) else {
            continue;
        };
        if plan.error > lim.max_error {
            // The errors grow along the queue only roughly (costs may be weighted): skip this
            // one and keep looking.
            continue;
        }
        if let Err(refusal) = s.check(&mut plan) {
            // Another position of the same collapse may pass (not where the edge itself
            // failed): taken while no dearer than the next entry, else queued at its cost, to
            // be found again in its turn (the next entry is no cheaper than this one's key, so
            // one that comes back is taken).
            if refusal == Refusal::Edge {
                continue;
            }
            let mut refused = Refusals::from_elem(refusal, 1);
            let Some(other) = s
                .other_positions(&plan)
                .into_iter()
                .find(|o| s.check_again(o, &mut refused))
                .map(|o| s.with_error(o))
            else {
                continue;
            };
            let later = lim.priced(other.cost, a, b, s.time);
            if queue.peek().is_some_and(|n| !later.no_dearer_than(n)) {
                queue.push(later);
                continue;
            }
            if other.error > lim.max_error {
                continue;
            }
            plan = other;
        }
        t.count -= s.apply(&plan);
        if let Some(last) = s.log.as_mut().and_then(|l| l.last_mut()) {
            last.count_after = t.count;
        }
        t.collapses += 1;
        t.error = t.error.max(plan.error);
        let k = plan.keep;
        let around = s.neighbours(k);
        for &x in &around {
            s.prefetch_record(x);
        }
        for x in around {
            if let Some(e) = lim.entry(s, k, x) {
                queue.push(e);
            }
        }
        // Every collapse leaves the entries of its edges stale in the queue. Dropping them
        // all once it holds two entries per remaining triangle keeps it near the mesh's size
        // (a fifth faster on the bunny than at four), and changes what pops only among equal
        // costs (the heap of the latest pushes is rebuilt). At least count / 2 pushes between
        // two passes, against at most some 3 * count live entries kept, bound their cost per
        // push. Small queues too: from 512 entries rather than 8192, fandisk's halves, whose
        // late rounds popped 7 to 15 stale entries a collapse, make 0.9 % fewer instructions.
        let count = t.count;
        if queue.len() > 2 * count.max(256) && queue.len() >= t.kept + count / 2 {
            queue.retain(|e| s.is_current(e));
            t.kept = queue.len();
        }
    }
    false
}

/// Simplifies `mesh` (2D or 3D) by edge collapses until the target triangle count, ratio or
/// error is reached, whichever comes first. Under edge and half-edge collapse, degenerate caps
/// (a corner exactly inside the opposite side) are flipped away first, which leaves the
/// surface as it was: the checks could compare nothing with them, and would hold every edge
/// at their corners.
///
/// From 50 000 triangles, the setup and the first pricing run on as many threads as the process
/// may run at once (`UMESH_NUM_THREADS` sets their number); from 8192, edge and half-edge
/// collapses run in two halves side by side, on two threads, up to near the target (unless
/// [`SimplifyOptions::single_queue`]), and the setup too is shared out. The threads are
/// started and ended within the call (the work of any that the system does not start runs on
/// the calling thread); the result is the same, bit for bit, whatever their number.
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
pub(super) fn run(
    mesh: &TriMesh,
    o: &SimplifyOptions,
    progress: &mut dyn FnMut(f64) -> bool,
    record: bool,
    lengths: Option<(f64, f64)>,
) -> (Simplified, Option<Vec<Record>>, bool) {
    let nt = mesh.num_triangles();
    // A run that is cut in halves has two threads at work anyway: its setup goes on both too
    // (fandisk and the rocker-arm 4 to 6 % faster).
    let parallel = super::parallel::shared_out(nt)
        || super::halves::may_cut(o, nt, o.target_count(nt), record, lengths);
    run_on(mesh, o, progress, record, lengths, parallel)
}

/// [`run`], its setup and first pricing on all threads where `parallel` (the result is the
/// same either way).
fn run_on(
    mesh: &TriMesh,
    o: &SimplifyOptions,
    progress: &mut dyn FnMut(f64) -> bool,
    record: bool,
    lengths: Option<(f64, f64)>,
    parallel: bool,
) -> (Simplified, Option<Vec<Record>>, bool) {
    let nt = mesh.num_triangles();
    let mut reporter = super::run::Reporter::new(nt, o.target_count(nt));
    let mut keep_going = |count: usize| reporter.keep_going(count, progress);
    // The setup and the halves on two threads where `parallel`: one kept for both (see
    // `helper`), and ended before the one queue that finishes.
    let (mut s, mut t, lim, diag, first, mut cancelled) = with_helper(parallel, || {
        // A mesh with degenerate caps starts from a copy with them flipped away (see `caps`),
        // which has as many triangles.
        let mut prepared = super::setup::prepare(mesh, parallel);
        let flipped;
        let mesh = match super::caps::flip_caps(mesh, &prepared.maybe_caps) {
            Some(f) => {
                flipped = f;
                prepared = super::setup::prepare(&flipped, parallel);
                &flipped
            }
            None => mesh,
        };
        let (mut s, twins, diag, cut) =
            super::setup::start(mesh, prepared, o, record, lengths, parallel);
        let lim = Limits::of_run(o, nt, diag);
        let mut t = Tally::new(nt);
        let cut = twins.as_deref().and_then(|tw| cut.map(|c| (c, tw)));
        if let Some((cut, twins)) = cut {
            // The halves collapse side by side up to near the goal (see `halves`); one queue
            // over the whole finishes.
            let (stopped, first) = super::halves::collapse_by_halves(
                &mut s,
                cut,
                twins,
                &lim,
                &mut t,
                &mut keep_going,
            );
            return (s, t, lim, diag, first, stopped);
        }
        // Every edge priced, on all threads where the pricing marks nothing (the distance
        // criterion's does, on the state's one set of marks).
        let first = if s.distance_priced() {
            let mut first = Vec::with_capacity(3 * nt / 2 + 3);
            for_each_edge(mesh, twins.as_deref(), |a, b, _| {
                first.extend(lim.entry(&s, a, b))
            });
            first
        } else {
            map_edges(mesh, twins.as_deref(), parallel, |a, b| lim.entry(&s, a, b))
        };
        (s, t, lim, diag, first, false)
    });
    let (dim, planar) = (mesh.dim(), s.planar);
    if !cancelled {
        let mut queue = Queue::new(first);
        t.kept = queue.len();
        cancelled = drain(&mut s, &mut queue, &mut t, &lim, &mut keep_going);
    }
    // The queue keeps the capacity of its largest moment: it is freed (at the end of `drain`'s
    // caller's block above) before the output is made, where a light simplification peaks
    // (bunny-loop2 at 99.9999 %: 272 MB to 229 MB, with the copies above).
    debug_assert!(planar || faces_along_gathered(&s));
    let pos: Vec<[f64; 3]> = s.v.iter().map(|v| v.pos).collect();
    let result = super::run::assemble(
        dim,
        &pos,
        &s.tris,
        &s.alive,
        &s.vt,
        super::run::relative(t.error, diag),
        t.collapses,
    );
    (result, s.log, cancelled)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simplify::test_meshes::{grid, octahedron};

    /// The setup and first pricing shared out over two and five threads make the same
    /// result, bit for bit, as in one thread: fandisk (two blocks of triangles)
    /// under the default options, with creases, area weighting, half-edge collapses and the
    /// distance criterion; and a bumpy grid with a boundary and a progressive record.
    #[test]
    fn shared_out_setup_changes_nothing() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../shared/data/meshes/fandisk.obj"
        );
        let fandisk = crate::io::read(path).unwrap();
        assert!(fandisk.num_triangles() > super::super::parallel::BLOCK);
        let base = SimplifyOptions {
            target_ratio: 0.1,
            ..Default::default()
        };
        let options = [
            base.clone(),
            SimplifyOptions {
                feature_angle_deg: 40.0,
                area_weighted: true,
                ..base.clone()
            },
            SimplifyOptions {
                operator: Operator::HalfEdgeCollapse,
                ..base.clone()
            },
            SimplifyOptions {
                criterion: super::super::options::Criterion::Distance,
                target_ratio: 0.5,
                ..base.clone()
            },
        ];
        let bumpy = grid(90, 60, 0.2);
        let cases = options
            .iter()
            .map(|o| (&fandisk, o, false))
            .chain([(&bumpy, &base, true)]);
        for (m, o, record) in cases {
            let on = |parallel| run_on(m, o, &mut |_| true, record, None, parallel);
            let (a, log_a, _) = on(false);
            for threads in [2, 5] {
                let (b, log_b, _) = super::super::parallel::with_threads(threads, || on(true));
                let what = format!("{threads} threads, {o:?}");
                assert_eq!(a.mesh.triangles(), b.mesh.triangles(), "{what}");
                let bits = |m: &TriMesh| m.coords().iter().map(|c| c.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(&a.mesh), bits(&b.mesh), "{what}");
                assert_eq!(a.vertex_origin, b.vertex_origin, "{what}");
                assert_eq!(a.triangle_origin, b.triangle_origin, "{what}");
                assert_eq!(a.error.to_bits(), b.error.to_bits(), "{what}");
                assert_eq!(format!("{log_a:?}"), format!("{log_b:?}"), "{what}");
            }
        }
    }

    /// Remeshing's collapses of two free ends go to the midpoint unless an end lies nearer the
    /// planes around the edge: a cone (height 0.3 over a base of radius 0.5) whose tip is cut
    /// finer than the length keeps its apex, which lies on every plane there (collapses to
    /// midpoints moved it down to 0.285).
    #[test]
    fn short_edges_collapse_onto_a_tip() {
        let n = 12;
        let ring = |r: f64, z: f64| {
            (0..n).flat_map(move |i| {
                let a = std::f64::consts::TAU * i as f64 / n as f64;
                [r * a.cos(), r * a.sin(), z]
            })
        };
        // The apex 0, a ring near it 1..=n (on the cone), the base's ring n+1..=2n and its
        // centre 2n+1.
        let mut coords = vec![0.0, 0.0, 0.3];
        coords.extend(ring(0.05, 0.27));
        coords.extend(ring(0.5, 0.0));
        coords.extend([0.0, 0.0, 0.0]);
        let mut tris = Vec::new();
        for i in 0..n as u32 {
            let j = (i + 1) % n as u32;
            let (u, v) = (1 + i, 1 + j);
            let (p, q) = (1 + n as u32 + i, 1 + n as u32 + j);
            tris.extend([[0, u, v], [u, p, q], [u, q, v], [2 * n as u32 + 1, q, p]]);
        }
        let m = TriMesh::new(3, coords, tris).unwrap();
        let r = collapse_short_edges(&m, 0.24, 10.0, 0.0);
        assert!(r.num_triangles() < m.num_triangles());
        let top = (0..r.num_vertices())
            .map(|v| r.point3(v)[2])
            .fold(f64::NEG_INFINITY, f64::max);
        assert_eq!(top, 0.3, "the apex went to height {top}");
    }

    /// The neighbours found through marks of a thread's own are those found through the
    /// state's, in the same order, whatever the two sets of marks held before: on a closed
    /// surface and on a grid with a boundary.
    #[test]
    fn neighbours_by_other_marks_are_the_same() {
        let o = SimplifyOptions {
            target_ratio: 0.1,
            ..Default::default()
        };
        for m in [octahedron(), grid(12, 9, 0.2)] {
            let prepared = super::super::setup::prepare(&m, false);
            let (s, ..) = super::super::setup::start(&m, prepared, &o, false, None, false);
            let nv = m.num_vertices() as u32;
            let own = Marks::new(nv as usize);
            for v in 0..nv {
                let found = s.neighbours_by(v, &own);
                assert_eq!(s.neighbours(v), found, "vertex {v}");
                // Every neighbour once, each a corner of a triangle of v's.
                let mut sorted = found.to_vec();
                sorted.sort_unstable();
                sorted.dedup();
                assert_eq!(sorted.len(), found.len(), "vertex {v}");
                assert!(!found.is_empty() && !found.contains(&v));
                for x in found {
                    assert!(s.vt[v as usize].iter().any(|&t| has(s.tris[t as usize], x)));
                }
            }
        }
    }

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
        let mut fan = Fan::default();
        for t in [4, 0, 5, 2, 1] {
            fan.push(t);
        }
        drop_from(&mut fan, [5, 1]);
        assert_eq!(&fan[..], &[4, 0, 2]);
        drop_from(&mut fan, [0, u32::MAX]);
        assert_eq!(&fan[..], &[4, 2]);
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

    /// Under the distance criterion every pricing's largest distance is the full search's
    /// (asserted within `distance_after` under test), on an open surface with its boundary
    /// sliding or locked, with creases, and under half-edge collapses; and the error reported
    /// bounds the distance of every input vertex from the result.
    #[test]
    fn distance_pricing_is_the_full_search() {
        use super::super::options::Criterion;
        let m = grid(24, 16, 0.3);
        let points: Vec<[f64; 3]> = (0..m.num_vertices()).map(|v| m.point3(v)).collect();
        let diag = super::super::run::bbox_diagonal(&points);
        for (lock_boundary, feature_angle_deg, operator) in [
            (false, 0.0, Operator::EdgeCollapse),
            (true, 0.0, Operator::EdgeCollapse),
            (false, 20.0, Operator::EdgeCollapse),
            (false, 0.0, Operator::HalfEdgeCollapse),
        ] {
            let o = SimplifyOptions {
                target_ratio: 0.05,
                criterion: Criterion::Distance,
                lock_boundary,
                feature_angle_deg,
                operator,
                ..Default::default()
            };
            let s = simplify(&m, &o).unwrap();
            assert!(s.mesh.num_triangles() < m.num_triangles() / 4, "{o:?}");
            let result = crate::geom::nearest::SurfaceTree::new(&s.mesh);
            let far = points
                .iter()
                .map(|&p| result.nearest(p).map_or(f64::INFINITY, |n| n.dist2.sqrt()))
                .fold(0.0, f64::max);
            assert!(
                far <= s.error * diag * (1.0 + 1e-9),
                "{far} {} {o:?}",
                s.error
            );
        }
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
