//! Property tests: for random point sets of many sizes and distributions, both algorithms give
//! a valid Delaunay triangulation (every edge locally Delaunay by the exact test), the same
//! one, with 2n - h - 2 triangles.

use proptest::prelude::*;
use umesh::delaunay::verify::check_delaunay;
use umesh::delaunay::{Algorithm, DelaunayOptions, delaunay};

fn triangle_set(m: &umesh::TriMesh) -> std::collections::BTreeSet<[u32; 3]> {
    m.triangles()
        .iter()
        .map(|t| {
            let k = (0..3).min_by_key(|&k| t[k]).unwrap();
            [t[k], t[(k + 1) % 3], t[(k + 2) % 3]]
        })
        .collect()
}

/// Point sets: uniform at any scale and offset, integer lattices (full of cocircular
/// quadruples and collinear triples), clusters, and points with repeats.
fn point_sets() -> impl Strategy<Value = Vec<f64>> {
    let uniform = (
        proptest::collection::vec((0.0f64..1.0, 0.0f64..1.0), 3..300),
        -15i32..15,
        -1e6f64..1e6,
    )
        .prop_map(|(v, e, off)| {
            v.into_iter()
                .flat_map(|(x, y)| [x * 10f64.powi(e) + off, y * 10f64.powi(e) + off])
                .collect()
        });
    let lattice = proptest::collection::vec((0i32..12, 0i32..12), 3..150).prop_map(|v| {
        v.into_iter()
            .flat_map(|(x, y)| [x as f64, y as f64])
            .collect()
    });
    let cluster = (
        proptest::collection::vec((0u32..64, 0u32..64), 3..200),
        1e3f64..1e15,
    )
        .prop_map(|(v, c)| {
            // Steps of the spacing of doubles near c.
            let ulp = f64::from_bits(c.to_bits() + 1) - c;
            v.into_iter()
                .flat_map(|(i, j)| [c + i as f64 * ulp, c + j as f64 * ulp])
                .collect()
        });
    prop_oneof![uniform, lattice, cluster]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn both_algorithms_give_the_one_delaunay_triangulation(xy in point_sets()) {
        let inc = delaunay(&xy, &DelaunayOptions { algorithm: Algorithm::Incremental }).unwrap();
        let dc = delaunay(&xy, &DelaunayOptions { algorithm: Algorithm::DivideAndConquer }).unwrap();
        for d in [&inc, &dc] {
            let c = check_delaunay(&d.mesh).unwrap();
            prop_assert!(c.is_delaunay(), "{:?}", c);
            let n = xy.len() / 2 - d.num_duplicates;
            if d.mesh.num_triangles() > 0 {
                prop_assert_eq!(d.mesh.num_triangles(), 2 * n - d.hull.len() - 2);
                let t = umesh::topology(&d.mesh);
                prop_assert!(t.is_manifold && t.num_boundary_loops == 1 && t.genus == Some(0));
            }
        }
        prop_assert_eq!(triangle_set(&inc.mesh), triangle_set(&dc.mesh));
    }
}
