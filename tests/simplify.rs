//! Simplification of the shared meshes: targets reached, topology kept, constraints held.

mod meshes;

use meshes::{SHARED_MESHES, mesh};
use std::path::Path;
use umesh::simplify::{Operator, SimplifyOptions, simplify};

#[test]
fn shared_meshes_keep_their_topology() {
    for name in [
        "stanford-bunny",
        "fandisk",
        "rocker-arm",
        "cheburashka",
        "spot",
    ] {
        let m = mesh(name);
        for operator in [Operator::EdgeCollapse, Operator::HalfEdgeCollapse] {
            let o = SimplifyOptions {
                target_ratio: 0.1,
                operator,
                ..Default::default()
            };
            let s = simplify(&m, &o).unwrap();
            let target = (0.1 * m.num_triangles() as f64).ceil() as usize;
            assert!(
                s.mesh.num_triangles() <= target + target / 20,
                "{name} {operator:?}: {} triangles for {target}",
                s.mesh.num_triangles()
            );
            let (t0, t1) = (umesh::topology(&m), umesh::topology(&s.mesh));
            assert_eq!(t1.genus, t0.genus, "{name} {operator:?}");
            assert_eq!(
                t1.num_boundary_loops, t0.num_boundary_loops,
                "{name} {operator:?}"
            );
            assert_eq!(t1.num_components, t0.num_components, "{name} {operator:?}");
            assert!(t1.is_manifold, "{name} {operator:?}");
            assert!(s.error < 0.05, "{name}: error {}", s.error);
        }
    }
}

fn normal(m: &umesh::TriMesh, t: usize) -> [f64; 3] {
    let [a, b, c] = m.triangles()[t].map(|v| m.point3(v as usize));
    sides_and_normal(a, b, c).2
}

/// The sides from `a` to `b` and to `c`, and their cross product.
fn sides_and_normal(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> ([f64; 3], [f64; 3], [f64; 3]) {
    let (u, w) = (
        [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
        [c[0] - a[0], c[1] - a[1], c[2] - a[2]],
    );
    let n = [
        u[1] * w[2] - u[2] * w[1],
        u[2] * w[0] - u[0] * w[2],
        u[0] * w[1] - u[1] * w[0],
    ];
    (u, w, n)
}

/// Asserts that `out` has the genus, boundary loops and components of an input of topology
/// `t0`, no more non-manifold edges, and is manifold where the input is.
fn assert_topology_kept(t0: &umesh::Topology, out: &umesh::TriMesh, what: &str) {
    let t1 = umesh::topology(out);
    assert_eq!(t1.genus, t0.genus, "{what}");
    assert_eq!(t1.num_boundary_loops, t0.num_boundary_loops, "{what}");
    assert_eq!(t1.num_components, t0.num_components, "{what}");
    assert!(
        t1.num_nonmanifold_edges <= t0.num_nonmanifold_edges,
        "{what}"
    );
    if t0.is_manifold {
        assert!(t1.is_manifold, "{what}");
    }
}

#[test]
fn every_shared_mesh_at_three_ratios() {
    for name in SHARED_MESHES {
        let m = mesh(name);
        let t0 = umesh::topology(&m);
        for ratio in [0.5, 0.1, 0.01] {
            let o = SimplifyOptions {
                target_ratio: ratio,
                ..Default::default()
            };
            let s = simplify(&m, &o).unwrap();
            // No validity rule may stall a manifold short of its target, unless the target is
            // near what its components and boundary loops can come down to.
            let target = (ratio * m.num_triangles() as f64).ceil() as usize;
            if t0.is_manifold && target >= 50 {
                assert!(
                    s.mesh.num_triangles() <= target + target / 20,
                    "{name} {ratio}: {} triangles for {target}",
                    s.mesh.num_triangles()
                );
            }
            assert_topology_kept(&t0, &s.mesh, &format!("{name} {ratio}"));
            for t in 0..s.mesh.num_triangles() {
                let n = normal(&s.mesh, t);
                let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
                assert!(len > 0.0, "{name} {ratio}: triangle {t} has no area");
                // Against the input's normal where it lies: the input triangle it descends from.
                let local = normal(&m, s.triangle_origin[t] as usize);
                let d = n[0] * local[0] + n[1] * local[1] + n[2] * local[2];
                assert!(
                    d > 0.0,
                    "{name} {ratio}: triangle {t} is flipped against the input"
                );
                // The default shape guard: a triangle under 5 degrees is at least as sharp
                // where it comes from (a collapse may leave a sliver no sharper than it was,
                // never make one).
                let now = smallest_angle_deg(&s.mesh, s.mesh.triangles()[t]);
                let was = smallest_angle_deg(&m, m.triangles()[s.triangle_origin[t] as usize]);
                assert!(
                    now >= 5.0 || now >= was - 1e-9,
                    "{name} {ratio}: triangle {t} has a {now} degree angle, its origin {was}"
                );
            }
        }
    }
}

/// A collapse whose best position fails the checks may go at another: half-edge collapse the
/// other way, the distance criterion at the edge's ends or midpoint, as edge collapse by
/// quadric does. With a single position, a refused collapse was lost for good: half-edge
/// collapse stopped suzanne at 130 triangles for a tenth's 97 (edge collapse: 96), and the
/// distance criterion the cow at 154 triangles for 1 %'s 59 (edge collapse: 58).
#[test]
fn every_operator_reaches_about_as_far_as_edge_collapse() {
    use umesh::simplify::Criterion;
    let count = |m: &umesh::TriMesh, ratio: f64, operator: Operator, criterion: Criterion| {
        let o = SimplifyOptions {
            target_ratio: ratio,
            operator,
            criterion,
            ..Default::default()
        };
        simplify(m, &o).unwrap().mesh.num_triangles()
    };
    for name in SHARED_MESHES {
        let m = mesh(name);
        // Where edge collapse reaches a tenth, half-edge collapse does too.
        let target = (0.1 * m.num_triangles() as f64).ceil() as usize;
        let edge = count(&m, 0.1, Operator::EdgeCollapse, Criterion::Quadric);
        let half = count(&m, 0.1, Operator::HalfEdgeCollapse, Criterion::Quadric);
        if edge <= target + target / 20 {
            assert!(
                half <= target + target / 20,
                "{name}: half-edge collapse to {half} triangles for {target}"
            );
        }
        // The distance criterion, the slowest, on the meshes of some thousands of triangles,
        // to 1 %: within half as many triangles again as edge collapse.
        if m.num_triangles() <= 20_000 {
            let edge = count(&m, 0.01, Operator::EdgeCollapse, Criterion::Quadric);
            let distance = count(&m, 0.01, Operator::EdgeCollapse, Criterion::Distance);
            assert!(
                2 * distance <= 3 * edge,
                "{name}: the distance criterion to {distance} triangles, edge collapse to {edge}"
            );
        }
    }
}

/// The smallest angle of a triangle, degrees, measured here apart from the library's own.
fn smallest_angle_deg(m: &umesh::TriMesh, t: [u32; 3]) -> f64 {
    let p = t.map(|v| m.point3(v as usize));
    (0..3)
        .map(|i| {
            let (u, w, n) = sides_and_normal(p[i], p[(i + 1) % 3], p[(i + 2) % 3]);
            let d = u[0] * w[0] + u[1] * w[1] + u[2] * w[2];
            let c = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            c.atan2(d).to_degrees()
        })
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn bad_targets_are_refused() {
    let m = mesh("spot");
    let too_many = SimplifyOptions {
        target_triangles: m.num_triangles() + 1,
        ..Default::default()
    };
    let e = simplify(&m, &too_many).unwrap_err();
    assert!(
        e.message().contains("more than the input"),
        "{}",
        e.message()
    );
    let nan = SimplifyOptions {
        max_error: f64::NAN,
        ..Default::default()
    };
    assert!(
        simplify(&m, &nan)
            .unwrap_err()
            .message()
            .contains("max_error")
    );
    assert!(simplify(&m, &SimplifyOptions::default()).is_err());
}

#[test]
fn locked_vertices_and_features_stay() {
    let m = mesh("fandisk");
    let locked: Vec<u32> = (0..m.num_vertices() as u32).step_by(97).collect();
    let o = SimplifyOptions {
        target_ratio: 0.2,
        feature_angle_deg: 40.0,
        locked: locked.clone(),
        ..Default::default()
    };
    let s = simplify(&m, &o).unwrap();
    for &v in &locked {
        let out = s
            .vertex_origin
            .iter()
            .position(|&x| x == v)
            .expect("a locked vertex survives");
        assert_eq!(s.mesh.point(out), m.point(v as usize));
    }
    // fandisk's creases: the feature edges of the result are still sharp, and there are about
    // as many crease vertices relative to the mesh as at the start.
    let creases = |mesh: &umesh::TriMesh| {
        let g = umesh::graph::Graph::of_mesh(mesh, umesh::graph::MeshGraph::Dual);
        let n = |t: usize| {
            let [a, b, c] = mesh.triangles()[t].map(|v| mesh.point3(v as usize));
            let (u, w) = (
                [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
                [c[0] - a[0], c[1] - a[1], c[2] - a[2]],
            );
            let x = [
                u[1] * w[2] - u[2] * w[1],
                u[2] * w[0] - u[0] * w[2],
                u[0] * w[1] - u[1] * w[0],
            ];
            let l = (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt();
            [x[0] / l, x[1] / l, x[2] / l]
        };
        let mut sharp = 0;
        for t in 0..g.num_vertices() {
            for &u in g.neighbours(t) {
                let (a, b) = (n(t), n(u as usize));
                if (u as usize) > t
                    && a[0] * b[0] + a[1] * b[1] + a[2] * b[2] < 40f64.to_radians().cos()
                {
                    sharp += 1;
                }
            }
        }
        sharp
    };
    let (before, after) = (creases(&m), creases(&s.mesh));
    // Creases are kept as lines: their edges coarsen along them (about sqrt of the ratio).
    assert!(after * 4 >= before, "sharp edges {before} -> {after}");
}

/// The farthest of every `step`-th vertex of `from`'s triangles from the surface of `to` (the
/// bunny has vertices no triangle uses).
fn farthest_vertex(from: &umesh::TriMesh, to: &umesh::TriMesh, step: usize) -> f64 {
    let mut used = vec![false; from.num_vertices()];
    for &v in from.triangles().as_flattened() {
        used[v as usize] = true;
    }
    (0..from.num_vertices())
        .filter(|&v| used[v])
        .step_by(step)
        .map(|v| distance_to_surface(from.point3(v), to))
        .fold(0.0, f64::max)
}

/// Scan noise makes hundreds of short creases at 40 degrees (the bunny has 380 line ends):
/// kept as features they must neither stall the simplification nor tear the surface. At 1 %
/// the bunny reaches its target, and no input vertex lies much farther from the result than
/// from the result without features (with the ends locked it stopped at 951 triangles for 694,
/// with input vertices a tenth of the diagonal away).
#[test]
fn noisy_creases_neither_stall_nor_tear() {
    let m = mesh("stanford-bunny");
    let target = m.num_triangles() / 100;
    let run = |feature_angle_deg: f64| {
        simplify(
            &m,
            &SimplifyOptions {
                target_triangles: target,
                feature_angle_deg,
                ..Default::default()
            },
        )
        .unwrap()
        .mesh
    };
    let (plain, featured) = (run(0.0), run(40.0));
    assert!(
        featured.num_triangles() <= target + target / 20,
        "{} triangles for {target}",
        featured.num_triangles()
    );
    let (far_plain, far_featured) = (
        farthest_vertex(&m, &plain, 5),
        farthest_vertex(&m, &featured, 5),
    );
    assert!(
        far_featured < 2.0 * far_plain,
        "with features {far_featured}, without {far_plain}"
    );
}

/// A coarsened boundary stays on the input surface as closely as the rest of the result: on the
/// bunny to 1 %, no point of the output's boundary edges (nine along each) lies farther from
/// the input surface than the farthest of the input's vertices from the output's. The
/// boundary's planes weigh more than the surface's, so this holds where they hold the boundary
/// in every direction; with only the planes across the boundary's triangles (which, where a
/// scan's rim curls round into a hole, lie in the hole's opening), a boundary edge cut across a
/// hole's bay 1.25 % of the diagonal from the input (0.92 % now), against input vertices at
/// most 0.95 % from the output.
#[test]
fn boundaries_stay_on_the_surface() {
    use umesh::geom::vec3::{norm, sub};
    let m = mesh("stanford-bunny");
    let out = simplify(
        &m,
        &SimplifyOptions {
            target_ratio: 0.01,
            ..Default::default()
        },
    )
    .unwrap()
    .mesh;
    let loops = umesh::mesh::connectivity::Connectivity::new(&out)
        .unwrap()
        .boundary_loops();
    let boundary: Vec<(u32, u32)> = loops
        .iter()
        .flat_map(|l| (0..l.len()).map(|i| (l[i], l[(i + 1) % l.len()])))
        .collect();
    assert!(boundary.len() >= 15, "{} boundary edges", boundary.len());
    let far_input = farthest_vertex(&m, &out, 3);
    // Each edge's samples are measured against the input triangles with a corner within half
    // the edge, the longest input edge and `far_input` of its midpoint: they hold the nearest
    // point of every sample nearer than `far_input`, so the distances that decide are exact.
    let d = |a, b| norm(sub(a, b));
    let corners: Vec<[[f64; 3]; 3]> = m
        .triangles()
        .iter()
        .map(|t| t.map(|v| m.point3(v as usize)))
        .collect();
    let longest = corners
        .iter()
        .flat_map(|c| (0..3).map(move |i| d(c[i], c[(i + 1) % 3])))
        .fold(0.0, f64::max);
    let mut far_boundary = 0.0f64;
    for &(a, b) in &boundary {
        let (pa, pb) = (out.point3(a as usize), out.point3(b as usize));
        let mid = [0, 1, 2].map(|i| 0.5 * (pa[i] + pb[i]));
        let reach = 0.5 * d(pa, pb) + longest + far_input;
        let near: Vec<[[f64; 3]; 3]> = corners
            .iter()
            .filter(|c| c.iter().any(|&x| d(x, mid) <= reach))
            .copied()
            .collect();
        for k in 1..10 {
            let s = k as f64 / 10.0;
            let p = [0, 1, 2].map(|i| pa[i] + s * (pb[i] - pa[i]));
            let to_input = near
                .iter()
                .map(|&c| point_triangle_distance(p, c))
                .fold(f64::INFINITY, f64::min);
            far_boundary = far_boundary.max(to_input);
        }
    }
    assert!(
        far_boundary <= far_input,
        "boundary {far_boundary} from the input, input vertices up to {far_input} from the output"
    );
}

/// The mesh's units do not change the result, with or without area weights (counted in mean
/// triangles): the bunny (with its boundary loops) to 10 % scaled by 2^10 and 2^-10 (exact in
/// floating point) gives the same triangles at the scaled positions. With the areas in the
/// mesh's own units the tie-break between equal costs (a squared length) weighed against
/// errors of area times squared distance, and scaling changed which edges went first.
#[test]
fn results_do_not_depend_on_units() {
    let m = mesh("stanford-bunny");
    let run = |m: &umesh::TriMesh, area_weighted: bool| {
        simplify(
            m,
            &SimplifyOptions {
                target_ratio: 0.1,
                area_weighted,
                ..Default::default()
            },
        )
        .unwrap()
        .mesh
    };
    for area_weighted in [false, true] {
        let unscaled = run(&m, area_weighted);
        for scale in [1024.0, 1.0 / 1024.0] {
            let coords = m.coords().iter().map(|c| c * scale).collect();
            let scaled = umesh::TriMesh::new(3, coords, m.triangles().to_vec()).unwrap();
            let out = run(&scaled, area_weighted);
            let what = format!("area weighted {area_weighted}, scaled by {scale}");
            assert_eq!(out.triangles(), unscaled.triangles(), "{what}");
            for (a, b) in out.coords().iter().zip(unscaled.coords()) {
                assert_eq!(*a, b * scale, "{what}");
            }
        }
    }
}

/// A caller's lock on an open feature line's end keeps that end, and the line still shortens
/// onto it: of the bunny's vertices next to a locked end along its 40-degree creases, fewer than
/// three in four stay at 1 % (226 of 380; with an end's neighbour barred from going onto a
/// locked end, 318 stayed).
#[test]
fn locked_line_ends_stay_and_the_line_shortens_onto_them() {
    use umesh::geom::vec3::{is_crease, triangle_normal};
    use umesh::mesh::edges::{EdgeGroups, origin, target};
    let m = mesh("stanford-bunny");
    let tris = m.triangles();
    let normal = |h: u32| {
        let [a, b, c] = tris[(h / 3) as usize].map(|v| m.point3(v as usize));
        triangle_normal(a, b, c)
    };
    // Boundary and crease edges, as the simplifier finds its lines.
    let mut lines_at: std::collections::HashMap<u32, Vec<u32>> = Default::default();
    for g in EdgeGroups::new(&m).iter() {
        let line = match *g {
            [_] => true,
            [h, k] => is_crease(normal(h), normal(k), 40.0),
            _ => false,
        };
        if line {
            let (a, b) = (origin(tris, g[0]), target(tris, g[0]));
            lines_at.entry(a).or_default().push(b);
            lines_at.entry(b).or_default().push(a);
        }
    }
    let ends: Vec<u32> = lines_at
        .iter()
        .filter(|(_, n)| n.len() == 1)
        .map(|(&v, _)| v)
        .collect();
    let next: Vec<u32> = ends.iter().map(|v| lines_at[v][0]).collect();
    let o = SimplifyOptions {
        target_ratio: 0.01,
        feature_angle_deg: 40.0,
        locked: ends.clone(),
        ..Default::default()
    };
    let s = simplify(&m, &o).unwrap();
    let kept: std::collections::HashSet<u32> = s.vertex_origin.iter().copied().collect();
    assert!(ends.iter().all(|v| kept.contains(v)), "a locked end went");
    let staying = next.iter().filter(|v| kept.contains(v)).count();
    assert!(ends.len() > 100, "only {} line ends", ends.len());
    assert!(
        4 * staying < 3 * next.len(),
        "{staying} of {} vertices next to a locked end stay",
        next.len()
    );
}

/// The sharpest fold between two triangles sharing an edge, degrees between their normals.
fn sharpest_fold(m: &umesh::TriMesh) -> f64 {
    use umesh::geom::vec3::{dot, norm};
    let g = umesh::graph::Graph::of_mesh(m, umesh::graph::MeshGraph::Dual);
    let mut sharpest: f64 = 0.0;
    for t in 0..g.num_vertices() {
        for &u in g.neighbours(t) {
            let (n, o) = (normal(m, t), normal(m, u as usize));
            let c = dot(n, o) / (norm(n) * norm(o));
            sharpest = sharpest.max(c.clamp(-1.0, 1.0).acos().to_degrees());
        }
    }
    sharpest
}

/// Rough height fields whose neighbouring triangles all meet at under 100 degrees between
/// their normals keep it so when simplified to a tenth: each triangle turns by at most 60
/// degrees, but two neighbours may not turn apart into a sharper fold (without that rule seed
/// 3 folds to 110 degrees).
#[test]
fn simplification_makes_no_sharp_fold() {
    let n = 12usize;
    let mut checked = 0;
    for seed in 1..=30u64 {
        let m = height_field(n as u32 - 1, &[], |i, j, _, _| {
            // splitmix64 of the seed and the vertex
            let mut z = (seed * 1_000_003 + (j as usize * n + i as usize) as u64)
                .wrapping_add(0x9E3779B97F4A7C15);
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58476D1CE4E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D049BB133111EB);
            let u = ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64;
            0.6 * (2.0 * u - 1.0) / (n - 1) as f64
        });
        if sharpest_fold(&m) >= 100.0 {
            continue;
        }
        checked += 1;
        let o = SimplifyOptions {
            target_triangles: 25,
            ..Default::default()
        };
        let s = simplify(&m, &o).unwrap();
        assert!(s.mesh.num_triangles() <= 25, "seed {seed}");
        let fold = sharpest_fold(&s.mesh);
        assert!(fold < 100.0, "seed {seed}: a fold of {fold} degrees");
    }
    assert!(checked >= 10, "only {checked} fields under 100 degrees");
}

/// The signed area of a planar mesh.
fn area(m: &umesh::TriMesh) -> f64 {
    m.triangles()
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|v| m.point(v as usize).to_vec());
            0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))
        })
        .sum()
}

#[test]
fn planar_meshes_never_fold() {
    let mut pts = Vec::new();
    let mut s = 7u64;
    for _ in 0..3000 {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let x = (s >> 11) as f64 / (1u64 << 53) as f64;
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let y = (s >> 11) as f64 / (1u64 << 53) as f64;
        pts.extend([x, y]);
    }
    let d = umesh::delaunay::delaunay(&pts, &Default::default()).unwrap();
    let o = SimplifyOptions {
        target_ratio: 0.1,
        min_angle_deg: 15.0,
        ..Default::default()
    };
    let r = simplify(&d.mesh, &o).unwrap();
    assert!(
        r.mesh.first_non_ccw_triangle().is_none(),
        "a triangle turned over or degenerated"
    );
    // With the boundary locked, the domain is exactly the same.
    let o = SimplifyOptions {
        lock_boundary: true,
        ..o
    };
    let r = simplify(&d.mesh, &o).unwrap();
    assert!(r.mesh.first_non_ccw_triangle().is_none());
    assert!(
        (area(&r.mesh) - area(&d.mesh)).abs() < 1e-9,
        "the domain changed"
    );
    // Vertex removal, under either hole fill, fills each hole by exact orientation tests and
    // reaches the target; with the boundary locked the domain is exactly the same, and free,
    // boundary vertices go only where the boundary is convex or straight: the domain never
    // grows.
    let boundary_count = |m: &umesh::TriMesh| {
        umesh::mesh::boundary_vertices(m)
            .iter()
            .filter(|&&b| b)
            .count()
    };
    for hole_fill in [
        umesh::simplify::HoleFill::LeastError,
        umesh::simplify::HoleFill::MaxMinAngle,
    ] {
        for lock_boundary in [true, false] {
            let o = SimplifyOptions {
                operator: Operator::VertexRemoval,
                hole_fill,
                lock_boundary,
                ..o.clone()
            };
            let r = simplify(&d.mesh, &o).unwrap();
            let what = format!("{hole_fill:?}, lock_boundary {lock_boundary}");
            assert!(r.mesh.first_non_ccw_triangle().is_none(), "{what}");
            let (before, after) = (area(&d.mesh), area(&r.mesh));
            if lock_boundary {
                assert!((after - before).abs() < 1e-9, "{what}: the domain changed");
            } else {
                assert!(after <= before + 1e-9, "{what}: the domain grew");
            }
            let target = (0.1 * d.mesh.num_triangles() as f64).ceil() as usize;
            assert!(
                r.mesh.num_triangles() <= target,
                "{what}: {} triangles",
                r.mesh.num_triangles()
            );
        }
    }
    // A square's grid: its sides' vertices are on straight lines, and go free (by the
    // boundary's quadrics, which hold straight lines), leaving the square exactly; locked,
    // every one stays.
    let n = 24;
    let grid: Vec<f64> = (0..n * n)
        .flat_map(|i| [(i % n) as f64, (i / n) as f64])
        .collect();
    let g = umesh::delaunay::delaunay(&grid, &Default::default()).unwrap();
    for lock_boundary in [true, false] {
        let o = SimplifyOptions {
            target_ratio: 0.05,
            operator: Operator::VertexRemoval,
            lock_boundary,
            ..Default::default()
        };
        let r = simplify(&g.mesh, &o).unwrap();
        assert!(r.mesh.first_non_ccw_triangle().is_none());
        assert!((area(&r.mesh) - area(&g.mesh)).abs() < 1e-9);
        let (b0, b1) = (boundary_count(&g.mesh), boundary_count(&r.mesh));
        if lock_boundary {
            assert_eq!(b1, b0);
        } else {
            assert!(b1 < b0 / 2, "{b1} of {b0} boundary vertices left");
        }
    }
}

/// Vertex removal on a domain with reflex corners and a hole (the shared letter A, meshed and
/// refined at 25 degrees): free boundary vertices go only where the boundary is convex or
/// straight, so the domain only shrinks (taken wherever it turns outward, it grew by up to 45 %
/// at 5 %), the triangles stay counter-clockwise and the boundary loops stay.
#[test]
fn vertex_removal_never_grows_a_planar_domain() {
    use umesh::refine::cdt::{CdtOptions, triangulate_pslg};
    use umesh::refine::quality::{QualityOptions, refine_pslg};
    let pslg = umesh::io::poly::read_poly(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/data/pslg/A.poly"),
    )
    .unwrap();
    let o = CdtOptions::default();
    let q = QualityOptions {
        min_angle_deg: 25.0,
        ..Default::default()
    };
    for m in [
        triangulate_pslg(&pslg, &o).unwrap().mesh,
        refine_pslg(&pslg, &o, &q).unwrap().cdt.mesh,
    ] {
        let loops = umesh::topology(&m).num_boundary_loops;
        for ratio in [0.5, 0.2, 0.05] {
            let s = simplify(
                &m,
                &SimplifyOptions {
                    target_ratio: ratio,
                    operator: Operator::VertexRemoval,
                    ..Default::default()
                },
            )
            .unwrap();
            let what = format!("{} triangles to {ratio}", m.num_triangles());
            assert!(s.mesh.first_non_ccw_triangle().is_none(), "{what}");
            assert!(
                area(&s.mesh) <= area(&m) * (1.0 + 1e-12),
                "{what}: the domain grew"
            );
            assert_eq!(umesh::topology(&s.mesh).num_boundary_loops, loops, "{what}");
        }
    }
}

#[test]
fn optimizing_a_simplified_surface_keeps_it() {
    use umesh::optimize::{OptimizeOptions, Smoothing, SwapCriterion, optimize};
    let m = mesh("fandisk");
    let s = simplify(
        &m,
        &SimplifyOptions {
            target_ratio: 0.2,
            feature_angle_deg: 40.0,
            ..Default::default()
        },
    )
    .unwrap();
    let before = umesh::topology(&s.mesh);
    for swap in [
        SwapCriterion::MaxMinAngle,
        SwapCriterion::DihedralSmoothness,
        SwapCriterion::Valence,
    ] {
        let mut swapped = s.mesh.clone();
        let o = OptimizeOptions {
            swap: Some(swap),
            feature_angle_deg: 40.0,
            ..Default::default()
        };
        optimize(&mut swapped, &o, &|_, _| false).unwrap();
        let mut work = swapped.clone();
        let o = OptimizeOptions {
            swap: None,
            smoothing: Some(Smoothing::Tangential),
            smoothing_iterations: 3,
            feature_angle_deg: 40.0,
            ..Default::default()
        };
        optimize(&mut work, &o, &|_, _| false).unwrap();
        let after = umesh::topology(&work);
        assert_eq!(
            (
                after.num_triangles,
                after.num_edges,
                after.genus,
                after.is_manifold
            ),
            (
                before.num_triangles,
                before.num_edges,
                before.genus,
                before.is_manifold
            ),
            "{swap:?}"
        );
        // Tangential smoothing keeps every vertex on the surface it smoothed: each one's
        // distance to the triangles it started from is rounding error.
        let far = (0..work.num_vertices())
            .map(|v| distance_to_surface(work.point3(v), &swapped))
            .fold(0.0, f64::max);
        assert!(far < 1e-9, "{swap:?}: a vertex left the surface by {far}");
    }
    // Non-manifold input where a manifold is required.
    let mut beetle = mesh("beetle");
    let e = optimize(&mut beetle, &OptimizeOptions::default(), &|_, _| false).unwrap_err();
    assert_eq!(e.kind(), umesh::ErrorKind::Topology);
}

/// A valence swap makes its pair's smallest angle no smaller, or leaves it at 20 degrees or
/// more, so that the mesh's smallest angle never falls below the smaller of its own and 20
/// degrees. For valence alone, fandisk's 17 degrees fell to 0.3 and suzanne's 7.2 to 1.4.
#[test]
fn valence_swaps_keep_the_smallest_angle() {
    use umesh::optimize::{SwapCriterion, VALENCE_SWAP_MIN_ANGLE_DEG, swap_edges};
    for name in ["fandisk", "suzanne", "spot"] {
        let m = mesh(name);
        let smallest = |m: &umesh::TriMesh| smallest_angles(m).into_iter().fold(180.0, f64::min);
        let mut swapped = m.clone();
        let n = swap_edges(
            &mut swapped,
            SwapCriterion::Valence,
            0.0,
            60.0,
            100,
            &|_, _| false,
        )
        .unwrap();
        assert!(n > 0, "{name}: no swap made");
        let bound = smallest(&m).min(VALENCE_SWAP_MIN_ANGLE_DEG);
        assert!(
            smallest(&swapped) >= bound - 1e-9,
            "{name}: {} degrees after {n} swaps, below {bound}",
            smallest(&swapped)
        );
    }
}

/// Cheburashka's fingers end in bent tips: vertices with a triangle facing at a right angle or
/// more from their normal. Remeshed at its mean edge length, their tips stay nearer the result
/// than CGAL's isotropic remeshing keeps them (0.9 % of the diagonal; bench/run_remesh.sh);
/// relaxed in their tangent planes and projected back, they sank 1.45 %. The input's caps are
/// not taken for tips (held, they left triangles of 1.2 degrees).
#[test]
fn remeshing_keeps_bent_tips() {
    let m = mesh("cheburashka");
    let p = |v: u32| m.point3(v as usize);
    let normal = |t: &[u32; 3]| {
        let (a, b, c) = (p(t[0]), p(t[1]), p(t[2]));
        let (u, w) = (
            [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
            [c[0] - a[0], c[1] - a[1], c[2] - a[2]],
        );
        [
            u[1] * w[2] - u[2] * w[1],
            u[2] * w[0] - u[0] * w[2],
            u[0] * w[1] - u[1] * w[0],
        ]
    };
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let mut fans = vec![Vec::new(); m.num_vertices()];
    for t in m.triangles() {
        for &v in t {
            fans[v as usize].push(normal(t));
        }
    }
    let tips: Vec<usize> = (0..m.num_vertices())
        .filter(|&v| {
            let n = fans[v]
                .iter()
                .fold([0.0; 3], |s, x| [s[0] + x[0], s[1] + x[1], s[2] + x[2]]);
            fans[v].iter().any(|&x| dot(x, n) <= 0.0)
        })
        .collect();
    assert!(tips.len() > 10, "{} tips", tips.len());
    let r = umesh::optimize::remesh(&m, mean_side(&m), 5, 0.0).unwrap();
    let far = tips
        .iter()
        .map(|&v| distance_to_surface(m.point3(v), &r))
        .fold(0.0, f64::max);
    assert!(
        far < 0.009 * diagonal(&m),
        "a tip is {:.3} % of the diagonal from the result",
        100.0 * far / diagonal(&m)
    );
    // Nor are the input's caps held as tips: their normals point anywhere.
    let sharpest = smallest_angles(&r).into_iter().fold(180.0, f64::min);
    assert!(sharpest > 10.0, "a triangle of {sharpest} degrees");
}

/// A tetrahedron stretched into a spike, remeshed to edges of a fifth of its base: the tip's
/// triangles lean past a right angle from its normal, so relaxation leaves it (relaxed, it sank
/// to 3.79 of 4 in five rounds).
#[test]
fn remeshing_keeps_a_spike_tip() {
    let m = umesh::TriMesh::new(
        3,
        vec![
            0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.5, 0.866, 0.0, 0.5, 0.289, 4.0,
        ],
        vec![[0, 2, 1], [0, 1, 3], [1, 2, 3], [2, 0, 3]],
    )
    .unwrap();
    let r = umesh::optimize::remesh(&m, 0.2, 5, 0.0).unwrap();
    let top = (0..r.num_vertices())
        .map(|v| r.point3(v)[2])
        .fold(f64::NEG_INFINITY, f64::max);
    assert!(top > 3.99, "the spike's tip is at height {top} of 4");
}

/// The diagonal of the bounding box of `m`'s vertices.
fn diagonal(m: &umesh::TriMesh) -> f64 {
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for v in 0..m.num_vertices() {
        let p = m.point3(v);
        for a in 0..3 {
            lo[a] = lo[a].min(p[a]);
            hi[a] = hi[a].max(p[a]);
        }
    }
    ((0..3).map(|a| (hi[a] - lo[a]).powi(2)).sum::<f64>()).sqrt()
}

/// The distance from p to the nearest triangle of `m`.
fn distance_to_surface(p: [f64; 3], m: &umesh::TriMesh) -> f64 {
    m.triangles()
        .iter()
        .map(|t| point_triangle_distance(p, t.map(|x| m.point3(x as usize))))
        .fold(f64::INFINITY, f64::min)
}

/// The distance from p to triangle t, by projecting onto its plane and, outside it, onto its
/// edges.
fn point_triangle_distance(p: [f64; 3], t: [[f64; 3]; 3]) -> f64 {
    let sub = |a: [f64; 3], b: [f64; 3]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let n = cross(sub(t[1], t[0]), sub(t[2], t[0]));
    let nn = dot(n, n);
    let h = dot(sub(p, t[0]), n) / nn;
    let q = [p[0] - h * n[0], p[1] - h * n[1], p[2] - h * n[2]];
    let inside = (0..3).all(|i| dot(cross(sub(t[(i + 1) % 3], t[i]), sub(q, t[i])), n) >= 0.0);
    if inside {
        return (h * h * nn).sqrt();
    }
    (0..3)
        .map(|i| {
            let (a, b) = (t[i], t[(i + 1) % 3]);
            let ab = sub(b, a);
            let s = (dot(sub(p, a), ab) / dot(ab, ab)).clamp(0.0, 1.0);
            let c = [a[0] + s * ab[0], a[1] + s * ab[1], a[2] + s * ab[2]];
            dot(sub(p, c), sub(p, c)).sqrt()
        })
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn progressive_levels_equal_direct_simplifications() {
    use umesh::simplify::simplify_progressive;
    for (name, operator) in [
        ("spot", Operator::EdgeCollapse),
        ("spot", Operator::HalfEdgeCollapse),
        ("fandisk", Operator::EdgeCollapse),
    ] {
        let m = mesh(name);
        {
            // A progressive record collapses in one queue, as a direct simplification asked
            // for one does.
            let o = SimplifyOptions {
                operator,
                feature_angle_deg: 40.0,
                single_queue: true,
                ..Default::default()
            };
            let p = simplify_progressive(&m, &o).unwrap();
            assert!(
                p.min_triangles() < m.num_triangles() / 20,
                "{name}: {}",
                p.min_triangles()
            );
            for n in [
                m.num_triangles(),
                m.num_triangles() / 2,
                m.num_triangles() / 10,
                500,
                100,
                0,
            ] {
                let level = p.extract(n);
                if n >= m.num_triangles() {
                    assert_eq!(level.num_triangles(), m.num_triangles());
                    continue;
                }
                let direct = simplify(
                    &m,
                    &SimplifyOptions {
                        target_triangles: n.max(1),
                        ..o.clone()
                    },
                )
                .unwrap()
                .mesh;
                if n == 0 {
                    assert_eq!(level.num_triangles(), p.min_triangles());
                    continue;
                }
                assert_eq!(level, direct, "{name} {operator:?} at {n}");
            }
        }
    }
}

#[test]
fn remeshing_evens_the_edges_and_keeps_the_surface() {
    for name in ["fandisk", "spot"] {
        let m = mesh(name);
        let edges = |m: &umesh::TriMesh| {
            let g = umesh::graph::Graph::of_mesh(m, umesh::graph::MeshGraph::Vertex);
            let mut l = Vec::new();
            for v in 0..g.num_vertices() {
                for &u in g.neighbours(v) {
                    let (a, b) = (m.point3(v), m.point3(u as usize));
                    l.push(
                        ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2))
                            .sqrt(),
                    );
                }
            }
            l
        };
        let mean0 = edges(&m).iter().sum::<f64>() / edges(&m).len() as f64;
        let target = 2.0 * mean0;
        let r = umesh::optimize::remesh(&m, target, 4, 40.0).unwrap();
        let l = edges(&r);
        let mean = l.iter().sum::<f64>() / l.len() as f64;
        assert!(
            (mean / target - 1.0).abs() < 0.15,
            "{name}: mean edge {mean}, target {target}"
        );
        let within = l
            .iter()
            .filter(|&&x| x > 0.5 * target && x < 1.5 * target)
            .count();
        assert!(
            within as f64 > 0.9 * l.len() as f64,
            "{name}: {within} of {} edges near the target",
            l.len()
        );
        let (t0, t1) = (umesh::topology(&m), umesh::topology(&r));
        assert_eq!(
            (t1.genus, t1.num_boundary_loops, t1.is_manifold),
            (t0.genus, t0.num_boundary_loops, true),
            "{name}"
        );
        // Every vertex lies on the input surface.
        let far = (0..r.num_vertices())
            .map(|v| distance_to_surface(r.point3(v), &m))
            .fold(0.0, f64::max);
        assert!(
            far < 1e-9 * (1.0 + target),
            "{name}: a vertex is {far} off the surface"
        );
    }
    assert!(umesh::optimize::remesh(&mesh("spot"), -1.0, 1, 0.0).is_err());
    assert!(umesh::optimize::remesh(&mesh("spot"), 0.05, 0, 0.0).is_err());
    // A length far too short for the surface (a unit mistaken, say) is refused up front, not
    // split until memory runs out: spot's area holds some 1e13 equilateral triangles of 1e-6.
    let e = umesh::optimize::remesh(&mesh("spot"), 1e-6, 1, 0.0).unwrap_err();
    assert_eq!(e.kind(), umesh::ErrorKind::InvalidArgument);
    assert!(e.message().contains("target_edge_length is 1e-6"), "{e}");
    assert_eq!(
        umesh::optimize::remesh(&mesh("beetle"), 0.1, 1, 0.0)
            .unwrap_err()
            .kind(),
        umesh::ErrorKind::Topology
    );
}

/// The mean length of the triangles' sides (each inner edge counted twice).
fn mean_side(m: &umesh::TriMesh) -> f64 {
    let (mut sum, mut count) = (0.0, 0);
    for t in m.triangles() {
        for i in 0..3 {
            let (a, b) = (m.point3(t[i] as usize), m.point3(t[(i + 1) % 3] as usize));
            sum += ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
            count += 1;
        }
    }
    sum / count as f64
}

/// The smallest angle of each triangle of `m`, degrees, by the sine and cosine at each corner.
fn smallest_angles(m: &umesh::TriMesh) -> Vec<f64> {
    m.triangles()
        .iter()
        .map(|t| {
            let p = t.map(|v| m.point3(v as usize));
            (0..3)
                .map(|i| {
                    let (a, b, c) = (p[i], p[(i + 1) % 3], p[(i + 2) % 3]);
                    let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
                    let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
                    let n = [
                        u[1] * v[2] - u[2] * v[1],
                        u[2] * v[0] - u[0] * v[2],
                        u[0] * v[1] - u[1] * v[0],
                    ];
                    let sin = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
                    sin.atan2(u[0] * v[0] + u[1] * v[1] + u[2] * v[2])
                        .to_degrees()
                })
                .fold(f64::INFINITY, f64::min)
        })
        .collect()
}

/// A swap across three vertices of a straight feature line (which the splits make) passed on
/// its normal's rounding, and the next split put two vertices an ulp apart: the bunny with
/// its scan's creases held had triangles of angle 0 after one round.
#[test]
fn remeshing_makes_no_triangle_on_a_line() {
    let m = mesh("stanford-bunny");
    let r = umesh::optimize::remesh(&m, mean_side(&m), 1, 40.0).unwrap();
    let flat = smallest_angles(&r).iter().filter(|&&a| a < 1e-6).count();
    assert_eq!(flat, 0, "triangles within rounding of a line");
}

/// The octahedron with one apex moved onto the other: a closed sheet covered twice, once each
/// way, whose corners' gathered orientations cancel to rounding. Its simplification and its
/// remeshing come out closed and of its genus (and the debug build's checks of the result
/// allow for that rounding).
#[test]
fn a_sheet_covered_twice_simplifies_and_remeshes() {
    let mut c = vec![
        1.1463894807324515,
        0.0,
        0.0,
        -0.8932993065980789,
        0.0,
        0.0,
        0.0,
        0.8693181911167089,
        0.0,
        0.0,
        -0.9659136330682492,
        0.0,
        0.0,
        0.0,
        0.8,
        0.0,
        0.0,
        -0.8089058641633341,
    ];
    c[14] = c[17];
    let t = vec![
        [0, 2, 4],
        [2, 1, 4],
        [1, 3, 4],
        [3, 0, 4],
        [2, 0, 5],
        [1, 2, 5],
        [3, 1, 5],
        [0, 3, 5],
    ];
    let m = umesh::TriMesh::new(3, c, t).unwrap();
    let o = SimplifyOptions {
        target_triangles: 4,
        area_weighted: true,
        min_angle_deg: 20.0,
        ..Default::default()
    };
    let s = simplify(&m, &o).unwrap().mesh;
    let r = umesh::optimize::remesh(&m, 2.1, 3, 0.0).unwrap();
    let t0 = umesh::topology(&m);
    for out in [s, r] {
        let t1 = umesh::topology(&out);
        assert_eq!(
            (t1.genus, t1.num_boundary_loops, t1.is_manifold),
            (t0.genus, 0, true)
        );
    }
}

#[test]
fn vertex_removal_keeps_input_vertices_and_the_boundary() {
    for (name, lock_boundary) in [
        ("stanford-bunny", true),
        ("stanford-bunny", false),
        ("fandisk", false),
        ("rocker-arm", false),
    ] {
        let m = mesh(name);
        let o = SimplifyOptions {
            target_ratio: 0.2,
            operator: Operator::VertexRemoval,
            feature_angle_deg: 40.0,
            lock_boundary,
            ..Default::default()
        };
        let s = simplify(&m, &o).unwrap();
        assert!(
            s.mesh.num_triangles() as f64 <= 0.2 * m.num_triangles() as f64 + 2.0,
            "{name}"
        );
        let (t0, t1) = (umesh::topology(&m), umesh::topology(&s.mesh));
        assert_eq!(
            (t1.genus, t1.num_boundary_loops, t1.is_manifold),
            (t0.genus, t0.num_boundary_loops, true),
            "{name}"
        );
        for (v, &orig) in s.vertex_origin.iter().enumerate() {
            assert_eq!(s.mesh.point(v), m.point(orig as usize), "{name}");
        }
        // The boundary's vertices are the input's; with the boundary locked, every one of them.
        let on0 = umesh::mesh::boundary_vertices(&m);
        let on1 = umesh::mesh::boundary_vertices(&s.mesh);
        for (v, &orig) in s.vertex_origin.iter().enumerate() {
            assert!(!on1[v] || on0[orig as usize], "{name}: vertex {v}");
        }
        let (b0, b1) = (
            on0.iter().filter(|&&b| b).count(),
            on1.iter().filter(|&&b| b).count(),
        );
        if lock_boundary || b0 == 0 {
            assert_eq!(b0, b1, "{name}");
        } else {
            assert!(b1 < b0, "{name}: every boundary vertex stayed");
        }
        for t in 0..s.mesh.num_triangles() {
            let n = normal(&s.mesh, t);
            assert!(n.iter().any(|&x| x != 0.0), "{name}: a degenerate triangle");
        }
        // The default shape guard: a hole is filled under 5 degrees only where the fan it
        // replaces was as sharp, so no removal sharpens the mesh below 5 degrees.
        let sharpest = |m: &umesh::TriMesh| {
            m.triangles()
                .iter()
                .map(|&t| smallest_angle_deg(m, t))
                .fold(5.0, f64::min)
        };
        let (a0, a1) = (sharpest(&m), sharpest(&s.mesh));
        assert!(a1 >= a0 - 1e-9, "{name}: {a1} degrees, the input's {a0}");
    }
    // Not for progressive records.
    let o = SimplifyOptions {
        operator: Operator::VertexRemoval,
        ..Default::default()
    };
    assert!(umesh::simplify::simplify_progressive(&mesh("spot"), &o).is_err());
}

#[test]
fn distance_criterion_bounds_the_distance_from_the_input() {
    use umesh::simplify::Criterion;
    let m = mesh("spot");
    let o = SimplifyOptions {
        max_error: 0.004,
        criterion: Criterion::Distance,
        ..Default::default()
    };
    let s = simplify(&m, &o).unwrap();
    assert!(
        s.mesh.num_triangles() < m.num_triangles() / 2,
        "{}",
        s.mesh.num_triangles()
    );
    assert!(s.error <= 0.004);
    let t1 = umesh::topology(&s.mesh);
    assert!(t1.is_manifold && t1.genus == Some(0));
    // The one-sided distance from the input vertices, measured here over the whole result.
    let diag = diagonal(&m);
    let far = (0..m.num_vertices())
        .map(|v| distance_to_surface(m.point3(v), &s.mesh))
        .fold(0.0, f64::max);
    assert!(
        far <= 0.004 * diag * (1.0 + 1e-9),
        "an input vertex is {} diagonals away",
        far / diag
    );
    let bad = SimplifyOptions {
        target_ratio: 0.5,
        operator: Operator::VertexRemoval,
        criterion: Criterion::Distance,
        ..Default::default()
    };
    assert!(simplify(&m, &bad).is_err());
}

/// An `n` by `n` grid of cells over the unit square, two triangles a cell (split from the
/// lower left corner), without the cells listed in `holes` (column, row); vertex (i, j) at
/// `(x, y) = (i / n, j / n)` is lifted to `height(i, j, x, y)`.
fn height_field(
    n: u32,
    holes: &[(u32, u32)],
    height: impl Fn(u32, u32, f64, f64) -> f64,
) -> umesh::TriMesh {
    let mut c = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            let (x, y) = (i as f64 / n as f64, j as f64 / n as f64);
            c.extend([x, y, height(i, j, x, y)]);
        }
    }
    let mut t = Vec::new();
    for j in 0..n {
        for i in 0..n {
            if holes.contains(&(i, j)) {
                continue;
            }
            let a = j * (n + 1) + i;
            t.push([a, a + 1, a + n + 2]);
            t.push([a, a + n + 2, a + n + 1]);
        }
    }
    umesh::TriMesh::new(3, c, t).unwrap()
}

/// With `close_holes`, holes that shrink to three edges close (the grids' three holes, one of
/// two cells, as the mesh coarsens): the surface stays a manifold, consistently oriented height
/// field of one component and genus 0, with fewer boundary loops than without the option, where
/// every loop stays; the progressive record replays the same collapses. The option is refused
/// where it could do nothing.
#[test]
fn holes_close_only_when_allowed() {
    use umesh::simplify::simplify_progressive;
    for bump in [0.0, 0.2] {
        let m = height_field(16, &[(4, 4), (11, 5), (7, 11), (8, 11)], |_, _, x, y| {
            bump * (3.0 * x).sin() * (2.0 * y).cos()
        });
        let t0 = umesh::topology(&m);
        assert_eq!(t0.num_boundary_loops, 4);
        for target in [30, 1] {
            let loops = |close_holes: bool| {
                let o = SimplifyOptions {
                    target_triangles: target,
                    close_holes,
                    ..Default::default()
                };
                let s = simplify(&m, &o).unwrap().mesh;
                let t1 = umesh::topology(&s);
                assert!(
                    t1.is_manifold && t1.is_consistently_oriented,
                    "{bump} {target}"
                );
                assert_eq!(
                    (t1.genus, t1.num_components),
                    (t0.genus, t0.num_components),
                    "{bump} {target}"
                );
                for t in 0..s.num_triangles() {
                    assert!(
                        normal(&s, t)[2] > 0.0,
                        "{bump} {target}: triangle {t} turned"
                    );
                }
                if close_holes {
                    let p = simplify_progressive(&m, &o).unwrap();
                    assert_eq!(p.extract(target), s, "{bump} {target}");
                }
                t1.num_boundary_loops
            };
            let (kept, closed) = (loops(false), loops(true));
            assert_eq!(kept, t0.num_boundary_loops, "{bump} {target}");
            // To 30 triangles the flat grid needs no hole closed; to one, every grid does.
            if bump > 0.0 || target == 1 {
                assert!(closed < kept, "{bump} {target}: {closed} loops");
            }
        }
    }
    let m = height_field(8, &[(3, 3)], |_, _, x, y| {
        0.2 * (3.0 * x).sin() * (2.0 * y).cos()
    });
    for (o, what) in [
        (
            SimplifyOptions {
                operator: Operator::VertexRemoval,
                ..Default::default()
            },
            "vertex removal",
        ),
        (
            SimplifyOptions {
                lock_boundary: true,
                ..Default::default()
            },
            "lock_boundary",
        ),
    ] {
        let o = SimplifyOptions {
            target_ratio: 0.5,
            close_holes: true,
            ..o
        };
        let e = simplify(&m, &o).unwrap_err();
        assert!(
            e.message().contains("close_holes"),
            "{what}: {}",
            e.message()
        );
    }
}

/// A gap bounded by edges of two surfaces that touch only at vertices is no hole: closing it
/// would join the surfaces along an edge. Here a fan around vertex 0 and a triangle leave the
/// gap (0, 1, 2) between them, touching at 1 and 2; `close_holes` may close no such gap, on
/// this mesh and on the teapot, whose patches touch at vertices.
#[test]
fn close_holes_never_joins_surfaces() {
    let c = vec![
        0.0, 0.0, 0.0, // 0: the fan's centre
        1.0, 0.0, 0.0, // 1: shared
        0.0, 1.0, 0.0, // 2: shared
        -0.8, 0.5, 0.0, // 3
        -0.6, -0.6, 0.0, // 4
        0.5, -0.8, 0.0, // 5
        1.0, 1.0, 0.0, // 6: the triangle's far corner
    ];
    let t = vec![[0, 2, 3], [0, 3, 4], [0, 4, 5], [0, 5, 1], [2, 1, 6]];
    let touching = umesh::TriMesh::new(3, c, t).unwrap();
    let teapot = umesh::io::read(Path::new("../shared/data/meshes/teapot.obj")).unwrap();
    for (m, name, targets) in [
        (&touching, "touching", &[1usize, 3][..]),
        (&teapot, "teapot", &[600, 60, 4][..]),
    ] {
        let t0 = umesh::topology(m);
        for &target in targets {
            let o = SimplifyOptions {
                target_triangles: target,
                close_holes: true,
                ..Default::default()
            };
            let s = simplify(m, &o).unwrap().mesh;
            let t1 = umesh::topology(&s);
            assert_eq!(t1.num_components, t0.num_components, "{name} to {target}");
            assert_eq!(t1.genus, t0.genus, "{name} to {target}");
            assert!(
                t1.num_boundary_loops <= t0.num_boundary_loops,
                "{name} to {target}"
            );
        }
    }
}

/// Degenerate caps (a corner exactly inside the opposite side) have no normal for the checks to
/// compare, so every collapse that would move one is refused; a run flips them away first, which
/// leaves the surface as it was. A bumpy height field with eight vertices moved onto the middle
/// of a neighbouring edge (exactly: the heights are multiples of 1/64): no triangle of zero area
/// is left at half the triangles, the surface stays a consistently oriented disk, and every
/// triangle still faces up.
#[test]
fn degenerate_caps_leave_no_zero_area_triangle() {
    let n = 16;
    let mut m = height_field(n, &[], |i, j, _, _| ((i * 7 + j * 3) % 5) as f64 / 64.0);
    let mut coords = m.coords().to_vec();
    let mut moved = Vec::new();
    for (i, j) in [
        (3, 3),
        (7, 3),
        (11, 3),
        (3, 8),
        (8, 8),
        (12, 8),
        (4, 12),
        (10, 12),
    ] {
        // The cell's lower triangle (a, a + 1, a + n + 2): a goes to the middle of the other two.
        let a = (j * (n + 1) + i) as usize;
        let (p, q) = (a + 1, a + n as usize + 2);
        for k in 0..3 {
            coords[3 * a + k] = 0.5 * (coords[3 * p + k] + coords[3 * q + k]);
        }
        moved.push(a);
    }
    m = umesh::TriMesh::new(3, coords, m.triangles().to_vec()).unwrap();
    let zero_area = |m: &umesh::TriMesh| {
        (0..m.num_triangles())
            .filter(|&t| normal(m, t) == [0.0; 3])
            .count()
    };
    assert_eq!(zero_area(&m), moved.len());
    let t0 = umesh::topology(&m);
    for operator in [Operator::EdgeCollapse, Operator::HalfEdgeCollapse] {
        let o = SimplifyOptions {
            target_ratio: 0.5,
            operator,
            ..Default::default()
        };
        let s = simplify(&m, &o).unwrap().mesh;
        assert_eq!(zero_area(&s), 0, "{operator:?}");
        assert!(
            s.num_triangles() <= m.num_triangles() / 2 + 1,
            "{operator:?}"
        );
        let t1 = umesh::topology(&s);
        assert!(
            t1.is_manifold && t1.is_consistently_oriented,
            "{operator:?}"
        );
        assert_eq!(
            (t1.genus, t1.num_boundary_loops, t1.num_components),
            (t0.genus, t0.num_boundary_loops, t0.num_components)
        );
        for t in 0..s.num_triangles() {
            assert!(normal(&s, t)[2] > 0.0, "{operator:?}: triangle {t} turned");
        }
    }
}

/// Triangles whose normal is lost in rounding (corners on a line up to rounding, not exactly:
/// no cap to flip) have no direction to check: no collapse may make one, and none that exists
/// moves. Fandisk with the first corner of every seventh triangle moved to the rounded middle
/// of the other two, with creases and the shape guard (where such a triangle once moved and
/// faced against the input normals gathered at its corners, which debug builds assert after
/// every run): every output triangle that is not an input triangle as it was has a normal well
/// above its rounding.
#[test]
fn triangles_lost_in_rounding_never_move() {
    let m = umesh::io::read(Path::new("../shared/data/meshes/fandisk.obj")).unwrap();
    let mut coords = m.coords().to_vec();
    let mut moved = std::collections::HashSet::new();
    for t in m.triangles().iter().step_by(7) {
        let [v, p, q] = t.map(|v| v as usize);
        if [v, p, q].iter().any(|x| moved.contains(x)) {
            continue;
        }
        for k in 0..3 {
            coords[3 * v + k] = 0.5 * (coords[3 * p + k] + coords[3 * q + k]);
        }
        moved.extend([v, p, q]);
    }
    let m = umesh::TriMesh::new(3, coords, m.triangles().to_vec()).unwrap();
    // Lost from every corner: the normal's rounding is below 1e-24 of the sides' squares.
    let lost = |m: &umesh::TriMesh, t: usize| {
        let [a, b, c] = m.triangles()[t].map(|v| m.point3(v as usize));
        let sq = |w: [f64; 3]| w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
        [(a, b, c), (b, c, a), (c, a, b)].iter().all(|&(p, q, r)| {
            let (u, w, n) = sides_and_normal(p, q, r);
            sq(n) <= 1e-24 * sq(u) * sq(w)
        })
    };
    assert!((0..m.num_triangles()).filter(|&t| lost(&m, t)).count() > 100);
    for (feature_angle_deg, min_angle_deg) in [(0.0, 0.0), (40.0, 5.0)] {
        for target_ratio in [0.5, 0.1] {
            let o = SimplifyOptions {
                target_ratio,
                feature_angle_deg,
                min_angle_deg,
                ..Default::default()
            };
            let s = simplify(&m, &o).unwrap();
            for t in 0..s.mesh.num_triangles() {
                let input = m.triangles()[s.triangle_origin[t] as usize];
                let now = s.mesh.triangles()[t].map(|v| s.vertex_origin[v as usize]);
                let unchanged = (0..3).any(|r| {
                    [now[r], now[(r + 1) % 3], now[(r + 2) % 3]] == input
                        && now.iter().enumerate().all(|(i, &v)| {
                            s.mesh.point3(s.mesh.triangles()[t][i] as usize) == m.point3(v as usize)
                        })
                });
                assert!(
                    unchanged || !lost(&s.mesh, t),
                    "{feature_angle_deg} {min_angle_deg} {target_ratio}: triangle {t}"
                );
            }
        }
    }
}

/// The rocker-arm has a needle: vertex 9541 stands on four neighbours 0.63 % to 0.94 % of the
/// diagonal away, its triangles steep. Their planes all hold its axis, so with them alone the
/// tip slid down onto its base at little cost and the result to a tenth passed 0.51 % of the
/// diagonal from it (0.9 times the needle's height), its largest error. The tangent plane
/// across the tip prices that slide. (Half-edge collapses still pass 0.44 % from it, with or
/// without the tangent planes.)
#[test]
fn a_needle_keeps_its_tip() {
    let m = mesh("rocker-arm");
    let diag = diagonal(&m);
    let tip = 9541;
    let ring: Vec<usize> = m
        .triangles()
        .iter()
        .filter(|t| t.contains(&(tip as u32)))
        .flat_map(|t| t.iter().map(|&v| v as usize))
        .filter(|&v| v != tip)
        .collect();
    let centre =
        [0, 1, 2].map(|a| ring.iter().map(|&v| m.point3(v)[a]).sum::<f64>() / ring.len() as f64);
    let height = (0..3)
        .map(|a| (m.point3(tip)[a] - centre[a]).powi(2))
        .sum::<f64>()
        .sqrt();
    assert!(
        height > 0.005 * diag,
        "the needle is {} diagonals high",
        height / diag
    );
    let s = simplify(
        &m,
        &SimplifyOptions {
            target_ratio: 0.1,
            ..Default::default()
        },
    )
    .unwrap();
    let d = distance_to_surface(m.point3(tip), &s.mesh);
    assert!(
        d < 0.25 * height,
        "the tip is {} diagonals away, the needle {} high",
        d / diag,
        height / diag
    );
}

/// Vertex removal on every shared mesh at three ratios: input vertices at their input
/// positions, topology and manifoldness kept, no triangle without area or facing against the
/// input triangle whose slot it holds (one of those it replaced), and no smallest angle made
/// under the default 5 degrees. Removal may stop short of a ratio that collapses reach: every
/// boundary vertex stays (the teapot's 989 hold it above 1 200 triangles), and so do vertices
/// whose every triangulation folds; but the bunny, fandisk, the rocker-arm and spot reach 1 %.
#[test]
fn vertex_removal_on_every_shared_mesh() {
    for name in SHARED_MESHES {
        let m = mesh(name);
        let t0 = umesh::topology(&m);
        let sharpest_input = m
            .triangles()
            .iter()
            .map(|&t| smallest_angle_deg(&m, t))
            .fold(5.0, f64::min);
        for ratio in [0.5, 0.1, 0.01] {
            let o = SimplifyOptions {
                target_ratio: ratio,
                operator: Operator::VertexRemoval,
                ..Default::default()
            };
            let s = simplify(&m, &o).unwrap();
            let what = format!("{name} {ratio}");
            assert_topology_kept(&t0, &s.mesh, &what);
            // Every mesh to a half; to a tenth but the two whose small components, corners and
            // non-manifold edges hold them (the beetle, suzanne); the closed four to 1 %.
            let reaches = ratio >= 0.5
                || (ratio >= 0.1 && !["beetle", "suzanne"].contains(&name))
                || ["stanford-bunny", "fandisk", "rocker-arm", "spot"].contains(&name);
            if reaches {
                let target = (ratio * m.num_triangles() as f64).ceil() as usize;
                assert!(s.mesh.num_triangles() <= target + 2, "{what}");
            }
            for (v, &orig) in s.vertex_origin.iter().enumerate() {
                assert_eq!(s.mesh.point(v), m.point(orig as usize), "{what}");
            }
            for t in 0..s.mesh.num_triangles() {
                let n = normal(&s.mesh, t);
                assert!(
                    n.iter().any(|&x| x != 0.0),
                    "{what}: triangle {t} has no area"
                );
                let local = normal(&m, s.triangle_origin[t] as usize);
                let d = n[0] * local[0] + n[1] * local[1] + n[2] * local[2];
                assert!(d > 0.0, "{what}: triangle {t} is flipped against the input");
                let a = smallest_angle_deg(&s.mesh, s.mesh.triangles()[t]);
                assert!(
                    a >= sharpest_input - 1e-9,
                    "{what}: triangle {t} has a {a} degree angle, the input's sharpest {sharpest_input}"
                );
            }
        }
    }
}

/// The edges of `m` whose triangles meet at more than `deg` degrees, as pairs of corners.
fn crease_edges(m: &umesh::TriMesh, deg: f64) -> Vec<([f64; 3], [f64; 3])> {
    use umesh::mesh::edges::{EdgeGroups, origin, target};
    let tris = m.triangles();
    let unit = |t: usize| {
        let n = normal(m, t);
        let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        n.map(|x| x / l)
    };
    EdgeGroups::new(m)
        .iter()
        .filter(|g| g.len() == 2)
        .filter(|g| {
            let (a, b) = (unit((g[0] / 3) as usize), unit((g[1] / 3) as usize));
            a[0] * b[0] + a[1] * b[1] + a[2] * b[2] < deg.to_radians().cos()
        })
        .map(|g| {
            let (a, b) = (origin(tris, g[0]), target(tris, g[0]));
            (m.point3(a as usize), m.point3(b as usize))
        })
        .collect()
}

/// Vertex removal takes feature lines' vertices out along them (the line runs on through the
/// new edge between the neighbours on it): fandisk with creases held reaches a tenth (with
/// every crease vertex kept it stopped at 1 496 triangles for 1 294), its creases stay lines of
/// sharp edges near the input's, and they thin out.
#[test]
fn vertex_removal_runs_feature_lines_on() {
    let m = mesh("fandisk");
    let o = SimplifyOptions {
        target_ratio: 0.1,
        operator: Operator::VertexRemoval,
        feature_angle_deg: 40.0,
        ..Default::default()
    };
    let s = simplify(&m, &o).unwrap();
    let target = (0.1 * m.num_triangles() as f64).ceil() as usize;
    assert!(
        s.mesh.num_triangles() <= target + 2,
        "{}",
        s.mesh.num_triangles()
    );
    let (before, after) = (crease_edges(&m, 40.0), crease_edges(&s.mesh, 40.0));
    assert!(
        after.len() * 4 < before.len() * 3,
        "{} -> {}",
        before.len(),
        after.len()
    );
    let segment = |p: [f64; 3], (a, b): ([f64; 3], [f64; 3])| {
        let e = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let d = [p[0] - a[0], p[1] - a[1], p[2] - a[2]];
        let ee = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
        let t = ((d[0] * e[0] + d[1] * e[1] + d[2] * e[2]) / ee).clamp(0.0, 1.0);
        let x = [d[0] - t * e[0], d[1] - t * e[1], d[2] - t * e[2]];
        (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt()
    };
    let farthest = before
        .iter()
        .map(|&(a, b)| {
            let mid = [
                0.5 * (a[0] + b[0]),
                0.5 * (a[1] + b[1]),
                0.5 * (a[2] + b[2]),
            ];
            after
                .iter()
                .map(|&e| segment(mid, e))
                .fold(f64::INFINITY, f64::min)
        })
        .fold(0.0, f64::max);
    let rel = farthest / diagonal(&m);
    assert!(
        rel < 0.001,
        "an input crease lies {rel} of the diagonal from the result's"
    );
}

/// Vertex removal on the smallest shapes: a tetrahedron (each vertex's hole is the face
/// opposite, already there, under either orientation), three triangles on one edge (a
/// triangle alone at the boundary opens the edge across, which must have one twin beyond)
/// and two triangles on an edge the same way round: nothing may go, and nothing does.
#[test]
fn vertex_removal_leaves_what_it_cannot_reduce() {
    let p = vec![0., 0., 0., 1., 0., 0., 0., 1., 0., 0., 0., 1., 1., 1., 1.];
    let tetrahedron = vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]];
    let mut turned = tetrahedron.clone();
    turned[3] = [1, 3, 2];
    let book = vec![[0, 1, 2], [1, 0, 3], [0, 1, 4]];
    let same_way = vec![[0, 1, 2], [0, 1, 3]];
    for (what, tris) in [
        ("tetrahedron", tetrahedron),
        ("a face turned", turned),
        ("book", book),
        ("same way", same_way),
    ] {
        let m = umesh::TriMesh::new(3, p.clone(), tris).unwrap();
        let t0 = umesh::topology(&m);
        let o = SimplifyOptions {
            target_triangles: 1,
            operator: Operator::VertexRemoval,
            ..Default::default()
        };
        let s = simplify(&m, &o).unwrap();
        assert_eq!(s.mesh.num_triangles(), m.num_triangles(), "{what}");
        assert_topology_kept(&t0, &s.mesh, what);
    }
}

/// The mean distance of every `step`-th used vertex of `from` to the surface of `to`.
fn mean_distance(from: &umesh::TriMesh, to: &umesh::TriMesh, step: usize) -> f64 {
    let mut used = vec![false; from.num_vertices()];
    for &v in from.triangles().as_flattened() {
        used[v as usize] = true;
    }
    let d: Vec<f64> = (0..from.num_vertices())
        .filter(|&v| used[v])
        .step_by(step)
        .map(|v| distance_to_surface(from.point3(v), to))
        .collect();
    d.iter().sum::<f64>() / d.len() as f64
}

/// Vertex removal keeps the input vertices it does not remove, as half-edge collapse does, and
/// its errors add up through the quadrics the removed vertices hand on: the input lies no
/// farther from its result than from half-edge collapse's (to a tenth, on average: fandisk's
/// 0.95 times as far, the rocker-arm's 0.85, the bunny's 0.81). Priced by the distance to each
/// fan's mean plane alone (the method's original cost, which forgets earlier removals), they
/// came out 23.8, 2.4 and 1.8 times as far.
#[test]
fn vertex_removal_is_as_near_the_input_as_half_edge_collapse() {
    for name in ["fandisk", "rocker-arm", "stanford-bunny"] {
        let m = mesh(name);
        let run = |operator| {
            let o = SimplifyOptions {
                target_ratio: 0.1,
                operator,
                ..Default::default()
            };
            simplify(&m, &o).unwrap().mesh
        };
        let removal = mean_distance(&m, &run(Operator::VertexRemoval), 5);
        let half = mean_distance(&m, &run(Operator::HalfEdgeCollapse), 5);
        assert!(removal <= half, "{name}: {removal} against {half}");
    }
}

/// The mean over triangles of the smallest angle, degrees.
fn mean_smallest_angle(m: &umesh::TriMesh) -> f64 {
    let t = m.triangles();
    t.iter().map(|&t| smallest_angle_deg(m, t)).sum::<f64>() / t.len() as f64
}

/// The two hole fills of vertex removal trade shape for nearness: filled for the largest
/// smallest angle, the triangles come out better shaped on average and the input farther from
/// them than filled for the least error. Asked of the collapses, which fill no holes, a hole
/// fill is refused.
#[test]
fn vertex_removal_hole_fills_trade_shape_for_nearness() {
    use umesh::simplify::HoleFill;
    for name in ["rocker-arm", "stanford-bunny"] {
        let m = mesh(name);
        let run = |hole_fill| {
            let o = SimplifyOptions {
                target_ratio: 0.1,
                operator: Operator::VertexRemoval,
                hole_fill,
                ..Default::default()
            };
            simplify(&m, &o).unwrap().mesh
        };
        let (near, shaped) = (run(HoleFill::LeastError), run(HoleFill::MaxMinAngle));
        let (a0, a1) = (mean_smallest_angle(&near), mean_smallest_angle(&shaped));
        assert!(a1 > a0, "{name}: {a1} against {a0} degrees");
        let (d0, d1) = (mean_distance(&m, &near, 5), mean_distance(&m, &shaped, 5));
        assert!(d0 < d1, "{name}: {d0} against {d1}");
    }
    let o = SimplifyOptions {
        target_ratio: 0.5,
        hole_fill: HoleFill::MaxMinAngle,
        ..Default::default()
    };
    let e = simplify(&mesh("spot"), &o).unwrap_err();
    assert!(e.message().contains("hole_fill"), "{}", e.message());
}
