//! Graph algorithms on meshes and on callers' own graphs: CSR graphs, orderings for bandwidth
//! and locality, partitions, communication schedules, halos and bounded orientations.

// Graph code walks several arrays indexed by the same vertex; an index loop says that best.
#![allow(clippy::needless_range_loop)]

pub mod bandwidth;
pub mod colouring;
pub mod csr;
pub mod halo;
pub mod ordering;
pub mod orientation;
pub mod partition;
pub mod schedule;
pub mod union_find;

pub use bandwidth::{OrderingMetrics, bandwidth, ordering_metrics};
pub use colouring::{EdgeColouring, colour_edges};
pub use csr::{Graph, MeshGraph, check_permutation, inverse_permutation};
pub use halo::{ItemHalo, Neighbour, PartHalo, graph_halo, mesh_halo, part_mesh};
pub use ordering::{Ordering, order};
pub use orientation::{Orientation, orient, orient_mesh};
pub use partition::{
    Cells, PartitionMethod, PartitionMetrics, PartitionOptions, partition_graph, partition_mesh,
    partition_metrics,
};
pub use schedule::{Exchange, Schedule, schedule};
pub use union_find::UnionFind;
