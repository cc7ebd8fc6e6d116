//! Legacy VTK files (`.vtk`): UNSTRUCTURED_GRID and POLYDATA, ASCII and binary, read and
//! written; the classic `CELLS n size` layout and the 5.1 `OFFSETS`/`CONNECTIVITY` one are both
//! read. Triangles, quads, polygons and triangle strips become triangles, lines with a marker
//! become marked edges, other cells are skipped and counted. Integer `SCALARS marker` in
//! CELL_DATA and POINT_DATA are the triangle, edge and vertex markers.

use super::binary::{Reader, Scalar, check_room};
use super::faces::FaceSoup;
use super::labels::{Labels, MeshFile};
use super::text::{Stream, show};
use crate::error::{Error, Result};
use crate::mesh::{MAX_COUNT, TriMesh};
use std::io::Write;

/// The legacy VTK layouts umesh writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layout {
    /// BINARY (big-endian) instead of ASCII.
    pub binary: bool,
    /// DATASET POLYDATA instead of UNSTRUCTURED_GRID.
    pub polydata: bool,
}

/// The name of the marker arrays umesh reads and writes.
const MARKER: &[u8] = b"marker";

/// Keyword lines and binary or ASCII arrays, read in order.
struct Data<'a> {
    bytes: &'a [u8],
    s: Stream<'a>,
    binary: bool,
}

impl<'a> Data<'a> {
    fn values(&mut self, n: usize, ty: Scalar, what: &str) -> Result<Vec<f64>> {
        if self.binary {
            // The binary block starts after the keyword line's newline.
            self.s.rest_of_line();
            let mut r = Reader::new(&self.bytes[self.s.pos()..], self.s.pos(), true);
            check_room(n, ty.size(), &r, what)?;
            let mut v = Vec::with_capacity(n);
            for _ in 0..n {
                v.push(r.value(ty, what)?);
            }
            let line = self.s.line_here();
            self.s = Stream::new_at(self.bytes, r.offset(), line);
            Ok(v)
        } else {
            let line = self.s.line();
            self.s.check_room(n, line, what)?;
            let mut v = Vec::with_capacity(n);
            for _ in 0..n {
                let (l, t) = self.s.token(what)?;
                v.push(super::text::parse_f64(t, l, what).or_else(|e| {
                    // Integers beyond f64's exact range are rejected where they are used.
                    super::text::parse_i64(t, l, what)
                        .map(|i| i as f64)
                        .map_err(|_| e)
                })?);
            }
            Ok(v)
        }
    }

    fn ints(&mut self, n: usize, ty: Scalar, what: &str) -> Result<Vec<i64>> {
        // Not `line()`: skipping white space here could eat the start of a binary block.
        let line = self.s.line_here();
        let v = self.values(n, ty, what)?;
        v.into_iter()
            .map(|x| {
                if x.fract() != 0.0 || x.abs() > 9e15 {
                    Err(Error::parse(format!(
                        "line {line}: {what} value {x} is not an integer"
                    )))
                } else {
                    Ok(x as i64)
                }
            })
            .collect()
    }

    fn skip(&mut self, n: usize, ty: Scalar, what: &str) -> Result<()> {
        if self.binary {
            self.s.rest_of_line();
            let mut r = Reader::new(&self.bytes[self.s.pos()..], self.s.pos(), true);
            r.skip(n.saturating_mul(ty.size()), what)?;
            let line = self.s.line_here();
            self.s = Stream::new_at(self.bytes, r.offset(), line);
            Ok(())
        } else {
            for _ in 0..n {
                self.s.token(what)?;
            }
            Ok(())
        }
    }
}

fn scalar(t: (usize, &[u8])) -> Result<Scalar> {
    Scalar::from_name(t.1)
        .ok_or_else(|| Error::parse(format!("line {}: unknown data type '{}'", t.0, show(t.1))))
}

/// Cells as flat lists: `conn[offsets[c]..offsets[c + 1]]`, and their VTK types.
struct Cells {
    offsets: Vec<usize>,
    conn: Vec<i64>,
    types: Vec<i64>,
}

/// `CELLS`/`POLYGONS`/… after the keyword: either `n size` then n counted lists, or (5.1)
/// `n+1 m` then OFFSETS and CONNECTIVITY arrays.
fn read_cell_lists(d: &mut Data, kw_line: usize) -> Result<(Vec<usize>, Vec<i64>)> {
    let n = d.s.count("the cell count")?;
    let size = d.s.count("the cell list size")?;
    let (l, next) = {
        let mut peek = Stream::new_at(d.bytes, d.s.pos(), d.s.line_here());
        peek.next_token().unwrap_or((kw_line, b""))
    };
    if next == b"OFFSETS" {
        d.s.token("OFFSETS")?;
        let ty = scalar(d.s.token("the offsets' type")?)?;
        let offsets = d.ints(n, ty, "offsets")?;
        let (l2, kw) = d.s.token("CONNECTIVITY")?;
        if kw != b"CONNECTIVITY" {
            return Err(Error::parse(format!(
                "line {l2}: '{}' where CONNECTIVITY is expected",
                show(kw)
            )));
        }
        let ty = scalar(d.s.token("the connectivity's type")?)?;
        let conn = d.ints(size, ty, "connectivity")?;
        let mut off = Vec::with_capacity(n);
        for (k, &o) in offsets.iter().enumerate() {
            if o < 0
                || o as usize > size
                || (k > 0 && (o as usize) < off[k - 1])
                || (k == 0 && o != 0)
            {
                return Err(Error::parse(format!(
                    "line {l}: offset {k} is {o}, not in order within 0..={size}"
                )));
            }
            off.push(o as usize);
        }
        if n == 0 || *off.last().unwrap() != size {
            if n != 0 || size != 0 {
                return Err(Error::parse(format!(
                    "line {l}: the offsets do not end at the connectivity size {size}"
                )));
            }
            off.push(0);
        }
        return Ok((off, conn));
    }
    let flat = d.ints(size, Scalar::I32, "cell lists")?;
    let mut off = Vec::with_capacity(n + 1);
    off.push(0);
    let mut conn = Vec::with_capacity(size.saturating_sub(n));
    let mut at = 0;
    for c in 0..n {
        let k = *flat.get(at).ok_or_else(|| {
            Error::parse(format!(
                "line {kw_line}: the cell lists end in cell {c} of {n}"
            ))
        })?;
        if k < 0 || at + 1 + k as usize > flat.len() {
            return Err(Error::parse(format!(
                "line {kw_line}: cell {c} claims {k} points, more than the list size {size} holds"
            )));
        }
        conn.extend_from_slice(&flat[at + 1..at + 1 + k as usize]);
        at += 1 + k as usize;
        off.push(conn.len());
    }
    if at != flat.len() {
        return Err(Error::parse(format!(
            "line {kw_line}: the list size is {size} but the {n} cells use {at}"
        )));
    }
    Ok((off, conn))
}

/// Parses a legacy VTK file.
pub fn parse(bytes: &[u8]) -> Result<MeshFile> {
    let mut s = Stream::new(bytes, 1);
    let first = s.rest_of_line();
    if !first.starts_with(b"# vtk DataFile Version") {
        return Err(Error::parse(
            "line 1: not '# vtk DataFile Version x.y' (a legacy VTK file)",
        ));
    }
    s.rest_of_line(); // title
    let (l, enc) = s.token("ASCII or BINARY")?;
    let binary = match enc.to_ascii_uppercase().as_slice() {
        b"ASCII" => false,
        b"BINARY" => true,
        _ => {
            return Err(Error::parse(format!(
                "line {l}: '{}' where ASCII or BINARY is expected",
                show(enc)
            )));
        }
    };
    let (l, kw) = s.token("DATASET")?;
    if kw != b"DATASET" {
        return Err(Error::parse(format!(
            "line {l}: '{}' where DATASET is expected",
            show(kw)
        )));
    }
    let (l, kind) = s.token("the dataset type")?;
    let polydata = match kind {
        b"UNSTRUCTURED_GRID" => false,
        b"POLYDATA" => true,
        _ => {
            return Err(Error::parse(format!(
                "line {l}: dataset '{}' is not read (UNSTRUCTURED_GRID and POLYDATA are)",
                show(kind)
            )));
        }
    };
    let mut d = Data { bytes, s, binary };
    let mut coords: Option<Vec<f64>> = None;
    let mut cells = Cells {
        offsets: vec![0],
        conn: Vec::new(),
        types: Vec::new(),
    };
    let mut have_cell_types = polydata;
    let mut cell_markers: Option<Vec<i64>> = None;
    let mut point_markers: Option<Vec<i64>> = None;
    // Which attribute block we are in, and how many tuples it has.
    let mut block: Option<(bool, usize)> = None;
    while let Some((l, kw)) = d.s.next_token() {
        match kw {
            b"POINTS" => {
                let n = d.s.count("the point count")?;
                let ty = scalar(d.s.token("the point type")?)?;
                if n > MAX_COUNT {
                    return Err(Error::limit(format!("line {l}: {n} points")));
                }
                let v = d.values(3 * n, ty, "point coordinates")?;
                if let Some(i) = v.iter().position(|x| !x.is_finite()) {
                    return Err(Error::parse(format!(
                        "line {l}: point {} has a non-finite coordinate",
                        i / 3
                    )));
                }
                coords = Some(v);
            }
            b"CELLS" if !polydata => {
                let (off, conn) = read_cell_lists(&mut d, l)?;
                cells.offsets = off;
                cells.conn = conn;
            }
            b"CELL_TYPES" if !polydata => {
                let n = d.s.count("the cell type count")?;
                if n != cells.offsets.len() - 1 {
                    return Err(Error::parse(format!(
                        "line {l}: {n} cell types for {} cells",
                        cells.offsets.len() - 1
                    )));
                }
                cells.types = d.ints(n, Scalar::I32, "cell types")?;
                have_cell_types = true;
            }
            b"VERTICES" | b"LINES" | b"POLYGONS" | b"TRIANGLE_STRIPS" if polydata => {
                let ty = match kw {
                    b"VERTICES" => 2,
                    b"LINES" => 4,
                    b"POLYGONS" => 7,
                    _ => 6,
                };
                let (off, conn) = read_cell_lists(&mut d, l)?;
                let base = cells.conn.len();
                for w in off.windows(2) {
                    cells.offsets.push(base + w[1]);
                    cells.types.push(ty);
                }
                cells.conn.extend_from_slice(&conn);
            }
            b"CELL_DATA" | b"POINT_DATA" => {
                let n = d.s.count("the tuple count")?;
                block = Some((kw == b"CELL_DATA", n));
            }
            b"SCALARS"
            | b"VECTORS"
            | b"NORMALS"
            | b"TENSORS"
            | b"TEXTURE_COORDINATES"
            | b"COLOR_SCALARS"
            | b"LOOKUP_TABLE"
            | b"FIELD" => {
                // Dataset-level FIELD data needs no attribute block; its arrays count
                // their own tuples.
                let Some((cell, n)) = block.or((kw == b"FIELD").then_some((false, 0))) else {
                    return Err(Error::parse(format!(
                        "line {l}: {} outside CELL_DATA or POINT_DATA",
                        show(kw)
                    )));
                };
                let (_, name) = d.s.token("the array name")?;
                match kw {
                    b"SCALARS" => {
                        let ty = scalar(d.s.token("the scalar type")?)?;
                        // An optional component count, then an optional LOOKUP_TABLE line.
                        let mut comps = 1;
                        let mut peek = Stream::new_at(d.bytes, d.s.pos(), d.s.line_here());
                        if let Some((_, t)) = peek.next_token() {
                            if let Ok(c) = super::text::parse_count(t, l, "components") {
                                comps = c.max(1);
                                d.s.token("components")?;
                                peek = Stream::new_at(d.bytes, d.s.pos(), d.s.line_here());
                            }
                        }
                        if peek.next_token().is_some_and(|(_, t)| t == b"LOOKUP_TABLE") {
                            d.s.token("LOOKUP_TABLE")?;
                            d.s.token("the lookup table name")?;
                        }
                        if name == MARKER && comps == 1 && !ty.is_float() {
                            let v = d.ints(n, ty, "markers")?;
                            if cell {
                                cell_markers = Some(v);
                            } else {
                                point_markers = Some(v);
                            }
                        } else {
                            d.skip(n.saturating_mul(comps), ty, "scalars")?;
                        }
                    }
                    b"VECTORS" | b"NORMALS" => {
                        let ty = scalar(d.s.token("the vector type")?)?;
                        d.skip(n.saturating_mul(3), ty, "vectors")?;
                    }
                    b"TENSORS" => {
                        let ty = scalar(d.s.token("the tensor type")?)?;
                        d.skip(n.saturating_mul(9), ty, "tensors")?;
                    }
                    b"TEXTURE_COORDINATES" => {
                        let k = d.s.count("the texture dimension")?;
                        let ty = scalar(d.s.token("the texture type")?)?;
                        d.skip(n.saturating_mul(k), ty, "texture coordinates")?;
                    }
                    b"COLOR_SCALARS" => {
                        let k = d.s.count("the colour components")?;
                        let ty = if binary { Scalar::U8 } else { Scalar::F32 };
                        d.skip(n.saturating_mul(k), ty, "colours")?;
                    }
                    b"LOOKUP_TABLE" => {
                        let k = d.s.count("the table size")?;
                        let ty = if binary { Scalar::U8 } else { Scalar::F32 };
                        d.skip(k.saturating_mul(4), ty, "a lookup table")?;
                    }
                    _ => {
                        let arrays = d.s.count("the array count")?;
                        for _ in 0..arrays {
                            let (_, aname) = d.s.token("an array name")?;
                            let comps = d.s.count("the component count")?;
                            let tuples = d.s.count("the tuple count")?;
                            let ty = scalar(d.s.token("the array type")?)?;
                            if aname == MARKER && comps == 1 && !ty.is_float() {
                                let v = d.ints(tuples, ty, "markers")?;
                                if cell {
                                    cell_markers = Some(v);
                                } else {
                                    point_markers = Some(v);
                                }
                            } else {
                                d.skip(comps.saturating_mul(tuples), ty, "field values")?;
                            }
                        }
                    }
                }
            }
            b"METADATA" => {
                // Informational key blocks end with an empty line.
                d.s.rest_of_line();
                while d.s.remaining() > 0
                    && !d.s.rest_of_line().iter().all(|b| b.is_ascii_whitespace())
                {}
            }
            _ => {
                return Err(Error::parse(format!("line {l}: unexpected '{}'", show(kw))));
            }
        }
    }
    let coords = coords.ok_or_else(|| Error::parse("the file has no POINTS"))?;
    if !have_cell_types {
        return Err(Error::parse(
            "the unstructured grid has CELLS but no CELL_TYPES",
        ));
    }
    build(coords, cells, cell_markers, point_markers)
}

fn build(
    coords: Vec<f64>,
    cells: Cells,
    cell_markers: Option<Vec<i64>>,
    point_markers: Option<Vec<i64>>,
) -> Result<MeshFile> {
    let nv = coords.len() / 3;
    let nc = cells.types.len();
    let marker = |v: i64, what: &str| {
        i32::try_from(v).map_err(|_| Error::parse(format!("{what} marker {v} is out of range")))
    };
    if let Some(m) = &cell_markers {
        if m.len() != nc {
            return Err(Error::parse(format!(
                "{} cell markers for {nc} cells",
                m.len()
            )));
        }
    }
    let mut soup = FaceSoup::new(3);
    soup.coords = coords;
    let mut face_cell: Vec<u32> = Vec::new();
    let mut labels = Labels::default();
    let mut skipped = 0;
    for c in 0..nc {
        let ids = &cells.conn[cells.offsets[c]..cells.offsets[c + 1]];
        let mut vs = Vec::with_capacity(ids.len());
        for &i in ids {
            if i < 0 || i as usize >= nv {
                return Err(Error::parse(format!(
                    "cell {c} names point {i}, outside 0..{nv}"
                )));
            }
            vs.push(i as u32);
        }
        let bad_size = |k: usize| {
            Error::parse(format!(
                "cell {c} of type {} has {} points, not {k}",
                cells.types[c],
                vs.len()
            ))
        };
        let at = |e: Error| {
            let why = e.message().split_once(": ").map_or(e.message(), |s| s.1);
            Error::parse(format!("cell {c}: {why}"))
        };
        match cells.types[c] {
            5 | 7 | 9 => {
                if (cells.types[c] == 5 && vs.len() != 3) || (cells.types[c] == 9 && vs.len() != 4)
                {
                    return Err(bad_size(if cells.types[c] == 5 { 3 } else { 4 }));
                }
                soup.indices.extend_from_slice(&vs);
                soup.end_face(0).map_err(at)?;
                face_cell.push(c as u32);
            }
            6 => {
                for t in super::faces::strip_triangles(&vs) {
                    soup.indices.extend_from_slice(&t);
                    soup.end_face(0).map_err(at)?;
                    face_cell.push(c as u32);
                }
            }
            3 | 4 if vs.len() == 2 && vs[0] != vs[1] => {
                labels.edges.push([vs[0], vs[1]]);
                let m = cell_markers
                    .as_ref()
                    .map_or(Ok(0), |m| marker(m[c], "cell"))?;
                labels.edge_markers.push(m);
            }
            _ => skipped += 1,
        }
    }
    let (mesh, from) = soup.into_mesh_tracked()?;
    if let Some(m) = &cell_markers {
        labels.triangle_markers = from
            .iter()
            .map(|&f| marker(m[face_cell[f as usize] as usize], "cell"))
            .collect::<Result<_>>()?;
    }
    if let Some(m) = point_markers {
        if m.len() != nv {
            return Err(Error::parse(format!(
                "{} point markers for {nv} points",
                m.len()
            )));
        }
        labels.vertex_markers = m
            .into_iter()
            .map(|v| marker(v, "point"))
            .collect::<Result<_>>()?;
        // Centroid vertices a polygon split added carry no marker.
        labels.vertex_markers.resize(mesh.num_vertices(), 0);
    }
    Ok(MeshFile {
        mesh,
        labels,
        skipped_elements: skipped,
    })
}

/// One value of a legacy VTK data block.
#[derive(Clone, Copy)]
enum Value {
    /// An `int`: big-endian i32 in binary.
    Int(i64),
    /// A coordinate: big-endian double, or the shortest decimal that reads back exactly.
    Coordinate(f64),
    /// A field value: big-endian double, or its plain decimal form.
    Field(f64),
}

/// Up to four values, the row of a data block (a point, a cell list, one scalar).
type Row = std::iter::Take<std::array::IntoIter<Value, 4>>;

fn row(values: &[Value]) -> Row {
    let mut a = [Value::Int(0); 4];
    a[..values.len()].copy_from_slice(values);
    a.into_iter().take(values.len())
}

/// Writes a data block: a line per row in ASCII; big-endian values, then the newline that
/// ends a binary block, in binary.
fn block(
    out: &mut impl Write,
    binary: bool,
    rows: impl Iterator<Item = Row>,
) -> std::io::Result<()> {
    let mut b: Vec<u8> = Vec::with_capacity(1 << 16);
    for r in rows {
        for (k, v) in r.enumerate() {
            match (binary, v) {
                (true, Value::Int(x)) => b.extend_from_slice(&(x as i32).to_be_bytes()),
                (true, Value::Coordinate(x) | Value::Field(x)) => {
                    b.extend_from_slice(&x.to_be_bytes())
                }
                (false, v) => {
                    if k > 0 {
                        b.push(b' ');
                    }
                    match v {
                        Value::Int(x) => write!(b, "{x}")?,
                        Value::Coordinate(x) => write!(b, "{x:?}")?,
                        Value::Field(x) => write!(b, "{x}")?,
                    }
                }
            }
        }
        if !binary {
            b.push(b'\n');
        }
        if b.len() > 1 << 16 {
            out.write_all(&b)?;
            b.clear();
        }
    }
    out.write_all(&b)?;
    if binary {
        writeln!(out)?;
    }
    Ok(())
}

/// Writes `mesh` as legacy VTK in `layout`: double points (z = 0 in 2D), triangles (cell type
/// 5) after the marked edges (type 3 lines), markers as `SCALARS marker int`, and an optional
/// extra per-triangle field (0 on the lines).
pub fn write(
    mesh: &TriMesh,
    labels: &Labels,
    layout: Layout,
    cell_scalars: Option<(&str, &[f64])>,
    out: &mut impl Write,
) -> std::io::Result<()> {
    use Value::{Coordinate, Field, Int};
    let bin = layout.binary;
    writeln!(out, "# vtk DataFile Version 3.0")?;
    writeln!(out, "umesh {}", env!("CARGO_PKG_VERSION"))?;
    writeln!(out, "{}", if bin { "BINARY" } else { "ASCII" })?;
    let kind = if layout.polydata {
        "POLYDATA"
    } else {
        "UNSTRUCTURED_GRID"
    };
    writeln!(out, "DATASET {kind}")?;
    let nv = mesh.num_vertices();
    let nt = mesh.num_triangles();
    let ne = labels.edges.len();
    writeln!(out, "POINTS {nv} double")?;
    block(
        out,
        bin,
        (0..nv).map(|v| row(&mesh.point3(v).map(Coordinate))),
    )?;
    // Cell lists: the count of points, then the points.
    let edge_rows = || {
        labels
            .edges
            .iter()
            .map(|e| row(&[Int(2), Int(e[0] as i64), Int(e[1] as i64)]))
    };
    let tri_rows = || {
        mesh.triangles()
            .iter()
            .map(|t| row(&[Int(3), Int(t[0] as i64), Int(t[1] as i64), Int(t[2] as i64)]))
    };
    if layout.polydata {
        if ne > 0 {
            writeln!(out, "LINES {ne} {}", 3 * ne)?;
            block(out, bin, edge_rows())?;
        }
        writeln!(out, "POLYGONS {nt} {}", 4 * nt)?;
        block(out, bin, tri_rows())?;
    } else {
        writeln!(out, "CELLS {} {}", ne + nt, 3 * ne + 4 * nt)?;
        block(out, bin, edge_rows().chain(tri_rows()))?;
        writeln!(out, "CELL_TYPES {}", ne + nt)?;
        block(
            out,
            bin,
            (0..ne + nt).map(|c| row(&[Int(if c < ne { 3 } else { 5 })])),
        )?;
    }
    let cell_marked = !labels.triangle_markers.is_empty() || ne > 0;
    if cell_marked || cell_scalars.is_some() {
        writeln!(out, "CELL_DATA {}", ne + nt)?;
    }
    if cell_marked {
        writeln!(out, "SCALARS marker int 1\nLOOKUP_TABLE default")?;
        let tri = |t: usize| labels.triangle_markers.get(t).copied().unwrap_or(0);
        let m = |c: usize| {
            if c < ne {
                labels.edge_markers[c]
            } else {
                tri(c - ne)
            }
        };
        block(out, bin, (0..ne + nt).map(|c| row(&[Int(m(c) as i64)])))?;
    }
    if let Some((name, values)) = cell_scalars {
        writeln!(out, "SCALARS {name} double 1\nLOOKUP_TABLE default")?;
        let x = |c: usize| if c < ne { 0.0 } else { values[c - ne] };
        block(out, bin, (0..ne + nt).map(|c| row(&[Field(x(c))])))?;
    }
    if !labels.vertex_markers.is_empty() {
        writeln!(
            out,
            "POINT_DATA {nv}\nSCALARS marker int 1\nLOOKUP_TABLE default"
        )?;
        block(
            out,
            bin,
            labels.vertex_markers.iter().map(|&m| row(&[Int(m as i64)])),
        )?;
    }
    Ok(())
}

/// Writes `mesh` as a VTK XML unstructured grid (`.vtu`): ASCII arrays, or binary ones
/// base64-encoded inline (each with its UInt32 byte-count header, as VTK's "binary" format
/// has). Markers are `marker` Int32 arrays in CellData and PointData.
pub fn write_vtu(
    mesh: &TriMesh,
    labels: &Labels,
    binary: bool,
    out: &mut impl Write,
) -> std::io::Result<()> {
    let nv = mesh.num_vertices();
    let nt = mesh.num_triangles();
    let ne = labels.edges.len();
    let nc = ne + nt;
    let fmt = if binary { "binary" } else { "ascii" };
    writeln!(out, "<?xml version=\"1.0\"?>")?;
    writeln!(
        out,
        "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt32\">"
    )?;
    writeln!(
        out,
        "<UnstructuredGrid>\n<Piece NumberOfPoints=\"{nv}\" NumberOfCells=\"{nc}\">"
    )?;
    let array = |out: &mut dyn Write,
                 ty: &str,
                 name: &str,
                 comps: usize,
                 bytes: Vec<u8>,
                 text: String|
     -> std::io::Result<()> {
        writeln!(
            out,
            "<DataArray type=\"{ty}\" Name=\"{name}\" NumberOfComponents=\"{comps}\" format=\"{fmt}\">"
        )?;
        if binary {
            let mut block = (bytes.len() as u32).to_le_bytes().to_vec();
            block.extend_from_slice(&bytes);
            let mut enc = Vec::with_capacity(block.len() / 3 * 4 + 4);
            super::binary::base64_encode(&block, &mut enc);
            out.write_all(&enc)?;
            writeln!(out)?;
        } else {
            out.write_all(text.as_bytes())?;
        }
        writeln!(out, "</DataArray>")
    };
    let ints = |vals: &mut dyn Iterator<Item = i64>| -> (Vec<u8>, String) {
        let mut bytes = Vec::new();
        let mut text = String::new();
        for v in vals {
            if binary {
                bytes.extend_from_slice(&(v as i32).to_le_bytes());
            } else {
                text.push_str(&v.to_string());
                text.push('\n');
            }
        }
        (bytes, text)
    };
    writeln!(out, "<Points>")?;
    let mut pb = Vec::new();
    let mut pt = String::new();
    for v in 0..nv {
        let p = mesh.point3(v);
        if binary {
            for x in p {
                pb.extend_from_slice(&x.to_le_bytes());
            }
        } else {
            pt.push_str(&format!("{:?} {:?} {:?}\n", p[0], p[1], p[2]));
        }
    }
    array(out, "Float64", "Points", 3, pb, pt)?;
    writeln!(out, "</Points>\n<Cells>")?;
    let conn = labels
        .edges
        .iter()
        .flat_map(|e| e.to_vec())
        .chain(mesh.triangles().iter().flat_map(|t| t.to_vec()))
        .map(|v| v as i64);
    let (b, t) = ints(&mut conn.into_iter());
    array(out, "Int32", "connectivity", 1, b, t)?;
    let offsets = (0..nc).map(|c| {
        if c < ne {
            2 * (c as i64 + 1)
        } else {
            2 * ne as i64 + 3 * (c - ne) as i64 + 3
        }
    });
    let (b, t) = ints(&mut offsets.into_iter());
    array(out, "Int32", "offsets", 1, b, t)?;
    let types: Vec<u8> = (0..nc).map(|c| if c < ne { 3 } else { 5 }).collect();
    let text: String = types.iter().map(|t| format!("{t}\n")).collect();
    array(out, "UInt8", "types", 1, types, text)?;
    writeln!(out, "</Cells>")?;
    if !labels.triangle_markers.is_empty() || ne > 0 {
        writeln!(out, "<CellData Scalars=\"marker\">")?;
        let tri = |t: usize| labels.triangle_markers.get(t).copied().unwrap_or(0);
        let m = (0..nc).map(|c| if c < ne { labels.edge_markers[c] } else { tri(c - ne) } as i64);
        let (b, t) = ints(&mut m.into_iter());
        array(out, "Int32", "marker", 1, b, t)?;
        writeln!(out, "</CellData>")?;
    }
    if !labels.vertex_markers.is_empty() {
        writeln!(out, "<PointData Scalars=\"marker\">")?;
        let (b, t) = ints(&mut labels.vertex_markers.iter().map(|&m| m as i64));
        array(out, "Int32", "marker", 1, b, t)?;
        writeln!(out, "</PointData>")?;
    }
    writeln!(out, "</Piece>\n</UnstructuredGrid>\n</VTKFile>")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> (TriMesh, Labels) {
        let m = TriMesh::new(
            3,
            vec![0., 0., 0., 1., 0., 0., 1., 1., 0.5, 0., 1., 0.1],
            vec![[0, 1, 2], [0, 2, 3]],
        )
        .unwrap();
        let l = Labels {
            vertex_markers: vec![1, 2, 3, 4],
            triangle_markers: vec![5, 7],
            edges: vec![[0, 1]],
            edge_markers: vec![9],
        };
        (m, l)
    }

    #[test]
    fn all_layouts_round_trip() {
        let (m, l) = sample();
        for binary in [false, true] {
            for polydata in [false, true] {
                let mut b = Vec::new();
                write(
                    &m,
                    &l,
                    Layout { binary, polydata },
                    Some(("q", &[1.0, 2.0])),
                    &mut b,
                )
                .unwrap();
                let f = parse(&b).unwrap_or_else(|e| panic!("{binary} {polydata}: {e}"));
                assert_eq!(f.mesh, m);
                assert_eq!(f.labels, l);
            }
        }
    }

    #[test]
    fn version_5_offsets_strips_and_quads() {
        let s = b"# vtk DataFile Version 5.1\nx\nASCII\nDATASET UNSTRUCTURED_GRID\n\
POINTS 5 float\n0 0 0 1 0 0 1 1 0 0 1 0 2 2 2\n\
CELLS 4 8\nOFFSETS vtktypeint64\n0 4 7 8\nCONNECTIVITY vtktypeint64\n0 1 2 3 1 2 4 4\n\
CELL_TYPES 3\n9 6 1\nFIELD FieldData 1\nx 1 3 float\n1 2 3\n";
        // A quad (2 triangles), a strip of one triangle, a vertex cell skipped... and the
        // cell types count is checked against the cells: 3 cells here.
        let f = parse(s).unwrap();
        assert_eq!(f.mesh.num_triangles(), 3);
        assert_eq!(f.skipped_elements, 1);
    }

    #[test]
    fn bad_files_name_the_place() {
        let head = "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 3 double\n0 0 0 1 0 0 0 1 0\n";
        let e =
            parse(format!("{head}CELLS 1 4\n3 0 1 7\nCELL_TYPES 1\n5\n").as_bytes()).unwrap_err();
        assert!(e.message().contains("point 7"), "{e}");
        let e = parse(format!("{head}CELLS 1 4\n3 0 1\n").as_bytes()).unwrap_err();
        assert!(e.message().contains("ends before"), "{e}");
        let e = parse(format!("{head}CELLS 99999999 4\n").as_bytes()).unwrap_err();
        assert!(e.kind() == crate::ErrorKind::Parse, "{e}");
        assert!(
            parse(b"# vtk DataFile Version 3.0\nx\nASCII\nDATASET STRUCTURED_POINTS\n").is_err()
        );
    }
}
