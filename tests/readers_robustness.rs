//! Truncated and corrupted files of every readable format give a clean parse error (or a valid
//! mesh), never a panic.

use proptest::prelude::*;
use umesh::io::{Format, Labels, parse_file};
use umesh::{ErrorKind, TriMesh};

/// The formats read from one buffer.
fn buffer_formats() -> Vec<Format> {
    Format::ALL
        .into_iter()
        .filter(|f| f.can_read() && !matches!(f, Format::Triangle | Format::Cgns))
        .collect()
}

fn small_mesh() -> (TriMesh, Labels) {
    let m = TriMesh::new(
        3,
        vec![0., 0., 0., 1., 0., 0., 1., 1., 0., 0., 1., 0., 0.5, 0.5, 1.],
        vec![[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4], [0, 3, 2]],
    )
    .unwrap();
    let l = Labels {
        triangle_markers: vec![1, 1, 2, 2, 3],
        edges: vec![[0, 1], [2, 3]],
        edge_markers: vec![7, 8],
        vertex_markers: vec![0, 1, 0, 1, 5],
    };
    (m, l)
}

fn sample(format: Format) -> Vec<u8> {
    // A small polygon mesh with comments, normals and texture corners.
    match format {
        Format::Obj => {
            b"# sample\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 1\nvt 0 0\nvn 0 0 1\n\
f 1/1/1 2/1/1 3/1/1 4/1/1\nf 1//1 2//1 5//1\nf -4 -3 -1\ns off\ng part\nf 3 4 5\nf 4 1 5\n"
                .to_vec()
        }
        Format::Off => b"OFF\n# sample\n5 5 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 1\n\
4 0 1 2 3\n3 0 1 4\n3 1 2 4\n3 2 3 4\n3 3 0 4 0.5 0.5 0.5\n"
            .to_vec(),
        Format::Vrml => b"#VRML V2.0 utf8\nShape { geometry IndexedFaceSet {\n\
coord DEF C Coordinate { point [ 0 0 0, 1 0 0, 1 1 0, 0 1 0, 0.5 0.5 1 ] }\n\
coordIndex [ 0 1 4 -1 1 2 4 -1 2 3 4 -1 3 0 4 -1 0 3 2 1 -1 ] } }\n"
            .to_vec(),
        Format::Inventor => b"#Inventor V2.1 ascii\nSeparator { Coordinate3 { point [ 0 0 0, 1 0 0,\n\
1 1 0, 0 1 0, 0.5 0.5 1 ] }\nIndexedFaceSet { coordIndex [ 0, 1, 4, -1, 1, 2, 4, -1, 2, 3, 4, -1 ] } }\n"
            .to_vec(),
        f => {
            let (m, l) = small_mesh();
            // Tests run on several threads at once: each sample gets its own file.
            static NEXT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
            let k = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            let path = std::env::temp_dir().join(format!(
                "umesh-robust-{}-{k}-{}.{}",
                std::process::id(),
                f.name(),
                f.extension()
            ));
            umesh::io::write_file(&m, &l, &path, f).unwrap();
            let b = std::fs::read(&path).unwrap();
            std::fs::remove_file(&path).unwrap();
            b
        }
    }
}

fn check(bytes: &[u8], format: Format) {
    match parse_file(bytes, format) {
        Ok(f) => {
            // Whatever was read is a valid mesh, with labels that fit it.
            let m = f.mesh;
            TriMesh::new(m.dim(), m.coords().to_vec(), m.triangles().to_vec())
                .expect("a valid mesh");
            f.labels.check(&m).expect("labels that fit");
        }
        Err(e) => {
            assert!(
                matches!(e.kind(), ErrorKind::Parse | ErrorKind::Limit),
                "{format:?}: {e:?}"
            );
            assert!(!e.message().is_empty());
        }
    }
}

#[test]
fn every_truncation_is_clean() {
    for f in buffer_formats() {
        let s = sample(f);
        assert!(parse_file(&s, f).is_ok(), "{f:?}");
        for cut in 0..s.len() {
            check(&s[..cut], f);
        }
    }
}

#[test]
fn truncation_inside_the_data_names_a_line_or_byte() {
    for f in buffer_formats() {
        let s = sample(f);
        if let Err(e) = parse_file(&s[..s.len() * 2 / 3], f) {
            let m = e.message();
            assert!(
                m.contains("line ")
                    || m.contains("byte ")
                    || m.contains("cell ")
                    || m.contains("element"),
                "{f:?}: {e}"
            );
        }
    }
}

#[test]
fn triangle_files_are_checked_too() {
    let dir = std::env::temp_dir().join(format!("umesh-robust-tri-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (m, l) = small_mesh();
    let flat = TriMesh::new(
        2,
        (0..5)
            .flat_map(|v| [m.point(v)[0], m.point(v)[1] + v as f64 * 0.01])
            .collect(),
        m.triangles()[..4].to_vec(),
    )
    .unwrap();
    let l = Labels {
        triangle_markers: l.triangle_markers[..4].to_vec(),
        ..l
    };
    let path = dir.join("s.ele");
    umesh::io::write_file(&flat, &l, &path, Format::Triangle).unwrap();
    let ele = std::fs::read(&path).unwrap();
    let node = std::fs::read(dir.join("s.node")).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    for cut in 0..ele.len() {
        if let Err(e) = umesh::io::triangle::parse(&ele[..cut], &node, None) {
            assert_eq!(e.kind(), ErrorKind::Parse, "{e}");
        }
    }
    for cut in 0..node.len() {
        if let Err(e) = umesh::io::triangle::parse(&ele, &node[..cut], None) {
            assert_eq!(e.kind(), ErrorKind::Parse, "{e}");
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2048, ..ProptestConfig::default() })]

    #[test]
    fn corrupted_bytes_are_clean(pos in 0usize..100_000, byte in any::<u8>(), which in 0usize..64) {
        let formats = buffer_formats();
        let f = formats[which % formats.len()];
        let mut s = sample(f);
        let at = pos % s.len();
        s[at] = byte;
        check(&s, f);
    }

    #[test]
    fn random_bytes_are_clean(bytes in proptest::collection::vec(any::<u8>(), 0..200), which in 0usize..64) {
        let formats = buffer_formats();
        check(&bytes, formats[which % formats.len()]);
    }

    #[test]
    fn random_meshes_round_trip(
        pts in proptest::collection::vec(-1e6f64..1e6, 9..60),
        picks in proptest::collection::vec((0u32..20, 0u32..20, 0u32..20), 0..40),
    ) {
        let nv = pts.len() / 3;
        let tris: Vec<[u32; 3]> = picks
            .into_iter()
            .map(|(a, b, c)| [a % nv as u32, b % nv as u32, c % nv as u32])
            .filter(|t| t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
            .collect();
        let m = TriMesh::new(3, pts[..nv * 3].to_vec(), tris).unwrap();
        for f in [Format::Off, Format::Obj] {
            let mut buf = Vec::new();
            match f {
                Format::Off => umesh::io::off::write(&m, &mut buf).unwrap(),
                _ => umesh::io::obj::write(&m, &mut buf).unwrap(),
            }
            prop_assert_eq!(&umesh::io::parse(&buf, f).unwrap(), &m);
        }
        // Euler's formula and the handshake lemma hold whatever the mesh.
        let t = umesh::topology(&m);
        let referenced = (t.num_vertices - t.num_isolated_vertices) as i64;
        prop_assert_eq!(t.euler_characteristic, referenced - t.num_edges as i64 + t.num_triangles as i64);
        if t.num_nonmanifold_edges == 0 {
            prop_assert_eq!(t.num_boundary_edges + 2 * (t.num_edges - t.num_boundary_edges), 3 * t.num_triangles);
        }
        prop_assert!(t.num_components <= t.num_triangles);
    }
}
