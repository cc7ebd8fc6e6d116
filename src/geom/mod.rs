//! Geometry: exact predicates, spatial sorting, polygon triangulation, 3D vector helpers and
//! nearest-triangle queries.

pub mod constructions;
pub(crate) mod expansion;
pub mod nearest;
pub mod polygon;
pub mod predicates;
pub mod spatial_sort;
pub mod vec3;

pub use predicates::{incircle, orient2d};
