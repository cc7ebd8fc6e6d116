use umesh::delaunay::verify::check_delaunay;
use umesh::delaunay::{DelaunayOptions, delaunay};

fn lcg(seed: &mut u64) -> f64 {
    *seed = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*seed >> 11) as f64 / (1u64 << 53) as f64
}

fn check(xy: &[f64]) -> umesh::delaunay::Delaunay {
    let d = delaunay(xy, &DelaunayOptions::default()).unwrap();
    let c = check_delaunay(&d.mesh).unwrap();
    assert!(c.is_delaunay(), "{c:?}");
    let t = umesh::topology(&d.mesh);
    let n = xy.len() / 2 - d.num_duplicates;
    assert_eq!(
        umesh::delaunay::edit::hull_of_mesh(&d.mesh).unwrap(),
        d.hull
    );
    if d.mesh.num_triangles() > 0 {
        assert_eq!(d.mesh.num_triangles(), 2 * n - d.hull.len() - 2);
        assert!(t.is_manifold && t.is_consistently_oriented && t.num_boundary_loops == 1);
        assert_eq!(t.num_isolated_vertices, d.num_duplicates);
    }
    d
}

#[test]
fn random_points() {
    let mut s = 1;
    for n in [3, 4, 10, 100, 1000, 20000] {
        let xy: Vec<f64> = (0..2 * n).map(|_| lcg(&mut s)).collect();
        check(&xy);
    }
}

#[test]
fn grid_circle_duplicates_collinear() {
    let grid: Vec<f64> = (0..50)
        .flat_map(|i| (0..40).flat_map(move |j| [i as f64, j as f64]))
        .collect();
    check(&grid);
    let circle: Vec<f64> = (0..500)
        .flat_map(|k| {
            let a = k as f64 * std::f64::consts::TAU / 500.0;
            [a.cos(), a.sin()]
        })
        .collect();
    check(&circle);
    let mut dup = grid.clone();
    dup.extend_from_slice(&grid[..400]);
    let d = check(&dup);
    assert_eq!(d.num_duplicates, 200);
    let line: Vec<f64> = (0..10).flat_map(|i| [i as f64, 2.0 * i as f64]).collect();
    let d = check(&line);
    assert_eq!((d.mesh.num_triangles(), d.hull.len()), (0, 10));
}

fn triangle_set(m: &umesh::TriMesh) -> std::collections::BTreeSet<[u32; 3]> {
    m.triangles()
        .iter()
        .map(|t| {
            // Rotate so the smallest index comes first; orientation is kept.
            let k = (0..3).min_by_key(|&k| t[k]).unwrap();
            [t[k], t[(k + 1) % 3], t[(k + 2) % 3]]
        })
        .collect()
}

#[test]
fn one_by_one_insertion_gives_the_batch_triangulation() {
    let mut s = 7;
    // Random points, then integer grid points (cocircular quadruples everywhere).
    let mut xy: Vec<f64> = (0..400).map(|_| lcg(&mut s)).collect();
    xy.extend((0..12).flat_map(|i| (0..12).flat_map(move |j| [i as f64 / 11.0, j as f64 / 11.0])));
    let n = xy.len() / 2;
    let batch = delaunay(&xy, &DelaunayOptions::default()).unwrap();
    let mut m = delaunay(&xy[..20], &DelaunayOptions::default())
        .unwrap()
        .mesh;
    for i in 10..n {
        match umesh::delaunay::edit::insert(&mut m, [xy[2 * i], xy[2 * i + 1]]).unwrap() {
            umesh::delaunay::edit::Inserted::New(v) => assert_eq!(v as usize, i),
            other => panic!("{other:?}"),
        }
    }
    assert!(check_delaunay(&m).unwrap().is_delaunay());
    assert_eq!(triangle_set(&m), triangle_set(&batch.mesh));
    // A duplicate is reported, not added.
    let e = umesh::delaunay::edit::insert(&mut m, [xy[6], xy[7]]).unwrap();
    assert_eq!(e, umesh::delaunay::edit::Inserted::Existing(3));
    assert_eq!(m.num_vertices(), n);
}

#[test]
fn lawson_flips_any_triangulation_to_delaunay() {
    // A fan triangulation of a convex polygon with interior points is far from Delaunay:
    // triangulate by fan from vertex 0 of a circle, then flip.
    let k = 60;
    let xy: Vec<f64> = (0..k)
        .flat_map(|i| {
            let a = i as f64 * std::f64::consts::TAU / k as f64;
            [3.0 * a.cos(), a.sin()]
        })
        .collect();
    let tris: Vec<[u32; 3]> = (1..k - 1).map(|i| [0, i as u32, i as u32 + 1]).collect();
    let mut m = umesh::TriMesh::new(2, xy.clone(), tris).unwrap();
    assert!(!check_delaunay(&m).unwrap().is_delaunay());
    let flips = umesh::delaunay::edit::make_delaunay(&mut m, |_, _| false).unwrap();
    assert!(flips > 0);
    assert!(check_delaunay(&m).unwrap().is_delaunay());
    assert_eq!(
        umesh::delaunay::edit::make_delaunay(&mut m, |_, _| false).unwrap(),
        0
    );
    assert_eq!(
        triangle_set(&m),
        triangle_set(&delaunay(&xy, &DelaunayOptions::default()).unwrap().mesh)
    );
    // A constrained edge survives.
    let tris: Vec<[u32; 3]> = (1..k - 1).map(|i| [0, i as u32, i as u32 + 1]).collect();
    let mut m = umesh::TriMesh::new(2, xy, tris).unwrap();
    umesh::delaunay::edit::make_delaunay(&mut m, |a, b| (a.min(b), a.max(b)) == (0, 30)).unwrap();
    assert!(
        m.triangles()
            .iter()
            .any(|t| t.contains(&0) && t.contains(&30))
    );
}

#[test]
fn locate_agrees_with_brute_force() {
    let mut s = 3;
    let xy: Vec<f64> = (0..600).map(|_| lcg(&mut s)).collect();
    let m = delaunay(&xy, &DelaunayOptions::default()).unwrap().mesh;
    let p = |v: u32| [xy[2 * v as usize], xy[2 * v as usize + 1]];
    for k in 0..500 {
        let q = [lcg(&mut s) * 1.2 - 0.1, lcg(&mut s) * 1.2 - 0.1];
        let l = umesh::delaunay::edit::locate(&m, q, Some(k % 7)).unwrap();
        let containing: Vec<usize> = m
            .triangles()
            .iter()
            .enumerate()
            .filter(|(_, t)| {
                let o = |a: u32, b: u32| umesh::geom::orient2d(p(a), p(b), q) >= 0.0;
                o(t[0], t[1]) && o(t[1], t[2]) && o(t[2], t[0])
            })
            .map(|(i, _)| i)
            .collect();
        match l.triangle {
            Some(t) => assert!(containing.contains(&(t as usize))),
            None => assert!(containing.is_empty()),
        }
        let b = l.barycentric;
        assert!((b[0] + b[1] + b[2] - 1.0).abs() < 1e-9);
    }
}

#[test]
fn divide_and_conquer_gives_the_same_triangulation() {
    use umesh::delaunay::Algorithm;
    let dc = DelaunayOptions {
        algorithm: Algorithm::DivideAndConquer,
    };
    let inc = DelaunayOptions {
        algorithm: Algorithm::Incremental,
    };
    let mut s = 21;
    let mut sets: Vec<Vec<f64>> = [4usize, 5, 7, 10, 33, 100, 1000, 30000]
        .iter()
        .map(|&n| (0..2 * n).map(|_| lcg(&mut s)).collect())
        .collect();
    // Degenerate: a grid (cocircular everywhere), points on a circle, duplicates, a line with
    // one point off it, and a grid scaled by a non-power of two.
    sets.push(
        (0..30)
            .flat_map(|i| (0..17).flat_map(move |j| [i as f64, j as f64]))
            .collect(),
    );
    sets.push(
        (0..64)
            .flat_map(|k| {
                [[4.0, 0.0], [0.0, 4.0], [-4.0, 0.0], [0.0, -4.0], [3.0, 0.0]][k % 5]
                    .map(|c| c * (1 + k / 5) as f64)
            })
            .collect(),
    );
    sets.push(
        (0..200)
            .flat_map(|k| {
                let a = k as f64 * std::f64::consts::TAU / 200.0;
                [a.cos(), a.sin()]
            })
            .collect(),
    );
    let mut dup: Vec<f64> = (0..20)
        .flat_map(|i| (0..20).flat_map(move |j| [i as f64 * 0.1, j as f64 * 0.1]))
        .collect();
    dup.extend_from_slice(&dup.clone()[..300]);
    sets.push(dup);
    let mut line: Vec<f64> = (0..40).flat_map(|i| [i as f64, 0.0]).collect();
    line.extend_from_slice(&[7.5, 1.0]);
    sets.push(line);
    for xy in &sets {
        let a = delaunay(xy, &inc).unwrap();
        let b = delaunay(xy, &dc).unwrap();
        assert!(
            check_delaunay(&b.mesh).unwrap().is_delaunay(),
            "{} points",
            xy.len() / 2
        );
        assert_eq!(
            triangle_set(&a.mesh),
            triangle_set(&b.mesh),
            "{} points",
            xy.len() / 2
        );
        assert_eq!(a.hull.len(), b.hull.len());
        assert_eq!(a.duplicate_of, b.duplicate_of);
    }
}
