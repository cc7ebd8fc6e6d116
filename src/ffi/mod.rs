//! The C ABI: every `extern "C"` item of the library, and nothing else.
//!
//! Each function converts its arguments, calls the Rust API, and converts the result. Every
//! body runs inside `guard::ffi_guard` or `guard::ffi_guard_value`, so no panic crosses the
//! boundary (`tests/ffi_guard.rs` checks it by reading these sources).

#![allow(non_camel_case_types)]
// Each function's doc comment, which cbindgen copies into the header, states what every
// pointer must be; a separate `# Safety` heading would only repeat it.
#![allow(clippy::missing_safety_doc)]
// The same comments are C documentation, where a[i] is an array, not a link.
#![allow(rustdoc::broken_intra_doc_links)]

pub mod connectivity;
pub mod delaunay;
pub mod farthest;
pub mod graph;
mod guard;
pub mod io;
pub mod mesh;
pub mod optimize;
pub mod partition;
pub mod queries;
pub mod refine;
pub mod simplify;
pub mod status;
pub mod surface;
pub mod topology;
pub mod triangulate;
pub mod version;
pub mod voronoi;

pub use delaunay::umesh_delaunay_options;
pub use mesh::umesh_mesh;
pub use status::umesh_status;
pub use topology::umesh_topology;
