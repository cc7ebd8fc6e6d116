//! Small random meshes, tidy and broken, through simplification, progressive extraction,
//! optimisation and remeshing under random options: every call returns (an error is fine),
//! nothing panics (the debug build's own checks included), and what comes out is a mesh:
//! indices in range, no triangle repeating a corner, finite coordinates, and a closed input's
//! simplification and remeshing closed and of its Euler characteristic. A failed optimisation
//! leaves the mesh as it was.
//!
//!
//! Small random planar straight-line graphs (points on a lattice, exact, jittered by rounding's
//! width or by a third of a step, at scales from 1e-7 to 1e9; segments crossing, overlapping
//! and given twice; holes and regions) through the constrained triangulation, quality
//! refinement under random options, the Delaunay triangulation, the Voronoi diagram and the
//! farthest-point diagrams: every call returns, every triangle is counter-clockwise, and every
//! segment of a triangulation with its hull as boundary is a chain of constrained edges within
//! the coordinates' resolution of it.
//!
//! Sweeps of this kind found the needles and the doubly covered sheet in `tests/simplify.rs`,
//! the refinement runaways in `tests/quality.rs` and the endless crossings in `tests/cdt.rs`.

mod common;

use std::collections::HashMap;
use umesh::TriMesh;
use umesh::delaunay::voronoi::{Clip, voronoi};
use umesh::delaunay::{Algorithm, DelaunayOptions, delaunay, farthest};
use umesh::optimize::{OptimizeOptions, Smoothing, SwapCriterion, optimize, remesh};
use umesh::refine::cdt::{Cdt, CdtOptions, triangulate_pslg};
use umesh::refine::quality::{QualityOptions, refine_pslg};
use umesh::refine::{Pslg, Region};
use umesh::simplify::{Criterion, Operator, SimplifyOptions, simplify, simplify_progressive};

/// Cases per run: a few seconds in the debug build. `UMESH_RANDOM_CASES` asks for more (a
/// release build with debug assertions runs some 2 000 a second), from the seed
/// `UMESH_RANDOM_FIRST` on (1 unless set), so that a long sweep can go past the cases run
/// before.
const CASES: u64 = 400;

/// Marsaglia's xorshift: the sweep is the same on every machine.
struct Rng(u64);

impl Rng {
    fn new(seed: u64) -> Self {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    /// Uniform in [0, 1).
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in 0..n (n > 0).
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn pick<T: Copy>(&mut self, of: &[T]) -> T {
        of[self.below(of.len())]
    }
}

type Parts = (Vec<[f64; 3]>, Vec<[u32; 3]>);

/// A height field over a grid, its squares split either way, some missing (boundaries, and
/// pinch points where two missing squares touch at a corner); heights flat, rounded to
/// quarters (ties everywhere), or noisy.
fn height_field(r: &mut Rng) -> Parts {
    let (nx, ny) = (2 + r.below(12), 2 + r.below(12));
    let noise = r.pick(&[0.0, 1e-12, 0.01, 0.3, 2.0]);
    let quarters = r.below(3) == 0;
    let mut pos = Vec::new();
    for j in 0..ny {
        for i in 0..nx {
            let mut z = noise * (r.unit() - 0.5);
            if quarters {
                z = (4.0 * z).round() / 4.0;
            }
            let shift = if r.below(4) == 0 {
                0.5 * (r.unit() - 0.5)
            } else {
                0.0
            };
            pos.push([i as f64 + shift, j as f64, z]);
        }
    }
    let mut tris = Vec::new();
    let at = |i: usize, j: usize| (j * nx + i) as u32;
    for j in 0..ny - 1 {
        for i in 0..nx - 1 {
            if r.below(10) == 0 {
                continue;
            }
            let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            if r.below(2) == 0 {
                tris.extend([[a, b, c], [a, c, d]]);
            } else {
                tris.extend([[a, b, d], [b, c, d]]);
            }
        }
    }
    (pos, tris)
}

/// The octahedron subdivided up to three times onto the unit sphere, its radii jittered,
/// or its heights rounded to halves (flat faces and creases).
fn sphere(r: &mut Rng) -> Parts {
    let mut pos: Vec<[f64; 3]> = vec![
        [1.0, 0.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, 1.0],
        [0.0, 0.0, -1.0],
    ];
    let mut tris: Vec<[u32; 3]> = vec![
        [0, 2, 4],
        [2, 1, 4],
        [1, 3, 4],
        [3, 0, 4],
        [2, 0, 5],
        [1, 2, 5],
        [3, 1, 5],
        [0, 3, 5],
    ];
    for _ in 0..r.below(4) {
        let mut mid: HashMap<(u32, u32), u32> = HashMap::new();
        let mut finer = Vec::new();
        for t in &tris {
            let m = [0, 1, 2].map(|k| {
                let (a, b) = (t[k].min(t[(k + 1) % 3]), t[k].max(t[(k + 1) % 3]));
                *mid.entry((a, b)).or_insert_with(|| {
                    let (p, q) = (pos[a as usize], pos[b as usize]);
                    let x = [0, 1, 2].map(|i| 0.5 * (p[i] + q[i]));
                    let l = (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt();
                    pos.push(x.map(|c| c / l));
                    (pos.len() - 1) as u32
                })
            });
            finer.extend([
                [t[0], m[0], m[2]],
                [m[0], t[1], m[1]],
                [m[2], m[1], t[2]],
                [m[0], m[1], m[2]],
            ]);
        }
        tris = finer;
    }
    let noise = r.pick(&[0.0, 0.05, 0.4]);
    let halves = r.below(4) == 0;
    for p in &mut pos {
        let s = 1.0 + noise * (r.unit() - 0.5);
        *p = p.map(|c| c * s);
        if halves {
            p[2] = (2.0 * p[2]).round() / 2.0;
        }
    }
    (pos, tris)
}

/// Triangles of random corners among a few lattice points: repeated corners, repeated and
/// opposite triangles, non-manifold edges and vertices.
fn soup(r: &mut Rng) -> Parts {
    let nv = 3 + r.below(10);
    let pos = (0..nv)
        .map(|_| [r.below(3) as f64, r.below(3) as f64, r.below(2) as f64])
        .collect();
    let tris = (0..1 + r.below(20))
        .map(|_| [0; 3].map(|_| r.below(nv) as u32))
        .collect();
    (pos, tris)
}

/// One defect, or none: a triangle turned over, a vertex moved onto another (zero-length
/// edges) or onto the midpoint of two (caps), a triangle given twice, or a copy of the whole
/// joined to it at one vertex (a pinch point).
fn break_one(r: &mut Rng, (mut pos, mut tris): Parts) -> Parts {
    let nv = pos.len();
    match r.below(8) {
        0 if !tris.is_empty() => {
            let t = r.below(tris.len());
            tris[t].swap(0, 1);
        }
        1 if nv > 1 => {
            let (a, b) = (r.below(nv), r.below(nv));
            pos[a] = pos[b];
        }
        2 if nv > 2 => {
            let (a, b, c) = (r.below(nv), r.below(nv), r.below(nv));
            pos[a] = [0, 1, 2].map(|i| 0.5 * (pos[b][i] + pos[c][i]));
        }
        3 if !tris.is_empty() => {
            let t = tris[r.below(tris.len())];
            tris.push(t);
        }
        4 if !tris.is_empty() => {
            let offset = nv as u32;
            let shared = tris[0][0];
            let copy: Vec<[u32; 3]> = tris
                .iter()
                .map(|t| t.map(|v| if v == shared { v } else { v + offset }))
                .collect();
            pos.extend(pos.clone().iter().map(|p| [p[0] + 10.0, p[1], p[2]]));
            tris.extend(copy);
        }
        _ => {}
    }
    (pos, tris)
}

fn random_options(r: &mut Rng, m: &TriMesh) -> SimplifyOptions {
    let nt = m.num_triangles();
    let mut o = SimplifyOptions::default();
    match r.below(3) {
        0 => o.target_ratio = r.pick(&[0.9, 0.5, 0.1, 0.01]),
        1 => o.target_triangles = 1 + r.below(nt.max(1)),
        _ => o.max_error = 0.1 * r.unit(),
    }
    o.operator = r.pick(&[
        Operator::EdgeCollapse,
        Operator::HalfEdgeCollapse,
        Operator::VertexRemoval,
    ]);
    if r.below(4) == 0 {
        o.criterion = Criterion::Distance;
    }
    o.area_weighted = r.below(3) == 0;
    o.lock_boundary = r.below(3) == 0;
    o.close_holes = r.below(3) == 0;
    o.feature_angle_deg = r.pick(&[0.0, 30.0, 60.0]);
    o.max_normal_deviation_deg = r.pick(&[60.0, 10.0, 179.0]);
    o.min_angle_deg = r.pick(&[5.0, 0.0, 20.0]);
    o.single_queue = r.below(2) == 0;
    if r.below(4) == 0 && m.num_vertices() > 0 {
        o.locked = (0..3).map(|_| r.below(m.num_vertices()) as u32).collect();
    }
    o
}

/// The Euler characteristic of a closed, consistently oriented mesh (each directed edge once,
/// its reverse once), over the vertices triangles use; None for any other mesh.
fn closed_euler(m: &TriMesh) -> Option<i64> {
    let mut directed: HashMap<(u32, u32), u32> = HashMap::new();
    for t in m.triangles() {
        for k in 0..3 {
            *directed.entry((t[k], t[(k + 1) % 3])).or_default() += 1;
        }
    }
    if directed
        .iter()
        .any(|(&(a, b), &n)| n != 1 || directed.get(&(b, a)) != Some(&1))
    {
        return None;
    }
    let mut used = vec![false; m.num_vertices()];
    for t in m.triangles() {
        for &v in t {
            used[v as usize] = true;
        }
    }
    let v = used.iter().filter(|&&u| u).count() as i64;
    Some(v - (directed.len() / 2) as i64 + m.num_triangles() as i64)
}

fn assert_a_mesh(m: &TriMesh, what: &str) {
    let nv = m.num_vertices() as u32;
    for (i, t) in m.triangles().iter().enumerate() {
        assert!(
            t.iter().all(|&v| v < nv),
            "{what}: triangle {i} {t:?} out of range"
        );
        assert!(
            t[0] != t[1] && t[1] != t[2] && t[0] != t[2],
            "{what}: triangle {i} {t:?} repeats a corner"
        );
    }
    assert!(
        m.coords().iter().all(|x| x.is_finite()),
        "{what}: a coordinate is not finite"
    );
}

/// Whether two triangles of `m` have the same corners.
fn repeats_a_triangle(m: &TriMesh) -> bool {
    let mut seen = std::collections::HashSet::new();
    m.triangles().iter().any(|t| {
        let mut k = *t;
        k.sort_unstable();
        !seen.insert(k)
    })
}

fn mean_edge(m: &TriMesh) -> f64 {
    let (mut sum, mut count) = (0.0, 0);
    for t in m.triangles() {
        for k in 0..3 {
            let (p, q) = (m.point3(t[k] as usize), m.point3(t[(k + 1) % 3] as usize));
            sum += ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt();
            count += 1;
        }
    }
    if count > 0 && sum > 0.0 {
        sum / count as f64
    } else {
        1.0
    }
}

fn run_case(seed: u64) {
    let mut r = Rng::new(seed);
    let parts = match r.below(3) {
        0 => height_field(&mut r),
        1 => sphere(&mut r),
        _ => soup(&mut r),
    };
    let (pos, tris) = break_one(&mut r, parts);
    let Ok(m) = TriMesh::new(3, pos.concat(), tris) else {
        return;
    };
    let o = random_options(&mut r, &m);
    let euler = closed_euler(&m);
    if let Ok(s) = simplify(&m, &o) {
        assert_a_mesh(&s.mesh, "simplify");
        assert!(s.mesh.num_triangles() <= m.num_triangles());
        if let Some(x) = euler {
            assert_eq!(closed_euler(&s.mesh), Some(x), "simplify: topology");
        }
        // Unless holes may close: the genus, boundary loops and components kept, no edge
        // made non-manifold, no triangle made twice.
        if !o.close_holes {
            let (a, b) = (umesh::topology(&m), umesh::topology(&s.mesh));
            assert_eq!(
                (a.genus, a.num_boundary_loops, a.num_components),
                (b.genus, b.num_boundary_loops, b.num_components),
                "simplify: topology under {o:?}"
            );
            assert!(b.num_nonmanifold_edges <= a.num_nonmanifold_edges);
            assert!(
                repeats_a_triangle(&m) || !repeats_a_triangle(&s.mesh),
                "simplify: a triangle made twice under {o:?}"
            );
        }
    }
    if o.operator != Operator::VertexRemoval {
        if let Ok(p) = simplify_progressive(&m, &o) {
            let n = p.min_triangles() + (p.max_triangles() - p.min_triangles()) / 2;
            assert_a_mesh(&p.extract(n), "progressive");
        }
    }
    let oo = OptimizeOptions {
        swap: Some(r.pick(&[
            SwapCriterion::MaxMinAngle,
            SwapCriterion::DihedralSmoothness,
            SwapCriterion::Valence,
            SwapCriterion::Delaunay,
        ])),
        smoothing: Some(r.pick(&[
            Smoothing::Laplacian,
            Smoothing::Taubin,
            Smoothing::Tangential,
        ])),
        smoothing_iterations: 3,
        feature_angle_deg: o.feature_angle_deg,
        ..Default::default()
    };
    let mut optimised = m.clone();
    match optimize(&mut optimised, &oo, &|_, _| false) {
        Ok(_) => assert_a_mesh(&optimised, "optimize"),
        Err(_) => assert_eq!(optimised, m, "optimize failed and changed the mesh"),
    }
    let length = mean_edge(&m) * r.pick(&[0.8, 1.0, 2.0]);
    if let Ok(out) = remesh(&m, length, 3, o.feature_angle_deg) {
        assert_a_mesh(&out, "remesh");
        if let Some(x) = euler {
            assert_eq!(closed_euler(&out), Some(x), "remesh: topology");
        }
    }
}

/// The first seed and the number of cases of a sweep of `default` cases unless asked for more.
fn sweep(default: u64) -> (u64, u64) {
    let var = |name: &str, default: u64| {
        std::env::var(name)
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(default)
    };
    (
        var("UMESH_RANDOM_FIRST", 1),
        var("UMESH_RANDOM_CASES", default),
    )
}

#[test]
fn random_meshes_come_through_whole() {
    let (first, cases) = sweep(CASES);
    let failed: Vec<u64> = (first..first + cases)
        .filter(|&seed| std::panic::catch_unwind(|| run_case(seed)).is_err())
        .collect();
    assert!(failed.is_empty(), "seeds that failed: {failed:?}");
}

/// A random PSLG and the options to triangulate and refine it with.
fn random_pslg(r: &mut Rng) -> (Pslg, CdtOptions, QualityOptions) {
    let np = 3 + r.below(25);
    let lat = 2 + r.below(6);
    let scale = r.pick(&[1.0, 0.1, 1e-7, 1e9, 3.7]);
    let jitter = r.pick(&[0.0, 0.0, 1e-13, 0.3]);
    let points: Vec<[f64; 2]> = (0..np)
        .map(|_| {
            [
                (r.below(lat) as f64 + jitter * r.unit()) * scale,
                (r.below(lat) as f64 + jitter * r.unit()) * scale,
            ]
        })
        .collect();
    let mut segments = vec![];
    for _ in 0..r.below(np + 3) {
        let (a, b) = (r.below(np) as u32, r.below(np) as u32);
        if a != b {
            segments.push([a, b]);
        }
    }
    let extent = lat as f64 * scale;
    let mut p = Pslg {
        points,
        segments,
        ..Default::default()
    };
    if r.below(4) == 0 {
        p.holes.push([r.unit() * extent, r.unit() * extent]);
    }
    if r.below(4) == 0 {
        p.regions.push(Region {
            point: [r.unit() * extent, r.unit() * extent],
            attribute: 2.0,
            max_area: if r.below(2) == 0 {
                0.05 * scale * scale
            } else {
                0.0
            },
        });
    }
    let co = CdtOptions {
        split_crossing: r.below(4) != 0,
        convex_hull: r.below(2) == 0,
        auto_holes: r.pick(&[None, Some(true), Some(false)]),
    };
    let q = QualityOptions {
        min_angle_deg: r.pick(&[0.0, 20.0, 30.0, 33.8, 10.0]),
        max_area: if r.below(3) == 0 {
            0.02 * extent * extent
        } else {
            0.0
        },
        max_steiner: if r.below(4) == 0 {
            Some(r.below(50))
        } else {
            None
        },
        conforming: r.below(3) == 0,
        no_boundary_steiner: r.below(4) == 0,
        frontal: r.below(3) == 0,
        smoothing_passes: r.below(3) as u32,
    };
    (p, co, q)
}

fn assert_ccw(m: &TriMesh, what: &str) {
    assert_a_mesh(m, what);
    assert_eq!(
        m.first_non_ccw_triangle(),
        None,
        "{what}: a triangle turned over"
    );
}

/// Points on the lines between two of `p`'s points (where its slivers lie), between or
/// beyond them (some outside its hull).
fn point_between(r: &mut Rng, p: &Pslg) -> [f64; 2] {
    let (a, b) = (r.pick(&p.points), r.pick(&p.points));
    let u = r.unit();
    let t = r.pick(&[0.5, 0.25, 1.5, -0.5]) * r.pick(&[1.0, u]);
    [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
}

/// Interpolation of linear data (reproduced to rounding by the piecewise-linear interpolant;
/// natural-neighbour interpolation only run), the nearest-neighbour graph and the minimum
/// spanning tree, then insertions into the triangulation, which stays Delaunay.
fn planar_edits(r: &mut Rng, d: &umesh::delaunay::Delaunay, p: &Pslg) {
    use umesh::delaunay::{edit, queries, verify};
    let linear = |q: [f64; 2]| q[0] + 2.0 * q[1];
    let values: Vec<f64> = (0..d.mesh.num_vertices())
        .map(|v| linear(d.mesh.point(v).try_into().unwrap()))
        .collect();
    let qs: Vec<f64> = (0..6).flat_map(|_| point_between(r, p)).collect();
    let scale = p
        .points
        .iter()
        .flatten()
        .fold(1.0f64, |m, &x| m.max(x.abs()));
    let f = queries::interpolate_linear(d, &values, &qs).unwrap();
    for (k, q) in qs.chunks_exact(2).enumerate() {
        let want = linear([q[0], q[1]]);
        assert!(
            f[k].is_nan() || (f[k] - want).abs() <= 1e-12 * scale,
            "linear interpolation at {q:?}: {} for {want}",
            f[k]
        );
    }
    let _ = queries::interpolate_natural(d, &values, &qs).unwrap();
    let _ = queries::nearest_neighbours(d).unwrap();
    let _ = queries::euclidean_mst(d).unwrap();
    let mut m = d.mesh.clone();
    for _ in 0..4 {
        let q = point_between(r, p);
        edit::insert(&mut m, q).unwrap();
        assert_ccw(&m, "insert");
        assert!(
            verify::check_delaunay(&m).unwrap().is_delaunay(),
            "insert: not Delaunay"
        );
        assert!(edit::locate(&m, q, None).unwrap().triangle.is_some());
    }
}

/// A constrained triangulation refined to random areas per triangle, and optimised.
fn mesh_operations(r: &mut Rng, c: &Cdt) {
    let scale = c.mesh.coords().iter().fold(0.0f64, |m, &x| m.max(x.abs()));
    let areas: Vec<f64> = (0..c.mesh.num_triangles())
        .map(|_| r.pick(&[0.0, 0.01, 0.1]) * scale * scale)
        .collect();
    let q = QualityOptions {
        min_angle_deg: 20.0,
        max_steiner: Some(20_000),
        ..Default::default()
    };
    if let Ok(a) =
        umesh::refine::adapt::refine_mesh(&c.mesh, &c.constrained_edges, &areas, &q, None, None)
    {
        assert_ccw(&a.refined.cdt.mesh, "refine_mesh");
    }
    let o = OptimizeOptions {
        swap: Some(r.pick(&[
            SwapCriterion::MaxMinAngle,
            SwapCriterion::Delaunay,
            SwapCriterion::Valence,
        ])),
        smoothing: Some(r.pick(&[Smoothing::Laplacian, Smoothing::Taubin])),
        smoothing_iterations: 3,
        ..Default::default()
    };
    let mut m = c.mesh.clone();
    match optimize(&mut m, &o, &|_, _| false) {
        Ok(_) => assert_ccw(&m, "optimize (planar)"),
        Err(_) => assert_eq!(m, c.mesh, "optimize failed and changed the mesh"),
    }
}

fn run_planar_case(seed: u64) {
    let mut r = Rng::new(seed);
    let (p, co, q) = random_pslg(&mut r);
    if let Ok(c) = triangulate_pslg(&p, &co) {
        assert_ccw(&c.mesh, "cdt");
        if co.convex_hull && c.mesh.num_triangles() > 0 {
            common::assert_segments_are_chains(&p, &c, 4.0);
        }
    }
    if let Ok(c) = refine_pslg(&p, &co, &q) {
        assert_ccw(&c.cdt.mesh, "refine");
    }
    if let Ok(c) = triangulate_pslg(&p, &co) {
        if c.mesh.num_triangles() > 0 {
            mesh_operations(&mut r, &c);
        }
    }
    let xy: Vec<f64> = p.points.iter().flatten().copied().collect();
    let o = DelaunayOptions {
        algorithm: [
            Algorithm::Auto,
            Algorithm::Incremental,
            Algorithm::DivideAndConquer,
        ][(seed % 3) as usize],
    };
    if let Ok(d) = delaunay(&xy, &o) {
        assert_ccw(&d.mesh, "delaunay");
        if d.mesh.num_triangles() > 0 {
            planar_edits(&mut r, &d, &p);
        }
    }
    let far = p
        .points
        .iter()
        .flatten()
        .fold(1.0f64, |m, &x| m.max(x.abs()))
        + 1.0;
    let clip =
        [Clip::None, Clip::Hull, Clip::Box([-far, -far, far, far])][(seed % 3) as usize].clone();
    let _ = voronoi(&xy, &clip);
    let _ = farthest::farthest_delaunay(&xy);
    let _ = farthest::farthest_voronoi(&xy);
}

#[test]
fn random_pslgs_come_through_whole() {
    let (first, cases) = sweep(4 * CASES);
    let failed: Vec<u64> = (first..first + cases)
        .filter(|&seed| std::panic::catch_unwind(|| run_planar_case(seed)).is_err())
        .collect();
    assert!(failed.is_empty(), "seeds that failed: {failed:?}");
}
