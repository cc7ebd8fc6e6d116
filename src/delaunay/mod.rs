//! Planar Delaunay triangulation and what rests on it.
//!
//! Every topological decision is made by exact predicates; four or more cocircular points are
//! resolved by symbolic perturbation ([`crate::geom::predicates::incircle_sos`]): each point is
//! raised above the paraboloid by an infinitesimal that is larger the smaller its index, so the
//! triangulation is unique, the same from every algorithm and every insertion order, and
//! Delaunay in the ordinary (non-strict) sense.

pub mod angle_optimal;
pub mod divide_and_conquer;
pub mod edit;
pub mod farthest;
pub mod hull;
pub mod incremental;
pub mod queries;
pub mod triangulation;
pub mod verify;
pub mod voronoi;

use crate::error::{Error, Result};
use crate::geom::spatial_sort::brio_order;
use crate::mesh::{MAX_COUNT, TriMesh};

/// Which algorithm builds the triangulation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Algorithm {
    /// The fastest for the input (incremental insertion, measured faster on every benchmark
    /// set).
    #[default]
    Auto,
    /// Incremental insertion in BRIO order with walking point location and Lawson flips.
    Incremental,
    /// Divide and conquer (Guibas–Stolfi) with alternating cuts.
    DivideAndConquer,
}

/// Options of [`delaunay`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct DelaunayOptions {
    /// The algorithm.
    pub algorithm: Algorithm,
}

/// A Delaunay triangulation of a point set.
#[derive(Debug, Clone)]
pub struct Delaunay {
    /// The triangulation: vertex `i` is input point `i`, triangles counter-clockwise. Exact
    /// duplicates are unreferenced vertices.
    pub mesh: TriMesh,
    /// For each point, the smaller-index point it duplicates exactly, or `NONE`.
    pub duplicate_of: Vec<u32>,
    /// How many points are exact duplicates.
    pub num_duplicates: usize,
    /// The boundary of the convex hull, counter-clockwise, with every input point that lies on
    /// it (collinear ones too). For collinear input (no triangle) it is the chain of distinct
    /// points in order along their line.
    pub hull: Vec<u32>,
}

/// Points from interleaved coordinates, with NaN and infinities rejected by index.
pub fn points_from_xy(xy: &[f64]) -> Result<Vec<[f64; 2]>> {
    if xy.len() % 2 != 0 {
        return Err(Error::invalid_argument(format!(
            "{} coordinates is not a whole number of points",
            xy.len()
        )));
    }
    if xy.len() / 2 > MAX_COUNT {
        return Err(Error::limit(format!(
            "{} points exceed the limit of {MAX_COUNT}",
            xy.len() / 2
        )));
    }
    if let Some(i) = xy.iter().position(|c| !c.is_finite()) {
        return Err(Error::invalid_input(format!(
            "point {} has a non-finite {} coordinate ({})",
            i / 2,
            if i % 2 == 0 { "x" } else { "y" },
            xy[i]
        )));
    }
    Ok(xy.chunks_exact(2).map(|c| [c[0], c[1]]).collect())
}

/// The Delaunay triangulation of the points `xy` (x0 y0 x1 y1 ...).
///
/// Errors: `InvalidInput` naming the first NaN or infinite coordinate; `InvalidArgument` for an
/// odd number of coordinates; `Limit` beyond `i32::MAX` points.
///
/// ```
/// use umesh::delaunay::{delaunay, DelaunayOptions};
/// let d = delaunay(&[0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0], &DelaunayOptions::default())?;
/// assert_eq!(d.mesh.num_triangles(), 2);
/// assert_eq!(d.duplicate_of[4], 3); // point 4 repeats point 3
/// assert_eq!(d.hull.len(), 4);
/// # Ok::<(), umesh::Error>(())
/// ```
pub fn delaunay(xy: &[f64], options: &DelaunayOptions) -> Result<Delaunay> {
    let pts = points_from_xy(xy)?;
    let order = brio_order(&pts);
    let result = match options.algorithm {
        Algorithm::Auto | Algorithm::Incremental => incremental::triangulate(&pts, &order),
        Algorithm::DivideAndConquer => divide_and_conquer_of(&pts, &order.order),
    };
    let incremental::Built { tris, hull, twin } = result.unwrap_or_else(|| incremental::Built {
        tris: Vec::new(),
        hull: collinear_chain(&pts, &order.order),
        twin: Vec::new(),
    });
    let coords = xy.to_vec();
    Ok(Delaunay {
        mesh: TriMesh::from_parts_with_twins(2, coords, tris, twin),
        duplicate_of: order.duplicate_of,
        num_duplicates: order.num_duplicates,
        hull,
    })
}

/// Divide and conquer on the distinct points; `None` when they are collinear (or too few).
fn divide_and_conquer_of(pts: &[[f64; 2]], distinct: &[u32]) -> Option<incremental::Built> {
    if distinct.len() < 3 {
        return None;
    }
    let (a, b) = (pts[distinct[0] as usize], pts[distinct[1] as usize]);
    distinct
        .iter()
        .find(|&&i| crate::geom::orient2d(a, b, pts[i as usize]) != 0.0)?;
    let rank: Vec<u32> = (0..pts.len() as u32).collect();
    let tris = divide_and_conquer::triangulate(pts, &rank, distinct);
    let mut flat = Vec::with_capacity(2 * pts.len());
    for p in pts {
        flat.extend_from_slice(p);
    }
    let mesh = TriMesh::from_parts_unchecked(2, flat, tris);
    let twin = mesh.twins().expect("a triangulation is manifold").to_vec();
    let t = triangulation::Triangulation::from_parts(Vec::new(), None, mesh.into_parts().2, twin);
    let hull = t.hull();
    let (_, tris, twin) = t.into_parts();
    Some(incremental::Built { tris, hull, twin })
}

/// Collinear points in order along their line (by x, then y).
fn collinear_chain(pts: &[[f64; 2]], distinct: &[u32]) -> Vec<u32> {
    let mut chain = distinct.to_vec();
    chain.sort_by(|&a, &b| {
        let (p, q) = (pts[a as usize], pts[b as usize]);
        p[0].total_cmp(&q[0]).then(p[1].total_cmp(&q[1]))
    });
    chain
}
