//! Times one Rust triangulator on one point file: `delaunay_rs TOOL FILE REPS`, TOOL one of
//! umesh, umesh-dc (divide and conquer), spade, delaunator. Prints `TOOL SET SECONDS PEAK_MIB TRIANGLES`: the median
//! in-process time from coordinates to index triples, and the process's peak memory.
use spade::Triangulation;

fn run(tool: &str, xy: &[f64]) -> usize {
    match tool {
        "umesh" => umesh::delaunay::delaunay(xy, &Default::default())
            .unwrap()
            .mesh
            .num_triangles(),
        "umesh-dc" => {
            let o = umesh::delaunay::DelaunayOptions {
                algorithm: umesh::delaunay::Algorithm::DivideAndConquer,
            };
            umesh::delaunay::delaunay(xy, &o)
                .unwrap()
                .mesh
                .num_triangles()
        }
        "spade" => {
            let pts: Vec<spade::Point2<f64>> = xy
                .chunks_exact(2)
                .map(|c| spade::Point2::new(c[0], c[1]))
                .collect();
            let t = spade::DelaunayTriangulation::<spade::Point2<f64>>::bulk_load(pts).unwrap();
            let tris: Vec<[usize; 3]> = t
                .inner_faces()
                .map(|f| f.vertices().map(|v| v.index()))
                .collect();
            tris.len()
        }
        "delaunator" => {
            let pts: Vec<delaunator::Point> = xy
                .chunks_exact(2)
                .map(|c| delaunator::Point { x: c[0], y: c[1] })
                .collect();
            delaunator::triangulate(&pts).triangles.len() / 3
        }
        _ => panic!("unknown tool {tool}"),
    }
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let (tool, file, reps) = (
        &a[1],
        std::path::Path::new(&a[2]),
        a[3].parse::<usize>().unwrap(),
    );
    let xy = umesh_bench::points::read(file).unwrap();
    let mut times = Vec::new();
    let mut tris = 0;
    for _ in 0..reps {
        let t = std::time::Instant::now();
        tris = run(tool, &xy);
        times.push(t.elapsed().as_secs_f64());
    }
    let set = file.file_stem().unwrap().to_string_lossy();
    println!(
        "{tool} {set} {:.4} {:.1} {tris}",
        umesh_bench::points::median(times),
        umesh_bench::points::peak_rss_mib()
    );
}
