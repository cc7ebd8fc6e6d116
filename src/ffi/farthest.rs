//! Farthest-point Delaunay triangulation and Voronoi diagram, the sharpest angle of a convex
//! polygon, and angle-optimal triangulations.

use super::guard::{count_arg, ffi_guard, input_slice, non_null};
use super::mesh::{mesh_ref, put_mesh, umesh_mesh};
use super::status::umesh_status;
use super::voronoi::umesh_voronoi_diagram;
use crate::delaunay::angle_optimal::{self, Objective};
use crate::delaunay::farthest;
use crate::error::{Error, Result};
use crate::mesh::TriMesh;

/// umesh_optimal_angle_triangulation objective: the lexicographically largest sorted angle
/// sequence (the Delaunay side: the smallest angle as large as possible, then the next...).
pub const UMESH_ANGLE_MAX_MIN: i32 = 0;
/// umesh_optimal_angle_triangulation objective: the lexicographically smallest sorted angle
/// sequence (the farthest-point Delaunay side).
pub const UMESH_ANGLE_LEX_MIN: i32 = 1;

unsafe fn points<'a>(xy: *const f64, n: i32) -> Result<&'a [f64]> {
    let n = count_arg(n, "num_points")?;
    // SAFETY: the caller promises 2*num_points doubles.
    unsafe { input_slice(xy, 2 * n, "xy") }
}

/// The farthest-point Delaunay triangulation of a planar point set: the triangulation of its
/// hull's strictly convex vertices whose every circumcircle holds all the points (the upper
/// hull of the points lifted to z = x^2 + y^2). Built in O(n log n): the hull, then Chew's
/// algorithm. Cocircular ties are broken as in umesh_delaunay.
///
/// xy: 2*num_points doubles; read, not retained.
/// out: receives a new 2D mesh owned by the caller (umesh_mesh_free), NULL on failure; vertex i
///      is point i, points that are not hull vertices are unreferenced.
/// num_unused: if not NULL, receives how many points are not used (interior, inside hull
///             edges, duplicates).
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (xy or out NULL, num_points < 0),
/// UMESH_ERR_INVALID_INPUT (a NaN or infinite coordinate, named; fewer than 3 hull vertices).
/// Reentrant.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_farthest_delaunay(
    xy: *const f64,
    num_points: i32,
    out: *mut *mut umesh_mesh,
    num_unused: *mut i32,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        // SAFETY: forwarded from the caller.
        let r = unsafe { points(xy, num_points) }.and_then(farthest::farthest_delaunay);
        let unused = r.as_ref().map(|f| f.num_unused).unwrap_or(0);
        unsafe { put_mesh(out, r.map(|f| f.mesh)) }?;
        if !num_unused.is_null() {
            unsafe { num_unused.write_unaligned(unused as i32) };
        }
        Ok(())
    })
}

/// The farthest-point Voronoi diagram, the dual of umesh_farthest_delaunay: one unbounded
/// region per hull vertex, where that vertex is the farthest point.
///
/// out: receives a new diagram owned by the caller (umesh_voronoi_free), NULL on failure,
///      read with the umesh_voronoi_* accessors: vertices are the circumcentres of the
///      farthest-point Delaunay triangles, edges one per triangulation edge (rays for hull
///      edges, pointing inwards), and the cell of a hull vertex lists its region's finite
///      vertices counter-clockwise (empty for other points; no cell is bounded).
/// Returns and errors as for umesh_farthest_delaunay. Reentrant.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_farthest_voronoi(
    xy: *const f64,
    num_points: i32,
    out: *mut *mut umesh_voronoi_diagram,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        // SAFETY: forwarded from the caller.
        let r = unsafe { points(xy, num_points) }.and_then(farthest::farthest_voronoi);
        match r {
            Ok(v) => {
                let bounded = vec![false; v.cell_offsets.len() - 1];
                let d = umesh_voronoi_diagram::new(
                    &v.vertices,
                    &v.edges,
                    &v.rays,
                    &v.cell_offsets,
                    &v.cell_vertices,
                    &bounded,
                );
                unsafe { out.write(Box::into_raw(Box::new(d))) };
                Ok(())
            }
            Err(e) => {
                unsafe { out.write(std::ptr::null_mut()) };
                Err(e)
            }
        }
    })
}

/// The sharpest angle determined by three vertices of a strictly convex polygon given in
/// order (either orientation), by the farthest-point Delaunay triangulation (Eppstein's
/// Theorem 3) built with Chew's algorithm: expected O(n). Correct with cocircular vertices.
///
/// a, b, c: receive the vertices, the angle being at b. angle: receives it in radians.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (a pointer NULL, num_points < 0),
/// UMESH_ERR_INVALID_INPUT (fewer than 3 vertices, a non-finite coordinate, a reflex, straight
/// or repeated vertex, named; a polygon winding more than once). Outputs untouched on
/// failure. Reentrant.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_sharpest_angle(
    xy: *const f64,
    num_points: i32,
    a: *mut i32,
    b: *mut i32,
    c: *mut i32,
    angle: *mut f64,
) -> umesh_status {
    ffi_guard(|| {
        for (p, name) in [(a, "a"), (b, "b"), (c, "c")] {
            non_null(p, name)?;
        }
        non_null(angle, "angle")?;
        // SAFETY: forwarded from the caller; the outputs are checked.
        let (x, y, z, t) = farthest::sharpest_angle(unsafe { points(xy, num_points) }?)?;
        unsafe {
            a.write_unaligned(x as i32);
            b.write_unaligned(y as i32);
            c.write_unaligned(z as i32);
            angle.write_unaligned(t);
        }
        Ok(())
    })
}

/// The angle-optimal triangulation of a strictly convex polygon given in order (either
/// orientation), cocircular vertices included.
///
/// objective: UMESH_ANGLE_MAX_MIN (the Delaunay side) or UMESH_ANGLE_LEX_MIN (the
///            farthest-point side).
/// out: receives a new 2D mesh owned by the caller (umesh_mesh_free), NULL on failure:
///      vertex i is polygon vertex i, triangles counter-clockwise. Without cocircular ties the
///      result is Chew's (farthest-point) Delaunay triangulation in expected O(n); cocircular
///      vertices with distinct distances (LEX_MIN) take the greedy shortest-ear algorithm,
///      O(n log n); other ties an exact O(n^4) dynamic program.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (xy or out NULL, num_points < 0, an unknown
/// objective), UMESH_ERR_INVALID_INPUT (as for umesh_sharpest_angle), UMESH_ERR_LIMIT (ties
/// that only the dynamic program settles, on more than 96 vertices). Reentrant.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_optimal_angle_triangulation(
    xy: *const f64,
    num_points: i32,
    objective: i32,
    out: *mut *mut umesh_mesh,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        let r = (|| {
            let objective = match objective {
                UMESH_ANGLE_MAX_MIN => Objective::MaxMin,
                UMESH_ANGLE_LEX_MIN => Objective::LexMin,
                o => {
                    return Err(Error::invalid_argument(format!(
                        "argument 'objective' is {o}, not a UMESH_ANGLE_* value"
                    )));
                }
            };
            // SAFETY: forwarded from the caller.
            let xy = unsafe { points(xy, num_points) }?;
            let tris = angle_optimal::optimal_angle_triangulation(xy, objective)?;
            Ok(TriMesh::from_parts_unchecked(2, xy.to_vec(), tris))
        })();
        unsafe { put_mesh(out, r) }
    })
}

/// The sorted angle sequence of a 2D mesh's triangles, for comparing triangulations.
///
/// angles: room for 3*num_triangles doubles; receives every triangle's three angles in
///         radians, ascending.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh or angles NULL with triangles, a 3D
/// mesh). Thread-safe: the mesh is only read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_angle_sequence(
    mesh: *const umesh_mesh,
    angles: *mut f64,
) -> umesh_status {
    ffi_guard(|| {
        // SAFETY: NULL or a live handle; `angles` holds 3*num_triangles doubles by contract.
        let m = unsafe { mesh_ref(mesh, "mesh") }?;
        if m.dim() != 2 {
            return Err(Error::invalid_argument(
                "the angle sequence needs a 2D mesh",
            ));
        }
        if m.num_triangles() > 0 {
            non_null(angles, "angles")?;
        }
        for (k, a) in angle_optimal::angle_sequence(m.coords(), m.triangles())
            .into_iter()
            .enumerate()
        {
            unsafe { angles.add(k).write_unaligned(a) };
        }
        Ok(())
    })
}

/// Compares two sorted angle sequences lexicographically (angles within a relative 1e-12
/// count as equal; a proper prefix is smaller).
///
/// result: receives -1, 0 or 1 as a is smaller than, equal to or larger than b.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (a pointer NULL, a negative count).
/// Reentrant.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_compare_angle_sequences(
    a: *const f64,
    count_a: i32,
    b: *const f64,
    count_b: i32,
    result: *mut i32,
) -> umesh_status {
    ffi_guard(|| {
        non_null(result, "result")?;
        // SAFETY: the caller promises count_a and count_b doubles.
        let a = unsafe { input_slice(a, count_arg(count_a, "count_a")?, "a") }?;
        let b = unsafe { input_slice(b, count_arg(count_b, "count_b")?, "b") }?;
        let r = angle_optimal::compare_sequences(a, b) as i32;
        unsafe { result.write_unaligned(r) };
        Ok(())
    })
}
