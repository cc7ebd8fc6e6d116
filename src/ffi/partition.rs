//! Partitions, their metrics, communication schedules and halos through C.

use super::graph::{read_coords, read_csr, umesh_csr, write_u32s};
use super::guard::{ffi_guard, ffi_guard_value, index_arg, input_slice, non_null};
use super::mesh::{handle_ref, mesh_ref, umesh_mesh};
use super::status::umesh_status;
use crate::error::{Error, Result};
use crate::graph::{self, Cells, PartHalo, PartitionMethod, PartitionOptions, Schedule};

/// A partitioning method (one of the UMESH_PARTITION_* values).
pub type umesh_partition_method = i32;
/// Multilevel k-way (default): heavy-edge coarsening, recursive multilevel bisection of the
/// coarsest graph, greedy and Fiduccia-Mattheyses k-way refinement at every level.
pub const UMESH_PARTITION_MULTILEVEL: umesh_partition_method = 0;
/// Recursive coordinate bisection (centroids or vertex positions).
pub const UMESH_PARTITION_COORDINATE_BISECTION: umesh_partition_method = 1;
/// Recursive inertial bisection across the principal axis.
pub const UMESH_PARTITION_INERTIAL_BISECTION: umesh_partition_method = 2;
/// Cuthill-McKee level sets cut at the weighted quantiles.
pub const UMESH_PARTITION_LEVEL_SET: umesh_partition_method = 3;
/// Recursive spectral bisection (Fiedler vector by Lanczos).
pub const UMESH_PARTITION_SPECTRAL: umesh_partition_method = 4;

/// Options of umesh_partition() and umesh_graph_partition(); fill with
/// umesh_partition_options_default().
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct umesh_partition_options {
    /// A UMESH_PARTITION_* value (default UMESH_PARTITION_MULTILEVEL).
    pub method: umesh_partition_method,
    /// How much heavier than the average a part may be, relative (default 0.03).
    pub imbalance: f64,
    /// The seed of the random choices (default 1): equal seeds give equal partitions.
    pub seed: u64,
    /// umesh_partition only: 0 (default) partitions the triangles, 1 the vertices.
    /// umesh_graph_partition requires 0.
    pub vertices: i32,
}

const DEFAULT_PARTITION: umesh_partition_options = umesh_partition_options {
    method: UMESH_PARTITION_MULTILEVEL,
    imbalance: 0.03,
    seed: 1,
    vertices: 0,
};

/// The default options: multilevel, 3% imbalance, seed 1, triangles. Never fails.
#[unsafe(no_mangle)]
pub extern "C" fn umesh_partition_options_default() -> umesh_partition_options {
    ffi_guard_value(DEFAULT_PARTITION, || DEFAULT_PARTITION)
}

fn read_options(options: *const umesh_partition_options) -> Result<(PartitionOptions, i32)> {
    // SAFETY: NULL or a readable struct.
    let o = if options.is_null() {
        DEFAULT_PARTITION
    } else {
        unsafe { options.read_unaligned() }
    };
    let method = match o.method {
        UMESH_PARTITION_MULTILEVEL => PartitionMethod::Multilevel,
        UMESH_PARTITION_COORDINATE_BISECTION => PartitionMethod::CoordinateBisection,
        UMESH_PARTITION_INERTIAL_BISECTION => PartitionMethod::InertialBisection,
        UMESH_PARTITION_LEVEL_SET => PartitionMethod::LevelSet,
        UMESH_PARTITION_SPECTRAL => PartitionMethod::Spectral,
        m => {
            return Err(Error::invalid_argument(format!(
                "options->method is {m}, not a UMESH_PARTITION_* value"
            )));
        }
    };
    if o.vertices != 0 && o.vertices != 1 {
        return Err(Error::invalid_argument(format!(
            "options->vertices is {}; it must be 0 or 1",
            o.vertices
        )));
    }
    Ok((
        PartitionOptions {
            method,
            imbalance: o.imbalance,
            seed: o.seed,
        },
        o.vertices,
    ))
}

fn parts_arg(num_parts: i32) -> Result<usize> {
    usize::try_from(num_parts)
        .ok()
        .filter(|&k| k >= 1)
        .ok_or_else(|| {
            Error::invalid_argument(format!(
                "argument 'num_parts' is {num_parts}; it must be >= 1"
            ))
        })
}

/// Partitions a mesh's triangles (or, with options->vertices = 1, its vertices) into
/// num_parts parts of about equal size with few edges between them; every part non-empty.
///
/// options: NULL for umesh_partition_options_default().
/// triangle_part: num_triangles ints (num_vertices with options->vertices) receiving each
///                cell's part in 0..num_parts-1; untouched on failure.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (mesh or triangle_part NULL, num_parts < 1
/// or more than the cells, an unknown method, an imbalance that is negative or not finite).
/// Deterministic for a given seed. Thread-safe: the mesh is only read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_partition(
    mesh: *const umesh_mesh,
    num_parts: i32,
    options: *const umesh_partition_options,
    triangle_part: *mut i32,
) -> umesh_status {
    ffi_guard(|| {
        // SAFETY: NULL or a live handle.
        let m = unsafe { mesh_ref(mesh, "mesh") }?;
        let k = parts_arg(num_parts)?;
        let (o, vertices) = read_options(options)?;
        non_null(triangle_part, "triangle_part")?;
        let cells = if vertices == 1 {
            Cells::Vertices
        } else {
            Cells::Triangles
        };
        let part = graph::partition_mesh(m, k, &o, cells)?;
        unsafe { write_u32s(triangle_part, &part) };
        Ok(())
    })
}

/// Partitions a caller's graph into num_parts parts of about equal vertex weight with a
/// small edge cut; every part non-empty.
///
/// graph: read, not retained; checked as umesh_graph_order does. coords/dim: dim (2 or 3)
///        doubles per vertex for the coordinate and inertial methods, else NULL.
/// options: NULL for the defaults; options->vertices must be 0.
/// part: num_vertices ints receiving each vertex's part; untouched on failure.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (NULL arguments, num_parts < 1 or more
/// than the vertices, a bad option, a geometric method without coordinates),
/// UMESH_ERR_INVALID_INPUT (a bad graph, non-finite coordinates). Thread-safe.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_graph_partition(
    graph: *const umesh_csr,
    num_parts: i32,
    options: *const umesh_partition_options,
    coords: *const f64,
    dim: i32,
    part: *mut i32,
) -> umesh_status {
    ffi_guard(|| {
        let g = unsafe { read_csr(graph, "graph") }?;
        let k = parts_arg(num_parts)?;
        let (o, vertices) = read_options(options)?;
        if vertices != 0 {
            return Err(Error::invalid_argument(
                "options->vertices is 1, but it applies to meshes only; a graph's parts are its vertices",
            ));
        }
        non_null(part, "part")?;
        let c = unsafe { read_coords(coords, dim, g.num_vertices()) }?;
        let p = graph::partition_graph(&g, k, &o, c)?;
        unsafe { write_u32s(part, &p) };
        Ok(())
    })
}

/// What a partition costs a parallel run.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default)]
pub struct umesh_partition_metrics {
    /// The total weight of the edges between different parts.
    pub edge_cut: i64,
    /// The sum over vertices of the number of other parts among their neighbours.
    pub communication_volume: i64,
    /// The heaviest part over the average part, minus 1 (0 is perfect balance).
    pub imbalance: f64,
    /// The most other parts adjacent to one part.
    pub max_neighbour_parts: i32,
    /// Parts that are not connected.
    pub num_disconnected_parts: i32,
    /// Parts without a vertex.
    pub num_empty_parts: i32,
}

unsafe fn read_part(part: *const i32, n: usize, k: usize) -> Result<Vec<u32>> {
    // SAFETY: the caller promises n ints.
    let s = unsafe { input_slice(part, n, "part") }?;
    s.iter()
        .enumerate()
        .map(|(i, &p)| {
            u32::try_from(p)
                .ok()
                .filter(|&q| (q as usize) < k)
                .ok_or_else(|| {
                    Error::invalid_input(format!("part[{i}] is {p}; it must be in 0..{k}"))
                })
        })
        .collect()
}

/// The metrics of a partition of a graph's vertices.
///
/// part: num_vertices ints in 0..num_parts-1. Returns UMESH_OK, or
/// UMESH_ERR_INVALID_ARGUMENT (NULL arguments, num_parts < 1), UMESH_ERR_INVALID_INPUT (a bad
/// graph, a part out of range, naming the vertex). Thread-safe.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_graph_partition_metrics(
    graph: *const umesh_csr,
    num_parts: i32,
    part: *const i32,
    metrics: *mut umesh_partition_metrics,
) -> umesh_status {
    ffi_guard(|| {
        let g = unsafe { read_csr(graph, "graph") }?;
        let k = parts_arg(num_parts)?;
        non_null(metrics, "metrics")?;
        let p = unsafe { read_part(part, g.num_vertices(), k) }?;
        let m = graph::partition_metrics(&g, k, &p)?;
        unsafe {
            metrics.write_unaligned(umesh_partition_metrics {
                edge_cut: m.edge_cut,
                communication_volume: m.communication_volume,
                imbalance: m.imbalance,
                max_neighbour_parts: m.max_neighbour_parts,
                num_disconnected_parts: m.num_disconnected_parts,
                num_empty_parts: m.num_empty_parts,
            })
        };
        Ok(())
    })
}

/// The communication schedule of a partition: which parts exchange, how much, and rounds in
/// which every part exchanges with at most one other.
pub struct umesh_schedule {
    inner: Schedule,
}

/// Builds the communication graph of a partition of a graph's vertices (parts adjacent when
/// an edge crosses between them) and a proper edge colouring of it with at most Δ+1 colours
/// (Misra-Gries), improved to Δ, the optimum, wherever Kempe-chain recolouring finds it; each
/// colour is a round.
///
/// part: num_vertices ints in 0..num_parts-1. out: receives a new schedule owned by the caller
/// (umesh_schedule_free), NULL on failure.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (NULL arguments, num_parts < 1),
/// UMESH_ERR_INVALID_INPUT (a bad graph or part). Thread-safe.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_schedule_new(
    graph: *const umesh_csr,
    num_parts: i32,
    part: *const i32,
    out: *mut *mut umesh_schedule,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        unsafe { out.write(std::ptr::null_mut()) };
        let g = unsafe { read_csr(graph, "graph") }?;
        let k = parts_arg(num_parts)?;
        let p = unsafe { read_part(part, g.num_vertices(), k) }?;
        let s = graph::schedule(&g, k, &p)?;
        unsafe { out.write(Box::into_raw(Box::new(umesh_schedule { inner: s }))) };
        Ok(())
    })
}

/// Releases a schedule; NULL is a no-op. Never fails.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_schedule_free(schedule: *mut umesh_schedule) {
    // SAFETY: NULL or a handle from this library, released once by the caller's contract.
    ffi_guard_value((), || unsafe { super::guard::release(schedule) })
}

/// The number of rounds (0 for NULL). Leaves the last error unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_schedule_num_rounds(schedule: *const umesh_schedule) -> i32 {
    ffi_guard_value(0, || {
        unsafe { schedule.as_ref() }.map_or(0, |s| s.inner.rounds.len() as i32)
    })
}

/// The largest number of parts one part exchanges with, Δ: the fewest rounds possible is Δ
/// or Δ+1 (0 for NULL). Leaves the last error unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_schedule_max_degree(schedule: *const umesh_schedule) -> i32 {
    ffi_guard_value(0, || {
        unsafe { schedule.as_ref() }.map_or(0, |s| s.inner.max_degree as i32)
    })
}

/// The number of exchanges, pairs of parts that share an edge (0 for NULL). Leaves the last
/// error unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_schedule_num_exchanges(schedule: *const umesh_schedule) -> i32 {
    ffi_guard_value(0, || {
        unsafe { schedule.as_ref() }.map_or(0, |s| s.inner.exchanges.len() as i32)
    })
}

/// Exchange i: parts a < b, and the cells each sends the other (cells with a neighbour in
/// the other part).
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (NULL arguments, i out of range).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_schedule_exchange(
    schedule: *const umesh_schedule,
    i: i32,
    a: *mut i32,
    b: *mut i32,
    a_to_b: *mut i32,
    b_to_a: *mut i32,
) -> umesh_status {
    ffi_guard(|| {
        non_null(schedule, "schedule")?;
        for (p, name) in [(a, "a"), (b, "b"), (a_to_b, "a_to_b"), (b_to_a, "b_to_a")] {
            non_null(p, name)?;
        }
        let s = unsafe { &(*schedule).inner };
        let e = &s.exchanges[index_arg(i, s.exchanges.len(), "i")?];
        unsafe {
            a.write_unaligned(e.a as i32);
            b.write_unaligned(e.b as i32);
            a_to_b.write_unaligned(e.a_to_b as i32);
            b_to_a.write_unaligned(e.b_to_a as i32);
        }
        Ok(())
    })
}

/// The part that `part` exchanges with in `round`, or -1 when it rests that round (or for a
/// NULL schedule, a round or part out of range). Leaves the last error unchanged. Thread-safe.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_schedule_partner(
    schedule: *const umesh_schedule,
    round: i32,
    part: i32,
) -> i32 {
    ffi_guard_value(-1, || {
        let Some(s) = (unsafe { schedule.as_ref() }) else {
            return -1;
        };
        let s = &s.inner;
        match (usize::try_from(round), u32::try_from(part)) {
            (Ok(r), Ok(p)) if r < s.rounds.len() && (p as usize) < s.num_parts => {
                s.partner(r, p).map_or(-1, |q| q as i32)
            }
            _ => -1,
        }
    })
}

/// The estimated time of one halo exchange: the sum over rounds of latency +
/// inverse_bandwidth * (the largest message of the round, in cells). 0 for NULL. Leaves the
/// last error unchanged.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_schedule_exchange_time(
    schedule: *const umesh_schedule,
    latency: f64,
    inverse_bandwidth: f64,
) -> f64 {
    ffi_guard_value(0.0, || {
        unsafe { schedule.as_ref() }
            .map_or(0.0, |s| s.inner.exchange_time(latency, inverse_bandwidth))
    })
}

/// The halos of a partitioned mesh.
pub struct umesh_halo {
    parts: Vec<PartHalo>,
    views: Vec<[Lists; 2]>,
    num_vertices: usize,
    num_triangles: usize,
}

/// One item kind's lists of one part, in the layout of umesh_halo_lists.
struct Lists {
    items: Vec<i32>,
    neighbour_parts: Vec<i32>,
    send_offsets: Vec<i32>,
    send: Vec<i32>,
    recv_offsets: Vec<i32>,
    recv: Vec<i32>,
    num_owned: i32,
}

impl Lists {
    fn of(h: &graph::ItemHalo) -> Self {
        let mut l = Lists {
            items: h.items.iter().map(|&x| x as i32).collect(),
            neighbour_parts: h.neighbours.iter().map(|n| n.part as i32).collect(),
            send_offsets: vec![0],
            send: Vec::new(),
            recv_offsets: vec![0],
            recv: Vec::new(),
            num_owned: h.num_owned as i32,
        };
        for n in &h.neighbours {
            l.send.extend(n.send.iter().map(|&x| x as i32));
            l.send_offsets.push(l.send.len() as i32);
            l.recv.extend(n.recv.iter().map(|&x| x as i32));
            l.recv_offsets.push(l.recv.len() as i32);
        }
        l
    }
}

/// One part's items (triangles or vertices) and exchanges, as borrowed arrays ready for MPI.
/// Local item i is global item items[i]; items 0..num_owned-1 are owned (by increasing global
/// number), the rest are ghosts grouped by owning part. For neighbour j (part
/// neighbour_parts[j]), send[send_offsets[j] .. send_offsets[j+1]-1] are the local numbers
/// of the owned items it needs, in exactly the order of its own recv list from this part, and
/// recv[recv_offsets[j] .. recv_offsets[j+1]-1] the local numbers of the ghosts it owns.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct umesh_halo_lists {
    /// num_items global numbers.
    pub items: *const i32,
    /// Owned and ghost items.
    pub num_items: i32,
    /// Owned items (they come first).
    pub num_owned: i32,
    /// Neighbouring parts.
    pub num_neighbours: i32,
    /// num_neighbours part numbers, increasing.
    pub neighbour_parts: *const i32,
    /// num_neighbours + 1 offsets into send.
    pub send_offsets: *const i32,
    /// Local numbers of owned items to send.
    pub send: *const i32,
    /// num_neighbours + 1 offsets into recv.
    pub recv_offsets: *const i32,
    /// Local numbers of ghosts to receive.
    pub recv: *const i32,
}

/// Builds every part's halo from a partition of a mesh's triangles: owned triangles, the
/// ghost triangles up to `layers` edge adjacencies away, the vertices of both (a vertex is
/// owned by the lowest part among its triangles), and the send and receive lists of each.
///
/// triangle_part: num_triangles ints in 0..num_parts-1 (from umesh_partition, say).
/// out: receives a new halo set owned by the caller (umesh_halo_free), NULL on failure.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (NULL arguments, num_parts < 1, layers
/// < 1), UMESH_ERR_INVALID_INPUT (a part out of range, naming the triangle). Thread-safe: the
/// mesh is only read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_halo_new(
    mesh: *const umesh_mesh,
    num_parts: i32,
    triangle_part: *const i32,
    layers: i32,
    out: *mut *mut umesh_halo,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        unsafe { out.write(std::ptr::null_mut()) };
        let m = unsafe { mesh_ref(mesh, "mesh") }?;
        let k = parts_arg(num_parts)?;
        let layers = usize::try_from(layers)
            .ok()
            .filter(|&l| l >= 1)
            .ok_or_else(|| {
                Error::invalid_argument(format!("argument 'layers' is {layers}; it must be >= 1"))
            })?;
        let p = unsafe { read_part(triangle_part, m.num_triangles(), k) }?;
        let parts = graph::mesh_halo(m, k, &p, layers)?;
        let views = parts
            .iter()
            .map(|h| [Lists::of(&h.triangles), Lists::of(&h.vertices)])
            .collect();
        let h = umesh_halo {
            parts,
            views,
            num_vertices: m.num_vertices(),
            num_triangles: m.num_triangles(),
        };
        unsafe { out.write(Box::into_raw(Box::new(h))) };
        Ok(())
    })
}

/// Releases a halo set; its views become invalid. NULL is a no-op. Never fails.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_halo_free(halo: *mut umesh_halo) {
    // SAFETY: NULL or a handle from this library, released once by the caller's contract.
    ffi_guard_value((), || unsafe { super::guard::release(halo) })
}

unsafe fn lists(
    halo: *const umesh_halo,
    part: i32,
    kind: usize,
    out: *mut umesh_halo_lists,
) -> Result<()> {
    non_null(halo, "halo")?;
    non_null(out, "out")?;
    let h = unsafe { &*halo };
    let p = index_arg(part, h.views.len(), "part")?;
    let l = &h.views[p][kind];
    unsafe {
        out.write_unaligned(umesh_halo_lists {
            items: l.items.as_ptr(),
            num_items: l.items.len() as i32,
            num_owned: l.num_owned,
            num_neighbours: l.neighbour_parts.len() as i32,
            neighbour_parts: l.neighbour_parts.as_ptr(),
            send_offsets: l.send_offsets.as_ptr(),
            send: l.send.as_ptr(),
            recv_offsets: l.recv_offsets.as_ptr(),
            recv: l.recv.as_ptr(),
        })
    };
    Ok(())
}

/// A part's triangle lists (borrowed, valid until umesh_halo_free).
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (NULL arguments, part out of range).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_halo_triangles(
    halo: *const umesh_halo,
    part: i32,
    out: *mut umesh_halo_lists,
) -> umesh_status {
    ffi_guard(|| unsafe { lists(halo, part, 0, out) })
}

/// A part's vertex lists (borrowed, valid until umesh_halo_free).
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (NULL arguments, part out of range).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_halo_vertices(
    halo: *const umesh_halo,
    part: i32,
    out: *mut umesh_halo_lists,
) -> umesh_status {
    ffi_guard(|| unsafe { lists(halo, part, 1, out) })
}

/// A part as a mesh of its own: local vertex i is global umesh_halo_vertices(...).items[i],
/// local triangle j is global umesh_halo_triangles(...).items[j] (owned first, then ghosts).
///
/// mesh: the mesh the halo was built from (its counts are checked).
/// out: receives a new mesh owned by the caller (umesh_mesh_free), NULL on failure.
/// Returns UMESH_OK, or UMESH_ERR_INVALID_ARGUMENT (NULL arguments, part out of range, a mesh
/// of other counts). Thread-safe.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_halo_part_mesh(
    halo: *const umesh_halo,
    mesh: *const umesh_mesh,
    part: i32,
    out: *mut *mut umesh_mesh,
) -> umesh_status {
    ffi_guard(|| {
        non_null(out, "out")?;
        unsafe { out.write(std::ptr::null_mut()) };
        non_null(halo, "halo")?;
        let h = unsafe { &*halo };
        let m = unsafe { handle_ref(mesh, "mesh") }?;
        if m.mesh.num_vertices() != h.num_vertices || m.mesh.num_triangles() != h.num_triangles {
            return Err(Error::invalid_argument(format!(
                "mesh has {} vertices and {} triangles, but the halo was built for {} and {}",
                m.mesh.num_vertices(),
                m.mesh.num_triangles(),
                h.num_vertices,
                h.num_triangles
            )));
        }
        let p = index_arg(part, h.parts.len(), "part")?;
        let pm = graph::part_mesh(&m.mesh, &h.parts[p]);
        unsafe { out.write(umesh_mesh::into_raw(pm)) };
        Ok(())
    })
}
