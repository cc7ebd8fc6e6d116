//! The planar straight-line graphs of the meshing benchmark: a disc with a wavy rim and a
//! ten-by-ten grid of circular holes, with as many boundary points as asked. `cdt-1e6` has a
//! million points (the constrained triangulation case), `quality-1e5` a hundred thousand (the
//! refinement cases: the mesh grades inward from that fine boundary); `graded-1e5` is the
//! latter ten times larger, where the sizing of Triangle's built-in `-u` test (a longest
//! squared edge of at most 0.05 (x^2 + y^2) + 0.02) bounds the interior triangles.
use std::io::Write;

/// The benchmark domains, by name.
pub const SETS: [&str; 3] = ["cdt-1e6", "quality-1e5", "graded-1e5"];

/// A domain: its points, its segments (by point) and one seed point in each hole.
pub type Domain = (Vec<[f64; 2]>, Vec<[u32; 2]>, Vec<[f64; 2]>);

/// The domain of a set.
pub fn generate(name: &str) -> Domain {
    let (outer, per_hole, scale) = match name {
        "cdt-1e6" => (500_000usize, 5_000usize, 1.0),
        "quality-1e5" => (50_000, 500, 1.0),
        "graded-1e5" => (50_000, 500, 10.0),
        _ => panic!("unknown domain {name}"),
    };
    let mut pts = Vec::with_capacity(outer + 100 * per_hole);
    let mut segs = Vec::with_capacity(pts.capacity());
    let mut ring = |pts: &mut Vec<[f64; 2]>, n: usize, at: [f64; 2], r: &dyn Fn(f64) -> f64| {
        let first = pts.len() as u32;
        for k in 0..n {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            pts.push([
                scale * (at[0] + r(a) * a.cos()),
                scale * (at[1] + r(a) * a.sin()),
            ]);
            segs.push([first + k as u32, first + ((k + 1) % n) as u32]);
        }
    };
    ring(&mut pts, outer, [0.0, 0.0], &|a| {
        1.0 + 0.03 * (13.0 * a).sin()
    });
    let mut holes = Vec::new();
    for i in 0..10 {
        for j in 0..10 {
            let c = [-0.54 + 0.12 * i as f64, -0.54 + 0.12 * j as f64];
            ring(&mut pts, per_hole, c, &|_| 0.035);
            holes.push([scale * c[0], scale * c[1]]);
        }
    }
    (pts, segs, holes)
}

/// Writes a domain as a Triangle `.poly` file (0-based, no markers).
pub fn write_poly(path: &std::path::Path, (pts, segs, holes): &Domain) -> std::io::Result<()> {
    let mut f = std::io::BufWriter::new(std::fs::File::create(path)?);
    writeln!(f, "{} 2 0 0", pts.len())?;
    for (i, p) in pts.iter().enumerate() {
        writeln!(f, "{i} {:?} {:?}", p[0], p[1])?;
    }
    writeln!(f, "{} 0", segs.len())?;
    for (i, s) in segs.iter().enumerate() {
        writeln!(f, "{i} {} {}", s[0], s[1])?;
    }
    writeln!(f, "{}", holes.len())?;
    for (i, h) in holes.iter().enumerate() {
        writeln!(f, "{i} {:?} {:?}", h[0], h[1])?;
    }
    f.flush()
}
