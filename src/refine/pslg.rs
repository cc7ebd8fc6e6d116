//! Planar straight-line graphs: the input of constrained triangulation.

use crate::error::{Error, Result};

/// A region seed: a point, the attribute its region's triangles get, and their area bound.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Region {
    /// A point inside the region.
    pub point: [f64; 2],
    /// The attribute its triangles carry.
    pub attribute: f64,
    /// The largest triangle area allowed there (≤ 0: none).
    pub max_area: f64,
}

/// A planar straight-line graph: points, segments between them (with markers), hole seeds and
/// region seeds.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Pslg {
    /// The points.
    pub points: Vec<[f64; 2]>,
    /// Index pairs.
    pub segments: Vec<[u32; 2]>,
    /// One marker per segment, or empty.
    pub segment_markers: Vec<i32>,
    /// One marker per point, or empty.
    pub point_markers: Vec<i32>,
    /// Points inside holes.
    pub holes: Vec<[f64; 2]>,
    /// Region seeds.
    pub regions: Vec<Region>,
}

impl Pslg {
    /// Checks the graph: finite coordinates, segment indices in range, no zero-length segment,
    /// markers one per item when given, finite seeds. Errors (`InvalidInput`) name the item.
    pub fn validate(&self) -> Result<()> {
        let bad = |what: String| Err(Error::invalid_input(what));
        if let Some(i) = self
            .points
            .iter()
            .position(|p| !p[0].is_finite() || !p[1].is_finite())
        {
            return bad(format!(
                "point {i} has a non-finite coordinate ({}, {})",
                self.points[i][0], self.points[i][1]
            ));
        }
        let n = self.points.len();
        for (s, seg) in self.segments.iter().enumerate() {
            for &v in seg {
                if v as usize >= n {
                    return bad(format!(
                        "segment {s}: point index {v} is out of range ({n} points)"
                    ));
                }
            }
            if self.points[seg[0] as usize] == self.points[seg[1] as usize] {
                return bad(format!(
                    "segment {s} ({}, {}) has zero length",
                    seg[0], seg[1]
                ));
            }
        }
        if !self.segment_markers.is_empty() && self.segment_markers.len() != self.segments.len() {
            return bad(format!(
                "{} segment markers for {} segments",
                self.segment_markers.len(),
                self.segments.len()
            ));
        }
        if !self.point_markers.is_empty() && self.point_markers.len() != n {
            return bad(format!(
                "{} point markers for {n} points",
                self.point_markers.len()
            ));
        }
        if let Some(i) = self
            .holes
            .iter()
            .position(|p| !p[0].is_finite() || !p[1].is_finite())
        {
            return bad(format!("hole {i} is not finite"));
        }
        if let Some(i) = self.regions.iter().position(|r| {
            !r.point
                .iter()
                .chain([&r.attribute, &r.max_area])
                .all(|x| x.is_finite())
        }) {
            return bad(format!("region {i} has a non-finite value"));
        }
        Ok(())
    }
}
