//! Small meshes the simplification tests share.

use crate::mesh::TriMesh;

/// The octahedron with its corners on the axes at distance 1, outward facing.
pub(super) fn octahedron() -> TriMesh {
    TriMesh::new(
        3,
        vec![
            1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0,
            -1.0,
        ],
        vec![
            [0, 2, 4],
            [2, 1, 4],
            [1, 3, 4],
            [3, 0, 4],
            [2, 0, 5],
            [1, 2, 5],
            [3, 1, 5],
            [0, 3, 5],
        ],
    )
    .unwrap()
}

/// A `w` by `h` grid over the unit square, two triangles a cell, lifted to heights
/// `bump * sin(3x) * cos(2y)`.
pub(super) fn grid(w: usize, h: usize, bump: f64) -> TriMesh {
    let mut c = Vec::new();
    for j in 0..=h {
        for i in 0..=w {
            let (x, y) = (i as f64 / w as f64, j as f64 / h as f64);
            c.extend([x, y, bump * (x * 3.0).sin() * (y * 2.0).cos()]);
        }
    }
    let mut t = Vec::new();
    for j in 0..h as u32 {
        for i in 0..w as u32 {
            let a = j * (w as u32 + 1) + i;
            let (b, cc, d) = (a + 1, a + w as u32 + 2, a + w as u32 + 1);
            t.push([a, b, cc]);
            t.push([a, cc, d]);
        }
    }
    TriMesh::new(3, c, t).unwrap()
}
