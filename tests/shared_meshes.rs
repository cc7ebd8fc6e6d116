//! The topology of every shared mesh equals the counts in `../shared/data/meshes/README.md`,
//! which were computed by an independent tool; and every shared mesh survives a round trip
//! through each format exactly.

use std::path::{Path, PathBuf};
use umesh::io::Format;

fn data_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/data/meshes")
}

/// One row of the README table.
struct Row {
    file: String,
    vertices: usize,
    unreferenced: usize,
    triangles: usize,
    closed: bool,
    manifold: bool,
    consistent: bool,
    components: usize,
    loops: usize,
    chi: i64,
    genus: Option<u64>,
    nonmanifold: (usize, usize),
}

fn yes(s: &str) -> bool {
    match s {
        "yes" => true,
        "no" => false,
        _ => panic!("expected yes or no, found {s:?}"),
    }
}

fn rows() -> Vec<Row> {
    let text =
        std::fs::read_to_string(data_dir().join("README.md")).expect("the shared meshes README");
    let mut rows = Vec::new();
    for line in text
        .lines()
        .filter(|l| l.starts_with("| ") && l.contains(".obj"))
    {
        let c: Vec<&str> = line.trim_matches('|').split('|').map(str::trim).collect();
        let (v, unref) = c[1].split_once(' ').expect("vertices (unreferenced)");
        let (e, vv) = c[11].split_once('/').expect("E/V");
        rows.push(Row {
            file: c[0].to_string(),
            vertices: v.parse().unwrap(),
            unreferenced: unref
                .trim_matches(|ch| ch == '(' || ch == ')')
                .parse()
                .unwrap(),
            triangles: c[3].parse().unwrap(),
            closed: yes(c[4]),
            manifold: yes(c[5]),
            consistent: yes(c[6]),
            components: c[7].parse().unwrap(),
            loops: c[8].parse().unwrap(),
            chi: c[9].parse().unwrap(),
            genus: if c[10] == "n/a" {
                None
            } else {
                Some(c[10].parse().unwrap())
            },
            nonmanifold: (e.parse().unwrap(), vv.parse().unwrap()),
        });
    }
    rows
}

#[test]
fn topology_matches_the_readme() {
    let rows = rows();
    assert_eq!(rows.len(), 9, "the README lists nine meshes");
    for r in rows {
        let m = umesh::io::read(data_dir().join(&r.file)).unwrap();
        let t = umesh::topology(&m);
        let got = (
            t.num_vertices,
            t.num_isolated_vertices,
            t.num_triangles,
            t.is_closed,
            t.is_manifold,
            t.is_consistently_oriented,
            t.num_components,
            t.num_boundary_loops,
            t.euler_characteristic,
            t.genus,
            (t.num_nonmanifold_edges, t.num_nonmanifold_vertices),
        );
        let want = (
            r.vertices,
            r.unreferenced,
            r.triangles,
            r.closed,
            r.manifold,
            r.consistent,
            r.components,
            r.loops,
            r.chi,
            r.genus,
            r.nonmanifold,
        );
        assert_eq!(got, want, "{}", r.file);
        // Every shared mesh is orientable, and an edge count follows from Euler's formula.
        assert!(t.is_orientable, "{}", r.file);
        let referenced = (t.num_vertices - t.num_isolated_vertices) as i64;
        assert_eq!(
            referenced - t.num_edges as i64 + t.num_triangles as i64,
            r.chi
        );
    }
}

#[test]
fn every_shared_mesh_round_trips_through_every_format() {
    let dir = std::env::temp_dir().join(format!("umesh-roundtrip-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for entry in std::fs::read_dir(data_dir()).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "obj") {
            continue;
        }
        let m = umesh::io::read(&path).unwrap();
        for f in Format::ALL {
            let out = dir
                .join(path.file_stem().unwrap())
                .with_extension(f.extension());
            umesh::io::write(&m, &out).unwrap();
            let back = umesh::io::read(&out).unwrap();
            assert_eq!(back, m, "{} through {f:?}", path.display());
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn quads_are_split_without_new_non_manifold_edges() {
    // suzanne is mostly quads; a naive fan split of them makes a non-manifold edge.
    let m = umesh::io::read(data_dir().join("suzanne.obj")).unwrap();
    let t = umesh::topology(&m);
    assert_eq!((t.num_nonmanifold_edges, t.euler_characteristic), (0, 2));
    assert_eq!(m.num_vertices(), 507, "no centroid vertex was needed");
}
