//! Geomview OFF, ASCII and binary: the `[ST][C][N][4][n]OFF` header family, polygon faces,
//! per-vertex and per-face extras checked and skipped.

use super::faces::FaceSoup;
use super::text::{Lines, is_blank, parse_count, parse_f64, show, tokens};
use crate::error::{Error, Result};
use crate::mesh::{TriMesh, edges::EdgeGroups};
use std::io::Write;

/// What the header keyword says each vertex record holds.
#[derive(Debug, Clone, Copy)]
struct Layout {
    /// Coordinates stored per vertex (space dimension, plus one when homogeneous).
    stored: usize,
    /// Space dimension: 2 or 3.
    dim: usize,
    homogeneous: bool,
    normals: bool,
    colours: bool,
    texture: bool,
    binary: bool,
}

fn parse_header(keyword: &[u8], line: usize) -> Result<(Layout, bool)> {
    let bad = || {
        Error::parse(format!(
            "line {line}: '{}' is not an OFF header",
            show(keyword)
        ))
    };
    let mut k = keyword.strip_suffix(b"OFF").ok_or_else(bad)?;
    let mut take = |prefix: &[u8]| {
        let found = k.starts_with(prefix);
        if found {
            k = &k[prefix.len()..];
        }
        found
    };
    let texture = take(b"ST");
    let colours = take(b"C");
    let normals = take(b"N");
    let homogeneous = take(b"4");
    let ndim = take(b"n");
    if !k.is_empty() {
        return Err(bad());
    }
    let layout = Layout {
        stored: 3 + homogeneous as usize,
        dim: 3,
        homogeneous,
        normals,
        colours,
        texture,
        binary: false,
    };
    Ok((layout, ndim))
}

/// Parses an OFF file held in `bytes`. `nOFF` with dimension 2 gives a 2D mesh; every other
/// form gives a 3D one. Faces with more than three vertices are split as
/// [`FaceSoup::into_mesh`] says.
pub fn parse(bytes: &[u8]) -> Result<TriMesh> {
    let mut lines = Lines::new(bytes);
    let mut pending: Vec<Vec<u8>> = Vec::new();
    // Header keyword, then (possibly on the same or later lines) Ndim and the counts.
    let (mut layout, ndim, header_line) = loop {
        let Some((n, line)) = lines.next() else {
            return Err(Error::parse("the file is empty: no OFF header"));
        };
        let mut tok = tokens(line);
        let Some(key) = tok.next() else { continue };
        let (layout, ndim) = parse_header(key, n)?;
        pending.extend(tok.map(|t| t.to_vec()));
        break (layout, ndim, n);
    };
    if pending.first().map(|t| t.as_slice()) == Some(b"BINARY") {
        pending.remove(0);
        layout.binary = true;
        if !pending.is_empty() {
            return Err(Error::parse(format!(
                "line {header_line}: unexpected text after 'BINARY'"
            )));
        }
        return parse_binary(lines.rest(), layout, ndim);
    }
    // Ndim (for nOFF) and then the counts come on the header line's remainder or on the next
    // non-blank lines; the counts are two or three values on one line (the edge count is
    // optional in practice).
    let mut count_line = header_line;
    let mut next_tokens = |pending: &mut Vec<Vec<u8>>, count_line: &mut usize| -> Result<()> {
        while pending.is_empty() {
            let Some((n, line)) = lines.next() else {
                return Err(Error::parse(format!(
                    "line {}: the file ends before the vertex and face counts",
                    lines.number()
                )));
            };
            *count_line = n;
            pending.extend(tokens(line).map(|t| t.to_vec()));
        }
        Ok(())
    };
    if ndim {
        next_tokens(&mut pending, &mut count_line)?;
        let d = parse_count(&pending.remove(0), count_line, "dimension")?;
        if d != 2 && d != 3 {
            return Err(Error::parse(format!(
                "line {count_line}: dimension {d} is not 2 or 3"
            )));
        }
        layout.dim = d;
        layout.stored = d + layout.homogeneous as usize;
    }
    next_tokens(&mut pending, &mut count_line)?;
    if pending.len() < 2 || pending.len() > 3 {
        return Err(Error::parse(format!(
            "line {count_line}: expected the vertex, face and edge counts, found {} values",
            pending.len()
        )));
    }
    let mut pending = pending.iter();
    let nv = parse_count(pending.next().unwrap(), count_line, "vertex count")?;
    let nf = parse_count(pending.next().unwrap(), count_line, "face count")?;
    if let Some(ne) = pending.next() {
        parse_count(ne, count_line, "edge count")?;
    }

    let mut soup = FaceSoup::new(layout.dim);
    // Each vertex takes at least two bytes per coordinate: never reserve past what the file holds.
    soup.coords.reserve((nv * layout.dim).min(bytes.len() / 2));
    let mut p = [0.0f64; 4];
    while soup.num_vertices() < nv {
        let Some((n, line)) = lines.next() else {
            return Err(Error::parse(format!(
                "line {}: the file ends after {} of {nv} vertices",
                lines.number(),
                soup.num_vertices()
            )));
        };
        let mut tok = tokens(line).peekable();
        if tok.peek().is_none() {
            continue;
        }
        for (k, slot) in p.iter_mut().enumerate().take(layout.stored) {
            let t = tok.next().ok_or_else(|| {
                Error::parse(format!(
                    "line {n}: vertex {} has {k} coordinates, {} expected",
                    soup.num_vertices(),
                    layout.stored
                ))
            })?;
            *slot = parse_f64(t, n, "coordinate")?;
        }
        for t in tok {
            parse_f64(t, n, "vertex value")?;
        }
        push_vertex(&mut soup, &p, layout, n)?;
    }
    let mut faces = 0;
    while faces < nf {
        let Some((n, line)) = lines.next() else {
            return Err(Error::parse(format!(
                "line {}: the file ends after {faces} of {nf} faces",
                lines.number()
            )));
        };
        let mut tok = tokens(line);
        let Some(first) = tok.next() else { continue };
        let k = parse_count(first, n, "face size")?;
        for i in 0..k {
            let t = tok.next().ok_or_else(|| {
                Error::parse(format!(
                    "line {n}: face {faces} lists {i} of its {k} vertices"
                ))
            })?;
            let v = parse_count(t, n, "vertex index")?;
            if v >= nv {
                return Err(Error::parse(format!(
                    "line {n}: vertex index {v} is out of range ({nv} vertices)"
                )));
            }
            soup.indices.push(v as u32);
        }
        for t in tok {
            parse_f64(t, n, "face colour value")?;
        }
        if k < 3 {
            return Err(Error::parse(format!(
                "line {n}: face {faces} has {k} vertices; at least 3 are needed"
            )));
        }
        soup.end_face(n)?;
        faces += 1;
    }
    for (n, line) in lines {
        if !is_blank(line) {
            return Err(Error::parse(format!(
                "line {n}: unexpected content after the last face"
            )));
        }
    }
    soup.into_mesh()
}

fn push_vertex(soup: &mut FaceSoup, p: &[f64; 4], layout: Layout, line: usize) -> Result<()> {
    let d = layout.dim;
    if layout.homogeneous {
        let w = p[d];
        if w == 0.0 {
            return Err(Error::parse(format!(
                "line {line}: homogeneous weight 0 puts vertex {} at infinity",
                soup.num_vertices()
            )));
        }
        let q: Vec<f64> = p[..d].iter().map(|c| c / w).collect();
        if q.iter().any(|c| !c.is_finite()) {
            return Err(Error::parse(format!(
                "line {line}: vertex {} overflows on division by its weight",
                soup.num_vertices()
            )));
        }
        soup.push_vertex(&q, line)
    } else {
        soup.push_vertex(&p[..d], line)
    }
}

/// Big-endian binary OFF: counts as int32, vertex records as float32, faces as int32 lists
/// followed by a colour count and that many float32 values.
fn parse_binary(data: &[u8], layout: Layout, ndim: bool) -> Result<TriMesh> {
    let mut r = BeReader { data, at: 0 };
    let mut layout = layout;
    if ndim {
        let d = r.count("dimension")?;
        if d != 2 && d != 3 {
            return Err(Error::parse(format!(
                "binary OFF: dimension {d} is not 2 or 3"
            )));
        }
        layout.dim = d;
        layout.stored = d + layout.homogeneous as usize;
    }
    let nv = r.count("vertex count")?;
    let nf = r.count("face count")?;
    r.count("edge count")?;
    let extra = if layout.normals { layout.dim } else { 0 }
        + if layout.colours { 4 } else { 0 }
        + if layout.texture { 2 } else { 0 };
    let need = nv.saturating_mul(layout.stored + extra).saturating_mul(4);
    if need > data.len() {
        return Err(Error::parse(format!(
            "binary OFF: {nv} vertices need {need} bytes but the file has {}",
            data.len()
        )));
    }
    let mut soup = FaceSoup::new(layout.dim);
    soup.coords.reserve(nv * layout.dim);
    let mut p = [0.0f64; 4];
    for v in 0..nv {
        for (k, slot) in p.iter_mut().enumerate().take(layout.stored) {
            let x = f32::from_be_bytes(r.word("vertices")?) as f64;
            if !x.is_finite() {
                return Err(Error::parse(format!(
                    "byte {}: vertex {v} coordinate {k} is not finite",
                    r.at - 4
                )));
            }
            *slot = x;
        }
        for _ in 0..extra {
            r.word("vertices")?;
        }
        push_vertex(&mut soup, &p, layout, v)?;
    }
    for f in 0..nf {
        let start = r.at;
        let k = r.count("face size")?;
        if k < 3 || k > data.len() / 4 {
            return Err(Error::parse(format!(
                "byte {start}: face {f} has {k} vertices"
            )));
        }
        for _ in 0..k {
            let pos = r.at;
            let v = r.count("vertex index")?;
            if v >= nv {
                return Err(Error::parse(format!(
                    "byte {pos}: face {f} vertex index {v} is out of range"
                )));
            }
            soup.indices.push(v as u32);
        }
        let pos = r.at;
        let colours = r.count("colour count")?;
        if colours > 4 {
            return Err(Error::parse(format!(
                "byte {pos}: face {f} has {colours} colour values"
            )));
        }
        for _ in 0..colours {
            r.word("face colour")?;
        }
        soup.end_face(f).map_err(|e| {
            let why = e.message().split_once(": ").map_or(e.message(), |s| s.1);
            Error::parse(format!("byte {start}: face {f}: {why}"))
        })?;
    }
    soup.into_mesh()
}

/// Big-endian 32-bit words of the binary part, with offsets for messages.
struct BeReader<'a> {
    data: &'a [u8],
    at: usize,
}

impl BeReader<'_> {
    fn word(&mut self, what: &str) -> Result<[u8; 4]> {
        let w = self.data.get(self.at..self.at + 4).ok_or_else(|| {
            Error::parse(format!("byte {}: the file ends in the {what}", self.at))
        })?;
        self.at += 4;
        Ok([w[0], w[1], w[2], w[3]])
    }

    fn count(&mut self, what: &str) -> Result<usize> {
        let at = self.at;
        let v = i32::from_be_bytes(self.word(what)?);
        usize::try_from(v).map_err(|_| Error::parse(format!("byte {at}: {what} {v} is negative")))
    }
}

/// Writes `mesh` as ASCII OFF (z = 0 for a 2D mesh), coordinates in the shortest decimal form
/// that reads back to the same double.
pub fn write(mesh: &TriMesh, out: &mut impl Write) -> std::io::Result<()> {
    writeln!(out, "OFF")?;
    // No comment line: OpenMesh's and other readers take the line after the keyword as the
    // counts.
    writeln!(
        out,
        "{} {} {}",
        mesh.num_vertices(),
        mesh.num_triangles(),
        EdgeGroups::new(mesh).len()
    )?;
    for v in 0..mesh.num_vertices() {
        let [x, y, z] = mesh.point3(v);
        writeln!(out, "{x} {y} {z}")?;
    }
    for t in mesh.triangles() {
        writeln!(out, "3 {} {} {}", t[0], t[1], t[2])?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_polygons_comments_and_colours() {
        let m =
            parse(b"# a square\nOFF\n4 1 4\n0 0 0\n1 0 0 # c\n1 1 0\n0 1 0\n4 0 1 2 3 255 0 0\n")
                .unwrap();
        assert_eq!((m.num_vertices(), m.num_triangles()), (4, 2));
    }

    #[test]
    fn counts_on_the_header_line_and_variants() {
        let m = parse(b"OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").unwrap();
        assert_eq!(m.num_triangles(), 1);
        let m = parse(b"nOFF\n2\n3 1\n0 0\n1 0\n0 1\n3 0 1 2\n").unwrap();
        assert_eq!(m.dim(), 2);
        let m = parse(b"4OFF\n3 1 3\n0 0 0 2\n2 0 0 2\n0 4 0 2\n3 0 1 2\n").unwrap();
        assert_eq!(m.point(2), &[0.0, 2.0, 0.0]);
        let m = parse(b"CNOFF\n3 1 3\n0 0 0 0 0 1 1 0 0 1\n1 0 0 0 0 1 1 0 0 1\n0 1 0 0 0 1 1 0 0 1\n3 0 1 2\n").unwrap();
        assert_eq!(m.num_vertices(), 3);
    }

    #[test]
    fn binary() {
        let mut b = b"OFF BINARY\n".to_vec();
        for v in [3i32, 1, 3] {
            b.extend_from_slice(&v.to_be_bytes());
        }
        for c in [0f32, 0., 0., 1., 0., 0., 0., 1., 0.] {
            b.extend_from_slice(&c.to_be_bytes());
        }
        for v in [3i32, 0, 1, 2, 0] {
            b.extend_from_slice(&v.to_be_bytes());
        }
        let m = parse(&b).unwrap();
        assert_eq!((m.num_vertices(), m.triangles()), (3, &[[0, 1, 2]][..]));
        for cut in 11..b.len() {
            assert_eq!(
                parse(&b[..cut]).unwrap_err().kind(),
                crate::ErrorKind::Parse,
                "cut at {cut}"
            );
        }
    }

    #[test]
    fn errors_name_the_line() {
        for (text, line, what) in [
            (
                &b"OFF\n3 1 0\n0 0 0\n1 0 0\n"[..],
                4,
                "ends after 2 of 3 vertices",
            ),
            (
                b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
                6,
                "out of range",
            ),
            (
                b"OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n",
                4,
                "coordinates",
            ),
            (
                b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n",
                6,
                "lists 2 of its 3",
            ),
            (
                b"OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
                6,
                "ends after 1 of 2 faces",
            ),
            (b"OFX\n", 1, "not an OFF header"),
            (b"OFF\n-3 1 0\n", 2, "out of range"),
            (
                b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\nextra\n",
                7,
                "after the last face",
            ),
        ] {
            let e = parse(text).unwrap_err();
            assert_eq!(e.kind(), crate::ErrorKind::Parse);
            assert!(
                e.message().starts_with(&format!("line {line}:")) && e.message().contains(what),
                "{e}"
            );
        }
    }

    #[test]
    fn huge_counts_do_not_allocate() {
        let e = parse(b"OFF\n2000000000 2000000000 0\n0 0 0\n").unwrap_err();
        assert!(e.message().contains("ends after 1 of"), "{e}");
        let mut b = b"OFF BINARY\n".to_vec();
        for v in [i32::MAX, i32::MAX, 0] {
            b.extend_from_slice(&v.to_be_bytes());
        }
        assert!(parse(&b).unwrap_err().message().contains("need"));
    }

    #[test]
    fn round_trips_exactly() {
        let m = TriMesh::new(
            3,
            vec![0.1, 1e-300, -3.5, 1.0 / 3.0, 2.0, 7e20, 5.0, 6.0, 7.0],
            vec![[0, 2, 1]],
        )
        .unwrap();
        let mut buf = Vec::new();
        write(&m, &mut buf).unwrap();
        assert_eq!(parse(&buf).unwrap(), m);
    }
}
