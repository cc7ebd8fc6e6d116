//! Incremental Delaunay triangulation: BRIO order, walking location, Lawson flips.

use super::triangulation::Triangulation;
use crate::geom::predicates::orient2d;
use crate::geom::spatial_sort::InsertionOrder;

/// A triangulation in input indices: triangles, the hull counter-clockwise, and the twin of
/// every half-edge.
pub struct Built {
    /// Counter-clockwise triangles.
    pub tris: Vec<[u32; 3]>,
    /// The hull's vertices, counter-clockwise.
    pub hull: Vec<u32>,
    /// The twin of each half-edge, `NONE` on the hull.
    pub twin: Vec<u32>,
}

/// Triangulates the distinct points of `order` (in that order). `None` when they are all
/// collinear (or fewer than three), where there is no triangle. Returns the triangles and the
/// hull (counter-clockwise), in input indices, and the twin of every half-edge.
///
/// The kernel numbers the points in insertion order, so that consecutive insertions touch
/// nearby memory; the triangles are mapped back to input indices at the end.
pub fn triangulate(input: &[[f64; 2]], order: &InsertionOrder) -> Option<Built> {
    let o = &order.order;
    let mut pts = Vec::with_capacity(2 * o.len());
    for &i in o {
        pts.extend_from_slice(&input[i as usize]);
    }
    let local: Vec<u32> = (0..o.len() as u32).collect();
    let t = build(pts, Some(o.clone()), &local)?;
    let hull = t.hull().into_iter().map(|v| o[v as usize]).collect();
    let (_, mut tris, twin) = t.into_parts();
    for tri in &mut tris {
        *tri = tri.map(|v| o[v as usize]);
    }
    Some(Built { tris, hull, twin })
}

/// Inserts the points `o` (kernel indices into `pts`, distinct) in order; `rank` gives each
/// point's tie-breaking priority (`None`: its kernel index).
pub fn build(pts: Vec<f64>, rank: Option<Vec<u32>>, o: &[u32]) -> Option<Triangulation> {
    if o.len() < 3 {
        return None;
    }
    let p = |i: u32| [pts[2 * i as usize], pts[2 * i as usize + 1]];
    let (p0, p1) = (o[0], o[1]);
    let k = (2..o.len()).find(|&k| orient2d(p(p0), p(p1), p(o[k])) != 0.0)?;
    let p2 = o[k];
    let (a, b, c) = if orient2d(p(p0), p(p1), p(p2)) > 0.0 {
        (p0, p1, p2)
    } else {
        (p1, p0, p2)
    };
    let mut t = Triangulation::new(pts, rank, a, b, c, 2 * o.len() + 2);
    for &i in o[2..k].iter().chain(&o[k + 1..]) {
        let dup = t.insert(i);
        debug_assert!(dup.is_none(), "duplicates are removed before insertion");
    }
    Some(t)
}
