//! Point sets for the benchmarks, from fixed seeds, and the binary point file format
//! (u64 count, then f64 x y pairs, little-endian) that the anchors read too.

use std::io::{Read, Write};

/// A 64-bit linear congruential generator: fixed seeds, same points everywhere.
pub struct Lcg(pub u64);

impl Lcg {
    /// A uniform double in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A standard normal deviate (Box–Muller).
    pub fn normal(&mut self) -> f64 {
        let (u, v) = (self.uniform().max(1e-300), self.uniform());
        (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
    }
}

/// The named point sets of the Delaunay benchmark.
pub fn generate(name: &str) -> Vec<f64> {
    let mut r = Lcg(0x5eed ^ name.len() as u64);
    match name {
        "uniform-1e5" => (0..200_000).map(|_| r.uniform()).collect(),
        "uniform-1e6" => (0..2_000_000).map(|_| r.uniform()).collect(),
        "uniform-4e6" => (0..8_000_000).map(|_| r.uniform()).collect(),
        "clusters-1e6" => {
            let centres: Vec<[f64; 2]> = (0..100).map(|_| [r.uniform(), r.uniform()]).collect();
            (0..1_000_000)
                .flat_map(|i| {
                    let c = centres[i % 100];
                    let s = 0.002 + 0.01 * ((i % 7) as f64 / 7.0);
                    [c[0] + s * r.normal(), c[1] + s * r.normal()]
                })
                .collect()
        }
        // A circle stretched by 5%: in convex position, but its lifted points are not coplanar
        // (those of an exact circle are, which no 3D hull takes well).
        "circle-1e6" => (0..1_000_000)
            .flat_map(|_| {
                let a = std::f64::consts::TAU * r.uniform();
                [1.05 * a.cos(), a.sin()]
            })
            .collect(),
        "grid-1000" => (0..1000)
            .flat_map(|i| (0..1000).flat_map(move |j| [i as f64, j as f64]))
            .collect(),
        "duplicates-1e6" => {
            let base: Vec<f64> = (0..1_800_000).map(|_| r.uniform()).collect();
            let mut xy = base.clone();
            for _ in 0..100_000 {
                let k = (r.uniform() * 900_000.0) as usize;
                xy.extend_from_slice(&base[2 * k..2 * k + 2]);
            }
            xy
        }
        _ => panic!("unknown point set {name}"),
    }
}

/// Every point set, in the order of the table.
pub const SETS: [&str; 7] = [
    "uniform-1e5",
    "uniform-1e6",
    "uniform-4e6",
    "clusters-1e6",
    "grid-1000",
    "duplicates-1e6",
    "circle-1e6",
];

/// A strictly convex polygon of `n` vertices in order on an ellipse, at angles jittered by up
/// to a tenth of their spacing (so consecutive vertices stay far above rounding).
pub fn ellipse_polygon(n: usize) -> Vec<f64> {
    let mut r = Lcg(n as u64);
    (0..n)
        .flat_map(|i| {
            let t = std::f64::consts::TAU * (i as f64 + 0.1 * r.uniform()) / n as f64;
            [2.0 * t.cos(), t.sin()]
        })
        .collect()
}

/// Writes a binary point file.
pub fn write(path: &std::path::Path, xy: &[f64]) -> std::io::Result<()> {
    let mut f = std::io::BufWriter::new(std::fs::File::create(path)?);
    f.write_all(&((xy.len() / 2) as u64).to_le_bytes())?;
    for c in xy {
        f.write_all(&c.to_le_bytes())?;
    }
    f.flush()
}

/// Reads a binary point file.
pub fn read(path: &std::path::Path) -> std::io::Result<Vec<f64>> {
    let mut bytes = Vec::new();
    std::fs::File::open(path)?.read_to_end(&mut bytes)?;
    let n = u64::from_le_bytes(bytes[..8].try_into().unwrap()) as usize;
    Ok(bytes[8..8 + 16 * n]
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
        .collect())
}

/// Peak resident memory of this process so far, in MiB (VmHWM).
pub fn peak_rss_mib() -> f64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    status
        .lines()
        .find(|l| l.starts_with("VmHWM:"))
        .and_then(|l| l.split_whitespace().nth(1))
        .and_then(|k| k.parse::<f64>().ok())
        .map_or(f64::NAN, |kib| kib / 1024.0)
}

/// The median of some timings.
pub fn median(mut t: Vec<f64>) -> f64 {
    t.sort_by(f64::total_cmp);
    t[t.len() / 2]
}
