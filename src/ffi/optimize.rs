//! Mesh optimisation through C.

use super::guard::{count_arg, ffi_guard, ffi_guard_value, index_list};
use super::mesh::handle_mut;
use super::mesh::umesh_mesh;
use super::status::umesh_status;
use crate::error::{Error, Result};
use crate::optimize::{OptimizeOptions, Smoothing, SwapCriterion, optimize};
use std::collections::HashSet;

/// umesh_optimize_options.swap: no edge swaps.
pub const UMESH_SWAP_NONE: i32 = 0;
/// umesh_optimize_options.swap: planar meshes, the in-circle test (to Delaunay).
pub const UMESH_SWAP_DELAUNAY: i32 = 1;
/// umesh_optimize_options.swap: the smaller smallest angle of the two triangles must grow.
pub const UMESH_SWAP_MAX_MIN_ANGLE: i32 = 2;
/// umesh_optimize_options.swap: the angle between the two normals must shrink.
pub const UMESH_SWAP_DIHEDRAL: i32 = 3;
/// umesh_optimize_options.swap: the valences' deviation from 6 (4 on the boundary) must shrink,
/// and neither new triangle's smallest angle may fall below 20 degrees unless the pair's
/// smallest angle grows.
pub const UMESH_SWAP_VALENCE: i32 = 4;

/// umesh_optimize_options.smoothing: none.
pub const UMESH_SMOOTH_NONE: i32 = 0;
/// umesh_optimize_options.smoothing: Laplacian (half a step to the neighbours' mean).
pub const UMESH_SMOOTH_LAPLACIAN: i32 = 1;
/// umesh_optimize_options.smoothing: Taubin's shrink-free lambda|mu steps.
pub const UMESH_SMOOTH_TAUBIN: i32 = 2;
/// umesh_optimize_options.smoothing: tangential steps projected back onto the input surface; a
/// vertex with a triangle facing at a right angle or more from its normal (a bent tip; triangles
/// under a quarter of the fan's mean area aside) stays.
pub const UMESH_SMOOTH_TANGENTIAL: i32 = 3;

/// Options of umesh_optimize(); fill with umesh_optimize_options_default().
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct umesh_optimize_options {
    /// A UMESH_SWAP_* value (default UMESH_SWAP_MAX_MIN_ANGLE).
    pub swap: i32,
    /// A UMESH_SMOOTH_* value (default UMESH_SMOOTH_NONE).
    pub smoothing: i32,
    /// Smoothing rounds, at least 1 with a smoothing (default 0).
    pub smoothing_iterations: i32,
    /// Edges sharper than this dihedral angle (degrees) are kept and their vertices fixed
    /// (default 0: no features). Boundary vertices never move.
    pub feature_angle_deg: f64,
    /// No swap may turn a triangle's normal by more than this, degrees (default 60).
    pub max_normal_deviation_deg: f64,
    /// Vertices smoothing must not move, or NULL.
    pub locked_vertices: *const i32,
    /// The number of locked_vertices.
    pub num_locked_vertices: i32,
}

const DEFAULT_OPTIMIZE: umesh_optimize_options = umesh_optimize_options {
    swap: UMESH_SWAP_MAX_MIN_ANGLE,
    smoothing: UMESH_SMOOTH_NONE,
    smoothing_iterations: 0,
    feature_angle_deg: 0.0,
    max_normal_deviation_deg: 60.0,
    locked_vertices: std::ptr::null(),
    num_locked_vertices: 0,
};

/// The default options: max-min-angle swaps, no smoothing. Never fails.
#[unsafe(no_mangle)]
pub extern "C" fn umesh_optimize_options_default() -> umesh_optimize_options {
    ffi_guard_value(DEFAULT_OPTIMIZE, || DEFAULT_OPTIMIZE)
}

fn read(o: &umesh_optimize_options) -> Result<OptimizeOptions> {
    let swap = match o.swap {
        UMESH_SWAP_NONE => None,
        UMESH_SWAP_DELAUNAY => Some(SwapCriterion::Delaunay),
        UMESH_SWAP_MAX_MIN_ANGLE => Some(SwapCriterion::MaxMinAngle),
        UMESH_SWAP_DIHEDRAL => Some(SwapCriterion::DihedralSmoothness),
        UMESH_SWAP_VALENCE => Some(SwapCriterion::Valence),
        s => {
            return Err(Error::invalid_argument(format!(
                "options->swap is {s}, not a UMESH_SWAP_* value"
            )));
        }
    };
    let smoothing = match o.smoothing {
        UMESH_SMOOTH_NONE => None,
        UMESH_SMOOTH_LAPLACIAN => Some(Smoothing::Laplacian),
        UMESH_SMOOTH_TAUBIN => Some(Smoothing::Taubin),
        UMESH_SMOOTH_TANGENTIAL => Some(Smoothing::Tangential),
        s => {
            return Err(Error::invalid_argument(format!(
                "options->smoothing is {s}, not a UMESH_SMOOTH_* value"
            )));
        }
    };
    let iterations = count_arg(o.smoothing_iterations, "options->smoothing_iterations")?;
    // SAFETY: the caller promises num_locked_vertices ints.
    let locked = unsafe {
        index_list(
            o.locked_vertices,
            o.num_locked_vertices,
            "options->num_locked_vertices",
            "options->locked_vertices",
        )
    }?;
    Ok(OptimizeOptions {
        swap,
        smoothing,
        smoothing_iterations: iterations,
        feature_angle_deg: o.feature_angle_deg,
        max_normal_deviation_deg: o.max_normal_deviation_deg,
        locked,
    })
}

/// Improves a mesh in place: edge swaps that lower the chosen cost until none does (never one
/// that makes the graph non-simple, folds a triangle over or swaps a boundary, feature or
/// constrained segment edge), then smoothing with the boundary and features fixed (on planar
/// meshes no move turns a triangle over). Vertex numbering is kept; triangles are rewritten.
///
/// mesh: changed in place. options: NULL for umesh_optimize_options_default().
/// num_swaps: if not NULL, receives the number of swaps.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh NULL, an unknown option value, a
/// negative count, a smoothing with no rounds, Delaunay swaps on a 3D mesh, a feature angle
/// outside [0, 180], a deviation outside (0, 180], a locked vertex out of range),
/// UMESH_ERR_TOPOLOGY (a non-manifold or inconsistently oriented mesh, with the edge named).
/// The mesh is unchanged on failure; borrowed views of it are invalid after a success. Not
/// thread-safe for the same mesh.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_optimize(
    mesh: *mut umesh_mesh,
    options: *const umesh_optimize_options,
    num_swaps: *mut i64,
) -> umesh_status {
    ffi_guard(|| {
        // SAFETY: NULL or a live handle used by this thread alone.
        let h = unsafe { handle_mut(mesh, "mesh") }?;
        let raw = if options.is_null() {
            DEFAULT_OPTIMIZE
        } else {
            unsafe { options.read_unaligned() }
        };
        let o = read(&raw)?;
        let mut segments: HashSet<(i32, i32)> = h
            .constrained
            .as_ref()
            .map(|c| c.edges.chunks_exact(2).map(|e| (e[0], e[1])).collect())
            .unwrap_or_default();
        segments.extend(super::surface::marker_boundaries(h));
        let protected = |a: u32, b: u32| {
            let (a, b) = (a.min(b) as i32, a.max(b) as i32);
            segments.contains(&(a, b))
        };
        let swaps = optimize(&mut h.mesh, &o, &protected)?;
        // Region attributes stay right: regions are bounded by segments, which are never
        // swapped, so both triangles of a swap lie in one region. Triangle origins do not.
        if swaps > 0 {
            if let Some(s) = h.simplified.as_mut() {
                s.triangles.clear();
            }
        }
        if !num_swaps.is_null() {
            unsafe { num_swaps.write_unaligned(swaps as i64) };
        }
        Ok(())
    })
}

/// Isotropic remeshing towards edges of target_edge_length: splits of edges longer than 4/3 of
/// it, collapses of edges shorter than 4/5 of it (none making an edge longer than 4/3),
/// valence swaps, tangential relaxation and projection back onto the input surface, repeated
/// `iterations` times. Boundary vertices stay and boundary loops, genus and orientation are
/// kept.
///
/// mesh: read, not changed. out: receives a new mesh owned by the caller (umesh_mesh_free), NULL
/// on failure.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh or out NULL, a target length that is
/// not positive and finite or so short that the surface's area in equilateral triangles of it
/// exceeds INT32_MAX, iterations < 1), UMESH_ERR_TOPOLOGY (a non-manifold or inconsistently
/// oriented mesh, with the edge named). Thread-safe: the input is only read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_remesh(
    mesh: *const umesh_mesh,
    target_edge_length: f64,
    iterations: i32,
    out: *mut *mut umesh_mesh,
) -> umesh_status {
    ffi_guard(|| {
        super::guard::non_null(out, "out")?;
        unsafe { out.write(std::ptr::null_mut()) };
        // SAFETY: NULL or a live handle.
        let m = unsafe { super::mesh::mesh_ref(mesh, "mesh") }?;
        let n = count_arg(iterations, "iterations")?;
        let r = crate::optimize::remesh(m, target_edge_length, n, 0.0)?;
        unsafe { out.write(umesh_mesh::into_raw(r)) };
        Ok(())
    })
}
