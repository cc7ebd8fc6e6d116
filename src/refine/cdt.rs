//! Constrained Delaunay triangulation: the Delaunay triangulation of the points, every segment
//! recovered by flipping the edges it crosses (Sloan's method), the Delaunay property restored
//! around it by flips that never cross a segment; then holes, the exterior and regions by
//! flood fill across non-segment edges.

use super::pslg::Pslg;
use crate::delaunay::triangulation::{Location, Triangulation, next, prev};
use crate::error::{Error, Result};
use crate::geom::predicates::orient2d;
use crate::mesh::{NONE, TriMesh};
use std::collections::{HashMap, VecDeque};

/// Options of [`triangulate_pslg`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CdtOptions {
    /// Split crossing segments at their intersection (a new point); otherwise crossing
    /// segments are an error naming both. Default true.
    pub split_crossing: bool,
    /// Keep the whole convex hull as the domain (only holes are removed), as Triangle's `-c`.
    /// Default false: the exterior, reached from the hull without crossing a segment, goes.
    pub convex_hull: bool,
    /// Find holes from the nesting depth of closed segment loops (odd depth is inside) instead
    /// of hole seeds. `None` (default): when no hole seeds are given.
    pub auto_holes: Option<bool>,
}

impl Default for CdtOptions {
    fn default() -> Self {
        CdtOptions {
            split_crossing: true,
            convex_hull: false,
            auto_holes: None,
        }
    }
}

/// A constrained Delaunay triangulation.
#[derive(Debug, Clone)]
pub struct Cdt {
    /// The triangles of the domain; vertex i is input point i, points made where segments
    /// cross follow. Exact duplicates are unreferenced.
    pub mesh: TriMesh,
    /// For each vertex, the earlier point it duplicates exactly, or `NONE`.
    pub duplicate_of: Vec<u32>,
    /// Per triangle, the attribute of its region (0 where no region seed reaches).
    pub triangle_attribute: Vec<f64>,
    /// Per triangle, the area bound of its region (0: none).
    pub triangle_max_area: Vec<f64>,
    /// The mesh edges that lie on input segments, as vertex pairs.
    pub constrained_edges: Vec<[u32; 2]>,
    /// For each constrained edge, the input segment it lies on (`u32::MAX` for hull edges that
    /// refinement of a convex-hull domain constrains).
    pub edge_segment: Vec<u32>,
    /// Points added where segments cross.
    pub num_steiner: usize,
}

pub(crate) struct Builder {
    pub(crate) t: Triangulation,
    /// A triangle holding each vertex.
    pub(crate) vt: Vec<u32>,
    /// Constrained edges (smaller, larger) -> input segment.
    pub(crate) constrained: IndexMap<(u32, u32), u32>,
    /// What the input's coordinates resolve: [`RESOLVED`] of the largest magnitude. Nearer,
    /// segments meet (here) and refinement stops (its size floor's least).
    pub(crate) resolution: f64,
}

/// A hasher for vertex-index keys: a multiply per word, its high half folded down (the map
/// takes bucket bits from the low end). Refinement looks edges up several times per point, and
/// these keys come from the mesh, not from an adversary, so SipHash buys nothing.
#[derive(Default, Clone, Copy)]
pub(crate) struct IndexHasher(u64);

impl std::hash::Hasher for IndexHasher {
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u32(u32::from(b));
        }
    }

    fn write_u32(&mut self, x: u32) {
        self.0 = (self.0.rotate_left(32) ^ u64::from(x)).wrapping_mul(0x9e37_79b9_7f4a_7c15);
    }

    fn finish(&self) -> u64 {
        self.0 ^ (self.0 >> 32)
    }
}

/// A map keyed by vertex indices.
pub(crate) type IndexMap<K, V> = HashMap<K, V, std::hash::BuildHasherDefault<IndexHasher>>;

pub(crate) fn key(a: u32, b: u32) -> (u32, u32) {
    (a.min(b), a.max(b))
}

impl Builder {
    #[inline(always)]
    pub(crate) fn p(&self, v: u32) -> [f64; 2] {
        self.t.p(v)
    }

    pub(crate) fn rebuild_vt(&mut self) {
        self.vt.resize(self.t.pts.len() / 2, NONE);
        for (i, tri) in self.t.tris.iter().enumerate() {
            for &v in tri {
                self.vt[v as usize] = i as u32;
            }
        }
    }

    /// A triangle holding `v`: the remembered one if it still does, else found by walking from
    /// it (insertions flip triangles away from the vertices they were remembered for).
    pub(crate) fn triangle_of(&self, v: u32) -> u32 {
        let nt = self.t.tris.len() as u32;
        let t0 = self.vt.get(v as usize).copied().unwrap_or(0).min(nt - 1);
        if self.t.tris[t0 as usize].contains(&v) {
            return t0;
        }
        let q = self.p(v);
        let (mut t, mut came) = (t0, NONE);
        'walk: for _ in 0..4 * nt + 64 {
            for h in 3 * t..3 * t + 3 {
                if h == came {
                    continue;
                }
                if orient2d(self.p(self.t.vert(h)), self.p(self.t.vert(next(h))), q) < 0.0 {
                    let g = self.t.twin[h as usize];
                    if g == NONE {
                        break 'walk;
                    }
                    came = g;
                    t = g / 3;
                    continue 'walk;
                }
            }
            if self.t.tris[t as usize].contains(&v) {
                return t;
            }
            break;
        }
        (0..nt)
            .find(|&t| self.t.tris[t as usize].contains(&v))
            .expect("every vertex is in a triangle")
    }

    fn out_edge(&self, v: u32) -> u32 {
        let t = self.triangle_of(v);
        let k = self.t.tris[t as usize]
            .iter()
            .position(|&w| w == v)
            .expect("the triangle holds v");
        3 * t + k as u32
    }

    /// Every half-edge leaving `v`, counter-clockwise (both ways from a boundary).
    pub(crate) fn around(&self, v: u32) -> Vec<u32> {
        let mut out = Vec::new();
        self.around_into(v, &mut out);
        out
    }

    /// [`Self::around`] into a buffer (cleared first), for the hot loops of refinement.
    pub(crate) fn around_into(&self, v: u32, out: &mut Vec<u32>) {
        out.clear();
        let start = self.out_edge(v);
        out.push(start);
        let mut h = start;
        loop {
            let g = self.t.twin[prev(h) as usize];
            if g == NONE {
                break;
            }
            h = g;
            if h == start {
                return;
            }
            out.push(h);
        }
        let mut h = start;
        loop {
            let g = self.t.twin[h as usize];
            if g == NONE {
                break;
            }
            h = next(g);
            out.push(h);
        }
    }

    /// The half-edge a->b, when there is one.
    pub(crate) fn find_edge(&self, a: u32, b: u32) -> Option<u32> {
        let start = self.out_edge(a);
        let mut h = start;
        // Clockwise around a first, then, from a boundary, counter-clockwise.
        loop {
            if self.t.vert(next(h)) == b {
                return Some(h);
            }
            let g = self.t.twin[prev(h) as usize];
            if g == NONE {
                break;
            }
            h = g;
            if h == start {
                return None;
            }
        }
        let mut h = start;
        loop {
            let g = self.t.twin[h as usize];
            if g == NONE {
                return None;
            }
            h = next(g);
            if self.t.vert(next(h)) == b {
                return Some(h);
            }
        }
    }

    /// Whether a and b are joined (a boundary edge has one half-edge only).
    pub(crate) fn has_edge(&self, a: u32, b: u32) -> bool {
        self.find_edge(a, b).is_some() || self.find_edge(b, a).is_some()
    }

    /// Per half-edge, whether its edge is constrained: one walk around an end of each
    /// constrained edge, in vertex order, instead of a map look-up per half-edge (which,
    /// for a big map, misses the cache every time).
    pub(crate) fn constrained_half_edges(&self) -> Vec<bool> {
        let mut flags = vec![false; self.t.twin.len()];
        let mut keys: Vec<(u32, u32)> = self.constrained.keys().copied().collect();
        keys.sort_unstable();
        for (a, c) in keys {
            for h in [self.find_edge(a, c), self.find_edge(c, a)]
                .into_iter()
                .flatten()
            {
                flags[h as usize] = true;
            }
        }
        flags
    }

    pub(crate) fn is_constrained(&self, h: u32) -> bool {
        self.constrained
            .contains_key(&key(self.t.vert(h), self.t.vert(next(h))))
    }

    pub(crate) fn flip(&mut self, h: u32) -> (u32, u32) {
        let (t, u) = self.t.flip(h);
        for &v in &self.t.tris[t as usize] {
            self.vt[v as usize] = t;
        }
        let b = self.t.tris[u as usize][1];
        self.vt[b as usize] = u;
        (t, u)
    }

    /// Lawson's flips from `edges`, never flipping a constrained edge.
    pub(crate) fn restore_delaunay(&mut self, edges: Vec<(u32, u32)>) {
        let mut stack = edges;
        while let Some((a, b)) = stack.pop() {
            let Some(h) = self.find_edge(a, b) else {
                continue;
            };
            let g = self.t.twin[h as usize];
            if g == NONE || self.is_constrained(h) {
                continue;
            }
            let (c, d) = (self.t.vert(prev(h)), self.t.vert(prev(g)));
            if !self.t.in_circle(a, b, c, d) {
                continue;
            }
            let (t, u) = self.flip(h);
            for e in [3 * t, 3 * t + 2, 3 * u, 3 * u + 1] {
                stack.push((self.t.vert(e), self.t.vert(next(e))));
            }
        }
    }
}

/// What recovering one piece of a segment ran into.
enum Walk {
    /// The edges crossed, as vertex pairs, up to the piece's end or to a vertex lying on it.
    Crossed(Vec<(u32, u32)>, u32),
    /// A constrained edge (u, w) crosses the piece.
    Blocked(u32, u32),
    /// A vertex lies within the tolerance of the piece, its foot inside: the piece goes
    /// through it.
    Through(u32),
}

/// Walks piece a->z; a vertex within `tolerance` of it (its foot inside) counts as on it.
fn walk(b: &Builder, a: u32, z: u32, tolerance: f64) -> Walk {
    let (pa, pz) = (b.p(a), b.p(z));
    let d = [pz[0] - pa[0], pz[1] - pa[1]];
    let len2 = d[0] * d[0] + d[1] * d[1];
    // Within the tolerance: |orientation| = distance * length; the foot inside: the projection
    // onto a->z strictly between its ends. From the orientation the walk has already taken.
    let reach = tolerance * len2.sqrt();
    let near = |v: u32, o: f64| {
        let q = b.p(v);
        let along = (q[0] - pa[0]) * d[0] + (q[1] - pa[1]) * d[1];
        o.abs() <= reach && along > 0.0 && along < len2
    };
    // The triangle around a that the ray a->z enters.
    for h in b.around(a) {
        let (x, y) = (b.t.vert(next(h)), b.t.vert(prev(h)));
        let (ox, oy) = (orient2d(pa, pz, b.p(x)), orient2d(pa, pz, b.p(y)));
        let ahead = |v: u32| {
            let q = b.p(v);
            (q[0] - pa[0]) * (pz[0] - pa[0]) + (q[1] - pa[1]) * (pz[1] - pa[1]) > 0.0
        };
        if ox == 0.0 && ahead(x) {
            return Walk::Crossed(Vec::new(), x);
        }
        if oy == 0.0 && ahead(y) {
            return Walk::Crossed(Vec::new(), y);
        }
        if near(x, ox) {
            return Walk::Through(x);
        }
        if near(y, oy) {
            return Walk::Through(y);
        }
        if !(ox < 0.0 && oy > 0.0) {
            continue;
        }
        // The segment crosses x->y (x right of a->z, y left); walk on.
        let mut e = next(h);
        let mut crossed = Vec::new();
        loop {
            if b.is_constrained(e) {
                return Walk::Blocked(b.t.vert(e), b.t.vert(next(e)));
            }
            let (x, y) = (b.t.vert(e), b.t.vert(next(e)));
            crossed.push((x, y));
            let g = b.t.twin[e as usize];
            let w = b.t.vert(prev(g));
            if w == z {
                return Walk::Crossed(crossed, z);
            }
            let o = orient2d(pa, pz, b.p(w));
            if o == 0.0 {
                return Walk::Crossed(crossed, w);
            }
            if near(w, o) {
                return Walk::Through(w);
            }
            // In triangle (y, x, w): leave through x->w when w is left, else through w->y.
            e = if o > 0.0 { next(g) } else { prev(g) };
        }
    }
    unreachable!("a segment between two vertices leaves one of its ends through a triangle")
}

fn intersection(p: [f64; 2], q: [f64; 2], r: [f64; 2], s: [f64; 2]) -> [f64; 2] {
    let d = (q[0] - p[0]) * (s[1] - r[1]) - (q[1] - p[1]) * (s[0] - r[0]);
    let t = ((r[0] - p[0]) * (s[1] - r[1]) - (r[1] - p[1]) * (s[0] - r[0])) / d;
    [p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])]
}

/// The distance of v from the line x-y when its foot lies strictly between x and y.
fn offset(v: [f64; 2], x: [f64; 2], y: [f64; 2]) -> Option<f64> {
    let d = [y[0] - x[0], y[1] - x[1]];
    let len2 = d[0] * d[0] + d[1] * d[1];
    let t = ((v[0] - x[0]) * d[0] + (v[1] - x[1]) * d[1]) / len2;
    (t > 0.0 && t < 1.0).then(|| orient2d(x, y, v).abs() / len2.sqrt())
}

/// What the coordinates resolve, relative to the largest one's magnitude: 2^-40, some four
/// thousand units in the last place.
const RESOLVED: f64 = 1.0 / (1u64 << 40) as f64;

/// Recovers every piece on `work` as an edge, splitting at crossings when allowed. Within the
/// builder's resolution, a piece goes through a vertex near it, and two segments meet at an
/// end of one near the other.
fn recover(
    b: &mut Builder,
    work: &mut VecDeque<(u32, u32, u32)>,
    options: &CdtOptions,
    steiner: &mut usize,
) -> Result<()> {
    let resolution = b.resolution;
    // Pieces split at a vertex near them, and (piece, blocking edge) pairs met at an end.
    let mut through = std::collections::HashSet::new();
    let mut met = std::collections::HashSet::new();
    while let Some((a, z, s)) = work.pop_front() {
        if a == z {
            continue;
        }
        if b.has_edge(a, z) {
            b.constrained.entry(key(a, z)).or_insert(s);
            continue;
        }
        // A piece split at a vertex near it once is walked exactly when it comes again: at
        // rounding's scale, pieces through near vertices could lead back to themselves.
        let tolerance = if through.contains(&(a, z)) {
            0.0
        } else {
            resolution
        };
        match walk(b, a, z, tolerance) {
            Walk::Through(v) => {
                through.insert((a, z));
                work.push_front((v, z, s));
                work.push_front((a, v, s));
            }
            Walk::Crossed(crossed, end) => {
                if end != z {
                    work.push_front((end, z, s));
                }
                // Flip the crossed edges out of the way (Sloan).
                let (pa, pe) = (b.p(a), b.p(end));
                let mut queue: VecDeque<(u32, u32)> = crossed.into();
                let mut fresh = Vec::new();
                while let Some((u, v)) = queue.pop_front() {
                    let h = b.find_edge(u, v).expect("a crossed edge is still an edge");
                    let g = b.t.twin[h as usize];
                    let (c, dd) = (b.t.vert(prev(h)), b.t.vert(prev(g)));
                    let convex = orient2d(b.p(u), b.p(dd), b.p(c)) > 0.0
                        && orient2d(b.p(dd), b.p(v), b.p(c)) > 0.0;
                    if !convex {
                        queue.push_back((u, v));
                        continue;
                    }
                    b.flip(h);
                    let (oc, od) = (orient2d(pa, pe, b.p(c)), orient2d(pa, pe, b.p(dd)));
                    if c != a && dd != a && c != end && dd != end && oc * od < 0.0 {
                        queue.push_back((c, dd));
                    } else {
                        fresh.push((c, dd));
                    }
                }
                b.constrained.entry(key(a, end)).or_insert(s);
                b.restore_delaunay(fresh);
            }
            Walk::Blocked(u, w) => {
                let other = b.constrained[&key(u, w)];
                // Where an end of one lies within the coordinates' resolution of the other (its
                // foot inside the other), they meet there: no new point, and no crossing. Segments within
                // rounding of one another, crossing at rounded points, made pieces that crossed
                // again a hair off, each crossing the next, without end (points jittered by
                // 1e-13 about a square's corners); and for segments along one line the crossing
                // is nowhere (its computed point at infinity).
                let meets = [(u, a, z), (w, a, z), (a, u, w), (z, u, w)]
                    .into_iter()
                    .filter_map(|(v, x, y)| Some((v, offset(b.p(v), b.p(x), b.p(y))?)))
                    .filter(|&(_, d)| d <= resolution)
                    .min_by(|m, n| m.1.total_cmp(&n.1));
                if let Some((v, _)) = meets.filter(|_| met.insert((a, z, u, w))) {
                    if v == u || v == w {
                        work.push_front((v, z, s));
                        work.push_front((a, v, s));
                    } else {
                        b.constrained.remove(&key(u, w));
                        work.push_front((v, w, other));
                        work.push_front((u, v, other));
                        work.push_front((a, z, s));
                    }
                    continue;
                }
                if !options.split_crossing {
                    return Err(Error::invalid_input(format!(
                        "segments {s} and {other} cross"
                    )));
                }
                let q = intersection(b.p(a), b.p(z), b.p(u), b.p(w));
                if !(q[0].is_finite() && q[1].is_finite()) {
                    return Err(Error::invalid_input(format!(
                        "segments {s} and {other} cross where their crossing cannot be computed"
                    )));
                }
                // A new point where they cross; both become two pieces through it.
                let i = (b.t.pts.len() / 2) as u32;
                b.t.pts.extend_from_slice(&q);
                b.constrained.remove(&key(u, w));
                let constrained = &b.constrained;
                let m = match b
                    .t
                    .insert_with(i, |x, y| constrained.contains_key(&key(x, y)))
                {
                    Some(v) => {
                        b.t.pts.truncate(2 * i as usize);
                        v
                    }
                    None => {
                        *steiner += 1;
                        i
                    }
                };
                b.rebuild_vt();
                work.push_front((u, m, other));
                work.push_front((m, w, other));
                work.push_front((m, z, s));
                work.push_front((a, m, s));
            }
        }
    }

    Ok(())
}

/// The constrained Delaunay triangulation of a planar straight-line graph.
///
/// Every segment is a union of output edges; every other edge satisfies the empty-circle
/// property with respect to the points it sees (checked exactly). Points on a segment split
/// it; collinear overlapping segments merge; crossing segments are split at a new point (or
/// rejected, per `options`). Triangles are kept by flood fill as `options` says; region seeds
/// give attributes and area bounds.
///
/// Errors: `InvalidInput` for what [`Pslg::validate`] finds, for crossing segments when
/// splitting is off (both named), for a hole or region seed outside the triangulation (named).
pub fn triangulate_pslg(pslg: &Pslg, options: &CdtOptions) -> Result<Cdt> {
    match build(pslg, options)? {
        Built::Empty(cdt) => Ok(cdt),
        Built::Ready(b, dup, steiner) => {
            let labels = domain_labels(&b, pslg, options)?;
            Ok(finish(b, &labels, pslg, dup, steiner))
        }
    }
}

/// The Delaunay triangulation with every segment recovered, or the triangle-less result of
/// collinear input.
pub(crate) enum Built {
    Empty(Cdt),
    Ready(Builder, Vec<u32>, usize),
}

pub(crate) fn build(pslg: &Pslg, options: &CdtOptions) -> Result<Built> {
    pslg.validate()?;
    let xy: Vec<f64> = pslg.points.iter().flatten().copied().collect();
    let d = crate::delaunay::delaunay(&xy, &Default::default())?;
    let dup = d.duplicate_of.clone();
    let canon = |v: u32| {
        if dup[v as usize] == NONE {
            v
        } else {
            dup[v as usize]
        }
    };
    if d.mesh.num_triangles() == 0 {
        return Ok(Built::Empty(Cdt {
            mesh: d.mesh,
            duplicate_of: dup,
            triangle_attribute: Vec::new(),
            triangle_max_area: Vec::new(),
            constrained_edges: Vec::new(),
            edge_segment: Vec::new(),
            num_steiner: 0,
        }));
    }
    let twin = d.mesh.twins()?.to_vec();
    let (coords, tris) = {
        let (_, c, t) = d.mesh.into_parts();
        (c, t)
    };
    let magnitude = coords.iter().fold(0.0f64, |m, &c| m.max(c.abs()));
    let mut b = Builder {
        t: Triangulation::from_parts(coords, None, tris, twin),
        vt: Vec::new(),
        constrained: IndexMap::default(),
        resolution: RESOLVED * magnitude,
    };
    b.rebuild_vt();

    // Pieces still to recover: (from, to, input segment). A segment given twice (its ends, or
    // their duplicates, either way round) is recovered once, as the first: the second, walked
    // across the first's crossings, found them again a unit in the last place off, and the
    // two copies' pieces made triangles of rounding's width.
    let mut seen = std::collections::HashSet::new();
    let mut work: VecDeque<(u32, u32, u32)> = pslg
        .segments
        .iter()
        .enumerate()
        .map(|(s, seg)| (canon(seg[0]), canon(seg[1]), s as u32))
        .filter(|&(a, b, _)| seen.insert((a.min(b), a.max(b))))
        .collect();
    let mut steiner = 0usize;
    loop {
        let before = steiner;
        recover(&mut b, &mut work, options, &mut steiner)?;
        if steiner == before {
            // Only a new point can take a constrained edge away (recovery and the Delaunay
            // flips never flip one), so without one every recovered edge is still there.
            break;
        }
        // A new point exactly on another constrained edge splits it: find such edges and
        // recover their pieces (the walk meets the point on them).
        let missing: Vec<((u32, u32), u32)> = b
            .constrained
            .iter()
            .filter(|&(&(x, y), _)| !b.has_edge(x, y))
            .map(|(&k, &s)| (k, s))
            .collect();
        if missing.is_empty() {
            break;
        }
        for ((x, y), s) in missing {
            b.constrained.remove(&(x, y));
            work.push_back((x, y, s));
        }
    }
    if steiner > 0 {
        // A point where segments cross moves the split segment off its old line a little, and
        // edges that it hid from each other may now see one another: check every edge once.
        let all: Vec<(u32, u32)> = (0..b.t.twin.len() as u32)
            .filter(|&h| b.t.twin[h as usize] > h && b.t.twin[h as usize] != NONE)
            .map(|h| (b.t.vert(h), b.t.vert(next(h))))
            .collect();
        b.restore_delaunay(all);
    }
    Ok(Built::Ready(b, dup, steiner))
}

/// Per triangle: -1 outside the domain (exterior, holes), else 0, or 1 + the index of the last
/// region seed whose flood reaches it.
pub(crate) fn domain_labels(b: &Builder, pslg: &Pslg, options: &CdtOptions) -> Result<Vec<i32>> {
    let nt = b.t.tris.len();
    let flags = b.constrained_half_edges();
    let crossing = |h: u32| flags[h as usize];
    let locate_seed = |q: [f64; 2], what: &str| -> Result<u32> {
        match b.t.locate(q, 0) {
            Location::Inside(t) => Ok(t),
            Location::OnEdge(h) => Ok(h / 3),
            Location::Vertex(v) => Ok(b.vt[v as usize]),
            Location::Outside(_) => Err(Error::invalid_input(format!(
                "{what} ({}, {}) is outside the triangulation",
                q[0], q[1]
            ))),
        }
    };
    // Depth: segments crossed from outside the hull, by a 0-1 breadth-first search.
    let mut depth = vec![u32::MAX; nt];
    let mut dq = VecDeque::new();
    for h in 0..3 * nt as u32 {
        if b.t.twin[h as usize] == NONE {
            let t = (h / 3) as usize;
            let dd = crossing(h) as u32;
            if dd < depth[t] {
                depth[t] = dd;
                if dd == 0 {
                    dq.push_front(t as u32)
                } else {
                    dq.push_back(t as u32)
                }
            }
        }
    }
    while let Some(t) = dq.pop_front() {
        for h in 3 * t..3 * t + 3 {
            let g = b.t.twin[h as usize];
            if g == NONE {
                continue;
            }
            let u = (g / 3) as usize;
            let dd = depth[t as usize] + crossing(h) as u32;
            if dd < depth[u] {
                depth[u] = dd;
                if crossing(h) {
                    dq.push_back(u as u32)
                } else {
                    dq.push_front(u as u32)
                }
            }
        }
    }
    let auto = options.auto_holes.unwrap_or(pslg.holes.is_empty());
    let mut keep: Vec<bool> = if options.convex_hull {
        vec![true; nt]
    } else if auto {
        depth.iter().map(|&dd| dd % 2 == 1).collect()
    } else {
        depth.iter().map(|&dd| dd > 0).collect()
    };
    let flood = |seed: u32, mark: &mut dyn FnMut(u32) -> bool| {
        let mut stack = vec![seed];
        while let Some(t) = stack.pop() {
            if !mark(t) {
                continue;
            }
            for h in 3 * t..3 * t + 3 {
                let g = b.t.twin[h as usize];
                if g != NONE && !crossing(h) {
                    stack.push(g / 3);
                }
            }
        }
    };
    for (k, &q) in pslg.holes.iter().enumerate() {
        let seed = locate_seed(q, &format!("hole {k}"))?;
        flood(seed, &mut |t| {
            std::mem::replace(&mut keep[t as usize], false)
        });
    }
    let mut label: Vec<i32> = keep.iter().map(|&k| if k { 0 } else { -1 }).collect();
    for (k, r) in pslg.regions.iter().enumerate() {
        let seed = locate_seed(r.point, &format!("region {k}"))?;
        let mut seen = vec![false; nt];
        flood(seed, &mut |t| {
            if std::mem::replace(&mut seen[t as usize], true) {
                return false;
            }
            if label[t as usize] >= 0 {
                label[t as usize] = k as i32 + 1;
            }
            true
        });
    }
    Ok(label)
}

/// The area bound of a triangle's region (0: none).
pub(crate) fn region_max_area(pslg: &Pslg, label: i32) -> f64 {
    if label > 0 {
        pslg.regions[label as usize - 1].max_area.max(0.0)
    } else {
        0.0
    }
}

/// The result: the domain's triangles, their attributes, the constrained edges.
pub(crate) fn finish(b: Builder, label: &[i32], pslg: &Pslg, dup: Vec<u32>, steiner: usize) -> Cdt {
    let mut out_tris = Vec::new();
    let (mut attr, mut area) = (Vec::new(), Vec::new());
    for (tri, &l) in b.t.tris.iter().zip(label) {
        if l >= 0 {
            out_tris.push(*tri);
            attr.push(if l > 0 {
                pslg.regions[l as usize - 1].attribute
            } else {
                0.0
            });
            area.push(region_max_area(pslg, l));
        }
    }
    let mut edges: Vec<([u32; 2], u32)> = b
        .constrained
        .iter()
        .map(|(&(x, y), &s)| ([x, y], s))
        .collect();
    edges.sort_unstable();
    let mut duplicate_of = dup;
    duplicate_of.resize(b.t.pts.len() / 2, NONE);
    Cdt {
        mesh: TriMesh::from_parts_unchecked(2, b.t.pts, out_tris),
        duplicate_of,
        triangle_attribute: attr,
        triangle_max_area: area,
        constrained_edges: edges.iter().map(|e| e.0).collect(),
        edge_segment: edges.iter().map(|e| e.1).collect(),
        num_steiner: steiner,
    }
}
