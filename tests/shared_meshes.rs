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
        // Markers on every triangle and a few edges, for the formats that keep them.
        let labels = umesh::io::Labels {
            triangle_markers: (0..m.num_triangles()).map(|t| (t % 3) as i32 + 1).collect(),
            edges: m.triangles().iter().take(5).map(|t| [t[0], t[1]]).collect(),
            edge_markers: (0..5.min(m.num_triangles()) as i32).collect(),
            vertex_markers: Vec::new(),
        };
        for f in Format::ALL {
            // Planar-only, read-only and write-only formats are covered by their own tests.
            if !f.can_write() || !f.can_read() || f == Format::Triangle {
                continue;
            }
            if f == Format::Cgns && cfg!(not(feature = "cgns")) {
                continue;
            }
            let out = dir
                .join(format!(
                    "{}-{}",
                    path.file_stem().unwrap().to_str().unwrap(),
                    f.name()
                ))
                .with_extension(f.extension());
            umesh::io::write_file(&m, &labels, &out, f).unwrap();
            let back = umesh::io::read_file_format(&out, f).unwrap();
            if f == Format::Cgns {
                // CGNS groups triangles and edges by marker: compare them as sets.
                let key = |tris: &[[u32; 3]], mk: &[i32]| {
                    let mut v: Vec<([u32; 3], i32)> =
                        tris.iter().copied().zip(mk.iter().copied()).collect();
                    v.sort_unstable();
                    v
                };
                assert!(
                    key(back.mesh.triangles(), &back.labels.triangle_markers)
                        == key(m.triangles(), &labels.triangle_markers),
                    "{} through CGNS",
                    path.display()
                );
                assert_eq!(back.mesh.coords(), m.coords());
                let mut a: Vec<_> = back
                    .labels
                    .edges
                    .iter()
                    .zip(&back.labels.edge_markers)
                    .collect();
                let mut b: Vec<_> = labels.edges.iter().zip(&labels.edge_markers).collect();
                a.sort_unstable();
                b.sort_unstable();
                assert_eq!(a, b);
                continue;
            }
            if matches!(f, Format::StlBinary | Format::StlAscii) {
                // STL is a soup: it comes back welded, numbered by first use, isolated
                // vertices gone; binary rounds to single precision first.
                let rounded = if f == Format::StlBinary {
                    let c = m.coords().iter().map(|&x| x as f32 as f64).collect();
                    umesh::TriMesh::new(3, c, m.triangles().to_vec()).unwrap()
                } else {
                    m.clone()
                };
                let w = umesh::mesh::weld(&rounded, 0.0, true).unwrap();
                assert_eq!(
                    umesh::topology(&back.mesh),
                    umesh::topology(&w.mesh),
                    "{} through {f:?}",
                    path.display()
                );
                for (a, b) in back.mesh.triangles().iter().zip(w.mesh.triangles()) {
                    for k in 0..3 {
                        assert!(
                            back.mesh.point3(a[k] as usize) == w.mesh.point3(b[k] as usize),
                            "{} through {f:?}",
                            path.display()
                        );
                    }
                }
                continue;
            }
            assert_eq!(
                back.mesh.triangles(),
                m.triangles(),
                "{} through {f:?}",
                path.display()
            );
            for v in 0..m.num_vertices() {
                assert_eq!(
                    back.mesh.point3(v),
                    m.point3(v),
                    "{} through {f:?}",
                    path.display()
                );
            }
            if f.keeps_markers() {
                assert_eq!(
                    back.labels.triangle_markers, labels.triangle_markers,
                    "{f:?}"
                );
                assert_eq!(back.labels.edges, labels.edges, "{f:?}");
                assert_eq!(back.labels.edge_markers, labels.edge_markers, "{f:?}");
            }
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Every triangle its own three vertices, as an STL soup holds them.
fn explode(m: &umesh::TriMesh) -> umesh::TriMesh {
    let mut coords = Vec::new();
    let mut tris = Vec::new();
    for (t, tri) in m.triangles().iter().enumerate() {
        for &v in tri {
            coords.extend_from_slice(&m.point3(v as usize));
        }
        let b = 3 * t as u32;
        tris.push([b, b + 1, b + 2]);
    }
    umesh::TriMesh::new(3, coords, tris).unwrap()
}

#[test]
fn stl_soups_weld_back_to_the_original_topology() {
    let dir = std::env::temp_dir().join(format!("umesh-soup-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for row in rows() {
        let m = umesh::io::read(data_dir().join(&row.file)).unwrap();
        let soup = explode(&m);
        let out = dir.join(&row.file).with_extension("stl");
        umesh::io::write_format(&soup, &out, Format::StlAscii).unwrap();
        let back = umesh::io::read(&out).unwrap();
        // What the file's indices say, minus vertices no triangle uses and vertices that share
        // a position (welding merges those, by design).
        let reference = umesh::mesh::weld(&m, 0.0, true).unwrap();
        let (a, b) = (umesh::topology(&back), umesh::topology(&reference.mesh));
        assert_eq!(a, b, "{}", row.file);
        if reference.report.merged_vertices == 0 {
            assert_eq!(
                back.num_vertices(),
                row.vertices - row.unreferenced,
                "{}",
                row.file
            );
            assert_eq!(back.num_triangles(), row.triangles, "{}", row.file);
            assert_eq!(
                (a.num_components, a.num_boundary_loops),
                (row.components, row.loops),
                "{}",
                row.file
            );
            assert_eq!(a.genus, row.genus, "{}", row.file);
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn repair_makes_every_shared_mesh_a_consistently_oriented_manifold() {
    for row in rows() {
        let m = umesh::io::read(data_dir().join(&row.file)).unwrap();
        let r = umesh::mesh::repair::repair(&m, &Default::default()).unwrap();
        let t = umesh::topology(&r.mesh);
        assert!(t.is_manifold, "{}: {t:?}", row.file);
        assert!(
            t.is_consistently_oriented || r.report.non_orientable_components > 0,
            "{}",
            row.file
        );
        assert_eq!(r.report.cut_edges, row.nonmanifold.0, "{}", row.file);
        assert_eq!(r.mesh.num_triangles(), m.num_triangles(), "{}", row.file);
        // Half-edges build on the result, and every vertex has one ring.
        let c = umesh::mesh::connectivity::Connectivity::new(&r.mesh).unwrap();
        for v in 0..r.mesh.num_vertices() {
            c.one_ring(v).unwrap();
        }
        assert_eq!(
            c.boundary_loops().len(),
            t.num_boundary_loops,
            "{}",
            row.file
        );
        // Closed components face outward.
        if t.is_closed && m.dim() == 3 {
            let vol: f64 = r
                .mesh
                .triangles()
                .iter()
                .map(|tri| {
                    let [a, b, c] = tri.map(|v| r.mesh.point3(v as usize));
                    umesh::geom::vec3::dot(a, umesh::geom::vec3::cross(b, c))
                })
                .sum();
            assert!(vol > 0.0, "{}", row.file);
        }
    }
}

#[test]
fn dual_areas_sum_to_the_surface_area() {
    for row in rows() {
        let m = umesh::io::read(data_dir().join(&row.file)).unwrap();
        if row.nonmanifold.0 > 0 {
            assert!(umesh::mesh::dual::dual(&m, umesh::mesh::dual::DualKind::Median).is_err());
            continue;
        }
        let total: f64 = (0..m.num_triangles())
            .map(|t| umesh::mesh::quality::triangle_quality(&m, t).area)
            .sum();
        for kind in [
            umesh::mesh::dual::DualKind::Median,
            umesh::mesh::dual::DualKind::Centroid,
            umesh::mesh::dual::DualKind::Voronoi,
        ] {
            let d = umesh::mesh::dual::dual(&m, kind).unwrap();
            let s: f64 = d.areas.iter().sum();
            assert!(
                (s - total).abs() <= 1e-12 * total,
                "{} {kind:?}: {s} vs {total}",
                row.file
            );
        }
    }
}

#[test]
fn quads_are_split_without_new_non_manifold_edges() {
    // suzanne is mostly quads; a naive fan split of them makes a non-manifold edge.
    let m = umesh::io::read(data_dir().join("suzanne.obj")).unwrap();
    let t = umesh::topology(&m);
    assert_eq!((t.num_nonmanifold_edges, t.euler_characteristic), (0, 2));
    assert_eq!(m.num_vertices(), 507, "no centroid vertex was needed");
}
