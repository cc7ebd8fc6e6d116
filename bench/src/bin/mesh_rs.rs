//! umesh's side of the meshing benchmark: `mesh_rs MODE FILE.poly REPS` with MODE one of
//! `cdt`, `q30`, `q33`, `q34`, `aDEG` (any angle), `f30` (30 degrees with frontal placement),
//! `graded` (30 degrees and the sizing of Triangle's built-in `-u` test). Prints `umesh MODE SET seconds peak_MiB triangles min_angle mean_min_angle`: the
//! median in-process time from the graph in memory to the mesh, over REPS runs.
use umesh::refine::cdt::{CdtOptions, triangulate_pslg};
use umesh::refine::quality::{QualityOptions, refine_pslg_sized};
use umesh_bench::points::{median, peak_rss_mib};

/// Triangle's built-in `-u` test asks for a longest squared edge of at most
/// 0.05 (x^2 + y^2) + 0.02; as an edge length wanted, the same expression under a root.
fn graded_size(p: [f64; 2]) -> f64 {
    (0.05 * (p[0] * p[0] + p[1] * p[1]) + 0.02).sqrt()
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let [_, mode, path, reps] = &args[..] else {
        panic!("usage: mesh_rs MODE FILE.poly REPS");
    };
    let reps: usize = reps.parse().unwrap();
    let pslg = umesh::io::poly::read_poly(path).unwrap();
    let (angle, sized) = match mode.as_str() {
        "cdt" => (0.0, false),
        "q30" => (30.0, false),
        "q33" => (33.0, false),
        "q34" => (34.0, false),
        m if m.starts_with('a') => (m[1..].parse().unwrap(), false),
        "graded" => (30.0, true),
        "f30" => (30.0, false),
        _ => panic!("unknown mode {mode}"),
    };
    let q = QualityOptions {
        min_angle_deg: angle,
        frontal: mode == "f30",
        ..Default::default()
    };
    let mut times = Vec::new();
    let mut mesh = None;
    for _ in 0..reps {
        let t0 = std::time::Instant::now();
        let m = if mode == "cdt" {
            triangulate_pslg(&pslg, &CdtOptions::default())
                .unwrap()
                .mesh
        } else {
            let size: Option<&dyn Fn([f64; 2]) -> f64> =
                if sized { Some(&graded_size) } else { None };
            refine_pslg_sized(&pslg, &CdtOptions::default(), &q, size)
                .unwrap()
                .cdt
                .mesh
        };
        times.push(t0.elapsed().as_secs_f64());
        mesh = Some(m);
    }
    let m = mesh.unwrap();
    let (q, _) = umesh::mesh::quality::quality(&m, false);
    let (lo, mean) = (q.min_angle, q.mean_min_angle);
    let set = std::path::Path::new(path)
        .file_stem()
        .unwrap()
        .to_string_lossy()
        .into_owned();
    println!(
        "umesh {mode} {set} {:.4} {:.1} {} {lo:.3} {mean:.3}",
        median(times),
        peak_rss_mib(),
        m.num_triangles()
    );
}
