//! Times umesh's farthest-point Delaunay triangulation on one point file
//! (`farthest_rs fdt FILE REPS`, prints `umesh SET SECONDS PEAK_MIB TRIANGLES`) or the sharpest
//! angle of an n-gon on an ellipse (`farthest_rs sharpest N REPS`).
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let reps = a[3].parse::<usize>().unwrap();
    let mut times = Vec::new();
    match a[1].as_str() {
        "fdt" => {
            let file = std::path::Path::new(&a[2]);
            let xy = umesh_bench::points::read(file).unwrap();
            let mut tris = 0;
            for _ in 0..reps {
                let t = std::time::Instant::now();
                tris = umesh::delaunay::farthest::farthest_delaunay(&xy)
                    .unwrap()
                    .mesh
                    .num_triangles();
                times.push(t.elapsed().as_secs_f64());
            }
            let set = file.file_stem().unwrap().to_string_lossy();
            println!(
                "umesh {set} {:.4} {:.1} {tris}",
                umesh_bench::points::median(times),
                umesh_bench::points::peak_rss_mib()
            );
        }
        "sharpest" => {
            let n: usize = a[2].parse().unwrap();
            let xy = umesh_bench::points::ellipse_polygon(n);
            let mut angle = 0.0;
            for _ in 0..reps {
                let t = std::time::Instant::now();
                angle = umesh::delaunay::farthest::sharpest_angle(&xy).unwrap().3;
                times.push(t.elapsed().as_secs_f64());
            }
            println!(
                "sharpest {} {:.4} {angle:.6e}",
                xy.len() / 2,
                umesh_bench::points::median(times)
            );
        }
        _ => panic!("unknown mode"),
    }
}
