//! Exact orientation predicates (adaptive floating point, from the `robust` crate).

use robust::Coord;

/// The sign of the orientation of `a`, `b`, `c`: positive when they turn counter-clockwise,
/// negative when clockwise, zero exactly when they are collinear.
#[inline]
pub fn orient2d(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    robust::orient2d(
        Coord { x: a[0], y: a[1] },
        Coord { x: b[0], y: b[1] },
        Coord { x: c[0], y: c[1] },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_on_nearly_collinear_points() {
        // Points on the line y = x with tiny perturbations that a naive determinant misjudges.
        let a = [0.5, 0.5];
        let b = [12.0, 12.0];
        let c = [24.0, 24.0];
        assert_eq!(orient2d(a, b, c), 0.0);
        let c_up = [24.0, f64::from_bits(24.0f64.to_bits() + 1)];
        assert!(orient2d(a, b, c_up) > 0.0);
        let c_down = [24.0, f64::from_bits(24.0f64.to_bits() - 1)];
        assert!(orient2d(a, b, c_down) < 0.0);
    }
}
