//! Mesh simplification: quadric error edge collapse and half-edge collapse, and vertex
//! removal, with validity and feature constraints.

mod caps;
mod collapse;
mod compact;
mod halves;
mod heap;
mod helper;
mod marks;
mod options;
mod parallel;
mod prefetch;
mod pricing;
mod progressive;
pub mod quadric;
pub mod removal;
mod run;
mod setup;
#[cfg(test)]
mod test_meshes;
mod validity;

pub(crate) use collapse::collapse_short_edges;
pub use collapse::{simplify, simplify_with_progress};
pub use options::{Criterion, HoleFill, Operator, Simplified, SimplifyOptions};
pub use progressive::{Progressive, simplify_progressive};
pub use quadric::Quadric;
