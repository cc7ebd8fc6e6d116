//! Graph algorithms on meshes and on callers' own graphs.

pub mod union_find;

pub use union_find::UnionFind;
