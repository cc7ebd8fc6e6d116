//! Simplification through C.

use super::guard::{count_arg, ffi_guard, ffi_guard_value, index_list, non_null};
use super::mesh::{Origins, handle_ref, umesh_mesh};
use super::status::umesh_status;
use crate::error::{Error, Result};
use crate::simplify::{
    Criterion, HoleFill, Operator, SimplifyOptions, simplify, simplify_with_progress,
};

/// umesh_simplify_options.collapse: both ends merge at the point of least quadric error.
pub const UMESH_SIMPLIFY_EDGE_COLLAPSE: i32 = 0;
/// umesh_simplify_options.collapse: one end moves onto the other; the output's vertices are
/// input vertices at their input positions.
pub const UMESH_SIMPLIFY_HALF_EDGE_COLLAPSE: i32 = 1;

/// umesh_simplify_options.collapse: vertices are removed and their holes triangulated anew,
/// priced by quadric error as collapses are (each hole filled as hole_fill says: by default
/// its valid triangulation of least quadric error); interior vertices go, and a boundary's
/// (unless lock_boundary) and a feature line's, the line running on between their neighbours
/// on it; corners stay, and the output's vertices are input vertices at their input positions
/// (umesh_simplify only, not umesh_simplify_progressive).
pub const UMESH_SIMPLIFY_VERTEX_REMOVAL: i32 = 2;

/// umesh_simplify_options.criterion: the quadric error of the merged vertex (default): squared
/// distances to the planes of the input triangles it gathered and to the input's tangent planes
/// at the input vertices it gathered (each counting as two triangles).
pub const UMESH_SIMPLIFY_QUADRIC: i32 = 0;
/// umesh_simplify_options.criterion: the one-sided distance from the input vertices gathered
/// into the collapsed edge to the triangles around the merged vertex (slower; collapses only).
pub const UMESH_SIMPLIFY_DISTANCE: i32 = 1;

/// umesh_simplify_options.hole_fill: vertex removal fills each hole with its valid
/// triangulation of least error (the removed vertex's quadric integrated over the new
/// triangles), the better shaped between equal ones (default).
pub const UMESH_HOLE_FILL_LEAST_ERROR: i32 = 0;
/// umesh_simplify_options.hole_fill: vertex removal fills each hole with its valid
/// triangulation whose smallest angle is largest, the one of least error between equal ones
/// (better shaped, farther from the input).
pub const UMESH_HOLE_FILL_MAX_MIN_ANGLE: i32 = 1;

/// Options of umesh_simplify(); fill with umesh_simplify_options_default(). At least one of
/// target_triangles, target_ratio and max_error must be set; the first reached stops.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct umesh_simplify_options {
    /// Stop at this many triangles (0: unused).
    pub target_triangles: i32,
    /// Stop at this fraction of the input's triangles, in [0, 1] (0: unused).
    pub target_ratio: f64,
    /// Stop before a collapse whose error exceeds this, relative to the bounding-box diagonal
    /// (0: unused): the root of the quadric error with unit weights, at least the largest
    /// distance of the merged vertex to the planes of the merged triangles.
    pub max_error: f64,
    /// UMESH_SIMPLIFY_EDGE_COLLAPSE (default), UMESH_SIMPLIFY_HALF_EDGE_COLLAPSE or
    /// UMESH_SIMPLIFY_VERTEX_REMOVAL.
    pub collapse: i32,
    /// Non-zero: weight each triangle's plane by its area, in units of the mean triangle's,
    /// in the priority (the result does not depend on the mesh's units). Default 0.
    pub area_weighted: i32,
    /// Non-zero: boundary vertices never move. 0 (default): they slide along the boundary,
    /// held by boundary quadrics (under vertex removal: may be removed, the boundary running
    /// straight on between their neighbours); boundary loops are kept either way.
    pub lock_boundary: i32,
    /// Edges whose triangles meet at more than this dihedral angle (degrees) are kept like
    /// the boundary (0, the default: no features): their vertices stay on them, corners where
    /// three or more meet never move, and an open line's ends move only along it (vertex
    /// removal takes a line's vertices out along it, and may take its ends).
    pub feature_angle_deg: f64,
    /// No triangle's normal may turn by more than this, degrees, in (0, 180]. Default 60.
    pub max_normal_deviation_deg: f64,
    /// No collapse may make a smallest angle fall below this, degrees, in [0, 60), unless it
    /// already was; a vertex removal's new triangles are held to it unless the ones they
    /// replace were sharper. Default 5; 0: no shape constraint (faster, leaves some slivers).
    pub min_angle_deg: f64,
    /// Vertices that must not move, or NULL.
    pub locked_vertices: *const i32,
    /// The number of locked_vertices.
    pub num_locked_vertices: i32,
    /// Called about a hundred times with the fraction done, on the calling thread, with
    /// progress_user; returning non-zero cancels (UMESH_ERR_CANCELLED, no mesh), 0 goes on.
    /// NULL: not called.
    pub progress: Option<unsafe extern "C" fn(user: *mut std::ffi::c_void, fraction: f64) -> i32>,
    /// Passed to progress as is.
    pub progress_user: *mut std::ffi::c_void,
    /// UMESH_SIMPLIFY_QUADRIC (default) or UMESH_SIMPLIFY_DISTANCE.
    pub criterion: i32,
    /// Non-zero: a hole whose boundary has shrunk to three edges may close (one collapse joins
    /// its other two sides into an interior edge; the boundary loop goes, the genus and the
    /// components stay: a gap between surfaces that touch at a vertex never closes).
    /// 0 (default): every boundary loop is kept. Edge and half-edge collapse only, with
    /// lock_boundary 0.
    pub close_holes: i32,
    /// Non-zero: collapse in one queue over the whole mesh, in exact cost order, as
    /// umesh_simplify_progressive does (its levels equal these results). 0 (default): edge and
    /// half-edge collapses of a mesh of 8192 triangles or more (every edge of one or two
    /// triangles) run in two halves side by side, a queue each, up to near the target, and one
    /// queue over the whole finishes; the result differs only in the order of collapses, and
    /// is the same on any number of threads. On one core, one queue is about a sixth faster
    /// and peaks lower in memory (the halves are copies).
    pub single_queue: i32,
    /// How vertex removal fills its holes: UMESH_HOLE_FILL_LEAST_ERROR (default) or
    /// UMESH_HOLE_FILL_MAX_MIN_ANGLE. Vertex removal only: with another collapse, anything
    /// but the default is refused.
    pub hole_fill: i32,
}

const DEFAULT_SIMPLIFY: umesh_simplify_options = umesh_simplify_options {
    target_triangles: 0,
    target_ratio: 0.0,
    max_error: 0.0,
    collapse: UMESH_SIMPLIFY_EDGE_COLLAPSE,
    area_weighted: 0,
    lock_boundary: 0,
    feature_angle_deg: 0.0,
    max_normal_deviation_deg: 60.0,
    min_angle_deg: 5.0,
    locked_vertices: std::ptr::null(),
    num_locked_vertices: 0,
    progress: None,
    progress_user: std::ptr::null_mut(),
    criterion: UMESH_SIMPLIFY_QUADRIC,
    close_holes: 0,
    single_queue: 0,
    hole_fill: UMESH_HOLE_FILL_LEAST_ERROR,
};

/// The default options (no stop criterion yet: set one). Never fails.
#[unsafe(no_mangle)]
pub extern "C" fn umesh_simplify_options_default() -> umesh_simplify_options {
    ffi_guard_value(DEFAULT_SIMPLIFY, || DEFAULT_SIMPLIFY)
}

fn read(o: &umesh_simplify_options) -> Result<SimplifyOptions> {
    let operator = match o.collapse {
        UMESH_SIMPLIFY_EDGE_COLLAPSE => Operator::EdgeCollapse,
        UMESH_SIMPLIFY_HALF_EDGE_COLLAPSE => Operator::HalfEdgeCollapse,
        UMESH_SIMPLIFY_VERTEX_REMOVAL => Operator::VertexRemoval,
        c => {
            return Err(Error::invalid_argument(format!(
                "options->collapse is {c}, not a UMESH_SIMPLIFY_* value"
            )));
        }
    };
    let criterion = match o.criterion {
        UMESH_SIMPLIFY_QUADRIC => Criterion::Quadric,
        UMESH_SIMPLIFY_DISTANCE => Criterion::Distance,
        c => {
            return Err(Error::invalid_argument(format!(
                "options->criterion is {c}, not UMESH_SIMPLIFY_QUADRIC or UMESH_SIMPLIFY_DISTANCE"
            )));
        }
    };
    let hole_fill = match o.hole_fill {
        UMESH_HOLE_FILL_LEAST_ERROR => HoleFill::LeastError,
        UMESH_HOLE_FILL_MAX_MIN_ANGLE => HoleFill::MaxMinAngle,
        c => {
            return Err(Error::invalid_argument(format!(
                "options->hole_fill is {c}, not UMESH_HOLE_FILL_LEAST_ERROR or \
                 UMESH_HOLE_FILL_MAX_MIN_ANGLE"
            )));
        }
    };
    let target = count_arg(o.target_triangles, "options->target_triangles")?;
    // SAFETY: the caller promises num_locked_vertices ints.
    let locked = unsafe {
        index_list(
            o.locked_vertices,
            o.num_locked_vertices,
            "options->num_locked_vertices",
            "options->locked_vertices",
        )
    }?;
    Ok(SimplifyOptions {
        target_triangles: target,
        target_ratio: o.target_ratio,
        max_error: o.max_error,
        operator,
        area_weighted: o.area_weighted != 0,
        criterion,
        hole_fill,
        lock_boundary: o.lock_boundary != 0,
        close_holes: o.close_holes != 0,
        feature_angle_deg: o.feature_angle_deg,
        max_normal_deviation_deg: o.max_normal_deviation_deg,
        min_angle_deg: o.min_angle_deg,
        locked,
        single_queue: o.single_queue != 0,
    })
}

/// Simplifies a mesh by quadric-error edge collapses until the target count, ratio or error is
/// reached. Every collapse keeps the mesh valid: the link condition (the graph stays simple and
/// manifold), no fold-over beyond max_normal_deviation_deg, no triangle facing against the
/// input (the input triangle it descends from, or the input normals gathered at its corners,
/// each more than 90 degrees away), no two neighbouring triangles around the merged vertex
/// folding sharper than 100 degrees where they did not before, no degenerate triangle, genus
/// unchanged, and boundary loops too unless close_holes lets three-edge holes close; boundary,
/// feature and locked vertices are kept as the options say. Vertices of non-manifold edges and
/// pinch vertices are never moved. Degenerate caps of the input (a corner exactly inside the
/// opposite side) are flipped away first (the side to the vertex across), which leaves the
/// surface as it was (edge and half-edge collapse).
///
/// input: read, not changed. options: must not be NULL (a stop criterion is needed).
/// out: receives a new mesh owned by the caller (umesh_mesh_free), NULL on failure; its
///      vertices are the surviving input vertices in input order (umesh_mesh_vertex_origin),
///      and umesh_mesh_simplification_error gives the error reached.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (NULL arguments, no stop criterion, a ratio
/// outside [0, 1], a negative or non-finite error or angle, a feature angle above 180, an
/// unknown collapse, a locked vertex out of range, close_holes with vertex removal or
/// lock_boundary), UMESH_ERR_CANCELLED (the progress callback returned non-zero). Thread-safe:
/// the input is only read. On an input of 50 000 triangles or more, the setup and the first
/// pricing run on as many threads as the process may run at once (the environment variable
/// UMESH_NUM_THREADS, read at the first such call, sets their number), and from 8192 triangles
/// edge and half-edge collapses run in two halves side by side on two threads, the setup shared
/// out too (unless single_queue); the threads start and end within the call (where the system
/// starts no more, their work runs on the calling thread), and the progress callback is called
/// on the calling thread only. The result is the same, bit for bit, whatever their number.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_simplify(
    input: *const umesh_mesh,
    options: *const umesh_simplify_options,
    out: *mut *mut umesh_mesh,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        unsafe { out.write(std::ptr::null_mut()) };
        // SAFETY: NULL or a live handle.
        let h = unsafe { handle_ref(input, "input") }?;
        non_null(options, "options")?;
        let raw_options = unsafe { options.read_unaligned() };
        let o = read(&raw_options)?;
        let s = match raw_options.progress {
            // SAFETY: the caller's callback, called as its documentation says.
            Some(f) => simplify_with_progress(&h.mesh, &o, &mut |x| unsafe {
                f(raw_options.progress_user, x) == 0
            })?,
            None => simplify(&h.mesh, &o)?,
        };
        let raw = umesh_mesh::into_raw(s.mesh);
        // SAFETY: just made.
        unsafe {
            (*raw).simplified = Some(Origins {
                error: s.error,
                vertices: s.vertex_origin.iter().map(|&v| v as i32).collect(),
                triangles: s.triangle_origin.iter().map(|&t| t as i32).collect(),
            });
            out.write(raw);
        }
        Ok(())
    })
}

/// The error a mesh from umesh_simplify reached, relative to the input's bounding-box
/// diagonal (the largest over its collapses); -1 for other meshes or NULL. Leaves the last
/// error unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_simplification_error(mesh: *const umesh_mesh) -> f64 {
    ffi_guard_value(-1.0, || {
        unsafe { mesh.as_ref() }
            .and_then(|h| h.simplified.as_ref())
            .map_or(-1.0, |s| s.error)
    })
}

/// A borrowed view of the input vertex each vertex of a mesh from umesh_simplify comes from
/// (num_vertices ints; -1 for a vertex added since by umesh_delaunay_insert), valid until the
/// mesh is changed or freed; NULL for other meshes.
/// Leaves the last error unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_vertex_origin(mesh: *const umesh_mesh) -> *const i32 {
    ffi_guard_value(std::ptr::null(), || {
        unsafe { mesh.as_ref() }
            .and_then(|h| h.simplified.as_ref())
            .map_or(std::ptr::null(), |s| s.vertices.as_ptr())
    })
}

/// A borrowed view of the input triangle each triangle of a mesh from umesh_simplify descends
/// from (num_triangles ints: it kept that triangle's place and orientation, so per-triangle
/// data carries over), valid until the mesh is changed or freed; NULL for other meshes and
/// after umesh_delaunay_insert or a umesh_make_delaunay that flipped. Leaves the last error unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_triangle_origin(mesh: *const umesh_mesh) -> *const i32 {
    ffi_guard_value(std::ptr::null(), || {
        unsafe { mesh.as_ref() }
            .and_then(|h| {
                h.simplified
                    .as_ref()
                    .filter(|s| s.triangles.len() == h.mesh.num_triangles())
            })
            .map_or(std::ptr::null(), |s| s.triangles.as_ptr())
    })
}

/// A progressive mesh from umesh_simplify_progressive.
pub struct umesh_progressive {
    inner: crate::simplify::Progressive,
}

/// Simplifies as far as the options allow (their targets are not used; max_error, when set,
/// bounds the run) and records every collapse, so that umesh_progressive_extract gives any
/// level in between.
///
/// input: read, not changed. options: NULL for umesh_simplify_options_default().
/// out: receives a new record owned by the caller (umesh_progressive_free), NULL on failure.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (NULL input or out, bad options as for
/// umesh_simplify). Thread-safe: the input is only read; threads as for umesh_simplify.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_simplify_progressive(
    input: *const umesh_mesh,
    options: *const umesh_simplify_options,
    out: *mut *mut umesh_progressive,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        unsafe { out.write(std::ptr::null_mut()) };
        let h = unsafe { handle_ref(input, "input") }?;
        let raw = if options.is_null() {
            DEFAULT_SIMPLIFY
        } else {
            unsafe { options.read_unaligned() }
        };
        let o = read(&raw)?;
        let p = crate::simplify::simplify_progressive(&h.mesh, &o)?;
        unsafe { out.write(Box::into_raw(Box::new(umesh_progressive { inner: p }))) };
        Ok(())
    })
}

/// The level of a progressive mesh that umesh_simplify with target_triangles = num_triangles
/// (and the same options) gives, in time linear in its size; num_triangles at or above the
/// input's count gives the input (its degenerate caps flipped away, as umesh_simplify does
/// first), below the coarsest level's count the coarsest level.
///
/// out: receives a new mesh owned by the caller (umesh_mesh_free), NULL on failure.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (NULL arguments, num_triangles < 0).
/// Thread-safe.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_progressive_extract(
    progressive: *const umesh_progressive,
    num_triangles: i32,
    out: *mut *mut umesh_mesh,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        unsafe { out.write(std::ptr::null_mut()) };
        non_null(progressive, "progressive")?;
        let n = count_arg(num_triangles, "num_triangles")?;
        let m = unsafe { &(*progressive).inner }.extract(n);
        unsafe { out.write(umesh_mesh::into_raw(m)) };
        Ok(())
    })
}

/// The triangle count of the coarsest level (0 for NULL). Leaves the last error unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_progressive_min_triangles(
    progressive: *const umesh_progressive,
) -> i32 {
    ffi_guard_value(0, || {
        unsafe { progressive.as_ref() }.map_or(0, |p| p.inner.min_triangles() as i32)
    })
}

/// Releases a progressive mesh; NULL is a no-op. Never fails.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_progressive_free(progressive: *mut umesh_progressive) {
    // SAFETY: NULL or a handle from this library, released once by the caller's contract.
    ffi_guard_value((), || unsafe { super::guard::release(progressive) })
}
