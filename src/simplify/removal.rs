//! Simplification by vertex removal (Schroeder, Zarge and Lorensen, 1992): a vertex is taken
//! out and the polygon of its neighbours triangulated anew, by the triangulation of least
//! error among those that keep the mesh valid, the better shaped between equal ones (dynamic
//! programming over the polygon, O(k^3) for k neighbours).
//!
//! Removals are priced by error quadrics (Garland and Heckbert), as edge collapses are: each
//! vertex carries the planes of its input triangles and its tangent plane, and a removal costs
//! the removed vertex's quadric at the point of the new triangulation nearest to it. Its planes
//! then pass to the corners of the triangle holding that point, by barycentric weight, so that
//! the error of earlier removals counts in the later ones around them (priced by the distance
//! to the fan's mean plane alone, as the original method does, the error does not add up:
//! fandisk to a tenth came out 2.8 % of the diagonal from the input, against 0.063 % now and
//! 0.036 % by edge collapse). The cheapest removal goes first, from the collapses' queue
//! with per-vertex version stamps.
//!
//! Three kinds of vertex go, as in the original method: an interior vertex (its hole filled
//! freely), a vertex on a feature line, where the line runs on (the line's two edges through it
//! become one, the new edge between its two neighbours on the line, and the hole is filled on
//! either side of it), and a boundary vertex (its two boundary edges become one, the hole's
//! polygon closed by the new boundary edge), unless the boundary is locked. A line's vertex
//! costs its quadric, which holds the line's planes as the collapses' do, at the nearest point
//! of the new line edge, and its planes pass to that edge's ends. Corners where three or more
//! lines meet, locked and non-manifold vertices stay; the output's vertices are input vertices
//! at their input positions, and genus, boundary loops and components are kept. In 2D a
//! boundary vertex goes only where the boundary is convex or straight there, so that the domain
//! never grows over what lies beyond it. A new triangle must not duplicate an edge already in
//! the mesh (the graph stays simple), nor may a new line edge, must not be degenerate (in 2D by
//! exact orientation tests), must keep within the normal-deviation bound of one of the fan's
//! triangles it spans (as a collapse holds each triangle to itself before), must face along
//! the input triangle whose slot it takes (the fan's triangle at its apex, one of those it
//! spans) and the input orientation gathered at its corners, and must not fold sharper than
//! 100 degrees (the bound of the collapses' fold check) against a neighbour where the fan did
//! not.

// Several arrays indexed by ring position are walked together.
#![allow(clippy::needless_range_loop)]

use super::heap::{Entry, Queue};
use super::options::{HoleFill, Simplified, SimplifyOptions};
use super::prefetch::prefetch;
use super::pricing::TIE_BREAK;
use super::quadric::{ErrorQuadrics, Quadric};
use super::setup::{is_line_edge, line_planes};
use super::validity::{MAX_FOLD_DEG, faces_along};
use crate::error::Result;
use crate::geom::predicates::orient2d;
use crate::geom::vec3::{
    P3, apart_squared, closest_on_triangle, cross, dot, smallest_angle_cos,
    smallest_angle_cos_of_sides, sub,
};
use crate::mesh::TriMesh;
use crate::mesh::edges::{EdgeGroups, origin, target};
use smallvec::SmallVec;

/// The most neighbours a removed vertex may have: the edges among them are held in one 64-bit
/// mask per neighbour. A vertex of more stays (no shared mesh has one, and the hole's
/// triangulation would cost some 40 000 candidate triangles).
const MAX_RING: usize = 64;

/// The weight of the new triangles' shapes in the choice of the hole's triangulation,
/// against the removed vertex's quadric error, in the ring's mean squared edge length.
const SHAPE_WEIGHT: f64 = 1e-3;

type Ring = SmallVec<[u32; 16]>;

/// What a vertex is to its removal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    /// Inside the surface, or at the end of a feature line: the hole is filled freely.
    Interior,
    /// On the boundary: the ring runs from one boundary neighbour to the other, and the
    /// polygon closes with the new boundary edge between them.
    Boundary,
    /// On a feature line, whose two neighbours on it are ring positions 0 and `q`: the new
    /// line edge between them splits the hole in two.
    Line { q: usize },
}

impl Kind {
    /// The ring position of the far end of the new line edge (the near one is position 0) in
    /// a ring of `k` neighbours as [`State::shaped`] gives it: the boundary's or the feature
    /// line's.
    fn line_end(self, k: usize) -> Option<usize> {
        match self {
            Kind::Interior => None,
            Kind::Boundary => Some(k - 1),
            Kind::Line { q } => Some(q),
        }
    }
}

/// A planned removal: the ring, the fan's triangles (triangle i holds ring[i] and
/// ring[i + 1]), the new triangles with the fan's slot each takes, its cost and error, where
/// the removed vertex's planes go (vertices and weights) and, for a line's vertex, the new
/// line edge.
struct Removal {
    ring: Ring,
    fan: Ring,
    new: SmallVec<[(usize, [u32; 3]); 14]>,
    cost: f64,
    error: f64,
    heirs: SmallVec<[(u32, f64); 3]>,
    line: Option<(u32, u32)>,
}

/// The dynamic programme's tables, n by n for n ring positions, kept between plans.
#[derive(Default)]
struct Scratch {
    /// The least cost (error and shape, see [`State::plan`]) over the valid triangulations of
    /// ring[i..=j].
    best: Vec<f64>,
    /// That triangulation's sharpest triangle (the cosine of its smallest angle), which
    /// [`HoleFill::MaxMinAngle`] compares first.
    worst: Vec<f64>,
    /// The apex of that triangulation's triangle on (i, j).
    split: Vec<usize>,
    /// That triangle's normal.
    normal: Vec<P3>,
    /// Per ring position, the ring positions it is joined to by an edge outside the fan.
    outside: Vec<u64>,
    /// Per pair of ring positions, the squared distance and the removed vertex's quadric at
    /// the midpoint.
    pairs: Vec<(f64, f64)>,
}

struct State {
    pos: Vec<P3>,
    planar: bool,
    tris: Vec<[u32; 3]>,
    alive: Vec<bool>,
    vt: Vec<Vec<u32>>,
    removable: Vec<bool>,
    removed: Vec<bool>,
    stamp: Vec<u32>,
    /// Each vertex's neighbours along boundary and feature lines.
    line: Vec<SmallVec<[u32; 2]>>,
    /// Whether each vertex is on the boundary (which no removal changes but its own).
    on_boundary: Vec<bool>,
    /// The quadric that prices removals, per vertex.
    q: Vec<Quadric>,
    /// The unit-weight quadric for the error reported, where it differs (area weighting, the
    /// lines' planes).
    qe: Option<Vec<Quadric>>,
    /// The input's orientation around each vertex: its input triangles' normals, summed, and
    /// those of the vertices whose planes it took on.
    gathered: Vec<[f32; 3]>,
    input_normal: Vec<P3>,
    cos_dev: f64,
    cos_fold: f64,
    /// The shape guard's bound, as minus the cosine of the smallest angle (None: no guard).
    min_quality: Option<f64>,
    fill: HoleFill,
}

/// The barycentric weights of `p`, a point of triangle `t`, clamped into the triangle.
fn barycentric(p: P3, t: [P3; 3]) -> [f64; 3] {
    let (e0, e1, d) = (sub(t[1], t[0]), sub(t[2], t[0]), sub(p, t[0]));
    let (a, b, c) = (dot(e0, e0), dot(e0, e1), dot(e1, e1));
    let (x, y) = (dot(d, e0), dot(d, e1));
    let den = a * c - b * b;
    if den <= 0.0 {
        return [1.0 / 3.0; 3];
    }
    let v = ((c * x - b * y) / den).clamp(0.0, 1.0);
    let w = ((a * y - b * x) / den).clamp(0.0, 1.0 - v);
    [1.0 - v - w, v, w]
}

/// The point of segment (`a`, `b`) nearest `p`, as the weight of `b`.
fn along(p: P3, a: P3, b: P3) -> f64 {
    let e = sub(b, a);
    let ee = dot(e, e);
    if ee > 0.0 {
        (dot(sub(p, a), e) / ee).clamp(0.0, 1.0)
    } else {
        0.5
    }
}

fn at_weight(a: P3, b: P3, t: f64) -> P3 {
    [0, 1, 2].map(|c| a[c] + t * (b[c] - a[c]))
}

impl State {
    fn normal(&self, t: [u32; 3]) -> P3 {
        let [a, b, c] = t.map(|v| self.pos[v as usize]);
        cross(sub(b, a), sub(c, a))
    }

    /// Writes the neighbours of `v` in the order of its fan into `ring` and the fan's
    /// triangles into `tris` (triangle i holds ring[i] and ring[i + 1]); returns whether the
    /// fan is open (the ring one longer than the fan, from one boundary neighbour to the
    /// other); `None` unless the fan is one disk. (Filled in place: a ring is planned many
    /// times over, and moving it out by value cost a tenth of the run.)
    fn ring(&self, v: u32, ring: &mut Ring, tris: &mut Ring) -> Option<bool> {
        let fan = &self.vt[v as usize];
        if fan.is_empty() || fan.len() > MAX_RING {
            return None;
        }
        // Each triangle (v, a, b) gives the ring step a -> b.
        let mut next: SmallVec<[(u32, u32, u32); 16]> = SmallVec::new();
        for &t in fan {
            let tri = self.tris[t as usize];
            let i = tri.iter().position(|&x| x == v)?;
            next.push((tri[(i + 1) % 3], tri[(i + 2) % 3], t));
        }
        // An open fan (a boundary vertex's: no other is open) starts where no step ends.
        let open = self.on_boundary[v as usize];
        let start = if open {
            next.iter().position(|s| !next.iter().any(|t| t.1 == s.0))?
        } else {
            0
        };
        if !open && fan.len() < 3 || open && fan.len() >= MAX_RING {
            return None;
        }
        let first = next[start];
        ring.clear();
        tris.clear();
        ring.push(first.0);
        tris.push(first.2);
        let mut cur = first.1;
        loop {
            if cur == ring[0] {
                if open {
                    return None;
                }
                break;
            }
            ring.push(cur);
            match next.iter().find(|s| s.0 == cur) {
                Some(step) => {
                    tris.push(step.2);
                    cur = step.1;
                }
                None if open => break,
                None => return None,
            }
            if tris.len() > fan.len() {
                return None;
            }
        }
        (tris.len() == fan.len()).then_some(open)
    }

    /// The ring and fan of `v` as [`State::ring`] writes them, turned for a line's vertex so
    /// that one of its line neighbours comes first; returns what kind of removal it is, None
    /// where `v` may not go.
    fn shaped(&self, v: u32, ring: &mut Ring, fan: &mut Ring) -> Option<Kind> {
        if !self.removable[v as usize] || self.removed[v as usize] {
            return None;
        }
        let open = self.ring(v, ring, fan)?;
        let line = &self.line[v as usize];
        if open {
            // Its two boundary edges are its only lines.
            let ends = (ring[0], ring[ring.len() - 1]);
            let only_ends = line.len() == 2 && line.contains(&ends.0) && line.contains(&ends.1);
            return only_ends.then_some(Kind::Boundary);
        }
        match line.len() {
            0 | 1 => Some(Kind::Interior),
            2 => {
                let k = ring.len();
                let p = ring.iter().position(|&x| x == line[0])?;
                let q = ring.iter().position(|&x| x == line[1])?;
                ring.rotate_left(p);
                fan.rotate_left(p);
                Some(Kind::Line { q: (q + k - p) % k })
            }
            _ => None,
        }
    }

    /// What removing `v` costs about, without planning it, with the tie-break of
    /// [`State::plan`]; None where `v` may not go. A line's vertex: exactly, its quadric at the
    /// nearest point of the new line edge. Otherwise: its quadric at the least of its
    /// projection onto the mean plane of its fan (area-weighted, through the fan's centroid),
    /// where a smooth hole's triangulation passes near, and the midpoints between its
    /// neighbours, one of which a diagonal along a crease or a ridge passes through.
    /// Mostly a little below the plan's cost, so that what comes up is planned and, if
    /// dearer, queued again: an estimate above it holds back a removal whose turn has come
    /// (the projection alone does so for a crease's vertices). Fandisk to a tenth comes out
    /// 0.063 % of the diagonal from the input (sampled Hausdorff), against 0.94 % queued by
    /// the projection alone and 0.65 % with every vertex planned whenever its fan changes
    /// (which also took the bunny three times as long); the rocker-arm 0.57 % against 0.59
    /// and 0.67, the bunny 0.28 % against 0.36 and 0.33.
    fn estimate(&self, v: u32) -> Option<f64> {
        let (mut ring, mut fan) = (Ring::new(), Ring::new());
        let kind = self.shaped(v, &mut ring, &mut fan)?;
        let pv = self.pos[v as usize];
        let q = &self.q[v as usize];
        let tie = TIE_BREAK * self.spread(v, &ring);
        if let Some(e) = kind.line_end(ring.len()) {
            let (a, b) = (ring[0], ring[e]);
            let (pa, pb) = (self.pos[a as usize], self.pos[b as usize]);
            return Some(q.eval(at_weight(pa, pb, along(pv, pa, pb))) + tie);
        }
        let (mut n, mut c, mut area) = ([0.0; 3], [0.0; 3], 0.0);
        for &t in &fan {
            let tri = self.tris[t as usize];
            let tn = self.normal(tri);
            let a = dot(tn, tn).sqrt();
            for x in tri {
                let p = self.pos[x as usize];
                for i in 0..3 {
                    c[i] += a * p[i] / 3.0;
                }
            }
            for i in 0..3 {
                n[i] += tn[i];
            }
            area += a;
        }
        let nn = dot(n, n);
        let mut least = f64::INFINITY;
        if nn > 0.0 && area > 0.0 {
            let h = dot(sub(pv, c.map(|x| x / area)), n) / nn;
            least = q.eval([0, 1, 2].map(|i| pv[i] - h * n[i]));
        }
        for (i, &a) in ring.iter().enumerate() {
            let pa = self.pos[a as usize];
            for &b in &ring[i + 1..] {
                let pb = self.pos[b as usize];
                least = least.min(q.eval([0, 1, 2].map(|c| 0.5 * (pa[c] + pb[c]))));
            }
        }
        Some(least + tie)
    }

    /// The mean squared distance from `v` to its neighbours `ring`: the scale of the
    /// tie-break between removals and of the shape term in the fill.
    fn spread(&self, v: u32, ring: &[u32]) -> f64 {
        let pv = self.pos[v as usize];
        ring.iter()
            .map(|&x| {
                let d = sub(self.pos[x as usize], pv);
                dot(d, d)
            })
            .sum::<f64>()
            / ring.len() as f64
    }

    /// The removal of `v` with its hole's best valid triangulation, priced; None where `v`
    /// may not go or no triangulation of its hole is valid.
    fn plan(&self, v: u32, s: &mut Scratch) -> Option<Removal> {
        let (mut ring_buf, mut fan_buf) = (Ring::new(), Ring::new());
        let kind = self.shaped(v, &mut ring_buf, &mut fan_buf)?;
        // Read through slices: each index of a small vector asks where its items are.
        let (ring, fan): (&[u32], &[u32]) = (&ring_buf, &fan_buf);
        let k = ring.len();
        let pv = self.pos[v as usize];
        // The polygons to fill, as intervals of ring positions closed by the edge between
        // their ends: the ring (closed by its last side, or by the new boundary edge); for a
        // line's vertex the two sides of the new line edge, with the ring's first position
        // again at k, so that both are intervals.
        let (n, two) = match kind {
            Kind::Interior | Kind::Boundary => (k, [(0, k - 1); 2]),
            Kind::Line { q } => (k + 1, [(0, q), (q, k)]),
        };
        let polygons = &two[..n - k + 1];
        // The ring positions, the first again at k for a line's vertex.
        let ext: Ring = if n > k {
            ring.iter().chain(&ring[..1]).copied().collect()
        } else {
            Ring::new()
        };
        let ext: &[u32] = if n > k { &ext } else { ring };
        let r = |i: usize| ext[i];
        let wrap = |i: usize| if i == k { 0 } else { i };
        let fan_normals: SmallVec<[P3; 16]> = fan
            .iter()
            .map(|&t| self.normal(self.tris[t as usize]))
            .collect();
        // In 2D the fan's orientation, which every new triangle keeps.
        let side = if self.planar {
            let t = self.tris[fan[0] as usize];
            let o = orient2d(self.flat(t[0]), self.flat(t[1]), self.flat(t[2]));
            if o == 0.0 {
                // A degenerate input triangle has no side to keep: its corners stay.
                return None;
            }
            // A boundary vertex where the boundary turns outward (reflex) would grow the
            // domain over the triangle (v, ends), which may hold other parts of the mesh.
            if kind == Kind::Boundary {
                let turn = orient2d(self.flat(v), self.flat(ring[0]), self.flat(ring[k - 1]));
                if turn != 0.0 && (turn > 0.0) != (o > 0.0) {
                    return None;
                }
            }
            o
        } else {
            0.0
        };
        // The edges among the ring outside the fan (the diagonals that would repeat them),
        // and across each of the fan's far edges the triangle outside, whose fold with the
        // fan's triangle there no new triangle may sharpen past the bound.
        s.outside.clear();
        s.outside.resize(k, 0);
        let mut across: SmallVec<[Option<P3>; 16]> = SmallVec::from_elem(None, k);
        // The triangles outside with all three corners on the ring, as masks of ring
        // positions: a new triangle on three existing edges must not repeat one.
        let (mut caps, mut num_caps) = ([0u64; 4], 0);
        // The triangles beyond the fan's far edge when the fan is one triangle, and whether
        // one of them runs along it the other way (its twin).
        let (mut beyond_count, mut twin) = (0, false);
        // The ring's fans lie anywhere in a large mesh: their triangles asked for first, all
        // at once, so that their misses overlap.
        for &a in ring {
            for &t in &self.vt[a as usize] {
                prefetch(&self.tris[t as usize]);
            }
        }
        for a in 0..k {
            let next = (a < fan.len()).then(|| ring[(a + 1) % k]);
            for &t in &self.vt[ring[a] as usize] {
                let tri = self.tris[t as usize];
                if tri.contains(&v) {
                    continue;
                }
                let (mut corners, mut on_ring) = (0u64, 0);
                for x in tri {
                    if let Some(b) = ring.iter().position(|&r| r == x) {
                        corners |= 1u64 << b;
                        on_ring += 1;
                        if b != a {
                            s.outside[a] |= 1u64 << b;
                        }
                    }
                }
                // Each such triangle once, from its first corner on the ring.
                if on_ring == 3 && corners & ((1u64 << a) - 1) == 0 {
                    // More is a tangle of a few triangles, left as it is.
                    if num_caps == caps.len() {
                        return None;
                    }
                    caps[num_caps] = corners;
                    num_caps += 1;
                }
                if k == 2 && a == 0 && corners == 3 {
                    beyond_count += 1;
                    let i = tri.iter().position(|&x| x == ring[1]).unwrap_or(0);
                    twin |= tri[(i + 1) % 3] == ring[0];
                }
                if across[a].is_none() && next.is_some_and(|x| tri.contains(&x)) {
                    let n = self.normal(tri);
                    let f = fan_normals[a];
                    let folded = dot(n, f) < self.cos_fold * (dot(n, n) * dot(f, f)).sqrt();
                    // A fold the fan already made is the input's: not held against the hole.
                    across[a] = (!folded).then_some(n);
                }
            }
        }
        // The new line edge must not be an edge already; where it is one of the ring's sides
        // (the fan's triangle there dies), not a line already. Removing a boundary vertex of
        // one triangle opens the edge across from it, which must have a triangle beyond.
        let end = kind.line_end(k);
        let line = end.map(|e| (ring[0], ring[e]));
        if let Some(e) = end {
            let (a, b) = (ring[0], ring[e]);
            let beyond = s.outside[0] & (1u64 << e) != 0;
            let refused = self.line[a as usize].contains(&b)
                || match kind {
                    // Its one triangle goes, and the edge across opens: the triangle beyond,
                    // its twin, must be the only one, or the component would go or come apart.
                    Kind::Boundary if k == 2 => !(beyond_count == 1 && twin),
                    Kind::Boundary => beyond,
                    // One of the ring's sides is an edge already (the fan's triangle there
                    // dies); any other must not be.
                    _ => e != 1 && e != k - 1 && beyond,
                };
            if refused {
                return None;
            }
        }
        let floor = self.min_quality.map_or(f64::NEG_INFINITY, |bound| {
            let sharpest = fan
                .iter()
                .map(|&t| -smallest_angle_cos(self.tris[t as usize].map(|x| self.pos[x as usize])))
                .fold(f64::INFINITY, f64::min);
            bound.min(sharpest)
        });
        let spread = self.spread(v, ring);
        let inputs: SmallVec<[P3; 16]> =
            fan.iter().map(|&t| self.input_normal[t as usize]).collect();
        let gv = self.gathered[v as usize];
        let folds = |n: P3, o: P3| dot(n, o) < self.cos_fold * (dot(n, n) * dot(o, o)).sqrt();
        // The ring's side that closes an interior vertex's polygon, and the triangle across it.
        let closing_side = (kind == Kind::Interior).then_some((0, k - 1));
        // Whether triangle (i, m, j) of the ring positions, of corners `p` and normal `n`, may
        // be made (the fold across a diagonal is tested in the programme, against its other
        // side).
        let valid = |i: usize, m: usize, j: usize, p: [P3; 3], n: P3| -> bool {
            if self.planar {
                let o = orient2d(self.flat(r(i)), self.flat(r(m)), self.flat(r(j)));
                if o == 0.0 || (o > 0.0) != (side > 0.0) {
                    return false;
                }
            } else {
                let (u, w) = (sub(p[1], p[0]), sub(p[2], p[0]));
                let nn = dot(n, n);
                if !apart_squared(nn, dot(u, u), dot(w, w))
                    || !fan_normals[i..j]
                        .iter()
                        .any(|&f| dot(n, f) > self.cos_dev * (nn * dot(f, f)).sqrt())
                    || dot(n, inputs[m]) <= 0.0
                {
                    return false;
                }
                let g = [r(i), r(m), r(j)].map(|x| self.gathered[x as usize]);
                if !faces_along(n, [0, 1, 2].map(|c| g[0][c] + g[1][c] + g[2][c] + gv[c])) {
                    return false;
                }
                // Against the triangles outside across the fan's far edges it takes.
                for (a, b) in [(i, m), (m, j)] {
                    if b == a + 1 && across[a].is_some_and(|o| folds(n, o)) {
                        return false;
                    }
                }
                if closing_side == Some((i, j)) && across[k - 1].is_some_and(|o| folds(n, o)) {
                    return false;
                }
            }
            // No diagonal that is an edge already (the polygons' closing edges were tested),
            // nor a triangle that is one already.
            let corners = (1u64 << i) | (1 << m) | (1 << wrap(j));
            [(i, m), (m, j), (i, j)].iter().all(|&(a, b)| {
                b == a + 1 || polygons.contains(&(a, b)) || s.outside[a] & (1 << wrap(b)) == 0
            }) && !caps[..num_caps].contains(&corners)
        };
        // The triangulation of least error: the removed vertex's quadric integrated over
        // the new triangles (exactly, by the rule of the edges' midpoints, for a quadratic),
        // so that the hole is filled along the planes the vertex stands for (across a crease
        // or a ridge, the diagonal along it); between triangulations of equal error (flat
        // regions), the better shaped, by each triangle's area times how far its smallest
        // angle's cosine exceeds an equilateral triangle's, weighed against squared
        // distances of [`SHAPE_WEIGHT`] times the ring's mean squared edge length. The
        // shape guard holds each triangle: under its bound only where the fan was as sharp,
        // so that slivers of the input do not pin their vertices.
        let qv = &self.q[v as usize];
        let shape_weight = SHAPE_WEIGHT * spread;
        let at = |i: usize, j: usize| i * n + j;
        // Per pair of ring positions, i < j: the squared distance and the quadric at the
        // midpoint (each pair serves every triangle on it).
        s.pairs.clear();
        s.pairs.resize(n * n, (0.0, 0.0));
        for i in 0..n {
            let a = self.pos[r(i) as usize];
            for j in i + 1..n {
                let b = self.pos[r(j) as usize];
                let d = sub(b, a);
                let m = [0, 1, 2].map(|c| 0.5 * (a[c] + b[c]));
                s.pairs[at(i, j)] = (dot(d, d), qv.eval(m));
            }
        }
        s.best.clear();
        s.best.resize(n * n, f64::INFINITY);
        let max_min = self.fill == HoleFill::MaxMinAngle;
        s.worst.clear();
        s.worst.resize(n * n, f64::INFINITY);
        s.split.clear();
        s.split.resize(n * n, usize::MAX);
        s.normal.clear();
        s.normal.resize(n * n, [0.0; 3]);
        for &(lo, hi) in polygons {
            for i in lo..hi {
                s.best[at(i, i + 1)] = 0.0;
                s.worst[at(i, i + 1)] = f64::NEG_INFINITY;
            }
            for len in 2..=hi - lo {
                for i in lo..=hi - len {
                    let j = i + len;
                    for m in i + 1..j {
                        let sum = s.best[at(i, m)] + s.best[at(m, j)];
                        // The sharpest of the two sides (-inf for an edge of the ring), under
                        // MaxMinAngle compared before the sum.
                        let sides = s.worst[at(i, m)].max(s.worst[at(m, j)]);
                        let (now, now_worst) = (s.best[at(i, j)], s.worst[at(i, j)]);
                        let beaten = |worst: f64, value: f64| {
                            if max_min {
                                worst > now_worst || (worst == now_worst && value >= now)
                            } else {
                                value >= now
                            }
                        };
                        if beaten(sides, sum) {
                            continue;
                        }
                        let p = [r(i), r(m), r(j)].map(|x| self.pos[x as usize]);
                        let tn = self.normal([r(i), r(m), r(j)]);
                        let [(lim, eim), (lmj, emj), (lij, eij)] =
                            [at(i, m), at(m, j), at(i, j)].map(|x| s.pairs[x]);
                        let quality = -smallest_angle_cos_of_sides(lim, lmj, lij);
                        if quality < floor {
                            continue;
                        }
                        let e = eim + emj + eij;
                        let area = 0.5 * dot(tn, tn).sqrt();
                        let value = sum + area * (e / 3.0 + shape_weight * (-0.5 - quality));
                        let worst = sides.max(-quality);
                        if beaten(worst, value) || !valid(i, m, j, p, tn) {
                            continue;
                        }
                        // Nor a sharp fold across a diagonal, against the triangle chosen
                        // beyond it.
                        if !self.planar
                            && ((m > i + 1 && folds(tn, s.normal[at(i, m)]))
                                || (j > m + 1 && folds(tn, s.normal[at(m, j)])))
                        {
                            continue;
                        }
                        s.best[at(i, j)] = value;
                        s.worst[at(i, j)] = worst;
                        s.split[at(i, j)] = m;
                        s.normal[at(i, j)] = tn;
                    }
                }
            }
            if s.best[at(lo, hi)] == f64::INFINITY {
                return None;
            }
        }
        // Each ring position strictly inside a polygon is the apex of one new triangle,
        // which takes the slot of the fan's triangle there (one of those it spans, whose
        // input normal it was held to); the others' triangles die.
        let mut new: SmallVec<[(usize, [u32; 3]); 14]> = SmallVec::new();
        let mut stack: SmallVec<[(usize, usize); 16]> = SmallVec::from_slice(polygons);
        while let Some((i, j)) = stack.pop() {
            if j <= i + 1 {
                continue;
            }
            let m = s.split[at(i, j)];
            new.push((m, [r(i), r(m), r(j)]));
            stack.push((i, m));
            stack.push((m, j));
        }
        new.sort_unstable_by_key(|x| x.0);
        // Where the removed vertex's planes go: a line's vertex's to the ends of the new line
        // edge, at its point nearest the vertex; otherwise to the corners of the new
        // triangle nearest it.
        let (point, heirs) = if let Some((a, b)) = line {
            let (pa, pb) = (self.pos[a as usize], self.pos[b as usize]);
            let t = along(pv, pa, pb);
            (
                at_weight(pa, pb, t),
                SmallVec::from_slice(&[(a, 1.0 - t), (b, t)]),
            )
        } else {
            let (mut nearest, mut d2, mut point) = (0, f64::INFINITY, pv);
            for (i, (_, t)) in new.iter().enumerate() {
                let [a, b, c] = t.map(|x| self.pos[x as usize]);
                let p = closest_on_triangle(pv, a, b, c);
                let d = sub(p, pv);
                if dot(d, d) < d2 {
                    (nearest, d2, point) = (i, dot(d, d), p);
                }
            }
            let t = new[nearest].1;
            let weights = barycentric(point, t.map(|x| self.pos[x as usize]));
            (point, (0..3).map(|c| (t[c], weights[c])).collect())
        };
        // Between equal errors (flat regions), the vertex with the shortest edges first, so
        // that the mesh thins evenly.
        let qe = self.qe.as_ref().map_or(qv, |e| &e[v as usize]);
        let cost = qv.eval(point) + TIE_BREAK * spread;
        Some(Removal {
            ring: ring_buf,
            fan: fan_buf,
            new,
            cost,
            error: qe.eval(point).sqrt(),
            heirs,
            line,
        })
    }

    fn flat(&self, v: u32) -> [f64; 2] {
        let p = self.pos[v as usize];
        [p[0], p[1]]
    }

    /// Replaces the fan by the new triangles (in the slots they take; the fan's other
    /// triangles die), hands the removed vertex's planes and orientation on and joins its
    /// lines; returns the triangles removed (two, or one at the boundary).
    fn apply(&mut self, v: u32, r: &Removal) -> usize {
        let mut kept = 0u64;
        for &(slot, t) in &r.new {
            self.tris[r.fan[slot] as usize] = t;
            kept |= 1 << slot;
        }
        for (slot, &t) in r.fan.iter().enumerate() {
            if kept & (1 << slot) == 0 {
                self.alive[t as usize] = false;
            }
        }
        for &x in &r.ring {
            let alive = &self.alive;
            let tris = &self.tris;
            let list = &mut self.vt[x as usize];
            list.retain(|&t| alive[t as usize] && tris[t as usize].contains(&x));
            for &(slot, _) in &r.new {
                let t = r.fan[slot];
                if self.tris[t as usize].contains(&x) && !list.contains(&t) {
                    list.push(t);
                }
            }
            self.stamp[x as usize] += 1;
        }
        let (qv, gv) = (self.q[v as usize], self.gathered[v as usize]);
        let qev = self.qe.as_ref().map(|e| e[v as usize]);
        for &(x, w) in &r.heirs {
            self.q[x as usize] = self.q[x as usize].add(&qv.scaled(w));
            if let (Some(e), Some(qev)) = (self.qe.as_mut(), qev) {
                e[x as usize] = e[x as usize].add(&qev.scaled(w));
            }
            // Only signs are read: every heir takes the whole orientation.
            let g = &mut self.gathered[x as usize];
            *g = [0, 1, 2].map(|i| g[i] + gv[i]);
        }
        for x in std::mem::take(&mut self.line[v as usize]) {
            self.line[x as usize].retain(|y| *y != v);
        }
        if let Some((a, b)) = r.line {
            self.line[a as usize].push(b);
            self.line[b as usize].push(a);
        }
        self.vt[v as usize].clear();
        self.removed[v as usize] = true;
        r.fan.len() - r.new.len()
    }
}

/// Each vertex's neighbours along boundary and feature lines (edges sharper than
/// `feature_angle_deg`), with the lines' planes added to the quadrics `q` (and, unit-weight,
/// to the error quadrics `qe`, made where there are lines), as the collapses hold lines; the
/// vertices of non-manifold edges and the corners where three or more lines meet, or the
/// boundary's vertices where `lock_boundary`, made unremovable; and which vertices are on the
/// boundary.
fn lines(
    mesh: &TriMesh,
    o: &SimplifyOptions,
    input_normal: &[P3],
    unit_area: f64,
    q: &mut [Quadric],
    qe: &mut Option<Vec<Quadric>>,
    removable: &mut [bool],
) -> (Vec<SmallVec<[u32; 2]>>, Vec<bool>) {
    let (tris, nv) = (mesh.triangles(), mesh.num_vertices());
    let mut line: Vec<SmallVec<[u32; 2]>> = vec![SmallVec::new(); nv];
    let mut on_boundary = vec![false; nv];
    let mut stays = vec![false; nv];
    for g in EdgeGroups::new(mesh).iter() {
        let (a, b) = (origin(tris, g[0]), target(tris, g[0]));
        let is_line = is_line_edge(
            (a, b),
            g,
            input_normal,
            o.feature_angle_deg,
            &mut on_boundary,
            &mut stays,
        );
        if !is_line {
            continue;
        }
        line[a as usize].push(b);
        line[b as usize].push(a);
        // The error quadrics part from the pricing ones at the first line's planes.
        let errors = qe.get_or_insert_with(|| q.to_vec());
        let ends = (mesh.point3(a as usize), mesh.point3(b as usize));
        for planes in line_planes(ends, g, input_normal, o.area_weighted, unit_area) {
            for x in [a as usize, b as usize] {
                errors[x] = errors[x].add(&planes.error);
                planes.add_to(&mut q[x]);
            }
        }
    }
    for v in 0..nv {
        if stays[v] || line[v].len() > 2 || (o.lock_boundary && on_boundary[v]) {
            removable[v] = false;
        }
    }
    (line, on_boundary)
}

/// Simplification by vertex removal; the options' stop criteria, locks, boundary lock, feature
/// angle, area weighting, normal deviation and minimum angle apply as for edge collapse (the
/// error is the root of the removed vertex's unit-weight quadric at the nearest point of the
/// new triangles, or of the new line edge, relative to the bounding-box diagonal, as the
/// collapses report theirs).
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
    let unit_area = if o.area_weighted {
        super::setup::mean_area(&input_normal)
    } else {
        1.0
    };
    let (verts, qe) =
        super::setup::plane_quadrics(&pos, &tris, &input_normal, o.area_weighted, unit_area);
    let mut qe = match qe {
        ErrorQuadrics::All(q) => Some(q),
        ErrorQuadrics::Lined(_) => None,
    };
    let mut q: Vec<Quadric> = verts.iter().map(|v| v.q).collect();
    let mut removable = vec![true; nv];
    for &v in &o.locked {
        removable[v as usize] = false;
    }
    let (line, on_boundary) = lines(
        mesh,
        o,
        &input_normal,
        unit_area,
        &mut q,
        &mut qe,
        &mut removable,
    );
    let diag = super::run::bbox_diagonal(&pos);
    let mut s = State {
        planar: dim == 2,
        q,
        line,
        on_boundary,
        gathered: verts.iter().map(|v| v.gathered).collect(),
        qe,
        pos,
        tris,
        alive: vec![true; nt],
        vt,
        removable,
        removed: vec![false; nv],
        stamp: vec![0; nv],
        input_normal,
        cos_dev: o.max_normal_deviation_deg.to_radians().cos(),
        cos_fold: MAX_FOLD_DEG.to_radians().cos(),
        min_quality: (o.min_angle_deg > 0.0).then(|| -o.min_angle_deg.to_radians().cos()),
        fill: o.hole_fill,
    };
    let goal = o.target_count(nt);
    let max_error = super::run::max_error(o, diag);
    let mut scratch = Scratch::default();
    // The collapses' queue (only its cheap end ordered: a binary heap of a million-triangle
    // mesh's entries, far beyond the caches, took a third of bunny-loop2's run in its sifts).
    // An entry's edge is the vertex twice, its time the vertex's stamp.
    let entry = |s: &State, v: u32, cost: f64| Entry::new(cost, v, v, s.stamp[v as usize]);
    let mut queue = Queue::new(
        (0..nv as u32)
            .filter_map(|v| s.estimate(v).map(|c| entry(&s, v, c)))
            .collect(),
    );
    let (mut count, mut error, mut removals) = (nt, 0.0f64, 0usize);
    let mut reporter = super::run::Reporter::new(nt, goal);
    while count > goal {
        if !reporter.keep_going(count, progress) {
            return Ok(None);
        }
        let current = |e: &Entry| !s.removed[e.a as usize] && s.stamp[e.a as usize] == e.time;
        // Each change of a fan queues its vertex again and leaves the old entry stale: past
        // two entries per vertex left, the stale ones go.
        if queue.len() > 2 * (nv - removals) + 1024 {
            queue.retain(current);
        }
        let Some(e) = queue.pop_current(current) else {
            break;
        };
        let v = e.a;
        // Planned when it comes up, and queued again at its cost where that is dearer than
        // the estimate it was queued at (or than the cost of a plan before a removal beside
        // it changed which diagonals are free).
        let Some(plan) = s.plan(v, &mut scratch) else {
            continue;
        };
        let priced = entry(&s, v, plan.cost);
        if !priced.no_dearer_than(&e) {
            queue.push(priced);
            continue;
        }
        if plan.error > max_error {
            continue;
        }
        count -= s.apply(v, &plan);
        removals += 1;
        error = error.max(plan.error);
        for &x in &plan.ring {
            if let Some(c) = s.estimate(x) {
                queue.push(entry(&s, x, c));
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
