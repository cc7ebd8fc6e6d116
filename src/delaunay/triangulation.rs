//! The incremental Delaunay kernel: triangles with twin half-edges, point location by walking,
//! insertion inside, on an edge or outside the hull, and Lawson's edge flips.
//!
//! Half-edge `h = 3*t + i` runs from `v[h]` to `v[next(h)]`; `twin[h]` is the opposite
//! half-edge or `NONE` on the convex hull. Triangles are counter-clockwise. The triangulation
//! is Delaunay for the symbolically perturbed in-circle test ([`crate::geom::predicates::incircle_sos`]) after every
//! insertion, which is what makes the straight walk terminate.

use crate::geom::predicates::{incircle, orient2d, perturbed};
use crate::mesh::NONE;

#[inline]
pub(crate) fn next(h: u32) -> u32 {
    if h % 3 == 2 { h - 2 } else { h + 1 }
}

#[inline]
pub(crate) fn prev(h: u32) -> u32 {
    if h % 3 == 0 { h + 2 } else { h - 1 }
}

/// Where a point lies relative to the triangulation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Location {
    /// Strictly inside triangle `t`.
    Inside(u32),
    /// In the relative interior of the edge of half-edge `h`.
    OnEdge(u32),
    /// At vertex `v` exactly.
    Vertex(u32),
    /// Outside the convex hull; hull half-edge `h` sees the point strictly.
    Outside(u32),
}

/// A Delaunay triangulation under construction.
#[derive(Debug, Clone)]
pub struct Triangulation {
    /// Every point, inserted or not, in the kernel's own numbering: x0 y0 x1 y1 ...
    pub pts: Vec<f64>,
    /// The priority of each point for breaking in-circle ties (its input index); `None` when
    /// the kernel numbering is the input numbering.
    pub rank: Option<Vec<u32>>,
    /// Three vertex indices per triangle.
    pub tris: Vec<[u32; 3]>,
    /// The twin of each half-edge, or `NONE` on the hull.
    pub twin: Vec<u32>,
    /// A triangle near the last insertion, where the next walk starts.
    pub last: u32,
    stack: Vec<u32>,
    /// Flips performed so far.
    pub flips: u64,
    journal: Journal,
}

/// While active, the slots an insertion changes, each saved before its first change, so that
/// the insertion can be taken back ([`Triangulation::undo`]).
#[derive(Debug, Clone, Default)]
struct Journal {
    active: bool,
    /// The number of triangles when it began: slots from here on are new.
    len: usize,
    saved: Vec<(u32, [u32; 3], [u32; 3])>,
    /// Per slot, the journal (numbered by `epoch`) that last saved it: one look-up tells
    /// whether a slot is saved already.
    stamp: Vec<u32>,
    epoch: u32,
}

impl Triangulation {
    /// A triangulation of the single triangle `(a, b, c)`, which must be counter-clockwise.
    pub fn new(
        pts: Vec<f64>,
        rank: Option<Vec<u32>>,
        a: u32,
        b: u32,
        c: u32,
        capacity: usize,
    ) -> Self {
        let mut tris = Vec::with_capacity(capacity);
        let mut twin = Vec::with_capacity(3 * capacity);
        tris.push([a, b, c]);
        twin.extend_from_slice(&[NONE; 3]);
        Triangulation {
            pts,
            rank,
            tris,
            twin,
            last: 0,
            stack: Vec::new(),
            flips: 0,
            journal: Journal::default(),
        }
    }

    /// A triangulation from triangles and twins already known to be valid.
    pub fn from_parts(
        pts: Vec<f64>,
        rank: Option<Vec<u32>>,
        tris: Vec<[u32; 3]>,
        twin: Vec<u32>,
    ) -> Self {
        Triangulation {
            pts,
            rank,
            tris,
            twin,
            last: 0,
            stack: Vec::new(),
            flips: 0,
            journal: Journal::default(),
        }
    }

    /// The number of triangles.
    pub fn num_triangles(&self) -> usize {
        self.tris.len()
    }

    /// Takes the triangulation apart into (points, triangles, twins).
    pub fn into_parts(self) -> (Vec<f64>, Vec<[u32; 3]>, Vec<u32>) {
        (self.pts, self.tris, self.twin)
    }

    #[inline(always)]
    pub(crate) fn p(&self, i: u32) -> [f64; 2] {
        let i = 2 * i as usize;
        [self.pts[i], self.pts[i + 1]]
    }

    #[inline(always)]
    fn rank(&self, i: u32) -> u32 {
        match &self.rank {
            Some(r) => r[i as usize],
            None => i,
        }
    }

    /// Whether `d` is inside the circle of the counter-clockwise triangle (a, b, c), ties broken
    /// by symbolic perturbation (the ranks are read only on an exact tie).
    #[inline(always)]
    pub(crate) fn in_circle(&self, a: u32, b: u32, c: u32, d: u32) -> bool {
        let (pa, pb, pc, pd) = (self.p(a), self.p(b), self.p(c), self.p(d));
        let det = incircle(pa, pb, pc, pd);
        if det != 0.0 {
            return det > 0.0;
        }
        perturbed(
            pa,
            pb,
            pc,
            pd,
            self.rank(a),
            self.rank(b),
            self.rank(c),
            self.rank(d),
        )
    }

    /// The vertex at the tail of half-edge `h`.
    #[inline(always)]
    pub(crate) fn vert(&self, h: u32) -> u32 {
        self.tris.as_flattened()[h as usize]
    }

    #[inline(always)]
    fn set_tri(&mut self, t: u32, a: u32, b: u32, c: u32) {
        self.tris[t as usize] = [a, b, c];
    }

    /// Saves slot t for [`Self::undo`] before its first change, when a journal is kept (`NONE`
    /// / 3 and new slots are past the journal's length and skipped). Each operation saves the
    /// slots it will change, its own and its neighbours' whose twins it relinks, up front.
    #[inline(always)]
    fn save(&mut self, t: u32) {
        let j = &self.journal;
        if j.active && (t as usize) < j.len && j.stamp[t as usize] != j.epoch {
            self.save_slot(t);
        }
    }

    #[inline(never)]
    fn save_slot(&mut self, t: u32) {
        let j = &mut self.journal;
        j.stamp[t as usize] = j.epoch;
        let b = 3 * t as usize;
        let twins = [self.twin[b], self.twin[b + 1], self.twin[b + 2]];
        j.saved.push((t, self.tris[t as usize], twins));
    }

    /// Starts keeping what the next insertion changes, so that [`Self::undo`] can take it back.
    pub(crate) fn begin_undoable(&mut self) {
        let j = &mut self.journal;
        j.active = true;
        j.len = self.tris.len();
        j.saved.clear();
        if j.stamp.len() < j.len {
            j.stamp.resize(j.len, 0);
        }
        j.epoch = j.epoch.wrapping_add(1);
        if j.epoch == 0 {
            j.stamp.fill(0);
            j.epoch = 1;
        }
    }

    /// Keeps what was done since [`Self::begin_undoable`].
    pub(crate) fn commit(&mut self) {
        self.journal.active = false;
        self.journal.saved.clear();
    }

    /// Takes back everything done since [`Self::begin_undoable`]: every changed slot gets its
    /// old triangle and twins, new slots go. Slot numbers are as they were, so what pointed at
    /// triangles before points at the same ones again.
    pub(crate) fn undo(&mut self) {
        self.journal.active = false;
        for k in 0..self.journal.saved.len() {
            let (t, tri, twins) = self.journal.saved[k];
            let b = 3 * t as usize;
            self.tris[t as usize] = tri;
            self.twin[b..b + 3].copy_from_slice(&twins);
        }
        let len = self.journal.len;
        self.tris.truncate(len);
        self.twin.truncate(3 * len);
        self.last = self.last.min(len as u32 - 1);
        self.journal.saved.clear();
    }

    #[inline(always)]
    fn orient_edge(&self, h: u32, q: [f64; 2]) -> f64 {
        orient2d(self.p(self.vert(h)), self.p(self.vert(next(h))), q)
    }

    #[inline]
    pub(crate) fn link(&mut self, h: u32, g: u32) {
        self.twin[h as usize] = g;
        if g != NONE {
            self.twin[g as usize] = h;
        }
    }

    pub(crate) fn new_triangle(&mut self, a: u32, b: u32, c: u32) -> u32 {
        let t = self.num_triangles() as u32;
        self.tris.push([a, b, c]);
        self.twin.extend_from_slice(&[NONE; 3]);
        t
    }

    /// A borrowed view for walking.
    #[inline(always)]
    pub fn view(&self) -> View<'_> {
        View {
            pts: &self.pts,
            tris: &self.tris,
            twin: &self.twin,
        }
    }

    /// Locates `q` by a straight visibility walk from triangle `start` (see [`View::locate`]).
    #[inline(always)]
    pub fn locate(&self, q: [f64; 2], start: u32) -> Location {
        self.view().locate(q, start)
    }

    /// Inserts point `i` (not yet a vertex), starting the walk at `self.last`. Returns the
    /// vertex it coincides with when it duplicates one (nothing is changed then).
    #[inline]
    pub fn insert(&mut self, i: u32) -> Option<u32> {
        self.insert_with(i, |_, _| false)
    }

    /// [`Triangulation::insert`], never flipping an edge (a, b) for which `blocked(a, b)`:
    /// the constrained edges of a constrained triangulation.
    #[inline]
    pub fn insert_with(&mut self, i: u32, blocked: impl Fn(u32, u32) -> bool) -> Option<u32> {
        let q = self.p(i);
        match self.locate(q, self.last) {
            Location::Vertex(w) => return Some(w),
            Location::Inside(t) => self.split_triangle(t, i),
            Location::OnEdge(h) => self.split_edge(h, i),
            Location::Outside(h) => self.insert_outside(h, i),
        }
        self.legalize(i, blocked);
        None
    }

    /// Inserts `i` at a location found beforehand (not [`Location::Vertex`]), never flipping a
    /// blocked edge. An [`Location::OnEdge`] location splits that edge even when rounding put
    /// `i` a hair off it (a segment's split point, say); the caller checks the new triangles.
    pub(crate) fn insert_at(&mut self, i: u32, at: Location, blocked: impl Fn(u32, u32) -> bool) {
        match at {
            Location::Vertex(_) => return,
            Location::Inside(t) => self.split_triangle(t, i),
            Location::OnEdge(h) => self.split_edge(h, i),
            Location::Outside(h) => self.insert_outside(h, i),
        }
        self.legalize(i, blocked);
    }

    /// Inserts `i` strictly inside triangle `t`: three triangles around it.
    fn split_triangle(&mut self, t: u32, i: u32) {
        let base = 3 * t as usize;
        let [a, b, c] = self.tris[t as usize];
        let (tab, tbc, tca) = (self.twin[base], self.twin[base + 1], self.twin[base + 2]);
        for s in [t, tbc / 3, tca / 3] {
            self.save(s);
        }
        let t1 = self.new_triangle(b, c, i);
        let t2 = self.new_triangle(c, a, i);
        self.tris[t as usize][2] = i; // t = (a, b, i)
        self.link(3 * t, tab);
        self.link(3 * t1, tbc);
        self.link(3 * t2, tca);
        self.link(3 * t + 1, 3 * t1 + 2); // b->i with i->b
        self.link(3 * t1 + 1, 3 * t2 + 2); // c->i with i->c
        self.link(3 * t2 + 1, 3 * t + 2); // a->i with i->a
        self.stack.extend_from_slice(&[3 * t, 3 * t1, 3 * t2]);
        self.last = t;
    }

    /// Inserts `i` in the interior of the edge of half-edge `h`: two or four triangles.
    fn split_edge(&mut self, h: u32, i: u32) {
        let t = h / 3;
        let (a, b, c) = (self.vert(h), self.vert(next(h)), self.vert(prev(h)));
        let (tbc, tca) = (self.twin[next(h) as usize], self.twin[prev(h) as usize]);
        let g = self.twin[h as usize];
        for s in [t, tbc / 3, tca / 3] {
            self.save(s);
        }
        if g != NONE {
            for s in [
                g / 3,
                self.twin[next(g) as usize] / 3,
                self.twin[prev(g) as usize] / 3,
            ] {
                self.save(s);
            }
        }
        // t becomes (c, a, i); t1 = (b, c, i).
        self.set_tri(t, c, a, i);
        let t1 = self.new_triangle(b, c, i);
        self.link(3 * t, tca);
        self.link(3 * t1, tbc);
        self.link(3 * t + 2, 3 * t1 + 1); // i->c with c->i
        self.stack.extend_from_slice(&[3 * t, 3 * t1]);
        if g == NONE {
            self.twin[3 * t as usize + 1] = NONE; // a->i on the hull
            self.twin[3 * t1 as usize + 2] = NONE; // i->b on the hull
        } else {
            let u = g / 3;
            let d = self.vert(prev(g));
            let (tad, tdb) = (self.twin[next(g) as usize], self.twin[prev(g) as usize]);
            // u becomes (a, d, i); u1 = (d, b, i).
            self.set_tri(u, a, d, i);
            let u1 = self.new_triangle(d, b, i);
            self.link(3 * u, tad);
            self.link(3 * u1, tdb);
            self.link(3 * u + 1, 3 * u1 + 2); // d->i with i->d
            self.link(3 * u + 2, 3 * t + 1); // i->a with a->i
            self.link(3 * u1 + 1, 3 * t1 + 2); // b->i with i->b
            self.stack.extend_from_slice(&[3 * u, 3 * u1]);
        }
        self.last = t;
    }

    /// The hull's vertices, counter-clockwise from the tail of the first hull half-edge.
    pub fn hull(&self) -> Vec<u32> {
        let Some(start) = (0..self.twin.len() as u32).find(|&h| self.twin[h as usize] == NONE)
        else {
            return Vec::new();
        };
        let mut hull = Vec::new();
        let mut h = start;
        loop {
            hull.push(self.vert(h));
            h = self.hull_next(h);
            if h == start {
                return hull;
            }
        }
    }

    /// The hull half-edge leaving the head of hull half-edge `h`.
    fn hull_next(&self, h: u32) -> u32 {
        let mut e = next(h);
        while self.twin[e as usize] != NONE {
            e = next(self.twin[e as usize]);
        }
        e
    }

    /// The hull half-edge entering the tail of hull half-edge `h`.
    fn hull_prev(&self, h: u32) -> u32 {
        let mut e = prev(h);
        while self.twin[e as usize] != NONE {
            e = prev(self.twin[e as usize]);
        }
        e
    }

    /// Inserts `i` outside the hull, seen strictly by hull half-edge `h`: a fan of triangles
    /// over every hull edge that sees it.
    fn insert_outside(&mut self, h: u32, i: u32) {
        let q = self.p(i);
        let (a, b) = (self.vert(h), self.vert(next(h)));
        // Find the neighbours before attaching anything, while the hull is intact.
        self.save(h / 3);
        let first = self.new_triangle(b, a, i);
        self.link(3 * first, h);
        self.stack.push(3 * first);
        self.last = first;
        // Forward from b: the triangle's open edge i->b waits for the next triangle's b->i.
        let mut open = 3 * first + 2;
        let mut e = self.hull_next(h);
        while self.orient_edge(e, q) < 0.0 {
            let (x, y) = (self.vert(e), self.vert(next(e)));
            let following = self.hull_next(e);
            self.save(e / 3);
            let t = self.new_triangle(y, x, i);
            self.link(3 * t, e);
            self.link(3 * t + 1, open);
            open = 3 * t + 2;
            self.stack.push(3 * t);
            e = following;
        }
        // Backward from a: the first triangle's open edge a->i waits for i->a.
        let mut open = 3 * first + 1;
        let mut e = self.hull_prev(h);
        while self.orient_edge(e, q) < 0.0 {
            let (x, y) = (self.vert(e), self.vert(next(e)));
            let preceding = self.hull_prev(e);
            self.save(e / 3);
            let t = self.new_triangle(y, x, i);
            self.link(3 * t, e);
            self.link(3 * t + 2, open);
            open = 3 * t + 1;
            self.stack.push(3 * t);
            e = preceding;
        }
    }

    /// Lawson's flips from the edges on the stack, each opposite the new vertex `i` in its
    /// triangle, until every edge around `i` is locally Delaunay.
    #[inline(always)]
    fn legalize(&mut self, i: u32, blocked: impl Fn(u32, u32) -> bool) {
        while let Some(h) = self.stack.pop() {
            let g = self.twin[h as usize];
            if g == NONE {
                continue;
            }
            let (a, b) = (self.vert(h), self.vert(next(h)));
            if blocked(a, b) {
                continue;
            }
            debug_assert_eq!(self.vert(prev(h)), i);
            let d = self.vert(prev(g));
            if self.in_circle(a, b, i, d) {
                let (t, u) = self.flip(h);
                self.stack.push(3 * t);
                self.stack.push(3 * u);
            }
        }
    }

    /// Flips the edge of half-edge `h` (in triangle (a, b, c), twin in (b, a, d)) to c-d.
    /// The triangles become (a, d, c) and (d, b, c), each with its outer edge opposite c in
    /// slot 0; returns them.
    pub fn flip(&mut self, h: u32) -> (u32, u32) {
        let g = self.twin[h as usize];
        let (t, u) = (h / 3, g / 3);
        let (a, b, c) = (self.vert(h), self.vert(next(h)), self.vert(prev(h)));
        let d = self.vert(prev(g));
        let (tbc, tca) = (self.twin[next(h) as usize], self.twin[prev(h) as usize]);
        let (tad, tdb) = (self.twin[next(g) as usize], self.twin[prev(g) as usize]);
        for s in [t, u, tbc / 3, tca / 3, tad / 3, tdb / 3] {
            self.save(s);
        }
        self.set_tri(t, a, d, c);
        self.set_tri(u, d, b, c);
        self.link(3 * t, tad);
        self.link(3 * t + 2, tca);
        self.link(3 * u, tdb);
        self.link(3 * u + 1, tbc);
        self.link(3 * t + 1, 3 * u + 2);
        self.flips += 1;
        (t, u)
    }
}

/// A triangulation's arrays, borrowed: what point location needs.
#[derive(Clone, Copy)]
pub struct View<'a> {
    /// x0 y0 x1 y1 ...
    pub pts: &'a [f64],
    /// Three vertices per triangle, counter-clockwise.
    pub tris: &'a [[u32; 3]],
    /// The twin of each half-edge, `NONE` on the boundary.
    pub twin: &'a [u32],
}

impl View<'_> {
    #[inline(always)]
    fn p(&self, i: u32) -> [f64; 2] {
        let i = 2 * i as usize;
        [self.pts[i], self.pts[i + 1]]
    }

    #[inline(always)]
    fn vert(&self, h: u32) -> u32 {
        self.tris.as_flattened()[h as usize]
    }

    #[inline(always)]
    fn orient_edge(&self, h: u32, q: [f64; 2]) -> f64 {
        orient2d(self.p(self.vert(h)), self.p(self.vert(next(h))), q)
    }

    fn num_triangles(&self) -> usize {
        self.tris.len()
    }

    /// Barycentric coordinates of `q` in triangle `t`.
    pub fn barycentric(&self, t: u32, q: [f64; 2]) -> [f64; 3] {
        let [a, b, c] = self.tris[t as usize].map(|v| self.p(v));
        crate::geom::constructions::barycentric(a, b, c, q)
    }

    /// Locates `q` by a straight visibility walk from triangle `start`, which terminates in a
    /// Delaunay triangulation; past a step budget (never reached in one) it scans every
    /// triangle instead.
    pub fn locate(&self, q: [f64; 2], start: u32) -> Location {
        let nt = self.num_triangles() as u32;
        let mut t = if start < nt { start } else { 0 };
        let mut came = NONE;
        let budget = 4 * nt as usize + 64;
        'walk: for _ in 0..budget {
            let base = 3 * t;
            let mut o = [0.0f64; 3];
            for k in 0..3 {
                let h = base + k;
                if h == came {
                    o[k as usize] = 1.0;
                    continue;
                }
                o[k as usize] = self.orient_edge(h, q);
                if o[k as usize] < 0.0 {
                    let g = self.twin[h as usize];
                    if g == NONE {
                        return Location::Outside(h);
                    }
                    came = g;
                    t = g / 3;
                    continue 'walk;
                }
            }
            return self.classify(t, o, q);
        }
        self.locate_by_scan(q, false)
            .expect("a point outside every triangle is seen by a boundary edge")
    }

    fn classify(&self, t: u32, o: [f64; 3], q: [f64; 2]) -> Location {
        let base = 3 * t;
        for k in 0..3 {
            let w = self.vert(base + k);
            if self.p(w) == q {
                return Location::Vertex(w);
            }
        }
        match (0..3).find(|&k| o[k as usize] == 0.0) {
            Some(k) => Location::OnEdge(base + k),
            None => Location::Inside(t),
        }
    }

    /// Locates `q` by testing every triangle; with `inside_only`, `None` when no triangle
    /// contains it, else a boundary half-edge that sees it.
    pub fn locate_by_scan(&self, q: [f64; 2], inside_only: bool) -> Option<Location> {
        for t in 0..self.num_triangles() as u32 {
            let o = [0, 1, 2].map(|k| self.orient_edge(3 * t + k, q));
            if o.iter().all(|&x| x >= 0.0) {
                return Some(self.classify(t, o, q));
            }
        }
        if inside_only {
            return None;
        }
        (0..self.twin.len() as u32)
            .find(|&h| self.twin[h as usize] == NONE && self.orient_edge(h, q) < 0.0)
            .map(Location::Outside)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_rng::lcg;

    /// Every insertion taken back leaves the triangulation exactly as it was, slot for slot,
    /// whether the point fell inside a triangle, on an edge or outside the hull; a kept one
    /// is the same as an insertion without a journal.
    #[test]
    fn undo_restores_every_slot() {
        let mut s = 7u64;
        let mut pts = vec![0.0, 0.0, 1.0, 0.0, 0.0, 1.0];
        for _ in 0..200 {
            pts.extend([lcg(&mut s), lcg(&mut s)]);
        }
        let n = pts.len() / 2;
        let mut t = Triangulation::new(pts, None, 0, 1, 2, 4 * n);
        for i in 3..n as u32 {
            assert_eq!(t.insert(i), None);
        }
        let mut plain = t.clone();
        let probes = [
            [0.3, 0.3],                 // inside
            [0.5, 0.0],                 // on the hull edge (0,0)-(1,0)
            [1.5, 1.5],                 // outside the hull
            [lcg(&mut s), lcg(&mut s)], // anywhere
        ];
        for q in probes {
            let i = (t.pts.len() / 2) as u32;
            t.pts.extend_from_slice(&q);
            let at = t.locate(q, 0);
            let (tris, twin) = (t.tris.clone(), t.twin.clone());
            t.begin_undoable();
            t.insert_at(i, at, |_, _| false);
            assert_ne!(t.tris, tris, "{q:?}: the insertion changed nothing");
            t.undo();
            assert_eq!(t.tris, tris, "{q:?}");
            assert_eq!(t.twin, twin, "{q:?}");
            t.begin_undoable();
            t.insert_at(i, at, |_, _| false);
            t.commit();
            plain.pts.extend_from_slice(&q);
            plain.insert_at(i, at, |_, _| false);
            assert_eq!(t.tris, plain.tris, "{q:?}");
            assert_eq!(t.twin, plain.twin, "{q:?}");
        }
    }
}
