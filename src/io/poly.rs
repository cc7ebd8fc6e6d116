//! Triangle's `.poly` files: points (or a `.node` file beside it), segments with markers,
//! holes, and optional regions.

use super::text::{Lines, parse_count, parse_f64, parse_i64, tokens};
use crate::error::{Error, Result};
use crate::refine::{Pslg, Region};
use std::path::Path;

/// Reads a `.poly` file; when it lists no points, they come from the `.node` file of the same
/// name. Indices start at 0 or 1 as the first point's says.
///
/// Errors: `Io` when a file cannot be read; `Parse` with the line for malformed or truncated
/// content or an index out of range.
pub fn read_poly(path: impl AsRef<Path>) -> Result<Pslg> {
    let path = path.as_ref();
    let bytes = super::read_bytes(path)?;
    let node = path.with_extension("node");
    parse_poly(&bytes, || super::read_bytes(&node))
        .map_err(|e| e.context(format!("'{}'", path.display())))
}

struct Rows<'a> {
    lines: Box<dyn Iterator<Item = (usize, Vec<&'a [u8]>)> + 'a>,
}

impl<'a> Rows<'a> {
    fn new(bytes: &'a [u8]) -> Self {
        Rows {
            lines: Box::new(
                Lines::new(bytes)
                    .map(|(n, l)| (n, tokens(l).collect::<Vec<_>>()))
                    .filter(|(_, t)| !t.is_empty()),
            ),
        }
    }

    /// The next non-empty line; `what` names it for the error (made only when there is one:
    /// formatting a name per line was most of the time of reading a big file).
    fn row<S: std::fmt::Display>(
        &mut self,
        what: impl FnOnce() -> S,
    ) -> Result<(usize, Vec<&'a [u8]>)> {
        self.lines
            .next()
            .ok_or_else(|| Error::parse(format!("the file ends before the {}", what())))
    }
}

fn read_points(rows: &mut Rows, pslg: &mut Pslg) -> Result<i64> {
    let (hl, h) = rows.row(|| "point count")?;
    let n = parse_count(h[0], hl, "point count")?;
    let attributes = h
        .get(2)
        .map_or(Ok(0), |t| parse_count(t, hl, "attribute count"))?;
    let markers = h
        .get(3)
        .map_or(Ok(0), |t| parse_count(t, hl, "marker count"))?;
    if h.get(1)
        .is_some_and(|d| parse_count(d, hl, "dimension").ok() != Some(2))
    {
        return Err(Error::parse(format!("line {hl}: the dimension must be 2")));
    }
    let mut first = 0;
    for k in 0..n {
        let (l, t) = rows.row(|| format!("point {k} of {n}"))?;
        if t.len() < 3 + attributes + markers.min(1) {
            return Err(Error::parse(format!(
                "line {l}: point {k} has {} values",
                t.len()
            )));
        }
        let i = parse_i64(t[0], l, "point index")?;
        if k == 0 {
            first = i;
        } else if i != first + k as i64 {
            return Err(Error::parse(format!(
                "line {l}: point index {i}, expected {}",
                first + k as i64
            )));
        }
        pslg.points
            .push([parse_f64(t[1], l, "x")?, parse_f64(t[2], l, "y")?]);
        if markers > 0 {
            pslg.point_markers
                .push(parse_i64(t[3 + attributes], l, "point marker")? as i32);
        }
    }
    Ok(first)
}

/// The points and point markers of a `.node` file, and the index its first point has (0 or 1).
pub(crate) fn parse_node_points(bytes: &[u8]) -> Result<(Pslg, i64)> {
    let mut pslg = Pslg::default();
    let first = read_points(&mut Rows::new(bytes), &mut pslg)?;
    Ok((pslg, first))
}

/// Parses `.poly` text; `node` supplies the `.node` file when the point count is 0.
pub fn parse_poly(bytes: &[u8], node: impl FnOnce() -> Result<Vec<u8>>) -> Result<Pslg> {
    let mut pslg = Pslg::default();
    let mut rows = Rows::new(bytes);
    let mut first = read_points(&mut rows, &mut pslg)?;
    let node_bytes;
    if pslg.points.is_empty() {
        node_bytes = node()?;
        first = read_points(&mut Rows::new(&node_bytes), &mut pslg)
            .map_err(|e| e.context("the .node file"))?;
    }
    let n = pslg.points.len() as i64;
    let index = |t: &[u8], l: usize| -> Result<u32> {
        let i = parse_i64(t, l, "point index")? - first;
        if i < 0 || i >= n {
            return Err(Error::parse(format!(
                "line {l}: point index {} is out of range",
                i + first
            )));
        }
        Ok(i as u32)
    };
    let (sl, sh) = rows.row(|| "segment count")?;
    let ns = parse_count(sh[0], sl, "segment count")?;
    let seg_markers = sh
        .get(1)
        .map_or(Ok(0), |t| parse_count(t, sl, "segment marker count"))?;
    for k in 0..ns {
        let (l, t) = rows.row(|| format!("segment {k} of {ns}"))?;
        if t.len() < 3 + seg_markers.min(1) {
            return Err(Error::parse(format!(
                "line {l}: segment {k} has {} values",
                t.len()
            )));
        }
        pslg.segments.push([index(t[1], l)?, index(t[2], l)?]);
        if seg_markers > 0 {
            pslg.segment_markers
                .push(parse_i64(t[3], l, "segment marker")? as i32);
        }
    }
    if let Some((hl, hh)) = rows.lines.next() {
        let nh = parse_count(hh[0], hl, "hole count")?;
        for k in 0..nh {
            let (l, t) = rows.row(|| format!("hole {k} of {nh}"))?;
            if t.len() < 3 {
                return Err(Error::parse(format!(
                    "line {l}: hole {k} needs an index and x y"
                )));
            }
            pslg.holes
                .push([parse_f64(t[1], l, "x")?, parse_f64(t[2], l, "y")?]);
        }
    }
    if let Some((rl, rh)) = rows.lines.next() {
        let nr = parse_count(rh[0], rl, "region count")?;
        for k in 0..nr {
            let (l, t) = rows.row(|| format!("region {k} of {nr}"))?;
            if t.len() < 5 {
                return Err(Error::parse(format!(
                    "line {l}: region {k} needs an index, x y, attribute and area"
                )));
            }
            pslg.regions.push(Region {
                point: [parse_f64(t[1], l, "x")?, parse_f64(t[2], l, "y")?],
                attribute: parse_f64(t[3], l, "attribute")?,
                max_area: parse_f64(t[4], l, "maximum area")?,
            });
        }
    }
    if let Some((l, _)) = rows.lines.next() {
        return Err(Error::parse(format!(
            "line {l}: unexpected content after the regions"
        )));
    }
    Ok(pslg)
}
