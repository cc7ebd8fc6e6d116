//! Small 3D vector helpers for the surface algorithms (simplification, optimisation,
//! remeshing): these are measures and placements, never topological decisions, which stay with
//! the exact predicates.

/// A point or vector in 3D.
pub type P3 = [f64; 3];

/// a - b.
#[inline]
pub fn sub(a: P3, b: P3) -> P3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// The cross product a x b.
#[inline]
pub fn cross(a: P3, b: P3) -> P3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Whether the cross product `n` of sides `u` and `v` from one corner, as rounded, is too long
/// for the three corners to be on one line (for points on a line each of its components is a
/// rounding error, a few units in the last place of the product of the sides' lengths; the
/// bound here is some hundred thousand times that). A filter in front of the exact test: it
/// only ever answers that they are not.
pub fn apart(n: [f64; 3], u: [f64; 3], v: [f64; 3]) -> bool {
    apart_squared(dot(n, n), dot(u, u), dot(v, v))
}

/// [`apart`] from the squared lengths of the cross product and of the sides.
#[inline]
pub fn apart_squared(nn: f64, uu: f64, vv: f64) -> bool {
    nn > 1e-24 * uu * vv
}

/// The dot product.
#[inline]
pub fn dot(a: P3, b: P3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// The Euclidean length.
#[inline]
pub fn norm(a: P3) -> f64 {
    dot(a, a).sqrt()
}

/// a with every coordinate divided by d (a unit vector, with d its length).
#[inline]
pub fn div(a: P3, d: f64) -> P3 {
    [a[0] / d, a[1] / d, a[2] / d]
}

/// Twice the area vector of triangle abc (its normal, scaled by twice its area).
#[inline]
pub fn triangle_normal(a: P3, b: P3, c: P3) -> P3 {
    cross(sub(b, a), sub(c, a))
}

/// Whether two triangles with normals `n1` and `n2` meet at a crease: their normals turn by
/// more than `feature_angle_deg` (0: no creases; a degenerate triangle makes none).
pub fn is_crease(n1: P3, n2: P3, feature_angle_deg: f64) -> bool {
    let (l1, l2) = (norm(n1), norm(n2));
    feature_angle_deg > 0.0
        && l1 > 0.0
        && l2 > 0.0
        && dot(n1, n2) < feature_angle_deg.to_radians().cos() * l1 * l2
}

/// The smallest angle of a triangle, radians.
pub fn min_angle(p: [P3; 3]) -> f64 {
    let mut m = f64::INFINITY;
    for i in 0..3 {
        let (a, b) = (sub(p[(i + 1) % 3], p[i]), sub(p[(i + 2) % 3], p[i]));
        let c = dot(a, b) / (norm(a) * norm(b));
        m = m.min(c.clamp(-1.0, 1.0).acos());
    }
    m
}

/// The cosine of a triangle's smallest angle (the largest of its corners' cosines): the
/// smallest angle is below θ exactly when this is above cos θ, so shapes compare without an
/// arc cosine (a degenerate triangle gives 1).
pub fn smallest_angle_cos(p: [P3; 3]) -> f64 {
    let mut m = f64::NEG_INFINITY;
    for i in 0..3 {
        let (a, b) = (sub(p[(i + 1) % 3], p[i]), sub(p[(i + 2) % 3], p[i]));
        m = m.max(dot(a, b) / (dot(a, a) * dot(b, b)).sqrt());
    }
    m
}

/// A triangle's three squared side lengths with the shortest first, the other two in their
/// order.
#[inline]
pub fn shortest_first(a: f64, b: f64, c: f64) -> (f64, f64, f64) {
    if a <= b && a <= c {
        (a, b, c)
    } else if b <= c {
        (b, a, c)
    } else {
        (c, a, b)
    }
}

/// The cosine of the smallest angle of a triangle of squared sides `a`, `b`, `c` (1 for a
/// degenerate one): the angle opposite the shortest side, by the law of cosines.
pub fn smallest_angle_cos_of_sides(a: f64, b: f64, c: f64) -> f64 {
    let (short, x, y) = shortest_first(a, b, c);
    let den = 2.0 * (x * y).sqrt();
    if den > 0.0 {
        ((x + y - short) / den).min(1.0)
    } else {
        1.0
    }
}

/// Whether a triangle's smallest angle is under the angle whose cosine is `cos_bound`
/// (positive: a bound under a right angle), as `smallest_angle_cos(p) > cos_bound` answers
/// up to rounding. Only the corner opposite the shortest side is looked at, where the smallest
/// angle is, and its cosine is compared squared: one corner and no square root, where the
/// simplifier asks this of every triangle a collapse would move.
#[inline]
pub fn sharper_than(p: [P3; 3], cos_bound: f64) -> bool {
    debug_assert!(cos_bound > 0.0);
    // Side i runs from corner i to the next; corner i sits between sides i and i + 2.
    let e = [sub(p[1], p[0]), sub(p[2], p[1]), sub(p[0], p[2])];
    let l = e.map(|s| dot(s, s));
    // The shortest side is opposite the corner at the start of the next.
    let i = if l[0] <= l[1] && l[0] <= l[2] {
        2
    } else if l[1] <= l[2] {
        0
    } else {
        1
    };
    let (a, b) = (e[i], e[(i + 2) % 3]);
    // The corner's sides point away from it: one side's direction, and the other's reversed.
    let d = -dot(a, b);
    d > 0.0 && d * d > cos_bound * cos_bound * (l[i] * l[(i + 2) % 3])
}

/// Whether a triangle is surely no sharper than the angle whose sine is `sin_bound` (under a
/// right angle), from the length `twice_area` of its sides' cross product and its longest
/// side's squared length: the smallest angle's two sides are the longest two, so twice the
/// area is their product times its sine, at most the longest side squared times it. A filter
/// in front of [`sharper_than`], with room for rounding; most triangles pass it.
#[inline]
pub fn clear_of_angle(twice_area: f64, longest_squared: f64, sin_bound: f64) -> bool {
    twice_area >= sin_bound * (1.0 + 1e-9) * longest_squared
}

/// The point of triangle abc closest to p (Ericson's region tests).
pub fn closest_on_triangle(p: P3, a: P3, b: P3, c: P3) -> P3 {
    let (ab, ac, ap) = (sub(b, a), sub(c, a), sub(p, a));
    let (d1, d2) = (dot(ab, ap), dot(ac, ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return a;
    }
    let bp = sub(p, b);
    let (d3, d4) = (dot(ab, bp), dot(ac, bp));
    if d3 >= 0.0 && d4 <= d3 {
        return b;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let v = d1 / (d1 - d3);
        return [a[0] + v * ab[0], a[1] + v * ab[1], a[2] + v * ab[2]];
    }
    let cp = sub(p, c);
    let (d5, d6) = (dot(ab, cp), dot(ac, cp));
    if d6 >= 0.0 && d5 <= d6 {
        return c;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let w = d2 / (d2 - d6);
        return [a[0] + w * ac[0], a[1] + w * ac[1], a[2] + w * ac[2]];
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        let bc = sub(c, b);
        return [b[0] + w * bc[0], b[1] + w * bc[1], b[2] + w * bc[2]];
    }
    let den = 1.0 / (va + vb + vc);
    let (v, w) = (vb * den, vc * den);
    [
        a[0] + ab[0] * v + ac[0] * w,
        a[1] + ab[1] * v + ac[1] * w,
        a[2] + ab[2] * v + ac[2] * w,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The smallest angle's cosine is the cosine of `min_angle`, on triangles from needles to
    /// equilateral ones, and a degenerate triangle has cosine 1.
    #[test]
    fn smallest_angle_cosine_matches_the_angle() {
        let mut seed = 99u64;
        let mut rand = move || crate::test_rng::lcg(&mut seed) - 0.5;
        for i in 0..2000 {
            let squash = 10f64.powi(-(i % 8));
            let p = [0, 1, 2].map(|_| [rand(), rand() * squash, rand()]);
            let (c, a) = (smallest_angle_cos(p), min_angle(p));
            assert!((c - a.cos()).abs() < 1e-9, "{p:?}: {c} against cos {a}");
        }
        let flat = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]];
        assert_eq!(smallest_angle_cos(flat), 1.0);
        let equilateral = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.5, 0.75f64.sqrt(), 0.0]];
        assert!((smallest_angle_cos(equilateral) - 0.5).abs() < 1e-15);
    }

    /// `sharper_than` answers as the smallest angle's cosine does, on triangles from needles
    /// to equilateral ones, at bounds from 1 to 60 degrees, wherever the cosine is not within
    /// rounding of the bound; at a bound of 5 degrees, a degenerate triangle is sharper and a
    /// triangle of three equal points is not (as `smallest_angle_cos` has it: its cosines are
    /// not numbers).
    #[test]
    fn sharper_than_agrees_with_the_smallest_angle() {
        let mut seed = 7u64;
        let mut rand = move || crate::test_rng::lcg(&mut seed) - 0.5;
        let mut sharp = 0;
        for i in 0..20000 {
            let squash = 10f64.powi(-(i % 6));
            let p = [0, 1, 2].map(|_| [rand(), rand() * squash, rand()]);
            let c = smallest_angle_cos(p);
            for deg in [1.0f64, 5.0, 20.0, 60.0] {
                let bound = deg.to_radians().cos();
                if (c - bound).abs() > 1e-12 {
                    assert_eq!(sharper_than(p, bound), c > bound, "{p:?} at {deg}: {c}");
                    sharp += (c > bound) as usize;
                }
            }
        }
        assert!(sharp > 10000, "{sharp}");
        let bound = 5f64.to_radians().cos();
        let flat = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]];
        assert!(sharper_than(flat, bound));
        let doubled = [[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [2.0, 1.0, 0.0]];
        assert!(sharper_than(doubled, bound));
        assert!(!sharper_than([[1.0, 2.0, 3.0]; 3], bound));
        let equilateral = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.5, 0.75f64.sqrt(), 0.0]];
        assert!(!sharper_than(equilateral, 59.9f64.to_radians().cos()));
        assert!(sharper_than(equilateral, 60.1f64.to_radians().cos()));
    }

    /// No triangle that `clear_of_angle` lets by is sharper than the bound, and it lets by
    /// most of those well clear of it.
    #[test]
    fn clear_of_angle_lets_no_sharp_triangle_by() {
        let mut seed = 11u64;
        let mut rand = move || crate::test_rng::lcg(&mut seed) - 0.5;
        let (mut clear, mut well_clear) = (0, 0);
        for i in 0..20000 {
            let squash = 10f64.powi(-(i % 6));
            let p = [0, 1, 2].map(|_| [rand(), rand() * squash, rand()]);
            let (u, v, w) = (sub(p[1], p[0]), sub(p[2], p[0]), sub(p[2], p[1]));
            let longest = dot(u, u).max(dot(v, v)).max(dot(w, w));
            for deg in [1.0f64, 5.0, 20.0] {
                let r = deg.to_radians();
                let passes = clear_of_angle(norm(cross(u, v)), longest, r.sin());
                assert!(!(passes && sharper_than(p, r.cos())), "{p:?} at {deg}");
                if min_angle(p) > 2.0 * r {
                    well_clear += 1;
                    clear += passes as usize;
                }
            }
        }
        assert!(clear > well_clear / 2, "{clear} of {well_clear}");
    }

    #[test]
    fn closest_points_in_each_region() {
        let (a, b, c) = ([0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0]);
        assert_eq!(
            closest_on_triangle([0.5, 0.5, 3.0], a, b, c),
            [0.5, 0.5, 0.0]
        );
        assert_eq!(closest_on_triangle([-1.0, -1.0, 0.0], a, b, c), a);
        assert_eq!(
            closest_on_triangle([1.0, -1.0, 0.0], a, b, c),
            [1.0, 0.0, 0.0]
        );
        assert_eq!(
            closest_on_triangle([2.0, 2.0, 0.0], a, b, c),
            [1.0, 1.0, 0.0]
        );
        assert!((min_angle([a, b, c]) - std::f64::consts::FRAC_PI_4).abs() < 1e-12);
    }
}
