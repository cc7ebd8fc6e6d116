//! Divide-and-conquer Delaunay triangulation (Guibas and Stolfi, 1985) with alternating cuts
//! (Dwyer, 1987): halves split at the median by x and by y in turn, each merge done in the
//! frame where its cut is vertical, by the rising bubble between the lower common tangents.
//!
//! The edges live in a primal quad-edge structure: each undirected edge is a pair of directed
//! edges `e` and `e ^ 1` with their origin and their next and previous edges counter-clockwise
//! around it; the faces follow from that rotation system. The in-circle test is the same
//! perturbed one as the incremental algorithm's, so both give the same triangulation.

use crate::geom::predicates::{incircle, orient2d, perturbed};

const DELETED: u32 = u32::MAX;

struct QuadEdge<'a> {
    pts: &'a [[f64; 2]],
    org: Vec<u32>,
    onext: Vec<u32>,
    oprev: Vec<u32>,
}

impl QuadEdge<'_> {
    #[inline]
    fn sym(e: u32) -> u32 {
        e ^ 1
    }

    #[inline]
    fn dest(&self, e: u32) -> u32 {
        self.org[(e ^ 1) as usize]
    }

    #[inline]
    fn lnext(&self, e: u32) -> u32 {
        self.oprev[(e ^ 1) as usize]
    }

    #[inline]
    fn rprev(&self, e: u32) -> u32 {
        self.onext[(e ^ 1) as usize]
    }

    #[inline]
    fn p(&self, v: u32) -> [f64; 2] {
        self.pts[v as usize]
    }

    fn make_edge(&mut self, a: u32, b: u32) -> u32 {
        let e = self.org.len() as u32;
        self.org.extend_from_slice(&[a, b]);
        self.onext.extend_from_slice(&[e, e + 1]);
        self.oprev.extend_from_slice(&[e, e + 1]);
        e
    }

    fn splice(&mut self, a: u32, b: u32) {
        let (an, bn) = (self.onext[a as usize], self.onext[b as usize]);
        self.onext[a as usize] = bn;
        self.onext[b as usize] = an;
        self.oprev[bn as usize] = a;
        self.oprev[an as usize] = b;
    }

    /// A new edge from the destination of `a` to the origin of `b`, in the face they share.
    fn connect(&mut self, a: u32, b: u32) -> u32 {
        let e = self.make_edge(self.dest(a), self.org[b as usize]);
        let la = self.lnext(a);
        self.splice(e, la);
        self.splice(Self::sym(e), b);
        e
    }

    fn delete(&mut self, e: u32) {
        let ep = self.oprev[e as usize];
        self.splice(e, ep);
        let s = Self::sym(e);
        let sp = self.oprev[s as usize];
        self.splice(s, sp);
        self.org[e as usize] = DELETED;
        self.org[s as usize] = DELETED;
    }

    #[inline]
    fn ccw(&self, a: u32, b: u32, c: u32) -> bool {
        orient2d(self.p(a), self.p(b), self.p(c)) > 0.0
    }

    fn right_of(&self, x: u32, e: u32) -> bool {
        self.ccw(x, self.dest(e), self.org[e as usize])
    }

    fn left_of(&self, x: u32, e: u32) -> bool {
        self.ccw(x, self.org[e as usize], self.dest(e))
    }

    /// d inside the circle of counter-clockwise (a, b, c), with the perturbation's tie-break.
    fn in_circle(&self, a: u32, b: u32, c: u32, d: u32, rank: &[u32]) -> bool {
        if d == a || d == b || d == c {
            return false;
        }
        let (pa, pb, pc, pd) = (self.p(a), self.p(b), self.p(c), self.p(d));
        let det = incircle(pa, pb, pc, pd);
        if det != 0.0 {
            return det > 0.0;
        }
        let r = |v: u32| rank[v as usize];
        perturbed(pa, pb, pc, pd, r(a), r(b), r(c), r(d))
    }
}

/// The sort key of a point in the frame of a cut: by x then y for axis 0, by y then -x (the
/// frame turned a quarter) for axis 1; orientation tests do not see the turn.
#[inline]
fn key(p: [f64; 2], axis: usize) -> (f64, f64) {
    if axis == 0 {
        (p[0], p[1])
    } else {
        (p[1], -p[0])
    }
}

fn less(a: [f64; 2], b: [f64; 2], axis: usize) -> std::cmp::Ordering {
    let (ka, kb) = (key(a, axis), key(b, axis));
    ka.0.total_cmp(&kb.0).then(ka.1.total_cmp(&kb.1))
}

struct Builder<'a> {
    q: QuadEdge<'a>,
    rank: &'a [u32],
}

impl Builder<'_> {
    /// The counter-clockwise hull edge out of the lowest vertex and the clockwise hull edge out
    /// of the highest vertex, by `axis`, walking the hull from hull edge `start` (which has the
    /// outer face on its right).
    fn extremes(&self, start: u32, axis: usize) -> (u32, u32) {
        let (mut lo, mut hi) = (start, start);
        let mut e = start;
        loop {
            let o = self.q.org[e as usize];
            if less(self.q.p(o), self.q.p(self.q.org[lo as usize]), axis).is_lt() {
                lo = e;
            }
            if less(self.q.p(o), self.q.p(self.q.org[hi as usize]), axis).is_gt() {
                hi = e;
            }
            e = self.q.rprev(e);
            if e == start {
                break;
            }
        }
        // hi leaves the highest vertex counter-clockwise; the clockwise edge out of it is the
        // reverse of the hull edge entering it.
        let mut enter = start;
        loop {
            let next = self.q.rprev(enter);
            if next == hi {
                break;
            }
            enter = next;
        }
        (lo, QuadEdge::sym(enter))
    }

    /// Triangulates `idx` (at least 2 distinct points), cutting along `axis`; returns the
    /// extreme hull edges by `want` (see [`Builder::extremes`]).
    fn build(&mut self, idx: &mut [u32], axis: usize, want: usize) -> (u32, u32) {
        let pts = self.q.pts;
        if idx.len() <= 3 {
            idx.sort_by(|&a, &b| less(pts[a as usize], pts[b as usize], axis));
            let r = self.base(idx);
            return if want == axis {
                r
            } else {
                self.extremes(r.0, want)
            };
        }
        let mid = idx.len() / 2;
        idx.select_nth_unstable_by(mid, |&a, &b| less(pts[a as usize], pts[b as usize], axis));
        let (left, right) = idx.split_at_mut(mid);
        let other = 1 - axis;
        let (ldo, ldi) = self.build(left, other, axis);
        let (rdi, rdo) = self.build(right, other, axis);
        let r = self.merge(ldo, ldi, rdi, rdo);
        if want == axis {
            r
        } else {
            self.extremes(r.0, want)
        }
    }

    fn base(&mut self, s: &[u32]) -> (u32, u32) {
        let q = &mut self.q;
        if s.len() == 2 {
            let a = q.make_edge(s[0], s[1]);
            return (a, QuadEdge::sym(a));
        }
        let a = q.make_edge(s[0], s[1]);
        let b = q.make_edge(s[1], s[2]);
        q.splice(QuadEdge::sym(a), b);
        if q.ccw(s[0], s[1], s[2]) {
            q.connect(b, a);
            (a, QuadEdge::sym(b))
        } else if q.ccw(s[0], s[2], s[1]) {
            let c = q.connect(b, a);
            (QuadEdge::sym(c), c)
        } else {
            (a, QuadEdge::sym(b))
        }
    }

    fn merge(&mut self, mut ldo: u32, mut ldi: u32, mut rdi: u32, mut rdo: u32) -> (u32, u32) {
        let q = &mut self.q;
        // The lower common tangent.
        loop {
            if q.left_of(q.org[rdi as usize], ldi) {
                ldi = q.lnext(ldi);
            } else if q.right_of(q.org[ldi as usize], rdi) {
                rdi = q.rprev(rdi);
            } else {
                break;
            }
        }
        let mut basel = q.connect(QuadEdge::sym(rdi), ldi);
        if q.org[ldi as usize] == q.org[ldo as usize] {
            ldo = QuadEdge::sym(basel);
        }
        if q.org[rdi as usize] == q.org[rdo as usize] {
            rdo = basel;
        }
        // The rising bubble.
        loop {
            let valid = |q: &QuadEdge, e: u32, basel: u32| q.right_of(q.dest(e), basel);
            let mut lcand = q.onext[QuadEdge::sym(basel) as usize];
            if valid(q, lcand, basel) {
                while q.in_circle(
                    q.dest(basel),
                    q.org[basel as usize],
                    q.dest(lcand),
                    q.dest(q.onext[lcand as usize]),
                    self.rank,
                ) {
                    let t = q.onext[lcand as usize];
                    q.delete(lcand);
                    lcand = t;
                }
            }
            let mut rcand = q.oprev[basel as usize];
            if valid(q, rcand, basel) {
                while q.in_circle(
                    q.dest(basel),
                    q.org[basel as usize],
                    q.dest(rcand),
                    q.dest(q.oprev[rcand as usize]),
                    self.rank,
                ) {
                    let t = q.oprev[rcand as usize];
                    q.delete(rcand);
                    rcand = t;
                }
            }
            let (lv, rv) = (valid(q, lcand, basel), valid(q, rcand, basel));
            if !lv && !rv {
                break;
            }
            basel = if !lv
                || (rv
                    && q.in_circle(
                        q.dest(lcand),
                        q.org[lcand as usize],
                        q.org[rcand as usize],
                        q.dest(rcand),
                        self.rank,
                    )) {
                q.connect(rcand, QuadEdge::sym(basel))
            } else {
                q.connect(QuadEdge::sym(basel), QuadEdge::sym(lcand))
            };
        }
        (ldo, rdo)
    }
}

/// Triangulates the distinct points `distinct` (indices into `pts`, at least 3, not all
/// collinear) and returns counter-clockwise triangles; `rank` breaks in-circle ties.
pub fn triangulate(pts: &[[f64; 2]], rank: &[u32], distinct: &[u32]) -> Vec<[u32; 3]> {
    let mut idx = distinct.to_vec();
    let cap = 6 * idx.len();
    let mut b = Builder {
        q: QuadEdge {
            pts,
            org: Vec::with_capacity(cap),
            onext: Vec::with_capacity(cap),
            oprev: Vec::with_capacity(cap),
        },
        rank,
    };
    if idx.len() >= 2 {
        b.build(&mut idx, 0, 0);
    }
    let q = &b.q;
    let mut seen = vec![false; q.org.len()];
    let mut tris = Vec::with_capacity(2 * distinct.len());
    for e in 0..q.org.len() as u32 {
        if seen[e as usize] || q.org[e as usize] == DELETED {
            continue;
        }
        let (e1, e2) = (q.lnext(e), q.lnext(q.lnext(e)));
        if q.lnext(e2) == e {
            seen[e as usize] = true;
            seen[e1 as usize] = true;
            seen[e2 as usize] = true;
            let t = [q.org[e as usize], q.org[e1 as usize], q.org[e2 as usize]];
            if q.ccw(t[0], t[1], t[2]) {
                tris.push(t);
            }
        }
    }
    tris
}
