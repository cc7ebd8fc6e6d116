//! An independent check of a planar triangulation: orientation of every triangle and the
//! exact locally-Delaunay test on every interior edge.

use crate::error::{Error, Result};
use crate::geom::predicates::{incircle, orient2d};
use crate::mesh::TriMesh;
use crate::mesh::edges::{EdgeGroups, next, origin};

/// What [`check_delaunay`] found.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct DelaunayCheck {
    /// Interior edges whose opposite vertex lies strictly inside the other triangle's
    /// circumcircle.
    pub non_delaunay_edges: usize,
    /// Triangles that are clockwise or degenerate.
    pub inverted_triangles: usize,
    /// Edges with more than two triangles, or two triangles traversing them the same way.
    pub bad_edges: usize,
    /// Interior edges checked.
    pub interior_edges: usize,
}

impl DelaunayCheck {
    /// True when nothing is wrong.
    pub fn is_delaunay(&self) -> bool {
        self.non_delaunay_edges == 0 && self.inverted_triangles == 0 && self.bad_edges == 0
    }
}

/// Checks a 2D mesh edge by edge with exact predicates; `constrained(a, b)` marks edges that
/// are exempt from the empty-circle test (none for a plain Delaunay triangulation).
pub fn check_delaunay_with(
    mesh: &TriMesh,
    constrained: impl Fn(u32, u32) -> bool,
) -> Result<DelaunayCheck> {
    if mesh.dim() != 2 {
        return Err(Error::invalid_argument(
            "the Delaunay check needs a 2D mesh",
        ));
    }
    let tris = mesh.triangles();
    let p = |v: u32| {
        let q = mesh.point(v as usize);
        [q[0], q[1]]
    };
    let mut c = DelaunayCheck::default();
    for t in tris {
        if orient2d(p(t[0]), p(t[1]), p(t[2])) <= 0.0 {
            c.inverted_triangles += 1;
        }
    }
    for g in EdgeGroups::new(mesh).iter() {
        match g.len() {
            1 => {}
            2 => {
                let (h, k) = (g[0], g[1]);
                if origin(tris, h) == origin(tris, k) {
                    c.bad_edges += 1;
                    continue;
                }
                c.interior_edges += 1;
                let (a, b) = (origin(tris, h), origin(tris, next(h)));
                if constrained(a, b) {
                    continue;
                }
                let apex = |e: u32| origin(tris, next(next(e)));
                let (x, y) = (apex(h), apex(k));
                // x sees edge a->b; y is the apex across it.
                if incircle(p(a), p(b), p(x), p(y)) > 0.0 {
                    c.non_delaunay_edges += 1;
                }
            }
            _ => c.bad_edges += 1,
        }
    }
    Ok(c)
}

/// Checks that `mesh` is a Delaunay triangulation: every triangle counter-clockwise and every
/// interior edge locally Delaunay by the exact in-circle test.
pub fn check_delaunay(mesh: &TriMesh) -> Result<DelaunayCheck> {
    check_delaunay_with(mesh, |_, _| false)
}
