//! Constructions in floating point (the only places where rounded values are computed, never
//! to decide topology).

/// The circumcentre of a non-degenerate triangle, computed relative to its first vertex.
#[inline]
pub fn circumcentre(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> [f64; 2] {
    let (bx, by) = (b[0] - a[0], b[1] - a[1]);
    let (cx, cy) = (c[0] - a[0], c[1] - a[1]);
    let d = 2.0 * (bx * cy - by * cx);
    let (b2, c2) = (bx * bx + by * by, cx * cx + cy * cy);
    [
        a[0] + (cy * b2 - by * c2) / d,
        a[1] + (bx * c2 - cx * b2) / d,
    ]
}

/// Barycentric coordinates of `q` in the triangle (a, b, c): each the area of the triangle
/// `q` makes with the opposite side over the whole, signs exact (zero exactly on a side's
/// line), summing to one.
///
/// The areas are not the orientation test's value: that one is sure of its sign only, and for
/// a sliver is a difference of large products with a few digits left (in a triangle of two
/// points 1e-13 apart the coordinates summed to 1.0005, and linear data came out 1e-3 off).
/// They are computed to rounding instead (see [`twice_area`]).
#[inline]
pub fn barycentric(a: [f64; 2], b: [f64; 2], c: [f64; 2], q: [f64; 2]) -> [f64; 3] {
    let parts = [
        twice_area(b, c, q),
        twice_area(c, a, q),
        twice_area(a, b, q),
    ];
    let whole = parts[0] + parts[1] + parts[2];
    parts.map(|x| x / whole)
}

/// Twice the signed area of (a, b, c), its sign the exact orientation's and its value correct
/// to rounding: the differences of coordinates kept whole as sums of two doubles, the larger
/// products split exactly (fused multiply-add), and the cancelling difference of products
/// taken exactly before the small terms are added.
#[inline]
pub fn twice_area(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    use super::expansion::{two_product, two_sum};
    let exact = super::orient2d(a, b, c);
    if exact == 0.0 {
        return 0.0;
    }
    // x = b - a and y = c - a, each coordinate as hi + lo exactly.
    let (x0, x0l) = two_sum(b[0], -a[0]);
    let (x1, x1l) = two_sum(b[1], -a[1]);
    let (y0, y0l) = two_sum(c[0], -a[0]);
    let (y1, y1l) = two_sum(c[1], -a[1]);
    // x0 y1 - x1 y0: the leading products and their difference exactly, the rest small.
    let (p, pe) = two_product(x0, y1);
    let (m, me) = two_product(x1, y0);
    let (s, se) = two_sum(p, -m);
    let small = (pe - me) + (x0 * y1l + x0l * y1 + x0l * y1l) - (x1 * y0l + x1l * y0 + x1l * y0l);
    let value = s + (se + small);
    if (value > 0.0) == (exact > 0.0) {
        value
    } else {
        exact
    }
}

/// The angle at `b` of the corner a-b-c, in radians, in [0, π].
#[inline]
pub fn angle_at(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    let (u, v) = ([a[0] - b[0], a[1] - b[1]], [c[0] - b[0], c[1] - b[1]]);
    (u[0] * v[1] - u[1] * v[0])
        .abs()
        .atan2(u[0] * v[0] + u[1] * v[1])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A sliver (two corners 1e-13 apart, from a jittered lattice) and a cap (a corner 2e-13
    /// off the far side): the coordinates rebuild the point and sum to one to rounding, where
    /// the orientation test's values left a few digits.
    #[test]
    fn barycentric_rebuilds_points_in_slivers_and_caps() {
        let cases = [
            (
                [7.40000000000003, 7.400000000000367],
                [3.700000000000239, 3.700000000000036],
                [7.40000000000012, 7.400000000000319],
                [5.550000000000001, 5.550000000000001],
            ),
            (
                [0.0, 0.0],
                [7.4, 7.4],
                [3.7, 3.7 + 2e-13],
                [3.7, 3.7 + 1e-13],
            ),
        ];
        for (a, b, c, q) in cases {
            let w = barycentric(a, b, c, q);
            let x = w[0] * a[0] + w[1] * b[0] + w[2] * c[0];
            let y = w[0] * a[1] + w[1] * b[1] + w[2] * c[1];
            assert!(
                (x - q[0]).abs() < 1e-14 && (y - q[1]).abs() < 1e-14,
                "{w:?} rebuilds ({x}, {y}), not {q:?}"
            );
            assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-15, "{w:?}");
            assert!(w.iter().all(|&x| x > 0.0), "{w:?}: the point is inside");
        }
        // On a side: that coordinate exactly zero.
        assert_eq!(
            barycentric([0.0, 0.0], [0.3, 0.0], [0.1, 0.7], [0.1, 0.0])[2],
            0.0
        );
    }

    #[test]
    fn circumcentre_is_equidistant_and_barycentric_rebuilds_points() {
        let (a, b, c) = ([1.0, 2.0], [4.0, 3.0], [2.0, 7.0]);
        let o = circumcentre(a, b, c);
        let d = |p: [f64; 2]| (p[0] - o[0]).hypot(p[1] - o[1]);
        assert!((d(a) - d(b)).abs() < 1e-12 && (d(a) - d(c)).abs() < 1e-12);
        let w = barycentric(a, b, c, [2.5, 4.0]);
        let x = w[0] * a[0] + w[1] * b[0] + w[2] * c[0];
        let y = w[0] * a[1] + w[1] * b[1] + w[2] * c[1];
        assert!(
            (x - 2.5).abs() < 1e-12
                && (y - 4.0).abs() < 1e-12
                && (w.iter().sum::<f64>() - 1.0).abs() < 1e-12
        );
    }
}
