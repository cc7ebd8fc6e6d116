//! Shared pieces of the benchmark programs.
pub mod graphs;
pub mod points;
pub mod surface;
