//! Vertex orderings: bandwidth and profile reduction, and spatial orders for cache locality.
//!
//! Every ordering is returned as `perm`, new→old: new vertex `i` is old vertex `perm[i]`. Its
//! inverse (old→new) is [`inverse_permutation`](crate::graph::inverse_permutation).

pub mod cuthill_mckee;
pub mod renumber;
pub mod rosen;
pub mod sloan;

pub use cuthill_mckee::{cuthill_mckee, reverse_cuthill_mckee};
pub use renumber::{reorder_mesh, reordered};
pub use rosen::rosen;
pub use sloan::sloan;

use crate::error::{Error, Result};
use crate::graph::Graph;

/// An ordering method.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ordering {
    /// Cuthill–McKee from pseudo-peripheral roots.
    CuthillMcKee,
    /// Reverse Cuthill–McKee: the same band, a smaller profile.
    ReverseCuthillMcKee,
    /// Reverse Cuthill–McKee followed by Rosen's exchange pass.
    Rosen,
    /// Sloan's profile reduction.
    Sloan,
    /// The Hilbert curve through the vertices' coordinates.
    Hilbert,
}

/// The order (new→old) of `graph`'s vertices by `method`. `coords` (`dim` = 2 or 3 values
/// per vertex) is needed by [`Ordering::Hilbert`] alone.
///
/// Errors: `InvalidArgument` for Hilbert without coordinates, or coordinates whose length is
/// not `dim` per vertex.
pub fn order(graph: &Graph, method: Ordering, coords: Option<(&[f64], usize)>) -> Result<Vec<u32>> {
    Ok(match method {
        Ordering::CuthillMcKee => cuthill_mckee(graph),
        Ordering::ReverseCuthillMcKee => reverse_cuthill_mckee(graph),
        Ordering::Rosen => {
            let mut p = reverse_cuthill_mckee(graph);
            rosen(graph, &mut p);
            p
        }
        Ordering::Sloan => sloan(graph),
        Ordering::Hilbert => {
            let (xy, dim) = coords.ok_or_else(|| {
                Error::invalid_argument("the Hilbert ordering needs the vertices' coordinates")
            })?;
            if (dim != 2 && dim != 3) || xy.len() != dim * graph.num_vertices() {
                return Err(Error::invalid_argument(format!(
                    "coordinates: {} values of dimension {dim} for {} vertices",
                    xy.len(),
                    graph.num_vertices()
                )));
            }
            if let Some(i) = xy.iter().position(|c| !c.is_finite()) {
                return Err(Error::invalid_input(format!(
                    "coordinate {i} (vertex {}) is {}",
                    i / dim,
                    xy[i]
                )));
            }
            hilbert(xy, dim)
        }
    })
}

/// The vertices along a Hilbert curve of their coordinates (`dim` = 2 or 3).
pub fn hilbert(coords: &[f64], dim: usize) -> Vec<u32> {
    let keys = crate::geom::spatial_sort::hilbert_keys_nd(coords, dim);
    let mut idx: Vec<u32> = (0..keys.len() as u32).collect();
    idx.sort_unstable_by_key(|&i| (keys[i as usize], i));
    idx
}
