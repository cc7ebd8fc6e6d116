//! The ordering and partitioning benchmark's umesh side.
//!
//! `graph_rs gen DIR DATA`: writes the benchmark graphs (2D quality meshes of 1e5 and 1e6
//! triangles and shared surface meshes; vertex and dual graphs; generator and shuffled
//! numbering) to DIR, reading the surfaces from DATA (`../shared/data/meshes`).
//! `graph_rs order FILE METHOD REPS`: prints `umesh-METHOD GRAPH bandwidth profile seconds`.
//! `graph_rs part FILE K METHOD REPS`: prints `umesh-METHOD GRAPH K cut volume imbalance seconds
//! rounds max_degree` (the communication rounds of the partition and their lower bound Δ).
//! Times are medians of REPS in-process runs.
use umesh::graph::{
    Graph, MeshGraph, Ordering, PartitionMethod, PartitionOptions, order, ordering_metrics,
    partition_graph, partition_metrics,
};
use umesh_bench::graphs::{BenchGraph, quality_mesh, read, shuffled, write};
use umesh_bench::points::median;

fn of_mesh(m: &umesh::TriMesh, kind: MeshGraph) -> BenchGraph {
    let coords = match kind {
        MeshGraph::Vertex => m.coords().to_vec(),
        MeshGraph::Dual => umesh::graph::partition::centroids(m),
    };
    BenchGraph {
        graph: Graph::of_mesh(m, kind),
        coords,
        dim: m.dim(),
    }
}

fn generate(dir: &str, data: &str) {
    std::fs::create_dir_all(dir).unwrap();
    let mut meshes: Vec<(String, umesh::TriMesh)> = vec![
        ("plate-1e5".into(), quality_mesh(100_000)),
        ("plate-1e6".into(), quality_mesh(1_000_000)),
    ];
    for s in ["stanford-bunny", "rocker-arm", "fandisk", "cheburashka"] {
        meshes.push((
            s.into(),
            umesh::io::read(format!("{data}/{s}.obj")).unwrap(),
        ));
    }
    for (name, m) in &meshes {
        for (kind, tag) in [(MeshGraph::Dual, "dual"), (MeshGraph::Vertex, "vertex")] {
            let g = of_mesh(m, kind);
            write(std::path::Path::new(&format!("{dir}/{name}-{tag}.g")), &g);
            write(
                std::path::Path::new(&format!("{dir}/{name}-{tag}-shuffled.g")),
                &shuffled(&g, 7),
            );
        }
        eprintln!("{name}: {} triangles", m.num_triangles());
    }
}

fn stem(file: &str) -> String {
    std::path::Path::new(file)
        .file_stem()
        .unwrap()
        .to_string_lossy()
        .into_owned()
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    match a[1].as_str() {
        "gen" => generate(&a[2], &a[3]),
        "order" => {
            let g = read(&a[2]);
            let method = match a[3].as_str() {
                "rcm" => Ordering::ReverseCuthillMcKee,
                "cm" => Ordering::CuthillMcKee,
                "rosen" => Ordering::Rosen,
                "sloan" => Ordering::Sloan,
                "hilbert" => Ordering::Hilbert,
                m => panic!("unknown method {m}"),
            };
            let reps: usize = a[4].parse().unwrap();
            let mut times = Vec::new();
            let mut perm = Vec::new();
            for _ in 0..reps {
                let t = std::time::Instant::now();
                perm = order(&g.graph, method, Some((&g.coords, g.dim))).unwrap();
                times.push(t.elapsed().as_secs_f64());
            }
            let m = ordering_metrics(&g.graph, Some(&perm), 0);
            println!(
                "umesh-{} {} {} {} {:.4}",
                a[3],
                stem(&a[2]),
                m.bandwidth,
                m.profile,
                median(times)
            );
        }
        "part" => {
            let g = read(&a[2]);
            let k: usize = a[3].parse().unwrap();
            let method = match a[4].as_str() {
                "multilevel" => PartitionMethod::Multilevel,
                "rcb" => PartitionMethod::CoordinateBisection,
                "inertial" => PartitionMethod::InertialBisection,
                "levelset" => PartitionMethod::LevelSet,
                "spectral" => PartitionMethod::Spectral,
                m => panic!("unknown method {m}"),
            };
            let reps: usize = a[5].parse().unwrap();
            let o = PartitionOptions {
                method,
                ..Default::default()
            };
            let mut times = Vec::new();
            let mut part = Vec::new();
            for _ in 0..reps {
                let t = std::time::Instant::now();
                part = partition_graph(&g.graph, k, &o, Some((&g.coords, g.dim))).unwrap();
                times.push(t.elapsed().as_secs_f64());
            }
            let m = partition_metrics(&g.graph, k, &part).unwrap();
            let s = umesh::graph::schedule(&g.graph, k, &part).unwrap();
            println!(
                "umesh-{} {} {k} {} {} {:.4} {:.4} {} {}",
                a[4],
                stem(&a[2]),
                m.edge_cut,
                m.communication_volume,
                m.imbalance,
                median(times),
                s.rounds.len(),
                s.max_degree
            );
        }
        c => panic!("unknown command {c}"),
    }
}
