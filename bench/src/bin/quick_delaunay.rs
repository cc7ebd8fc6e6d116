use spade::Triangulation;
fn main() {
    let n: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(1_000_000);
    let mut s = 12345u64;
    let mut r = || {
        s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let xy: Vec<f64> = (0..2 * n).map(|_| r()).collect();
    for _ in 0..3 {
        let t = std::time::Instant::now();
        let d = umesh::delaunay::delaunay(&xy, &Default::default()).unwrap();
        println!("umesh {:.3} s, {} triangles", t.elapsed().as_secs_f64(), d.mesh.num_triangles());
        let t = std::time::Instant::now();
        let pts: Vec<spade::Point2<f64>> = xy.chunks_exact(2).map(|c| spade::Point2::new(c[0], c[1])).collect();
        let sp = spade::DelaunayTriangulation::<spade::Point2<f64>>::bulk_load(pts).unwrap();
        let tris: Vec<[usize; 3]> = sp.inner_faces().map(|f| f.vertices().map(|v| v.index())).collect();
        println!("spade {:.3} s, {} triangles", t.elapsed().as_secs_f64(), tris.len());
        let t = std::time::Instant::now();
        let pts: Vec<delaunator::Point> = xy.chunks_exact(2).map(|c| delaunator::Point { x: c[0], y: c[1] }).collect();
        let dl = delaunator::triangulate(&pts);
        println!("delaunator {:.3} s, {} triangles", t.elapsed().as_secs_f64(), dl.triangles.len() / 3);
    }
}
