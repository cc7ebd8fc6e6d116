//! Floating-point expansions (Shewchuk, "Adaptive precision floating-point arithmetic and fast
//! robust geometric predicates", 1997): a number held exactly as a sum of doubles of
//! increasing, non-overlapping magnitude, with the error-free sums and products that build
//! them. Buffers are fixed arrays filled in place, so that a stage of a predicate costs only
//! what it computes.

/// a + b as (sum, error), exactly, for |a| >= |b| (or a = 0).
#[inline(always)]
pub(crate) fn fast_two_sum(a: f64, b: f64) -> (f64, f64) {
    let x = a + b;
    (x, b - (x - a))
}

/// a + b as (sum, error), exactly.
#[inline(always)]
pub(crate) fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let x = a + b;
    let bv = x - a;
    let av = x - bv;
    (x, (a - av) + (b - bv))
}

/// The error of the rounded difference x = a - b: a - b = x + the result, exactly.
#[inline(always)]
pub(crate) fn two_diff_tail(a: f64, b: f64, x: f64) -> f64 {
    let bv = a - x;
    let av = x + bv;
    (a - av) + (bv - b)
}

/// a * b as (product, error), exactly (the fused multiply-add gives the error).
#[inline(always)]
pub(crate) fn two_product(a: f64, b: f64) -> (f64, f64) {
    let x = a * b;
    (x, a.mul_add(b, -x))
}

/// a*d - b*c of doubles, exactly, as an expansion of up to four components in `h`; returns
/// its length.
#[inline]
pub(crate) fn cross(a: f64, d: f64, b: f64, c: f64, h: &mut [f64; 4]) -> usize {
    let (p1, p0) = two_product(a, d);
    let (q1, q0) = two_product(b, c);
    sum(&[p0, p1], &[-q0, -q1], h)
}

/// e * b, exactly, into `h` (at least twice e's length); returns h's length. Zero components
/// are dropped.
pub(crate) fn scale(e: &[f64], b: f64, h: &mut [f64]) -> usize {
    let mut n = 0;
    let mut push = |h: &mut [f64], x: f64| {
        if x != 0.0 {
            h[n] = x;
            n += 1;
        }
    };
    let Some((&first, rest)) = e.split_first() else {
        return 0;
    };
    let (mut q, low) = two_product(first, b);
    push(h, low);
    for &x in rest {
        let (p1, p0) = two_product(x, b);
        let (s, low) = two_sum(q, p0);
        push(h, low);
        let (s2, low) = fast_two_sum(p1, s);
        push(h, low);
        q = s2;
    }
    if q != 0.0 || n == 0 {
        h[n] = q;
        n += 1;
    }
    n
}

/// e + f, exactly, into `h` (at least their lengths together); returns h's length. Zero
/// components are dropped. Components merge smallest magnitude first (Shewchuk's fast
/// expansion sum, with Two-Sum throughout, which needs no ordering of its operands).
pub(crate) fn sum(e: &[f64], f: &[f64], h: &mut [f64]) -> usize {
    let (mut i, mut j, mut n) = (0, 0, 0);
    let mut q = 0.0;
    let mut started = false;
    let mut add = |x: f64, q: &mut f64, n: &mut usize, h: &mut [f64]| {
        if started {
            let (s, low) = two_sum(*q, x);
            if low != 0.0 {
                h[*n] = low;
                *n += 1;
            }
            *q = s;
        } else {
            *q = x;
            started = true;
        }
    };
    while i < e.len() && j < f.len() {
        let (a, b) = (e[i], f[j]);
        if (b > a) == (b > -a) {
            add(a, &mut q, &mut n, h);
            i += 1;
        } else {
            add(b, &mut q, &mut n, h);
            j += 1;
        }
    }
    for &x in &e[i..] {
        add(x, &mut q, &mut n, h);
    }
    for &x in &f[j..] {
        add(x, &mut q, &mut n, h);
    }
    if q != 0.0 || n == 0 {
        h[n] = q;
        n += 1;
    }
    n
}
