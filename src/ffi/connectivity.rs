//! Half-edge connectivity, edge lists, vertex → triangle lists and dual control volumes.

use super::guard::{ffi_guard, ffi_guard_value, index_arg, non_null, put_view, view_or_null};
use super::mesh::{mesh_ref, umesh_mesh};
use super::status::umesh_status;
use crate::error::{Error, ErrorKind, Result};
use crate::mesh::NONE;
use crate::mesh::connectivity::{Connectivity, edge_list};
use crate::mesh::dual::{DualKind, dual};

fn to_i32(v: &[u32]) -> Result<Vec<i32>> {
    if v.len() > i32::MAX as usize {
        return Err(Error::limit("more than INT32_MAX entries"));
    }
    Ok(v.iter()
        .map(|&x| if x == NONE { -1 } else { x as i32 })
        .collect())
}

/// Lists of indices as CSR (boundary loops, vertex → triangle lists), owned by the library.
pub struct umesh_lists {
    offsets: Vec<i32>,
    items: Vec<i32>,
}

impl umesh_lists {
    fn new(lists: impl Iterator<Item = Vec<u32>>) -> Result<*mut umesh_lists> {
        let mut offsets = vec![0i32];
        let mut items = Vec::new();
        for l in lists {
            items.extend(to_i32(&l)?);
            let n = i32::try_from(items.len())
                .map_err(|_| Error::limit("more than INT32_MAX list entries"))?;
            offsets.push(n);
        }
        Ok(Box::into_raw(Box::new(umesh_lists { offsets, items })))
    }
}

/// The number of lists; 0 when lists is NULL.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_lists_count(lists: *const umesh_lists) -> i32 {
    ffi_guard_value(0, || {
        unsafe { lists.as_ref() }.map_or(0, |l| l.offsets.len() as i32 - 1)
    })
}

/// A borrowed view of count + 1 offsets: list k is items[offsets[k] .. offsets[k+1]). Valid
/// until umesh_lists_free; NULL when lists is NULL.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_lists_offsets(lists: *const umesh_lists) -> *const i32 {
    ffi_guard_value(std::ptr::null(), || {
        unsafe { lists.as_ref() }.map_or(std::ptr::null(), |l| l.offsets.as_ptr())
    })
}

/// A borrowed view of the items of all lists. Valid until umesh_lists_free; NULL when lists is
/// NULL or every list is empty.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_lists_items(lists: *const umesh_lists) -> *const i32 {
    ffi_guard_value(std::ptr::null(), || {
        unsafe { lists.as_ref() }.map_or(std::ptr::null(), |l| view_or_null(&l.items))
    })
}

/// Releases lists (NULL is a no-op).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_lists_free(lists: *mut umesh_lists) {
    // SAFETY: NULL or a handle from this library, released once by the caller's contract.
    ffi_guard_value((), || unsafe { super::guard::release(lists) })
}

/// The half-edge connectivity of a mesh (a snapshot: later changes to the mesh do not reach
/// it), owned by the caller.
pub struct umesh_connectivity {
    mesh: crate::mesh::TriMesh,
    vertex_out_u32: Vec<u32>,
    degree: Vec<u32>,
    twins: Vec<i32>,
    vertex_out: Vec<i32>,
    neighbors: Vec<i32>,
}

/// Builds the implicit half-edge structure of a mesh in linear time: half-edge h = 3*t + i
/// runs from corner i to corner (i+1)%3 of triangle t.
///
/// out: receives a new connectivity owned by the caller (umesh_connectivity_free), NULL on
///      failure.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh or out NULL), UMESH_ERR_TOPOLOGY (an
/// edge of three or more triangles, or two triangles traversing an edge the same way; named:
/// umesh_mesh_repair fixes both), UMESH_ERR_LIMIT. Thread-safe: the mesh is only read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_connectivity(
    mesh: *const umesh_mesh,
    out: *mut *mut umesh_connectivity,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        unsafe { out.write(std::ptr::null_mut()) };
        let m = unsafe { mesh_ref(mesh, "mesh") }?;
        let mesh = m.clone();
        let c = Connectivity::new(&mesh)?;
        let twins = to_i32(c.twins())?;
        let vertex_out = to_i32(c.vertex_out())?;
        let neighbors = to_i32(c.neighbors().as_flattened())?;
        let (vertex_out_u32, degree) = c.into_arrays();
        let h = umesh_connectivity {
            mesh,
            vertex_out_u32,
            degree,
            twins,
            vertex_out,
            neighbors,
        };
        unsafe { out.write(Box::into_raw(Box::new(h))) };
        Ok(())
    })
}

/// Releases a connectivity (NULL is a no-op).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_connectivity_free(c: *mut umesh_connectivity) {
    // SAFETY: NULL or a handle from this library, released once by the caller's contract.
    ffi_guard_value((), || unsafe { super::guard::release(c) })
}

/// A borrowed view of the twin of each half-edge (3 per triangle), -1 on the boundary. Valid
/// until umesh_connectivity_free; NULL when c is NULL or there are no triangles.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_connectivity_twins(c: *const umesh_connectivity) -> *const i32 {
    ffi_guard_value(std::ptr::null(), || {
        unsafe { c.as_ref() }.map_or(std::ptr::null(), |c| view_or_null(&c.twins))
    })
}

/// A borrowed view of one outgoing half-edge per vertex (-1 for an isolated vertex; the
/// boundary half-edge for a boundary vertex). Valid until umesh_connectivity_free; NULL when c
/// is NULL or there are no vertices.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_connectivity_vertex_out(c: *const umesh_connectivity) -> *const i32 {
    ffi_guard_value(std::ptr::null(), || {
        unsafe { c.as_ref() }.map_or(std::ptr::null(), |c| view_or_null(&c.vertex_out))
    })
}

/// A borrowed view of the three neighbours of each triangle (across edge i from corner i to
/// corner i+1), -1 on the boundary. Valid until umesh_connectivity_free; NULL when c is NULL or
/// there are no triangles.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_connectivity_neighbors(c: *const umesh_connectivity) -> *const i32 {
    ffi_guard_value(std::ptr::null(), || {
        unsafe { c.as_ref() }.map_or(std::ptr::null(), |c| view_or_null(&c.neighbors))
    })
}

/// The one-ring of a vertex in order around it (counter-clockwise for counter-clockwise
/// triangles): num_triangles triangles, and num_triangles vertices (interior vertex: triangle k
/// lies between vertices k and k+1 cyclically) or num_triangles + 1 (boundary vertex: the first
/// and last are its boundary neighbours).
///
/// vertices, triangles: caller buffers of capacity entries each (either may be NULL when not
///                      wanted). num_triangles: receives the triangle count. on_boundary:
///                      receives 1 on the boundary, else 0 (may be NULL).
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (c or num_triangles NULL, vertex out of
/// range, capacity < 0), UMESH_ERR_TOPOLOGY (the vertex's triangles form several fans),
/// UMESH_ERR_BUFFER_TOO_SMALL (capacity below the vertex count of the ring; *num_triangles
/// still receives the triangle count, and nothing else is written). Thread-safe.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_connectivity_vertex_ring(
    c: *const umesh_connectivity,
    vertex: i32,
    vertices: *mut i32,
    triangles: *mut i32,
    capacity: i32,
    num_triangles: *mut i32,
    on_boundary: *mut i32,
) -> umesh_status {
    ffi_guard(|| {
        non_null(c, "c")?;
        non_null(num_triangles, "num_triangles")?;
        let c = unsafe { &*c };
        let conn = Connectivity::with_arrays(&c.mesh, &c.vertex_out_u32, &c.degree)?;
        let v = index_arg(vertex, conn.num_vertices(), "vertex")?;
        let cap = super::guard::count_arg(capacity, "capacity")?;
        let r = conn.one_ring(v)?;
        unsafe { num_triangles.write_unaligned(r.triangles.len() as i32) };
        if r.vertices.len() > cap {
            return Err(Error::new(
                ErrorKind::BufferTooSmall,
                format!(
                    "vertex {v}'s ring has {} vertices; capacity is {cap}",
                    r.vertices.len()
                ),
            ));
        }
        if !vertices.is_null() {
            for (i, &x) in r.vertices.iter().enumerate() {
                unsafe { vertices.add(i).write_unaligned(x as i32) };
            }
        }
        if !triangles.is_null() {
            for (i, &x) in r.triangles.iter().enumerate() {
                unsafe { triangles.add(i).write_unaligned(x as i32) };
            }
        }
        if !on_boundary.is_null() {
            unsafe { on_boundary.write_unaligned(r.boundary as i32) };
        }
        Ok(())
    })
}

/// The boundary loops as vertex lists, the interior on the left of each step (a vertex where
/// several fans meet appears in each loop through it).
///
/// out: receives new lists owned by the caller (umesh_lists_free), NULL on failure.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (c or out NULL). Thread-safe.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_connectivity_boundary_loops(
    c: *const umesh_connectivity,
    out: *mut *mut umesh_lists,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        unsafe { out.write(std::ptr::null_mut()) };
        non_null(c, "c")?;
        let c = unsafe { &*c };
        let conn = Connectivity::with_arrays(&c.mesh, &c.vertex_out_u32, &c.degree)?;
        let l = umesh_lists::new(conn.boundary_loops().into_iter())?;
        unsafe { out.write(l) };
        Ok(())
    })
}

/// The triangles of each vertex, by increasing triangle, as lists (one per vertex).
///
/// out: receives new lists owned by the caller (umesh_lists_free), NULL on failure.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh or out NULL), UMESH_ERR_LIMIT.
/// Thread-safe.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_vertex_triangles(
    mesh: *const umesh_mesh,
    out: *mut *mut umesh_lists,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        unsafe { out.write(std::ptr::null_mut()) };
        let m = unsafe { mesh_ref(mesh, "mesh") }?;
        let lists = umesh_lists::new(
            crate::mesh::edges::vertex_triangles(m.triangles(), m.num_vertices()).into_iter(),
        )?;
        unsafe { out.write(lists) };
        Ok(())
    })
}

/// The finite-volume edge structure of a mesh, owned by the caller.
pub struct umesh_edges {
    vertices: Vec<i32>,
    triangles: Vec<i32>,
    of_triangles: Vec<i32>,
}

/// Lists the undirected edges (sorted by endpoints, smaller first) with their one or two
/// triangles, and each triangle's three edges, in linear time.
///
/// out: receives new edges owned by the caller (umesh_edges_free), NULL on failure.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh or out NULL), UMESH_ERR_TOPOLOGY (an
/// edge of three or more triangles, named). Thread-safe.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_edges(
    mesh: *const umesh_mesh,
    out: *mut *mut umesh_edges,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        unsafe { out.write(std::ptr::null_mut()) };
        let m = unsafe { mesh_ref(mesh, "mesh") }?;
        let e = edge_list(m)?;
        let h = umesh_edges {
            vertices: to_i32(e.vertices.as_flattened())?,
            triangles: to_i32(e.triangles.as_flattened())?,
            of_triangles: to_i32(e.of_triangle.as_flattened())?,
        };
        unsafe { out.write(Box::into_raw(Box::new(h))) };
        Ok(())
    })
}

/// The number of edges; 0 when edges is NULL.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_edges_count(edges: *const umesh_edges) -> i32 {
    ffi_guard_value(0, || {
        unsafe { edges.as_ref() }.map_or(0, |e| (e.vertices.len() / 2) as i32)
    })
}

/// Borrowed views (valid until umesh_edges_free; each pointer may be NULL when not wanted):
/// vertices, 2 per edge (smaller first); triangles, 2 per edge (the one on the left of
/// smaller → larger first, -1 for the missing one on the boundary); of_triangles, 3 per
/// triangle (the edge of each half-edge i → i+1).
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (edges NULL). Thread-safe.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_edges_view(
    edges: *const umesh_edges,
    vertices: *mut *const i32,
    triangles: *mut *const i32,
    of_triangles: *mut *const i32,
) -> umesh_status {
    ffi_guard(|| {
        non_null(edges, "edges")?;
        let e = unsafe { &*edges };
        // SAFETY: NULL or the caller's writable pointers.
        unsafe {
            put_view(vertices, &e.vertices);
            put_view(triangles, &e.triangles);
            put_view(of_triangles, &e.of_triangles);
        }
        Ok(())
    })
}

/// Releases edges (NULL is a no-op).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_edges_free(edges: *mut umesh_edges) {
    // SAFETY: NULL or a handle from this library, released once by the caller's contract.
    ffi_guard_value((), || unsafe { super::guard::release(edges) })
}

/// Which dual control volumes umesh_mesh_dual builds.
pub type umesh_dual_kind = i32;
/// Edge midpoints joined to triangle centroids (the median dual).
pub const UMESH_DUAL_MEDIAN: umesh_dual_kind = 0;
/// Centroids of neighbouring triangles joined directly (the centroid dual).
pub const UMESH_DUAL_CENTROID: umesh_dual_kind = 1;
/// Circumcentres joined to edge midpoints (the Voronoi or Dirichlet dual).
pub const UMESH_DUAL_VORONOI: umesh_dual_kind = 2;

/// Dual control volumes of a mesh, owned by the caller.
pub struct umesh_dual {
    areas: Vec<f64>,
    edges: Vec<i32>,
    normals: Vec<f64>,
    lengths: Vec<f64>,
    polygon_offsets: Vec<i32>,
    polygon_points: Vec<f64>,
}

/// Builds the dual control volumes of a planar mesh or a surface for vertex-centred finite
/// volumes: per vertex its control-volume area (summing to the mesh area; pieces are signed in
/// their triangle's plane, so a Voronoi cell of a non-Delaunay mesh may be negative) and
/// polygon, per edge (numbered as umesh_mesh_edges numbers them) its dual face's integrated
/// normal (length times unit normal, pointing from the smaller to the larger vertex's cell)
/// and length.
///
/// out: receives a new dual owned by the caller (umesh_dual_free), NULL on failure.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh or out NULL, a bad kind),
/// UMESH_ERR_TOPOLOGY (an edge of three or more triangles). Thread-safe.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_dual(
    mesh: *const umesh_mesh,
    kind: umesh_dual_kind,
    out: *mut *mut umesh_dual,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        unsafe { out.write(std::ptr::null_mut()) };
        let m = unsafe { mesh_ref(mesh, "mesh") }?;
        let k = match kind {
            UMESH_DUAL_MEDIAN => DualKind::Median,
            UMESH_DUAL_CENTROID => DualKind::Centroid,
            UMESH_DUAL_VORONOI => DualKind::Voronoi,
            _ => {
                return Err(Error::invalid_argument(format!(
                    "argument 'kind' is {kind}; it must be UMESH_DUAL_MEDIAN, _CENTROID or _VORONOI"
                )));
            }
        };
        let d = dual(m, k)?;
        let h = umesh_dual {
            areas: d.areas,
            edges: to_i32(d.edges.vertices.as_flattened())?,
            normals: d.face_normals.as_flattened().to_vec(),
            lengths: d.face_lengths,
            polygon_offsets: to_i32(&d.polygon_offsets)?,
            polygon_points: d.polygon_points.as_flattened().to_vec(),
        };
        unsafe { out.write(Box::into_raw(Box::new(h))) };
        Ok(())
    })
}

/// Borrowed views of a dual (valid until umesh_dual_free; each pointer may be NULL when not
/// wanted): areas, one per vertex; edges, 2 vertices per edge; face_normals, 3 per edge;
/// face_lengths, one per edge; polygon_offsets, num_vertices + 1 offsets into polygon_points,
/// 3 coordinates per point (z = 0 in 2D). num_edges receives the edge count (may be NULL).
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (dual NULL). Thread-safe.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_dual_view(
    dual: *const umesh_dual,
    num_edges: *mut i32,
    areas: *mut *const f64,
    edges: *mut *const i32,
    face_normals: *mut *const f64,
    face_lengths: *mut *const f64,
    polygon_offsets: *mut *const i32,
    polygon_points: *mut *const f64,
) -> umesh_status {
    ffi_guard(|| {
        non_null(dual, "dual")?;
        let d = unsafe { &*dual };
        if !num_edges.is_null() {
            unsafe { num_edges.write_unaligned(d.lengths.len() as i32) };
        }
        // SAFETY: NULL or the caller's writable pointers.
        unsafe {
            put_view(areas, &d.areas);
            put_view(edges, &d.edges);
            put_view(face_normals, &d.normals);
            put_view(face_lengths, &d.lengths);
            put_view(polygon_offsets, &d.polygon_offsets);
            put_view(polygon_points, &d.polygon_points);
        }
        Ok(())
    })
}

/// Releases a dual (NULL is a no-op).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_dual_free(dual: *mut umesh_dual) {
    // SAFETY: NULL or a handle from this library, released once by the caller's contract.
    ffi_guard_value((), || unsafe { super::guard::release(dual) })
}
