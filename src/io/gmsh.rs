//! Gmsh MSH files, versions 2.2 and 4.1, ASCII and binary: nodes, 3-node triangles with their
//! physical tags (as triangle markers) and 2-node lines with theirs (as edge markers); every
//! other element type is skipped and counted, every other section skipped.

use super::binary::{Reader, check_room};
use super::labels::{Labels, MeshFile, check_element};
use super::text::{Stream, show};
use crate::error::{Error, Result};
use crate::mesh::{MAX_COUNT, TriMesh};
use std::collections::HashMap;
use std::io::Write;

/// Which MSH version to write.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Version {
    /// MSH 2.2, the legacy format most solvers read.
    V22,
    /// MSH 4.1, Gmsh's current format.
    V41,
}

/// Nodes per element for Gmsh's element types 1–31 (0 = unknown).
const NODES: [usize; 32] = [
    0, 2, 3, 4, 4, 8, 6, 5, 3, 6, 9, 10, 27, 18, 14, 1, 8, 20, 15, 13, 9, 10, 12, 15, 15, 21, 4, 5,
    6, 20, 35, 56,
];

fn nodes_of(ty: i64, at: &str) -> Result<usize> {
    match usize::try_from(ty).ok().and_then(|t| NODES.get(t)) {
        Some(&n) if n > 0 => Ok(n),
        _ => Err(Error::parse(format!("{at}: unknown element type {ty}"))),
    }
}

/// Node tags to vertex indices: a dense table when tags are compact, a hash map otherwise.
struct NodeIds {
    dense: Vec<u32>,
    sparse: HashMap<u64, u32>,
}

impl NodeIds {
    fn new() -> Self {
        NodeIds {
            dense: Vec::new(),
            sparse: HashMap::new(),
        }
    }

    fn insert(&mut self, tag: u64, index: u32, at: &dyn Fn() -> String) -> Result<()> {
        let fresh = if tag < (1 << 26) {
            let t = tag as usize;
            if self.dense.len() <= t {
                self.dense.resize(t + 1, u32::MAX);
            }
            std::mem::replace(&mut self.dense[t], index) == u32::MAX
        } else {
            self.sparse.insert(tag, index).is_none()
        };
        if !fresh {
            return Err(Error::parse(format!(
                "{}: node tag {tag} appears twice",
                at()
            )));
        }
        Ok(())
    }

    fn get(&self, tag: i64, at: &dyn Fn() -> String) -> Result<u32> {
        let found = if (0..1 << 26).contains(&tag) {
            self.dense
                .get(tag as usize)
                .copied()
                .filter(|&i| i != u32::MAX)
        } else {
            u64::try_from(tag)
                .ok()
                .and_then(|t| self.sparse.get(&t).copied())
        };
        found.ok_or_else(|| Error::parse(format!("{}: node tag {tag} is not defined", at())))
    }
}

/// What the reader collects.
struct Collected {
    coords: Vec<f64>,
    ids: NodeIds,
    tris: Vec<[u32; 3]>,
    labels: Labels,
    skipped: usize,
    /// (dimension, entity tag) → first physical tag, from MSH 4's $Entities.
    physical: HashMap<(i64, i64), i32>,
}

/// The MSH file header: version, binary or not, and the byte order of the binary parts.
struct Format {
    version: Version,
    binary: bool,
    big_endian: bool,
    size_t: usize,
}

/// Parses an MSH 2.2 or 4.1 file, ASCII or binary.
pub fn parse(bytes: &[u8]) -> Result<MeshFile> {
    let mut s = Stream::new(bytes, 1);
    let mut fmt: Option<Format> = None;
    let mut c = Collected {
        coords: Vec::new(),
        ids: NodeIds::new(),
        tris: Vec::new(),
        labels: Labels::default(),
        skipped: 0,
        physical: HashMap::new(),
    };
    let mut saw_nodes = false;
    while let Some((line, word)) = s.next_token() {
        let Some(name) = word.strip_prefix(b"$") else {
            return Err(Error::parse(format!(
                "line {line}: '{}' where a $Section is expected",
                show(word)
            )));
        };
        match (name, &fmt) {
            (b"MeshFormat", _) => {
                let (l, v) = s.token("the version")?;
                let version = match v {
                    b"2.2" | b"2.1" | b"2" | b"2.0" => Version::V22,
                    b"4.1" => Version::V41,
                    _ => {
                        return Err(Error::parse(format!(
                            "line {l}: MSH version {} is not read (2.2 and 4.1 are)",
                            show(v)
                        )));
                    }
                };
                let binary = match s.i64("the file type")? {
                    0 => false,
                    1 => true,
                    t => return Err(Error::parse(format!("line {l}: file type {t}"))),
                };
                let size_t = s.count("the data size")?;
                if size_t != 4 && size_t != 8 {
                    return Err(Error::parse(format!("line {l}: data size {size_t}")));
                }
                let mut big_endian = false;
                if binary {
                    s.rest_of_line();
                    let at = s.pos();
                    let one = bytes.get(at..at + 4).ok_or_else(|| {
                        Error::parse(format!("byte {at}: the file ends in the byte-order word"))
                    })?;
                    big_endian = match one {
                        [1, 0, 0, 0] => false,
                        [0, 0, 0, 1] => true,
                        _ => {
                            return Err(Error::parse(format!(
                                "byte {at}: the byte-order word is not 1"
                            )));
                        }
                    };
                    s = Stream::new_at(bytes, at + 4, s.line());
                }
                fmt = Some(Format {
                    version,
                    binary,
                    big_endian,
                    size_t,
                });
            }
            (_, None) => {
                return Err(Error::parse(format!(
                    "line {line}: ${} before $MeshFormat",
                    show(name)
                )));
            }
            (b"Entities", Some(f)) if f.version == Version::V41 => {
                s = entities(bytes, s, f, &mut c)?;
            }
            (b"Nodes", Some(f)) => {
                s = if f.version == Version::V22 {
                    nodes22(bytes, s, f, &mut c)?
                } else {
                    nodes41(bytes, s, f, &mut c)?
                };
                saw_nodes = true;
            }
            (b"Elements", Some(_)) if !saw_nodes => {
                return Err(Error::parse(format!(
                    "line {line}: $Elements before $Nodes"
                )));
            }
            (b"Elements", Some(f)) => {
                s = if f.version == Version::V22 {
                    elements22(bytes, s, f, &mut c)?
                } else {
                    elements41(bytes, s, f, &mut c)?
                };
            }
            (_, Some(_)) => {
                // A section we do not read: skip to its end marker, binary content and all.
                let end = [b"$End".as_slice(), name].concat();
                let from = s.pos();
                let Some(k) = find(&bytes[from..], &end) else {
                    return Err(Error::parse(format!(
                        "line {line}: ${} has no {}",
                        show(name),
                        show(&end)
                    )));
                };
                let lines = bytes[from..from + k]
                    .iter()
                    .filter(|&&b| b == b'\n')
                    .count();
                s = Stream::new_at(bytes, from + k + end.len(), line + lines);
                continue;
            }
        }
        let end = [b"$End".as_slice(), name].concat();
        let (l, w) = s.token(&show(&end))?;
        if w != end.as_slice() {
            return Err(Error::parse(format!(
                "line {l}: '{}' where {} is expected",
                show(w),
                show(&end)
            )));
        }
    }
    if fmt.is_none() {
        return Err(Error::parse("the file has no $MeshFormat section"));
    }
    let Collected {
        coords,
        tris,
        labels,
        skipped,
        ..
    } = c;
    let mesh = TriMesh::new(3, coords, tris).map_err(|e| Error::parse(e.message()))?;
    Ok(MeshFile {
        mesh,
        labels,
        skipped_elements: skipped,
    })
}

fn find(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).position(|w| w == needle)
}

fn reader<'a>(bytes: &'a [u8], s: &Stream, f: &Format) -> Reader<'a> {
    let mut at = s.pos();
    // Binary data starts after the newline that ends the section's header line.
    if bytes.get(at) == Some(&b'\r') {
        at += 1;
    }
    if bytes.get(at) == Some(&b'\n') {
        at += 1;
    }
    Reader::new(&bytes[at..], at, f.big_endian)
}

fn size_t(r: &mut Reader, f: &Format, what: &str) -> Result<usize> {
    let at = r.offset();
    let v = if f.size_t == 8 {
        r.integer(super::binary::Scalar::U64, what)?
    } else {
        r.integer(super::binary::Scalar::U32, what)?
    };
    usize::try_from(v).map_err(|_| Error::parse(format!("byte {at}: {what} {v} is out of range")))
}

fn push_node(c: &mut Collected, tag: i64, p: [f64; 3], at: &dyn Fn() -> String) -> Result<()> {
    if c.coords.len() / 3 >= MAX_COUNT {
        return Err(Error::limit(format!("{}: too many nodes", at())));
    }
    let tag = u64::try_from(tag)
        .map_err(|_| Error::parse(format!("{}: node tag {tag} is negative", at())))?;
    c.ids.insert(tag, (c.coords.len() / 3) as u32, at)?;
    for (k, x) in p.iter().enumerate() {
        if !x.is_finite() {
            return Err(Error::parse(format!(
                "{}: node {tag} coordinate {k} is not finite",
                at()
            )));
        }
    }
    c.coords.extend_from_slice(&p);
    Ok(())
}

fn element(
    c: &mut Collected,
    ty: i64,
    physical: i32,
    nodes: &[i64],
    at: &dyn Fn() -> String,
) -> Result<()> {
    match ty {
        2 => {
            let mut t = [0u32; 3];
            for k in 0..3 {
                t[k] = c.ids.get(nodes[k], at)?;
            }
            check_element(t, c.coords.len() / 3, at)?;
            if c.tris.len() >= MAX_COUNT {
                return Err(Error::limit(format!("{}: too many triangles", at())));
            }
            c.tris.push(t);
            c.labels.triangle_markers.push(physical);
        }
        1 => {
            let (a, b) = (c.ids.get(nodes[0], at)?, c.ids.get(nodes[1], at)?);
            if a == b {
                return Err(Error::parse(format!(
                    "{}: a line from a node to itself",
                    at()
                )));
            }
            c.labels.edges.push([a, b]);
            c.labels.edge_markers.push(physical);
        }
        _ => c.skipped += 1,
    }
    Ok(())
}

fn nodes22<'a>(
    bytes: &'a [u8],
    mut s: Stream<'a>,
    f: &Format,
    c: &mut Collected,
) -> Result<Stream<'a>> {
    let n = s.count("the node count")?;
    if f.binary {
        let mut r = reader(bytes, &s, f);
        check_room(n, 4 + 24, &r, "nodes")?;
        c.coords.reserve(3 * n);
        for _ in 0..n {
            let at = r.offset();
            let tag = r.i32("a node tag")? as i64;
            let p = [
                r.f64("a node coordinate")?,
                r.f64("a node coordinate")?,
                r.f64("a node coordinate")?,
            ];
            push_node(c, tag, p, &|| format!("byte {at}"))?;
        }
        return Ok(Stream::new_at(bytes, r.offset(), s.line()));
    }
    let at = s.line();
    s.check_room(n, at, "nodes")?;
    c.coords.reserve(3 * n);
    for _ in 0..n {
        let l = s.line();
        let tag = s.i64("a node tag")?;
        let p = [s.f64("x")?, s.f64("y")?, s.f64("z")?];
        push_node(c, tag, p, &|| format!("line {l}"))?;
    }
    Ok(s)
}

fn elements22<'a>(
    bytes: &'a [u8],
    mut s: Stream<'a>,
    f: &Format,
    c: &mut Collected,
) -> Result<Stream<'a>> {
    let n = s.count("the element count")?;
    if f.binary {
        let mut r = reader(bytes, &s, f);
        let mut done = 0;
        while done < n {
            let at = r.offset();
            let ty = r.i32("an element block header")? as i64;
            let count = r.i32("an element block header")?;
            let ntags = r.i32("an element block header")?;
            let here = || format!("byte {at}");
            let k = nodes_of(ty, &here())?;
            if count < 0 || ntags < 0 || done + count as usize > n {
                return Err(Error::parse(format!(
                    "byte {at}: element block of {count} elements with {ntags} tags"
                )));
            }
            let rec = 1 + ntags as usize + k;
            check_room(count as usize, 4 * rec, &r, "elements")?;
            let mut vals = vec![0i64; rec];
            for _ in 0..count {
                let at = r.offset();
                for v in vals.iter_mut() {
                    *v = r.i32("an element")? as i64;
                }
                let physical = if ntags > 0 { vals[1] as i32 } else { 0 };
                element(c, ty, physical, &vals[1 + ntags as usize..], &|| {
                    format!("byte {at}")
                })?;
            }
            done += count as usize;
        }
        return Ok(Stream::new_at(bytes, r.offset(), s.line()));
    }
    let at = s.line();
    s.check_room(n, at, "elements")?;
    let mut nodes = Vec::new();
    for _ in 0..n {
        let l = s.line();
        s.i64("an element tag")?;
        let ty = s.i64("an element type")?;
        let ntags = s.count("a tag count")?;
        let mut physical = 0;
        for k in 0..ntags {
            let t = s.i64("a tag")?;
            if k == 0 {
                physical = i32::try_from(t).map_err(|_| {
                    Error::parse(format!("line {l}: physical tag {t} is out of range"))
                })?;
            }
        }
        let here = || format!("line {l}");
        let k = nodes_of(ty, &here())?;
        nodes.clear();
        for _ in 0..k {
            nodes.push(s.i64("a node tag")?);
        }
        element(c, ty, physical, &nodes, &here)?;
    }
    Ok(s)
}

fn entities<'a>(
    bytes: &'a [u8],
    mut s: Stream<'a>,
    f: &Format,
    c: &mut Collected,
) -> Result<Stream<'a>> {
    if f.binary {
        let mut r = reader(bytes, &s, f);
        let mut counts = [0usize; 4];
        for n in counts.iter_mut() {
            *n = size_t(&mut r, f, "an entity count")?;
        }
        for (dim, &n) in counts.iter().enumerate() {
            check_room(n, 4, &r, "entities")?;
            for _ in 0..n {
                let tag = r.i32("an entity tag")? as i64;
                r.skip(if dim == 0 { 24 } else { 48 }, "an entity box")?;
                let np = size_t(&mut r, f, "a physical tag count")?;
                check_room(np, 4, &r, "physical tags")?;
                for k in 0..np {
                    let p = r.i32("a physical tag")?;
                    if k == 0 {
                        c.physical.insert((dim as i64, tag), p);
                    }
                }
                if dim > 0 {
                    let nb = size_t(&mut r, f, "a bounding entity count")?;
                    check_room(nb, 4, &r, "bounding entities")?;
                    r.skip(4 * nb, "bounding entities")?;
                }
            }
        }
        return Ok(Stream::new_at(bytes, r.offset(), s.line()));
    }
    let mut counts = [0usize; 4];
    for n in counts.iter_mut() {
        *n = s.count("an entity count")?;
    }
    for (dim, &n) in counts.iter().enumerate() {
        for _ in 0..n {
            let tag = s.i64("an entity tag")?;
            for _ in 0..if dim == 0 { 3 } else { 6 } {
                s.f64("an entity box")?;
            }
            let np = s.count("a physical tag count")?;
            for k in 0..np {
                let (l, t) = s.token("a physical tag")?;
                let p = super::text::parse_i64(t, l, "physical tag")?;
                if k == 0 {
                    let p = i32::try_from(p).map_err(|_| {
                        Error::parse(format!("line {l}: physical tag {p} is out of range"))
                    })?;
                    c.physical.insert((dim as i64, tag), p);
                }
            }
            if dim > 0 {
                let nb = s.count("a bounding entity count")?;
                for _ in 0..nb {
                    s.i64("a bounding entity")?;
                }
            }
        }
    }
    Ok(s)
}

fn nodes41<'a>(
    bytes: &'a [u8],
    mut s: Stream<'a>,
    f: &Format,
    c: &mut Collected,
) -> Result<Stream<'a>> {
    if f.binary {
        let mut r = reader(bytes, &s, f);
        let blocks = size_t(&mut r, f, "the node block count")?;
        let total = size_t(&mut r, f, "the node count")?;
        size_t(&mut r, f, "the smallest node tag")?;
        size_t(&mut r, f, "the largest node tag")?;
        check_room(total, f.size_t + 24, &r, "nodes")?;
        c.coords.reserve(3 * total);
        for _ in 0..blocks {
            r.i32("a node block's entity dimension")?;
            r.i32("a node block's entity tag")?;
            let at = r.offset();
            let parametric = r.i32("a node block's parametric flag")?;
            let n = size_t(&mut r, f, "a node block's count")?;
            if parametric != 0 {
                return Err(Error::parse(format!(
                    "byte {at}: parametric nodes are not read"
                )));
            }
            check_room(n, f.size_t + 24, &r, "nodes")?;
            let mut tags = Vec::with_capacity(n);
            for _ in 0..n {
                tags.push(size_t(&mut r, f, "a node tag")? as i64);
            }
            for tag in tags {
                let at = r.offset();
                let p = [
                    r.f64("a node coordinate")?,
                    r.f64("a node coordinate")?,
                    r.f64("a node coordinate")?,
                ];
                push_node(c, tag, p, &|| format!("byte {at}"))?;
            }
        }
        return Ok(Stream::new_at(bytes, r.offset(), s.line()));
    }
    let blocks = s.count("the node block count")?;
    let total = s.count("the node count")?;
    s.i64("the smallest node tag")?;
    s.i64("the largest node tag")?;
    let at = s.line();
    s.check_room(total, at, "nodes")?;
    c.coords.reserve(3 * total);
    for _ in 0..blocks {
        s.i64("a node block's entity dimension")?;
        s.i64("a node block's entity tag")?;
        let l = s.line();
        let parametric = s.i64("a node block's parametric flag")?;
        let n = s.count("a node block's count")?;
        if parametric != 0 {
            return Err(Error::parse(format!(
                "line {l}: parametric nodes are not read"
            )));
        }
        s.check_room(n, l, "nodes")?;
        let mut tags = Vec::with_capacity(n);
        for _ in 0..n {
            tags.push(s.i64("a node tag")?);
        }
        for tag in tags {
            let l = s.line();
            let p = [s.f64("x")?, s.f64("y")?, s.f64("z")?];
            push_node(c, tag, p, &|| format!("line {l}"))?;
        }
    }
    Ok(s)
}

fn elements41<'a>(
    bytes: &'a [u8],
    mut s: Stream<'a>,
    f: &Format,
    c: &mut Collected,
) -> Result<Stream<'a>> {
    let mut nodes = Vec::new();
    if f.binary {
        let mut r = reader(bytes, &s, f);
        let blocks = size_t(&mut r, f, "the element block count")?;
        for _ in 0..4 - 1 {
            size_t(&mut r, f, "the element counts")?;
        }
        for _ in 0..blocks {
            let at = r.offset();
            let dim = r.i32("an element block's entity dimension")? as i64;
            let tag = r.i32("an element block's entity tag")? as i64;
            let ty = r.i32("an element block's type")? as i64;
            let n = size_t(&mut r, f, "an element block's count")?;
            let k = nodes_of(ty, &format!("byte {at}"))?;
            check_room(n, f.size_t * (k + 1), &r, "elements")?;
            let physical = c.physical.get(&(dim, tag)).copied().unwrap_or(0);
            for _ in 0..n {
                let at = r.offset();
                size_t(&mut r, f, "an element tag")?;
                nodes.clear();
                for _ in 0..k {
                    nodes.push(size_t(&mut r, f, "an element node")? as i64);
                }
                element(c, ty, physical, &nodes, &|| format!("byte {at}"))?;
            }
        }
        return Ok(Stream::new_at(bytes, r.offset(), s.line()));
    }
    let blocks = s.count("the element block count")?;
    for _ in 0..3 {
        s.i64("the element counts")?;
    }
    for _ in 0..blocks {
        let l = s.line();
        let dim = s.i64("an element block's entity dimension")?;
        let tag = s.i64("an element block's entity tag")?;
        let ty = s.i64("an element block's type")?;
        let n = s.count("an element block's count")?;
        let k = nodes_of(ty, &format!("line {l}"))?;
        s.check_room(n, l, "elements")?;
        let physical = c.physical.get(&(dim, tag)).copied().unwrap_or(0);
        for _ in 0..n {
            let l = s.line();
            s.i64("an element tag")?;
            nodes.clear();
            for _ in 0..k {
                nodes.push(s.i64("an element node")?);
            }
            element(c, ty, physical, &nodes, &|| format!("line {l}"))?;
        }
    }
    Ok(s)
}

/// Writes `mesh` as MSH `version`, ASCII or binary. Triangle markers become physical tags
/// (one surface entity per distinct marker in 4.1), marked edges 2-node lines with theirs;
/// node tags are vertex index + 1.
pub fn write(
    mesh: &TriMesh,
    labels: &Labels,
    version: Version,
    binary: bool,
    out: &mut impl Write,
) -> std::io::Result<()> {
    let v = if version == Version::V22 {
        "2.2"
    } else {
        "4.1"
    };
    writeln!(out, "$MeshFormat\n{v} {} 8", binary as u8)?;
    if binary {
        out.write_all(&1i32.to_le_bytes())?;
        writeln!(out)?;
    }
    writeln!(out, "$EndMeshFormat")?;
    let nv = mesh.num_vertices();
    let tri_marker = |t: usize| labels.triangle_markers.get(t).copied().unwrap_or(0);
    let mut buf: Vec<u8> = Vec::new();
    let flush = |buf: &mut Vec<u8>, out: &mut dyn Write| -> std::io::Result<()> {
        out.write_all(buf)?;
        buf.clear();
        Ok(())
    };
    match version {
        Version::V22 => {
            writeln!(out, "$Nodes\n{nv}")?;
            for v in 0..nv {
                let p = mesh.point3(v);
                if binary {
                    buf.extend_from_slice(&(v as i32 + 1).to_le_bytes());
                    for x in p {
                        buf.extend_from_slice(&x.to_le_bytes());
                    }
                } else {
                    writeln!(buf, "{} {:?} {:?} {:?}", v + 1, p[0], p[1], p[2])?;
                }
                if buf.len() > 1 << 16 {
                    flush(&mut buf, out)?;
                }
            }
            flush(&mut buf, out)?;
            if binary {
                writeln!(out)?;
            }
            let ne = labels.edges.len();
            writeln!(out, "$EndNodes\n$Elements\n{}", ne + mesh.num_triangles())?;
            let mut id = 1i32;
            if binary {
                for (ty, n) in [(1i32, ne), (2, mesh.num_triangles())] {
                    if n == 0 {
                        continue;
                    }
                    for x in [ty, n as i32, 2] {
                        buf.extend_from_slice(&x.to_le_bytes());
                    }
                    for k in 0..n {
                        let (m, vs): (i32, Vec<u32>) = if ty == 1 {
                            (labels.edge_markers[k], labels.edges[k].to_vec())
                        } else {
                            (tri_marker(k), mesh.triangles()[k].to_vec())
                        };
                        for x in [id, m, m] {
                            buf.extend_from_slice(&x.to_le_bytes());
                        }
                        for v in vs {
                            buf.extend_from_slice(&(v as i32 + 1).to_le_bytes());
                        }
                        id += 1;
                        if buf.len() > 1 << 16 {
                            flush(&mut buf, out)?;
                        }
                    }
                }
                flush(&mut buf, out)?;
                writeln!(out)?;
            } else {
                for (e, m) in labels.edges.iter().zip(&labels.edge_markers) {
                    writeln!(out, "{id} 1 2 {m} {m} {} {}", e[0] + 1, e[1] + 1)?;
                    id += 1;
                }
                for (k, t) in mesh.triangles().iter().enumerate() {
                    let m = tri_marker(k);
                    writeln!(
                        buf,
                        "{id} 2 2 {m} {m} {} {} {}",
                        t[0] + 1,
                        t[1] + 1,
                        t[2] + 1
                    )?;
                    id += 1;
                    if buf.len() > 1 << 16 {
                        flush(&mut buf, out)?;
                    }
                }
                flush(&mut buf, out)?;
            }
            writeln!(out, "$EndElements")?;
        }
        Version::V41 => write41(mesh, labels, binary, out)?,
    }
    Ok(())
}

fn write41(
    mesh: &TriMesh,
    labels: &Labels,
    binary: bool,
    out: &mut impl Write,
) -> std::io::Result<()> {
    // One entity per distinct marker: surfaces for triangles, curves for edges.
    let distinct = |m: &[i32]| {
        let mut d: Vec<i32> = m.to_vec();
        d.sort_unstable();
        d.dedup();
        d
    };
    let tri_markers = if labels.triangle_markers.is_empty() {
        vec![0; mesh.num_triangles()]
    } else {
        labels.triangle_markers.clone()
    };
    let mut surfaces = distinct(&tri_markers);
    if surfaces.is_empty() {
        surfaces.push(0);
    }
    let curves = distinct(&labels.edge_markers);
    let entity = |list: &[i32], m: i32| list.binary_search(&m).unwrap() as i64 + 1;
    let mut b: Vec<u8> = Vec::new();
    let sz = |b: &mut Vec<u8>, x: usize| b.extend_from_slice(&(x as u64).to_le_bytes());
    let int = |b: &mut Vec<u8>, x: i64| b.extend_from_slice(&(x as i32).to_le_bytes());
    let dbl = |b: &mut Vec<u8>, x: f64| b.extend_from_slice(&x.to_le_bytes());
    // Entities: bounding boxes are not needed by readers of the mesh; zeros keep them valid.
    writeln!(out, "$Entities")?;
    if binary {
        for n in [0, curves.len(), surfaces.len(), 0] {
            sz(&mut b, n);
        }
        for (k, &m) in curves.iter().enumerate() {
            int(&mut b, k as i64 + 1);
            for _ in 0..6 {
                dbl(&mut b, 0.0);
            }
            sz(&mut b, (m != 0) as usize);
            if m != 0 {
                int(&mut b, m as i64);
            }
            sz(&mut b, 0);
        }
        for (k, &m) in surfaces.iter().enumerate() {
            int(&mut b, k as i64 + 1);
            for _ in 0..6 {
                dbl(&mut b, 0.0);
            }
            sz(&mut b, (m != 0) as usize);
            if m != 0 {
                int(&mut b, m as i64);
            }
            sz(&mut b, 0);
        }
        out.write_all(&b)?;
        b.clear();
        writeln!(out)?;
    } else {
        writeln!(out, "0 {} {} 0", curves.len(), surfaces.len())?;
        for list in [&curves, &surfaces] {
            for (k, &m) in list.iter().enumerate() {
                if m != 0 {
                    writeln!(out, "{} 0 0 0 0 0 0 1 {m} 0", k + 1)?;
                } else {
                    writeln!(out, "{} 0 0 0 0 0 0 0 0", k + 1)?;
                }
            }
        }
    }
    writeln!(out, "$EndEntities")?;
    let nv = mesh.num_vertices();
    writeln!(out, "$Nodes")?;
    let blocks = (nv > 0) as usize;
    if binary {
        for x in [blocks, nv, 1.min(nv), nv] {
            sz(&mut b, x);
        }
        if nv > 0 {
            int(&mut b, 2);
            int(&mut b, 1);
            int(&mut b, 0);
            sz(&mut b, nv);
            for v in 0..nv {
                sz(&mut b, v + 1);
            }
            for v in 0..nv {
                for x in mesh.point3(v) {
                    dbl(&mut b, x);
                }
                if b.len() > 1 << 16 {
                    out.write_all(&b)?;
                    b.clear();
                }
            }
        }
        out.write_all(&b)?;
        b.clear();
        writeln!(out)?;
    } else {
        writeln!(out, "{blocks} {nv} {} {nv}", 1.min(nv))?;
        if nv > 0 {
            writeln!(out, "2 1 0 {nv}")?;
            for v in 0..nv {
                writeln!(b, "{}", v + 1)?;
            }
            for v in 0..nv {
                let p = mesh.point3(v);
                writeln!(b, "{:?} {:?} {:?}", p[0], p[1], p[2])?;
                if b.len() > 1 << 16 {
                    out.write_all(&b)?;
                    b.clear();
                }
            }
            out.write_all(&b)?;
            b.clear();
        }
    }
    writeln!(out, "$EndNodes")?;
    // Element blocks: one per run of equal markers, lines first, so the order is kept.
    let mut blocks: Vec<(i64, i64, i64, Vec<Vec<u32>>)> = Vec::new();
    let mut add = |dim: i64, tag: i64, ty: i64, e: Vec<u32>| match blocks.last_mut() {
        Some(b) if b.0 == dim && b.1 == tag => b.3.push(e),
        _ => blocks.push((dim, tag, ty, vec![e])),
    };
    for (e, &m) in labels.edges.iter().zip(&labels.edge_markers) {
        add(1, entity(&curves, m), 1, e.to_vec());
    }
    for (t, &m) in mesh.triangles().iter().zip(&tri_markers) {
        add(2, entity(&surfaces, m), 2, t.to_vec());
    }
    let ne: usize = blocks.iter().map(|b| b.3.len()).sum();
    writeln!(out, "$Elements")?;
    let mut id = 1usize;
    if binary {
        for x in [blocks.len(), ne, 1.min(ne), ne] {
            sz(&mut b, x);
        }
        for (dim, tag, ty, els) in &blocks {
            int(&mut b, *dim);
            int(&mut b, *tag);
            int(&mut b, *ty);
            sz(&mut b, els.len());
            for e in els {
                sz(&mut b, id);
                id += 1;
                for &v in e {
                    sz(&mut b, v as usize + 1);
                }
                if b.len() > 1 << 16 {
                    out.write_all(&b)?;
                    b.clear();
                }
            }
        }
        out.write_all(&b)?;
        b.clear();
        writeln!(out)?;
    } else {
        writeln!(out, "{} {ne} {} {ne}", blocks.len(), 1.min(ne))?;
        for (dim, tag, ty, els) in &blocks {
            writeln!(b, "{dim} {tag} {ty} {}", els.len())?;
            for e in els {
                write!(b, "{id}")?;
                id += 1;
                for &v in e {
                    write!(b, " {}", v + 1)?;
                }
                writeln!(b)?;
                if b.len() > 1 << 16 {
                    out.write_all(&b)?;
                    b.clear();
                }
            }
        }
        out.write_all(&b)?;
    }
    writeln!(out, "$EndElements")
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
            triangle_markers: vec![5, 7],
            edges: vec![[0, 1], [1, 2]],
            edge_markers: vec![3, 0],
            ..Labels::default()
        };
        (m, l)
    }

    #[test]
    fn all_four_variants_round_trip() {
        let (m, l) = sample();
        for version in [Version::V22, Version::V41] {
            for binary in [false, true] {
                let mut b = Vec::new();
                write(&m, &l, version, binary, &mut b).unwrap();
                let f = parse(&b).unwrap_or_else(|e| panic!("{version:?} {binary}: {e}"));
                assert_eq!(f.mesh, m, "{version:?} {binary}");
                assert_eq!(f.labels, l, "{version:?} {binary}");
            }
        }
    }

    #[test]
    fn other_elements_are_skipped_and_counted() {
        let s = b"$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n2 9 \"x\"\n$EndPhysicalNames\n\
$Nodes\n4\n10 0 0 0\n20 1 0 0\n30 1 1 0\n40 0 1 0\n$EndNodes\n$Elements\n3\n\
1 15 2 0 1 10\n2 3 2 9 1 10 20 30 40\n3 2 2 9 1 10 20 30\n$EndElements\n$NodeData\nwhatever\n$EndNodeData\n";
        let f = parse(s).unwrap();
        assert_eq!(f.mesh.triangles(), &[[0, 1, 2]]);
        assert_eq!((f.skipped_elements, f.labels.triangle_markers[0]), (2, 9));
    }

    #[test]
    fn bad_files_name_the_place() {
        let head = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n";
        let e = parse(format!("{head}$Elements\n1\n1 2 0 1 2 9\n$EndElements\n").as_bytes())
            .unwrap_err();
        assert!(
            e.message().starts_with("line 12:") && e.message().contains("9"),
            "{e}"
        );
        let e = parse(format!("{head}$Elements\n1\n1 2 0 1 2\n").as_bytes()).unwrap_err();
        assert!(e.message().contains("ends before"), "{e}");
        let e = parse(format!("{head}$Elements\n1\n1 99 0 1 2\n$EndElements\n").as_bytes())
            .unwrap_err();
        assert!(e.message().contains("unknown element type 99"), "{e}");
        assert!(parse(b"$MeshFormat\n3.0 0 8\n$EndMeshFormat\n").is_err());
        assert!(parse(b"$Nodes\n0\n$EndNodes\n").is_err());
        let e = parse(b"$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n999999999\n1 0 0 0\n")
            .unwrap_err();
        assert!(e.message().contains("cannot fit"), "{e}");
    }
}
