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
