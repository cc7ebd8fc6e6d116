//! Queries on a Delaunay triangulation: nearest neighbours, minimum spanning tree,
//! interpolation.

use super::guard::{count_arg, ffi_guard, input_slice, non_null};
use super::mesh::{handle_ref, umesh_mesh};
use super::status::umesh_status;
use crate::delaunay::queries::{self, DelaunayRef};
use crate::error::Result;
use crate::mesh::NONE;

fn delaunay_of(h: &umesh_mesh) -> DelaunayRef<'_> {
    DelaunayRef {
        mesh: &h.mesh,
        duplicate_of: &h.duplicate_of,
    }
}

/// The nearest other point of every vertex of a Delaunay triangulation (always a Delaunay
/// edge).
///
/// mesh: a mesh from umesh_delaunay (or a Delaunay triangulation read from a file).
/// nearest: room for num_vertices int32_t; receives for each vertex the index of its nearest
///          other vertex (ties to the smaller index; a duplicate's is the point it repeats),
///          or -1 for a vertex with no other.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (a pointer NULL, a 3D mesh),
/// UMESH_ERR_TOPOLOGY (a non-manifold edge). Thread-safe: the mesh is only read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_nearest_neighbors(
    mesh: *const umesh_mesh,
    nearest: *mut i32,
) -> umesh_status {
    ffi_guard(|| {
        // SAFETY: NULL or a live handle; `nearest` holds num_vertices ints by contract.
        let h = unsafe { handle_ref(mesh, "mesh") }?;
        non_null(nearest, "nearest")?;
        let nn = queries::nearest_neighbours(delaunay_of(h))?;
        for (i, &w) in nn.iter().enumerate() {
            unsafe {
                nearest
                    .add(i)
                    .write_unaligned(if w == NONE { -1 } else { w as i32 })
            };
        }
        Ok(())
    })
}

/// The Euclidean minimum spanning tree of the vertices of a Delaunay triangulation, by
/// Kruskal's algorithm on its edges (duplicates are joined to the point they repeat).
///
/// edges: room for 2*(num_vertices - 1) int32_t; receives the tree's edges as vertex pairs,
///        by increasing length.
/// num_edges: receives the number of edges (num_vertices - 1 for a non-empty mesh).
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (a pointer NULL, a 3D mesh),
/// UMESH_ERR_TOPOLOGY (a non-manifold edge). Thread-safe: the mesh is only read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_euclidean_mst(
    mesh: *const umesh_mesh,
    edges: *mut i32,
    num_edges: *mut i32,
) -> umesh_status {
    ffi_guard(|| {
        // SAFETY: NULL or a live handle; `edges` holds 2*(num_vertices-1) ints by contract.
        let h = unsafe { handle_ref(mesh, "mesh") }?;
        non_null(num_edges, "num_edges")?;
        if h.mesh.num_vertices() > 1 {
            non_null(edges, "edges")?;
        }
        let tree = queries::euclidean_mst(delaunay_of(h))?;
        for (k, e) in tree.iter().enumerate() {
            unsafe {
                edges.add(2 * k).write_unaligned(e[0] as i32);
                edges.add(2 * k + 1).write_unaligned(e[1] as i32);
            }
        }
        unsafe { num_edges.write_unaligned(tree.len() as i32) };
        Ok(())
    })
}

type Interpolator = fn(DelaunayRef, &[f64], &[f64]) -> Result<Vec<f64>>;

unsafe fn interpolate(
    f: Interpolator,
    mesh: *const umesh_mesh,
    values: *const f64,
    queries_xy: *const f64,
    num_queries: i32,
    out: *mut f64,
) -> Result<()> {
    // SAFETY: NULL or a live handle; the arrays are the caller's promise.
    let h = unsafe { handle_ref(mesh, "mesh") }?;
    let nq = count_arg(num_queries, "num_queries")?;
    let values = unsafe { input_slice(values, h.mesh.num_vertices(), "values") }?;
    let q = unsafe { input_slice(queries_xy, 2 * nq, "queries") }?;
    if nq > 0 {
        non_null(out, "out")?;
    }
    let r = f(delaunay_of(h), values, q)?;
    for (k, v) in r.into_iter().enumerate() {
        unsafe { out.add(k).write_unaligned(v) };
    }
    Ok(())
}

/// Piecewise-linear interpolation of vertex data over a planar triangulation.
///
/// values: num_vertices doubles, one per vertex; read, not retained.
/// queries: 2*num_queries doubles (x y pairs); read, not retained.
/// out: room for num_queries doubles; receives the interpolated values, NaN outside the
///      triangulation; untouched on failure.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (a pointer NULL, num_queries < 0, a 3D
/// mesh), UMESH_ERR_INVALID_INPUT (a non-finite query, named; a mesh without triangles),
/// UMESH_ERR_TOPOLOGY (a non-manifold edge). Thread-safe: the mesh is only read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_interpolate_linear(
    mesh: *const umesh_mesh,
    values: *const f64,
    queries: *const f64,
    num_queries: i32,
    out: *mut f64,
) -> umesh_status {
    // SAFETY: forwarded from the caller.
    ffi_guard(|| unsafe {
        interpolate(
            |d, v, q| queries::interpolate_linear(d, v, q),
            mesh,
            values,
            queries,
            num_queries,
            out,
        )
    })
}

/// Natural-neighbour (Sibson) interpolation of vertex data over a Delaunay triangulation:
/// weights are the areas the query point's Voronoi cell would take from its neighbours'.
/// Exact for linear data; NaN outside the hull; linear along hull edges.
///
/// Arguments, ownership and errors as for umesh_interpolate_linear; the mesh must be a
/// Delaunay triangulation (from umesh_delaunay). Thread-safe: the mesh is only read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_interpolate_natural(
    mesh: *const umesh_mesh,
    values: *const f64,
    queries: *const f64,
    num_queries: i32,
    out: *mut f64,
) -> umesh_status {
    // SAFETY: forwarded from the caller.
    ffi_guard(|| unsafe {
        interpolate(
            |d, v, q| queries::interpolate_natural(d, v, q),
            mesh,
            values,
            queries,
            num_queries,
            out,
        )
    })
}
