//! Refinement of an existing planar mesh by a per-triangle area bound.

use super::guard::{ffi_guard, input_slice, non_null};
use super::mesh::{Constrained, handle_ref, umesh_mesh};
use super::status::umesh_status;
use super::triangulate::{
    DEFAULT_OPTIONS, umesh_refinement, umesh_triangulate_options, with_refinement,
};
use crate::refine::adapt::refine_mesh;
use crate::refine::quality::Outcome;

/// Refines an existing planar mesh (adaptive refinement from a solver's error estimate): every
/// output triangle lying in input triangle t has area at most max_area[t] (<= 0: no bound
/// there), and the quality and size options apply as in umesh_triangulate (min_angle_deg,
/// max_area everywhere, size, max_steiner_points, conforming, no_boundary_steiner, progress;
/// the PSLG-only options are not used). Vertex i of the result is vertex i of the input
/// (Steiner points follow); the boundary edges and the mesh's constrained edges (from
/// umesh_triangulate, or marked edges) stay as unions of output edges and keep their markers;
/// region attributes, triangle markers and vertex markers carry over (new vertices get 0).
///
/// mesh: read, not changed. max_area: num_triangles doubles, or NULL for no per-triangle bound.
/// options: NULL for the defaults. out: receives a new mesh owned by the caller
/// (umesh_mesh_free), NULL on failure; umesh_mesh_refinement tells how refinement ended.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh or out NULL, a 3D mesh, a bad option
/// as umesh_triangulate says), UMESH_ERR_INVALID_INPUT (a clockwise or degenerate triangle, a
/// NaN bound; named), UMESH_ERR_TOPOLOGY (a non-manifold mesh), UMESH_ERR_CANCELLED,
/// UMESH_ERR_LIMIT (the point budget: *out holds the valid mesh so far). Reentrant.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_refine(
    mesh: *const umesh_mesh,
    max_area: *const f64,
    options: *const umesh_triangulate_options,
    out: *mut *mut umesh_mesh,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        unsafe { out.write(std::ptr::null_mut()) };
        // SAFETY: NULL or a live handle.
        let h = unsafe { handle_ref(mesh, "mesh") }?;
        let m = &h.mesh;
        let bounds = if max_area.is_null() {
            &[][..]
        } else {
            // SAFETY: the caller promises one double per triangle.
            unsafe { input_slice(max_area, m.num_triangles(), "max_area") }?
        };
        let o = unsafe { options.as_ref() }
            .copied()
            .unwrap_or(DEFAULT_OPTIONS);
        // The constrained edges and their markers: a triangulation's, or the marked edges.
        let labels = super::surface::labels_of(h);
        let a = with_refinement(&o, |q, size, progress| {
            refine_mesh(m, &labels.edges, bounds, q, size, progress)
        })?;
        let r = &a.refined;
        let report = umesh_refinement::from(r);
        let segment_marker = |s: u32| -> i32 {
            a.segment_source
                .get(s as usize)
                .copied()
                .flatten()
                .map_or(0, |k| labels.edge_markers[k])
        };
        let cdt = &r.cdt;
        let old_attributes = h.constrained.as_ref().map(|c| &c.attributes);
        let extra = Constrained {
            report: Some(report),
            edges: cdt
                .constrained_edges
                .iter()
                .flat_map(|e| [e[0] as i32, e[1] as i32])
                .collect(),
            segments: cdt.edge_segment.iter().map(|&s| s as i32).collect(),
            markers: cdt
                .edge_segment
                .iter()
                .map(|&s| segment_marker(s))
                .collect(),
            attributes: match old_attributes {
                Some(at) if !at.is_empty() => {
                    a.triangle_origin.iter().map(|&t| at[t as usize]).collect()
                }
                _ => vec![0.0; cdt.mesh.num_triangles()],
            },
            vertex_kinds: {
                // The input mesh's vertices keep their kinds (input, by default); the rest
                // are Steiner points.
                let mut k = h
                    .constrained
                    .as_ref()
                    .map(|c| c.vertex_kinds.clone())
                    .unwrap_or_else(|| {
                        vec![super::triangulate::UMESH_VERTEX_INPUT; m.num_vertices()]
                    });
                k.resize(
                    cdt.mesh.num_vertices(),
                    super::triangulate::UMESH_VERTEX_STEINER,
                );
                k
            },
        };
        let mut out_labels = crate::io::Labels::default();
        if !h.labels.vertex_markers.is_empty() {
            out_labels.vertex_markers = h.labels.vertex_markers.clone();
            out_labels.vertex_markers.resize(cdt.mesh.num_vertices(), 0);
        }
        if !h.labels.triangle_markers.is_empty() {
            out_labels.triangle_markers = a
                .triangle_origin
                .iter()
                .map(|&t| h.labels.triangle_markers[t as usize])
                .collect();
        }
        if !h.labels.edges.is_empty() {
            out_labels.edges = cdt.constrained_edges.clone();
            out_labels.edge_markers = extra.markers.clone();
        }
        let budget_hit = r.outcome != Outcome::Complete;
        let handle = umesh_mesh::with_duplicates(cdt.mesh.clone(), cdt.duplicate_of.clone());
        // SAFETY: just made; `out` is non-NULL.
        unsafe {
            (*handle).constrained = Some(extra);
            (*handle).labels = out_labels;
            out.write(handle);
        }
        if budget_hit {
            return Err(super::triangulate::budget_reached());
        }
        Ok(())
    })
}
