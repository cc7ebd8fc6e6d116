//! Geometry: exact predicates and polygon triangulation.

pub mod polygon;
pub mod predicates;

pub use predicates::orient2d;
