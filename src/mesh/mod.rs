//! The mesh structure and what is computed from its connectivity.

pub mod edges;
pub mod topology;
pub mod trimesh;

pub use edges::boundary_vertices;
pub use topology::{Topology, topology};
pub use trimesh::{MAX_COUNT, NONE, TriMesh};
