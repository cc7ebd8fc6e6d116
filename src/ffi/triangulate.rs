//! Planar straight-line graphs and their constrained Delaunay triangulation.

use super::guard::{count_arg, ffi_guard, ffi_guard_value, input_slice, non_null, view_or_null};
use super::mesh::{Constrained, umesh_mesh};
use super::status::umesh_status;
use crate::error::{Error, Result};
use crate::refine::cdt::{CdtOptions, triangulate_pslg};
use crate::refine::quality::{Outcome, QualityOptions, refine_pslg_with};
use crate::refine::{Pslg, Region};
use std::ffi::{CStr, c_char};

/// A planar straight-line graph, as the caller holds it. Every array is read during the call
/// only.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct umesh_pslg {
    /// x y pairs, num_points of them.
    pub points: *const f64,
    /// The number of points.
    pub num_points: i32,
    /// Index pairs, num_segments of them.
    pub segments: *const i32,
    /// The number of segments.
    pub num_segments: i32,
    /// One marker per segment, or NULL.
    pub segment_markers: *const i32,
    /// One marker per point, or NULL.
    pub point_markers: *const i32,
    /// x y pairs of points inside holes, num_holes of them.
    pub holes: *const f64,
    /// The number of hole seeds.
    pub num_holes: i32,
    /// Region seeds, 4 doubles each: x y attribute max_area (max_area <= 0: none).
    pub regions: *const f64,
    /// The number of region seeds.
    pub num_regions: i32,
}

/// Options of umesh_triangulate(); fill with umesh_triangulate_options_default().
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct umesh_triangulate_options {
    /// Quality refinement: the smallest angle allowed, degrees, in [0, 60). 0 (default): none.
    /// Ruppert's refinement provably ends up to about 20.7 degrees and works in practice to
    /// about 33; triangles in small input angles are left and reported.
    pub min_angle_deg: f64,
    /// The largest triangle area allowed (0, default: none). Region seeds add their own.
    pub max_area: f64,
    /// How many points refinement may add; -1 (default): no limit. Reaching it returns
    /// UMESH_ERR_LIMIT with the valid mesh so far.
    pub max_steiner_points: i32,
    /// A sizing function for graded meshes, or NULL (default): the edge length wanted at
    /// (x, y); a triangle with more area than the equilateral one of that edge length at its
    /// centroid is refined (a value <= 0 or not finite means no bound there). Called from the
    /// calling thread during umesh_triangulate only, with size_user as its first argument.
    pub size: Option<unsafe extern "C" fn(user: *mut std::ffi::c_void, x: f64, y: f64) -> f64>,
    /// Passed to size as is.
    pub size_user: *mut std::ffi::c_void,
    /// Non-zero (default): crossing segments are split at their intersection, a new point.
    /// Zero: crossing segments are UMESH_ERR_INVALID_INPUT naming both.
    pub split_crossing: i32,
    /// Non-zero: the whole convex hull is the domain (only holes are removed), as Triangle's -c.
    /// Zero (default): the exterior, reached from the hull without crossing a segment, is removed.
    pub convex_hull: i32,
    /// 1: holes are the regions at even nesting depth of closed segment loops; 0: holes come
    /// from the hole seeds; -1 (default): the former when there are no hole seeds.
    pub auto_holes: i32,
    /// Non-zero: conforming Delaunay, segments split until no vertex lies in a segment's
    /// diametral circle, so the whole mesh is Delaunay. 0 (default): constrained Delaunay.
    pub conforming: i32,
    /// Non-zero: frontal point placement. A bad triangle next to a good one (or to a segment)
    /// gets its new point where it makes a near-equilateral triangle of the local size (from
    /// max_area, the region bounds or size; else 1.2 times the shared edge's length) on the
    /// shared edge, so rows of well-shaped triangles grow in from the boundary; a higher mean
    /// quality than off-centre insertion at a similar count. Above a 30-degree min_angle_deg
    /// only triangles too big and not skinny get frontal points (the rest off-centres, which
    /// need far fewer points there). 0 (default): off-centres.
    pub frontal: i32,
    /// Passes of smoothing of the interior points refinement added, once the bounds are met
    /// (0, default: none; at most 100). A point moves to the mean of its neighbours only when
    /// that inverts nothing, puts no triangle above a bound, encroaches no segment, raises the
    /// mean smallest angle of its triangles and keeps their smallest angle at least the lesser
    /// of its old value and min_angle_deg; Lawson flips then restore the constrained Delaunay
    /// property. Out of range: UMESH_ERR_INVALID_ARGUMENT.
    pub smoothing_passes: i32,
    /// Non-zero: refinement adds no point on boundary segments (Triangle's -Y); triangles it
    /// cannot then fix are counted in umesh_refinement.num_bad. 0 (default): it may.
    pub no_boundary_steiner: i32,
    /// Called during refinement every 1024 added points with an estimate of the fraction done
    /// (never decreasing), on the calling thread, with progress_user; returning non-zero
    /// cancels (UMESH_ERR_CANCELLED, no mesh), 0 goes on. NULL (default): not called.
    pub progress: Option<unsafe extern "C" fn(user: *mut std::ffi::c_void, fraction: f64) -> i32>,
    /// Passed to progress as is.
    pub progress_user: *mut std::ffi::c_void,
}

pub(crate) const DEFAULT_OPTIONS: umesh_triangulate_options = umesh_triangulate_options {
    min_angle_deg: 0.0,
    max_area: 0.0,
    max_steiner_points: -1,
    size: None,
    size_user: std::ptr::null_mut(),
    split_crossing: 1,
    convex_hull: 0,
    auto_holes: -1,
    conforming: 0,
    frontal: 0,
    smoothing_passes: 0,
    no_boundary_steiner: 0,
    progress: None,
    progress_user: std::ptr::null_mut(),
};

/// What quality refinement did, from umesh_mesh_refinement().
#[repr(C)]
#[derive(Debug, Clone, Copy, Default)]
pub struct umesh_refinement {
    /// 1 when refinement ran to the end, 0 when the point budget stopped it (or it did not run).
    pub completed: i32,
    /// Points refinement added.
    pub num_added: i32,
    /// Triangles still below the angle bound or above an area bound.
    pub num_bad: i32,
    /// Of those, triangles in small input angles (or at the size floor) that no point fixes.
    pub num_small_input_angle: i32,
}

/// The refinement bounds of the options.
pub(crate) fn quality_options(o: &umesh_triangulate_options) -> Result<QualityOptions> {
    let max_steiner = match o.max_steiner_points {
        -1 => None,
        k if k >= 0 => Some(k as usize),
        k => {
            return Err(Error::invalid_argument(format!(
                "options->max_steiner_points is {k}; it must be -1 or >= 0"
            )));
        }
    };
    let max_passes = crate::refine::quality::MAX_SMOOTHING_PASSES;
    if !(0..=max_passes as i32).contains(&o.smoothing_passes) {
        return Err(Error::invalid_argument(format!(
            "options->smoothing_passes is {}; it must be in [0, {max_passes}]",
            o.smoothing_passes
        )));
    }
    Ok(QualityOptions {
        min_angle_deg: o.min_angle_deg,
        max_area: o.max_area,
        max_steiner,
        conforming: o.conforming != 0,
        no_boundary_steiner: o.no_boundary_steiner != 0,
        frontal: o.frontal != 0,
        smoothing_passes: o.smoothing_passes as u32,
    })
}

/// Runs `refine` with the options' bounds, sizing function and progress callback, as the
/// refinement functions take them.
pub(crate) fn with_refinement<R>(
    o: &umesh_triangulate_options,
    refine: impl FnOnce(
        &QualityOptions,
        Option<&dyn Fn([f64; 2]) -> f64>,
        Option<&mut dyn FnMut(f64) -> bool>,
    ) -> Result<R>,
) -> Result<R> {
    let q = quality_options(o)?;
    let (size, size_user) = (o.size, o.size_user);
    // SAFETY: the caller's function, called as its contract says.
    let sizing = size.map(|f| move |q: [f64; 2]| unsafe { f(size_user, q[0], q[1]) });
    let (progress, progress_user) = (o.progress, o.progress_user);
    // SAFETY: the caller's callback, called as its contract says; non-zero cancels.
    let mut going_on = progress.map(|f| move |x: f64| unsafe { f(progress_user, x) } == 0);
    refine(
        &q,
        sizing.as_ref().map(|f| f as &dyn Fn([f64; 2]) -> f64),
        going_on.as_mut().map(|f| f as &mut dyn FnMut(f64) -> bool),
    )
}

impl From<&crate::refine::quality::Refined> for umesh_refinement {
    fn from(r: &crate::refine::quality::Refined) -> Self {
        umesh_refinement {
            completed: (r.outcome == Outcome::Complete) as i32,
            num_added: r.num_added as i32,
            num_bad: r.num_bad as i32,
            num_small_input_angle: r.num_small_input_angle as i32,
        }
    }
}

/// The default options: no quality refinement, split crossings, remove the exterior, find
/// holes from loop nesting when no hole seeds are given. Never fails.
#[unsafe(no_mangle)]
pub extern "C" fn umesh_triangulate_options_default() -> umesh_triangulate_options {
    ffi_guard_value(DEFAULT_OPTIONS, || DEFAULT_OPTIONS)
}

unsafe fn read_pslg(p: &umesh_pslg) -> Result<Pslg> {
    let np = count_arg(p.num_points, "input->num_points")?;
    let ns = count_arg(p.num_segments, "input->num_segments")?;
    let nh = count_arg(p.num_holes, "input->num_holes")?;
    let nr = count_arg(p.num_regions, "input->num_regions")?;
    // SAFETY: the caller promises arrays of the stated sizes (markers may be NULL).
    let points = unsafe { input_slice(p.points, 2 * np, "input->points") }?;
    let segments = unsafe { input_slice(p.segments, 2 * ns, "input->segments") }?;
    let holes = unsafe { input_slice(p.holes, 2 * nh, "input->holes") }?;
    let regions = unsafe { input_slice(p.regions, 4 * nr, "input->regions") }?;
    let markers = |ptr: *const i32, n: usize, name: &str| -> Result<Vec<i32>> {
        if ptr.is_null() {
            Ok(Vec::new())
        } else {
            unsafe { input_slice(ptr, n, name) }.map(|s| s.to_vec())
        }
    };
    let mut seg = Vec::with_capacity(ns);
    for (k, c) in segments.chunks_exact(2).enumerate() {
        if c[0] < 0 || c[1] < 0 {
            return Err(Error::invalid_input(format!(
                "segment {k}: point index {} is negative",
                c[0].min(c[1])
            )));
        }
        seg.push([c[0] as u32, c[1] as u32]);
    }
    Ok(Pslg {
        points: points.chunks_exact(2).map(|c| [c[0], c[1]]).collect(),
        segments: seg,
        segment_markers: markers(p.segment_markers, ns, "input->segment_markers")?,
        point_markers: markers(p.point_markers, np, "input->point_markers")?,
        holes: holes.chunks_exact(2).map(|c| [c[0], c[1]]).collect(),
        regions: regions
            .chunks_exact(4)
            .map(|c| Region {
                point: [c[0], c[1]],
                attribute: c[2],
                max_area: c[3],
            })
            .collect(),
    })
}

/// The constrained Delaunay triangulation of a planar straight-line graph.
///
/// input: the graph; read during the call only.
/// options: NULL for the defaults of umesh_triangulate_options_default().
/// out: receives a new 2D mesh owned by the caller (umesh_mesh_free), NULL on failure. Vertex
///      i is input point i; points made where segments cross follow; exact duplicates are
///      unreferenced (segments through them use the first occurrence). Every segment is a
///      union of mesh edges (umesh_mesh_constrained_edges); every other edge is locally
///      Delaunay with respect to the points it sees. umesh_mesh_triangle_attributes gives the
///      region attributes.
/// With min_angle_deg, max_area or size set, or a region seed with an area bound, the
/// triangulation is refined (Ruppert) to those bounds; with conforming set, segments are split
/// until the whole mesh is Delaunay; umesh_mesh_refinement tells how it ended.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (input or out NULL, a NULL array with a
/// positive count, a negative count, min_angle_deg outside [0, 60), a negative max_area,
/// max_steiner_points below -1, without a budget area bounds that ask for more than INT32_MAX
/// triangles, or a budget, no_boundary_steiner, frontal or smoothing_passes with nothing to
/// refine to), UMESH_ERR_INVALID_INPUT (a non-finite coordinate, a segment
/// index out of range or negative, a zero-length segment, crossing segments with splitting
/// off, a hole or region seed outside the triangulation; each named), UMESH_ERR_LIMIT (the
/// point budget was reached: unlike other failures, *out then holds the valid mesh so far,
/// owned by the caller), UMESH_ERR_CANCELLED (the progress callback asked to stop; no mesh).
/// Reentrant.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_triangulate(
    input: *const umesh_pslg,
    options: *const umesh_triangulate_options,
    out: *mut *mut umesh_mesh,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        let r = (|| {
            non_null(input, "input")?;
            // SAFETY: non-null input; NULL options are the defaults.
            let p = unsafe { read_pslg(&*input) }?;
            let o = unsafe { options.as_ref() }
                .copied()
                .unwrap_or(DEFAULT_OPTIONS);
            let auto_holes = match o.auto_holes {
                -1 => None,
                0 => Some(false),
                1 => Some(true),
                a => {
                    return Err(Error::invalid_argument(format!(
                        "options->auto_holes is {a}; it must be -1, 0 or 1"
                    )));
                }
            };
            let cdt_options = CdtOptions {
                split_crossing: o.split_crossing != 0,
                convex_hull: o.convex_hull != 0,
                auto_holes,
            };
            let refine = o.min_angle_deg != 0.0
                || o.max_area != 0.0
                || o.conforming != 0
                || o.size.is_some()
                || p.regions.iter().any(|r| r.max_area > 0.0);
            let (cdt, report) = if refine {
                let r = with_refinement(&o, |q, size, progress| {
                    refine_pslg_with(&p, &cdt_options, q, size, progress)
                })?;
                let report = umesh_refinement::from(&r);
                (r.cdt, Some(report))
            } else {
                (triangulate_pslg(&p, &cdt_options)?, None)
            };
            Ok((p, cdt, report))
        })();
        match r {
            // SAFETY: `out` is non-NULL.
            Ok((p, cdt, report)) => unsafe { put_triangulation(out, &p, cdt, report) },
            Err(e) => {
                unsafe { out.write(std::ptr::null_mut()) };
                Err(e)
            }
        }
    })
}

/// Writes a new handle for the triangulation of `p` to `out`, with its constrained edges,
/// markers, attributes, vertex kinds and refinement report; `Limit` (the handle still written)
/// when the point budget stopped refinement.
///
/// # Safety
/// `out` must be non-NULL and writable.
pub(crate) unsafe fn put_triangulation(
    out: *mut *mut umesh_mesh,
    p: &Pslg,
    cdt: crate::refine::cdt::Cdt,
    report: Option<umesh_refinement>,
) -> Result<()> {
    let markers = cdt
        .edge_segment
        .iter()
        .map(|&s| p.segment_markers.get(s as usize).copied().unwrap_or(0))
        .collect();
    let extra = Constrained {
        report,
        edges: cdt
            .constrained_edges
            .iter()
            .flat_map(|e| [e[0] as i32, e[1] as i32])
            .collect(),
        segments: cdt.edge_segment.iter().map(|&s| s as i32).collect(),
        markers,
        attributes: cdt.triangle_attribute,
        vertex_kinds: vertex_kinds(cdt.mesh.num_vertices(), p.points.len(), &cdt.duplicate_of),
    };
    let budget_hit = extra.report.is_some_and(|r| r.completed == 0);
    let h = umesh_mesh::with_duplicates(cdt.mesh, cdt.duplicate_of);
    // SAFETY: h was just made; the caller checked `out`.
    unsafe {
        (*h).constrained = Some(extra);
        out.write(h);
    }
    if budget_hit {
        return Err(budget_reached());
    }
    Ok(())
}

/// The error of a refinement the point budget stopped (its mesh is still handed out).
pub(crate) fn budget_reached() -> Error {
    Error::limit("refinement reached options->max_steiner_points; the mesh so far is in *out")
}

/// Where a vertex of a triangulated mesh comes from (umesh_mesh_vertex_kinds).
pub type umesh_vertex_kind = i32;
/// An input point, referenced by the mesh.
pub const UMESH_VERTEX_INPUT: umesh_vertex_kind = 0;
/// A point the library added: where segments cross, or by refinement.
pub const UMESH_VERTEX_STEINER: umesh_vertex_kind = 1;
/// An input point equal to an earlier one: unreferenced, merged into that one.
pub const UMESH_VERTEX_DUPLICATE: umesh_vertex_kind = 2;

/// The kind of each of `nv` vertices whose first `inputs` are input points.
pub(crate) fn vertex_kinds(nv: usize, inputs: usize, duplicate_of: &[u32]) -> Vec<i32> {
    (0..nv)
        .map(|v| {
            if v >= inputs {
                UMESH_VERTEX_STEINER
            } else if duplicate_of.get(v).is_some_and(|&d| d != crate::mesh::NONE) {
                UMESH_VERTEX_DUPLICATE
            } else {
                UMESH_VERTEX_INPUT
            }
        })
        .collect()
}

/// A borrowed view of one umesh_vertex_kind per vertex of a mesh from umesh_triangulate or
/// umesh_refine (input point, Steiner point, merged duplicate); NULL for other meshes and for
/// NULL. Valid until the mesh is changed or freed; kept right by umesh_reorder.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_vertex_kinds(mesh: *const umesh_mesh) -> *const i32 {
    // SAFETY: NULL or a live handle.
    ffi_guard_value(std::ptr::null(), || {
        view(unsafe { mesh.as_ref() }, |c| &c.vertex_kinds)
    })
}

/// How quality refinement of a mesh from umesh_triangulate ended.
///
/// out: receives the report; all zero when the mesh was not refined (or is not from
/// umesh_triangulate). Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh or out NULL).
/// Thread-safe: the mesh is only read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_refinement(
    mesh: *const umesh_mesh,
    out: *mut umesh_refinement,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        // SAFETY: NULL or a live handle; `out` is non-NULL.
        let h = unsafe { super::mesh::handle_ref(mesh, "mesh") }?;
        let r = h
            .constrained
            .as_ref()
            .and_then(|c| c.report)
            .unwrap_or_default();
        unsafe { out.write_unaligned(r) };
        Ok(())
    })
}

/// The number of constrained edges of a mesh from umesh_triangulate (0 for other meshes and
/// for NULL). Leaves the last error unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_num_constrained_edges(mesh: *const umesh_mesh) -> i32 {
    // SAFETY: NULL or a live handle.
    ffi_guard_value(0, || {
        unsafe { mesh.as_ref() }
            .and_then(|m| m.constrained.as_ref())
            .map_or(0, |c| (c.edges.len() / 2) as i32)
    })
}

/// A borrowed view of the constrained edges: 2 int32_t vertex indices per edge (smaller
/// first). Valid until the mesh is changed or freed; NULL when there are none.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_constrained_edges(mesh: *const umesh_mesh) -> *const i32 {
    // SAFETY: NULL or a live handle.
    ffi_guard_value(std::ptr::null(), || {
        view(unsafe { mesh.as_ref() }, |c| &c.edges)
    })
}

/// A borrowed view of one int32_t per constrained edge: the input segment it lies on. Valid
/// until the mesh is changed or freed; NULL when there are none.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_constrained_edge_segments(
    mesh: *const umesh_mesh,
) -> *const i32 {
    // SAFETY: NULL or a live handle.
    ffi_guard_value(std::ptr::null(), || {
        view(unsafe { mesh.as_ref() }, |c| &c.segments)
    })
}

/// A borrowed view of one int32_t per constrained edge: its segment's marker (0 without
/// segment markers). Valid until the mesh is changed or freed; NULL when there are none.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_constrained_edge_markers(
    mesh: *const umesh_mesh,
) -> *const i32 {
    // SAFETY: NULL or a live handle.
    ffi_guard_value(std::ptr::null(), || {
        view(unsafe { mesh.as_ref() }, |c| &c.markers)
    })
}

/// A borrowed view of one double per triangle: its region attribute (0 where no region seed
/// reaches). Valid until the mesh is changed or freed; NULL for meshes not from
/// umesh_triangulate or without triangles.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_triangle_attributes(mesh: *const umesh_mesh) -> *const f64 {
    // SAFETY: NULL or a live handle.
    ffi_guard_value(std::ptr::null(), || {
        view(unsafe { mesh.as_ref() }, |c| &c.attributes)
    })
}

fn view<T>(m: Option<&umesh_mesh>, f: impl Fn(&Constrained) -> &Vec<T>) -> *const T {
    m.and_then(|m| m.constrained.as_ref())
        .map_or(std::ptr::null(), |c| view_or_null(f(c)))
}

/// A planar straight-line graph read from a file, owned by the library.
pub struct umesh_pslg_file {
    pslg: Pslg,
    points: Vec<f64>,
    segments: Vec<i32>,
    holes: Vec<f64>,
    regions: Vec<f64>,
    view: umesh_pslg,
}

/// Reads a Triangle .poly file (its points, or those of the .node file beside it when it has
/// none; segments with markers; holes; regions).
///
/// path: NUL-terminated file name. out: receives a new graph owned by the caller (release with
/// umesh_pslg_file_free), NULL on failure; umesh_pslg_file_view gives it as a umesh_pslg.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (path or out NULL), UMESH_ERR_IO,
/// UMESH_ERR_PARSE (with the line). Reentrant.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_pslg_read(
    path: *const c_char,
    out: *mut *mut umesh_pslg_file,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        let r = (|| {
            non_null(path, "path")?;
            // SAFETY: a NUL-terminated string by contract.
            let bytes = unsafe { CStr::from_ptr(path) }.to_bytes();
            let os: &std::ffi::OsStr = std::os::unix::ffi::OsStrExt::from_bytes(bytes);
            crate::io::poly::read_poly(std::path::Path::new(os))
        })();
        match r {
            Ok(pslg) => {
                let mut f = Box::new(umesh_pslg_file {
                    points: pslg.points.iter().flatten().copied().collect(),
                    segments: pslg
                        .segments
                        .iter()
                        .flat_map(|s| [s[0] as i32, s[1] as i32])
                        .collect(),
                    holes: pslg.holes.iter().flatten().copied().collect(),
                    regions: pslg
                        .regions
                        .iter()
                        .flat_map(|r| [r.point[0], r.point[1], r.attribute, r.max_area])
                        .collect(),
                    pslg,
                    view: umesh_pslg {
                        points: std::ptr::null(),
                        num_points: 0,
                        segments: std::ptr::null(),
                        num_segments: 0,
                        segment_markers: std::ptr::null(),
                        point_markers: std::ptr::null(),
                        holes: std::ptr::null(),
                        num_holes: 0,
                        regions: std::ptr::null(),
                        num_regions: 0,
                    },
                });
                f.view = umesh_pslg {
                    points: f.points.as_ptr(),
                    num_points: f.pslg.points.len() as i32,
                    segments: f.segments.as_ptr(),
                    num_segments: f.pslg.segments.len() as i32,
                    segment_markers: view_or_null(&f.pslg.segment_markers),
                    point_markers: view_or_null(&f.pslg.point_markers),
                    holes: f.holes.as_ptr(),
                    num_holes: f.pslg.holes.len() as i32,
                    regions: f.regions.as_ptr(),
                    num_regions: f.pslg.regions.len() as i32,
                };
                unsafe { out.write(Box::into_raw(f)) };
                Ok(())
            }
            Err(e) => {
                unsafe { out.write(std::ptr::null_mut()) };
                Err(e)
            }
        }
    })
}

/// The graph of a file as a umesh_pslg whose arrays belong to the file handle: valid until it
/// is freed. NULL for NULL.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_pslg_file_view(file: *const umesh_pslg_file) -> *const umesh_pslg {
    // SAFETY: NULL or a live handle.
    ffi_guard_value(std::ptr::null(), || {
        unsafe { file.as_ref() }.map_or(std::ptr::null(), |f| &f.view as *const umesh_pslg)
    })
}

/// Releases a graph read by umesh_pslg_read; NULL is a no-op.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_pslg_file_free(file: *mut umesh_pslg_file) {
    // SAFETY: NULL or a handle from this library, released once by the caller's contract.
    ffi_guard_value((), || unsafe { super::guard::release(file) })
}

/// Options of umesh_airfoil_mesh(); fill with umesh_airfoil_options_default().
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct umesh_airfoil_options {
    /// Half-size of the square far-field box around mid-chord, in chords (default 20).
    pub farfield: f64,
    /// Edge length wanted at the airfoil (default 0.005, in the file's units).
    pub size_near: f64,
    /// The edge length grows by growth - 1 per unit of distance from the airfoil (default 1.2).
    pub growth: f64,
    /// Smallest angle, degrees, in [0, 60) (default 30).
    pub min_angle_deg: f64,
    /// How many points refinement may add; -1 (default): no limit.
    pub max_steiner_points: i32,
}

const DEFAULT_AIRFOIL: umesh_airfoil_options = umesh_airfoil_options {
    farfield: 20.0,
    size_near: 0.005,
    growth: 1.2,
    min_angle_deg: 30.0,
    max_steiner_points: -1,
};

/// The defaults: a 20-chord far field, 0.005 at the airfoil growing by 20% per unit distance,
/// 30 degrees, no budget. Never fails.
#[unsafe(no_mangle)]
pub extern "C" fn umesh_airfoil_options_default() -> umesh_airfoil_options {
    ffi_guard_value(DEFAULT_AIRFOIL, || DEFAULT_AIRFOIL)
}

/// Meshes an airfoil read from a Selig-format .dat file (a name line, then x y from the
/// trailing edge over the upper surface to the leading edge and back) as a hole in a square
/// far-field box, graded away from the airfoil and refined to the angle bound. The airfoil's
/// segments carry marker 1, the box's marker 2 (umesh_mesh_constrained_edge_markers).
///
/// path: NUL-terminated; read, not retained. options: NULL for the defaults.
/// out: receives a new 2D mesh owned by the caller (umesh_mesh_free), NULL on failure;
///      umesh_mesh_refinement tells how refinement ended.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (path or out NULL, a size that is not
/// positive, a growth below 1, a far field that does not hold the airfoil, a bad angle or
/// budget), UMESH_ERR_IO, UMESH_ERR_PARSE (with the line), UMESH_ERR_LIMIT (the budget; *out
/// holds the mesh so far). Reentrant.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_airfoil_mesh(
    path: *const std::ffi::c_char,
    options: *const umesh_airfoil_options,
    out: *mut *mut umesh_mesh,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        unsafe { out.write(std::ptr::null_mut()) };
        // SAFETY: the caller's string; NULL options are the defaults.
        let path = unsafe { super::io::path_arg(path) }?;
        let o = unsafe { options.as_ref() }
            .copied()
            .unwrap_or(DEFAULT_AIRFOIL);
        let t = umesh_triangulate_options {
            min_angle_deg: o.min_angle_deg,
            max_steiner_points: o.max_steiner_points,
            ..DEFAULT_OPTIONS
        };
        let q = quality_options(&t)?;
        let (_, air) = crate::io::airfoil::read_selig(path)?;
        let (pslg, r) =
            crate::io::airfoil::mesh_airfoil(&air, o.farfield, o.size_near, o.growth, &q, None)?;
        let report = umesh_refinement::from(&r);
        // SAFETY: `out` is non-NULL.
        unsafe { put_triangulation(out, &pslg, r.cdt, Some(report)) }
    })
}
