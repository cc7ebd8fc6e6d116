//! Reading and writing mesh files.

use super::guard::{ffi_guard, non_null};
use super::mesh::{mesh_ref, umesh_mesh};
use super::status::umesh_status;
use crate::error::Result;
use std::ffi::{CStr, OsStr, c_char};
use std::path::Path;

/// A caller's NUL-terminated path.
///
/// # Safety
/// `path` must be NULL or a NUL-terminated string.
pub(crate) unsafe fn path_arg<'a>(path: *const c_char) -> Result<&'a Path> {
    non_null(path, "path")?;
    // SAFETY: non-null and NUL-terminated by contract.
    let bytes = unsafe { CStr::from_ptr(path) }.to_bytes();
    #[cfg(unix)]
    let os: &OsStr = std::os::unix::ffi::OsStrExt::from_bytes(bytes);
    #[cfg(not(unix))]
    let os: &OsStr = OsStr::new(
        std::str::from_utf8(bytes)
            .map_err(|_| crate::Error::invalid_argument("argument 'path' is not valid UTF-8"))?,
    );
    Ok(Path::new(os))
}

/// A new handle for a mesh read from a file, with its markers.
pub(crate) fn file_handle(file: crate::io::MeshFile) -> *mut umesh_mesh {
    let h = umesh_mesh::into_raw(file.mesh);
    // SAFETY: just made.
    unsafe { (*h).labels = file.labels };
    h
}

/// Reads a mesh file; the format comes from the extension (.off .obj .stl .ply .ele/.node
/// .msh .vtk .cgns .wrl .iv; see umesh_mesh_read_format). Markers in the file are kept (see
/// umesh_mesh_vertex_markers).
///
/// path: NUL-terminated file name; read, not retained.
/// out: receives a new mesh owned by the caller (release with umesh_mesh_free), or NULL on
///      failure. Polygon faces are split into triangles that keep the face's winding, are not
///      inverted and never join two vertices already joined by an edge; vertex i is the file's
///      vertex i (a face that can only be split that way with a centroid vertex gets one,
///      appended).
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (path or out NULL, unknown extension),
/// UMESH_ERR_IO (the file cannot be read), UMESH_ERR_PARSE (malformed or truncated; the
/// message gives the path and the line or byte offset), UMESH_ERR_LIMIT (more than INT32_MAX
/// vertices or triangles).
/// Reentrant.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_read(
    path: *const c_char,
    out: *mut *mut umesh_mesh,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        // SAFETY: `out` is non-NULL; `path` is the caller's string.
        unsafe { out.write(std::ptr::null_mut()) };
        let path = unsafe { path_arg(path) }?;
        let file = crate::io::read_file(path)?;
        unsafe { out.write(file_handle(file)) };
        Ok(())
    })
}

/// Writes a mesh file; the format comes from the extension (.off .obj .stl (binary) .ply
/// (binary little-endian) .ele (Triangle) .msh (4.1 ASCII) .vtk (binary unstructured grid)
/// .vtu (base64) .cgns; umesh_mesh_write_format picks other encodings), with the mesh's
/// markers where the format has a place for them. Coordinates are
/// written in the shortest form that reads back to the same double; 2D meshes get z = 0.
///
/// mesh: read, not changed. path: NUL-terminated file name; an existing file is replaced.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh or path NULL, unknown extension),
/// UMESH_ERR_IO (the file cannot be written; a partial file is removed).
/// Thread-safe: the mesh is only read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_write(
    mesh: *const umesh_mesh,
    path: *const c_char,
) -> umesh_status {
    ffi_guard(|| {
        // SAFETY: NULL or a live handle; the path is the caller's string.
        let m = unsafe { mesh_ref(mesh, "mesh") }?;
        let path = unsafe { path_arg(path) }?;
        let format = crate::io::Format::from_path(path)?;
        crate::io::write_file(
            m,
            &super::surface::labels_of(unsafe { &*mesh }),
            path,
            format,
        )
    })
}
