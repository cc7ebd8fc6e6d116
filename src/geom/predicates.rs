//! Exact orientation and in-circle predicates.
//!
//! Each first evaluates the determinant in floating point and returns its sign when Shewchuk's
//! error bound proves it right; only the rare uncertain case goes to the adaptive exact
//! evaluation of the `robust` crate. No epsilon decides anything.

use robust::Coord;

const EPS: f64 = f64::EPSILON * 0.5; // 2^-53, the unit roundoff
const CCW_ERR_A: f64 = (3.0 + 16.0 * EPS) * EPS;
const ICC_ERR_A: f64 = (10.0 + 96.0 * EPS) * EPS;

#[inline]
fn coord(p: [f64; 2]) -> Coord<f64> {
    Coord { x: p[0], y: p[1] }
}

/// The sign of the orientation of `a`, `b`, `c`: positive when they turn counter-clockwise,
/// negative when clockwise, zero exactly when they are collinear.
#[inline]
pub fn orient2d(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    let left = (a[0] - c[0]) * (b[1] - c[1]);
    let right = (a[1] - c[1]) * (b[0] - c[0]);
    let det = left - right;
    let sum = if left > 0.0 {
        if right <= 0.0 {
            return det;
        }
        left + right
    } else if left < 0.0 {
        if right >= 0.0 {
            return det;
        }
        -left - right
    } else {
        return det;
    };
    if det.abs() >= CCW_ERR_A * sum {
        return det;
    }
    robust::orient2d(coord(a), coord(b), coord(c))
}

/// Positive when `d` lies inside the circle through `a`, `b`, `c` (taken counter-clockwise),
/// negative outside, zero exactly on it.
#[inline]
pub fn incircle(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> f64 {
    let (adx, ady) = (a[0] - d[0], a[1] - d[1]);
    let (bdx, bdy) = (b[0] - d[0], b[1] - d[1]);
    let (cdx, cdy) = (c[0] - d[0], c[1] - d[1]);
    let bdxcdy = bdx * cdy;
    let cdxbdy = cdx * bdy;
    let alift = adx * adx + ady * ady;
    let cdxady = cdx * ady;
    let adxcdy = adx * cdy;
    let blift = bdx * bdx + bdy * bdy;
    let adxbdy = adx * bdy;
    let bdxady = bdx * ady;
    let clift = cdx * cdx + cdy * cdy;
    let det = alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
    let permanent = (bdxcdy.abs() + cdxbdy.abs()) * alift
        + (cdxady.abs() + adxcdy.abs()) * blift
        + (adxbdy.abs() + bdxady.abs()) * clift;
    if det.abs() > ICC_ERR_A * permanent {
        return det;
    }
    robust::incircle(coord(a), coord(b), coord(c), coord(d))
}

/// The in-circle test with ties broken by symbolic perturbation, for distinct points `a`, `b`,
/// `c` (counter-clockwise) and `d` whose priorities (their input indices) are `ka`..`kd`:
/// true when `d` is inside.
///
/// Each point is lifted to the paraboloid z = x² + y² and then raised by an infinitesimal
/// that is larger the smaller its index is, so four cocircular points are decided by the
/// point of smallest index: the result is the one Delaunay triangulation of the perturbed
/// points, whatever the insertion order or algorithm.
#[inline]
#[allow(clippy::too_many_arguments)]
pub fn incircle_sos(
    a: [f64; 2],
    b: [f64; 2],
    c: [f64; 2],
    d: [f64; 2],
    ka: u32,
    kb: u32,
    kc: u32,
    kd: u32,
) -> bool {
    let det = incircle(a, b, c, d);
    if det != 0.0 {
        return det > 0.0;
    }
    perturbed(a, b, c, d, ka, kb, kc, kd)
}

/// The sign of d(det)/d(lift) of the point of smallest index: raising it decides the tie.
#[cold]
#[allow(clippy::too_many_arguments)]
fn perturbed(
    a: [f64; 2],
    b: [f64; 2],
    c: [f64; 2],
    d: [f64; 2],
    ka: u32,
    kb: u32,
    kc: u32,
    kd: u32,
) -> bool {
    let m = ka.min(kb).min(kc).min(kd);
    let s = if m == kd {
        -orient2d(a, b, c)
    } else if m == ka {
        orient2d(d, b, c)
    } else if m == kb {
        orient2d(a, d, c)
    } else {
        orient2d(a, b, d)
    };
    s > 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_on_nearly_collinear_points() {
        let a = [0.5, 0.5];
        let b = [12.0, 12.0];
        let c = [24.0, 24.0];
        assert_eq!(orient2d(a, b, c), 0.0);
        let c_up = [24.0, f64::from_bits(24.0f64.to_bits() + 1)];
        assert!(orient2d(a, b, c_up) > 0.0);
        let c_down = [24.0, f64::from_bits(24.0f64.to_bits() - 1)];
        assert!(orient2d(a, b, c_down) < 0.0);
        // The filter agrees with the exact value wherever it answers.
        for k in 0..200 {
            let t = k as f64 * 0.37;
            let p = [0.1 + t, 0.1 + t * 1.0000001];
            assert_eq!(
                orient2d(a, b, p).signum(),
                robust::orient2d(coord(a), coord(b), coord(p)).signum()
            );
        }
    }

    #[test]
    fn incircle_signs_and_exact_ties() {
        let (a, b, c) = ([0.0, 0.0], [1.0, 0.0], [0.0, 1.0]);
        assert!(incircle(a, b, c, [0.5, 0.5]) > 0.0);
        assert!(incircle(a, b, c, [2.0, 2.0]) < 0.0);
        assert_eq!(incircle(a, b, c, [1.0, 1.0]), 0.0);
        let near = [1.0, f64::from_bits(1.0f64.to_bits() - 1)];
        assert!(incircle(a, b, c, near) > 0.0);
    }

    #[test]
    fn perturbation_is_consistent_on_a_square() {
        // Square 0 1 2 3 counter-clockwise: exactly one diagonal is Delaunay after perturbation.
        let pts = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        let sos = |a: usize, b: usize, c: usize, d: usize| {
            incircle_sos(
                pts[a], pts[b], pts[c], pts[d], a as u32, b as u32, c as u32, d as u32,
            )
        };
        let flip_02 = sos(0, 1, 2, 3); // is 3 inside (0,1,2)?
        let flip_13 = sos(1, 2, 3, 0); // is 0 inside (1,2,3)?
        assert_ne!(flip_02, flip_13, "exactly one diagonal must be legal");
        // Raising point 0 most means 0 should not be joined to 2: diagonal 1-3 wins.
        assert!(flip_02);
        // Rotations of the same triangle give the same answer.
        assert_eq!(sos(1, 2, 0, 3), flip_02);
        assert_eq!(sos(2, 0, 1, 3), flip_02);
        // The other triangle of the same diagonal agrees: 1 inside (2, 3, 0).
        assert_eq!(sos(2, 3, 0, 1), flip_02);
    }
}
