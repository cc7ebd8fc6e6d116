//! Airfoil coordinate files (Selig format: a name line, then x y pairs from the trailing edge
//! over the upper surface to the leading edge and back along the lower one), and the
//! airfoil-in-a-box domain built from them.

use super::text::{Lines, parse_f64, tokens};
use crate::error::{Error, Result};
use crate::refine::Pslg;
use std::path::Path;

/// Reads a Selig airfoil file: its name and its points in file order, a closing point equal
/// to the first dropped.
///
/// Errors: `Io` when the file cannot be read; `Parse` with the line for a malformed pair, or
/// when fewer than 3 distinct points remain.
pub fn read_selig(path: impl AsRef<Path>) -> Result<(String, Vec<[f64; 2]>)> {
    let path = path.as_ref();
    let bytes = super::read_bytes(path)?;
    parse_selig(&bytes).map_err(|e| e.context(format!("'{}'", path.display())))
}

/// Parses Selig text (see [`read_selig`]).
pub fn parse_selig(bytes: &[u8]) -> Result<(String, Vec<[f64; 2]>)> {
    let mut lines = Lines::new(bytes);
    let name = loop {
        let Some((_, l)) = lines.next() else {
            return Err(Error::parse("the airfoil file is empty"));
        };
        let t = String::from_utf8_lossy(l).trim().to_string();
        if !t.is_empty() {
            break t;
        }
    };
    let mut pts: Vec<[f64; 2]> = Vec::new();
    for (n, l) in lines {
        let t: Vec<&[u8]> = tokens(l).collect();
        match t.len() {
            0 => continue,
            2 => {
                let p = [parse_f64(t[0], n, "x")?, parse_f64(t[1], n, "y")?];
                if pts.last() != Some(&p) {
                    pts.push(p);
                }
            }
            k => {
                return Err(Error::parse(format!(
                    "line {n}: expected 'x y', found {k} values"
                )));
            }
        }
    }
    if pts.len() > 1 && pts.first() == pts.last() {
        pts.pop();
    }
    if pts.len() < 3 {
        return Err(Error::parse(format!(
            "the airfoil has {} distinct points; at least 3 are needed",
            pts.len()
        )));
    }
    Ok((name, pts))
}

/// The airfoil as a hole in a square far-field box of half-size `farfield` chords around its
/// mid-chord: the airfoil loop (closed across an open trailing edge) marked 1, the box marked
/// 2. Holes come from the nesting of the loops, so no seed is given.
pub fn airfoil_in_box(airfoil: &[[f64; 2]], farfield: f64) -> Result<Pslg> {
    if !(farfield.is_finite() && farfield > 0.0) {
        return Err(Error::invalid_argument(format!(
            "the far field is {farfield} chords; it must be positive"
        )));
    }
    let (lo, hi) = airfoil
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p[0]), b.max(p[0]))
        });
    let chord = hi - lo;
    let mid = (lo + hi) / 2.0;
    let r = farfield * chord;
    if airfoil.iter().any(|p| p[1].abs() >= r) {
        return Err(Error::invalid_argument(
            "the far-field box does not hold the airfoil",
        ));
    }
    let mut p = Pslg::default();
    let n = airfoil.len() as u32;
    p.points.extend_from_slice(airfoil);
    for i in 0..n {
        p.segments.push([i, (i + 1) % n]);
        p.segment_markers.push(1);
    }
    for (k, c) in [[mid - r, -r], [mid + r, -r], [mid + r, r], [mid - r, r]]
        .iter()
        .enumerate()
    {
        p.points.push(*c);
        p.segments.push([n + k as u32, n + ((k + 1) % 4) as u32]);
        p.segment_markers.push(2);
    }
    Ok(p)
}

/// Meshes an airfoil in its far-field box (see [`airfoil_in_box`]), graded: the edge length
/// wanted is `size_near` at the airfoil and grows by `growth − 1` per unit of distance from it;
/// `q` gives the angle bound and budget (its area bound applies too). Returns the graph and
/// the refinement.
///
/// Errors: `InvalidArgument` for a size that is not positive and finite, a growth below 1, a
/// far field that does not hold the airfoil; and those of refinement.
pub fn mesh_airfoil(
    airfoil: &[[f64; 2]],
    farfield: f64,
    size_near: f64,
    growth: f64,
    q: &crate::refine::quality::QualityOptions,
    progress: Option<&mut dyn FnMut(f64) -> bool>,
) -> Result<(Pslg, crate::refine::quality::Refined)> {
    if !(size_near > 0.0 && size_near.is_finite() && growth >= 1.0 && growth.is_finite()) {
        return Err(Error::invalid_argument(format!(
            "the size near the airfoil is {size_near} and the growth {growth}; the size must be positive and the growth at least 1"
        )));
    }
    let pslg = airfoil_in_box(airfoil, farfield)?;
    let size = |p: [f64; 2]| size_near + (growth - 1.0) * distance_to_polygon(p, airfoil);
    let r = crate::refine::quality::refine_pslg_with(
        &pslg,
        &Default::default(),
        q,
        Some(&size),
        progress,
    )?;
    Ok((pslg, r))
}

/// The distance from `q` to the closed polygon `poly`.
pub fn distance_to_polygon(q: [f64; 2], poly: &[[f64; 2]]) -> f64 {
    let mut best = f64::INFINITY;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let l2 = dx * dx + dy * dy;
        let t = if l2 > 0.0 {
            (((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / l2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let (px, py) = (a[0] + t * dx, a[1] + t * dy);
        best = best.min((q[0] - px).hypot(q[1] - py));
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_every_shared_airfoil() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/data/airfoils");
        for name in ["naca0012", "naca2412", "clarky", "e387", "rae2822"] {
            let (title, pts) = read_selig(dir.join(format!("{name}.dat"))).unwrap();
            assert!(!title.is_empty() && pts.len() > 20, "{name}");
            let p = airfoil_in_box(&pts, 20.0).unwrap();
            assert_eq!(p.segments.len(), pts.len() + 4);
        }
        assert!(
            parse_selig(b"x\n1 0\n0 1 2\n")
                .unwrap_err()
                .message()
                .starts_with("line 3")
        );
        assert!(parse_selig(b"x\n1 0\n0 0\n").is_err());
        assert!(
            (distance_to_polygon(
                [0.5, 2.0],
                &[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]
            ) - 1.0)
                .abs()
                < 1e-15
        );
    }
}
