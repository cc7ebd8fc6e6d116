//! Geometric partitions: recursive coordinate bisection and recursive inertial bisection of
//! points (triangle centroids or vertices), each cut at the weighted median in the ratio of
//! the parts on each side.

/// Recursive bisection of `pts` (`dim` interleaved coordinates per point, weights `w`) into
/// `k` parts: across the axis of largest extent, or (`inertial`) across the principal axis of
/// the weighted point cloud.
pub(crate) fn bisection(pts: &[f64], dim: usize, w: &[i64], k: usize, inertial: bool) -> Vec<u32> {
    let n = w.len();
    let mut part = vec![0u32; n];
    let mut stack: Vec<(Vec<u32>, u32, usize)> = vec![((0..n as u32).collect(), 0, k)];
    let at = |i: u32, a: usize| pts[i as usize * dim + a];
    while let Some((mut idx, first, parts)) = stack.pop() {
        if parts <= 1 || idx.len() <= 1 {
            for &i in &idx {
                part[i as usize] = first;
            }
            continue;
        }
        let dir = if inertial {
            principal_axis(&idx, pts, dim, w)
        } else {
            let mut best = (f64::NEG_INFINITY, 0);
            for a in 0..dim {
                let (lo, hi) = idx
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &i| {
                        (l.min(at(i, a)), h.max(at(i, a)))
                    });
                if hi - lo > best.0 {
                    best = (hi - lo, a);
                }
            }
            let mut d = [0.0; 3];
            d[best.1] = 1.0;
            d
        };
        let proj = |i: u32| (0..dim).map(|a| at(i, a) * dir[a]).sum::<f64>();
        let mut keyed: Vec<(f64, u32)> = idx.iter().map(|&i| (proj(i), i)).collect();
        keyed.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        idx = keyed.into_iter().map(|(_, i)| i).collect();
        let k0 = parts / 2;
        let total: i64 = idx.iter().map(|&i| w[i as usize]).sum();
        let target = total as f64 * k0 as f64 / parts as f64;
        // The split nearest the target weight that leaves each side a point per part.
        let (mut acc, mut split, mut best) = (0i64, k0, f64::INFINITY);
        for (j, &i) in idx.iter().enumerate() {
            acc += w[i as usize];
            let cut = j + 1;
            if cut < k0 || idx.len() - cut < parts - k0 {
                continue;
            }
            let err = (acc as f64 - target).abs();
            if err < best {
                best = err;
                split = cut;
            }
            if acc as f64 > target {
                break;
            }
        }
        let right = idx.split_off(split);
        stack.push((idx, first, k0));
        stack.push((right, first + k0 as u32, parts - k0));
    }
    part
}

/// The eigenvector of the largest eigenvalue of the weighted covariance of the points in
/// `idx`, by Jacobi rotations of the (at most 3 x 3) matrix.
fn principal_axis(idx: &[u32], pts: &[f64], dim: usize, w: &[i64]) -> [f64; 3] {
    let mut mean = [0.0; 3];
    let mut wsum = 0.0;
    for &i in idx {
        let wi = w[i as usize].max(1) as f64;
        wsum += wi;
        for a in 0..dim {
            mean[a] += wi * pts[i as usize * dim + a];
        }
    }
    for m in &mut mean {
        *m /= wsum;
    }
    let mut c = [[0.0; 3]; 3];
    for &i in idx {
        let wi = w[i as usize].max(1) as f64;
        for a in 0..dim {
            for b in 0..dim {
                c[a][b] += wi
                    * (pts[i as usize * dim + a] - mean[a])
                    * (pts[i as usize * dim + b] - mean[b]);
            }
        }
    }
    let (vals, vecs) = jacobi_eigen(c, dim);
    let best = (0..dim)
        .max_by(|&a, &b| vals[a].total_cmp(&vals[b]))
        .unwrap_or(0);
    [vecs[0][best], vecs[1][best], vecs[2][best]]
}

/// Eigenvalues and eigenvectors (columns) of a symmetric `dim` x `dim` matrix.
pub(crate) fn jacobi_eigen(mut a: [[f64; 3]; 3], dim: usize) -> ([f64; 3], [[f64; 3]; 3]) {
    let mut v = [[0.0; 3]; 3];
    for (i, row) in v.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    for _sweep in 0..50 {
        let off: f64 = (0..dim)
            .flat_map(|p| (p + 1..dim).map(move |q| (p, q)))
            .map(|(p, q)| a[p][q] * a[p][q])
            .sum();
        let scale: f64 = (0..dim).map(|p| a[p][p] * a[p][p]).sum::<f64>();
        if off <= 1e-30 * scale.max(f64::MIN_POSITIVE) {
            break;
        }
        for p in 0..dim {
            for q in p + 1..dim {
                if a[p][q] == 0.0 {
                    continue;
                }
                let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let t = if theta == 0.0 { 1.0 } else { t };
                let cs = 1.0 / (t * t + 1.0).sqrt();
                let sn = t * cs;
                for r in 0..dim {
                    let (arp, arq) = (a[r][p], a[r][q]);
                    a[r][p] = cs * arp - sn * arq;
                    a[r][q] = sn * arp + cs * arq;
                }
                for r in 0..dim {
                    let (apr, aqr) = (a[p][r], a[q][r]);
                    a[p][r] = cs * apr - sn * aqr;
                    a[q][r] = sn * apr + cs * aqr;
                }
                for row in v.iter_mut().take(dim) {
                    let (vp, vq) = (row[p], row[q]);
                    row[p] = cs * vp - sn * vq;
                    row[q] = sn * vp + cs * vq;
                }
            }
        }
    }
    ([a[0][0], a[1][1], a[2][2]], v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inertial_axis_of_a_tilted_line() {
        // Points along (1, 1): the principal axis is the diagonal.
        let pts: Vec<f64> = (0..20)
            .flat_map(|i| [i as f64, i as f64 + 0.1 * (i % 2) as f64])
            .collect();
        let idx: Vec<u32> = (0..20).collect();
        let d = principal_axis(&idx, &pts, 2, &[1; 20]);
        assert!((d[0].abs() - d[1].abs()).abs() < 0.01, "{d:?}");
        let part = bisection(&pts, 2, &[1; 20], 4, true);
        for p in 0..4 {
            assert_eq!(part.iter().filter(|&&x| x == p).count(), 5);
        }
        // Contiguous along the line.
        assert!(part.windows(2).all(|w| w[0] <= w[1]) || part.windows(2).all(|w| w[0] >= w[1]));
    }
}
