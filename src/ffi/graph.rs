//! Graphs through C: CSR views, graphs of meshes, orderings, renumbering, bandwidth metrics
//! and bounded orientations.

use super::guard::{count_arg, ffi_guard, ffi_guard_value, index_arg, input_slice, non_null};
use super::mesh::{handle_mut, mesh_ref, umesh_mesh};
use super::status::umesh_status;
use crate::error::{Error, Result};
use crate::graph::{self, Graph, MeshGraph, Ordering, Orientation};
use crate::mesh::NONE;

/// A caller's graph in compressed sparse row form, as METIS takes it: the neighbours of
/// vertex v are adjncy[xadj[v] .. xadj[v+1]-1], every edge listed from both ends, no
/// self-loops, no repeated neighbours. The arrays are read, never retained.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct umesh_csr {
    /// The number of vertices (>= 0).
    pub num_vertices: i32,
    /// num_vertices + 1 offsets, starting at 0.
    pub xadj: *const i32,
    /// xadj[num_vertices] neighbour indices.
    pub adjncy: *const i32,
    /// num_vertices weights >= 0, or NULL for unit weights.
    pub vertex_weights: *const i32,
    /// One weight >= 0 per adjncy entry (equal for the two entries of an edge), or NULL.
    pub edge_weights: *const i32,
}

/// An owned graph made by umesh (umesh_mesh_graph); read it through umesh_graph_view.
pub struct umesh_graph {
    graph: Graph,
}

/// umesh_mesh_graph kind: vertices joined by the mesh's edges.
pub const UMESH_GRAPH_VERTEX: i32 = 0;
/// umesh_mesh_graph kind: triangles joined across shared edges (the dual graph).
pub const UMESH_GRAPH_DUAL: i32 = 1;

/// A vertex ordering method (one of the UMESH_ORDERING_* values).
pub type umesh_ordering = i32;
/// Cuthill-McKee from pseudo-peripheral vertices, neighbours by increasing degree.
pub const UMESH_ORDERING_CUTHILL_MCKEE: umesh_ordering = 0;
/// Reverse Cuthill-McKee: the Cuthill-McKee band with a smaller profile.
pub const UMESH_ORDERING_REVERSE_CUTHILL_MCKEE: umesh_ordering = 1;
/// Reverse Cuthill-McKee followed by Rosen's exchange pass (never a wider band).
pub const UMESH_ORDERING_ROSEN: umesh_ordering = 2;
/// Sloan's profile-reducing ordering.
pub const UMESH_ORDERING_SLOAN: umesh_ordering = 3;
/// The Hilbert curve through the coordinates, for cache locality.
pub const UMESH_ORDERING_HILBERT: umesh_ordering = 4;

fn ordering(method: i32) -> Result<Ordering> {
    Ok(match method {
        UMESH_ORDERING_CUTHILL_MCKEE => Ordering::CuthillMcKee,
        UMESH_ORDERING_REVERSE_CUTHILL_MCKEE => Ordering::ReverseCuthillMcKee,
        UMESH_ORDERING_ROSEN => Ordering::Rosen,
        UMESH_ORDERING_SLOAN => Ordering::Sloan,
        UMESH_ORDERING_HILBERT => Ordering::Hilbert,
        m => {
            return Err(Error::invalid_argument(format!(
                "argument 'method' is {m}, not a UMESH_ORDERING_* value"
            )));
        }
    })
}

fn non_negative(values: &[i32], name: &str) -> Result<Vec<u32>> {
    values
        .iter()
        .enumerate()
        .map(|(i, &x)| {
            u32::try_from(x)
                .map_err(|_| Error::invalid_input(format!("{name}[{i}] is {x}; it must be >= 0")))
        })
        .collect()
}

/// Reads and checks a caller's CSR graph.
///
/// # Safety
/// `csr` must be NULL or point to a umesh_csr whose arrays have the sizes it states.
pub(crate) unsafe fn read_csr(csr: *const umesh_csr, name: &str) -> Result<Graph> {
    non_null(csr, name)?;
    // SAFETY: non-null; the caller promises a readable struct.
    let c = unsafe { csr.read_unaligned() };
    let n = count_arg(c.num_vertices, &format!("{name}->num_vertices"))?;
    // SAFETY: the caller promises the stated sizes.
    let xadj = unsafe { input_slice(c.xadj, n + 1, &format!("{name}->xadj")) }?;
    let xadj = non_negative(xadj, &format!("{name}->xadj"))?;
    let nnz = xadj[n] as usize;
    let adjncy = unsafe { input_slice(c.adjncy, nnz, &format!("{name}->adjncy")) }?;
    let adjncy = non_negative(adjncy, &format!("{name}->adjncy"))?;
    let vw = if c.vertex_weights.is_null() {
        None
    } else {
        Some(unsafe { input_slice(c.vertex_weights, n, "vertex_weights") }?.to_vec())
    };
    let ew = if c.edge_weights.is_null() {
        None
    } else {
        Some(unsafe { input_slice(c.edge_weights, nnz, "edge_weights") }?.to_vec())
    };
    Graph::new(xadj, adjncy, vw, ew).map_err(|e| e.context(name))
}

/// Reads optional coordinates: NULL is none; otherwise dim (2 or 3) per vertex.
///
/// # Safety
/// `coords`, when not NULL, must point to dim * n readable doubles.
pub(crate) unsafe fn read_coords<'a>(
    coords: *const f64,
    dim: i32,
    n: usize,
) -> Result<Option<(&'a [f64], usize)>> {
    if coords.is_null() {
        return Ok(None);
    }
    if dim != 2 && dim != 3 {
        return Err(Error::invalid_argument(format!(
            "argument 'dim' is {dim}; it must be 2 or 3"
        )));
    }
    let dim = dim as usize;
    // SAFETY: the caller promises dim * n doubles.
    let c = unsafe { input_slice(coords, n * dim, "coords") }?;
    Ok(Some((c, dim)))
}

/// Writes a permutation to a caller's array of `len` ints.
///
/// # Safety
/// `out` must be writable for `perm.len()` ints.
pub(crate) unsafe fn write_u32s(out: *mut i32, values: &[u32]) {
    for (i, &p) in values.iter().enumerate() {
        // SAFETY: the caller promises room.
        unsafe { out.add(i).write_unaligned(p as i32) };
    }
}

/// Builds the vertex graph (kind UMESH_GRAPH_VERTEX) or the dual graph (UMESH_GRAPH_DUAL:
/// triangles adjacent across an edge; all pairs around a non-manifold edge) of a mesh, in
/// linear time. Rows are sorted.
///
/// mesh: read, not retained. out: receives a new graph, owned by the caller (umesh_graph_free);
/// NULL on failure.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh or out NULL, an unknown kind),
/// UMESH_ERR_LIMIT (more than 2^31 - 1 adjacency entries).
/// Thread-safe: the mesh is only read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_graph(
    mesh: *const umesh_mesh,
    kind: i32,
    out: *mut *mut umesh_graph,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        unsafe { out.write(std::ptr::null_mut()) };
        // SAFETY: NULL or a live handle.
        let m = unsafe { mesh_ref(mesh, "mesh") }?;
        let kind = match kind {
            UMESH_GRAPH_VERTEX => MeshGraph::Vertex,
            UMESH_GRAPH_DUAL => MeshGraph::Dual,
            k => {
                return Err(Error::invalid_argument(format!(
                    "argument 'kind' is {k}, not UMESH_GRAPH_VERTEX or UMESH_GRAPH_DUAL"
                )));
            }
        };
        let g = Graph::of_mesh(m, kind);
        if g.adjncy().len() > i32::MAX as usize {
            return Err(Error::limit(format!(
                "the graph has {} adjacency entries; a umesh_csr holds at most 2^31 - 1",
                g.adjncy().len()
            )));
        }
        let h = umesh_graph { graph: g };
        unsafe { out.write(Box::into_raw(Box::new(h))) };
        Ok(())
    })
}

/// A borrowed CSR view of a graph from umesh_mesh_graph (unit weights: the weight pointers are
/// NULL), usable wherever a umesh_csr is taken, or by METIS directly.
///
/// view: receives pointers into the graph, valid until umesh_graph_free.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (graph or view NULL). Thread-safe.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_graph_view(
    graph: *const umesh_graph,
    view: *mut umesh_csr,
) -> umesh_status {
    ffi_guard(|| {
        non_null(graph, "graph")?;
        non_null(view, "view")?;
        // SAFETY: non-null live handle, writable view.
        let g = unsafe { &*graph };
        unsafe {
            view.write_unaligned(umesh_csr {
                // umesh_mesh_graph keeps offsets and vertex numbers below 2^31, so the u32
                // arrays read as int32_t as they are.
                num_vertices: g.graph.num_vertices() as i32,
                xadj: g.graph.xadj().as_ptr().cast::<i32>(),
                adjncy: g.graph.adjncy().as_ptr().cast::<i32>(),
                vertex_weights: std::ptr::null(),
                edge_weights: std::ptr::null(),
            })
        };
        Ok(())
    })
}

/// Releases a graph from umesh_mesh_graph; its views become invalid. NULL is a no-op.
/// Never fails.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_graph_free(graph: *mut umesh_graph) {
    // SAFETY: NULL or a handle from this library, released once by the caller's contract.
    ffi_guard_value((), || unsafe { super::guard::release(graph) })
}

/// Orders the vertices of a caller's graph.
///
/// graph: read, not retained; checked (UMESH_ERR_INVALID_INPUT names a bad offset, an
///        out-of-range, repeated or self neighbour, an edge listed one way only, or a
///        negative weight).
/// method: a UMESH_ORDERING_* value. coords/dim: dim (2 or 3) doubles per vertex, needed
///         by UMESH_ORDERING_HILBERT only (NULL otherwise).
/// perm: num_vertices ints receiving new->old: new vertex i is old vertex perm[i] (its
///       inverse, old->new, is iperm[perm[i]] = i). Untouched on failure.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (graph or perm NULL, an unknown method,
/// Hilbert without coordinates, dim not 2 or 3), UMESH_ERR_INVALID_INPUT. Thread-safe.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_graph_order(
    graph: *const umesh_csr,
    method: umesh_ordering,
    coords: *const f64,
    dim: i32,
    perm: *mut i32,
) -> umesh_status {
    ffi_guard(|| {
        // SAFETY: the caller promises the sizes its struct states.
        let g = unsafe { read_csr(graph, "graph") }?;
        let method = ordering(method)?;
        non_null(perm, "perm")?;
        let c = unsafe { read_coords(coords, dim, g.num_vertices()) }?;
        let p = graph::order(&g, method, c)?;
        unsafe { write_u32s(perm, &p) };
        Ok(())
    })
}

/// Improves an ordering by Rosen's exchanges; the bandwidth never increases.
///
/// perm: in and out, num_vertices ints, new->old; must be a permutation
///       (UMESH_ERR_INVALID_INPUT names the first bad entry; then perm is unchanged).
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (NULL arguments), UMESH_ERR_INVALID_INPUT.
/// Thread-safe.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_graph_rosen(
    graph: *const umesh_csr,
    perm: *mut i32,
) -> umesh_status {
    ffi_guard(|| {
        let g = unsafe { read_csr(graph, "graph") }?;
        non_null(perm, "perm")?;
        let current = unsafe { input_slice(perm as *const i32, g.num_vertices(), "perm") }?;
        let mut p = non_negative(current, "perm")?;
        graph::check_permutation(&p, g.num_vertices())?;
        graph::ordering::rosen(&g, &mut p);
        unsafe { write_u32s(perm, &p) };
        Ok(())
    })
}

/// How far an ordering spreads a graph's matrix from its diagonal.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default)]
pub struct umesh_ordering_metrics {
    /// The largest |new(u) - new(v)| over the edges.
    pub bandwidth: i32,
    /// The envelope: the sum over rows of the distance from the diagonal to the row's first
    /// entry (what a skyline solver stores below the diagonal).
    pub profile: i64,
    /// The edges farther than the band asked for from the diagonal.
    pub edges_outside_band: i64,
}

fn metrics_of(
    graph: *const umesh_csr,
    perm: *const i32,
    band: i32,
) -> Result<graph::OrderingMetrics> {
    let g = unsafe { read_csr(graph, "graph") }?;
    let band = u32::try_from(band).map_err(|_| {
        Error::invalid_argument(format!("argument 'band' is {band}; it must be >= 0"))
    })?;
    let p = if perm.is_null() {
        None
    } else {
        let s = unsafe { input_slice(perm, g.num_vertices(), "perm") }?;
        let p = non_negative(s, "perm")?;
        graph::check_permutation(&p, g.num_vertices())?;
        Some(p)
    };
    Ok(graph::ordering_metrics(&g, p.as_deref(), band))
}

/// The bandwidth, profile and edges outside a band of a graph numbered by perm.
///
/// perm: new->old (num_vertices ints), or NULL for the graph's own numbering.
/// band: the half-width whose outside edges are counted (>= 0).
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (graph or metrics NULL, band < 0),
/// UMESH_ERR_INVALID_INPUT (a bad graph, perm not a permutation). Thread-safe.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_graph_ordering_metrics(
    graph: *const umesh_csr,
    perm: *const i32,
    band: i32,
    metrics: *mut umesh_ordering_metrics,
) -> umesh_status {
    ffi_guard(|| {
        non_null(metrics, "metrics")?;
        let m = metrics_of(graph, perm, band)?;
        unsafe {
            metrics.write_unaligned(umesh_ordering_metrics {
                bandwidth: m.bandwidth as i32,
                profile: m.profile as i64,
                edges_outside_band: m.edges_outside_band as i64,
            })
        };
        Ok(())
    })
}

/// The bandwidth of a graph numbered by perm (new->old, or NULL for its own numbering).
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (graph or bandwidth NULL),
/// UMESH_ERR_INVALID_INPUT (a bad graph, perm not a permutation). Thread-safe.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_graph_bandwidth(
    graph: *const umesh_csr,
    perm: *const i32,
    bandwidth: *mut i32,
) -> umesh_status {
    ffi_guard(|| {
        non_null(bandwidth, "bandwidth")?;
        let m = metrics_of(graph, perm, 0)?;
        unsafe { bandwidth.write_unaligned(m.bandwidth as i32) };
        Ok(())
    })
}

/// Renumbers a mesh's vertices by an ordering of its vertex graph (Hilbert: of its
/// coordinates), and its triangles by their lowest new vertex; every triangle keeps its
/// orientation, so geometry and topology are unchanged. Per-vertex and per-triangle data the
/// mesh carries (duplicate map, constrained edges, region attributes) follow.
///
/// vertex_permutation: NULL, or num_vertices ints receiving new->old (new vertex i was old
///                     vertex vertex_permutation[i]).
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh NULL, an unknown method). The mesh is
/// unchanged on failure; borrowed views of it are invalid after a success. Not thread-safe for
/// the same mesh.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_reorder(
    mesh: *mut umesh_mesh,
    method: umesh_ordering,
    vertex_permutation: *mut i32,
) -> umesh_status {
    ffi_guard(|| unsafe { reorder(mesh, method, vertex_permutation, std::ptr::null_mut()) })
}

/// umesh_reorder, also reporting the triangle renumbering.
///
/// triangle_permutation: NULL, or num_triangles ints receiving new->old.
/// Errors and thread safety as umesh_reorder.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_reorder_with_triangles(
    mesh: *mut umesh_mesh,
    method: umesh_ordering,
    vertex_permutation: *mut i32,
    triangle_permutation: *mut i32,
) -> umesh_status {
    ffi_guard(|| unsafe { reorder(mesh, method, vertex_permutation, triangle_permutation) })
}

unsafe fn reorder(
    mesh: *mut umesh_mesh,
    method: i32,
    vperm: *mut i32,
    tperm: *mut i32,
) -> Result<()> {
    let method = ordering(method)?;
    // SAFETY: NULL or a live handle used by this thread alone.
    let h = unsafe { handle_mut(mesh, "mesh") }?;
    let r = graph::ordering::reorder_mesh(&h.mesh, method)?;
    let inv = graph::inverse_permutation(&r.vertex_perm);
    if !h.duplicate_of.is_empty() {
        h.duplicate_of = r
            .vertex_perm
            .iter()
            .map(|&old| match h.duplicate_of[old as usize] {
                NONE => NONE,
                d => inv[d as usize],
            })
            .collect();
    }
    if let Some(c) = h.constrained.as_mut() {
        for e in c.edges.chunks_exact_mut(2) {
            let (a, b) = (inv[e[0] as usize] as i32, inv[e[1] as usize] as i32);
            e[0] = a.min(b);
            e[1] = a.max(b);
        }
        if !c.attributes.is_empty() {
            c.attributes = r
                .triangle_perm
                .iter()
                .map(|&t| c.attributes[t as usize])
                .collect();
        }
        if !c.vertex_kinds.is_empty() {
            c.vertex_kinds = r
                .vertex_perm
                .iter()
                .map(|&v| c.vertex_kinds[v as usize])
                .collect();
        }
    }
    if let Some(o) = h.simplified.as_mut() {
        o.vertices = r
            .vertex_perm
            .iter()
            .map(|&old| o.vertices[old as usize])
            .collect();
        if o.triangles.len() == r.triangle_perm.len() {
            o.triangles = r
                .triangle_perm
                .iter()
                .map(|&old| o.triangles[old as usize])
                .collect();
        }
    }
    let l = &mut h.labels;
    if !l.vertex_markers.is_empty() {
        l.vertex_markers = r
            .vertex_perm
            .iter()
            .map(|&old| l.vertex_markers[old as usize])
            .collect();
    }
    if !l.triangle_markers.is_empty() {
        l.triangle_markers = r
            .triangle_perm
            .iter()
            .map(|&old| l.triangle_markers[old as usize])
            .collect();
    }
    for e in &mut l.edges {
        *e = e.map(|v| inv[v as usize]);
    }
    h.mesh = r.mesh;
    if !vperm.is_null() {
        unsafe { write_u32s(vperm, &r.vertex_perm) };
    }
    if !tperm.is_null() {
        unsafe { write_u32s(tperm, &r.triangle_perm) };
    }
    Ok(())
}

/// An orientation of a graph's edges with the smallest maximum out-degree (3 or less on planar
/// graphs): a compact adjacency store where each vertex keeps only its out-neighbours.
pub struct umesh_orientation {
    inner: Orientation,
}

fn orientation_handle(o: Orientation) -> *mut umesh_orientation {
    Box::into_raw(Box::new(umesh_orientation { inner: o }))
}

/// Orients a caller's graph so that the largest out-degree is as small as possible (the
/// pseudo-arboricity, computed exactly): linear-time Chrobak-Eppstein reduction, then path
/// reversal, which proves the optimum.
///
/// out: receives a new orientation owned by the caller (umesh_orientation_free); NULL on
/// failure. Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (NULL arguments),
/// UMESH_ERR_INVALID_INPUT (a bad graph). Thread-safe.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_graph_orient(
    graph: *const umesh_csr,
    out: *mut *mut umesh_orientation,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        unsafe { out.write(std::ptr::null_mut()) };
        let g = unsafe { read_csr(graph, "graph") }?;
        unsafe { out.write(orientation_handle(graph::orient(&g, None))) };
        Ok(())
    })
}

/// Orients a mesh's vertex graph (the reduction starts from one boundary loop per component):
/// at most
/// 3 out-edges per vertex on planar meshes, the exact optimum on others.
///
/// out: as umesh_graph_orient. Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (NULL
/// arguments). Thread-safe: the mesh is only read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_mesh_orient(
    mesh: *const umesh_mesh,
    out: *mut *mut umesh_orientation,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        unsafe { out.write(std::ptr::null_mut()) };
        let m = unsafe { mesh_ref(mesh, "mesh") }?;
        unsafe { out.write(orientation_handle(graph::orient_mesh(m))) };
        Ok(())
    })
}

/// Releases an orientation; NULL is a no-op. Never fails.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_orientation_free(orientation: *mut umesh_orientation) {
    // SAFETY: NULL or a handle from this library, released once by the caller's contract.
    ffi_guard_value((), || unsafe { super::guard::release(orientation) })
}

/// The largest out-degree of an orientation (0 for NULL). Leaves the last error unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_orientation_max_out_degree(
    orientation: *const umesh_orientation,
) -> i32 {
    ffi_guard_value(0, || match unsafe { orientation.as_ref() } {
        Some(o) => o.inner.max_out_degree() as i32,
        None => 0,
    })
}

/// 1 when the linear-time planar reduction oriented the whole graph by itself, 0 when path
/// reversal had to finish (or for NULL). Leaves the last error unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_orientation_reduction_completed(
    orientation: *const umesh_orientation,
) -> i32 {
    ffi_guard_value(0, || match unsafe { orientation.as_ref() } {
        Some(o) => i32::from(o.inner.reduction_completed),
        None => 0,
    })
}

/// A borrowed view of a vertex's out-neighbours.
///
/// heads: receives a pointer to *count ints, valid until the orientation is freed.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (NULL arguments, vertex out of range).
/// Thread-safe.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_orientation_out(
    orientation: *const umesh_orientation,
    vertex: i32,
    heads: *mut *const i32,
    count: *mut i32,
) -> umesh_status {
    ffi_guard(|| {
        non_null(orientation, "orientation")?;
        non_null(heads, "heads")?;
        non_null(count, "count")?;
        let o = unsafe { &*orientation };
        let n = o.inner.num_vertices();
        let v = index_arg(vertex, n, "vertex")?;
        // Vertex numbers are below 2^31 (the C ABI's counts are int32_t), so the u32 store
        // reads as int32_t as it is.
        let s = o.inner.out(v);
        unsafe {
            heads.write_unaligned(s.as_ptr().cast::<i32>());
            count.write_unaligned(s.len() as i32);
        }
        Ok(())
    })
}

/// Whether u and v are adjacent, answered from the out-lists alone in O(max out-degree):
/// 1 or 0, or -1 when orientation is NULL or u or v is out of range. Leaves the last error
/// unchanged. Thread-safe.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_orientation_adjacent(
    orientation: *const umesh_orientation,
    u: i32,
    v: i32,
) -> i32 {
    ffi_guard_value(-1, || {
        let Some(o) = (unsafe { orientation.as_ref() }) else {
            return -1;
        };
        let n = o.inner.num_vertices();
        match (usize::try_from(u), usize::try_from(v)) {
            (Ok(a), Ok(b)) if a < n && b < n => i32::from(o.inner.adjacent(a, b)),
            _ => -1,
        }
    })
}
