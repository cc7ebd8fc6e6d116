//! Shared pieces of the benchmark programs.
pub mod points;
pub mod graphs;
