//! The built-in demonstration domain: a plate with three holes.

use super::pslg::Pslg;

/// A 4 x 2 plate with three circular holes (each a polygon of 48 segments): outer boundary
/// marked 1, holes marked 2, 3, 4, hole seeds at their centres.
pub fn plate_with_holes() -> Pslg {
    let mut p = Pslg::default();
    let corners = [[0.0, 0.0], [4.0, 0.0], [4.0, 2.0], [0.0, 2.0]];
    for (i, c) in corners.iter().enumerate() {
        p.points.push(*c);
        p.segments.push([i as u32, ((i + 1) % 4) as u32]);
        p.segment_markers.push(1);
    }
    let holes = [([1.0, 1.0], 0.45), ([2.3, 0.7], 0.3), ([3.1, 1.3], 0.35)];
    for (k, (c, r)) in holes.iter().enumerate() {
        let first = p.points.len() as u32;
        let n = 48u32;
        for i in 0..n {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            p.points.push([c[0] + r * a.cos(), c[1] + r * a.sin()]);
            p.segments.push([first + i, first + (i + 1) % n]);
            p.segment_markers.push(2 + k as i32);
        }
        p.holes.push(*c);
    }
    p
}
