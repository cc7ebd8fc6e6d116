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
use umesh_bench::points::median;
use umesh_bench::surface::{Surface, compare};

const USAGE: &str = "usage: remesh_rs run MESH LENGTH ITERATIONS FEATURE_DEG REPS OUT \
    | remesh_rs length MESH | remesh_rs measure TOOL MESH RESULT LENGTH SECONDS";

/// Each edge once, by its ends in order.
fn edges(m: &TriMesh) -> Vec<(u32, u32)> {
    let mut e: Vec<(u32, u32)> = m
        .triangles()
        .iter()
        .flat_map(|t| (0..3).map(move |i| (t[i].min(t[(i + 1) % 3]), t[i].max(t[(i + 1) % 3]))))
        .collect();
    e.sort_unstable();
    e.dedup();
    e
}

fn length(m: &TriMesh, (a, b): (u32, u32)) -> f64 {
    let d = sub(m.point3(a as usize), m.point3(b as usize));
    dot(d, d).sqrt()
}

fn mean_edge_length(m: &TriMesh) -> f64 {
    let e = edges(m);
    e.iter().map(|&x| length(m, x)).sum::<f64>() / e.len() as f64
}

fn arg<T: std::str::FromStr>(s: &str, what: &str) -> T {
    s.parse().unwrap_or_else(|_| {
        eprintln!("{what} is {s:?}, not a number\n{USAGE}");
        std::process::exit(2);
    })
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let wanted = match a.get(1).map(String::as_str) {
        Some("run") => 8,
        Some("length") => 3,
        Some("measure") => 7,
        _ => usize::MAX,
    };
    if a.len() != wanted {
        eprintln!("{USAGE}");
        std::process::exit(2);
    }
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
        "length" => println!("{:.9e}", mean_edge_length(&umesh::io::read(&a[2]).unwrap())),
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
            let lengths: Vec<f64> = edges(&result).iter().map(|&e| length(&result, e)).collect();
            let mean = lengths.iter().sum::<f64>() / lengths.len() as f64;
            let var =
                lengths.iter().map(|l| (l - mean) * (l - mean)).sum::<f64>() / lengths.len() as f64;
            // Valence by edges, interior vertices only (a boundary vertex's ideal is 4).
            let nv = result.num_vertices();
            let mut valence = vec![0u32; nv];
            let mut boundary = vec![false; nv];
            let mut uses = std::collections::HashMap::new();
            for t in result.triangles() {
                for i in 0..3 {
                    let (p, q) = (t[i].min(t[(i + 1) % 3]), t[i].max(t[(i + 1) % 3]));
                    *uses.entry((p, q)).or_insert(0u32) += 1;
                }
            }
            for (&(p, q), &n) in &uses {
                valence[p as usize] += 1;
                valence[q as usize] += 1;
                if n == 1 {
                    boundary[p as usize] = true;
                    boundary[q as usize] = true;
                }
            }
            let interior: Vec<u32> = (0..nv)
                .filter(|&v| !boundary[v] && valence[v] > 0)
                .map(|v| valence[v])
                .collect();
            let six = interior.iter().filter(|&&k| k == 6).count() as f64 / interior.len() as f64;
            let (t0, t1) = (umesh::topology(&input), umesh::topology(&result));
            let kept = t0.genus == t1.genus
                && t0.num_boundary_loops == t1.num_boundary_loops
                && t0.num_components == t1.num_components
                && t1.num_nonmanifold_edges <= t0.num_nonmanifold_edges;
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
                angles.iter().sum::<f64>() / angles.len() as f64,
                mean / target,
                var.sqrt() / mean,
                six,
                if kept { "kept" } else { "changed" }
            );
        }
        _ => unreachable!(),
    }
}
