//! Graph algorithms on meshes and on callers' own graphs: CSR graphs, orderings for bandwidth
//! and locality, partitions, communication schedules, halos and bounded orientations.

pub mod bandwidth;
pub mod csr;
pub mod ordering;
pub mod partition;
pub mod union_find;

pub use bandwidth::{OrderingMetrics, bandwidth, ordering_metrics};
pub use csr::{Graph, MeshGraph, check_permutation, inverse_permutation};
pub use ordering::{Ordering, order};
pub use union_find::UnionFind;
pub use partition::{
    Cells, PartitionMethod, PartitionMetrics, PartitionOptions, partition_graph, partition_mesh,
    partition_metrics,
};
