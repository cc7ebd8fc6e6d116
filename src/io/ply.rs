//! PLY (Stanford polygon files), ASCII and binary of either byte order: vertex x, y, z of any
//! numeric type, `face` lists of any index type, `tristrips` with −1 restarts; every other
//! element and property is skipped.

use super::binary::{Reader, Scalar, check_room};
use super::faces::FaceSoup;
use super::text::{Lines, Stream, show, tokens};
use crate::error::{Error, Result};
use crate::mesh::{MAX_COUNT, TriMesh};
use std::io::Write;

/// How a PLY file stores its data.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Encoding {
    /// `format ascii 1.0`.
    Ascii,
    /// `format binary_little_endian 1.0`.
    BinaryLittleEndian,
    /// `format binary_big_endian 1.0`.
    BinaryBigEndian,
}

#[derive(Debug, Clone)]
enum Kind {
    Scalar(Scalar),
    List { count: Scalar, item: Scalar },
}

#[derive(Debug, Clone)]
struct Property {
    name: Vec<u8>,
    kind: Kind,
}

#[derive(Debug, Clone)]
struct Element {
    name: Vec<u8>,
    count: usize,
    properties: Vec<Property>,
    line: usize,
}

struct Header {
    encoding: Encoding,
    elements: Vec<Element>,
    /// Offset of the first data byte.
    data_start: usize,
    /// Line number of `end_header`.
    end_line: usize,
}

fn parse_header(bytes: &[u8]) -> Result<Header> {
    let mut lines = Lines::raw(bytes);
    match lines.next() {
        Some((_, l)) if l == b"ply" || l == b"ply\r" => {}
        _ => return Err(Error::parse("line 1: the file does not start with 'ply'")),
    }
    let mut encoding = None;
    let mut elements: Vec<Element> = Vec::new();
    loop {
        let Some((n, l)) = lines.next() else {
            return Err(Error::parse(format!(
                "line {}: the file ends before 'end_header'",
                lines.number()
            )));
        };
        let t: Vec<&[u8]> = tokens(l).collect();
        match t.first().copied() {
            None | Some(b"comment") | Some(b"obj_info") => {}
            Some(b"format") => {
                encoding = Some(match (t.get(1).copied(), t.get(2).copied()) {
                    (Some(b"ascii"), Some(b"1.0")) => Encoding::Ascii,
                    (Some(b"binary_little_endian"), Some(b"1.0")) => Encoding::BinaryLittleEndian,
                    (Some(b"binary_big_endian"), Some(b"1.0")) => Encoding::BinaryBigEndian,
                    _ => {
                        return Err(Error::parse(format!(
                            "line {n}: unknown format '{}'",
                            show(l)
                        )));
                    }
                })
            }
            Some(b"element") => {
                if t.len() != 3 {
                    return Err(Error::parse(format!(
                        "line {n}: expected 'element name count'"
                    )));
                }
                let count = super::text::parse_count(t[2], n, "element count")?;
                elements.push(Element {
                    name: t[1].to_vec(),
                    count,
                    properties: Vec::new(),
                    line: n,
                });
            }
            Some(b"property") => {
                let e = elements.last_mut().ok_or_else(|| {
                    Error::parse(format!("line {n}: a property before any element"))
                })?;
                let ty = |s: &[u8]| {
                    Scalar::from_name(s).ok_or_else(|| {
                        Error::parse(format!("line {n}: unknown property type '{}'", show(s)))
                    })
                };
                let (kind, name) = match t.as_slice() {
                    [_, b"list", c, i, name] => {
                        let count = ty(c)?;
                        if count.is_float() {
                            return Err(Error::parse(format!(
                                "line {n}: a list count of type '{}'",
                                show(c)
                            )));
                        }
                        (
                            Kind::List {
                                count,
                                item: ty(i)?,
                            },
                            name,
                        )
                    }
                    [_, s, name] => (Kind::Scalar(ty(s)?), name),
                    _ => {
                        return Err(Error::parse(format!(
                            "line {n}: expected 'property type name' or 'property list count_type item_type name'"
                        )));
                    }
                };
                e.properties.push(Property {
                    name: name.to_vec(),
                    kind,
                });
            }
            Some(b"end_header") => {
                let encoding =
                    encoding.ok_or_else(|| Error::parse(format!("line {n}: no 'format' line")))?;
                return Ok(Header {
                    encoding,
                    elements,
                    data_start: lines.consumed(bytes),
                    end_line: n,
                });
            }
            Some(w) => {
                return Err(Error::parse(format!(
                    "line {n}: unknown header keyword '{}'",
                    show(w)
                )));
            }
        }
    }
}

/// Where the values of a data record come from: whitespace tokens or binary words.
enum Source<'a> {
    Text(Stream<'a>),
    Binary(Reader<'a>),
}

impl Source<'_> {
    fn where_(&mut self) -> String {
        match self {
            Source::Text(s) => format!("line {}", s.line()),
            Source::Binary(r) => format!("byte {}", r.offset()),
        }
    }

    fn value(&mut self, t: Scalar, what: &str) -> Result<f64> {
        match self {
            Source::Text(s) => {
                let (line, tok) = s.token(what)?;
                if t.is_float() {
                    super::text::parse_f64(tok, line, what)
                } else {
                    super::text::parse_i64(tok, line, what).map(|v| v as f64)
                }
            }
            Source::Binary(r) => r.value(t, what),
        }
    }

    /// Bytes left: a bound on the values still to come.
    fn room(&self) -> usize {
        match self {
            Source::Text(s) => s.remaining(),
            Source::Binary(r) => r.remaining(),
        }
    }

    fn integer(&mut self, t: Scalar, what: &str) -> Result<i64> {
        match self {
            Source::Text(_) => {
                let at = self.where_();
                let v = self.value(t, what)?;
                if v.fract() != 0.0 {
                    return Err(Error::parse(format!("{at}: {what} {v} is not an integer")));
                }
                Ok(v as i64)
            }
            Source::Binary(r) => r.integer(t, what),
        }
    }

    fn coordinate(&mut self, t: Scalar, what: &str) -> Result<f64> {
        let at = self.where_();
        let v = self.value(t, what)?;
        if !v.is_finite() {
            return Err(Error::parse(format!("{at}: {what} is not finite")));
        }
        Ok(v)
    }

    /// A list's length, checked against what the file can still hold.
    fn list_len(&mut self, t: Scalar, what: &str) -> Result<usize> {
        let at = self.where_();
        let n = self.integer(t, what)?;
        if n < 0 || n as usize > self.room() {
            return Err(Error::parse(format!("{at}: {what} {n} is out of range")));
        }
        Ok(n as usize)
    }

    fn skip(&mut self, kind: &Kind) -> Result<()> {
        match kind {
            Kind::Scalar(s) => self.value(*s, "a skipped property").map(|_| ()),
            Kind::List { count, item } => {
                let n = self.list_len(*count, "a skipped list's length")?;
                if let Source::Binary(r) = self {
                    return r.skip(n * item.size(), "a skipped list");
                }
                for _ in 0..n {
                    self.value(*item, "a skipped list")?;
                }
                Ok(())
            }
        }
    }
}

/// Parses a PLY file. Faces with more than three vertices are split as
/// [`FaceSoup::into_mesh`] says; triangle strips become their triangles (alternate ones
/// reversed so all keep the strip's orientation), those naming a vertex twice dropped.
pub fn parse(bytes: &[u8]) -> Result<TriMesh> {
    let h = parse_header(bytes)?;
    let data = &bytes[h.data_start..];
    let mut src = match h.encoding {
        Encoding::Ascii => Source::Text(Stream::new_at(bytes, h.data_start, h.end_line + 1)),
        Encoding::BinaryLittleEndian => Source::Binary(Reader::new(data, h.data_start, false)),
        Encoding::BinaryBigEndian => Source::Binary(Reader::new(data, h.data_start, true)),
    };
    let room = src.room();
    let mut soup = FaceSoup::new(3);
    let mut have_vertices = false;
    for e in &h.elements {
        // Every record takes at least one token or byte (an element of only empty lists takes
        // one per list), so a count beyond that is a lie: refuse it before reserving.
        if e.count > room && !e.properties.is_empty() {
            return Err(Error::parse(format!(
                "line {}: element '{}' claims {} records; the file cannot hold them",
                e.line,
                show(&e.name),
                e.count
            )));
        }
        match e.name.as_slice() {
            b"vertex" => {
                if have_vertices {
                    return Err(Error::parse(format!(
                        "line {}: a second 'vertex' element",
                        e.line
                    )));
                }
                have_vertices = true;
                read_vertices(e, &mut src, &mut soup)?;
            }
            b"face" | b"tristrips" if !have_vertices => {
                return Err(Error::parse(format!(
                    "line {}: element '{}' comes before 'vertex'",
                    e.line,
                    show(&e.name)
                )));
            }
            b"face" => read_faces(e, &mut src, &mut soup)?,
            b"tristrips" => read_strips(e, &mut src, &mut soup)?,
            _ => {
                for _ in 0..e.count {
                    for p in &e.properties {
                        src.skip(&p.kind)?;
                    }
                }
            }
        }
    }
    soup.into_mesh()
}

fn read_vertices(e: &Element, src: &mut Source, soup: &mut FaceSoup) -> Result<()> {
    let axis = |name: &[u8]| e.properties.iter().position(|p| p.name == name);
    let (Some(ix), Some(iy)) = (axis(b"x"), axis(b"y")) else {
        return Err(Error::parse(format!(
            "line {}: the vertex element has no x and y properties",
            e.line
        )));
    };
    let iz = axis(b"z");
    for (i, p) in e.properties.iter().enumerate() {
        if matches!(p.kind, Kind::List { .. }) && [Some(ix), Some(iy), iz].contains(&Some(i)) {
            return Err(Error::parse(format!(
                "line {}: vertex coordinate '{}' is a list",
                e.line,
                show(&p.name)
            )));
        }
    }
    if e.count > MAX_COUNT {
        return Err(Error::limit(format!(
            "line {}: {} vertices exceed the limit",
            e.line, e.count
        )));
    }
    if let Source::Binary(r) = src {
        let min: usize = e
            .properties
            .iter()
            .map(|p| match p.kind {
                Kind::Scalar(s) => s.size(),
                Kind::List { count, .. } => count.size(),
            })
            .sum();
        check_room(e.count, min, r, "vertices")?;
    }
    soup.coords.reserve(3 * e.count);
    for v in 0..e.count {
        let mut p = [0.0; 3];
        for (i, prop) in e.properties.iter().enumerate() {
            let slot = if i == ix {
                0
            } else if i == iy {
                1
            } else if Some(i) == iz {
                2
            } else {
                src.skip(&prop.kind)?;
                continue;
            };
            let Kind::Scalar(s) = prop.kind else {
                unreachable!("checked above")
            };
            p[slot] = src.coordinate(s, &format!("vertex {v} coordinate"))?;
        }
        soup.coords.extend_from_slice(&p);
    }
    Ok(())
}

fn index_list(e: &Element) -> Result<usize> {
    e.properties
        .iter()
        .position(|p| {
            (p.name == b"vertex_indices" || p.name == b"vertex_index")
                && matches!(p.kind, Kind::List { .. })
        })
        .ok_or_else(|| {
            Error::parse(format!(
                "line {}: element '{}' has no 'vertex_indices' list",
                e.line,
                show(&e.name)
            ))
        })
}

/// Reads the records of element `e`, skipping every property but its index list, and hands
/// `record` each record's number, where it starts, and its indices, each checked to be a
/// vertex of `0..nv` (or −1 when `restarts` allows it).
fn index_records(
    e: &Element,
    src: &mut Source,
    nv: usize,
    what: &str,
    restarts: bool,
    mut record: impl FnMut(usize, &str, &[i64]) -> Result<()>,
) -> Result<()> {
    let li = index_list(e)?;
    let mut ids: Vec<i64> = Vec::new();
    for r in 0..e.count {
        let at = src.where_();
        ids.clear();
        for (i, p) in e.properties.iter().enumerate() {
            if i != li {
                src.skip(&p.kind)?;
                continue;
            }
            let Kind::List { count, item } = p.kind else {
                unreachable!("index_list returns a list")
            };
            let k = src.list_len(count, &format!("{what} {r}'s length"))?;
            for _ in 0..k {
                let here = src.where_();
                let v = src.integer(item, &format!("{what} {r} vertex index"))?;
                if !(restarts && v == -1) && (v < 0 || v as usize >= nv) {
                    let also = if restarts { ", or -1" } else { "" };
                    return Err(Error::parse(format!(
                        "{here}: {what} {r} vertex index {v} is out of range (0..{nv}{also})"
                    )));
                }
                ids.push(v);
            }
        }
        record(r, &at, &ids)?;
    }
    Ok(())
}

fn read_faces(e: &Element, src: &mut Source, soup: &mut FaceSoup) -> Result<()> {
    let nv = soup.num_vertices();
    index_records(e, src, nv, "face", false, |f, at, ids| {
        soup.indices.extend(ids.iter().map(|&v| v as u32));
        soup.end_face(0).map_err(|e| {
            let why = e.message().split_once(": ").map_or(e.message(), |s| s.1);
            Error::parse(format!("{at}: face {f}: {why}"))
        })
    })
}

fn read_strips(e: &Element, src: &mut Source, soup: &mut FaceSoup) -> Result<()> {
    let nv = soup.num_vertices();
    let mut strip: Vec<u32> = Vec::new();
    index_records(e, src, nv, "strip", true, |_, _, ids| {
        // −1 ends a strip; so does the end of the record.
        for piece in ids.split(|&v| v == -1) {
            strip.clear();
            strip.extend(piece.iter().map(|&v| v as u32));
            for t in super::faces::strip_triangles(&strip) {
                soup.push_triangle(t);
            }
        }
        Ok(())
    })
}

/// Writes `mesh` as PLY: `double` x y z (z = 0 for a 2D mesh) and `uchar int` face lists.
pub fn write(mesh: &TriMesh, encoding: Encoding, out: &mut impl Write) -> std::io::Result<()> {
    let format = match encoding {
        Encoding::Ascii => "ascii",
        Encoding::BinaryLittleEndian => "binary_little_endian",
        Encoding::BinaryBigEndian => "binary_big_endian",
    };
    write!(
        out,
        "ply\nformat {format} 1.0\ncomment written by umesh {}\nelement vertex {}\n\
property double x\nproperty double y\nproperty double z\nelement face {}\n\
property list uchar int vertex_indices\nend_header\n",
        env!("CARGO_PKG_VERSION"),
        mesh.num_vertices(),
        mesh.num_triangles()
    )?;
    let big = encoding == Encoding::BinaryBigEndian;
    let f64b = |x: f64| {
        if big {
            x.to_be_bytes()
        } else {
            x.to_le_bytes()
        }
    };
    let i32b = |x: u32| {
        if big {
            (x as i32).to_be_bytes()
        } else {
            (x as i32).to_le_bytes()
        }
    };
    match encoding {
        Encoding::Ascii => {
            for v in 0..mesh.num_vertices() {
                let [x, y, z] = mesh.point3(v);
                writeln!(out, "{x:?} {y:?} {z:?}")?;
            }
            for t in mesh.triangles() {
                writeln!(out, "3 {} {} {}", t[0], t[1], t[2])?;
            }
        }
        _ => {
            let mut buf = Vec::with_capacity(1 << 16);
            for v in 0..mesh.num_vertices() {
                for x in mesh.point3(v) {
                    buf.extend_from_slice(&f64b(x));
                }
                if buf.len() > 60000 {
                    out.write_all(&buf)?;
                    buf.clear();
                }
            }
            for t in mesh.triangles() {
                buf.push(3);
                for &v in t {
                    buf.extend_from_slice(&i32b(v));
                }
                if buf.len() > 60000 {
                    out.write_all(&buf)?;
                    buf.clear();
                }
            }
            out.write_all(&buf)?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ascii_with_extra_properties_elements_and_strips() {
        let s = b"ply\nformat ascii 1.0\ncomment c\nelement vertex 5\nproperty float x\n\
property uchar red\nproperty double y\nproperty list uchar float junk\nproperty int z\n\
element material 1\nproperty int id\n\
element face 1\nproperty int flags\nproperty list uchar uint vertex_indices\n\
element tristrips 1\nproperty list int int vertex_indices\nend_header\n\
0 9 0 2 7 7 0\n1 9 0 0 0\n1 9 1 0 0\n0 9 1 1 5 0\n2 9 2 0 3\n\
42\n\
0 4 0 1 2 3\n\
7 0 1 3 2 -1 2 2 4\n";
        let m = parse(s).unwrap();
        assert_eq!(m.num_vertices(), 5);
        assert_eq!(m.point(4), &[2.0, 2.0, 3.0]);
        // A quad (two triangles) and a strip 0 1 3 2 (two triangles); 2 2 4 is degenerate.
        assert_eq!(m.num_triangles(), 4);
        assert_eq!(&m.triangles()[2..], &[[0, 1, 3], [3, 1, 2]]);
    }

    #[test]
    fn binary_round_trips_in_both_byte_orders() {
        let m = TriMesh::new(
            3,
            vec![0.1, 0., 0., 1., 0., 0., 0., 1., 0., 0., 0., 1e300],
            vec![[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]],
        )
        .unwrap();
        for enc in [
            Encoding::Ascii,
            Encoding::BinaryLittleEndian,
            Encoding::BinaryBigEndian,
        ] {
            let mut b = Vec::new();
            write(&m, enc, &mut b).unwrap();
            assert_eq!(parse(&b).unwrap(), m, "{enc:?}");
        }
    }

    #[test]
    fn bad_files_name_the_place() {
        let head = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n\
property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
        let mut b = head.as_bytes().to_vec();
        for x in [0f32, 0., 0., 1., 0., 0., 0., 1., 0.] {
            b.extend_from_slice(&x.to_le_bytes());
        }
        b.push(3);
        for v in [0i32, 1, 7] {
            b.extend_from_slice(&v.to_le_bytes());
        }
        let e = parse(&b).unwrap_err();
        assert!(e.message().contains("out of range"), "{e}");
        assert!(e.message().starts_with("byte "), "{e}");
        let e = parse(b"ply\nformat ascii 1.0\nelement vertex 999999999\nproperty float x\nproperty float y\nend_header\n1 2\n").unwrap_err();
        assert!(e.message().contains("cannot hold"), "{e}");
        assert!(parse(b"ply\nformat ascii 2.0\nend_header\n").is_err());
        assert!(parse(b"plx\n").is_err());
    }
}
