//! Mesh simplification: quadric error edge collapse and half-edge collapse, and vertex
//! removal, with validity and feature constraints.

pub mod collapse;
mod compact;
mod heap;
mod prefetch;
pub mod quadric;
pub mod removal;
mod run;

pub use collapse::{
    Criterion, Operator, Progressive, Simplified, SimplifyOptions, simplify, simplify_progressive,
    simplify_with_progress,
};
pub use quadric::Quadric;
