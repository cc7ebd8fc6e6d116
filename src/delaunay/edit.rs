//! Delaunay operations on an existing mesh: Lawson's global edge swapping, point location and
//! incremental insertion.

use super::triangulation::{Location, Triangulation, View, next, prev};
use crate::error::{Error, ErrorKind, Result};
use crate::geom::predicates::incircle;
use crate::mesh::{MAX_COUNT, NONE, TriMesh};

fn require_planar(mesh: &TriMesh) -> Result<()> {
    if mesh.dim() != 2 {
        return Err(Error::invalid_argument(format!(
            "the mesh is {}D; this needs a 2D mesh",
            mesh.dim()
        )));
    }
    if let Some(t) = mesh.first_non_ccw_triangle() {
        return Err(Error::invalid_input(format!(
            "triangle {t} is clockwise or degenerate; a planar triangulation needs counter-clockwise triangles"
        )));
    }
    Ok(())
}

/// Runs `f` on the mesh as a kernel triangulation (moving its arrays, not copying them) and
/// puts the arrays back, with the twins kept as the mesh's connectivity cache.
fn with_kernel<R>(mesh: &mut TriMesh, f: impl FnOnce(&mut Triangulation) -> R) -> Result<R> {
    mesh.twins()?;
    let (coords, tris, cache) = mesh.edit();
    let twin = cache.take().expect("twins were just built");
    let mut t = Triangulation::from_parts(std::mem::take(coords), None, std::mem::take(tris), twin);
    let r = f(&mut t);
    let (pts, new_tris, twin) = t.into_parts();
    *coords = pts;
    *tris = new_tris;
    let _ = cache.set(twin);
    Ok(r)
}

/// Lawson's algorithm: flips interior edges until every one is locally Delaunay (by the exact
/// in-circle test; cocircular quadrilaterals are left as they are). Edges for which
/// `constrained(a, b)` holds are never flipped. Returns the number of flips.
///
/// The mesh must be a planar triangulation: 2D, counter-clockwise triangles, every edge in at
/// most two triangles traversed in opposite directions. Its boundary may be any shape.
/// Errors: `InvalidArgument` for a 3D mesh, `InvalidInput` for a clockwise or degenerate
/// triangle, `Topology` for a non-manifold edge (all named); the mesh is unchanged then.
pub fn make_delaunay(mesh: &mut TriMesh, constrained: impl Fn(u32, u32) -> bool) -> Result<u64> {
    require_planar(mesh)?;
    with_kernel(mesh, |t| {
        let mut queue: Vec<u32> = (0..t.twin.len() as u32)
            .filter(|&h| t.twin[h as usize] > h)
            .collect();
        let mut queued = vec![false; t.twin.len()];
        for &h in &queue {
            queued[h as usize] = true;
        }
        let mut flips = 0u64;
        while let Some(h) = queue.pop() {
            queued[h as usize] = false;
            let g = t.twin[h as usize];
            if g == NONE {
                continue;
            }
            queued[g as usize] = false;
            let (a, b, c, d) = (t.vert(h), t.vert(next(h)), t.vert(prev(h)), t.vert(prev(g)));
            if constrained(a, b) || incircle(t.p(a), t.p(b), t.p(c), t.p(d)) <= 0.0 {
                continue;
            }
            let (x, y) = t.flip(h);
            flips += 1;
            // The four outer edges may have become illegal.
            for e in [3 * x, 3 * x + 2, 3 * y, 3 * y + 1] {
                let f = t.twin[e as usize];
                if f != NONE && !queued[e as usize] && !queued[f as usize] {
                    queued[e as usize] = true;
                    queue.push(e);
                }
            }
        }
        flips
    })
}

/// Where [`locate`] found a point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Located {
    /// The triangle containing the point (on its boundary included), or `None` outside the
    /// triangulation.
    pub triangle: Option<u32>,
    /// Barycentric coordinates of the point in that triangle, or, outside, in the triangle of
    /// the boundary edge that sees it (some then negative).
    pub barycentric: [f64; 3],
    /// The triangle the barycentric coordinates refer to.
    pub reference: u32,
}

fn view(mesh: &TriMesh) -> Result<View<'_>> {
    Ok(View {
        pts: mesh.coords(),
        tris: mesh.triangles(),
        twin: mesh.twins()?,
    })
}

/// Finds the triangle of a planar mesh that contains `q`, walking from triangle `hint`.
///
/// The walk is a straight visibility walk with exact orientation tests; on meshes where it
/// cannot finish (not Delaunay, or not convex) it falls back to scanning every triangle, so
/// the answer is always right. Errors as for [`make_delaunay`], and `InvalidInput` for a
/// non-finite point.
pub fn locate(mesh: &TriMesh, q: [f64; 2], hint: Option<u32>) -> Result<Located> {
    if !q[0].is_finite() || !q[1].is_finite() {
        return Err(Error::invalid_input(format!(
            "the query point ({}, {}) is not finite",
            q[0], q[1]
        )));
    }
    require_planar(mesh)?;
    if mesh.num_triangles() == 0 {
        return Err(Error::invalid_input(
            "the mesh has no triangles to locate a point in",
        ));
    }
    let t = view(mesh)?;
    let start = hint
        .filter(|&h| (h as usize) < mesh.num_triangles())
        .unwrap_or(0);
    let loc = match t.locate(q, start) {
        Location::Outside(h) if !mesh.is_convex_planar() => {
            t.locate_by_scan(q, true).unwrap_or(Location::Outside(h))
        }
        l => l,
    };
    let tri = match loc {
        Location::Inside(tr) => Some(tr),
        Location::OnEdge(h) => Some(h / 3),
        Location::Vertex(v) => Some(
            (0..t.tris.len() as u32)
                .find(|&tr| t.tris[tr as usize].contains(&v))
                .expect("a located vertex is referenced"),
        ),
        Location::Outside(_) => None,
    };
    let reference = match (tri, loc) {
        (Some(tr), _) => tr,
        (None, Location::Outside(h)) => h / 3,
        _ => unreachable!(),
    };
    Ok(Located {
        triangle: tri,
        barycentric: t.barycentric(reference, q),
        reference,
    })
}

/// What [`insert`] did.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Inserted {
    /// The point is the new vertex of this index.
    New(u32),
    /// The point coincides with this existing vertex; nothing was added.
    Existing(u32),
}

/// Inserts `q` into a Delaunay triangulation of a convex region (as [`super::delaunay`] makes)
/// and restores the Delaunay property around it by flips: expected O(1) work after locating
/// it, which walks from the last insertion. Outside the hull, the hull grows to include it. A
/// mesh without triangles (points all collinear) is triangulated anew with the point.
///
/// Errors: `InvalidInput` for a non-finite point, a clockwise triangle, or a boundary that is
/// not convex; `Topology` for a non-manifold edge; `Limit` at `i32::MAX` vertices. The mesh is
/// unchanged then.
pub fn insert(mesh: &mut TriMesh, q: [f64; 2]) -> Result<Inserted> {
    if !q[0].is_finite() || !q[1].is_finite() {
        return Err(Error::invalid_input(format!(
            "the point ({}, {}) is not finite",
            q[0], q[1]
        )));
    }
    require_planar(mesh)?;
    if mesh.num_vertices() >= MAX_COUNT {
        return Err(Error::limit(format!(
            "the mesh has {MAX_COUNT} vertices already"
        )));
    }
    if mesh.num_triangles() == 0 {
        if let Some(v) = (0..mesh.num_vertices()).find(|&v| mesh.point(v) == q) {
            return Ok(Inserted::Existing(v as u32));
        }
        let mut xy = mesh.coords().to_vec();
        xy.extend_from_slice(&q);
        let d = super::delaunay(&xy, &Default::default())?;
        *mesh = d.mesh;
        return Ok(Inserted::New((xy.len() / 2 - 1) as u32));
    }
    mesh.twins()?;
    if !mesh.is_convex_planar() {
        return Err(Error::new(
            ErrorKind::InvalidInput,
            "the mesh's boundary is not convex; insertion needs a Delaunay triangulation of a convex region",
        ));
    }
    with_kernel(mesh, |t| {
        let i = (t.pts.len() / 2) as u32;
        t.pts.extend_from_slice(&q);
        match t.insert(i) {
            Some(existing) => {
                t.pts.truncate(2 * i as usize);
                Inserted::Existing(existing)
            }
            None => Inserted::New(i),
        }
    })
}

/// The hull of a planar Delaunay mesh, counter-clockwise: its boundary loop (with points inside
/// hull edges), or for a mesh without triangles the chain of its distinct vertices along their
/// line (they are collinear when [`super::delaunay`] made it).
///
/// Errors: `InvalidArgument` for a 3D mesh; `Topology` when the boundary is not a single loop
/// or an edge is non-manifold.
pub fn hull_of_mesh(mesh: &TriMesh) -> Result<Vec<u32>> {
    if mesh.dim() != 2 {
        return Err(Error::invalid_argument(format!(
            "the mesh is {}D; this needs a 2D mesh",
            mesh.dim()
        )));
    }
    if mesh.num_triangles() == 0 {
        return super::hull::convex_hull(mesh.coords(), true);
    }
    let twin = mesh.twins()?;
    let t = Triangulation::from_parts(Vec::new(), None, mesh.triangles().to_vec(), twin.to_vec());
    let hull = t.hull();
    let boundary = twin.iter().filter(|&&g| g == NONE).count();
    if hull.len() != boundary {
        return Err(Error::new(
            ErrorKind::Topology,
            format!(
                "the boundary has {boundary} edges but its first loop only {}: not one convex region",
                hull.len()
            ),
        ));
    }
    Ok(hull)
}
