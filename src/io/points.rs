//! Planar point files: Triangle's `.node`, plain `x y` text, and binary (u64 count, then f64
//! x y pairs, little-endian).

use super::text::{Lines, parse_count, parse_f64, parse_i64, tokens};
use crate::error::{Error, Result};
use std::path::Path;

/// Reads a point file: `.node` by extension, binary when the first eight bytes give a count
/// that matches the file's length exactly, plain text otherwise. Returns x0 y0 x1 y1 ...
///
/// Errors: `Io` when the file cannot be read, `Parse` (with the line or byte offset) when it is
/// malformed, truncated or holds a non-finite coordinate.
pub fn read_points(path: impl AsRef<Path>) -> Result<Vec<f64>> {
    let path = path.as_ref();
    let bytes = super::read_bytes(path)?;
    let node = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("node"));
    let parsed = if node {
        parse_node(&bytes)
    } else {
        parse_points(&bytes)
    };
    parsed.map_err(|e| e.context(format!("'{}'", path.display())))
}

/// Parses binary or plain-text points (see [`read_points`]).
pub fn parse_points(bytes: &[u8]) -> Result<Vec<f64>> {
    if bytes.len() >= 8 {
        let n = u64::from_le_bytes(bytes[..8].try_into().unwrap());
        if n.checked_mul(16).and_then(|b| b.checked_add(8)) == Some(bytes.len() as u64) {
            return parse_binary(bytes);
        }
    }
    let mut xy = Vec::new();
    for (number, line) in Lines::new(bytes) {
        let line: Vec<u8> = line
            .iter()
            .map(|&b| if b == b',' { b' ' } else { b })
            .collect();
        let t: Vec<&[u8]> = tokens(&line).collect();
        match t.len() {
            0 => continue,
            2 => {
                xy.push(parse_f64(t[0], number, "x")?);
                xy.push(parse_f64(t[1], number, "y")?);
            }
            k => {
                return Err(Error::parse(format!(
                    "line {number}: expected 'x y', found {k} values"
                )));
            }
        }
    }
    Ok(xy)
}

fn parse_binary(bytes: &[u8]) -> Result<Vec<f64>> {
    let xy: Vec<f64> = bytes[8..]
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
        .collect();
    if let Some(i) = xy.iter().position(|c| !c.is_finite()) {
        return Err(Error::parse(format!(
            "byte {}: point {} has a non-finite coordinate",
            8 + 8 * i,
            i / 2
        )));
    }
    Ok(xy)
}

/// Parses Triangle's `.node` format: `count 2 attributes markers`, then `index x y [attributes]
/// [marker]` lines, indices from 0 or 1 as the first one says, in order.
pub fn parse_node(bytes: &[u8]) -> Result<Vec<f64>> {
    let mut lines = Lines::new(bytes).filter(|(_, l)| tokens(l).next().is_some());
    let (hl, header) = lines
        .next()
        .ok_or_else(|| Error::parse("the .node file is empty"))?;
    let h: Vec<&[u8]> = tokens(header).collect();
    if h.len() < 2 {
        return Err(Error::parse(format!(
            "line {hl}: the header needs the vertex count and dimension"
        )));
    }
    let n = parse_count(h[0], hl, "vertex count")?;
    let dim = parse_count(h[1], hl, "dimension")?;
    if dim != 2 {
        return Err(Error::parse(format!(
            "line {hl}: dimension {dim}; a .node file of planar points has 2"
        )));
    }
    let attributes = h
        .get(2)
        .map_or(Ok(0), |t| parse_count(t, hl, "attribute count"))?;
    let markers = h
        .get(3)
        .map_or(Ok(0), |t| parse_count(t, hl, "marker count"))?;
    if markers > 1 {
        return Err(Error::parse(format!(
            "line {hl}: {markers} boundary markers; 0 or 1 are allowed"
        )));
    }
    let mut xy = Vec::with_capacity((2 * n).min(bytes.len()));
    let mut first = 0i64;
    for k in 0..n {
        let (number, line) = lines
            .next()
            .ok_or_else(|| Error::parse(format!("the file ends after {k} of {n} vertices")))?;
        let t: Vec<&[u8]> = tokens(line).collect();
        if t.len() != 3 + attributes + markers {
            return Err(Error::parse(format!(
                "line {number}: expected {} values (index, x, y, {attributes} attributes, {markers} markers), found {}",
                3 + attributes + markers,
                t.len()
            )));
        }
        let index = parse_i64(t[0], number, "vertex index")?;
        if k == 0 {
            if index != 0 && index != 1 {
                return Err(Error::parse(format!(
                    "line {number}: the first vertex index is {index}; it must be 0 or 1"
                )));
            }
            first = index;
        } else if index != first + k as i64 {
            return Err(Error::parse(format!(
                "line {number}: vertex index {index}, expected {}",
                first + k as i64
            )));
        }
        xy.push(parse_f64(t[1], number, "x")?);
        xy.push(parse_f64(t[2], number, "y")?);
        for a in &t[3..] {
            parse_f64(a, number, "attribute or marker")?;
        }
    }
    Ok(xy)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn three_formats() {
        assert_eq!(
            parse_points(b"0 0\n1, 2\n# c\n\n3 4\n").unwrap(),
            vec![0., 0., 1., 2., 3., 4.]
        );
        let mut b = 2u64.to_le_bytes().to_vec();
        for c in [1.0f64, 2.0, 3.0, 4.0] {
            b.extend_from_slice(&c.to_le_bytes());
        }
        assert_eq!(parse_points(&b).unwrap(), vec![1., 2., 3., 4.]);
        assert_eq!(
            parse_node(b"2 2 1 1\n1 0 0 7 1\n2 1 1 8 0\n").unwrap(),
            vec![0., 0., 1., 1.]
        );
    }

    #[test]
    fn errors_name_the_line() {
        assert!(
            parse_points(b"0 0\n1 2 3\n")
                .unwrap_err()
                .message()
                .starts_with("line 2")
        );
        assert!(
            parse_points(b"0 0\n1 nan\n")
                .unwrap_err()
                .message()
                .starts_with("line 2")
        );
        assert!(
            parse_node(b"3 2 0 0\n1 0 0\n2 1 1\n")
                .unwrap_err()
                .message()
                .contains("2 of 3")
        );
        assert!(
            parse_node(b"2 2 0 0\n1 0 0\n3 1 1\n")
                .unwrap_err()
                .message()
                .starts_with("line 3")
        );
        assert!(
            parse_node(b"2 3 0 0\n")
                .unwrap_err()
                .message()
                .contains("dimension")
        );
    }

    #[test]
    fn reads_the_shared_node_files() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/data/pslg");
        assert_eq!(read_points(dir.join("dots.node")).unwrap().len(), 200);
        assert_eq!(read_points(dir.join("spiral.node")).unwrap().len(), 30);
    }
}
