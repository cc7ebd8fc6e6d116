//! Exact orientation and in-circle predicates.
//!
//! Each first evaluates the determinant in floating point and returns its sign when Shewchuk's
//! error bound proves it right; the orientation test's ties on lattices (integer grids and
//! their power-of-two scalings) are then settled exactly in doubles, the in-circle test's
//! rounding-free differences (lattice ties among them) in wide integers, and only the
//! remaining uncertain cases go to adaptive exact
//! expansions (Shewchuk's second stage, then the `robust` crate). No epsilon decides anything.
//! The orientation test is exact while coordinate differences stay between about 1e-150 and
//! 1e150 in magnitude (products of two neither underflow nor overflow); the in-circle test
//! first scales tiny or huge inputs by a power of two, and is then exact while its
//! differences lie within about 1e-75 of the largest (products of four stay in range).

use robust::Coord;

const EPS: f64 = f64::EPSILON * 0.5; // 2^-53, the unit roundoff
const CCW_ERR_A: f64 = (3.0 + 16.0 * EPS) * EPS;
const ICC_ERR_A: f64 = (10.0 + 96.0 * EPS) * EPS;
const ICC_ERR_B: f64 = (4.0 + 48.0 * EPS) * EPS;

#[inline]
fn coord(p: [f64; 2]) -> Coord<f64> {
    Coord { x: p[0], y: p[1] }
}

/// Whether `a`, `b` and `c` lie exactly on one line: each projection onto a coordinate plane
/// is collinear (points of a planar mesh, with z = 0, need only the first). Most triples fail
/// the first test.
pub fn collinear(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> bool {
    [(0, 1), (1, 2), (2, 0)]
        .iter()
        .all(|&(i, j)| orient2d([a[i], a[j]], [b[i], b[j]], [c[i], c[j]]) == 0.0)
}

/// The sign of the orientation of `a`, `b`, `c`: positive when they turn counter-clockwise,
/// negative when clockwise, zero exactly when they are collinear.
#[inline(always)]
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
    } else if a[0] == c[0] || b[1] == c[1] {
        // The left product is truly zero, so the right one alone decides.
        return det;
    } else {
        // The left product underflowed: only exact arithmetic can tell.
        left.abs() + right.abs()
    };
    if det.abs() >= CCW_ERR_A * sum && sum >= f64::MIN_POSITIVE {
        return det;
    }
    orient2d_exact(a, b, c)
}

/// The exact stages of [`orient2d`], out of the hot path.
#[cold]
#[inline(never)]
fn orient2d_exact(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    use super::expansion::two_diff_tail;
    let d = [a[0] - c[0], a[1] - c[1], b[0] - c[0], b[1] - c[1]];
    // Rounding-free differences (zero error terms; `p - (p - q) == q` is not proof of that) on
    // a coarse common grid: the products and their difference are exact.
    let exact = two_diff_tail(a[0], c[0], d[0]) == 0.0
        && two_diff_tail(a[1], c[1], d[1]) == 0.0
        && two_diff_tail(b[0], c[0], d[2]) == 0.0
        && two_diff_tail(b[1], c[1], d[3]) == 0.0;
    if exact && let Some(d) = on_small_grid::<4>(d, 1 << 25) {
        return d[0] * d[3] - d[1] * d[2];
    }
    robust::orient2d(coord(a), coord(b), coord(c))
}

/// The values scaled by one power of two so that the largest is below `limit` (itself a power
/// of two), when every scaled value is then an integer; `None` otherwise. Arithmetic on such
/// small integers is exact in doubles, which decides the many exact ties of integer grids and
/// other lattice inputs without the expansion arithmetic.
#[inline]
fn on_small_grid<const N: usize>(v: [f64; N], limit: u32) -> Option<[f64; N]> {
    let m = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if m == 0.0 || !m.is_normal() {
        return None;
    }
    // 2^e <= m < 2^(e+1); scale so that the largest lands in [limit/2, limit).
    let e = ((m.to_bits() >> 52) & 0x7ff) as i32 - 1023;
    let shift = limit.trailing_zeros() as i32 - 1 - e;
    if !(-1000..=1000).contains(&shift) {
        return None;
    }
    let scale = f64::from_bits(((1023 + shift) as u64) << 52);
    let w = v.map(|x| x * scale);
    // Below 2^51, adding and removing 1.5 * 2^52 rounds to an integer: unchanged iff integral.
    const MAGIC: f64 = 6755399441055744.0;
    w.iter().all(|&x| (x + MAGIC) - MAGIC == x).then_some(w)
}

/// Positive when `d` lies inside the circle through `a`, `b`, `c` (taken counter-clockwise),
/// negative outside, zero exactly on it.
#[inline(always)]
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
    // The bound holds while no product underflows; above 1e-270 the permanent dwarfs
    // whatever underflow could lose (below 2^-1070 a term).
    if det.abs() > ICC_ERR_A * permanent && permanent > 1e-270 {
        return det;
    }
    incircle_exact(a, b, c, d)
}

/// The exact stages of [`incircle`], out of the hot path.
#[cold]
#[inline(never)]
fn incircle_exact(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> f64 {
    // Products of four differences leave the range of doubles below about 2^-255 or above
    // 2^255, and the expansions would lose their exactness: the points are first scaled by a
    // power of two (which changes no sign) so the largest difference is about 1, wherever that
    // scaling is exact for every coordinate.
    let (v, exact) = differences(a, b, c, d);
    let m = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if m != 0.0 && m.is_finite() && !(1e-60..=1e60).contains(&m) {
        let e = m.log2().floor() as i32;
        let (k1, k2) = (2f64.powi(-e / 2), 2f64.powi(-e + e / 2));
        let s = |p: [f64; 2]| p.map(|x| x * k1 * k2);
        let (sa, sb, sc, sd) = (s(a), s(b), s(c), s(d));
        let back = |p: [f64; 2], q: [f64; 2]| {
            p.iter()
                .zip(q)
                .all(|(&x, y)| y.is_finite() && (y / k2) / k1 == x && (x == 0.0) == (y == 0.0))
        };
        if back(a, sa) && back(b, sb) && back(c, sc) && back(d, sd) {
            let (v, exact) = differences(sa, sb, sc, sd);
            return incircle_in_range([sa, sb, sc, sd], v, exact);
        }
    }
    incircle_in_range([a, b, c, d], v, exact)
}

/// The in-circle test's differences `[adx, ady, bdx, bdy, cdx, cdy]` (from `d`), and whether
/// they are free of rounding (each one's error term is zero; `p - (p - q) == q` is not proof
/// of that), which makes the determinant of the differences the determinant itself.
fn differences(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> ([f64; 6], bool) {
    use super::expansion::two_diff_tail;
    let v = [
        a[0] - d[0],
        a[1] - d[1],
        b[0] - d[0],
        b[1] - d[1],
        c[0] - d[0],
        c[1] - d[1],
    ];
    let exact = [a, b, c].iter().enumerate().all(|(k, p)| {
        two_diff_tail(p[0], d[0], v[2 * k]) == 0.0 && two_diff_tail(p[1], d[1], v[2 * k + 1]) == 0.0
    });
    (v, exact)
}

/// [`incircle_exact`] for points whose differences `v` (see [`differences`]) keep the
/// products in range: rounding-free differences in integers (which settles lattice ties as
/// well), then the expansions.
fn incircle_in_range([a, b, c, d]: [[f64; 2]; 4], v: [f64; 6], exact: bool) -> f64 {
    if exact && let Some(sign) = incircle_wide(v) {
        return sign;
    }
    if let Some(det) = incircle_stage_b(v, exact) {
        return det;
    }
    robust::incircle(coord(a), coord(b), coord(c), coord(d))
}

/// The sign (as -1, 0 or 1) of the in-circle determinant of exact differences
/// `[ax, ay, bx, by, cx, cy]`, in integers: scaled by a power of two, they are integers of
/// 53 bits plus the spread of their binary orders. Within ten orders (most near neighbours)
/// squares and cross products fit in `i128` and the three products of a lift and a cross
/// product in 256 bits; up to 64 orders (neighbours along a nearly straight run, whose
/// differences across the run are far smaller than along it) the inputs fit in `i128`, the
/// squares and cross products in 256 bits and the products in 512. A few dozen to a few
/// hundred integer operations where the expansions of the second stage take some thousands;
/// `None` past 64 orders.
fn incircle_wide(v: [f64; 6]) -> Option<f64> {
    let exponent = |x: f64| ((x.to_bits() >> 52) & 0x7ff) as i32;
    let (mut lo, mut hi) = (i32::MAX, i32::MIN);
    for &x in &v {
        if x != 0.0 {
            let e = exponent(x);
            if e == 0 {
                return None;
            }
            lo = lo.min(e);
            hi = hi.max(e);
        }
    }
    if hi == i32::MIN {
        return Some(0.0);
    }
    // Every component is a multiple of the ulp of the smallest, 2^(lo - 1075); the largest
    // is below 2^(hi - 1022). Scaled by 2^(1075 - lo) they are integers below 2^(hi - lo + 53).
    if hi - lo > 64 {
        return None;
    }
    // The shift lies in -971..=1074: two halves, each a normal power of two, both at most 1
    // or both at least 1, so the product passes no overflow or underflow on the way.
    let shift = 1075 - lo;
    let half = shift / 2;
    let f1 = f64::from_bits(((1023 + half) as u64) << 52);
    let f2 = f64::from_bits(((1023 + shift - half) as u64) << 52);
    let n = v.map(|x| (x * f1 * f2) as i128);
    let [ax, ay, bx, by, cx, cy] = n;
    let sign = |zero: bool, negative: bool| {
        if zero {
            0.0
        } else if negative {
            -1.0
        } else {
            1.0
        }
    };
    if hi - lo <= 9 {
        // Below 2^62: squares and crosses below 2^125.
        let (al, bl, cl) = (ax * ax + ay * ay, bx * bx + by * by, cx * cx + cy * cy);
        let (bc, ca, ab) = (bx * cy - cx * by, cx * ay - ax * cy, ax * by - bx * ay);
        let det = add(add(mul256(al, bc), mul256(bl, ca)), mul256(cl, ab));
        return Some(sign(det == [0; 4], (det[3] as i64) < 0));
    }
    // Below 2^117: squares and crosses below 2^235, their products below 2^470.
    let lift = |x: i128, y: i128| add(mul256(x, x), mul256(y, y));
    let cross = |p: i128, q: i128, r: i128, t: i128| add(mul256(p, q), neg(mul256(r, t)));
    let (al, bl, cl) = (lift(ax, ay), lift(bx, by), lift(cx, cy));
    let (bc, ca, ab) = (
        cross(bx, cy, cx, by),
        cross(cx, ay, ax, cy),
        cross(ax, by, bx, ay),
    );
    let det = add(add(mul512(al, bc), mul512(bl, ca)), mul512(cl, ab));
    Some(sign(det == [0; 8], (det[7] as i64) < 0))
}

/// a * b of 256-bit two's complement numbers below 2^254 in magnitude, in 512 bits.
fn mul512(a: [u64; 4], b: [u64; 4]) -> [u64; 8] {
    let negative = |x: &[u64; 4]| (x[3] as i64) < 0;
    let (na, nb) = (negative(&a), negative(&b));
    let ma = if na { neg(a) } else { a };
    let mb = if nb { neg(b) } else { b };
    let mut r = [0u64; 8];
    for i in 0..4 {
        let mut carry: u128 = 0;
        for j in 0..4 {
            let t = ma[i] as u128 * mb[j] as u128 + r[i + j] as u128 + carry;
            r[i + j] = t as u64;
            carry = t >> 64;
        }
        r[i + 4] = carry as u64;
    }
    if na != nb { neg(r) } else { r }
}

/// a * b in 256-bit two's complement, little-endian 64-bit limbs (|a|, |b| < 2^127).
fn mul256(a: i128, b: i128) -> [u64; 4] {
    let (ua, ub) = (a.unsigned_abs(), b.unsigned_abs());
    let (a0, a1) = (ua as u64 as u128, (ua >> 64) as u64 as u128);
    let (b0, b1) = (ub as u64 as u128, (ub >> 64) as u64 as u128);
    let (p00, p01, p10, p11) = (a0 * b0, a0 * b1, a1 * b0, a1 * b1);
    // Middle column: the high half of p00 and the low halves of p01 and p10.
    let mid = (p00 >> 64) + (p01 as u64 as u128) + (p10 as u64 as u128);
    let l0 = p00 as u64;
    let l1 = mid as u64;
    let top = p11 + (p01 >> 64) + (p10 >> 64) + (mid >> 64);
    let m = [l0, l1, top as u64, (top >> 64) as u64];
    if (a < 0) != (b < 0) { neg(m) } else { m }
}

/// -x in two's complement of N little-endian 64-bit limbs.
fn neg<const N: usize>(x: [u64; N]) -> [u64; N] {
    let mut one = [0u64; N];
    one[0] = 1;
    add(x.map(|w| !w), one)
}

/// x + y in two's complement of N little-endian 64-bit limbs (wrapping).
fn add<const N: usize>(x: [u64; N], y: [u64; N]) -> [u64; N] {
    let mut out = [0u64; N];
    let mut carry = false;
    for i in 0..N {
        let (s, c1) = x[i].overflowing_add(y[i]);
        let (s, c2) = s.overflowing_add(carry as u64);
        out[i] = s;
        carry = c1 || c2;
    }
    out
}

/// Shewchuk's second stage of the in-circle test: the determinant of the rounded differences
/// `v` (see [`differences`]), exactly, as an expansion. Its sign is the answer when the
/// stage's error bound proves it, or when the differences themselves were exact; `None`
/// sends the test on to the full exact evaluation. Done here in fixed arrays: the `robust`
/// crate zero-fills some twenty kilobytes of buffers on every call, which on cocircular input
/// (points sampled on circles) costs more than all the rest of a triangulation.
fn incircle_stage_b(v: [f64; 6], exact: bool) -> Option<f64> {
    use super::expansion::{cross, scale, sum};
    let [adx, ady, bdx, bdy, cdx, cdy] = v;
    // lift(p) * cross: (x*x + y*y) * c as x*(x*c) + y*(y*c), each an exact expansion.
    let lifted = |x: f64, y: f64, c: &[f64], out: &mut [f64; 32]| -> usize {
        let (mut t8, mut xx, mut yy) = ([0.0; 8], [0.0; 16], [0.0; 16]);
        let n = scale(c, x, &mut t8);
        let nx = scale(&t8[..n], x, &mut xx);
        let n = scale(c, y, &mut t8);
        let ny = scale(&t8[..n], y, &mut yy);
        sum(&xx[..nx], &yy[..ny], out)
    };
    let (mut bc, mut ca, mut ab) = ([0.0; 4], [0.0; 4], [0.0; 4]);
    let nbc = cross(bdx, cdy, cdx, bdy, &mut bc);
    let nca = cross(cdx, ady, adx, cdy, &mut ca);
    let nab = cross(adx, bdy, bdx, ady, &mut ab);
    let (mut adet, mut bdet, mut cdet) = ([0.0; 32], [0.0; 32], [0.0; 32]);
    let na = lifted(adx, ady, &bc[..nbc], &mut adet);
    let nb = lifted(bdx, bdy, &ca[..nca], &mut bdet);
    let nc = lifted(cdx, cdy, &ab[..nab], &mut cdet);
    let mut abdet = [0.0; 64];
    let nab2 = sum(&adet[..na], &bdet[..nb], &mut abdet);
    let mut fin = [0.0; 96];
    let n = sum(&abdet[..nab2], &cdet[..nc], &mut fin);
    let det: f64 = fin[..n].iter().sum();
    let permanent = ((bdx * cdy).abs() + (cdx * bdy).abs()) * (adx * adx + ady * ady)
        + ((cdx * ady).abs() + (adx * cdy).abs()) * (bdx * bdx + bdy * bdy)
        + ((adx * bdy).abs() + (bdx * ady).abs()) * (cdx * cdx + cdy * cdy);
    if det.abs() >= ICC_ERR_B * permanent && det != 0.0 {
        return Some(det);
    }
    // With exact differences the expansion is the determinant itself: its largest component
    // carries the sign (and is 0 only for 0).
    exact.then(|| fin[n - 1])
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
pub(crate) fn perturbed(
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
    fn the_expansion_stage_agrees_with_exact_arithmetic_on_circles() {
        // Points sampled on circles (nearly cocircular: the first stage cannot decide), moved by
        // a few ulps or not, at several centres and scales, against robust's exact answer; and
        // the stage itself, wherever it answers.
        let mut seed = 5u64;
        let mut u = || crate::test_rng::lcg(&mut seed);
        let sign = |x: f64| (x > 0.0) as i8 - (x < 0.0) as i8;
        let (mut decided, mut total) = (0, 0);
        for (centre, radius) in [([0.0, 0.0], 1.0), ([0.3, -7.1], 0.035), ([1e3, 2e3], 1e-3)] {
            for _ in 0..3000 {
                let mut p = || {
                    let t = std::f64::consts::TAU * u();
                    [centre[0] + radius * t.cos(), centre[1] + radius * t.sin()]
                };
                let (a, b, c, mut d) = (p(), p(), p(), p());
                if u() < 0.5 {
                    d[0] = f64::from_bits(d[0].to_bits().wrapping_add((u() * 8.0) as u64));
                }
                if robust::orient2d(coord(a), coord(b), coord(c)) == 0.0 {
                    continue;
                }
                let e = sign(robust::incircle(coord(a), coord(b), coord(c), coord(d)));
                assert_eq!(sign(incircle(a, b, c, d)), e, "{a:?} {b:?} {c:?} {d:?}");
                total += 1;
                let (v, exact) = differences(a, b, c, d);
                if let Some(x) = incircle_stage_b(v, exact) {
                    decided += 1;
                    assert_eq!(sign(x), e, "stage B: {a:?} {b:?} {c:?} {d:?}");
                }
            }
        }
        // The stage is worth having only if it settles most of these.
        assert!(decided * 2 > total, "{decided} of {total}");
    }

    /// A difference that rounds can still give back its operand, `p - (p - q) == q`: with
    /// p = 2^-60 and q = -1, p - q rounds to 1 and 2^-60 - 1 rounds to -1. Such differences
    /// must not pass for exact (they once made these points collinear and cocircular).
    #[test]
    fn a_rounded_difference_is_not_taken_for_exact() {
        let e = 2f64.powi(-60);
        let (a, b, c, d) = ([e, 1.0], [0.0, 1.0], [-1.0, 0.0], [1.0, 0.0]);
        let sign = |x: f64| (x > 0.0) as i8 - (x < 0.0) as i8;
        let o = robust::orient2d(coord(a), coord(b), coord(c));
        assert!(o > 0.0);
        assert_eq!(sign(orient2d(a, b, c)), 1);
        let i = robust::incircle(coord(a), coord(b), coord(c), coord(d));
        assert_ne!(i, 0.0);
        assert_eq!(sign(incircle(a, b, c, d)), sign(i));
    }

    #[test]
    fn the_integer_stage_agrees_with_exact_arithmetic() {
        // Six differences (taken from d = 0, so exact) of random mantissas over up to ten
        // binary orders, and points nearly on small circles, against robust's exact answer;
        // wider spreads are left to the expansions.
        let mut seed = 11u64;
        let mut u = || crate::test_rng::lcg(&mut seed);
        let sign = |x: f64| (x > 0.0) as i8 - (x < 0.0) as i8;
        let mut answered = 0;
        for k in 0..20000 {
            let v: [f64; 6] = if k % 3 == 2 {
                // Points of a circle of radius 2^20 to 2^40 through the origin, near it: a
                // nearly straight run, whose y differences are far below its x differences.
                let r = 2f64.powi(20 + (u() * 20.0) as i32);
                let mut p = || {
                    let x = 2.0 * u() - 1.0;
                    [x, r - (r * r - x * x).sqrt()]
                };
                let (a, b, mut c) = (p(), p(), p());
                c[1] = f64::from_bits(c[1].to_bits().wrapping_add((u() * 4.0) as u64));
                [a[0], a[1], b[0], b[1], c[0], c[1]]
            } else if k % 3 == 0 {
                let spread = if k % 4 == 0 {
                    (u() * 12.0) as i32
                } else {
                    (u() * 70.0) as i32
                };
                let base = (u() * 200.0) as i32 - 100;
                std::array::from_fn(|_| {
                    let m = 1.0 + u();
                    let e = base + (u() * (spread + 1) as f64) as i32;
                    let x = m * 2f64.powi(e);
                    if u() < 0.5 { -x } else { x }
                })
            } else {
                // Three points and the origin on a circle through it, a few ulps off.
                let r = 2f64.powi((u() * 40.0) as i32 - 20);
                let c = [r * 0.6, r * 0.8];
                let mut p = || {
                    let t = std::f64::consts::TAU * u();
                    [c[0] + r * t.cos(), c[1] + r * t.sin()]
                };
                let (a, b, mut d) = (p(), p(), p());
                d[1] = f64::from_bits(d[1].to_bits().wrapping_add((u() * 4.0) as u64));
                [a[0], a[1], b[0], b[1], d[0], d[1]]
            };
            // Products with a subnormal underflow in every floating-point evaluation,
            // the reference's too.
            if v.iter().any(|x| *x != 0.0 && x.abs() < 1e-60) {
                continue;
            }
            let (a, b, c) = ([v[0], v[1]], [v[2], v[3]], [v[4], v[5]]);
            let e = sign(robust::incircle(
                coord(a),
                coord(b),
                coord(c),
                coord([0.0, 0.0]),
            ));
            if let Some(x) = incircle_wide(v) {
                answered += 1;
                assert_eq!(sign(x), e, "{v:?}");
            }
            assert_eq!(sign(incircle(a, b, c, [0.0, 0.0])), e, "{v:?}");
        }
        assert!(answered > 15000, "{answered}");
        // Exact zeros: a square's corners.
        assert_eq!(incircle_wide([1.0, 0.0, 1.0, 1.0, 0.0, 1.0]), Some(0.0));
        assert_eq!(incircle_wide([0.0; 6]), Some(0.0));
    }

    #[test]
    fn the_small_grid_stage_agrees_with_exact_arithmetic() {
        // Lattice points at several scales, ties and near-ties, against robust's exact answer.
        let mut seed = 11u64;
        let mut r = |k: u64| {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 33) % k
        };
        for scale in [1.0, 0.125, 1024.0, 3.0, 0.1, 1e-150, 1e150] {
            for _ in 0..4000 {
                let mut p = || [r(9) as f64 * scale - 4.0 * scale, r(9) as f64 * scale];
                let (a, b, c, d) = (p(), p(), p(), p());
                let sign = |x: f64| (x > 0.0) as i8 - (x < 0.0) as i8;
                // The reference's products of four coordinates would underflow at 1e-150 and
                // overflow at 1e150: it gets the points scaled by a power of two (exactly, so
                // with the same answer) into range.
                let k = if scale < 1e-100 {
                    2f64.powi(500)
                } else if scale > 1e100 {
                    2f64.powi(-500)
                } else {
                    1.0
                };
                let up = |p: [f64; 2]| coord([p[0] * k, p[1] * k]);
                let e = robust::incircle(up(a), up(b), up(c), up(d));
                assert_eq!(
                    sign(incircle(a, b, c, d)),
                    sign(e),
                    "{a:?} {b:?} {c:?} {d:?}"
                );
                let e = robust::orient2d(coord(a), coord(b), coord(c));
                assert_eq!(sign(orient2d(a, b, c)), sign(e), "{a:?} {b:?} {c:?}");
            }
        }
    }

    #[test]
    fn lattice_ties_are_exact_where_products_would_overflow() {
        // (a - c) x (b - c) = -12e600: beyond doubles, yet its sign is decided exactly.
        let (a, b, c) = ([-1e300, 4e300], [2e300, 7e300], [0.0, 1e300]);
        assert!(orient2d(a, b, c) < 0.0);
        // A lattice far below the documented range is still exact.
        let (a, b, c) = (
            [-0.5f64.powi(560), 0.5f64.powi(558)],
            [0.5f64.powi(559), 7.0 * 0.5f64.powi(560)],
            [0.0, 0.5f64.powi(560)],
        );
        assert!(orient2d(a, b, c) < 0.0);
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
