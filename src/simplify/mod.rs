//! Mesh simplification: quadric error edge collapse and half-edge collapse, with validity and
//! feature constraints.

pub mod collapse;
pub mod quadric;

pub use collapse::{
    Operator, Progressive, Simplified, SimplifyOptions, simplify, simplify_progressive,
    simplify_with_progress,
};
pub use quadric::Quadric;
