//! The Voronoi diagram handle.

use super::guard::{count_arg, ffi_guard, ffi_guard_value, input_slice, non_null, view_or_null};
use super::status::umesh_status;
use crate::delaunay::voronoi::{Clip, VoronoiEdge, voronoi};
use crate::error::{Error, Result};
use crate::mesh::NONE;

/// umesh_voronoi_options.clip: no clipping; hull sites have unbounded cells.
pub const UMESH_VORONOI_CLIP_NONE: i32 = 0;
/// umesh_voronoi_options.clip: clip every cell to options.clip_box.
pub const UMESH_VORONOI_CLIP_BOX: i32 = 1;
/// umesh_voronoi_options.clip: clip every cell to the convex hull of the points.
pub const UMESH_VORONOI_CLIP_HULL: i32 = 2;
/// umesh_voronoi_options.clip: clip every cell to the simple polygon options.polygon.
pub const UMESH_VORONOI_CLIP_POLYGON: i32 = 3;

/// Options of umesh_voronoi(); fill with umesh_voronoi_options_default().
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct umesh_voronoi_options {
    /// One of UMESH_VORONOI_CLIP_*; default UMESH_VORONOI_CLIP_NONE.
    pub clip: i32,
    /// For UMESH_VORONOI_CLIP_BOX: xmin, ymin, xmax, ymax.
    pub clip_box: [f64; 4],
    /// For UMESH_VORONOI_CLIP_POLYGON: 2*polygon_count doubles, a simple polygon in either
    /// orientation; read during the call only.
    pub polygon: *const f64,
    /// The number of polygon vertices.
    pub polygon_count: i32,
}

/// An opaque Voronoi diagram owned by the caller; release with umesh_voronoi_free.
pub struct umesh_voronoi_diagram {
    vertices: Vec<f64>,
    edges: Vec<i32>,
    rays: Vec<f64>,
    offsets: Vec<i32>,
    cells: Vec<i32>,
    bounded: Vec<i32>,
}

impl umesh_voronoi_diagram {
    /// The C-side arrays of a diagram (ints for indices, -1 for NONE; a direction per edge).
    pub(crate) fn new(
        vertices: &[[f64; 2]],
        edges: &[VoronoiEdge],
        rays: &[(u32, [f64; 2])],
        offsets: &[u32],
        cells: &[u32],
        bounded: &[bool],
    ) -> Self {
        let to_i = |x: u32| if x == NONE { -1 } else { x as i32 };
        let mut r = vec![0.0; 2 * edges.len()];
        for &(e, dir) in rays {
            r[2 * e as usize..2 * e as usize + 2].copy_from_slice(&dir);
        }
        umesh_voronoi_diagram {
            vertices: vertices.as_flattened().to_vec(),
            edges: edges
                .iter()
                .flat_map(|e| [to_i(e.sites[0]), to_i(e.sites[1]), to_i(e.from), to_i(e.to)])
                .collect(),
            rays: r,
            offsets: offsets.iter().map(|&o| o as i32).collect(),
            cells: cells.iter().map(|&c| c as i32).collect(),
            bounded: bounded.iter().map(|&b| b as i32).collect(),
        }
    }
}

const DEFAULT_OPTIONS: umesh_voronoi_options = umesh_voronoi_options {
    clip: UMESH_VORONOI_CLIP_NONE,
    clip_box: [0.0; 4],
    polygon: std::ptr::null(),
    polygon_count: 0,
};

/// The default options: no clipping. Never fails.
#[unsafe(no_mangle)]
pub extern "C" fn umesh_voronoi_options_default() -> umesh_voronoi_options {
    ffi_guard_value(DEFAULT_OPTIONS, || DEFAULT_OPTIONS)
}

fn read_clip(o: *const umesh_voronoi_options) -> Result<Clip> {
    // SAFETY: NULL or a readable options struct.
    let Some(o) = (unsafe { o.as_ref() }) else {
        return Ok(Clip::None);
    };
    Ok(match o.clip {
        UMESH_VORONOI_CLIP_NONE => Clip::None,
        UMESH_VORONOI_CLIP_BOX => Clip::Box(o.clip_box),
        UMESH_VORONOI_CLIP_HULL => Clip::Hull,
        UMESH_VORONOI_CLIP_POLYGON => {
            let k = count_arg(o.polygon_count, "options->polygon_count")?;
            // SAFETY: the caller promises 2*polygon_count doubles.
            let xy = unsafe { input_slice(o.polygon, 2 * k, "options->polygon") }?;
            Clip::Polygon(xy.chunks_exact(2).map(|c| [c[0], c[1]]).collect())
        }
        c => {
            return Err(Error::invalid_argument(format!(
                "options->clip is {c}, not a UMESH_VORONOI_CLIP_* value"
            )));
        }
    })
}

/// The Voronoi diagram of a planar point set, the dual of its Delaunay triangulation.
///
/// xy: 2*num_points doubles; read, not retained. options: NULL for no clipping.
/// out: receives a new diagram owned by the caller (release with umesh_voronoi_free), NULL on
///      failure. Vertices are the circumcentres of the Delaunay triangles, then (when clipped)
///      the points where cells meet the clip boundary; edges are one per Delaunay edge, a ray
///      for hull edges; cells are counter-clockwise polygons, one per input point, duplicates
///      sharing the cell of the point they repeat. Clipped, every cell is a closed polygon
///      (possibly empty); unclipped, a hull site's cell is its chain of finite vertices.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (xy or out NULL, num_points < 0, an unknown
/// clip), UMESH_ERR_INVALID_INPUT (a NaN or infinite coordinate, named; collinear points; an
/// empty box; a polygon with fewer than 3 vertices, a non-finite vertex or no area).
/// Reentrant.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_voronoi(
    xy: *const f64,
    num_points: i32,
    options: *const umesh_voronoi_options,
    out: *mut *mut umesh_voronoi_diagram,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        let result = (|| {
            let n = count_arg(num_points, "num_points")?;
            // SAFETY: the caller promises 2*num_points doubles.
            let xy = unsafe { input_slice(xy, 2 * n, "xy") }?;
            let v = voronoi(xy, &read_clip(options)?)?;
            Ok(umesh_voronoi_diagram::new(
                &v.vertices,
                &v.edges,
                &v.rays,
                &v.cell_offsets,
                &v.cell_vertices,
                &v.bounded,
            ))
        })();
        match result {
            Ok(v) => {
                // SAFETY: `out` is non-NULL.
                unsafe { out.write(Box::into_raw(Box::new(v))) };
                Ok(())
            }
            Err(e) => {
                unsafe { out.write(std::ptr::null_mut()) };
                Err(e)
            }
        }
    })
}

/// Releases a diagram; NULL is a no-op. Its views become invalid.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_voronoi_free(diagram: *mut umesh_voronoi_diagram) {
    // SAFETY: NULL or a handle from this library, released once by the caller's contract.
    ffi_guard_value((), || unsafe { super::guard::release(diagram) })
}

/// The number of Voronoi vertices (0 for NULL).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_voronoi_num_vertices(diagram: *const umesh_voronoi_diagram) -> i32 {
    // SAFETY: NULL or a live diagram.
    ffi_guard_value(0, || {
        unsafe { diagram.as_ref() }.map_or(0, |d| (d.vertices.len() / 2) as i32)
    })
}

/// A borrowed view of the vertices: 2*num_vertices doubles, valid until the diagram is freed;
/// NULL for NULL or when there are none.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_voronoi_vertices(
    diagram: *const umesh_voronoi_diagram,
) -> *const f64 {
    // SAFETY: NULL or a live diagram.
    ffi_guard_value(std::ptr::null(), || {
        unsafe { diagram.as_ref() }.map_or(std::ptr::null(), |d| view_or_null(&d.vertices))
    })
}

/// The number of edges, one per Delaunay edge (0 for NULL).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_voronoi_num_edges(diagram: *const umesh_voronoi_diagram) -> i32 {
    // SAFETY: NULL or a live diagram.
    ffi_guard_value(0, || {
        unsafe { diagram.as_ref() }.map_or(0, |d| (d.edges.len() / 4) as i32)
    })
}

/// A borrowed view of the edges: 4 int32_t per edge, the two sites it separates, the vertex
/// it starts at and the vertex it ends at (-1 for a ray, whose direction is in
/// umesh_voronoi_ray_directions). Valid until the diagram is freed; NULL for NULL or none.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_voronoi_edges(diagram: *const umesh_voronoi_diagram) -> *const i32 {
    // SAFETY: NULL or a live diagram.
    ffi_guard_value(std::ptr::null(), || {
        unsafe { diagram.as_ref() }.map_or(std::ptr::null(), |d| view_or_null(&d.edges))
    })
}

/// A borrowed view of 2 doubles per edge: a ray's unit direction, (0, 0) for a finite edge.
/// Valid until the diagram is freed; NULL for NULL or none.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_voronoi_ray_directions(
    diagram: *const umesh_voronoi_diagram,
) -> *const f64 {
    // SAFETY: NULL or a live diagram.
    ffi_guard_value(std::ptr::null(), || {
        unsafe { diagram.as_ref() }.map_or(std::ptr::null(), |d| view_or_null(&d.rays))
    })
}

/// A borrowed view of num_points + 1 offsets: the cell of site i is
/// cell_vertices[offsets[i] .. offsets[i + 1]]. Valid until the diagram is freed; NULL for NULL.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_voronoi_cell_offsets(
    diagram: *const umesh_voronoi_diagram,
) -> *const i32 {
    // SAFETY: NULL or a live diagram.
    ffi_guard_value(std::ptr::null(), || {
        unsafe { diagram.as_ref() }.map_or(std::ptr::null(), |d| d.offsets.as_ptr())
    })
}

/// A borrowed view of the cells' vertex indices, counter-clockwise per cell. Valid until the
/// diagram is freed; NULL for NULL or when empty.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_voronoi_cell_vertices(
    diagram: *const umesh_voronoi_diagram,
) -> *const i32 {
    // SAFETY: NULL or a live diagram.
    ffi_guard_value(std::ptr::null(), || {
        unsafe { diagram.as_ref() }.map_or(std::ptr::null(), |d| view_or_null(&d.cells))
    })
}

/// A borrowed view of one int32_t per site: 1 when its cell is bounded (always once clipped),
/// 0 for the unbounded cells of hull sites. Valid until the diagram is freed; NULL for NULL or
/// no sites.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_voronoi_cell_bounded(
    diagram: *const umesh_voronoi_diagram,
) -> *const i32 {
    // SAFETY: NULL or a live diagram.
    ffi_guard_value(std::ptr::null(), || {
        unsafe { diagram.as_ref() }.map_or(std::ptr::null(), |d| view_or_null(&d.bounded))
    })
}
