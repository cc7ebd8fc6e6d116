//! Constrained Delaunay triangulations of the shared PSLGs and of random ones: every segment is
//! a union of output edges, every other edge is locally Delaunay (exactly), and the area is the
//! domain's, computed from the segment loops alone.

mod common;

use std::path::Path;
use umesh::delaunay::verify::check_delaunay_with;
use umesh::refine::cdt::{CdtOptions, triangulate_pslg};
use umesh::refine::{Pslg, Region};

fn pslg_dir() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/data/pslg")
}

fn area_of(m: &umesh::TriMesh) -> f64 {
    m.triangles()
        .iter()
        .map(|t| {
            let p = |v: u32| m.point(v as usize);
            let (a, b, c) = (p(t[0]), p(t[1]), p(t[2]));
            ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2.0
        })
        .sum()
}

/// The closed loops of a PSLG's segments (every point of degree 2), as point lists.
fn loops(p: &Pslg) -> Vec<Vec<[f64; 2]>> {
    let mut adj: Vec<Vec<u32>> = vec![Vec::new(); p.points.len()];
    for s in &p.segments {
        adj[s[0] as usize].push(s[1]);
        adj[s[1] as usize].push(s[0]);
    }
    let mut used = vec![false; p.points.len()];
    let mut out = Vec::new();
    for start in 0..p.points.len() {
        if used[start] || adj[start].len() != 2 {
            continue;
        }
        let (mut prev, mut v) = (u32::MAX, start as u32);
        let mut lp = Vec::new();
        loop {
            used[v as usize] = true;
            lp.push(p.points[v as usize]);
            let nxt = *adj[v as usize].iter().find(|&&w| w != prev).unwrap();
            prev = v;
            v = nxt;
            if v as usize == start {
                break;
            }
        }
        out.push(lp);
    }
    out
}

fn polygon_area(l: &[[f64; 2]]) -> f64 {
    (0..l.len())
        .map(|i| l[i][0] * l[(i + 1) % l.len()][1] - l[i][1] * l[(i + 1) % l.len()][0])
        .sum::<f64>()
        / 2.0
}

fn inside(q: [f64; 2], l: &[[f64; 2]]) -> bool {
    let mut c = false;
    for i in 0..l.len() {
        let (a, b) = (l[i], l[(i + 1) % l.len()]);
        if (a[1] > q[1]) != (b[1] > q[1])
            && q[0] < a[0] + (q[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1])
        {
            c = !c;
        }
    }
    c
}

/// Area of the domain bounded by nested loops: loops at even depth add, at odd depth subtract.
fn nested_area(ls: &[Vec<[f64; 2]>]) -> f64 {
    ls.iter()
        .map(|l| {
            let depth = ls
                .iter()
                .filter(|o| !std::ptr::eq(*o, l) && inside(l[0], o))
                .count();
            let a = polygon_area(l).abs();
            if depth % 2 == 0 { a } else { -a }
        })
        .sum()
}

/// The triangulation of `p` is constrained Delaunay (exactly), with no triangle turned over;
/// its constrained edges.
fn constrained_delaunay(
    p: &Pslg,
    o: &CdtOptions,
    what: &str,
) -> (
    umesh::refine::cdt::Cdt,
    std::collections::HashSet<(u32, u32)>,
) {
    let c = triangulate_pslg(p, o).unwrap();
    let cons: std::collections::HashSet<(u32, u32)> =
        c.constrained_edges.iter().map(|e| (e[0], e[1])).collect();
    let check = check_delaunay_with(&c.mesh, |a, b| cons.contains(&(a.min(b), a.max(b)))).unwrap();
    assert_eq!(
        (
            check.non_delaunay_edges,
            check.inverted_triangles,
            check.bad_edges
        ),
        (0, 0, 0),
        "{what}"
    );
    (c, cons)
}

fn check_cdt(p: &Pslg, o: &CdtOptions, what: &str) -> umesh::refine::cdt::Cdt {
    let (c, _) = constrained_delaunay(p, o, what);
    // Every segment: its pieces are edges of the output, lie on it and add up to its length.
    let canon = |v: u32| {
        if c.duplicate_of[v as usize] == u32::MAX {
            v
        } else {
            c.duplicate_of[v as usize]
        }
    };
    let mut edges = std::collections::HashSet::new();
    for t in c.mesh.triangles() {
        for k in 0..3 {
            edges.insert((t[k].min(t[(k + 1) % 3]), t[k].max(t[(k + 1) % 3])));
        }
    }
    let all_edges_exist = c
        .constrained_edges
        .iter()
        .all(|e| edges.contains(&(e[0], e[1])) || c.mesh.num_triangles() < 2);
    assert!(
        all_edges_exist || !o.convex_hull,
        "{what}: a constrained edge is missing"
    );
    // Every segment is covered by constrained edges lying on it (to rounding where a
    // crossing point splits it), whatever segment they were recorded for.
    for (s, seg) in p.segments.iter().enumerate() {
        let (a, b) = (canon(seg[0]), canon(seg[1]));
        if a == b {
            continue;
        }
        let pt = |v: u32| [c.mesh.point(v as usize)[0], c.mesh.point(v as usize)[1]];
        let (pa, pb) = (pt(a), pt(b));
        let l2 = (pb[0] - pa[0]).powi(2) + (pb[1] - pa[1]).powi(2);
        let on = |v: u32| {
            let q = pt(v);
            let cross = (pb[0] - pa[0]) * (q[1] - pa[1]) - (pb[1] - pa[1]) * (q[0] - pa[0]);
            let t = ((q[0] - pa[0]) * (pb[0] - pa[0]) + (q[1] - pa[1]) * (pb[1] - pa[1])) / l2;
            cross.abs() <= 1e-12 * l2 && (-1e-12..=1.0 + 1e-12).contains(&t)
        };
        let covered: f64 = c
            .constrained_edges
            .iter()
            .filter(|e| on(e[0]) && on(e[1]))
            .map(|e| {
                let (u, w) = (pt(e[0]), pt(e[1]));
                (u[0] - w[0]).hypot(u[1] - w[1])
            })
            .sum();
        assert!(
            (covered - l2.sqrt()).abs() <= 1e-9 * l2.sqrt(),
            "{what}: segment {s} covered {covered} of {}",
            l2.sqrt()
        );
    }
    c
}

fn read(name: &str) -> Pslg {
    umesh::io::poly::read_poly(pslg_dir().join(name)).unwrap()
}

#[test]
fn shared_pslgs_with_closed_loops() {
    for name in [
        "A.poly",
        "double_hex.poly",
        "double_hex2.poly",
        "square_circle_hole.poly",
    ] {
        let p = read(name);
        let ls = loops(&p);
        let want = nested_area(&ls);
        // With the file's hole seeds, and with holes found from the nesting of the loops.
        for auto in [false, true] {
            let c = check_cdt(
                &p,
                &CdtOptions {
                    auto_holes: Some(auto),
                    ..Default::default()
                },
                name,
            );
            let got = area_of(&c.mesh);
            assert!(
                (got - want).abs() <= 1e-12 * want,
                "{name} (auto holes {auto}): area {got}, domain {want}"
            );
        }
    }
}

#[test]
fn box_with_its_hull_as_boundary() {
    let p = read("box.poly");
    let c = check_cdt(
        &p,
        &CdtOptions {
            convex_hull: true,
            ..Default::default()
        },
        "box.poly",
    );
    assert!((area_of(&c.mesh) - 8.0).abs() < 1e-12);
}

#[test]
fn crossing_and_collinear_segments() {
    // Two crossing diagonals of a square, a point on an edge, and an overlapping segment.
    let p = Pslg {
        points: vec![
            [0.0, 0.0],
            [4.0, 0.0],
            [4.0, 4.0],
            [0.0, 4.0],
            [2.0, 0.0],
            [1.0, 3.0],
        ],
        segments: vec![[0, 1], [1, 2], [2, 3], [3, 0], [0, 2], [1, 3], [4, 1]],
        ..Default::default()
    };
    let c = check_cdt(
        &p,
        &CdtOptions {
            convex_hull: true,
            ..Default::default()
        },
        "crossing",
    );
    assert_eq!(c.num_steiner, 1);
    assert!((area_of(&c.mesh) - 16.0).abs() < 1e-12);
    let e = triangulate_pslg(
        &p,
        &CdtOptions {
            split_crossing: false,
            convex_hull: true,
            ..Default::default()
        },
    )
    .unwrap_err();
    assert!(
        e.message().contains("segments 5 and 4") || e.message().contains("segments 4 and 5"),
        "{e}"
    );
}

#[test]
fn random_pslgs() {
    let mut s = 99u64;
    let mut r = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    for round in 0..20 {
        let n = 20 + round * 8;
        let points: Vec<[f64; 2]> = (0..n).map(|_| [r(), r()]).collect();
        // Random segments between near points, crossings included.
        let mut segments = Vec::new();
        for i in 0..n as u32 / 2 {
            let j = (i + 1 + (r() * 5.0) as u32) % n as u32;
            if i != j {
                segments.push([i, j]);
            }
        }
        let p = Pslg {
            points,
            segments,
            ..Default::default()
        };
        let c = check_cdt(
            &p,
            &CdtOptions {
                convex_hull: true,
                ..Default::default()
            },
            &format!("random {round}"),
        );
        let hull = umesh::delaunay::hull::convex_hull(
            &p.points.iter().flatten().copied().collect::<Vec<_>>(),
            false,
        )
        .unwrap();
        let hp: Vec<[f64; 2]> = hull.iter().map(|&v| p.points[v as usize]).collect();
        assert!(
            (area_of(&c.mesh) - polygon_area(&hp)).abs() < 1e-12,
            "random {round}"
        );
    }
}

#[test]
fn regions_and_bad_input() {
    let mut p = read("A.poly");
    // A point inside the domain: the centroid of one of its triangles.
    let first = triangulate_pslg(&p, &CdtOptions::default()).unwrap();
    let t = first.mesh.triangles()[0];
    let q = |k: usize| {
        first.mesh.point(t[0] as usize)[k] / 3.0
            + first.mesh.point(t[1] as usize)[k] / 3.0
            + first.mesh.point(t[2] as usize)[k] / 3.0
    };
    p.regions.push(Region {
        point: [q(0), q(1)],
        attribute: 7.0,
        max_area: 0.01,
    });
    let c = triangulate_pslg(&p, &CdtOptions::default()).unwrap();
    assert!(c.triangle_attribute.contains(&7.0) && c.triangle_max_area.contains(&0.01));
    let failure = |q: &Pslg| {
        triangulate_pslg(q, &CdtOptions::default())
            .unwrap_err()
            .message()
            .to_string()
    };
    let mut bad = p.clone();
    bad.holes.push([50.0, 50.0]);
    assert!(failure(&bad).contains("hole 1"));
    let mut bad = p.clone();
    bad.segments.push([0, 999]);
    assert!(failure(&bad).contains("999"));
    let mut bad = p.clone();
    bad.segments.push([3, 3]);
    assert!(failure(&bad).contains("zero length"));
    let mut bad = p;
    bad.points[2][1] = f64::NAN;
    assert!(failure(&bad).contains("point 2"));
}

/// Segments along one line, their points on a 3.7 lattice (so off it by rounding), overlapping
/// and crossing others there: the crossings of pieces along the line were computed at infinity.
/// Where an end of one segment lies within rounding of another, they meet at that end.
#[test]
fn segments_along_one_line_meet_at_their_ends() {
    let l = |k: f64| 3.7 * k;
    let points: Vec<[f64; 2]> = [
        (0., 1.),
        (1., 2.),
        (2., 2.),
        (0., 3.),
        (2., 1.),
        (4., 6.),
        (5., 6.),
        (5., 3.),
        (2., 3.),
        (5., 6.),
        (3., 5.),
        (4., 5.),
        (3., 6.),
        (5., 0.),
        (4., 3.),
    ]
    .iter()
    .map(|&(x, y)| [l(x), l(y)])
    .collect();
    let p = Pslg {
        points,
        segments: vec![
            [1, 6],
            [1, 8],
            [1, 0],
            [3, 9],
            [1, 11],
            [10, 2],
            [0, 13],
            [6, 0],
            [7, 3],
            [6, 4],
            [5, 12],
            [9, 3],
            [4, 12],
            [1, 14],
            [3, 0],
            [13, 5],
        ],
        ..Default::default()
    };
    let o = CdtOptions {
        convex_hull: true,
        ..Default::default()
    };
    check_cdt(&p, &o, "along one line");
}

/// Points in clusters some 1e-13 across at a square's corners, joined by segments within
/// rounding of one another: each rounded crossing made pieces that crossed again a hair off,
/// without end. Crossings within the coordinates' resolution (2^-40 of the largest) of an end
/// are at that end; the result is a constrained Delaunay triangulation whose every segment is a
/// chain of constrained edges within that resolution of it.
#[test]
fn crossings_within_rounding_of_an_end_end() {
    let points: Vec<[f64; 2]> = vec![
        [7.92457214682023e-14, 1.0000000000000537],
        [8.857046239580513e-14, 1.0000000000000606],
        [5.702902963173033e-14, 4.321832121474286e-14],
        [1.0000000000000748, 1.0000000000000795],
        [1.0000000000000786, 2.1111070792032193e-14],
        [1.000000000000067, 7.35852274957482e-14],
        [4.2005056510659814e-14, 9.042165169168906e-14],
        [7.231813756977757e-14, 5.782294517848353e-14],
        [1.0000000000000298, 1.0000000000000304],
        [1.0000000000000966, 6.847749126549708e-14],
        [1.0000000000000195, 1.0000000000000493],
        [6.9898846255533e-15, 1.0000000000000164],
        [5.367164859151619e-15, 1.0000000000000782],
        [1.000000000000037, 1.000000000000098],
        [7.338165681589431e-14, 2.5249178648820837e-14],
        [1.0000000000000708, 1.0000000000000049],
        [3.8399369690387865e-14, 1.000000000000097],
        [5.037145124748735e-14, 1.000000000000048],
        [1.00000000000005, 8.260891902079835e-14],
        [1.0000000000000255, 1.000000000000056],
        [9.776324085007963e-14, 6.990678433609e-14],
        [4.8615452902858624e-14, 1.0000000000000897],
        [1.00000000000004, 2.0187230580916515e-14],
        [1.000000000000081, 3.539805027491616e-14],
        [1.000000000000065, 8.731923574350201e-14],
        [1.000000000000084, 7.606403839229408e-14],
    ];
    let segments: Vec<[u32; 2]> = [
        [21, 19],
        [6, 17],
        [3, 7],
        [11, 7],
        [21, 24],
        [6, 25],
        [9, 24],
        [8, 11],
        [5, 20],
        [24, 22],
        [22, 15],
        [11, 21],
        [18, 17],
        [16, 24],
        [2, 0],
        [16, 18],
        [17, 12],
        [7, 25],
        [21, 0],
        [16, 8],
        [17, 23],
    ]
    .to_vec();
    let p = Pslg {
        points,
        segments,
        ..Default::default()
    };
    let o = CdtOptions {
        convex_hull: true,
        ..Default::default()
    };
    let (c, _) = constrained_delaunay(&p, &o, "clusters");
    common::assert_segments_are_chains(&p, &c, 2.0);
}

/// A segment from a point within rounding of another segment (0.1 steps are not exact: (0.1,
/// 0.2) lies a hair off (0.2, 0.1)-(0, 0.3)) touches it, and one along it overlaps it; neither
/// crosses it, so they are no error when crossings may not be split.
#[test]
fn segments_touching_within_rounding_do_not_cross() {
    let p = Pslg {
        points: vec![
            [0.4, 0.30000000000000004],
            [0.4, 0.1],
            [0.2, 0.1],
            [0.0, 0.30000000000000004],
            [0.1, 0.2],
            [0.0, 0.2],
            [0.2, 0.30000000000000004],
        ],
        segments: vec![[0, 1], [4, 2], [2, 3], [4, 6]],
        ..Default::default()
    };
    for split_crossing in [true, false] {
        let o = CdtOptions {
            split_crossing,
            convex_hull: true,
            ..Default::default()
        };
        let c = check_cdt(&p, &o, "touching");
        assert_eq!(c.num_steiner, 0);
    }
}
