//! Incremental Delaunay triangulation: BRIO order, walking location, Lawson flips.

use super::triangulation::Triangulation;
use crate::geom::predicates::orient2d;
use crate::geom::spatial_sort::InsertionOrder;

/// Triangulates the distinct points of `order` (in that order). `None` when they are all
/// collinear (or fewer than three), where there is no triangle.
pub fn triangulate(pts: Vec<[f64; 2]>, order: &InsertionOrder) -> Option<Triangulation> {
    let o = &order.order;
    if o.len() < 3 {
        return None;
    }
    let (p0, p1) = (o[0], o[1]);
    let k = (2..o.len())
        .find(|&k| orient2d(pts[p0 as usize], pts[p1 as usize], pts[o[k] as usize]) != 0.0)?;
    let p2 = o[k];
    let (a, b, c) = if orient2d(pts[p0 as usize], pts[p1 as usize], pts[p2 as usize]) > 0.0 {
        (p0, p1, p2)
    } else {
        (p1, p0, p2)
    };
    let mut t = Triangulation::new(pts, a, b, c, 2 * o.len() + 2);
    for &i in o[2..k].iter().chain(&o[k + 1..]) {
        let dup = t.insert(i);
        debug_assert!(dup.is_none(), "duplicates are removed before insertion");
    }
    Some(t)
}
