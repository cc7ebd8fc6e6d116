//! Surface I/O and connectivity benchmark, umesh side (bench/run_surface.sh runs it).
//!
//! `surface_rs soup MESH OUT.stl`: writes MESH as a binary STL soup (every triangle its own
//! three vertices).
//! `surface_rs TASK FILE REPS`: runs TASK REPS times and prints `seconds peak_mib triangles`
//! (the median time; the peak resident memory of this process, which ran nothing else):
//!   read-build  read an OBJ file and build the half-edge connectivity
//!   arrays      build a mesh and its connectivity from coordinate and index arrays (the
//!               arrays are read from the OBJ first, outside the timing)
//!   weld        read a binary STL soup, weld it (equal positions) and build the connectivity
use std::time::Instant;
use umesh::TriMesh;
use umesh::mesh::connectivity::Connectivity;

fn peak_mib() -> f64 {
    let s = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    s.lines()
        .find_map(|l| l.strip_prefix("VmHWM:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<f64>().ok())
        .map_or(-1.0, |k| k / 1024.0)
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    if a.len() < 4 {
        eprintln!("usage: surface_rs soup MESH OUT | surface_rs read-build|arrays|weld FILE REPS");
        std::process::exit(2);
    }
    if a[1] == "soup" {
        let m = umesh::io::read(&a[2]).unwrap();
        let mut coords = Vec::with_capacity(9 * m.num_triangles());
        for t in m.triangles() {
            for &v in t {
                coords.extend_from_slice(&m.point3(v as usize));
            }
        }
        let tris = (0..m.num_triangles() as u32)
            .map(|t| [3 * t, 3 * t + 1, 3 * t + 2])
            .collect();
        let soup = TriMesh::new(3, coords, tris).unwrap();
        umesh::io::write_format(&soup, &a[3], umesh::io::Format::StlBinary).unwrap();
        return;
    }
    let reps: usize = a[3].parse().unwrap();
    let mut times = Vec::new();
    let mut nt = 0;
    let arrays = (a[1] == "arrays").then(|| umesh::io::read(&a[2]).unwrap().into_parts());
    for _ in 0..reps {
        let start = Instant::now();
        match a[1].as_str() {
            "read-build" => {
                let m = umesh::io::read(&a[2]).unwrap();
                nt = m.num_triangles();
                let c = Connectivity::new(&m).unwrap();
                times.push(start.elapsed().as_secs_f64());
                std::hint::black_box(&c);
            }
            "arrays" => {
                let (dim, coords, tris) = arrays.clone().unwrap();
                let start2 = Instant::now();
                let m = TriMesh::new(dim, coords, tris).unwrap();
                nt = m.num_triangles();
                let c = Connectivity::new(&m).unwrap();
                times.push(start2.elapsed().as_secs_f64());
                std::hint::black_box(&c);
            }
            "weld" => {
                let m = umesh::io::read_format(&a[2], umesh::io::Format::StlBinary).unwrap();
                nt = m.num_triangles();
                let c = Connectivity::new(&m).unwrap();
                times.push(start.elapsed().as_secs_f64());
                std::hint::black_box(&c);
            }
            t => panic!("unknown task {t}"),
        }
    }
    println!(
        "{} {:.1} {nt}",
        umesh_bench::points::median(times),
        peak_mib()
    );
}
