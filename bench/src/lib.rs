//! Shared pieces of the benchmark programs.
pub mod cli;
pub mod graphs;
pub mod loop_subdivision;
pub mod points;
pub mod pslgs;
pub mod surface;
