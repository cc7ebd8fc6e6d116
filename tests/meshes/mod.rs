//! The shared meshes, for the integration tests that run over them.

use std::path::Path;

/// The meshes of `../shared/data/meshes`.
pub const SHARED_MESHES: [&str; 9] = [
    "beetle",
    "cheburashka",
    "cow",
    "fandisk",
    "rocker-arm",
    "spot",
    "stanford-bunny",
    "suzanne",
    "teapot",
];

/// The shared mesh `name` (`../shared/data/meshes/{name}.obj`).
pub fn mesh(name: &str) -> umesh::TriMesh {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../shared/data/meshes/{name}.obj"));
    umesh::io::read(p).unwrap()
}
