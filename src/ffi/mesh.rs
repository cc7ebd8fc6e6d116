//! The mesh handle: creation, release, counts, borrowed views and copies.

use super::guard::{count_arg, ffi_guard, ffi_guard_value, input_slice, non_null, try_copy};
use super::status::umesh_status;
use crate::error::{Error, ErrorKind, Result};
use crate::mesh::TriMesh;

/// An opaque mesh handle owned by the caller once returned.
pub struct umesh_mesh {
    pub(crate) mesh: TriMesh,
    /// For meshes made from point sets: each vertex's exact duplicate of smaller index, or
    /// NONE; empty when not known.
    pub(crate) duplicate_of: Vec<u32>,
    /// For meshes of planar straight-line graphs: what the triangulation knows beyond the mesh.
    pub(crate) constrained: Option<Constrained>,
    /// For meshes from umesh_simplify: the achieved error and where each vertex and triangle
    /// comes from.
    pub(crate) simplified: Option<Origins>,
    /// Vertex, triangle and edge markers, from a file or the caller.
    pub(crate) labels: crate::io::Labels,
}

/// What umesh_simplify reports beside the mesh.
pub(crate) struct Origins {
    pub(crate) error: f64,
    pub(crate) vertices: Vec<i32>,
    pub(crate) triangles: Vec<i32>,
}

/// The constrained edges and region attributes of a triangulated planar straight-line graph,
/// as the C views read them.
pub(crate) struct Constrained {
    pub(crate) report: Option<super::triangulate::umesh_refinement>,
    pub(crate) edges: Vec<i32>,
    pub(crate) segments: Vec<i32>,
    pub(crate) markers: Vec<i32>,
    pub(crate) attributes: Vec<f64>,
    /// Where each vertex comes from: UMESH_VERTEX_INPUT, _STEINER or _DUPLICATE.
    pub(crate) vertex_kinds: Vec<i32>,
}

impl umesh_mesh {
    /// A new handle owning `mesh`, as a raw pointer for C.
    pub(crate) fn into_raw(mesh: TriMesh) -> *mut umesh_mesh {
        Self::with_duplicates(mesh, Vec::new())
    }

    /// A new handle owning `mesh` and its duplicate map.
    pub(crate) fn with_duplicates(mesh: TriMesh, duplicate_of: Vec<u32>) -> *mut umesh_mesh {
        Box::into_raw(Box::new(umesh_mesh {
            mesh,
            duplicate_of,
            constrained: None,
            simplified: None,
            labels: crate::io::Labels::default(),
        }))
    }
}

/// Replaces a handle's mesh after an edit that renumbered vertices and triangles; the caller has
/// already carried the labels over. What was known beside the old numbering goes.
pub(crate) fn replace_mesh(h: &mut umesh_mesh, mesh: TriMesh) {
    h.mesh = mesh;
    h.duplicate_of.clear();
    h.constrained = None;
    h.simplified = None;
}

/// Borrows the mesh behind a handle, or fails naming `name` when it is NULL.
///
/// # Safety
/// `ptr` must be NULL or a live handle from this library.
pub(crate) unsafe fn mesh_ref<'a>(ptr: *const umesh_mesh, name: &str) -> Result<&'a TriMesh> {
    non_null(ptr, name)?;
    // SAFETY: non-null, and the caller passes a live handle.
    Ok(unsafe { &(*ptr).mesh })
}

/// Borrows a handle mutably, or fails naming `name` when it is NULL.
///
/// # Safety
/// `ptr` must be NULL or a live handle from this library, not used elsewhere meanwhile.
pub(crate) unsafe fn handle_mut<'a>(
    ptr: *mut umesh_mesh,
    name: &str,
) -> Result<&'a mut umesh_mesh> {
    non_null(ptr, name)?;
    // SAFETY: non-null, and the caller passes a live handle used by this thread alone.
    Ok(unsafe { &mut *ptr })
}

/// Borrows a handle, or fails naming `name` when it is NULL.
///
/// # Safety
/// `ptr` must be NULL or a live handle from this library.
pub(crate) unsafe fn handle_ref<'a>(ptr: *const umesh_mesh, name: &str) -> Result<&'a umesh_mesh> {
    non_null(ptr, name)?;
    // SAFETY: non-null, and the caller passes a live handle.
    Ok(unsafe { &*ptr })
}

/// Writes a new handle to `out`, or NULL when `result` failed.
///
/// # Safety
/// `out` must be non-NULL and writable.
pub(crate) unsafe fn put_mesh(out: *mut *mut umesh_mesh, result: Result<TriMesh>) -> Result<()> {
    match result {
        Ok(mesh) => {
            // SAFETY: the caller checked `out`.
            unsafe { out.write(umesh_mesh::into_raw(mesh)) };
            Ok(())
        }
        Err(e) => {
            // SAFETY: as above.
            unsafe { out.write(std::ptr::null_mut()) };
            Err(e)
        }
    }
}

fn build(
    dim: i32,
    coords: *const f64,
    num_vertices: i32,
    triangles: *const i32,
    num_triangles: i32,
) -> Result<TriMesh> {
    if dim != 2 && dim != 3 {
        return Err(Error::invalid_argument(format!(
            "argument 'dim' is {dim}; it must be 2 or 3"
        )));
    }
    let nv = count_arg(num_vertices, "num_vertices")?;
    let nt = count_arg(num_triangles, "num_triangles")?;
    let dim = dim as usize;
    // SAFETY: the caller promises dim*num_vertices doubles and 3*num_triangles ints.
    let coords = unsafe { input_slice(coords, nv * dim, "coords") }?;
    let triangles = unsafe { input_slice(triangles, nt * 3, "triangles") }?;
    if let Some(i) = triangles.iter().position(|&v| v < 0) {
        return Err(Error::invalid_input(format!(
            "triangle {} corner {}: vertex index {} is negative",
            i / 3,
            i % 3,
            triangles[i]
        )));
    }
    let coords = try_copy(coords, "coords")?;
    let mut tris = Vec::new();
    tris.try_reserve_exact(nt).map_err(|_| {
        Error::new(
            ErrorKind::OutOfMemory,
            format!("cannot allocate {nt} triangles"),
        )
    })?;
    tris.extend(
        triangles
            .chunks_exact(3)
            .map(|c| [c[0] as u32, c[1] as u32, c[2] as u32]),
    );
    TriMesh::new(dim, coords, tris)
}

/// Creates a mesh from coordinates and triangles, after checking them all.
///
/// dim: 2 or 3, the number of coordinates per vertex.
/// coords: dim*num_vertices doubles, interleaved (x0 y0 x1 y1 ..., or with z); read, not
///         retained; may be NULL only when num_vertices is 0.
/// triangles: 3*num_triangles vertex indices, 0-based; read, not retained; may be NULL only
///            when num_triangles is 0. Counter-clockwise order is the 2D convention.
/// out: receives a new mesh owned by the caller (release with umesh_mesh_free), or NULL on
///      failure.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (out, coords or triangles NULL, a negative
/// count, dim not 2 or 3), UMESH_ERR_INVALID_INPUT (a NaN or infinite coordinate, an index
/// negative or >= num_vertices, a triangle that repeats a vertex; the message names the vertex
/// or triangle and the value), UMESH_ERR_OUT_OF_MEMORY.
/// Reentrant: distinct calls may run at once on different threads.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_new(
    dim: i32,
    coords: *const f64,
    num_vertices: i32,
    triangles: *const i32,
    num_triangles: i32,
    out: *mut *mut umesh_mesh,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        // SAFETY: `out` is non-NULL; the arrays are the caller's promise.
        unsafe {
            put_mesh(
                out,
                build(dim, coords, num_vertices, triangles, num_triangles),
            )
        }
    })
}

/// Releases a mesh and everything it owns; borrowed views of it become invalid.
///
/// mesh: a handle from this library, or NULL (then nothing happens). Must not be used after.
/// Never fails. Thread-safe for distinct handles.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_free(mesh: *mut umesh_mesh) {
    // SAFETY: NULL or a handle from this library, released once by the caller's contract.
    ffi_guard_value((), || unsafe { super::guard::release(mesh) })
}

/// The number of coordinates per vertex: 2 or 3, or 0 when mesh is NULL.
/// Leaves the last error unchanged. Thread-safe.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_dim(mesh: *const umesh_mesh) -> i32 {
    // SAFETY: NULL or a live handle.
    ffi_guard_value(0, || {
        unsafe { mesh.as_ref() }.map_or(0, |m| m.mesh.dim() as i32)
    })
}

/// The number of vertices (referenced or not), or 0 when mesh is NULL.
/// Leaves the last error unchanged. Thread-safe.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_num_vertices(mesh: *const umesh_mesh) -> i32 {
    // SAFETY: NULL or a live handle.
    ffi_guard_value(0, || {
        unsafe { mesh.as_ref() }.map_or(0, |m| m.mesh.num_vertices() as i32)
    })
}

/// The number of triangles, or 0 when mesh is NULL.
/// Leaves the last error unchanged. Thread-safe.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_num_triangles(mesh: *const umesh_mesh) -> i32 {
    // SAFETY: NULL or a live handle.
    ffi_guard_value(0, || {
        unsafe { mesh.as_ref() }.map_or(0, |m| m.mesh.num_triangles() as i32)
    })
}

/// A borrowed view of the coordinates: dim*num_vertices doubles, interleaved.
///
/// Returns a pointer owned by the mesh, valid until the mesh is changed or freed; NULL when
/// mesh is NULL or has no vertices. Do not free it. Leaves the last error unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_coords(mesh: *const umesh_mesh) -> *const f64 {
    ffi_guard_value(std::ptr::null(), || {
        // SAFETY: NULL or a live handle.
        match unsafe { mesh.as_ref() } {
            Some(m) if m.mesh.num_vertices() > 0 => m.mesh.coords().as_ptr(),
            _ => std::ptr::null(),
        }
    })
}

/// A borrowed view of the triangles: 3*num_triangles int32_t vertex indices, 0-based.
///
/// Returns a pointer owned by the mesh, valid until the mesh is changed or freed; NULL when
/// mesh is NULL or has no triangles. Do not free it. Leaves the last error unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_triangles(mesh: *const umesh_mesh) -> *const i32 {
    ffi_guard_value(std::ptr::null(), || {
        // SAFETY: NULL or a live handle.
        match unsafe { mesh.as_ref() } {
            // Indices are below i32::MAX (a TriMesh invariant), so u32 and i32 share bits.
            Some(m) if m.mesh.num_triangles() > 0 => m.mesh.triangles().as_ptr().cast::<i32>(),
            _ => std::ptr::null(),
        }
    })
}

/// Copies `values` into a caller's buffer of `capacity` elements, reporting the size needed.
unsafe fn copy_out<T: Copy>(
    values: &[T],
    buffer: *mut T,
    capacity: i64,
    needed: *mut i64,
) -> Result<()> {
    if capacity < 0 {
        return Err(Error::invalid_argument(format!(
            "argument 'capacity' is {capacity}; it must be >= 0"
        )));
    }
    if !needed.is_null() {
        // SAFETY: the caller passes NULL or a writable int64_t.
        unsafe { needed.write_unaligned(values.len() as i64) };
    }
    if buffer.is_null() {
        if capacity == 0 {
            return Ok(());
        }
        return Err(Error::invalid_argument(
            "argument 'buffer' is NULL but 'capacity' is not 0",
        ));
    }
    if (capacity as u64) < values.len() as u64 {
        return Err(Error::new(
            ErrorKind::BufferTooSmall,
            format!(
                "argument 'buffer' holds {capacity} values; {} are needed",
                values.len()
            ),
        ));
    }
    if !buffer.is_aligned() {
        return Err(Error::invalid_argument("argument 'buffer' is not aligned"));
    }
    // SAFETY: the caller's buffer holds `capacity` >= len writable values; the regions are
    // distinct since the library owns `values`.
    unsafe { std::ptr::copy_nonoverlapping(values.as_ptr(), buffer, values.len()) };
    Ok(())
}

/// Copies the coordinates (dim*num_vertices doubles) into a caller's buffer.
///
/// buffer: capacity writable doubles; may be NULL when capacity is 0, to ask for the size.
/// needed: if not NULL, receives the number of doubles needed, also on
///         UMESH_ERR_BUFFER_TOO_SMALL.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh NULL, capacity < 0, buffer NULL with
/// capacity > 0), UMESH_ERR_BUFFER_TOO_SMALL (nothing is written to buffer then).
/// Thread-safe: the mesh is only read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_copy_coords(
    mesh: *const umesh_mesh,
    buffer: *mut f64,
    capacity: i64,
    needed: *mut i64,
) -> umesh_status {
    ffi_guard(|| {
        // SAFETY: NULL or a live handle; the buffer is the caller's promise.
        let m = unsafe { mesh_ref(mesh, "mesh") }?;
        unsafe { copy_out(m.coords(), buffer, capacity, needed) }
    })
}

/// Copies the triangles (3*num_triangles int32_t, 0-based) into a caller's buffer.
///
/// buffer: capacity writable int32_t; may be NULL when capacity is 0, to ask for the size.
/// needed: if not NULL, receives the number of values needed, also on
///         UMESH_ERR_BUFFER_TOO_SMALL.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh NULL, capacity < 0, buffer NULL with
/// capacity > 0), UMESH_ERR_BUFFER_TOO_SMALL (nothing is written to buffer then).
/// Thread-safe: the mesh is only read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_copy_triangles(
    mesh: *const umesh_mesh,
    buffer: *mut i32,
    capacity: i64,
    needed: *mut i64,
) -> umesh_status {
    ffi_guard(|| {
        // SAFETY: NULL or a live handle; the buffer is the caller's promise.
        let m = unsafe { mesh_ref(mesh, "mesh") }?;
        let flat = m.triangles().as_flattened();
        // Indices are below i32::MAX, so the bits are the same.
        let flat: &[i32] = unsafe { std::slice::from_raw_parts(flat.as_ptr().cast(), flat.len()) };
        unsafe { copy_out(flat, buffer, capacity, needed) }
    })
}
