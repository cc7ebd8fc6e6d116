//! Spatially coherent insertion orders: Hilbert-curve keys and biased randomized insertion
//! (BRIO, Amenta–Choi–Rote), plus the detection of exact duplicates that the one sort gives
//! for free.

/// Bits per axis of the Hilbert grid.
const ORDER: u32 = 32;

/// The curve as a four-state machine read four levels at a time: for a state (bit 0: axes
/// swapped, bit 1: both complemented) and a nibble of x and of y, the eight bits of curve index
/// and the next state.
const HILBERT_TABLE: [[(u8, u8); 256]; 4] = {
    let mut table = [[(0u8, 0u8); 256]; 4];
    let mut s = 0;
    while s < 4 {
        let mut xy = 0;
        while xy < 256 {
            let (x4, y4) = (xy >> 4, xy & 15);
            let (mut sw, mut cm) = (s & 1, s >> 1);
            let mut digits = 0;
            let mut bit = 4;
            while bit > 0 {
                bit -= 1;
                let (u, v) = if sw == 1 { (y4, x4) } else { (x4, y4) };
                let xb = ((u >> bit) & 1) ^ cm;
                let yb = ((v >> bit) & 1) ^ cm;
                digits = (digits << 2) | ((3 * xb) ^ yb);
                if yb == 0 {
                    sw ^= 1;
                    cm ^= xb;
                }
            }
            table[s][xy] = (digits as u8, (sw | (cm << 1)) as u8);
            xy += 1;
        }
        s += 1;
    }
    table
};

/// The index of cell `(x, y)` along a Hilbert curve over the `2^32 x 2^32` grid.
#[inline]
pub fn hilbert_index(x: u32, y: u32) -> u64 {
    let mut d = 0u64;
    let mut state = 0usize;
    let mut shift = 32;
    while shift > 0 {
        shift -= 4;
        let nib = (((x >> shift) & 15) << 4 | ((y >> shift) & 15)) as usize;
        let (digits, next) = HILBERT_TABLE[state][nib];
        d = (d << 8) | digits as u64;
        state = next as usize;
    }
    d
}

/// Hilbert keys of points scaled to their bounding box.
pub fn hilbert_keys(pts: &[[f64; 2]]) -> Vec<u64> {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in pts {
        for a in 0..2 {
            lo[a] = lo[a].min(p[a]);
            hi[a] = hi[a].max(p[a]);
        }
    }
    let side = (hi[0] - lo[0]).max(hi[1] - lo[1]);
    let max = ((1u64 << ORDER) - 1) as f64;
    let scale = if side > 0.0 { max / side } else { 0.0 };
    pts.iter()
        .map(|p| {
            // Differences of finite doubles may overflow to infinity; clamp keeps the cell valid.
            let q = |a: usize| (((p[a] - lo[a]) * scale).clamp(0.0, max)) as u32;
            hilbert_index(q(0), q(1))
        })
        .collect()
}

/// The index of cell `(x, y, z)` (21 bits per axis) along a 3D Hilbert curve, by Skilling's
/// transposition ("Programming the Hilbert curve", 2004): undo the excess work of the Gray
/// code axis by axis, then interleave the bits.
pub fn hilbert_index_3d(mut x: [u32; 3]) -> u64 {
    const BITS: u32 = 21;
    let m = 1u32 << (BITS - 1);
    let mut q = m;
    while q > 1 {
        let p = q - 1;
        for i in 0..3 {
            if x[i] & q != 0 {
                x[0] ^= p;
            } else {
                let t = (x[0] ^ x[i]) & p;
                x[0] ^= t;
                x[i] ^= t;
            }
        }
        q >>= 1;
    }
    for i in 1..3 {
        x[i] ^= x[i - 1];
    }
    let mut t = 0;
    q = m;
    while q > 1 {
        if x[2] & q != 0 {
            t ^= q - 1;
        }
        q >>= 1;
    }
    for v in &mut x {
        *v ^= t;
    }
    let mut d = 0u64;
    for b in (0..BITS).rev() {
        for v in x {
            d = (d << 1) | ((v >> b) & 1) as u64;
        }
    }
    d
}

/// Hilbert keys of points with `dim` (2 or 3) interleaved coordinates, scaled to their
/// bounding box.
pub fn hilbert_keys_nd(coords: &[f64], dim: usize) -> Vec<u64> {
    if dim == 2 {
        let pts: Vec<[f64; 2]> = coords.chunks_exact(2).map(|c| [c[0], c[1]]).collect();
        return hilbert_keys(&pts);
    }
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for p in coords.chunks_exact(3) {
        for a in 0..3 {
            lo[a] = lo[a].min(p[a]);
            hi[a] = hi[a].max(p[a]);
        }
    }
    let side = (0..3).map(|a| hi[a] - lo[a]).fold(0.0, f64::max);
    let max = ((1u64 << 21) - 1) as f64;
    let scale = if side > 0.0 { max / side } else { 0.0 };
    coords
        .chunks_exact(3)
        .map(|p| {
            let q = |a: usize| (((p[a] - lo[a]) * scale).clamp(0.0, max)) as u32;
            hilbert_index_3d([q(0), q(1), q(2)])
        })
        .collect()
}

/// A cheap, fixed pseudo-random hash of an index (SplitMix64's finaliser).
#[inline]
fn mix(i: u64) -> u64 {
    let mut z = i.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The result of [`brio_order`].
pub struct InsertionOrder {
    /// Indices of the distinct points, in insertion order.
    pub order: Vec<u32>,
    /// For each input point, the index of the point it duplicates exactly (the smallest index
    /// with the same coordinates), or `u32::MAX` when it is kept.
    pub duplicate_of: Vec<u32>,
    /// The number of duplicates.
    pub num_duplicates: usize,
}

/// A BRIO insertion order of `pts`: rounds of geometrically growing size (each point falls in
/// the last round with probability 1/2, the one before with 1/4, ...; a fixed hash of its index
/// decides, so the order is deterministic), each round in Hilbert order. Exact duplicates are
/// left out and mapped to the first point with their coordinates.
pub fn brio_order(pts: &[[f64; 2]]) -> InsertionOrder {
    let n = pts.len();
    let keys = hilbert_keys(pts);
    let mut by_key: Vec<(u64, u32)> = keys
        .iter()
        .enumerate()
        .map(|(i, &k)| (k, i as u32))
        .collect();
    by_key.sort_unstable();

    // Equal points have equal keys: find them within runs of equal keys.
    let mut duplicate_of = vec![u32::MAX; n];
    let mut num_duplicates = 0;
    let mut i = 0;
    while i < n {
        let mut j = i + 1;
        while j < n && by_key[j].0 == by_key[i].0 {
            j += 1;
        }
        if j - i > 1 {
            let run = &mut by_key[i..j];
            run.sort_unstable_by(|a, b| {
                let (p, q) = (pts[a.1 as usize], pts[b.1 as usize]);
                // + 0.0 makes -0.0 equal to 0.0, as == has it.
                (p[0] + 0.0)
                    .total_cmp(&(q[0] + 0.0))
                    .then((p[1] + 0.0).total_cmp(&(q[1] + 0.0)))
                    .then(a.1.cmp(&b.1))
            });
            for k in 1..run.len() {
                let (p, q) = (pts[run[k - 1].1 as usize], pts[run[k].1 as usize]);
                if p[0] == q[0] && p[1] == q[1] {
                    let first = duplicate_of[run[k - 1].1 as usize];
                    let keep = if first == u32::MAX {
                        run[k - 1].1
                    } else {
                        first
                    };
                    duplicate_of[run[k].1 as usize] = keep;
                    num_duplicates += 1;
                }
            }
        }
        i = j;
    }

    // Rounds: round r holds the points whose hash has r trailing ones, capped so that the
    // first round is not tiny beyond use; insert from the highest round down.
    let max_round = (usize::BITS - n.max(1).leading_zeros()).saturating_sub(4) as usize;
    let round_of = |i: u32| ((mix(i as u64).trailing_ones() as usize).min(max_round)) as u8;
    let mut count = vec![0usize; max_round + 2];
    for &(_, i) in &by_key {
        if duplicate_of[i as usize] == u32::MAX {
            count[max_round - round_of(i) as usize + 1] += 1;
        }
    }
    for r in 1..count.len() {
        count[r] += count[r - 1];
    }
    let mut order = vec![0u32; n - num_duplicates];
    for &(_, i) in &by_key {
        if duplicate_of[i as usize] == u32::MAX {
            let slot = &mut count[max_round - round_of(i) as usize];
            order[*slot] = i;
            *slot += 1;
        }
    }
    InsertionOrder {
        order,
        duplicate_of,
        num_duplicates,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hilbert_curve_visits_neighbouring_cells() {
        // On a 2^31 grid restricted to the corner 4x4 block, consecutive indices are adjacent.
        let mut cells: Vec<(u64, (u32, u32))> = (0..4)
            .flat_map(|x| (0..4).map(move |y| (hilbert_index(x, y), (x, y))))
            .collect();
        cells.sort();
        for w in cells.windows(2) {
            let ((x0, y0), (x1, y1)) = (w[0].1, w[1].1);
            assert_eq!(x0.abs_diff(x1) + y0.abs_diff(y1), 1, "{cells:?}");
            assert_eq!(w[1].0, w[0].0 + 1);
        }
    }

    #[test]
    fn order_is_a_permutation_of_distinct_points() {
        let mut pts: Vec<[f64; 2]> = (0..1000)
            .map(|i| [(i % 37) as f64, (i * 7 % 101) as f64])
            .collect();
        pts.push([3.0, 7.0 * 3.0 % 101.0]);
        pts.push(pts[5]);
        pts.push(pts[5]);
        let o = brio_order(&pts);
        let mut seen = vec![false; pts.len()];
        for &i in &o.order {
            assert!(!seen[i as usize]);
            seen[i as usize] = true;
        }
        assert_eq!(o.order.len() + o.num_duplicates, pts.len());
        assert_eq!(o.duplicate_of[1002], 5);
        assert_eq!(o.duplicate_of[1001], 5);
        assert_eq!(o.duplicate_of[5], u32::MAX);
        for (i, &d) in o.duplicate_of.iter().enumerate() {
            assert_eq!(seen[i], d == u32::MAX);
            if d != u32::MAX {
                assert!(d < i as u32 && pts[d as usize] == pts[i]);
            }
        }
    }

    #[test]
    fn hilbert_3d_visits_neighbouring_cells() {
        // Along the curve over an 8^3 block, consecutive cells are face neighbours.
        let mut cells: Vec<(u64, [u32; 3])> = Vec::new();
        for x in 0..8 {
            for y in 0..8 {
                for z in 0..8 {
                    let c = [x << 18, y << 18, z << 18];
                    cells.push((hilbert_index_3d(c), [x, y, z]));
                }
            }
        }
        cells.sort_unstable();
        for w in cells.windows(2) {
            let d: u32 = (0..3).map(|a| w[0].1[a].abs_diff(w[1].1[a])).sum();
            assert_eq!(d, 1, "{:?} -> {:?}", w[0], w[1]);
        }
    }
}
