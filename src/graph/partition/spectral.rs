//! Spectral bisection (Pothen, Simon and Liou, 1990): split at the weighted median of the
//! Fiedler vector, the eigenvector of the graph Laplacian's second smallest eigenvalue,
//! computed by Lanczos iteration with full reorthogonalisation and explicit restarts.

use super::wgraph::{Rng, WGraph};

/// Krylov dimension of one Lanczos run.
const KRYLOV: usize = 80;
/// Restarts from the last Ritz vector.
const RESTARTS: usize = 8;

/// The sides of a spectral bisection giving side 0 the weight fraction `frac`.
pub(crate) fn spectral_bisect(g: &WGraph, frac: f64, rng: &mut Rng) -> Vec<u8> {
    let n = g.n();
    let f = fiedler(g, rng);
    let mut idx: Vec<u32> = (0..n as u32).collect();
    idx.sort_unstable_by(|&a, &b| f[a as usize].total_cmp(&f[b as usize]).then(a.cmp(&b)));
    let target = g.total_weight() as f64 * frac;
    let mut side = vec![1u8; n];
    let mut acc = 0i64;
    for &v in &idx {
        let w = g.vw[v as usize];
        if (acc as f64 + w as f64 / 2.0) > target {
            break;
        }
        side[v as usize] = 0;
        acc += w;
    }
    side
}

fn laplacian(g: &WGraph, x: &[f64], y: &mut [f64]) {
    for v in 0..g.n() {
        let mut s = 0.0;
        let mut d = 0.0;
        for i in g.range(v) {
            let w = g.ew[i] as f64;
            d += w;
            s += w * x[g.adj[i] as usize];
        }
        y[v] = d * x[v] - s;
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Removes the component along the constant vector and normalises; false for a zero vector.
fn deflate_and_normalise(x: &mut [f64]) -> bool {
    let mean = x.iter().sum::<f64>() / x.len() as f64;
    for v in x.iter_mut() {
        *v -= mean;
    }
    let norm = dot(x, x).sqrt();
    if norm == 0.0 || !norm.is_finite() {
        return false;
    }
    for v in x.iter_mut() {
        *v /= norm;
    }
    true
}

/// An approximate Fiedler vector of `g`.
pub(crate) fn fiedler(g: &WGraph, rng: &mut Rng) -> Vec<f64> {
    let n = g.n();
    let mut x: Vec<f64> = (0..n)
        .map(|_| (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64 - 0.5)
        .collect();
    if n < 3 || !deflate_and_normalise(&mut x) {
        return (0..n).map(|v| v as f64).collect();
    }
    let m = KRYLOV.min(n - 1);
    let mut basis: Vec<Vec<f64>> = Vec::with_capacity(m);
    let mut w = vec![0.0; n];
    for _ in 0..RESTARTS {
        basis.clear();
        basis.push(x.clone());
        let (mut alpha, mut beta) = (Vec::with_capacity(m), Vec::with_capacity(m));
        for j in 0..m {
            laplacian(g, &basis[j], &mut w);
            let a = dot(&w, &basis[j]);
            alpha.push(a);
            // Full reorthogonalisation, twice, against the basis and the constant vector.
            for _ in 0..2 {
                for q in &basis {
                    let c = dot(&w, q);
                    for (wi, qi) in w.iter_mut().zip(q) {
                        *wi -= c * qi;
                    }
                }
                let mean = w.iter().sum::<f64>() / n as f64;
                for wi in w.iter_mut() {
                    *wi -= mean;
                }
            }
            let b = dot(&w, &w).sqrt();
            if j + 1 == m || b <= 1e-12 * a.abs().max(1.0) {
                break;
            }
            beta.push(b);
            basis.push(w.iter().map(|v| v / b).collect());
        }
        let (theta, s) = smallest_eigenpair(&alpha, &beta);
        let mut y = vec![0.0; n];
        for (q, &sj) in basis.iter().zip(&s) {
            for (yi, qi) in y.iter_mut().zip(q) {
                *yi += sj * qi;
            }
        }
        if !deflate_and_normalise(&mut y) {
            break;
        }
        laplacian(g, &y, &mut w);
        let residual = w
            .iter()
            .zip(&y)
            .map(|(a, b)| (a - theta * b).powi(2))
            .sum::<f64>()
            .sqrt();
        x = y;
        if residual <= 1e-6 * theta.abs().max(1e-12) {
            break;
        }
    }
    x
}

/// The smallest eigenvalue of the symmetric tridiagonal matrix (diagonal `a`, off-diagonal
/// `b`) by Sturm-sequence bisection, and its eigenvector by inverse iteration.
fn smallest_eigenpair(a: &[f64], b: &[f64]) -> (f64, Vec<f64>) {
    let m = a.len();
    let bi = |i: usize| if i < b.len() { b[i].abs() } else { 0.0 };
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for i in 0..m {
        let r = bi(i) + if i > 0 { bi(i - 1) } else { 0.0 };
        lo = lo.min(a[i] - r);
        hi = hi.max(a[i] + r);
    }
    let below = |x: f64| {
        let mut count = 0;
        let mut d = 1.0;
        for i in 0..m {
            let off = if i > 0 { b[i - 1] * b[i - 1] } else { 0.0 };
            d = a[i] - x - if i > 0 { off / d } else { 0.0 };
            if d == 0.0 {
                d = -f64::EPSILON * (x.abs() + 1.0);
            }
            if d < 0.0 {
                count += 1;
            }
        }
        count
    };
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if below(mid) >= 1 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let theta = 0.5 * (lo + hi);
    // Shifted just below the eigenvalue the matrix is positive definite, so the elimination
    // needs no pivoting.
    let sigma = lo - 1e-12 * (hi.abs() + 1.0);
    let mut y = vec![1.0; m];
    for _ in 0..3 {
        let mut diag: Vec<f64> = a.iter().map(|&x| x - sigma).collect();
        let mut rhs = y.clone();
        for i in 1..m {
            let l = b[i - 1] / diag[i - 1];
            diag[i] -= l * b[i - 1];
            rhs[i] -= l * rhs[i - 1];
        }
        let mut x = vec![0.0; m];
        for i in (0..m).rev() {
            let next = if i + 1 < m { b[i] * x[i + 1] } else { 0.0 };
            x[i] = (rhs[i] - next) / diag[i];
        }
        let norm = dot(&x, &x).sqrt();
        if norm == 0.0 || !norm.is_finite() {
            break;
        }
        y = x.iter().map(|v| v / norm).collect();
    }
    (theta, y)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn path_fiedler_vector_is_monotone() {
        let n = 30;
        let mut g = WGraph::default();
        g.xadj.push(0);
        for v in 0..n {
            if v > 0 {
                g.adj.push(v as u32 - 1);
                g.ew.push(1);
            }
            if v + 1 < n {
                g.adj.push(v as u32 + 1);
                g.ew.push(1);
            }
            g.xadj.push(g.adj.len() as u32);
            g.vw.push(1);
        }
        let f = fiedler(&g, &mut Rng::new(3));
        let inc = f.windows(2).all(|w| w[0] < w[1]);
        let dec = f.windows(2).all(|w| w[0] > w[1]);
        assert!(inc || dec, "{f:?}");
        let side = spectral_bisect(&g, 0.5, &mut Rng::new(3));
        assert_eq!(side.iter().filter(|&&s| s == 0).count(), 15);
    }
}
