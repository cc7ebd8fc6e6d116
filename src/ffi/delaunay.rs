//! Delaunay triangulation, convex hull, and Delaunay edits of a mesh.

use super::guard::{count_arg, ffi_guard, ffi_guard_value, input_slice, non_null};
use super::mesh::{handle_mut, handle_ref, mesh_ref, umesh_mesh};
use super::status::umesh_status;
use crate::delaunay::{self, Algorithm, DelaunayOptions};
use crate::error::{Error, Result};
use crate::mesh::NONE;

/// umesh_delaunay_options.algorithm: the fastest algorithm for the input.
pub const UMESH_DELAUNAY_AUTO: i32 = 0;
/// umesh_delaunay_options.algorithm: incremental insertion (BRIO order, walking location,
/// Lawson flips).
pub const UMESH_DELAUNAY_INCREMENTAL: i32 = 1;

/// umesh_delaunay_options.algorithm: divide and conquer (Guibas-Stolfi, alternating cuts).
pub const UMESH_DELAUNAY_DIVIDE_AND_CONQUER: i32 = 2;

/// Options of umesh_delaunay(); fill with umesh_delaunay_options_default().
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct umesh_delaunay_options {
    /// UMESH_DELAUNAY_AUTO (default), UMESH_DELAUNAY_INCREMENTAL or
    /// UMESH_DELAUNAY_DIVIDE_AND_CONQUER. All give the same triangulation.
    pub algorithm: i32,
}

const DEFAULT_OPTIONS: umesh_delaunay_options = umesh_delaunay_options {
    algorithm: UMESH_DELAUNAY_AUTO,
};

/// The default options: algorithm UMESH_DELAUNAY_AUTO. Never fails.
#[unsafe(no_mangle)]
pub extern "C" fn umesh_delaunay_options_default() -> umesh_delaunay_options {
    ffi_guard_value(DEFAULT_OPTIONS, || DEFAULT_OPTIONS)
}

fn read_options(o: *const umesh_delaunay_options) -> Result<DelaunayOptions> {
    // SAFETY: NULL or a readable options struct.
    let Some(o) = (unsafe { o.as_ref() }) else {
        return Ok(DelaunayOptions::default());
    };
    let algorithm = match o.algorithm {
        UMESH_DELAUNAY_AUTO => Algorithm::Auto,
        UMESH_DELAUNAY_INCREMENTAL => Algorithm::Incremental,
        UMESH_DELAUNAY_DIVIDE_AND_CONQUER => Algorithm::DivideAndConquer,
        a => {
            return Err(Error::invalid_argument(format!(
                "options->algorithm is {a}, not a UMESH_DELAUNAY_* value"
            )));
        }
    };
    Ok(DelaunayOptions { algorithm })
}

/// Delaunay triangulation of a planar point set.
///
/// xy: 2*num_points doubles, x0 y0 x1 y1 ...; read, not retained (NULL only if num_points is 0).
/// options: NULL for the defaults of umesh_delaunay_options_default().
/// out: receives a new 2D mesh owned by the caller (release with umesh_mesh_free), NULL on
///      failure. Vertex i is input point i; triangles are counter-clockwise. Exact duplicates
///      are unreferenced vertices (umesh_mesh_duplicate_of names the point each repeats).
///      Collinear input (or fewer than 3 distinct points) gives a mesh with no triangles;
///      umesh_convex_hull(..., 1, ...) then gives the chain. Four or more cocircular points
///      are triangulated as if each point were lifted by an infinitesimal that is larger the
///      smaller its index: the result is unique and Delaunay.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (xy or out NULL, num_points < 0, an unknown
/// algorithm), UMESH_ERR_INVALID_INPUT (a NaN or infinite coordinate; the message names the
/// point), UMESH_ERR_OUT_OF_MEMORY.
/// Reentrant: distinct calls may run at once on different threads.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_delaunay(
    xy: *const f64,
    num_points: i32,
    options: *const umesh_delaunay_options,
    out: *mut *mut umesh_mesh,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        let result = (|| {
            let n = count_arg(num_points, "num_points")?;
            // SAFETY: the caller promises 2*num_points doubles.
            let xy = unsafe { input_slice(xy, 2 * n, "xy") }?;
            delaunay::delaunay(xy, &read_options(options)?)
        })();
        match result {
            Ok(d) => {
                // SAFETY: `out` is non-NULL.
                unsafe { out.write(umesh_mesh::with_duplicates(d.mesh, d.duplicate_of)) };
                Ok(())
            }
            Err(e) => {
                // SAFETY: as above.
                unsafe { out.write(std::ptr::null_mut()) };
                Err(e)
            }
        }
    })
}

/// Which earlier point a vertex duplicates exactly.
///
/// mesh: a mesh from umesh_delaunay (other meshes know no duplicates: every answer is -1).
/// vertex: 0 <= vertex < num_vertices.
/// kept: receives the smallest index with the same coordinates, or -1 when vertex is not a
///       duplicate.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh or kept NULL, vertex out of range;
/// kept is untouched then). Thread-safe: the mesh is only read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_duplicate_of(
    mesh: *const umesh_mesh,
    vertex: i32,
    kept: *mut i32,
) -> umesh_status {
    ffi_guard(|| {
        // SAFETY: NULL or a live handle; `kept` is checked.
        let h = unsafe { handle_ref(mesh, "mesh") }?;
        non_null(kept, "kept")?;
        let n = h.mesh.num_vertices();
        let v = usize::try_from(vertex)
            .ok()
            .filter(|&v| v < n)
            .ok_or_else(|| {
                Error::invalid_argument(format!(
                    "argument 'vertex' is {vertex}; the mesh has {n} vertices"
                ))
            })?;
        let d = h.duplicate_of.get(v).copied().unwrap_or(NONE);
        unsafe { kept.write_unaligned(if d == NONE { -1 } else { d as i32 }) };
        Ok(())
    })
}

/// The convex hull of a planar point set.
///
/// xy: 2*num_points doubles; read, not retained.
/// include_collinear: non-zero to keep points that lie inside hull edges.
/// hull: room for num_points int32_t; receives the hull's point indices counter-clockwise
///       from the lowest-x (then lowest-y) point. Duplicates appear once, by their smallest
///       index. Collinear input gives the chain along its line (its two ends only, unless
///       include_collinear).
/// hull_count: receives the number of indices written.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (a pointer NULL, num_points < 0),
/// UMESH_ERR_INVALID_INPUT (a NaN or infinite coordinate, named). Reentrant.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_convex_hull(
    xy: *const f64,
    num_points: i32,
    include_collinear: i32,
    hull: *mut i32,
    hull_count: *mut i32,
) -> umesh_status {
    ffi_guard(|| {
        let n = count_arg(num_points, "num_points")?;
        // SAFETY: the caller promises 2*num_points doubles and room for num_points ints.
        let xy = unsafe { input_slice(xy, 2 * n, "xy") }?;
        if n > 0 {
            non_null(hull, "hull")?;
        }
        non_null(hull_count, "hull_count")?;
        let h = delaunay::hull::convex_hull(xy, include_collinear != 0)?;
        for (k, &v) in h.iter().enumerate() {
            unsafe { hull.add(k).write_unaligned(v as i32) };
        }
        unsafe { hull_count.write_unaligned(h.len() as i32) };
        Ok(())
    })
}

/// The convex hull of a mesh made by umesh_delaunay, from the mesh alone.
///
/// hull: room for num_vertices int32_t; receives the hull counter-clockwise: the boundary of
///       the triangulation, with the points that lie inside hull edges, or, for collinear
///       input (a mesh without triangles), the chain of its distinct points along their line.
/// hull_count: receives the number of indices written.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (a pointer NULL, a 3D mesh),
/// UMESH_ERR_TOPOLOGY (a boundary that is not one loop: not a triangulation of a convex
/// region). Thread-safe: the mesh is only read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_delaunay_hull(
    mesh: *const umesh_mesh,
    hull: *mut i32,
    hull_count: *mut i32,
) -> umesh_status {
    ffi_guard(|| {
        // SAFETY: NULL or a live handle; `hull` holds num_vertices ints by contract.
        let m = unsafe { mesh_ref(mesh, "mesh") }?;
        non_null(hull_count, "hull_count")?;
        if m.num_vertices() > 0 {
            non_null(hull, "hull")?;
        }
        let h = delaunay::edit::hull_of_mesh(m)?;
        for (k, &v) in h.iter().enumerate() {
            unsafe { hull.add(k).write_unaligned(v as i32) };
        }
        unsafe { hull_count.write_unaligned(h.len() as i32) };
        Ok(())
    })
}

/// Flips edges of a planar triangulation until every interior edge is locally Delaunay
/// (Lawson's algorithm, exact in-circle test; cocircular quadrilaterals are left as they are).
///
/// mesh: a 2D mesh with counter-clockwise triangles, each edge in at most two of them; changed
///       in place (vertex numbering kept, triangles rewritten). Any boundary shape works.
///       Edges between triangles of different markers (umesh_mesh_triangle_markers) are kept.
/// num_flips: if not NULL, receives the number of flips.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh NULL or 3D), UMESH_ERR_INVALID_INPUT
/// (a clockwise or degenerate triangle, named), UMESH_ERR_TOPOLOGY (an edge in more than two
/// triangles, named); the mesh is unchanged on failure. Not thread-safe for the same mesh.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_make_delaunay(
    mesh: *mut umesh_mesh,
    num_flips: *mut i64,
) -> umesh_status {
    ffi_guard(|| {
        // SAFETY: NULL or a live handle.
        let h = unsafe { handle_mut(mesh, "mesh") }?;
        // Edges between differently marked triangles stay, so every triangle keeps one region.
        let keep = super::surface::marker_boundaries(h);
        let flips = delaunay::edit::make_delaunay(&mut h.mesh, |a, b| {
            let (a, b) = (a as i32, b as i32);
            keep.contains(&(a.min(b), a.max(b)))
        })?;
        if flips > 0 {
            if let Some(o) = h.simplified.as_mut() {
                // Flipped triangles descend from two input triangles: the map no longer holds.
                o.triangles.clear();
            }
        }
        if !num_flips.is_null() {
            unsafe { num_flips.write_unaligned(flips as i64) };
        }
        Ok(())
    })
}

/// Adds a point to a Delaunay triangulation of a convex region (such as umesh_delaunay makes)
/// and restores the Delaunay property around it: expected O(1) flips after locating it.
///
/// mesh: changed in place; the new vertex is appended. A point outside the hull extends it.
///       A mesh without triangles (collinear points) is triangulated anew with the point.
///       Triangle markers are dropped (triangles are renumbered); vertex markers get 0.
/// index: receives the new vertex's index, or, when the point equals an existing vertex
///        exactly, that vertex's index (then nothing is added: compare with
///        umesh_mesh_num_vertices).
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh or index NULL, a 3D mesh),
/// UMESH_ERR_INVALID_INPUT (x or y not finite, a clockwise triangle, a boundary that is not
/// convex), UMESH_ERR_TOPOLOGY (a non-manifold edge), UMESH_ERR_LIMIT (INT32_MAX vertices);
/// the mesh is unchanged on failure. Borrowed views of the mesh are invalid after a success.
/// Not thread-safe for the same mesh.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_delaunay_insert(
    mesh: *mut umesh_mesh,
    x: f64,
    y: f64,
    index: *mut i32,
) -> umesh_status {
    ffi_guard(|| {
        // SAFETY: NULL or a live handle; `index` is checked.
        let h = unsafe { handle_mut(mesh, "mesh") }?;
        non_null(index, "index")?;
        let v = match delaunay::edit::insert(&mut h.mesh, [x, y])? {
            delaunay::edit::Inserted::New(v) => {
                if !h.duplicate_of.is_empty() {
                    h.duplicate_of.resize(h.mesh.num_vertices(), NONE);
                }
                if !h.labels.vertex_markers.is_empty() {
                    h.labels.vertex_markers.push(0);
                }
                if let Some(c) = h.constrained.as_mut() {
                    if !c.vertex_kinds.is_empty() {
                        c.vertex_kinds
                            .push(super::triangulate::UMESH_VERTEX_STEINER);
                    }
                }
                // Triangles are renumbered by the insertion: per-triangle data no longer holds.
                h.labels.triangle_markers.clear();
                if let Some(o) = h.simplified.as_mut() {
                    o.vertices.push(-1);
                    o.triangles.clear();
                }
                v
            }
            delaunay::edit::Inserted::Existing(v) => v,
        };
        unsafe { index.write_unaligned(v as i32) };
        Ok(())
    })
}

/// Finds the triangle of a planar mesh containing a point.
///
/// triangle: in: a triangle to start the walk from (or -1 for any); out: the triangle
///           containing (x, y), on its boundary included, or -1 when the point is outside.
/// barycentric: if not NULL, 3 doubles receiving the point's barycentric coordinates in that
///              triangle (outside: in the triangle whose boundary edge sees the point; some
///              are then negative).
/// The walk uses exact orientation tests; on meshes where it cannot finish (not Delaunay, not
/// convex) every triangle is scanned, so the answer is always right.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh or triangle NULL, a 3D mesh),
/// UMESH_ERR_INVALID_INPUT (x or y not finite, no triangles, a clockwise triangle),
/// UMESH_ERR_TOPOLOGY (a non-manifold edge). Thread-safe: the mesh is only read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_locate(
    mesh: *const umesh_mesh,
    x: f64,
    y: f64,
    triangle: *mut i32,
    barycentric: *mut f64,
) -> umesh_status {
    ffi_guard(|| {
        // SAFETY: NULL or a live handle; `triangle` is checked, `barycentric` may be NULL.
        let m = unsafe { mesh_ref(mesh, "mesh") }?;
        non_null(triangle, "triangle")?;
        let hint = unsafe { triangle.read_unaligned() };
        let l = delaunay::edit::locate(m, [x, y], u32::try_from(hint).ok())?;
        unsafe { triangle.write_unaligned(l.triangle.map_or(-1, |t| t as i32)) };
        if !barycentric.is_null() {
            for (k, &b) in l.barycentric.iter().enumerate() {
                unsafe { barycentric.add(k).write_unaligned(b) };
            }
        }
        Ok(())
    })
}

/// Checks a planar triangulation with exact predicates.
///
/// violations: receives the number of interior edges that are not locally Delaunay, plus the
///             triangles that are clockwise or degenerate, plus the edges in more than two
///             triangles or traversed the same way twice; 0 means a valid Delaunay
///             triangulation.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh or violations NULL, a 3D mesh).
/// Thread-safe: the mesh is only read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_check_delaunay(
    mesh: *const umesh_mesh,
    violations: *mut i32,
) -> umesh_status {
    ffi_guard(|| {
        // SAFETY: NULL or a live handle; `violations` is checked.
        let m = unsafe { mesh_ref(mesh, "mesh") }?;
        non_null(violations, "violations")?;
        let c = delaunay::verify::check_delaunay(m)?;
        let total = c.non_delaunay_edges + c.inverted_triangles + c.bad_edges;
        unsafe { violations.write_unaligned(total.min(i32::MAX as usize) as i32) };
        Ok(())
    })
}
