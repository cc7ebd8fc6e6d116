//! The mesh cut in two halves that collapse side by side.
//!
//! One queue makes one collapse at a time, and on two cores half the machine would wait. So a
//! mesh of some thousands of triangles is cut at the median of its bounding box's longest
//! axis. The seam is the upper half's vertices joined to the lower half; a vertex on the seam
//! or joined to it is frozen: no edge of it collapses while the mesh is cut. Each half becomes
//! a state of its own (its vertices, its triangles, and the seam vertices those reach). A
//! collapse of an edge with no frozen end changes only its own half: its ends, the fans of
//! their neighbours (none on the seam), the triangles at its ends (none with a seam corner);
//! and its checks and prices read no further than its ends' neighbours' fans and their
//! corners' positions, none of which the other half changes. So the halves run at once and go
//! back without conflict.
//!
//! What the halves make together is what one queue over both would make up to the same cost,
//! but for the seam: they collapse in rounds, each half its cheapest edges up to a bound common
//! to both, and no collapse in one half changes a cost or a check in the other. Each round's
//! bound is read from a sample of both queues' costs, as the cost below which lie about as
//! many entries as collapses are left to make; many of those go stale before their turn, so a
//! round makes about half of what is left, and each half may remove its share (by the sample)
//! at most, nor more than the other half is expected to (at the pace of the last round that ran
//! to the bound): a round lasts as long as its longer half, and a half with more cheap edges
//! than the other makes the rest in later rounds, where the other often has more. Short of the
//! goal by the seam's strip and a thirty-second of the work, the halves go back into the whole,
//! and one queue over every edge finishes: the strip's dense edges are cheap and go first, and
//! the halves' last costs even out. The second half runs on the run's helper thread (see
//! `helper`) for all the rounds.
//!
//! The cut and the rounds depend on the mesh alone, so the result is the same on any number of
//! threads (on one, the halves take turns).

use super::collapse::{Fan, Limits, State, Tally, drain, key};
use super::compact::compact;
use super::heap::{Entry, Queue};
use super::helper;
use super::marks::Marks;
use super::parallel::both;
use super::quadric::ErrorQuadrics;
use std::collections::HashSet;
use std::sync::atomic::{AtomicBool, Ordering::Relaxed};
use std::sync::mpsc;

/// The number of triangles from which a mesh is cut: below, copying the halves and starting
/// a thread cost about what they gain.
pub(super) const CUT_FROM: usize = 8192;

/// Rounds at most; a round takes about half of what is left, so ten or so usually do.
const MAX_ROUNDS: usize = 64;

/// Tries for a message before a thread sleeps on it: some milliseconds.
const SPINS: usize = 20_000;

/// Queue entries sampled for a round's bound.
const SAMPLE: usize = 2048;

/// The rounds whose shares are capped at the other half's pace: while what is left to make is
/// at least this many of the smallest rounds (an eighth of the work, as a round is at least a
/// sixty-fourth). The rounds after run both halves to the bound, so that they end at one cost
/// and the whole takes what a capped half left in cost order: capped to the end, a boundary
/// edge of the bunny to 1 % lay 24 % farther from the input.
const UNCAPPED: usize = 8;

/// Where the halves go back: the goal, plus the triangles of the seam's strip (which the
/// halves leave as they are), plus a thirty-second of the work, over which the whole's one
/// queue evens out the halves' costs.
fn floor(goal: usize, count: usize, band: usize) -> usize {
    goal + band + (count - goal) / 32
}

/// A mesh's cut: its seam and frozen vertices, and each triangle's half.
pub(super) struct Cut {
    seam: Vec<bool>,
    frozen: Vec<bool>,
    /// The triangles with a frozen corner: the strip along the seam, which the halves leave.
    band: usize,
    /// Each triangle's half, or [`NEITHER`] for one of seam corners only.
    owner: Vec<u8>,
    /// Each triangle's index in its half.
    local: Vec<u32>,
}

/// A triangle of seam vertices alone, in neither half.
const NEITHER: u8 = 2;

/// The cut of the mesh of positions `pos` and triangles `tris` (before any collapse; used
/// where it has twins), where it is worth making: where [`may_cut`] allows a run to `goal`
/// (with a `record`, remeshing's `lengths`), and with work enough for the halves beside what
/// the whole must finish. It reads only the input, so the setup makes it beside the quadrics.
pub(super) fn worth_cutting(
    o: &super::options::SimplifyOptions,
    pos: &[[f64; 3]],
    tris: &[[u32; 3]],
    goal: usize,
    record: bool,
    lengths: Option<(f64, f64)>,
) -> Option<Cut> {
    let count = tris.len();
    if !may_cut(o, count, goal, record, lengths) {
        return None;
    }
    let nv = pos.len();
    let referenced = crate::mesh::edges::referenced_vertices(tris, nv);
    let live: Vec<u32> = (0..nv as u32).filter(|&v| referenced[v as usize]).collect();
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for &v in &live {
        let p = pos[v as usize];
        for a in 0..3 {
            lo[a] = lo[a].min(p[a]);
            hi[a] = hi[a].max(p[a]);
        }
    }
    let axis = (0..3)
        .max_by(|&a, &b| (hi[a] - lo[a]).total_cmp(&(hi[b] - lo[b])))
        .unwrap_or(0);
    let mut order = live;
    let mid = order.len() / 2;
    if mid == 0 {
        return None;
    }
    let at = |v: u32| pos[v as usize][axis];
    order.select_nth_unstable_by(mid, |&a, &b| at(a).total_cmp(&at(b)).then(a.cmp(&b)));
    let mut half = vec![2u8; nv];
    for (i, &v) in order.iter().enumerate() {
        half[v as usize] = (i >= mid) as u8;
    }
    let mut seam = vec![false; nv];
    for tri in tris {
        let h = tri.map(|c| half[c as usize]);
        if h.contains(&0) && h.contains(&1) {
            for (&c, &hc) in tri.iter().zip(&h) {
                seam[c as usize] |= hc == 1;
            }
        }
    }
    let mut frozen = vec![false; nv];
    let mut band = 0;
    for tri in tris {
        if tri.iter().any(|&c| seam[c as usize]) {
            band += 1;
            for &c in tri {
                frozen[c as usize] = true;
            }
        }
    }
    if count.saturating_sub(floor(goal, count, band)) < count / 8 {
        return None;
    }
    // Each triangle's half (that of its corners off the seam) and place in it.
    let mut owner = vec![NEITHER; count];
    let mut local = vec![0u32; count];
    let mut sizes = [0u32; 2];
    for (t, tri) in tris.iter().enumerate() {
        if let Some(&c) = tri.iter().find(|&&c| !seam[c as usize]) {
            let h = half[c as usize];
            owner[t] = h;
            local[t] = sizes[h as usize];
            sizes[h as usize] += 1;
        }
    }
    Some(Cut {
        seam,
        frozen,
        band,
        owner,
        local,
    })
}

/// Whether a run of `count` triangles to `goal` under `o` may be cut, as far as the options
/// tell: plain collapses (edge or half-edge, by quadric cost) of [`CUT_FROM`] triangles or
/// more, with no record and no remeshing (`lengths`).
pub(super) fn may_cut(
    o: &super::options::SimplifyOptions,
    count: usize,
    goal: usize,
    record: bool,
    lengths: Option<(f64, f64)>,
) -> bool {
    count >= CUT_FROM
        && goal < count
        && !o.single_queue
        && !record
        && lengths.is_none()
        && o.criterion == super::options::Criterion::Quadric
        && o.operator != super::options::Operator::VertexRemoval
}

/// A half of a cut mesh as a state of its own, with its queue.
struct Half<'a> {
    s: State<'a>,
    /// Each local vertex's index in the whole, in the whole's order.
    verts: Vec<u32>,
    /// Each local triangle's index in the whole, in the whole's order.
    tris: Vec<u32>,
    queue: Queue,
    t: Tally,
}

/// Half `k` of `s` under `cut`, its edges priced (`twins` are the whole's).
fn half<'a>(s: &State<'a>, cut: &Cut, k: u8, twins: &[u32], lim: &Limits) -> Half<'a> {
    let tris: Vec<u32> = (0..s.tris.len() as u32)
        .filter(|&t| cut.owner[t as usize] == k)
        .collect();
    let mut vmap = vec![u32::MAX; s.v.len()];
    for &t in &tris {
        for c in s.tris[t as usize] {
            vmap[c as usize] = 0;
        }
    }
    let mut verts = Vec::new();
    for (v, m) in vmap.iter_mut().enumerate() {
        if *m == 0 {
            *m = verts.len() as u32;
            verts.push(v as u32);
        }
    }
    let v = verts
        .iter()
        .map(|&g| {
            let mut x = s.v[g as usize];
            if cut.frozen[g as usize] {
                x.frozen = true;
                x.locked = true;
            }
            x
        })
        .collect();
    // A seam vertex's fan here holds this half's triangles only; every other vertex has all
    // of its triangles here.
    let vt = verts
        .iter()
        .map(|&g| {
            let mut fan = Fan::default();
            for &t in &s.vt[g as usize] {
                if cut.owner[t as usize] == k {
                    fan.push(cut.local[t as usize]);
                }
            }
            fan
        })
        .collect();
    let qe = match &s.qe {
        ErrorQuadrics::All(q) => ErrorQuadrics::All(verts.iter().map(|&g| q[g as usize]).collect()),
        ErrorQuadrics::Lined(m) => ErrorQuadrics::Lined(
            verts
                .iter()
                .enumerate()
                .filter(|&(_, &g)| s.v[g as usize].lined)
                .filter_map(|(i, g)| m.get(g).map(|q| (i as u32, *q)))
                .collect(),
        ),
    };
    let lines: HashSet<(u32, u32)> = s
        .lines
        .iter()
        .filter(|&&(a, b)| vmap[a as usize] != u32::MAX && vmap[b as usize] != u32::MAX)
        .map(|&(a, b)| key(vmap[a as usize], vmap[b as usize]))
        .collect();
    let hs = State {
        o: s.o,
        planar: s.planar,
        v,
        tris: tris
            .iter()
            .map(|&t| s.tris[t as usize].map(|c| vmap[c as usize]))
            .collect(),
        alive: vec![true; tris.len()],
        vt,
        qe,
        changed_at: vec![0; verts.len()],
        time: 0,
        lines,
        line_count: verts.iter().map(|&g| s.line_count[g as usize]).collect(),
        two_per_edge: s.two_per_edge,
        plain_pricing: s.plain_pricing,
        cos_dev: s.cos_dev,
        cos_min_angle: s.cos_min_angle,
        sin_min_angle: s.sin_min_angle,
        cos_fold: s.cos_fold,
        input_normal: tris.iter().map(|&t| s.input_normal[t as usize]).collect(),
        log: None,
        marks: Marks::new(verts.len()),
        absorbed: Vec::new(),
        nearest: Vec::new(),
        input_pos: Vec::new(),
        lengths: None,
        pinched: verts.iter().map(|&g| s.pinched[g as usize]).collect(),
    };
    // Each edge once, as the whole's edges are found: from the half-edge below its twin. An
    // edge whose twin's triangle is not here has both ends on the seam, and is frozen.
    // The half-edges are compacted to those below their twins (as often as not, in no pattern:
    // a branch on it mispredicted every other half-edge), then priced.
    let mut edges = Vec::with_capacity(3 * tris.len());
    for (&t, tri) in tris.iter().zip(&hs.tris) {
        for i in 0..3 {
            edges.push((tri[i], tri[(i + 1) % 3], 3 * t + i as u32));
        }
    }
    let below = compact(&mut edges, |&(_, _, h)| h < twins[h as usize]);
    // Room for the pushes before the queue's first pass that drops stale entries (it holds some
    // 1.8 entries a triangle then): grown on the half's thread, it was mapped afresh.
    let mut first = Vec::with_capacity(2 * tris.len() + 64);
    for &(a, b, _) in &edges[..below] {
        first.extend(lim.entry(&hs, a, b));
    }
    let queue = Queue::new(first);
    let mut t = Tally::new(tris.len());
    t.kept = queue.len();
    Half {
        s: hs,
        verts,
        tris,
        queue,
        t,
    }
}

/// What a half tells after building or a round: whether its `keep_going` said stop, its
/// triangle count, and a sample of its queue's current keys in order, each standing for
/// `weight` entries.
struct Told {
    cancelled: bool,
    count: usize,
    samples: Vec<u32>,
    weight: usize,
}

impl Half<'_> {
    /// A round: collapses up to `lim` (see [`drain`]).
    fn round(&mut self, lim: &Limits, keep_going: &mut impl FnMut(usize) -> bool) -> Told {
        let cancelled = drain(&mut self.s, &mut self.queue, &mut self.t, lim, keep_going);
        self.told(cancelled)
    }

    /// What the half tells now.
    fn told(&self, cancelled: bool) -> Told {
        let weight = (self.queue.len() / (SAMPLE / 2)).max(1);
        let mut samples = Vec::with_capacity(SAMPLE / 2 + 1);
        self.queue
            .sample_keys(weight, |e| self.s.is_current(e), &mut samples);
        // Sorted here, on the half's own thread: where the bound is read, the two sorts took
        // 0.9 % of fandisk's instructions to 1 %, with the other half waiting.
        samples.sort_unstable();
        Told {
            cancelled,
            count: self.t.count,
            samples,
            weight,
        }
    }

    /// The queue entries of the half's edges with no frozen end, in the whole's indices, for
    /// the whole's queue (whose time is 0): the whole prices them the same, from the same
    /// records.
    fn whole_entries(&self, lim: &Limits) -> Vec<Entry> {
        let hs = &self.s;
        let mut out = Vec::with_capacity(2 * self.t.count);
        for v in 0..hs.v.len() as u32 {
            if hs.vt[v as usize].is_empty() || hs.v[v as usize].frozen {
                continue;
            }
            for x in hs.neighbours(v) {
                if v < x && !hs.v[x as usize].frozen {
                    let (a, b) = (self.verts[v as usize], self.verts[x as usize]);
                    out.extend(hs.cost(v, x).map(|c| lim.priced(c, a, b, 0)));
                }
            }
        }
        out
    }
}

/// The next message on `r`, waited for by yielding the core a while first: a round takes a
/// millisecond or so, and each has two hand-overs, which a sleeping thread meets only once woken
/// (waiting awake measured 0 to 7 % faster on the small meshes). Yielding rather than spinning:
/// where the two threads share one core, as on a busy virtual machine, the one with work then
/// runs.
fn soon<T>(r: &mpsc::Receiver<T>) -> Result<T, mpsc::RecvError> {
    for _ in 0..SPINS {
        match r.try_recv() {
            Ok(m) => return Ok(m),
            Err(mpsc::TryRecvError::Disconnected) => return Err(mpsc::RecvError),
            Err(mpsc::TryRecvError::Empty) => std::thread::yield_now(),
        }
    }
    r.recv()
}

/// The entries each half's samples stand for at or below `bound`.
fn below(told: [&Told; 2], bound: u32) -> [usize; 2] {
    told.map(|t| t.weight * t.samples.iter().filter(|&&k| k <= bound).count())
}

/// Each half's share of `need` triangles, by its entries `below` the round's bound.
fn shares(below: [usize; 2], need: usize) -> [usize; 2] {
    let all = (below[0] + below[1]).max(1);
    below.map(|b| (need * b).div_ceil(all))
}

/// The triangles the halves removed in a round, against the entries their samples showed at or
/// below its bound (most of the rest go stale before their turn): over the halves that ran to
/// the bound, in the last round where one did.
#[derive(Debug, Clone, Copy)]
struct Pace {
    removed: u64,
    below: u64,
}

impl Pace {
    /// What a half with `below` entries at or below a round's bound is expected to remove.
    fn expected(&self, below: usize) -> usize {
        (below as u64 * self.removed / self.below.max(1)) as usize
    }
}

/// A round's plan: its bound, the entries each half's samples stand for at or below it, and
/// each half's share of the triangles to remove.
#[derive(Debug, PartialEq, Eq)]
struct Round {
    bound: u32,
    below: [usize; 2],
    share: [usize; 2],
}

impl Round {
    /// The next round, where `need` triangles are left to remove and the halves last went at
    /// `pace`; None where the samples hold no bound.
    fn plan(
        told: [&Told; 2],
        need: usize,
        smallest_round: usize,
        pace: Option<Pace>,
    ) -> Option<Round> {
        // All that is left, at two triangles a collapse: some entries at or below the bound
        // go stale before their turn, and the shares cap the rest.
        let bound = bound_for(told, need / 2)?;
        let below = below(told, bound);
        let mut share = shares(below, need);
        // Neither half removes more than the other is expected to (by the last pace known; a
        // round of at least half the smallest): the one with fewer cheap edges runs to the
        // bound about where the other stops, and neither waits long for the other. Not in the
        // last rounds, which run both halves to the bound (see `UNCAPPED`).
        if let Some(p) = pace.filter(|_| need >= UNCAPPED * smallest_round) {
            let cap = p
                .expected(below[0])
                .min(p.expected(below[1]))
                .max(smallest_round / 2);
            share = share.map(|s| s.min(cap));
        }
        Some(Round {
            bound,
            below,
            share,
        })
    }

    /// Each half's goal, its count `before` the round less its share.
    fn goals(&self, before: [usize; 2]) -> [usize; 2] {
        [0, 1].map(|h| before[h].saturating_sub(self.share[h]))
    }

    /// The pace of the halves that stopped short of their goals (at the bound), from their
    /// counts `before` and `after` the round; None where both reached their goals.
    fn pace(&self, before: [usize; 2], after: [usize; 2]) -> Option<Pace> {
        let goals = self.goals(before);
        let ran = (0..2).filter(|&h| after[h] > goals[h]);
        let removed = ran.clone().map(|h| (before[h] - after[h]) as u64).sum();
        let below: u64 = ran.map(|h| self.below[h] as u64).sum();
        (below > 0).then_some(Pace { removed, below })
    }
}

/// The key at or below which about `wanted` of the entries the samples stand for lie (the
/// dearest sampled key where fewer do). The halves' sorted samples are walked together.
fn bound_for(told: [&Told; 2], wanted: usize) -> Option<u32> {
    let [t0, t1] = told;
    let (mut i, mut j, mut seen) = (0, 0, 0);
    let mut last = None;
    while i < t0.samples.len() || j < t1.samples.len() {
        let from0 =
            j == t1.samples.len() || (i < t0.samples.len() && t0.samples[i] <= t1.samples[j]);
        let k = if from0 {
            i += 1;
            seen += t0.weight;
            t0.samples[i - 1]
        } else {
            j += 1;
            seen += t1.weight;
            t1.samples[j - 1]
        };
        last = Some(k);
        if seen >= wanted {
            break;
        }
    }
    last
}

/// Collapses `s` (cut by `cut`, before any collapse) by halves, side by side, to near
/// `lim.goal`, and puts the halves back; `t` then tells where the whole stands. `keep_going`
/// is asked as in [`drain`], with the count the whole is estimated at. Returns whether it said
/// stop, and the whole's first queue entries.
pub(super) fn collapse_by_halves<'o>(
    s: &mut State<'o>,
    cut: Cut,
    twins: &[u32],
    lim: &Limits,
    t: &mut Tally,
    keep_going: &mut impl FnMut(usize) -> bool,
) -> (bool, Vec<Entry>) {
    let count = t.count;
    let floor = floor(lim.goal, count, cut.band);
    let smallest_round = ((count - lim.goal) / 64).max(64);
    let stop = AtomicBool::new(false);
    let whole: &State = s;
    let (cut, stop) = (&cut, &stop);
    let (ask, asked) = mpsc::channel::<Option<Limits>>();
    let (tell, told) = mpsc::channel::<Told>();
    // The second half on the helper for all the rounds, asked for each round and telling back;
    // where there is none, it takes its turns here.
    let second = move || {
        let mut h1 = half(whole, cut, 1, twins, lim);
        let mut last = h1.told(false);
        while tell.send(last).is_ok() {
            let Ok(Some(l)) = soon(&asked) else { break };
            last = h1.round(&l, &mut |_| !stop.load(Relaxed));
        }
        let entries = h1.whole_entries(lim);
        (h1, entries)
    };
    // The first half here, with the rounds; with the second half too where it is given here
    // (`None`: it runs beside). Returns the first half, its entries, whether `keep_going` said
    // stop, and the second half given.
    let first = move |mut here: Option<Box<Half<'o>>>| {
        // The second half's answer to `ask_now` (None: how it stands).
        let answer = |here: &mut Option<Box<Half>>, ask_now: Option<Limits>| -> Told {
            match here {
                Some(h1) => match ask_now {
                    Some(l) => h1.round(&l, &mut |_| !stop.load(Relaxed)),
                    None => h1.told(false),
                },
                // Told by the second half beside; where it stopped telling, it panicked, and
                // the panic comes back once this side ends.
                None => soon(&told).unwrap_or(Told {
                    cancelled: true,
                    count: 0,
                    samples: Vec::new(),
                    weight: 1,
                }),
            }
        };
        let mut h0 = half(whole, cut, 0, twins, lim);
        let mut told0 = h0.told(false);
        let mut told1 = answer(&mut here, None);
        let untouched = count - told0.count - told1.count;
        let mut cancelled = false;
        let mut pace: Option<Pace> = None;
        for _ in 0..MAX_ROUNDS {
            let left = untouched + told0.count + told1.count;
            let need = left.saturating_sub(floor);
            if need < smallest_round {
                break;
            }
            let Some(round) = Round::plan([&told0, &told1], need, smallest_round, pace) else {
                break;
            };
            let before = [told0.count, told1.count];
            let [l0, l1] = round.goals(before).map(|goal| Limits {
                goal,
                bound: round.bound,
                ..*lim
            });
            if here.is_none() && ask.send(Some(l1)).is_err() {
                break;
            }
            told0 = h0.round(&l0, &mut |c| {
                // The other half is taken to keep pace.
                let estimate = left.saturating_sub(2 * (before[0] - c));
                if keep_going(estimate.max(lim.goal)) && !stop.load(Relaxed) {
                    return true;
                }
                stop.store(true, Relaxed);
                false
            });
            told1 = answer(&mut here, Some(l1));
            if told0.cancelled || told1.cancelled {
                cancelled = true;
                break;
            }
            let after = [told0.count, told1.count];
            if after == before {
                break;
            }
            pace = round.pace(before, after).or(pace);
        }
        drop(ask);
        let entries0 = h0.whole_entries(lim);
        (h0, entries0, cancelled, here)
    };
    let ((h0, mut entries, cancelled), (h1, entries1)) = match helper::free() {
        Some(h) => {
            let ((h0, entries0, cancelled, _), second) = h.beside(second, || first(None));
            ((h0, entries0, cancelled), second)
        }
        None => {
            let (h0, entries0, cancelled, h1) =
                first(Some(Box::new(half(whole, cut, 1, twins, lim))));
            let h1 = *h1.expect("the second half given is given back");
            let entries1 = h1.whole_entries(lim);
            ((h0, entries0, cancelled), (h1, entries1))
        }
    };
    entries.extend(entries1);
    t.count = count - (h0.s.alive.len() - h0.t.count) - (h1.s.alive.len() - h1.t.count);
    t.error = h0.t.error.max(h1.t.error);
    t.collapses = h0.t.collapses + h1.t.collapses;
    let mut lines: HashSet<(u32, u32)> = s
        .lines
        .iter()
        .copied()
        .filter(|&(a, b)| cut.seam[a as usize] && cut.seam[b as usize])
        .collect();
    for h in [h0, h1] {
        put_back(s, cut, h, &mut lines);
    }
    s.lines = lines;
    // The edges with a frozen end, priced in the whole: the frozen vertices' two halves side by
    // side, in their order, each finding neighbours through marks of its own (the whole's
    // are this thread's: shared, they made one run in thirty differ from the others on the
    // bunny). Halved by count, not by index: on fandisk the lower indices' half took four fifths
    // of the work.
    let whole: &State = s;
    let frozen: Vec<u32> = (0..whole.v.len() as u32)
        .filter(|&v| cut.frozen[v as usize] && !whole.vt[v as usize].is_empty())
        .collect();
    let frozen_entries = |vs: &[u32]| {
        let marks = Marks::new(whole.v.len());
        let mut out = Vec::new();
        for &v in vs {
            for x in whole.neighbours_by(v, &marks) {
                if !cut.frozen[x as usize] || v < x {
                    out.extend(lim.entry(whole, v, x));
                }
            }
        }
        out
    };
    let (first, second) = frozen.split_at(frozen.len() / 2);
    let (low, high) = both(true, || frozen_entries(first), || frozen_entries(second));
    entries.extend(low);
    entries.extend(high);
    (cancelled, entries)
}

/// Writes half `h` back into `s`: everything of its vertices and triangles but the seam's
/// (which no collapse there changed), and its lines into `lines`.
fn put_back(s: &mut State, cut: &Cut, h: Half, lines: &mut HashSet<(u32, u32)>) {
    let Half {
        s: hs, verts, tris, ..
    } = h;
    let ours = |i: usize| !cut.seam[verts[i] as usize];
    match (&mut s.qe, hs.qe) {
        (ErrorQuadrics::All(q), ErrorQuadrics::All(hq)) => {
            for (i, &g) in verts.iter().enumerate() {
                if ours(i) {
                    q[g as usize] = hq[i];
                }
            }
        }
        (ErrorQuadrics::Lined(m), ErrorQuadrics::Lined(hm)) => {
            // Only a vertex with a line's planes has an entry (and keeps the flag).
            for (i, &g) in verts.iter().enumerate() {
                if ours(i) && s.v[g as usize].lined {
                    m.remove(&g);
                }
            }
            for (i, q) in hm {
                if ours(i as usize) {
                    m.insert(verts[i as usize], q);
                }
            }
        }
        // A half's error quadrics are of the whole's kind.
        _ => debug_assert!(false, "a half's error quadrics differ in kind"),
    }
    for (i, &g) in verts.iter().enumerate() {
        if !ours(i) {
            continue;
        }
        let g = g as usize;
        // A vertex that went keeps nothing the whole reads but its empty fan.
        if hs.vt[i].is_empty() {
            s.vt[g] = Fan::default();
            continue;
        }
        let mut x = hs.v[i];
        x.locked = s.v[g].locked;
        x.frozen = false;
        s.v[g] = x;
        let mut fan = Fan::default();
        for &t in &hs.vt[i] {
            fan.push(tris[t as usize]);
        }
        s.vt[g] = fan;
        s.line_count[g] = hs.line_count[i];
    }
    for (lt, &t) in tris.iter().enumerate() {
        s.alive[t as usize] = hs.alive[lt];
        if hs.alive[lt] {
            s.tris[t as usize] = hs.tris[lt].map(|c| verts[c as usize]);
        }
    }
    lines.extend(
        hs.lines
            .iter()
            .map(|&(a, b)| key(verts[a as usize], verts[b as usize])),
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simplify::options::SimplifyOptions;
    use crate::simplify::parallel::{with_threads, with_threads_refused};
    use crate::simplify::{simplify, simplify_with_progress};

    fn fandisk() -> crate::mesh::TriMesh {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../shared/data/meshes/fandisk.obj"
        );
        crate::io::read(path).unwrap()
    }

    /// `m` simplified under `o` in one queue.
    fn one_queue(m: &crate::mesh::TriMesh, o: &SimplifyOptions) -> crate::simplify::Simplified {
        let o = SimplifyOptions {
            single_queue: true,
            ..o.clone()
        };
        simplify(m, &o).unwrap()
    }

    /// After the halves, the whole's fans list exactly its live triangles at each vertex, and
    /// its line counts its lines, where lines run across the seam (creases on fandisk at 40 and
    /// 30 degrees, the boundary of a grid).
    #[test]
    fn the_whole_after_the_halves_is_consistent() {
        let grid = crate::simplify::test_meshes::grid(80, 60, 0.3);
        let options = [
            SimplifyOptions {
                target_ratio: 0.05,
                feature_angle_deg: 40.0,
                ..Default::default()
            },
            SimplifyOptions {
                target_ratio: 0.1,
                operator: crate::simplify::Operator::HalfEdgeCollapse,
                feature_angle_deg: 30.0,
                ..Default::default()
            },
        ];
        for (m, o) in [
            (fandisk(), &options[0]),
            (fandisk(), &options[1]),
            (grid, &options[0]),
        ] {
            let prepared = crate::simplify::setup::prepare(&m, false);
            assert!(prepared.maybe_caps.is_empty());
            let (mut s, twins, diag, cut) =
                crate::simplify::setup::start(&m, prepared, o, false, None, false);
            let cut = cut.expect("cut");
            let nt = m.num_triangles();
            let lim = Limits::of_run(o, nt, diag);
            let seam_lines = s
                .lines
                .iter()
                .filter(|&&(a, b)| cut.seam[a as usize] || cut.seam[b as usize])
                .count();
            assert!(seam_lines > 0, "{o:?}: no line at the seam");
            let mut t = Tally::new(nt);
            collapse_by_halves(
                &mut s,
                cut,
                twins.as_deref().unwrap(),
                &lim,
                &mut t,
                &mut |_| true,
            );
            let live = (0..nt).filter(|&t| s.alive[t]).count();
            assert_eq!(live, t.count);
            assert!(live < nt / 2);
            let mut fans = vec![Vec::new(); s.vt.len()];
            for t in (0..nt).filter(|&t| s.alive[t]) {
                for c in s.tris[t] {
                    fans[c as usize].push(t as u32);
                }
            }
            let mut counts = vec![0u32; s.vt.len()];
            for &(a, b) in &s.lines {
                assert!(s.shared_count(a, b) > 0, "line ({a}, {b}) on no triangle");
                counts[a as usize] += 1;
                counts[b as usize] += 1;
            }
            for v in 0..s.vt.len() {
                let mut fan = s.vt[v].to_vec();
                fan.sort_unstable();
                assert_eq!(fan, fans[v], "vertex {v}'s fan");
                // A vertex that went keeps its count, which nothing reads.
                if !fan.is_empty() {
                    assert_eq!(s.line_count[v], counts[v], "vertex {v}'s lines");
                }
            }
        }
    }

    /// The halves run on two threads, or in turns on one, or in turns where the second thread
    /// does not start, with the same result bit for bit; and they do run (the result is not
    /// one queue's).
    #[test]
    fn halves_make_the_same_on_any_number_of_threads() {
        let m = fandisk();
        assert!(m.num_triangles() >= CUT_FROM);
        for o in [
            SimplifyOptions {
                target_ratio: 0.1,
                ..Default::default()
            },
            SimplifyOptions {
                target_ratio: 0.02,
                feature_angle_deg: 40.0,
                area_weighted: true,
                ..Default::default()
            },
            SimplifyOptions {
                target_ratio: 0.05,
                operator: crate::simplify::Operator::HalfEdgeCollapse,
                lock_boundary: true,
                ..Default::default()
            },
        ] {
            let two = with_threads(2, || simplify(&m, &o).unwrap());
            let one = with_threads(1, || simplify(&m, &o).unwrap());
            let here = with_threads_refused(|| with_threads(2, || simplify(&m, &o).unwrap()));
            for other in [&one, &here] {
                assert_eq!(two.mesh, other.mesh, "{o:?}");
                assert_eq!(two.vertex_origin, other.vertex_origin);
                assert_eq!(two.triangle_origin, other.triangle_origin);
                assert_eq!(two.error, other.error);
                assert_eq!(two.num_collapses, other.num_collapses);
            }
            let single = one_queue(&m, &o);
            assert_ne!(two.mesh, single.mesh, "{o:?}");
            assert_eq!(two.mesh.num_triangles(), single.mesh.num_triangles());
        }
    }

    /// A round's bound holds about half of what is left in both halves' samples; the shares
    /// split what is left by the entries below it, and, once the halves' pace is known and
    /// while an eighth of the work is left, neither exceeds what the half with fewer cheap
    /// edges is expected to remove (at least half a smallest round).
    #[test]
    fn rounds_keep_the_halves_to_one_pace() {
        let told = |samples: Vec<u32>| Told {
            cancelled: false,
            count: 1000,
            samples,
            weight: 1,
        };
        // Half 0 has twice half 1's cheap entries: 40 and 20 at keys up to 40.
        let t0 = told((1..=100).collect());
        let t1 = told((1..=100).map(|k| 2 * k).collect());
        let plan = |need, smallest, pace| Round::plan([&t0, &t1], need, smallest, pace).unwrap();
        let free = Round {
            bound: 40,
            below: [40, 20],
            share: [80, 40],
        };
        assert_eq!(plan(120, 10, None), free);
        let capped = |share| Round { share, ..free };
        let pace = |removed, below| Some(Pace { removed, below });
        // Each is expected to remove half its entries: half 1's 10 caps both.
        assert_eq!(plan(120, 10, pace(1, 2)), capped([10, 10]));
        // Within the last eighth of the work, both run to the bound.
        assert_eq!(plan(120, 20, pace(1, 2)), free);
        // A round is never capped below half the smallest.
        assert_eq!(plan(120, 10, pace(1, 100)), capped([5, 5]));
    }

    /// Up to the seam the halves collapse as one queue would, so the error reached stays near
    /// one queue's (the halves' last costs even out in the whole's queue), and so do the
    /// triangle count and the collapses made.
    #[test]
    fn halves_reach_about_the_error_of_one_queue() {
        let m = fandisk();
        for ratio in [0.3, 0.1, 0.02] {
            let o = SimplifyOptions {
                target_ratio: ratio,
                ..Default::default()
            };
            let halves = simplify(&m, &o).unwrap();
            let single = one_queue(&m, &o);
            assert_eq!(halves.mesh.num_triangles(), single.mesh.num_triangles());
            assert!(
                halves.error <= 1.25 * single.error && single.error <= 1.25 * halves.error,
                "{ratio}: halves {} one queue {}",
                halves.error,
                single.error
            );
        }
    }

    /// Under an error bound alone the halves stop where their collapses would pass it, and the
    /// whole's queue too: the error reached stays within the bound, near one queue's count.
    #[test]
    fn halves_keep_to_an_error_bound() {
        let m = fandisk();
        let o = SimplifyOptions {
            max_error: 0.002,
            ..Default::default()
        };
        let cut = with_threads(2, || simplify(&m, &o).unwrap());
        let single = one_queue(&m, &o);
        assert!(cut.error <= o.max_error && cut.error > 0.0, "{}", cut.error);
        let (a, b) = (cut.mesh.num_triangles(), single.mesh.num_triangles());
        assert!(a < m.num_triangles() / 2, "{a}");
        assert!(a.abs_diff(b) * 10 < b, "halves {a}, one queue {b}");
    }

    /// A planar mesh is cut like a surface: the halves and one queue keep every triangle
    /// turning the input's way, with the same number left and the boundary where it was.
    #[test]
    fn halves_simplify_a_planar_mesh() {
        let g = crate::simplify::test_meshes::grid(80, 60, 0.0);
        // Jittered inside, so that collapses have costs to order.
        let mut c2 = Vec::new();
        for (i, p) in g.coords().chunks_exact(3).enumerate() {
            let inside = p[0] > 0.0 && p[0] < 1.0 && p[1] > 0.0 && p[1] < 1.0;
            let j = if inside {
                (i as f64 * 0.37).sin() * 0.003
            } else {
                0.0
            };
            c2.extend([p[0] + j, p[1] - j]);
        }
        let m = crate::mesh::TriMesh::new(2, c2, g.triangles().to_vec()).unwrap();
        assert!(m.num_triangles() >= CUT_FROM);
        let o = SimplifyOptions {
            target_ratio: 0.1,
            ..Default::default()
        };
        let goal = (0.1 * m.num_triangles() as f64).ceil() as usize;
        for r in [simplify(&m, &o).unwrap(), one_queue(&m, &o)] {
            // A collapse takes two triangles inside, one on the boundary.
            let n = r.mesh.num_triangles();
            assert!(n <= goal && n + 1 >= goal, "{n} for {goal}");
            let xy = r.mesh.coords();
            for t in r.mesh.triangles() {
                let p = t.map(|v| [xy[2 * v as usize], xy[2 * v as usize + 1]]);
                let area = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1])
                    - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]);
                assert!(area > 0.0, "{t:?}");
            }
            let corners = xy
                .chunks_exact(2)
                .filter(|p| (p[0] == 0.0 || p[0] == 1.0) && (p[1] == 0.0 || p[1] == 1.0))
                .count();
            assert_eq!(corners, 4);
        }
    }

    /// A cancel from the progress callback while the halves run stops the run with no result,
    /// whenever it comes; the callback hears fractions that never go back.
    #[test]
    fn a_cancel_stops_the_halves() {
        let m = fandisk();
        let o = SimplifyOptions {
            target_ratio: 0.1,
            ..Default::default()
        };
        for stop_at in [0.0, 0.3, 0.7] {
            let mut last = -1.0;
            let r = simplify_with_progress(&m, &o, &mut |f| {
                assert!(f >= last, "{f} after {last}");
                last = f;
                f < stop_at || stop_at == 0.0 && f < 0.0
            });
            assert_eq!(
                r.unwrap_err().kind(),
                crate::ErrorKind::Cancelled,
                "{stop_at}"
            );
        }
    }

    /// A mesh too small or a target too near its size is not cut; under a record, remeshing
    /// or the distance criterion it is not cut either.
    #[test]
    fn only_what_pays_is_cut() {
        let cut = |m: &crate::mesh::TriMesh, o: &SimplifyOptions, record: bool| {
            let prepared = crate::simplify::setup::prepare(m, false);
            let (_, twins, _, cut) =
                crate::simplify::setup::start(m, prepared, o, record, None, false);
            twins.is_some() && cut.is_some()
        };
        let o = |ratio: f64| SimplifyOptions {
            target_ratio: ratio,
            ..Default::default()
        };
        let m = fandisk();
        assert!(cut(&m, &o(0.1), false));
        assert!(!cut(&m, &o(0.1), true));
        assert!(!cut(&m, &o(0.95), false));
        let single = SimplifyOptions {
            single_queue: true,
            ..o(0.1)
        };
        assert!(!cut(&m, &single, false));
        let distance = SimplifyOptions {
            criterion: crate::simplify::Criterion::Distance,
            ..o(0.1)
        };
        assert!(!cut(&m, &distance, false));
        let small = crate::simplify::test_meshes::grid(60, 60, 0.1);
        assert!(small.num_triangles() < CUT_FROM);
        assert!(!cut(&small, &o(0.1), false));
        let large = crate::simplify::test_meshes::grid(70, 70, 0.1);
        assert!(large.num_triangles() >= CUT_FROM);
        assert!(cut(&large, &o(0.1), false));
    }
}
