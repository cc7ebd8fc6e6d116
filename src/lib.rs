//! umesh: unstructured triangle meshes, with a C ABI.
//!
//! The Rust API is the core: [`TriMesh`] holds a mesh, [`io`] reads and writes files,
//! [`mesh::topology()`] reports its combinatorial topology, [`delaunay`] builds Delaunay,
//! farthest-point Delaunay and Voronoi diagrams and answers the queries that rest on them,
//! [`refine`] triangulates planar straight-line graphs, [`simplify`] reduces meshes by edge
//! collapse, and [`graph`] orders and partitions them for solvers. The C ABI in `src/ffi` (header
//! `include/umesh.h`) is a thin translation of this API.
//!
//! ```
//! let m = umesh::io::parse(b"OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n", umesh::io::Format::Off)?;
//! let t = umesh::mesh::topology(&m);
//! assert_eq!((t.num_triangles, t.num_boundary_edges, t.euler_characteristic), (2, 4, 1));
//! # Ok::<(), umesh::Error>(())
//! ```

#![warn(missing_docs)]

pub mod delaunay;
pub mod error;
pub mod ffi;
pub mod geom;
pub mod graph;
pub mod io;
pub mod mesh;
pub mod optimize;
pub mod refine;
pub mod simplify;
#[cfg(test)]
mod test_rng;

pub use error::{Error, ErrorKind, Result};
pub use mesh::{Topology, TriMesh, topology};

/// The crate version, `MAJOR.MINOR.PATCH`.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
