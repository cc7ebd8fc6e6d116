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
            let cons: std::collections::HashSet<(u32, u32)> = r
                .cdt
                .constrained_edges
                .iter()
                .map(|e| (e[0], e[1]))
                .collect();
            let c = check_delaunay_with(m, |a, b| cons.contains(&(a.min(b), a.max(b)))).unwrap();
            assert!(c.is_delaunay(), "{name} at {angle}: {c:?}");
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
        let q = QualityOptions {
            min_angle_deg: 28.0,
            max_area: 0.0,
            max_steiner: None,
        };
        let res = refine_pslg(&p, &o, &q).unwrap();
        assert_eq!(res.outcome, Outcome::Complete, "round {round}");
        assert_eq!(
            res.num_bad, res.num_small_input_angle,
            "round {round}: every triangle left is accounted for"
        );
        let hull_area = area_and_min_angle(&triangulate_pslg(&p, &o).unwrap().mesh).0;
        assert!(
            (area_and_min_angle(&res.cdt.mesh).0 - hull_area).abs() < 1e-9,
            "round {round}"
        );
        let cons: std::collections::HashSet<(u32, u32)> = res
            .cdt
            .constrained_edges
            .iter()
            .map(|e| (e[0], e[1]))
            .collect();
        let c = check_delaunay_with(&res.cdt.mesh, |a, b| cons.contains(&(a.min(b), a.max(b))))
            .unwrap();
        assert!(c.is_delaunay(), "round {round}: {c:?}");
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
        let q = QualityOptions {
            min_angle_deg: 28.0,
            max_area: 0.0,
            max_steiner: Some(500_000),
        };
        let r =
            umesh::refine::quality::refine_pslg_sized(&p, &CdtOptions::default(), &q, Some(&size))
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
