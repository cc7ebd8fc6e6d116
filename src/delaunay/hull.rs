//! The convex hull of a planar point set (Andrew's monotone chain, exact orientation tests).

use crate::error::Result;

/// The convex hull of `xy` (x0 y0 x1 y1 ...) as point indices, counter-clockwise, starting at
/// the lowest-x (then lowest-y) point. Points in the interior of hull edges are included only
/// when `include_collinear` is set. Exact duplicates appear once, by their smallest index. All
/// collinear input gives the chain of its distinct points along the line (both ends only,
/// unless `include_collinear`); one distinct point gives itself; none gives nothing.
///
/// Errors: `InvalidInput` naming the first NaN or infinite coordinate.
///
/// ```
/// let hull = umesh::delaunay::hull::convex_hull(&[0., 0., 2., 0., 1., 0., 1., 1., 1., 3., 0., 2.], false)?;
/// assert_eq!(hull, vec![0, 1, 4, 5]);
/// # Ok::<(), umesh::Error>(())
/// ```
pub fn convex_hull(xy: &[f64], include_collinear: bool) -> Result<Vec<u32>> {
    let pts = super::points_from_xy(xy)?;
    let mut order: Vec<u32> = (0..pts.len() as u32).collect();
    let p = |i: u32| pts[i as usize];
    order.sort_by(|&a, &b| {
        let (u, v) = (p(a), p(b));
        (u[0] + 0.0)
            .total_cmp(&(v[0] + 0.0))
            .then((u[1] + 0.0).total_cmp(&(v[1] + 0.0)))
            .then(a.cmp(&b))
    });
    order.dedup_by(|b, a| p(*a) == p(*b));
    if order.len() <= 2 {
        return Ok(order);
    }
    // A turn that keeps a point on the chain: strictly left, or straight when keeping those.
    let keep = |a: u32, b: u32, c: u32| {
        let o = crate::geom::orient2d(p(a), p(b), p(c));
        o > 0.0 || (include_collinear && o == 0.0)
    };
    let mut lower: Vec<u32> = Vec::new();
    for &i in &order {
        while lower.len() >= 2 && !keep(lower[lower.len() - 2], lower[lower.len() - 1], i) {
            lower.pop();
        }
        lower.push(i);
    }
    let mut upper: Vec<u32> = Vec::new();
    for &i in order.iter().rev() {
        while upper.len() >= 2 && !keep(upper[upper.len() - 2], upper[upper.len() - 1], i) {
            upper.pop();
        }
        upper.push(i);
    }
    // All collinear: with collinear points kept, the two chains are the same line twice.
    let all_collinear = order
        .iter()
        .all(|&i| crate::geom::orient2d(p(order[0]), p(*order.last().unwrap()), p(i)) == 0.0);
    if all_collinear {
        return Ok(if include_collinear {
            order
        } else {
            vec![order[0], *order.last().unwrap()]
        });
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    Ok(lower)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn square_with_edge_points() {
        let xy = [
            0., 0., 1., 0., 2., 0., 2., 2., 0., 2., 1., 1., 0., 1., 2., 0.,
        ];
        assert_eq!(convex_hull(&xy, false).unwrap(), vec![0, 2, 3, 4]);
        assert_eq!(convex_hull(&xy, true).unwrap(), vec![0, 1, 2, 3, 4, 6]);
    }

    #[test]
    fn degenerate_sets() {
        assert_eq!(convex_hull(&[], false).unwrap(), Vec::<u32>::new());
        assert_eq!(convex_hull(&[1., 1., 1., 1.], false).unwrap(), vec![0]);
        let line = [0., 0., 3., 3., 1., 1., 2., 2.];
        assert_eq!(convex_hull(&line, false).unwrap(), vec![0, 1]);
        assert_eq!(convex_hull(&line, true).unwrap(), vec![0, 2, 3, 1]);
        assert!(
            convex_hull(&[0., f64::NAN], false)
                .unwrap_err()
                .message()
                .contains("point 0")
        );
    }
}
