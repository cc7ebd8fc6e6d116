//! What a run starts from: the error quadrics of the triangles' planes, of each vertex's
//! tangent plane and of the boundary and feature lines, the lines themselves, and the vertices
//! that never move.

use super::collapse::{Fan, State, Vert, corner_of, key};
use super::options::{Criterion, Operator, SimplifyOptions};
use super::parallel::{BLOCK, both, in_blocks, inner, map_blocks, map_indices, shared_out};
use super::quadric::{ErrorQuadrics, Quadric};
use super::validity::MAX_FOLD_DEG;
use crate::geom::vec3::{cross, div, dot, is_crease, norm, sub};
use crate::graph::UnionFind;
use crate::mesh::TriMesh;
use crate::mesh::connectivity::walks_one_fan;
use crate::mesh::edges::{EdgeGroups, origin, target};
use std::collections::HashSet;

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

/// The weight of each input vertex's tangent plane (across the input normals gathered there)
/// in its quadric, against a triangle's plane; the same under area weighting, where it counts
/// in mean triangles. The triangles' planes alone price a needle as nearly free: they all hold
/// its axis, so its tip slides down onto its base at little cost, and the rocker-arm to 10 %
/// cut a spike of half a percent of the diagonal (its largest error: Hausdorff 0.508 % of the
/// diagonal, against 0.346 % for the next point). The tangent plane across the tip prices that
/// slide by its length. Hausdorff error (% of the diagonal) at weights 0, 2, 4 and 8: the
/// rocker-arm to 10 % 0.508, 0.392, 0.315 and 0.338, to 1 % 1.77, 1.97, 2.17 and 2.16; the
/// bunny to 10 % 0.231, 0.231, 0.219 and 0.214, to 1 % 0.96, 0.91, 0.99 and 1.07; fandisk to
/// 10 % 0.040, 0.032, 0.033 and 0.041, to 1 % 1.45, 2.62, 2.18 and 1.26 (at a hundredth the
/// largest error moves by chance from one place to another). The RMS errors stay within 11 %.
/// Above 2, rough height fields folded past [`MAX_FOLD_DEG`] across the far edges of the
/// triangles around a merged vertex, which the fold check does not compare (test
/// `simplification_makes_no_sharp_fold`: 151 degrees at 3, 166 at 4), and boundaries strayed
/// further from the input than its vertices from the output (test
/// `boundaries_stay_on_the_surface`).
const TANGENT_WEIGHT: f64 = 2.0;

/// The area of the equilateral triangle on a unit edge.
const EQUILATERAL: f64 = 0.433_012_701_892_219_3;

/// The mean area of the non-degenerate triangles with these (unnormalised) normals, 1 for
/// none.
pub(super) fn mean_area(normals: &[[f64; 3]]) -> f64 {
    let (sum, count) = normals
        .iter()
        .map(|&n| 0.5 * norm(n))
        .filter(|&a| a > 0.0)
        .fold((0.0, 0usize), |(s, c), a| (s + a, c + 1));
    if count > 0 { sum / count as f64 } else { 1.0 }
}

/// What a run starts from: the state, the input's twins (for the first queue entries), its
/// bounding-box diagonal, and its cut in halves where one is worth making (see `halves`).
pub(super) type Start<'a, 'm> = (
    State<'a>,
    Option<std::borrow::Cow<'m, [u32]>>,
    f64,
    Option<super::halves::Cut>,
);

/// What the setup reads of the mesh first: the positions, the triangles and their normals, and
/// the triangles that may be degenerate (where the caller looks for caps to flip: see `caps`).
pub(super) struct Prepared {
    pos: Vec<[f64; 3]>,
    tris: Vec<[u32; 3]>,
    normals: Vec<[f64; 3]>,
    pub(super) maybe_caps: Vec<u32>,
}

/// The normal (unnormalised, in the corners' order) of the triangle of corners `p`, from the
/// corner across its longest side, and whether it is [`apart`](crate::geom::vec3::apart) there.
fn normal_across_longest(p: [[f64; 3]; 3]) -> ([f64; 3], bool) {
    let side = |i: usize| sub(p[(i + 2) % 3], p[(i + 1) % 3]);
    let length = |i: usize| {
        let s = side(i);
        dot(s, s)
    };
    let i = (0..3)
        .max_by(|&a, &b| length(a).total_cmp(&length(b)))
        .unwrap_or(0);
    let (u, v) = (sub(p[(i + 1) % 3], p[i]), sub(p[(i + 2) % 3], p[i]));
    let n = cross(u, v);
    (n, crate::geom::vec3::apart(n, u, v))
}

/// The positions, triangles and normals of `mesh`; on all threads when `parallel` and the mesh
/// is large.
pub(super) fn prepare(mesh: &TriMesh, parallel: bool) -> Prepared {
    // The run's first pass, of a few operations an item, is shared out only from
    // `shared_out`'s size. Below, the helper thread (see `helper`), just started, would keep
    // it waiting (fandisk's and the rocker-arm's positions and normals, whose setup is shared
    // out because they are cut in halves, took 0.30 and 0.47 ms on two threads against 0.20
    // and 0.26 ms on one), and starts meanwhile.
    let parallel = parallel && shared_out(mesh.num_triangles());
    let pos: Vec<[f64; 3]> = map_indices(parallel, mesh.num_vertices(), |v| mesh.point3(v));
    let tris: Vec<[u32; 3]> = mesh.triangles().to_vec();
    // The normals tell, as they come, which triangles may be degenerate (rarely any).
    let mut normals = vec![[0.0; 3]; tris.len()];
    let maybe_caps = in_blocks(parallel, &mut normals, &tris, |first, normals, tris| {
        let mut caps = Vec::new();
        for (t, (n, tri)) in normals.iter_mut().zip(tris).enumerate() {
            let p0 = pos[tri[0] as usize];
            let (u, v) = (sub(pos[tri[1] as usize], p0), sub(pos[tri[2] as usize], p0));
            *n = cross(u, v);
            if !crate::geom::vec3::apart(*n, u, v) {
                // From a corner with two long sides the product may be all rounding (a needle
                // whose other two corners are an ulp apart, as remeshing made one, had its
                // normal turned 100 degrees); from the corner across the longest side it is
                // as exact as it gets.
                let (best, apart) = normal_across_longest(tri.map(|c| pos[c as usize]));
                *n = best;
                if !apart {
                    caps.push((first + t) as u32);
                }
            }
        }
        caps
    })
    .concat();
    Prepared {
        pos,
        tris,
        normals,
        maybe_caps,
    }
}

/// The triangles around each vertex, in the triangles' order.
fn fans(nv: usize, tris: &[[u32; 3]]) -> Vec<Fan> {
    let mut vt: Vec<Fan> = vec![Fan::default(); nv];
    for (t, tri) in tris.iter().enumerate() {
        for &v in tri {
            vt[v as usize].push(t as u32);
        }
    }
    vt
}

/// Whether the edge (`a`, `b`) of half-edges `group` is a line: the boundary's, or a crease
/// sharper than `feature_angle_deg` (0: none) between the triangles of `normals`. A boundary
/// edge's ends are marked in `on_boundary`, a non-manifold edge's, which stay, in `stays`.
pub(super) fn is_line_edge(
    (a, b): (u32, u32),
    group: &[u32],
    normals: &[[f64; 3]],
    feature_angle_deg: f64,
    on_boundary: &mut [bool],
    stays: &mut [bool],
) -> bool {
    let normal = |h: u32| normals[(h / 3) as usize];
    let (a, b) = (a as usize, b as usize);
    match group.len() {
        1 => {
            (on_boundary[a], on_boundary[b]) = (true, true);
            true
        }
        // Without creases to find, the triangles' normals are not read (a cache miss or two an
        // edge on a large mesh).
        2 => {
            feature_angle_deg > 0.0
                && is_crease(normal(group[0]), normal(group[1]), feature_angle_deg)
        }
        _ => {
            (stays[a], stays[b]) = (true, true);
            false
        }
    }
}

/// The planes that hold a boundary or feature line's edge against one of its triangles.
pub(super) struct LinePlanes {
    /// The plane through the edge across the triangle, weighted for pricing.
    across: Quadric,
    /// A boundary edge's triangle's own plane, in pricing only (the error quadric has that
    /// plane already, from the triangle).
    lift: Option<Quadric>,
    /// The plane across at unit weight, for the error reported.
    pub error: Quadric,
}

impl LinePlanes {
    /// Adds the pricing planes to `q`.
    pub fn add_to(&self, q: &mut Quadric) {
        *q = q.add(&self.across);
        if let Some(lift) = &self.lift {
            *q = q.add(lift);
        }
    }
}

/// The planes that hold the line edge (`a`, `b`) of half-edges `group` against each of its
/// triangles (of `normals`) that is not degenerate across it. Under area weighting, an edge's
/// planes weigh as the equilateral triangle on it, in `unit_area`s.
pub(super) fn line_planes(
    (a, b): ([f64; 3], [f64; 3]),
    group: &[u32],
    normals: &[[f64; 3]],
    area_weighted: bool,
    unit_area: f64,
) -> impl Iterator<Item = LinePlanes> {
    let boundary = group.len() == 1;
    let e = sub(b, a);
    let w = BOUNDARY_WEIGHT
        * if area_weighted {
            EQUILATERAL * dot(e, e) / unit_area
        } else {
            1.0
        };
    group.iter().filter_map(move |&h| {
        let n = normals[(h / 3) as usize];
        let across = cross(e, n);
        let l = norm(across);
        // Degenerate across the edge: no plane there.
        if l <= 0.0 {
            return None;
        }
        let unit = div(across, l);
        Some(LinePlanes {
            across: Quadric::plane(unit, a, w),
            // The normal is not zero: the plane across exists.
            lift: boundary.then(|| Quadric::plane(div(n, norm(n)), a, LIFT_WEIGHT * w)),
            error: Quadric::plane(unit, a, 1.0),
        })
    })
}

/// Each vertex's record with the quadrics of its triangles' planes and of its tangent plane,
/// and the error quadrics of the same planes; under area weighting, the triangles' weights
/// count in `unit_area`s.
pub(super) fn plane_quadrics(
    pos: &[[f64; 3]],
    tris: &[[u32; 3]],
    normals: &[[f64; 3]],
    area_weighted: bool,
    unit_area: f64,
) -> (Vec<Vert>, ErrorQuadrics) {
    // Per-vertex quadrics of the triangles' planes, accumulated where pricing reads them.
    let mut verts: Vec<Vert> = pos
        .iter()
        .map(|&pos| Vert {
            q: Quadric::default(),
            pos,
            locked: false,
            constrained: false,
            lined: false,
            frozen: false,
            gathered: [0.0; 3],
        })
        .collect();
    let mut qe = ErrorQuadrics::new(pos.len(), area_weighted);
    for (t, tri) in tris.iter().enumerate() {
        let n = normals[t];
        let l = norm(n);
        if l == 0.0 {
            continue;
        }
        let unit = div(n, l);
        let plane = Quadric::plane(unit, pos[tri[0] as usize], 1.0);
        let weighted = if area_weighted {
            Quadric::plane(unit, pos[tri[0] as usize], 0.5 * l / unit_area)
        } else {
            plane
        };
        for &v in tri {
            let q = &mut verts[v as usize].q;
            *q = q.add(&weighted);
            qe.add_plane(v, &plane);
            let g = &mut verts[v as usize].gathered;
            *g = [0, 1, 2].map(|i| g[i] + n[i] as f32);
        }
    }
    // Each vertex's tangent plane (through it, across the normal gathered there).
    for (i, v) in verts.iter_mut().enumerate() {
        let g = v.gathered.map(f64::from);
        let l = norm(g);
        if l > 0.0 {
            let tangent = Quadric::plane(div(g, l), v.pos, TANGENT_WEIGHT);
            v.q = v.q.add(&tangent);
            qe.add_plane(i as u32, &tangent);
        }
    }
    (verts, qe)
}

/// The state a run starts from: each vertex's quadrics, position and constraints, the fans,
/// the boundary and feature lines; with the input's twins (for the first queue entries) and
/// its bounding-box diagonal. `prepared` is [`prepare`]'s of `mesh`. On all threads where
/// `parallel`: the quadrics, fans and twins side by side, and the pinch points beside the
/// lines.
pub(super) fn start<'a, 'm>(
    mesh: &'m TriMesh,
    prepared: Prepared,
    o: &'a SimplifyOptions,
    record: bool,
    lengths: Option<(f64, f64)>,
    parallel: bool,
) -> Start<'a, 'm> {
    let nv = mesh.num_vertices();
    let nt = mesh.num_triangles();
    let dim = mesh.dim();
    let Prepared {
        pos, tris, normals, ..
    } = prepared;
    let planar = dim == 2;
    let diag = super::run::bbox_diagonal(&pos);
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
    // The quadrics, the fans and the twins read only the input: built side by side (on
    // bunny-loop2 they took 125, 45 and 90 ms one after the other). The fans and the twins
    // share a thread unless there is a third, and so does the work within the pinch points:
    // three threads on two cores leave one waiting for a time slice (the bunny's setup took
    // 10.5 ms rather than 9.0, the rocker-arm's 3.6 rather than 3.4, bunny-loop2's 236 rather
    // than 219).
    let third = inner(parallel);
    let (((mut verts, mut qe), cut), (vt, twins)) = both(
        parallel,
        || {
            // The cut reads the input alone, and the quadrics are the shorter side (fandisk's
            // 0.65 ms against 0.8 for the fans and twins, the rocker-arm's 1.0 against 1.7).
            let goal = o.target_count(nt);
            (
                plane_quadrics(&pos, &tris, &normals, o.area_weighted, unit_area),
                super::halves::worth_cutting(o, &pos, &tris, goal, record, lengths),
            )
        },
        || both(third, || fans(nv, &tris), || mesh.twins_once()),
    );
    // Boundary, feature and non-manifold edges.
    let mut locked = vec![false; nv];
    for &v in &o.locked {
        locked[v as usize] = true;
    }
    let mut lines: HashSet<(u32, u32)> = HashSet::new();
    let mut line_count = vec![0u32; nv];
    let mut on_boundary = vec![false; nv];
    // The pinch points are found from the fans and twins alone, by halves of the vertices, the
    // first beside the lines. Found whole (through the connectivity's arrays) beside the lines
    // (from a walk of every edge), they kept the other thread waiting: the two took 0.71 ms on
    // fandisk, 0.99 on the rocker-arm and 3.0 on the bunny, against 0.21, 0.43 and 1.8 now.
    let pinched_in =
        |vs: std::ops::Range<usize>| pinch_points(&tris, twins.as_deref(), &vt, vs, third);
    let mut find_lines = || {
        lines_of(
            mesh,
            twins.as_deref(),
            o.feature_angle_deg > 0.0,
            |a, b, g| {
                let is_line = is_line_edge(
                    (a, b),
                    g,
                    &normals,
                    o.feature_angle_deg,
                    &mut on_boundary,
                    &mut locked,
                );
                if is_line {
                    lines.insert(key(a, b));
                    line_count[a as usize] += 1;
                    line_count[b as usize] += 1;
                    // Planes through the edge, across its triangle(s), hold the line.
                    let ends = (pos[a as usize], pos[b as usize]);
                    for planes in line_planes(ends, g, &normals, o.area_weighted, unit_area) {
                        for v in [a, b] {
                            let q = &mut verts[v as usize].q;
                            qe.add_line(v, &planes.error, q);
                            planes.add_to(q);
                        }
                    }
                }
            },
        )
    };
    let ((mut pinched, ()), high) = both(
        parallel,
        || (pinched_in(0..nv / 2), find_lines()),
        || pinched_in(nv / 2..nv),
    );
    pinched.extend(high);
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
    for (l, &p) in locked.iter_mut().zip(&pinched) {
        *l |= p;
    }
    // A vertex is constrained when a boundary or feature line runs through it.
    for (v, (&l, &n)) in verts.iter_mut().zip(locked.iter().zip(&line_count)) {
        v.locked = l;
        v.constrained = n > 0;
        v.lined = n > 0;
    }

    // The normals stay in single precision, and only the distance criterion reads the input
    // positions again: neither double-precision copy lives through the run (40 MB on a
    // million-triangle mesh; bunny-loop2's peak at 10 % falls from 248 MB to 235 MB).
    let input_normal: Vec<[f32; 3]> = map_indices(parallel, nt, |t| {
        let n = normals[t];
        let l = norm(n);
        if l > 0.0 {
            n.map(|x| (x / l) as f32)
        } else {
            [0.0; 3]
        }
    });
    drop(normals);
    let input_pos = if o.criterion == Criterion::Distance {
        pos
    } else {
        drop(pos);
        Vec::new()
    };
    // Each vertex is a corner of every triangle of its fan, none nearer.
    let nearest = if o.criterion == Criterion::Distance {
        vt.iter()
            .map(|f| (f.first().copied().unwrap_or(u32::MAX), 0.0))
            .collect()
    } else {
        Vec::new()
    };
    let s = State {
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
        sin_min_angle: o.min_angle_deg.to_radians().sin(),
        cos_fold: MAX_FOLD_DEG.to_radians().cos(),
        input_normal,
        log: record.then(Vec::new),
        marks: super::marks::Marks::new(nv),
        absorbed: if o.criterion == Criterion::Distance {
            (0..nv as u32).map(|v| vec![v]).collect()
        } else {
            Vec::new()
        },
        nearest,
        input_pos,
        lengths,
        pinched,
    };
    (s, twins, diag, cut)
}

/// Which of the vertices `vs` have triangles that form more than one fan (pinch points): walked
/// round through the `twins` from each vertex's first triangle where the mesh has them, else
/// grouped by shared edges (on all threads where `parallel`). They never move, as the link
/// condition assumes a disk or half-disk around each vertex; and a gap with one at a corner may
/// lie between two surfaces that touch there, which closing it would join.
fn pinch_points<F: std::ops::Deref<Target = [u32]> + Sync>(
    tris: &[[u32; 3]],
    twins: Option<&[u32]>,
    vt: &[F],
    vs: std::ops::Range<usize>,
    parallel: bool,
) -> Vec<bool> {
    map_indices(parallel, vs.len(), |i| {
        let v = vs.start + i;
        let ts = &vt[v];
        if ts.len() < 2 {
            return false;
        }
        if let Some(twin) = twins {
            let t = ts[0];
            let start = 3 * t + corner_of(tris[t as usize], v as u32) as u32;
            return !walks_one_fan(twin, start, ts.len());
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
        (1..ts.len() as u32).any(|i| uf.find(i) != root)
    })
}

/// Calls `f` with the ends of every undirected edge (as its first half-edge runs) and its
/// half-edges: from the twins (one or two, by half-edge), or from the edge grouping where the
/// mesh has none (a non-manifold edge, or two triangles that turn the same way across one).
pub(super) fn for_each_edge(
    mesh: &TriMesh,
    twins: Option<&[u32]>,
    mut f: impl FnMut(u32, u32, &[u32]),
) {
    let tris = mesh.triangles();
    match twins {
        Some(twin) => edges_by_twins(tris, twin, 0, f),
        None => EdgeGroups::new(mesh)
            .iter()
            .for_each(|g| f(origin(tris, g[0]), target(tris, g[0]), g)),
    }
}

/// [`for_each_edge`] where `creases` are looked for; else, where the mesh has twins (and so no
/// non-manifold edge), for its boundary edges only, in the same order: without creases no other
/// edge is a line, and the edges' walk read every twin (fandisk's, none on a boundary, took
/// 0.2 ms, the bunny's 2 ms).
fn lines_of(
    mesh: &TriMesh,
    twins: Option<&[u32]>,
    creases: bool,
    mut f: impl FnMut(u32, u32, &[u32]),
) {
    let Some(twin) = twins.filter(|_| !creases) else {
        return for_each_edge(mesh, twins, f);
    };
    let tris = mesh.triangles();
    for h in (0..twin.len() as u32).filter(|&h| twin[h as usize] == crate::mesh::NONE) {
        f(origin(tris, h), target(tris, h), &[h]);
    }
}

/// [`for_each_edge`] through the twins, over the triangles `tris` from index `first` on and
/// their half-edges' twins `twin`.
fn edges_by_twins(
    tris: &[[u32; 3]],
    twin: &[u32],
    first: usize,
    mut f: impl FnMut(u32, u32, &[u32]),
) {
    // By triangle and side, so that the ends come without dividing half-edge indices.
    for (t, (tri, tw)) in tris.iter().zip(twin.chunks_exact(3)).enumerate() {
        for i in 0..3 {
            let h = (3 * (first + t) + i) as u32;
            let (a, b) = (tri[i], tri[(i + 1) % 3]);
            if tw[i] == crate::mesh::NONE {
                f(a, b, &[h]);
            } else if h < tw[i] {
                f(a, b, &[h, tw[i]]);
            }
        }
    }
}

/// What `f` makes of the ends of every undirected edge, where it makes anything, in
/// [`for_each_edge`]'s order; where `parallel` and the mesh has twins, on all threads, a block
/// of triangles each.
pub(super) fn map_edges<T: Send>(
    mesh: &TriMesh,
    twins: Option<&[u32]>,
    parallel: bool,
    f: impl Fn(u32, u32) -> Option<T> + Sync,
) -> Vec<T> {
    let tris = mesh.triangles();
    let (Some(twin), true) = (twins, parallel) else {
        let mut out = Vec::new();
        for_each_edge(mesh, twins, |a, b, _| out.extend(f(a, b)));
        return out;
    };
    let blocks = map_blocks(true, tris.len().div_ceil(BLOCK), |i| {
        let r = i * BLOCK..((i + 1) * BLOCK).min(tris.len());
        let mut out = Vec::with_capacity(3 * r.len() / 2 + 3);
        edges_by_twins(
            &tris[r.clone()],
            &twin[3 * r.start..3 * r.end],
            r.start,
            |a, b, _| out.extend(f(a, b)),
        );
        out
    });
    let mut out = Vec::with_capacity(blocks.iter().map(Vec::len).sum());
    // Each block goes as it is copied, so that the two lists' pages are rarely all there.
    for b in blocks {
        out.extend(b);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simplify::test_meshes::{grid, octahedron};

    /// A needle whose two near corners are an ulp apart (as remeshing once made one) has its
    /// normal from the corner across its long sides: each component's sign is the exact
    /// orientation of the corners projected across that axis. From its far corner, the
    /// product was rounding alone and pointed some 100 degrees away.
    #[test]
    fn a_needle_has_its_normal_from_its_near_corners() {
        use crate::geom::predicates::orient2d;
        let far = [0.5886783697149283, -0.084360705062684, 0.15569322304764693];
        let near = [
            0.36851363580512764,
            -0.168721410125368,
            -0.023647337258015474,
        ];
        let nearer = [
            0.3685136358051277,
            -0.16872141012536798,
            -0.023647337258015433,
        ];
        let c = [far, near, nearer].concat();
        let m = TriMesh::new(3, c, vec![[0, 1, 2]]).unwrap();
        let n = prepare(&m, false).normals[0];
        let p = [far, near, nearer];
        for (axis, (i, j)) in [(1, 2), (2, 0), (0, 1)].into_iter().enumerate() {
            let o = orient2d([p[0][i], p[0][j]], [p[1][i], p[1][j]], [p[2][i], p[2][j]]);
            assert_eq!(n[axis].signum(), o.signum(), "component {axis} of {n:?}");
        }
    }

    /// Without creases, the lines' walk meets the boundary edges the edges' walk meets, in the
    /// same order (the quadrics are summed in it); with creases, every edge.
    #[test]
    fn lines_walk_the_boundary_as_the_edges_do() {
        let m = grid(7, 5, 0.3);
        let twins = m.twins_once().expect("a grid has twins");
        let collect = |creases: Option<bool>| {
            let mut out: Vec<(u32, u32, Vec<u32>)> = Vec::new();
            match creases {
                Some(c) => lines_of(&m, Some(&twins), c, |a, b, g| out.push((a, b, g.to_vec()))),
                None => for_each_edge(&m, Some(&twins), |a, b, g| out.push((a, b, g.to_vec()))),
            }
            out
        };
        let all = collect(None);
        let boundary: Vec<_> = all.iter().filter(|e| e.2.len() == 1).cloned().collect();
        assert_eq!(boundary.len(), 2 * (7 + 5));
        assert_eq!(collect(Some(false)), boundary);
        assert_eq!(collect(Some(true)), all);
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
            let all = 0..vt.len();
            let by_walk = pinch_points(tris, Some(&twins), &vt, all.clone(), false);
            let by_grouping = pinch_points(tris, None, &vt, all.clone(), true);
            assert_eq!(by_walk, by_grouping);
            assert_eq!(by_walk, pinch_points(tris, Some(&twins), &vt, all, true));
            // As the connectivity walks them, and by parts, as the setup finds them.
            let c = crate::mesh::connectivity::Connectivity::from_twins(tris, vt.len(), &twins);
            let by_connectivity: Vec<bool> = (0..vt.len())
                .map(|v| vt[v].len() >= 2 && !c.is_one_fan(v))
                .collect();
            assert_eq!(by_walk, by_connectivity);
            let mid = vt.len() / 2;
            let mut parts = pinch_points(tris, Some(&twins), &vt, 0..mid, false);
            parts.extend(pinch_points(tris, None, &vt, mid..vt.len(), false));
            assert_eq!(by_walk, parts);
            let locked: Vec<usize> = (0..by_walk.len()).filter(|&v| by_walk[v]).collect();
            assert_eq!(locked, expect.into_iter().collect::<Vec<_>>());
        }
    }
}
