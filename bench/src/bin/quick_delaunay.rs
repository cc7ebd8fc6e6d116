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
    }
}
