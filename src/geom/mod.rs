//! Geometry: exact predicates, spatial sorting and polygon triangulation.

pub mod constructions;
pub mod polygon;
pub mod predicates;
pub mod spatial_sort;

pub use predicates::{incircle, orient2d};
