//! The topology report.

use super::guard::{ffi_guard, non_null};
use super::mesh::{mesh_ref, umesh_mesh};
use super::status::umesh_status;
use crate::error::{Error, Result};
use crate::mesh::{Topology, topology};

/// The combinatorial topology of a mesh, as umesh_mesh_topology() reports it. Counts are of
/// the mesh as stored: no vertex is welded by position.
#[repr(C)]
#[allow(non_camel_case_types)]
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct umesh_topology {
    /// All vertices, referenced or not.
    pub num_vertices: i32,
    /// Vertices referenced by no triangle.
    pub num_isolated_vertices: i32,
    /// Distinct undirected edges.
    pub num_edges: i32,
    /// Triangles.
    pub num_triangles: i32,
    /// Edges with exactly one triangle.
    pub num_boundary_edges: i32,
    /// Closed chains of boundary edges, after each non-manifold vertex is split into its fans.
    pub num_boundary_loops: i32,
    /// Edges with three or more triangles.
    pub num_nonmanifold_edges: i32,
    /// Vertices whose triangles form more than one fan.
    pub num_nonmanifold_vertices: i32,
    /// Components of triangles joined across edges shared by exactly two triangles (a
    /// non-manifold edge separates the sheets that meet there).
    pub num_components: i32,
    /// Referenced vertices - edges + triangles.
    pub euler_characteristic: i32,
    /// Sum over components of (2 - chi - boundary loops)/2, taken after splitting non-manifold
    /// vertices into their fans; -1 when an edge is non-manifold or the mesh is not orientable.
    pub genus: i32,
    /// 1 when there is no non-manifold edge and no non-manifold vertex, else 0.
    pub is_manifold: i32,
    /// 1 when every component can be oriented so that each two-triangle edge is traversed once
    /// in each direction, else 0.
    pub is_orientable: i32,
    /// 1 when every edge shared by exactly two triangles is traversed once in each direction,
    /// else 0.
    pub is_consistently_oriented: i32,
    /// 1 when there is at least one triangle and no boundary edge, else 0.
    pub is_closed: i32,
}

fn convert(t: &Topology) -> Result<umesh_topology> {
    let i = |v: usize, what: &str| {
        i32::try_from(v).map_err(|_| Error::limit(format!("{what} ({v}) does not fit in int32_t")))
    };
    let euler = i32::try_from(t.euler_characteristic).map_err(|_| {
        Error::limit(format!(
            "the Euler characteristic ({}) does not fit in int32_t",
            t.euler_characteristic
        ))
    })?;
    let genus = match t.genus {
        Some(g) => i32::try_from(g)
            .map_err(|_| Error::limit(format!("the genus ({g}) does not fit in int32_t")))?,
        None => -1,
    };
    Ok(umesh_topology {
        num_vertices: i(t.num_vertices, "the vertex count")?,
        num_isolated_vertices: i(t.num_isolated_vertices, "the isolated vertex count")?,
        num_edges: i(t.num_edges, "the edge count")?,
        num_triangles: i(t.num_triangles, "the triangle count")?,
        num_boundary_edges: i(t.num_boundary_edges, "the boundary edge count")?,
        num_boundary_loops: i(t.num_boundary_loops, "the boundary loop count")?,
        num_nonmanifold_edges: i(t.num_nonmanifold_edges, "the non-manifold edge count")?,
        num_nonmanifold_vertices: i(t.num_nonmanifold_vertices, "the non-manifold vertex count")?,
        num_components: i(t.num_components, "the component count")?,
        euler_characteristic: euler,
        genus,
        is_manifold: t.is_manifold as i32,
        is_orientable: t.is_orientable as i32,
        is_consistently_oriented: t.is_consistently_oriented as i32,
        is_closed: t.is_closed as i32,
    })
}

/// Computes the topology of a mesh in time linear in its size.
///
/// mesh: read, not changed. out: receives the report; untouched on failure.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh or out NULL), UMESH_ERR_LIMIT (a
/// count does not fit in int32_t, possible only for meshes near INT32_MAX triangles).
/// Thread-safe: the mesh is only read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_topology(
    mesh: *const umesh_mesh,
    out: *mut umesh_topology,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        // SAFETY: NULL or a live handle; `out` is non-NULL and writable by contract.
        let m = unsafe { mesh_ref(mesh, "mesh") }?;
        let report = convert(&topology(m))?;
        unsafe { out.write_unaligned(report) };
        Ok(())
    })
}
