//! Constrained Delaunay triangulation of planar straight-line graphs.

pub mod cdt;
pub mod pslg;
pub mod quality;

pub use pslg::{Pslg, Region};
