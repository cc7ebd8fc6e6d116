//! Quality refinement of the shared PSLGs: every domain triangle meets the angle and area
//! bounds (but those reported in small input angles), the constrained Delaunay property holds,
//! every segment stays covered, and the area is the unrefined triangulation's.

use std::path::Path;
use umesh::delaunay::verify::check_delaunay_with;
use umesh::geom::constructions::angle_at;
use umesh::refine::cdt::{CdtOptions, triangulate_pslg};
use umesh::refine::quality::{Outcome, QualityOptions, refine_pslg};

fn area_and_min_angle(m: &umesh::TriMesh) -> (f64, f64, f64) {
    let (mut area, mut min, mut max_area) = (0.0, f64::INFINITY, 0.0f64);
    for t in m.triangles() {
        let p = |v: u32| [m.point(v as usize)[0], m.point(v as usize)[1]];
        let (a, b, c) = (p(t[0]), p(t[1]), p(t[2]));
        let ar = ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2.0;
        area += ar;
        max_area = max_area.max(ar);
        min = min
            .min(angle_at(c, a, b))
            .min(angle_at(a, b, c))
            .min(angle_at(b, c, a));
    }
    (area, min.to_degrees(), max_area)
}

#[test]
fn shared_pslgs_reach_the_bounds() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/data/pslg");
    for (name, hull) in [
        ("A.poly", false),
        ("double_hex.poly", false),
        ("double_hex2.poly", false),
        ("square_circle_hole.poly", false),
        ("box.poly", true),
    ] {
        let p = umesh::io::poly::read_poly(dir.join(name)).unwrap();
        let o = CdtOptions {
            convex_hull: hull,
            ..Default::default()
        };
        let plain = triangulate_pslg(&p, &o).unwrap();
        let (want_area, _, _) = area_and_min_angle(&plain.mesh);
        for angle in [20.0, 30.0, 33.0] {
            let q = QualityOptions {
                min_angle_deg: angle,
                max_area: 0.0,
                max_steiner: Some(200_000),
                ..Default::default()
            };
            let r = refine_pslg(&p, &o, &q).unwrap();
            assert_eq!(r.outcome, Outcome::Complete, "{name} at {angle}");
            assert_eq!(r.num_bad, r.num_small_input_angle, "{name} at {angle}");
            let m = &r.cdt.mesh;
            let (area, min, _) = area_and_min_angle(m);
            assert!(
                (area - want_area).abs() <= 1e-9 * want_area,
                "{name} at {angle}: area {area} vs {want_area}"
            );
            if r.num_small_input_angle == 0 {
                assert!(min >= angle - 1e-9, "{name} at {angle}: min angle {min}");
            }
            assert_constrained_delaunay(&format!("{name} at {angle}"), &r.cdt);
            eprintln!(
                "{name} at {angle} deg: {} triangles, min angle {min:.2}, {} added",
                m.num_triangles(),
                r.num_added
            );
        }
    }
}

#[test]
fn area_bounds_and_budget() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/data/pslg");
    let p = umesh::io::poly::read_poly(dir.join("A.poly")).unwrap();
    let q = QualityOptions {
        min_angle_deg: 25.0,
        max_area: 0.001,
        max_steiner: None,
        ..Default::default()
    };
    let r = refine_pslg(&p, &CdtOptions::default(), &q).unwrap();
    let (_, _, max_area) = area_and_min_angle(&r.cdt.mesh);
    assert!(max_area <= 0.001, "{max_area}");
    let small = QualityOptions {
        max_steiner: Some(10),
        ..q
    };
    let r = refine_pslg(&p, &CdtOptions::default(), &small).unwrap();
    assert_eq!((r.outcome, r.num_added), (Outcome::Budget, 10));
    assert!(
        refine_pslg(
            &p,
            &CdtOptions::default(),
            &QualityOptions {
                min_angle_deg: 70.0,
                ..q
            }
        )
        .is_err()
    );
    // An area bound far too small for the domain (a unit mistaken, say) is refused up front,
    // naming it, rather than refined until memory runs out; a budget still lets it run.
    let (area, _, _) = area_and_min_angle(&r.cdt.mesh);
    let tiny = QualityOptions {
        max_area: area / 1e10,
        ..q
    };
    let e = refine_pslg(&p, &CdtOptions::default(), &tiny).unwrap_err();
    assert_eq!(e.kind(), umesh::ErrorKind::InvalidArgument);
    assert!(e.message().contains("max_area"), "{e}");
    let r = refine_pslg(
        &p,
        &CdtOptions::default(),
        &QualityOptions {
            max_steiner: Some(10),
            ..tiny
        },
    )
    .unwrap();
    assert_eq!((r.outcome, r.num_added), (Outcome::Budget, 10));
    // Options that shape a refinement, where nothing asks for one, are refused by name rather
    // than ignored.
    let plain = QualityOptions::default();
    for (name, shaped) in [
        (
            "max_steiner",
            QualityOptions {
                max_steiner: Some(10),
                ..plain
            },
        ),
        (
            "no_boundary_steiner",
            QualityOptions {
                no_boundary_steiner: true,
                ..plain
            },
        ),
        (
            "frontal",
            QualityOptions {
                frontal: true,
                ..plain
            },
        ),
        (
            "smoothing_passes",
            QualityOptions {
                smoothing_passes: 2,
                ..plain
            },
        ),
    ] {
        let e = refine_pslg(&p, &CdtOptions::default(), &shaped).unwrap_err();
        assert_eq!(e.kind(), umesh::ErrorKind::InvalidArgument);
        assert!(e.message().starts_with(name), "{e}");
    }
    assert!(refine_pslg(&p, &CdtOptions::default(), &plain).is_ok());
}

#[test]
fn random_graphs_end_without_a_budget_and_report_what_they_leave() {
    let mut s = 5u64;
    let mut r = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    for round in 0..12 {
        let n = 10 + 5 * round;
        let mut pts: Vec<[f64; 2]> = (0..n).map(|_| [r(), r()]).collect();
        pts.sort_by(|a, b| a[0].total_cmp(&b[0]));
        // An x-monotone chain: junctions with angles of every size, small ones included.
        let segments = (0..n as u32 - 1).map(|i| [i, i + 1]).collect();
        let p = umesh::refine::Pslg {
            points: pts,
            segments,
            ..Default::default()
        };
        let o = CdtOptions {
            convex_hull: true,
            ..Default::default()
        };
        // Off-centres, frontal points, and either smoothed.
        for (frontal, smoothing_passes) in [(false, 0), (true, 0), (false, 2), (true, 2)] {
            let q = QualityOptions {
                min_angle_deg: 28.0,
                max_area: 0.0,
                max_steiner: None,
                frontal,
                smoothing_passes,
                ..Default::default()
            };
            let what = format!("round {round}, frontal {frontal}, {smoothing_passes} passes");
            let res = refine_pslg(&p, &o, &q).unwrap();
            assert_eq!(res.outcome, Outcome::Complete, "{what}");
            assert_eq!(
                res.num_bad, res.num_small_input_angle,
                "{what}: every triangle left is accounted for"
            );
            let hull_area = area_and_min_angle(&triangulate_pslg(&p, &o).unwrap().mesh).0;
            assert!(
                (area_and_min_angle(&res.cdt.mesh).0 - hull_area).abs() < 1e-9,
                "{what}"
            );
            assert!(segments_covered(&p, &res.cdt), "{what}");
            assert_constrained_delaunay(&what, &res.cdt);
        }
    }
}

#[test]
fn airfoils_in_a_box_graded() {
    use umesh::io::airfoil::{airfoil_in_box, distance_to_polygon, read_selig};
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/data/airfoils");
    for name in ["naca0012", "naca2412", "clarky", "e387", "rae2822"] {
        let (_, air) = read_selig(dir.join(format!("{name}.dat"))).unwrap();
        let p = airfoil_in_box(&air, 20.0).unwrap();
        let size = |q: [f64; 2]| 0.01 + 0.2 * distance_to_polygon(q, &air);
        // Off-centres, and frontal points with smoothing: the grading holds either way.
        for frontal in [false, true] {
            let q = QualityOptions {
                min_angle_deg: 28.0,
                max_area: 0.0,
                max_steiner: Some(500_000),
                frontal,
                smoothing_passes: if frontal { 2 } else { 0 },
                ..Default::default()
            };
            let name = format!("{name}, frontal {frontal}");
            let r = umesh::refine::quality::refine_pslg_sized(
                &p,
                &CdtOptions::default(),
                &q,
                Some(&size),
            )
            .unwrap();
            assert_eq!(r.outcome, Outcome::Complete, "{name}");
            assert_eq!(r.num_bad, r.num_small_input_angle, "{name}");
            let m = &r.cdt.mesh;
            // The domain: the box less the airfoil, from their polygons alone.
            let poly_area = |pts: &[[f64; 2]]| {
                (0..pts.len())
                    .map(|i| {
                        pts[i][0] * pts[(i + 1) % pts.len()][1]
                            - pts[i][1] * pts[(i + 1) % pts.len()][0]
                    })
                    .sum::<f64>()
                    .abs()
                    / 2.0
            };
            let (lo, hi) = air
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), q| {
                    (a.min(q[0]), b.max(q[0]))
                });
            let want = (40.0 * (hi - lo)).powi(2) - poly_area(&air);
            let (area, min, _) = area_and_min_angle(m);
            assert!(
                (area - want).abs() <= 1e-9 * want,
                "{name}: {area} vs {want}"
            );
            if r.num_small_input_angle == 0 {
                assert!(min >= 28.0 - 1e-9, "{name}: {min}");
            }
            // Graded: no triangle bigger than the equilateral one of the size at its centroid.
            for t in m.triangles() {
                let pt = |v: u32| [m.point(v as usize)[0], m.point(v as usize)[1]];
                let (a, b, c) = (pt(t[0]), pt(t[1]), pt(t[2]));
                let ar = ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2.0;
                let h = size([(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0]);
                assert!(ar <= h * h * 3f64.sqrt() / 4.0 * (1.0 + 1e-12), "{name}");
            }
            eprintln!(
                "{name}: {} triangles, min angle {min:.2}, {} small-angle triangles",
                m.num_triangles(),
                r.num_small_input_angle
            );
        }
    }
}

/// The segments of `p` as unions of the mesh's constrained edges: every input segment's
/// length is the sum of the lengths of the constrained edges that lie on it.
fn segments_covered(p: &umesh::refine::Pslg, r: &umesh::refine::cdt::Cdt) -> bool {
    let m = &r.mesh;
    let mut covered = vec![0.0f64; p.segments.len()];
    for (e, &s) in r.constrained_edges.iter().zip(&r.edge_segment) {
        if (s as usize) < covered.len() {
            let (a, b) = (m.point(e[0] as usize), m.point(e[1] as usize));
            covered[s as usize] += (a[0] - b[0]).hypot(a[1] - b[1]);
        }
    }
    p.segments
        .iter()
        .zip(&covered)
        .enumerate()
        .all(|(k, (s, &c))| {
            let (a, b) = (p.points[s[0] as usize], p.points[s[1] as usize]);
            let len = (a[0] - b[0]).hypot(a[1] - b[1]);
            let ok = (c - len).abs() <= 1e-9 * len;
            if !ok {
                eprintln!("segment {k}: covered {c} of {len}");
            }
            ok
        })
}

#[test]
fn conforming_delaunay_makes_the_whole_mesh_delaunay() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/data/pslg");
    let mut non_delaunay_inputs = 0;
    for name in [
        "A.poly",
        "double_hex.poly",
        "double_hex2.poly",
        "square_circle_hole.poly",
    ] {
        let p = umesh::io::poly::read_poly(dir.join(name)).unwrap();
        let o = CdtOptions::default();
        let plain = triangulate_pslg(&p, &o).unwrap();
        let q = QualityOptions {
            conforming: true,
            ..Default::default()
        };
        let r = refine_pslg(&p, &o, &q).unwrap();
        assert_eq!(r.outcome, Outcome::Complete, "{name}");
        // No edge, constrained or not, fails the exact in-circle test.
        let c = umesh::delaunay::verify::check_delaunay(&r.cdt.mesh).unwrap();
        if r.num_bad == 0 {
            assert!(c.is_delaunay(), "{name}: {c:?}");
        }
        let (area, _, _) = area_and_min_angle(&r.cdt.mesh);
        let (want, _, _) = area_and_min_angle(&plain.mesh);
        assert!(
            (area - want).abs() <= 1e-12 * want,
            "{name}: {area} vs {want}"
        );
        assert!(segments_covered(&p, &r.cdt), "{name}");
        // Where the constrained triangulation is not Delaunay, the option had to add points.
        let c0 = umesh::delaunay::verify::check_delaunay(&plain.mesh).unwrap();
        assert!(c0.is_delaunay() || r.num_added > 0, "{name}");
        non_delaunay_inputs += !c0.is_delaunay() as usize;
    }
    assert_eq!(
        non_delaunay_inputs, 0,
        "the shared graphs are Delaunay as they are"
    );
    // A flat rhombus with its long diagonal as a segment: the constrained triangulation has to
    // use it, the Delaunay one uses the short diagonal.
    let p = umesh::refine::Pslg {
        points: vec![
            [-1.0, 0.0],
            [1.0, 0.0],
            [0.0, 0.2],
            [0.0, -0.2],
            [0.3, 0.05],
        ],
        segments: vec![[0, 2], [2, 1], [1, 3], [3, 0], [0, 1]],
        ..Default::default()
    };
    let o = CdtOptions::default();
    let plain = triangulate_pslg(&p, &o).unwrap();
    assert!(
        !umesh::delaunay::verify::check_delaunay(&plain.mesh)
            .unwrap()
            .is_delaunay()
    );
    let q = QualityOptions {
        conforming: true,
        ..Default::default()
    };
    let r = refine_pslg(&p, &o, &q).unwrap();
    assert!(r.num_added > 0 && r.num_bad == 0);
    assert!(
        umesh::delaunay::verify::check_delaunay(&r.cdt.mesh)
            .unwrap()
            .is_delaunay()
    );
    assert!(segments_covered(&p, &r.cdt));
}

#[test]
fn no_boundary_steiner_keeps_the_boundary_points() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/data/pslg");
    let mut boundary_points_without = 0;
    let mut added_with = 0;
    for name in ["A.poly", "double_hex.poly", "square_circle_hole.poly"] {
        let p = umesh::io::poly::read_poly(dir.join(name)).unwrap();
        let o = CdtOptions::default();
        let q = QualityOptions {
            min_angle_deg: 25.0,
            no_boundary_steiner: true,
            ..Default::default()
        };
        let r = refine_pslg(&p, &o, &q).unwrap();
        added_with += r.num_added;
        let m = &r.cdt.mesh;
        // Every vertex on the boundary is an input point (or a crossing point).
        let first_added = p.points.len() + r.cdt.num_steiner;
        for (v, &b) in umesh::mesh::boundary_vertices(m).iter().enumerate() {
            assert!(
                !b || v < first_added,
                "{name}: boundary vertex {v} was added"
            );
        }
        assert!(segments_covered(&p, &r.cdt), "{name}");
        // Without the option, refinement does put points on the boundary.
        let free = refine_pslg(
            &p,
            &o,
            &QualityOptions {
                no_boundary_steiner: false,
                ..q
            },
        )
        .unwrap();
        let added_on_boundary = umesh::mesh::boundary_vertices(&free.cdt.mesh)
            .iter()
            .enumerate()
            .any(|(v, &b)| b && v >= p.points.len() + free.cdt.num_steiner);
        boundary_points_without += added_on_boundary as usize;
    }
    assert!(added_with > 0, "refinement ran inside");
    assert!(
        boundary_points_without > 0,
        "refinement without the option splits the boundary"
    );
}

#[test]
fn progress_is_monotone_and_cancels() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/data/pslg");
    let p = umesh::io::poly::read_poly(dir.join("A.poly")).unwrap();
    let o = CdtOptions::default();
    let (area, _, _) = area_and_min_angle(&triangulate_pslg(&p, &o).unwrap().mesh);
    let q = QualityOptions {
        min_angle_deg: 30.0,
        max_area: area / 20_000.0,
        ..Default::default()
    };
    let mut seen = Vec::new();
    let r = umesh::refine::quality::refine_pslg_with(
        &p,
        &o,
        &q,
        None,
        Some(&mut |f| {
            seen.push(f);
            true
        }),
    )
    .unwrap();
    assert!(r.num_added > 4096, "{}", r.num_added);
    assert!(seen.len() >= 3);
    assert!(seen.windows(2).all(|w| w[0] <= w[1]) && seen.iter().all(|f| (0.0..=1.0).contains(f)));
    let mut calls = 0;
    let e = umesh::refine::quality::refine_pslg_with(
        &p,
        &o,
        &q,
        None,
        Some(&mut |_| {
            calls += 1;
            calls < 2
        }),
    )
    .unwrap_err();
    assert_eq!(e.kind(), umesh::ErrorKind::Cancelled);
}

fn mean_min_angle(m: &umesh::TriMesh) -> f64 {
    let p = |v: u32| [m.point(v as usize)[0], m.point(v as usize)[1]];
    let sum: f64 = m
        .triangles()
        .iter()
        .map(|t| {
            let (a, b, c) = (p(t[0]), p(t[1]), p(t[2]));
            angle_at(c, a, b)
                .min(angle_at(a, b, c))
                .min(angle_at(b, c, a))
                .to_degrees()
        })
        .sum();
    sum / m.num_triangles() as f64
}

/// Whether the refined mesh is constrained Delaunay with respect to its constrained edges.
fn assert_constrained_delaunay(what: &str, cdt: &umesh::refine::cdt::Cdt) {
    let cons: std::collections::HashSet<(u32, u32)> =
        cdt.constrained_edges.iter().map(|e| (e[0], e[1])).collect();
    let c = check_delaunay_with(&cdt.mesh, |a, b| cons.contains(&(a.min(b), a.max(b)))).unwrap();
    assert!(c.is_delaunay(), "{what}: {c:?}");
}

/// Every bound, the covered segments, the constrained Delaunay property and the area.
fn check_refined(
    name: &str,
    p: &umesh::refine::Pslg,
    r: &umesh::refine::quality::Refined,
    angle: f64,
    max_area: f64,
    want_area: f64,
) {
    let m = &r.cdt.mesh;
    assert_eq!(r.outcome, Outcome::Complete, "{name}");
    assert_eq!(r.num_bad, r.num_small_input_angle, "{name}");
    let (area, min, biggest) = area_and_min_angle(m);
    assert!(
        (area - want_area).abs() <= 1e-9 * want_area,
        "{name}: area {area}"
    );
    if r.num_small_input_angle == 0 {
        assert!(min >= angle - 1e-9, "{name}: min angle {min}");
    }
    assert!(
        biggest <= max_area * (1.0 + 1e-12),
        "{name}: area {biggest}"
    );
    assert!(
        segments_covered(p, &r.cdt),
        "{name}: a segment is not covered"
    );
    assert_constrained_delaunay(name, &r.cdt);
}

#[test]
fn frontal_placement_gives_better_triangles_at_a_similar_count() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/data/pslg");
    for (name, max_area) in [
        ("A.poly", 0.00005),
        ("double_hex.poly", 0.0005),
        ("square_circle_hole.poly", 0.002),
    ] {
        let p = umesh::io::poly::read_poly(dir.join(name)).unwrap();
        let o = CdtOptions::default();
        let want_area = area_and_min_angle(&triangulate_pslg(&p, &o).unwrap().mesh).0;
        for angle in [25.0, 30.0] {
            let q = QualityOptions {
                min_angle_deg: angle,
                max_area,
                ..Default::default()
            };
            let plain = refine_pslg(&p, &o, &q).unwrap();
            let frontal = refine_pslg(&p, &o, &QualityOptions { frontal: true, ..q }).unwrap();
            let what = format!("{name} at {angle} frontal");
            check_refined(&what, &p, &frontal, angle, max_area, want_area);
            let (n0, n1) = (
                plain.cdt.mesh.num_triangles(),
                frontal.cdt.mesh.num_triangles(),
            );
            let (m0, m1) = (
                mean_min_angle(&plain.cdt.mesh),
                mean_min_angle(&frontal.cdt.mesh),
            );
            eprintln!("{what}: {n1} triangles, mean {m1:.2} (off-centres: {n0}, {m0:.2})");
            assert!(m1 > m0 + 1.0, "{what}: mean smallest angle {m1} vs {m0}");
            assert!(
                (n1 as f64) < 1.1 * n0 as f64,
                "{what}: {n1} triangles vs {n0}"
            );
        }
        // Above 30 degrees it still meets every bound.
        let q = QualityOptions {
            min_angle_deg: 33.0,
            max_area,
            frontal: true,
            ..Default::default()
        };
        let r = refine_pslg(&p, &o, &q).unwrap();
        check_refined(
            &format!("{name} at 33 frontal"),
            &p,
            &r,
            33.0,
            max_area,
            want_area,
        );
    }
}

#[test]
fn smoothing_raises_the_mean_angle_and_keeps_every_bound() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/data/pslg");
    for name in ["A.poly", "double_hex.poly", "square_circle_hole.poly"] {
        let p = umesh::io::poly::read_poly(dir.join(name)).unwrap();
        let o = CdtOptions::default();
        let want_area = area_and_min_angle(&triangulate_pslg(&p, &o).unwrap().mesh).0;
        for (angle, frontal) in [(30.0, false), (33.0, false), (30.0, true)] {
            let q = QualityOptions {
                min_angle_deg: angle,
                max_area: 0.001,
                frontal,
                ..Default::default()
            };
            let plain = refine_pslg(&p, &o, &q).unwrap();
            let smooth = refine_pslg(
                &p,
                &o,
                &QualityOptions {
                    smoothing_passes: 3,
                    ..q
                },
            )
            .unwrap();
            let what = format!("{name} at {angle}, frontal {frontal}, smoothed");
            check_refined(&what, &p, &smooth, angle, 0.001, want_area);
            let (m0, m1) = (
                mean_min_angle(&plain.cdt.mesh),
                mean_min_angle(&smooth.cdt.mesh),
            );
            eprintln!("{what}: mean {m1:.2} (unsmoothed {m0:.2})");
            assert!(m1 > m0 + 0.5, "{what}: mean smallest angle {m1} vs {m0}");
            // Input points, and every point on a segment, stay where they were.
            let (a, b) = (&plain.cdt.mesh, &smooth.cdt.mesh);
            for v in 0..p.points.len() {
                assert_eq!(a.point(v), b.point(v), "{what}: input point {v} moved");
            }
            for e in &smooth.cdt.constrained_edges {
                for &v in e {
                    let q = b.point(v as usize);
                    let on = p.segments.iter().any(|s| {
                        let (x, y) = (p.points[s[0] as usize], p.points[s[1] as usize]);
                        umesh::geom::predicates::orient2d(x, y, [q[0], q[1]]) == 0.0
                            || (q[0] - x[0]).hypot(q[1] - x[1]) + (q[0] - y[0]).hypot(q[1] - y[1])
                                <= (x[0] - y[0]).hypot(x[1] - y[1]) * (1.0 + 1e-12)
                    });
                    assert!(on, "{what}: segment vertex {v} left its segment");
                }
            }
        }
    }
}

/// Refinement of `pslg` with crossings split to `min_angle_deg` (and the area bounds given),
/// under a budget far beyond what it needs: it must end on its own, every triangle
/// counter-clockwise, no two of its vertices at one place.
fn ends_whole(pslg: &umesh::refine::Pslg, convex_hull: bool, q: &QualityOptions) -> usize {
    let co = CdtOptions {
        convex_hull,
        ..Default::default()
    };
    let r = refine_pslg(pslg, &co, q).unwrap();
    assert_eq!(r.outcome, Outcome::Complete, "{} points added", r.num_added);
    let m = &r.cdt.mesh;
    assert_eq!(m.first_non_ccw_triangle(), None);
    // Of the vertices triangles use (an input point's duplicates stay, unused).
    let mut used: Vec<u32> = m.triangles().iter().flatten().copied().collect();
    used.sort_unstable();
    used.dedup();
    let mut at: Vec<[u64; 2]> = used
        .iter()
        .map(|&v| m.point(v as usize))
        .map(|p| [p[0].to_bits(), p[1].to_bits()])
        .collect();
    at.sort_unstable();
    at.dedup();
    assert_eq!(at.len(), used.len(), "two vertices at one place");
    r.num_added
}

/// Three segments through one point, two of them within rounding of one line (their points
/// jittered by some 1e-14): the two encroached on each other's pieces all along, each split
/// making the next, until memory ran out; and the coordinates' rounding gave no size floor.
#[test]
fn segments_within_rounding_of_one_line_end() {
    let pslg = umesh::refine::Pslg {
        points: vec![
            [0.20000000000000778, 0.30000000000000293],
            [0.5000000000000092, 0.20000000000000173],
            [0.400000000000001, 0.5000000000000031],
            [0.10000000000000911, 0.5000000000000084],
            [0.5000000000000037, 0.20000000000000104],
            [0.3000000000000086, 0.4000000000000028],
            [0.1000000000000087, 4.9462237788242796e-15],
            [0.5000000000000052, 0.40000000000000435],
            [0.10000000000000671, 0.3000000000000044],
            [5.441954561288491e-15, 0.5000000000000067],
            [0.3000000000000018, 2.251940844102202e-15],
            [0.3000000000000046, 0.20000000000000925],
            [0.40000000000000774, 0.3000000000000042],
            [0.10000000000000511, 0.5000000000000048],
            [0.30000000000000515, 6.780609744875501e-15],
            [0.3000000000000023, 0.5000000000000075],
            [0.10000000000000984, 0.40000000000000047],
            [0.30000000000000426, 0.10000000000000937],
        ],
        segments: vec![
            [3, 15],
            [12, 0],
            [3, 0],
            [15, 0],
            [17, 13],
            [10, 12],
            [1, 6],
            [2, 8],
        ],
        regions: vec![umesh::refine::Region {
            point: [0.15879206689300113, 0.2712497294723785],
            attribute: 2.0,
            max_area: 0.0005,
        }],
        ..Default::default()
    };
    let q = QualityOptions {
        min_angle_deg: 10.0,
        max_area: 0.0072,
        max_steiner: Some(200_000),
        smoothing_passes: 1,
        ..Default::default()
    };
    assert!(ends_whole(&pslg, false, &q) < 1000);
}

/// A segment given twice (its end and that end's duplicate) was recovered twice, the second
/// walk finding the first's crossings again a unit in the last place off: two vertices an ulp
/// apart, the concentric shells put a point on each copy at one place, and a triangle with two
/// corners there came out turned over.
#[test]
fn a_segment_given_twice_is_recovered_once() {
    let pslg = umesh::refine::Pslg {
        points: vec![
            [1.0, 4.0],
            [3.0, 3.0],
            [2.0, 2.0],
            [3.0, 3.0],
            [4.0, 0.0],
            [4.0, 3.0],
            [4.0, 4.0],
            [0.0, 0.0],
            [3.0, 4.0],
            [1.0, 3.0],
            [0.0, 0.0],
            [0.0, 4.0],
            [1.0, 4.0],
            [0.0, 0.0],
            [3.0, 1.0],
            [4.0, 3.0],
            [1.0, 4.0],
            [2.0, 0.0],
            [4.0, 3.0],
            [0.0, 2.0],
            [1.0, 0.0],
            [2.0, 4.0],
            [3.0, 1.0],
            [3.0, 4.0],
            [1.0, 1.0],
            [2.0, 1.0],
        ],
        segments: vec![
            [8, 13],
            [5, 25],
            [8, 20],
            [2, 4],
            [14, 15],
            [24, 18],
            [25, 0],
            [20, 18],
            [12, 25],
        ],
        holes: vec![[0.24171205389298012, 0.0838229077415431]],
        ..Default::default()
    };
    for convex_hull in [false, true] {
        for no_boundary_steiner in [false, true] {
            let q = QualityOptions {
                min_angle_deg: 20.0,
                max_steiner: Some(200_000),
                no_boundary_steiner,
                smoothing_passes: 2,
                ..Default::default()
            };
            ends_whole(&pslg, convex_hull, &q);
        }
    }
}

/// Points in clusters some 1e-13 across at a square's corners: a segment and a hull edge along
/// one side lay within rounding of one line, and each sliver between them (above the size floor
/// in its sides, not in its height) put its circumcentre beyond one of them, asking for the next
/// split, until memory ran out. A triangle lower than the floor is left.
#[test]
fn slivers_lower_than_the_floor_are_left() {
    let pslg = umesh::refine::Pslg {
        points: vec![
            [3.700000000000002, 3.70000000000015],
            [3.700000000000324, 3.7000000000003626],
            [3.7000000000002657, 2.3328298818464902e-14],
            [1.2629470828418417e-13, 1.4966712825974943e-14],
            [3.700000000000259, 2.613448819177068e-13],
            [1.0579544888542734e-13, 3.7000000000002062],
            [1.0698287166836266e-14, 3.700000000000185],
            [3.7000000000001836, 3.7000000000001627],
            [3.7000000000002515, 3.70000000000015],
            [2.4926189376267516e-13, 3.700000000000144],
            [3.7000000000002853, 3.700000000000319],
            [3.7000000000002777, 3.070908577401731e-13],
            [3.70000000000003, 3.7000000000002244],
            [2.3947346933706965e-13, 9.021022155699222e-16],
            [1.5680710791073331e-13, 3.520279124809038e-13],
            [3.7000000000000957, 2.8132711802046414e-13],
            [3.7000000000003026, 3.700000000000172],
            [2.3136811338181535e-13, 3.700000000000296],
            [3.7000000000000135, 3.7000000000003377],
        ],
        segments: vec![[11, 17], [6, 12], [4, 2], [3, 4]],
        regions: vec![umesh::refine::Region {
            point: [1.2038867241675826, 2.888349255157712],
            attribute: 2.0,
            max_area: 0.6845,
        }],
        ..Default::default()
    };
    let q = QualityOptions {
        min_angle_deg: 20.0,
        max_area: 1.0952,
        max_steiner: Some(200_000),
        smoothing_passes: 1,
        ..Default::default()
    };
    assert!(ends_whole(&pslg, true, &q) < 1000);
}

/// Two segments along one line at rounding's width (0.1 steps are not exact: the midpoint of
/// (0.2, 0.1)-(0, 0.3) is a hair off the line through (0.1, 0.2)), the shorter from a point of
/// the longer. Splitting the longer at its rounded midpoint put the new vertex on the far side
/// of the point within rounding of it, and the split's triangle came out turned over. A split
/// that would turn a triangle over is not made.
#[test]
fn a_split_point_off_its_line_turns_no_triangle_over() {
    let pslg = umesh::refine::Pslg {
        points: vec![
            [0.4, 0.30000000000000004],
            [0.4, 0.1],
            [0.2, 0.1],
            [0.0, 0.30000000000000004],
            [0.1, 0.2],
            [0.0, 0.2],
        ],
        segments: vec![[0, 1], [4, 2], [3, 1], [2, 3]],
        ..Default::default()
    };
    for frontal in [false, true] {
        for min_angle_deg in [0.0, 20.0] {
            let q = QualityOptions {
                min_angle_deg,
                conforming: true,
                frontal,
                max_steiner: Some(200_000),
                ..Default::default()
            };
            ends_whole(&pslg, true, &q);
        }
    }
}
