//! The remeshing benchmark's Rust side.
//!
//! `remesh_rs run MESH LENGTH ITERATIONS FEATURE_DEG REPS OUT`: remeshes MESH (OBJ) with
//! `umesh::optimize::remesh` towards edges of LENGTH in ITERATIONS rounds, the edges sharper
//! than FEATURE_DEG kept (0: none), REPS runs; prints the median in-process time in seconds and
//! writes the result to OUT.
//! `remesh_rs length MESH`: prints MESH's mean edge length.
//! `remesh_rs measure TOOL MESH RESULT LENGTH SECONDS`: prints `TOOL MESH TRIANGLES SECONDS
//! HAUSDORFF% RMS% MIN_ANGLE UNDER5 UNDER10 UNDER20 MEAN_MIN_ANGLE LENGTH_RATIO LENGTH_CV
//! VALENCE6 TOPOLOGY`: the errors sampled both ways relative to the input's bounding-box
//! diagonal, the smallest angle and the triangles whose smallest angle is under 5, 10 and 20
//! degrees, the mean of the triangles' smallest angles, the mean edge length over LENGTH and the
//! lengths' coefficient of variation, the share of interior vertices of valence 6, and whether
//! genus, boundary loops and components are kept. Every tool's result is measured by this one
//! program.
use umesh::TriMesh;
use umesh::geom::vec3::{dot, min_angle, sub};
use umesh::graph::{Graph, MeshGraph};
use umesh_bench::points::median;
use umesh_bench::surface::{Surface, compare, topology_kept};

const USAGE: &str = "usage: remesh_rs run MESH LENGTH ITERATIONS FEATURE_DEG REPS OUT \
    | remesh_rs length MESH | remesh_rs measure TOOL MESH RESULT LENGTH SECONDS";

/// Each edge's length, once per edge (from its lower end).
fn edge_lengths(m: &TriMesh) -> Vec<f64> {
    let g = Graph::of_mesh(m, MeshGraph::Vertex);
    (0..g.num_vertices())
        .flat_map(|v| {
            g.neighbours(v)
                .iter()
                .filter(move |&&u| u as usize > v)
                .map(move |&u| {
                    let d = sub(m.point3(v), m.point3(u as usize));
                    dot(d, d).sqrt()
                })
        })
        .collect()
}

fn mean(x: &[f64]) -> f64 {
    x.iter().sum::<f64>() / x.len() as f64
}

fn arg<T: std::str::FromStr>(s: &str, what: &str) -> T {
    s.parse().unwrap_or_else(|_| {
        eprintln!("{what} is {s:?}, not a number\n{USAGE}");
        std::process::exit(2);
    })
}

fn main() {
    let a = umesh_bench::cli::command_args(USAGE, &[("run", 8), ("length", 3), ("measure", 7)]);
    match a[1].as_str() {
        "run" => {
            let m = umesh::io::read(&a[2]).unwrap();
            let (len, iterations, feature, reps): (f64, usize, f64, usize) = (
                arg(&a[3], "LENGTH"),
                arg(&a[4], "ITERATIONS"),
                arg(&a[5], "FEATURE_DEG"),
                arg(&a[6], "REPS"),
            );
            let mut times = Vec::new();
            let mut out = None;
            for _ in 0..reps {
                let t = std::time::Instant::now();
                out = Some(umesh::optimize::remesh(&m, len, iterations, feature).unwrap());
                times.push(t.elapsed().as_secs_f64());
            }
            umesh::io::write(&out.unwrap(), &a[7]).unwrap();
            println!("{:.6}", median(times));
        }
        "length" => println!(
            "{:.9e}",
            mean(&edge_lengths(&umesh::io::read(&a[2]).unwrap()))
        ),
        "measure" => {
            let input = umesh::io::read(&a[3]).unwrap();
            let result = umesh::io::read(&a[4]).unwrap();
            let target: f64 = arg(&a[5], "LENGTH");
            let seconds: f64 = arg(&a[6], "SECONDS");
            let c = compare(&Surface::new(&input), &Surface::new(&result));
            let angles: Vec<f64> = result
                .triangles()
                .iter()
                .map(|t| min_angle(t.map(|v| result.point3(v as usize))).to_degrees())
                .collect();
            let under = |b: f64| angles.iter().filter(|&&x| x < b).count();
            let lengths = edge_lengths(&result);
            let mean_length = mean(&lengths);
            let var = lengths
                .iter()
                .map(|l| (l - mean_length) * (l - mean_length))
                .sum::<f64>()
                / lengths.len() as f64;
            // Valence by edges, interior vertices only (a boundary vertex's ideal is 4).
            let g = Graph::of_mesh(&result, MeshGraph::Vertex);
            let boundary = umesh::mesh::boundary_vertices(&result);
            let interior: Vec<usize> = (0..result.num_vertices())
                .filter(|&v| !boundary[v] && g.degree(v) > 0)
                .map(|v| g.degree(v))
                .collect();
            let six = interior.iter().filter(|&&k| k == 6).count() as f64 / interior.len() as f64;
            let kept = topology_kept(&input, &result);
            let name = std::path::Path::new(&a[3])
                .file_stem()
                .unwrap()
                .to_string_lossy()
                .into_owned();
            println!(
                "{} {name} {} {seconds:.6} {:.4} {:.5} {:.2} {} {} {} {:.2} {:.3} {:.3} {:.3} {}",
                a[2],
                result.num_triangles(),
                100.0 * c.hausdorff,
                100.0 * c.rms,
                angles.iter().cloned().fold(f64::INFINITY, f64::min),
                under(5.0),
                under(10.0),
                under(20.0),
                mean(&angles),
                mean_length / target,
                var.sqrt() / mean_length,
                six,
                if kept { "kept" } else { "changed" }
            );
        }
        _ => unreachable!(),
    }
}
