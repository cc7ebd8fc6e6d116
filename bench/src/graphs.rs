//! The graphs of the ordering and partitioning benchmarks, and their file format.
//!
//! A graph file is little-endian: u64 n, u64 nnz, n + 1 u32 offsets, nnz u32 neighbours (every
//! edge both ways), then n * 2 f64 coordinates (vertex positions or triangle centroids, x y;
//! 3D inputs are projected on x y, which the coordinate anchors only use as a hint).

use std::io::{Read, Write};
use umesh::graph::Graph;

/// A benchmark graph with the coordinates of its vertices.
pub struct BenchGraph {
    pub graph: Graph,
    pub coords: Vec<f64>,
    pub dim: usize,
}

pub fn write(path: &std::path::Path, g: &BenchGraph) {
    let mut f = std::io::BufWriter::new(std::fs::File::create(path).expect("create graph file"));
    f.write_all(&(g.graph.num_vertices() as u64).to_le_bytes())
        .unwrap();
    f.write_all(&(g.graph.adjncy().len() as u64).to_le_bytes())
        .unwrap();
    for &x in g.graph.xadj() {
        f.write_all(&x.to_le_bytes()).unwrap();
    }
    for &x in g.graph.adjncy() {
        f.write_all(&x.to_le_bytes()).unwrap();
    }
    for c in g.coords.chunks_exact(g.dim) {
        f.write_all(&c[0].to_le_bytes()).unwrap();
        f.write_all(&c[1].to_le_bytes()).unwrap();
    }
}

pub fn read(path: &str) -> BenchGraph {
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .expect("open graph file")
        .read_to_end(&mut bytes)
        .unwrap();
    let u64_at = |i: usize| u64::from_le_bytes(bytes[i..i + 8].try_into().unwrap()) as usize;
    let (n, nnz) = (u64_at(0), u64_at(8));
    let u32s = |start: usize, count: usize| -> Vec<u32> {
        bytes[start..start + 4 * count]
            .chunks_exact(4)
            .map(|c| u32::from_le_bytes(c.try_into().unwrap()))
            .collect()
    };
    let xadj = u32s(16, n + 1);
    let adj = u32s(16 + 4 * (n + 1), nnz);
    let at = 16 + 4 * (n + 1 + nnz);
    let coords = bytes[at..at + 16 * n]
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
        .collect();
    BenchGraph {
        graph: Graph::new(xadj, adj, None, None).expect("a valid graph file"),
        coords,
        dim: 2,
    }
}

/// A 30-degree quality mesh of the demo plate with about `target` triangles.
pub fn quality_mesh(target: usize) -> umesh::TriMesh {
    use umesh::refine::cdt::CdtOptions;
    use umesh::refine::quality::{QualityOptions, refine_pslg};
    let pslg = umesh::refine::demo::plate_with_holes();
    let run = |area: f64| {
        let q = QualityOptions {
            min_angle_deg: 30.0,
            max_area: area,
            max_steiner: None,
            ..Default::default()
        };
        refine_pslg(&pslg, &CdtOptions::default(), &q)
            .expect("the demo domain meshes")
            .cdt
            .mesh
    };
    // Triangle count scales about as 1 / area: two corrections of a trial area.
    let mut area = 0.01;
    for _ in 0..2 {
        area *= run(area).num_triangles() as f64 / target as f64;
    }
    run(area)
}

/// `g` numbered by a fixed random permutation.
pub fn shuffled(g: &BenchGraph, seed: u64) -> BenchGraph {
    let n = g.graph.num_vertices();
    let mut perm: Vec<u32> = (0..n as u32).collect();
    let mut s = seed;
    for i in (1..n).rev() {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let j = ((s >> 33) % (i as u64 + 1)) as usize;
        perm.swap(i, j);
    }
    let coords = perm
        .iter()
        .flat_map(|&o| g.coords[o as usize * g.dim..o as usize * g.dim + g.dim].to_vec())
        .collect();
    BenchGraph {
        graph: g.graph.permuted(&perm),
        coords,
        dim: g.dim,
    }
}
