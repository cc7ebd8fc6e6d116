//! Constrained Delaunay triangulation of planar straight-line graphs.

pub mod adapt;
pub mod cdt;
pub mod demo;
pub mod pslg;
pub mod quality;

pub use pslg::{Pslg, Region};
