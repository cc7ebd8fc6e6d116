//! Times umesh's Voronoi diagram (unclipped: vertices, edges with rays, cells) on one point
//! file: `voronoi_rs FILE REPS`; prints `umesh SET SECONDS PEAK_MIB VERTICES`.
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let (file, reps) = (std::path::Path::new(&a[1]), a[2].parse::<usize>().unwrap());
    let xy = umesh_bench::points::read(file).unwrap();
    let mut times = Vec::new();
    let mut nv = 0;
    for _ in 0..reps {
        let t = std::time::Instant::now();
        let v =
            umesh::delaunay::voronoi::voronoi(&xy, &umesh::delaunay::voronoi::Clip::None).unwrap();
        nv = v.vertices.len();
        times.push(t.elapsed().as_secs_f64());
    }
    let set = file.file_stem().unwrap().to_string_lossy();
    println!(
        "umesh {set} {:.4} {:.1} {nv}",
        umesh_bench::points::median(times),
        umesh_bench::points::peak_rss_mib()
    );
}
