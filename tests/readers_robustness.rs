//! Truncated and corrupted files give a clean parse error (or a valid mesh), never a panic.

use proptest::prelude::*;
use umesh::io::{Format, parse};
use umesh::{ErrorKind, TriMesh};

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
    }
}

fn check(bytes: &[u8], format: Format) {
    match parse(bytes, format) {
        Ok(m) => {
            // Whatever was read is a valid mesh.
            TriMesh::new(m.dim(), m.coords().to_vec(), m.triangles().to_vec())
                .expect("a valid mesh");
        }
        Err(e) => {
            assert!(
                matches!(e.kind(), ErrorKind::Parse | ErrorKind::Limit),
                "{e:?}"
            );
            assert!(!e.message().is_empty());
        }
    }
}

#[test]
fn every_truncation_is_clean() {
    for f in Format::ALL {
        let s = sample(f);
        assert!(parse(&s, f).is_ok());
        for cut in 0..s.len() {
            check(&s[..cut], f);
        }
    }
}

#[test]
fn truncation_inside_the_data_names_a_line() {
    let s = sample(Format::Off);
    let e = parse(&s[..s.len() - 20], Format::Off).unwrap_err();
    assert!(e.message().starts_with("line "), "{e}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    #[test]
    fn corrupted_bytes_are_clean(pos in 0usize..400, byte in any::<u8>(), obj in any::<bool>()) {
        let f = if obj { Format::Obj } else { Format::Off };
        let mut s = sample(f);
        let at = pos % s.len();
        s[at] = byte;
        check(&s, f);
    }

    #[test]
    fn random_bytes_are_clean(bytes in proptest::collection::vec(any::<u8>(), 0..200), obj in any::<bool>()) {
        check(&bytes, if obj { Format::Obj } else { Format::Off });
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
        for f in Format::ALL {
            let mut buf = Vec::new();
            match f {
                Format::Off => umesh::io::off::write(&m, &mut buf).unwrap(),
                Format::Obj => umesh::io::obj::write(&m, &mut buf).unwrap(),
            }
            prop_assert_eq!(&parse(&buf, f).unwrap(), &m);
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
