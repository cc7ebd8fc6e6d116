//! The mesh structure and what is computed from its connectivity.

pub mod connectivity;
pub mod dual;
pub mod edges;
pub mod quality;
pub mod repair;
pub mod topology;
pub mod trimesh;
pub mod weld;

pub use edges::boundary_vertices;
pub use topology::{Topology, topology};
pub use trimesh::{MAX_COUNT, NONE, TriMesh};
pub use weld::{SoupWelder, WeldReport, Welded, weld};
