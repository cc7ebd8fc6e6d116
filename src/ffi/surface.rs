//! File formats by name, markers, welding, repair and quality statistics.

use super::guard::{
    count_arg, ffi_guard, ffi_guard_value, input_slice, non_null, put_view, view_or_null,
};
use super::mesh::{handle_mut, handle_ref, mesh_ref, umesh_mesh};
use super::status::umesh_status;
use crate::error::{Error, Result};
use crate::io::{Format, Labels};
use crate::mesh::{quality, repair, weld};
use std::ffi::c_char;

/// A mesh file format (the values of umesh_mesh_read_format and umesh_mesh_write_format).
pub type umesh_format = i32;
/// Geomview OFF (ASCII written; ASCII and binary read).
pub const UMESH_FORMAT_OFF: umesh_format = 0;
/// Wavefront OBJ.
pub const UMESH_FORMAT_OBJ: umesh_format = 1;
/// Binary STL (single-precision coordinates); reading welds equal positions.
pub const UMESH_FORMAT_STL_BINARY: umesh_format = 2;
/// ASCII STL.
pub const UMESH_FORMAT_STL_ASCII: umesh_format = 3;
/// Binary little-endian PLY.
pub const UMESH_FORMAT_PLY_BINARY_LE: umesh_format = 4;
/// Binary big-endian PLY.
pub const UMESH_FORMAT_PLY_BINARY_BE: umesh_format = 5;
/// ASCII PLY.
pub const UMESH_FORMAT_PLY_ASCII: umesh_format = 6;
/// Triangle's .node + .ele (+ .poly for marked edges), planar meshes.
pub const UMESH_FORMAT_TRIANGLE: umesh_format = 7;
/// Gmsh MSH 4.1 ASCII.
pub const UMESH_FORMAT_MSH41_ASCII: umesh_format = 8;
/// Gmsh MSH 4.1 binary.
pub const UMESH_FORMAT_MSH41_BINARY: umesh_format = 9;
/// Gmsh MSH 2.2 ASCII.
pub const UMESH_FORMAT_MSH22_ASCII: umesh_format = 10;
/// Gmsh MSH 2.2 binary.
pub const UMESH_FORMAT_MSH22_BINARY: umesh_format = 11;
/// Legacy VTK unstructured grid, binary.
pub const UMESH_FORMAT_VTK_BINARY: umesh_format = 12;
/// Legacy VTK unstructured grid, ASCII.
pub const UMESH_FORMAT_VTK_ASCII: umesh_format = 13;
/// Legacy VTK polydata, binary.
pub const UMESH_FORMAT_VTK_POLYDATA_BINARY: umesh_format = 14;
/// Legacy VTK polydata, ASCII.
pub const UMESH_FORMAT_VTK_POLYDATA_ASCII: umesh_format = 15;
/// VTK XML unstructured grid, base64 binary arrays (written only).
pub const UMESH_FORMAT_VTU_BINARY: umesh_format = 16;
/// VTK XML unstructured grid, ASCII arrays (written only).
pub const UMESH_FORMAT_VTU_ASCII: umesh_format = 17;
/// CGNS (when the library is built with CGNS support).
pub const UMESH_FORMAT_CGNS: umesh_format = 18;
/// VRML 1.0 / 2.0 (read only).
pub const UMESH_FORMAT_VRML: umesh_format = 19;
/// Open Inventor ASCII (read only).
pub const UMESH_FORMAT_INVENTOR: umesh_format = 20;

fn format_arg(f: umesh_format) -> Result<Format> {
    usize::try_from(f)
        .ok()
        .and_then(|i| Format::ALL.get(i).copied())
        .ok_or_else(|| {
            Error::invalid_argument(format!(
                "argument 'format' is {f}; it must be a UMESH_FORMAT_ value (0..={})",
                Format::ALL.len() - 1
            ))
        })
}

/// Reads a mesh file in an explicit format, whatever its extension (encodings are detected
/// from the content). Markers in the file are kept (see umesh_mesh_vertex_markers).
///
/// path: NUL-terminated; for UMESH_FORMAT_TRIANGLE the .ele or .node file (the others are
///       found beside it). out: receives a new mesh owned by the caller (umesh_mesh_free), NULL
///       on failure.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (path or out NULL, a bad format value, a
/// format umesh only writes, CGNS in a library built without it), UMESH_ERR_IO, UMESH_ERR_PARSE
/// (the message gives the path and the line or byte offset), UMESH_ERR_LIMIT. Reentrant.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_read_format(
    path: *const c_char,
    format: umesh_format,
    out: *mut *mut umesh_mesh,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        unsafe { out.write(std::ptr::null_mut()) };
        // SAFETY: the caller's string.
        let path = unsafe { super::io::path_arg(path) }?;
        let f = format_arg(format)?;
        let file = crate::io::read_file_format(path, f)?;
        unsafe { out.write(super::io::file_handle(file)) };
        Ok(())
    })
}

/// Writes a mesh file in an explicit format, whatever the extension, with the mesh's markers
/// where the format has a place for them (Triangle, MSH, VTK, VTU, CGNS). A mesh from
/// umesh_triangulate without markers of its own writes its constrained edges with their
/// segment markers.
///
/// mesh: read, not changed. path: NUL-terminated; an existing file is replaced.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh or path NULL, a bad format value, a
/// read-only format, a 3D mesh as UMESH_FORMAT_TRIANGLE), UMESH_ERR_IO (a partial file is
/// removed). Thread-safe: the mesh is only read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_write_format(
    mesh: *const umesh_mesh,
    path: *const c_char,
    format: umesh_format,
) -> umesh_status {
    ffi_guard(|| {
        let h = unsafe { handle_ref(mesh, "mesh") }?;
        let path = unsafe { super::io::path_arg(path) }?;
        let f = format_arg(format)?;
        crate::io::write_file(&h.mesh, &labels_of(h), path, f)
    })
}

/// The labels a handle writes: its own, or a triangulation's constrained edges.
pub(crate) fn labels_of(h: &umesh_mesh) -> Labels {
    if !h.labels.is_empty() {
        return h.labels.clone();
    }
    let mut l = Labels::default();
    if let Some(c) = &h.constrained {
        for (e, &m) in c.edges.chunks_exact(2).zip(&c.markers) {
            l.edges.push([e[0] as u32, e[1] as u32]);
            l.edge_markers.push(m);
        }
    }
    l
}

/// A borrowed view of one int32_t marker per vertex (Triangle boundary markers, VTK point
/// markers), or NULL when the mesh has none or mesh is NULL. Valid until the mesh is changed
/// or freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_vertex_markers(mesh: *const umesh_mesh) -> *const i32 {
    ffi_guard_value(std::ptr::null(), || {
        unsafe { mesh.as_ref() }
            .map_or(std::ptr::null(), |h| view_or_null(&h.labels.vertex_markers))
    })
}

/// A borrowed view of one int32_t marker per triangle (Gmsh physical tags, Triangle region
/// attributes, CGNS regions), or NULL when the mesh has none or mesh is NULL. Valid until the
/// mesh is changed or freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_triangle_markers(mesh: *const umesh_mesh) -> *const i32 {
    ffi_guard_value(std::ptr::null(), || {
        unsafe { mesh.as_ref() }.map_or(std::ptr::null(), |h| {
            view_or_null(&h.labels.triangle_markers)
        })
    })
}

/// The number of marked edges (Gmsh lines, Triangle segments, CGNS boundary elements); 0 when
/// mesh is NULL.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_num_marked_edges(mesh: *const umesh_mesh) -> i32 {
    ffi_guard_value(0, || {
        unsafe { mesh.as_ref() }.map_or(0, |h| h.labels.edges.len() as i32)
    })
}

/// Borrowed views of the marked edges: 2 vertex indices per edge, and one marker per edge
/// (either pointer may be NULL when not wanted). Both become NULL when there are none. Valid
/// until the mesh is changed or freed.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh NULL). Thread-safe.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_marked_edges(
    mesh: *const umesh_mesh,
    edges: *mut *const i32,
    markers: *mut *const i32,
) -> umesh_status {
    ffi_guard(|| {
        let h = unsafe { handle_ref(mesh, "mesh") }?;
        let l = &h.labels;
        // SAFETY: NULL or the caller's writable pointers.
        unsafe {
            // Vertex indices stay below 2^31 (the ABI limit), so the u32 pairs read as int32_t.
            put_view(edges.cast::<*const u32>(), l.edges.as_flattened());
            put_view(markers, &l.edge_markers);
        }
        Ok(())
    })
}

/// Sets (copies) one marker per vertex; count must be the vertex count, or 0 with markers NULL
/// to remove them.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh NULL, markers NULL with count > 0, a
/// count that is neither 0 nor the vertex count); the mesh is unchanged on failure.
/// Not thread-safe for the same mesh.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_set_vertex_markers(
    mesh: *mut umesh_mesh,
    markers: *const i32,
    count: i32,
) -> umesh_status {
    ffi_guard(|| {
        let h = unsafe { handle_mut(mesh, "mesh") }?;
        let v = unsafe { marker_arg(markers, count, h.mesh.num_vertices(), "vertex") }?;
        h.labels.vertex_markers = v;
        Ok(())
    })
}

/// Sets (copies) one marker per triangle; count must be the triangle count, or 0 with markers
/// NULL to remove them. Errors as umesh_mesh_set_vertex_markers. Not thread-safe for the same
/// mesh.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_set_triangle_markers(
    mesh: *mut umesh_mesh,
    markers: *const i32,
    count: i32,
) -> umesh_status {
    ffi_guard(|| {
        let h = unsafe { handle_mut(mesh, "mesh") }?;
        let v = unsafe { marker_arg(markers, count, h.mesh.num_triangles(), "triangle") }?;
        h.labels.triangle_markers = v;
        Ok(())
    })
}

unsafe fn marker_arg(markers: *const i32, count: i32, n: usize, what: &str) -> Result<Vec<i32>> {
    let c = count_arg(count, "count")?;
    if c != 0 && c != n {
        return Err(Error::invalid_argument(format!(
            "argument 'count' is {c}; it must be 0 or the {what} count {n}"
        )));
    }
    // SAFETY: the caller promises `count` ints.
    Ok(unsafe { input_slice(markers, c, "markers") }?.to_vec())
}

/// Sets (copies) the marked edges: 2 vertex indices per edge and one marker per edge; count 0
/// (pointers may be NULL) removes them.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh NULL, count < 0, a NULL array with
/// count > 0), UMESH_ERR_INVALID_INPUT (an index out of range or an edge from a vertex to
/// itself, named); the mesh is unchanged on failure. Not thread-safe for the same mesh.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_set_marked_edges(
    mesh: *mut umesh_mesh,
    edges: *const i32,
    markers: *const i32,
    count: i32,
) -> umesh_status {
    ffi_guard(|| {
        let h = unsafe { handle_mut(mesh, "mesh") }?;
        let n = count_arg(count, "count")?;
        let e = unsafe { input_slice(edges, 2 * n, "edges") }?;
        let m = unsafe { input_slice(markers, n, "markers") }?;
        let nv = h.mesh.num_vertices();
        let mut list = Vec::with_capacity(n);
        for (i, p) in e.chunks_exact(2).enumerate() {
            if p.iter().any(|&v| v < 0 || v as usize >= nv) || p[0] == p[1] {
                return Err(Error::invalid_input(format!(
                    "edges[{i}] = ({}, {}) is not an edge between two of the {nv} vertices",
                    p[0], p[1]
                )));
            }
            list.push([p[0] as u32, p[1] as u32]);
        }
        h.labels.edges = list;
        h.labels.edge_markers = m.to_vec();
        Ok(())
    })
}

/// What umesh_mesh_weld changed.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default)]
pub struct umesh_weld_report {
    /// Vertices merged into another one.
    pub merged_vertices: i64,
    /// Triangles removed because two corners became one vertex.
    pub degenerate_triangles: i64,
    /// Triangles removed because an earlier one has the same three vertices (either
    /// orientation).
    pub duplicate_triangles: i64,
    /// Unused vertices removed (when asked).
    pub isolated_vertices: i64,
}

fn weld_report(r: &weld::WeldReport) -> umesh_weld_report {
    umesh_weld_report {
        merged_vertices: r.merged_vertices as i64,
        degenerate_triangles: r.degenerate_triangles as i64,
        duplicate_triangles: r.duplicate_triangles as i64,
        isolated_vertices: r.isolated_vertices as i64,
    }
}

/// Consolidates a mesh in place: merges vertices closer than tolerance (0: exactly equal
/// positions, -0 = +0) in expected linear time, keeping the position of each cluster's
/// lowest-numbered vertex; removes triangles that lose a corner and repeated triangles;
/// removes unused vertices when remove_isolated is non-zero. Vertices keep their relative
/// order; markers follow their vertices and triangles.
///
/// report: receives the counts, or NULL.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh NULL, tolerance negative or not
/// finite); the mesh is unchanged on failure. Borrowed views are invalid after a success.
/// Not thread-safe for the same mesh.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_weld(
    mesh: *mut umesh_mesh,
    tolerance: f64,
    remove_isolated: i32,
    report: *mut umesh_weld_report,
) -> umesh_status {
    ffi_guard(|| {
        let h = unsafe { handle_mut(mesh, "mesh") }?;
        let w = weld::weld(&h.mesh, tolerance, remove_isolated != 0)?;
        // A triangulation's constrained edges carry over as marked edges.
        h.labels = labels_of(h);
        h.labels = h
            .labels
            .remap(&w.vertex_map, w.mesh.num_vertices(), &w.kept_triangles);
        super::mesh::replace_mesh(h, w.mesh);
        if !report.is_null() {
            unsafe { report.write_unaligned(weld_report(&w.report)) };
        }
        Ok(())
    })
}

/// What umesh_mesh_repair does; fill with umesh_repair_options_default().
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct umesh_repair_options {
    /// Weld vertices closer than this first; negative (default -1) for no welding, 0 for equal
    /// positions.
    pub weld_tolerance: f64,
    /// Cut non-manifold edges and vertices apart (default 1).
    pub manifold: i32,
    /// Make each component consistently oriented (default 1).
    pub orient: i32,
    /// Turn closed components outward, for 3D meshes (default 1).
    pub outward: i32,
    /// Remove components of fewer triangles (default 0: keep all).
    pub min_component_triangles: i32,
}

/// What umesh_mesh_repair did.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default)]
pub struct umesh_repair_report {
    /// Vertices merged by welding.
    pub weld_merged_vertices: i64,
    /// Triangles that welding left degenerate, removed.
    pub weld_degenerate_triangles: i64,
    /// Repeated triangles removed after welding.
    pub weld_duplicate_triangles: i64,
    /// Edges of three or more triangles cut.
    pub cut_edges: i64,
    /// Vertex copies added to separate fans.
    pub split_vertices: i64,
    /// Triangles flipped.
    pub flipped_triangles: i64,
    /// Components that cannot be oriented (left as a breadth-first sweep oriented them).
    pub non_orientable_components: i64,
    /// Closed components turned outward.
    pub reversed_components: i64,
    /// Small components removed.
    pub removed_components: i64,
    /// Their triangles.
    pub removed_triangles: i64,
}

/// The defaults: no welding, manifold, orient and outward on, no component removal.
#[unsafe(no_mangle)]
pub extern "C" fn umesh_repair_options_default() -> umesh_repair_options {
    ffi_guard_value(DEFAULT_REPAIR, || DEFAULT_REPAIR)
}

const DEFAULT_REPAIR: umesh_repair_options = umesh_repair_options {
    weld_tolerance: -1.0,
    manifold: 1,
    orient: 1,
    outward: 1,
    min_component_triangles: 0,
};

/// Repairs a mesh in place: welds (optional), cuts non-manifold edges and vertices apart,
/// orients each component consistently, turns closed components outward, removes small
/// components, in that order. Vertex markers follow their vertices (copies inherit them);
/// triangle markers follow their triangles.
///
/// options: NULL for the defaults. report: receives what was done, or NULL.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh NULL, a non-finite tolerance,
/// min_component_triangles < 0); the mesh is unchanged on failure. Borrowed views are invalid
/// after a success. Not thread-safe for the same mesh.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_repair(
    mesh: *mut umesh_mesh,
    options: *const umesh_repair_options,
    report: *mut umesh_repair_report,
) -> umesh_status {
    ffi_guard(|| {
        let h = unsafe { handle_mut(mesh, "mesh") }?;
        let o = if options.is_null() {
            DEFAULT_REPAIR
        } else {
            unsafe { options.read_unaligned() }
        };
        if !o.weld_tolerance.is_finite() {
            return Err(Error::invalid_argument(format!(
                "options->weld_tolerance is {}; it must be finite",
                o.weld_tolerance
            )));
        }
        let min = count_arg(
            o.min_component_triangles,
            "options->min_component_triangles",
        )?;
        let ro = repair::RepairOptions {
            weld: (o.weld_tolerance >= 0.0).then_some(o.weld_tolerance),
            manifold: o.manifold != 0,
            orient: o.orient != 0,
            outward: o.outward != 0,
            min_component_triangles: min,
        };
        let r = repair::repair(&h.mesh, &ro)?;
        let labels = labels_of(h).gather(&r.vertex_origin, &r.triangle_origin);
        h.labels = labels;
        let rep = r.report;
        super::mesh::replace_mesh(h, r.mesh);
        if !report.is_null() {
            let out = umesh_repair_report {
                weld_merged_vertices: rep.weld.merged_vertices as i64,
                weld_degenerate_triangles: rep.weld.degenerate_triangles as i64,
                weld_duplicate_triangles: rep.weld.duplicate_triangles as i64,
                cut_edges: rep.cut_edges as i64,
                split_vertices: rep.split_vertices as i64,
                flipped_triangles: rep.flipped_triangles as i64,
                non_orientable_components: rep.non_orientable_components as i64,
                reversed_components: rep.reversed_components as i64,
                removed_components: rep.removed_components as i64,
                removed_triangles: rep.removed_triangles as i64,
            };
            unsafe { report.write_unaligned(out) };
        }
        Ok(())
    })
}

/// Bins of the smallest-angle histogram in umesh_quality (5 degrees each, 0 to 60).
pub const UMESH_QUALITY_HISTOGRAM_BINS: i32 = 12;

/// Triangle quality statistics (see umesh_mesh_quality).
#[repr(C)]
#[derive(Debug, Clone, Copy, Default)]
pub struct umesh_quality {
    /// Triangles measured.
    pub num_triangles: i64,
    /// Triangles with collinear corners by the exact test.
    pub num_degenerate: i64,
    /// Smallest angle, degrees.
    pub min_angle: f64,
    /// Largest angle, degrees.
    pub max_angle: f64,
    /// Mean of the triangles' smallest angles.
    pub mean_min_angle: f64,
    /// Mean of the triangles' largest angles.
    pub mean_max_angle: f64,
    /// Smallest radius ratio 2r/R (1 for equilateral).
    pub min_radius_ratio: f64,
    /// Mean radius ratio.
    pub mean_radius_ratio: f64,
    /// Largest aspect ratio l_max/(2 sqrt(3) r) (1 for equilateral; infinite when degenerate).
    pub max_aspect_ratio: f64,
    /// Mean aspect ratio of the non-degenerate triangles.
    pub mean_aspect_ratio: f64,
    /// Smallest area (signed, negative when clockwise, for 2D meshes).
    pub min_area: f64,
    /// Largest area.
    pub max_area: f64,
    /// Triangles per 5-degree bin of smallest angle: [0,5), [5,10), ..., [55,60].
    pub min_angle_histogram: [i64; 12],
}

/// Quality statistics of every triangle.
///
/// out: receives the statistics (zeros for a mesh without triangles).
/// per_triangle: NULL, or room for 5 doubles per triangle, written as min angle, max angle
///               (degrees), radius ratio, aspect ratio, area.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh or out NULL). Thread-safe.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_quality(
    mesh: *const umesh_mesh,
    out: *mut umesh_quality,
    per_triangle: *mut f64,
) -> umesh_status {
    ffi_guard(|| {
        let m = unsafe { mesh_ref(mesh, "mesh") }?;
        non_null(out, "out")?;
        let (q, per) = quality::quality(m, !per_triangle.is_null());
        let mut hist = [0i64; 12];
        for (h, &c) in hist.iter_mut().zip(&q.min_angle_histogram) {
            *h = c as i64;
        }
        let r = umesh_quality {
            num_triangles: q.num_triangles as i64,
            num_degenerate: q.num_degenerate as i64,
            min_angle: q.min_angle,
            max_angle: q.max_angle,
            mean_min_angle: q.mean_min_angle,
            mean_max_angle: q.mean_max_angle,
            min_radius_ratio: q.min_radius_ratio,
            mean_radius_ratio: q.mean_radius_ratio,
            max_aspect_ratio: q.max_aspect_ratio,
            mean_aspect_ratio: q.mean_aspect_ratio,
            min_area: q.min_area,
            max_area: q.max_area,
            min_angle_histogram: hist,
        };
        unsafe { out.write_unaligned(r) };
        for (t, p) in per.iter().enumerate() {
            let vals = [
                p.min_angle,
                p.max_angle,
                p.radius_ratio,
                p.aspect_ratio,
                p.area,
            ];
            for (k, v) in vals.iter().enumerate() {
                unsafe { per_triangle.add(5 * t + k).write_unaligned(*v) };
            }
        }
        Ok(())
    })
}

/// Edges between triangles of different markers, as sorted vertex pairs: swaps must keep them,
/// or a triangle would straddle two regions.
pub(crate) fn marker_boundaries(h: &umesh_mesh) -> std::collections::HashSet<(i32, i32)> {
    let mut set = std::collections::HashSet::new();
    let m = &h.labels.triangle_markers;
    if m.is_empty() {
        return set;
    }
    let tris = h.mesh.triangles();
    for g in crate::mesh::edges::EdgeGroups::new(&h.mesh).iter() {
        let first = m[(g[0] / 3) as usize];
        if g.iter().any(|&e| m[(e / 3) as usize] != first) {
            let (a, b) = (
                crate::mesh::edges::origin(tris, g[0]) as i32,
                crate::mesh::edges::target(tris, g[0]) as i32,
            );
            set.insert((a.min(b), a.max(b)));
        }
    }
    set
}
