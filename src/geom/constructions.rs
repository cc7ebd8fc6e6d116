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

/// Barycentric coordinates of `q` in the triangle (a, b, c), from exact orientation
/// determinants divided in floating point.
#[inline]
pub fn barycentric(a: [f64; 2], b: [f64; 2], c: [f64; 2], q: [f64; 2]) -> [f64; 3] {
    let area = super::orient2d(a, b, c);
    [
        super::orient2d(b, c, q) / area,
        super::orient2d(c, a, q) / area,
        super::orient2d(a, b, q) / area,
    ]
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
