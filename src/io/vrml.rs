//! VRML (1.0 and 2.0) and Open Inventor ASCII files, read: every `IndexedFaceSet` with its
//! coordinates (a VRML 2.0 `coord` field, with `DEF`/`USE`, or the Inventor/VRML 1.0 current
//! `Coordinate3`). Transform nodes are not applied: coordinates are taken as written.

use super::faces::FaceSoup;
use super::labels::MeshFile;
use super::text::show;
use crate::error::{Error, Result};
use crate::mesh::MAX_COUNT;
use std::collections::HashMap;

/// Tokens of a VRML/Inventor file: words, numbers, and the brackets `{ } [ ]` on their own;
/// commas are white space and `#` starts a comment.
struct Tokens<'a> {
    bytes: &'a [u8],
    pos: usize,
    line: usize,
}

impl<'a> Tokens<'a> {
    fn next(&mut self) -> Option<(usize, &'a [u8])> {
        loop {
            let &b = self.bytes.get(self.pos)?;
            if b == b'#' {
                while self.bytes.get(self.pos).is_some_and(|&c| c != b'\n') {
                    self.pos += 1;
                }
            } else if b.is_ascii_whitespace() || b == b',' {
                if b == b'\n' {
                    self.line += 1;
                }
                self.pos += 1;
            } else {
                break;
            }
        }
        let start = self.pos;
        let special = |c: u8| matches!(c, b'{' | b'}' | b'[' | b']');
        if special(self.bytes[start]) {
            self.pos += 1;
        } else if self.bytes[start] == b'"' {
            // A string: skip to its closing quote.
            self.pos += 1;
            while let Some(&c) = self.bytes.get(self.pos) {
                self.pos += 1;
                if c == b'\n' {
                    self.line += 1;
                }
                if c == b'"' {
                    break;
                }
            }
        } else {
            while let Some(&c) = self.bytes.get(self.pos) {
                if c.is_ascii_whitespace() || c == b',' || c == b'#' || special(c) {
                    break;
                }
                self.pos += 1;
            }
        }
        Some((self.line, &self.bytes[start..self.pos]))
    }

    /// Whether the next token is `what`, without reading it.
    fn peek_is(&self, what: &[u8]) -> bool {
        let mut ahead = Tokens {
            bytes: self.bytes,
            pos: self.pos,
            line: self.line,
        };
        ahead.next().is_some_and(|(_, n)| n == what)
    }

    fn expect(&mut self, what: &[u8]) -> Result<()> {
        match self.next() {
            Some((_, t)) if t == what => Ok(()),
            Some((l, t)) => Err(Error::parse(format!(
                "line {l}: '{}' where '{}' is expected",
                show(t),
                show(what)
            ))),
            None => Err(Error::parse(format!(
                "line {}: the file ends where '{}' is expected",
                self.line,
                show(what)
            ))),
        }
    }

    /// Skips a balanced `{ … }` or `[ … ]` whose opening bracket was just read.
    fn skip_block(&mut self, open: u8) -> Result<()> {
        let mut depth = vec![open];
        let start = self.line;
        while let Some(&o) = depth.last() {
            let Some((l, t)) = self.next() else {
                return Err(Error::parse(format!(
                    "line {start}: the file ends inside this block"
                )));
            };
            match t {
                b"{" | b"[" => depth.push(t[0]),
                b"}" | b"]" => {
                    let want = if o == b'{' { b'}' } else { b']' };
                    if t[0] != want {
                        return Err(Error::parse(format!(
                            "line {l}: '{}' closes a '{}'",
                            show(t),
                            o as char
                        )));
                    }
                    depth.pop();
                }
                _ => {}
            }
        }
        Ok(())
    }

    /// Numbers up to the closing `]` of a list whose `[` comes next (a single value without
    /// brackets is a list of one, as VRML allows).
    fn list(&mut self, what: &str) -> Result<Vec<(usize, &'a [u8])>> {
        let Some((l, t)) = self.next() else {
            return Err(Error::parse(format!(
                "line {}: the file ends before the {what}",
                self.line
            )));
        };
        if t != b"[" {
            return Ok(vec![(l, t)]);
        }
        let mut v = Vec::new();
        loop {
            match self.next() {
                Some((_, b"]")) => return Ok(v),
                Some((l, t)) if t == b"[" || t == b"{" || t == b"}" => {
                    return Err(Error::parse(format!(
                        "line {l}: '{}' inside the {what}",
                        show(t)
                    )));
                }
                Some(x) => v.push(x),
                None => {
                    return Err(Error::parse(format!(
                        "line {l}: the {what} list is not closed"
                    )));
                }
            }
        }
    }
}

struct State {
    soup: FaceSoup,
    /// Base vertex and count of each DEF'd coordinate node.
    defs: HashMap<Vec<u8>, (usize, usize)>,
    /// (base, count) of the current Coordinate3 (Inventor / VRML 1.0).
    current: Option<(usize, usize)>,
    skipped: usize,
    faces: usize,
}

/// Reads a coordinate node's body after its `{`: the `point` list, appended to the soup.
fn coordinates(t: &mut Tokens, st: &mut State) -> Result<(usize, usize)> {
    let base = st.soup.num_vertices();
    let mut count = 0;
    loop {
        let Some((l, w)) = t.next() else {
            return Err(Error::parse(format!(
                "line {}: the file ends inside a coordinate node",
                t.line
            )));
        };
        match w {
            b"}" => return Ok((base, count)),
            b"point" => {
                let vals = t.list("point")?;
                if vals.len() % 3 != 0 {
                    return Err(Error::parse(format!(
                        "line {l}: {} coordinates, not a multiple of 3",
                        vals.len()
                    )));
                }
                if base + vals.len() / 3 > MAX_COUNT {
                    return Err(Error::limit(format!("line {l}: too many vertices")));
                }
                for p in vals.chunks_exact(3) {
                    let mut q = [0.0; 3];
                    for k in 0..3 {
                        q[k] = super::text::parse_f64(p[k].1, p[k].0, "coordinate")?;
                    }
                    st.soup.coords.extend_from_slice(&q);
                }
                count += vals.len() / 3;
            }
            b"{" | b"[" => t.skip_block(w[0])?,
            _ => {}
        }
    }
}

/// A node after its name: `{ … }`, with coordinate nodes recorded.
fn node(t: &mut Tokens, st: &mut State, name: &[u8], def: Option<Vec<u8>>) -> Result<()> {
    t.expect(b"{")?;
    match name {
        b"Coordinate3" | b"Coordinate" => {
            let c = coordinates(t, st)?;
            if let Some(d) = def {
                st.defs.insert(d, c);
            }
            if name == b"Coordinate3" {
                st.current = Some(c);
            }
            Ok(())
        }
        b"IndexedFaceSet" => face_set(t, st),
        _ => body(t, st, false),
    }
}

/// The fields and children of a node, up to its closing `}`; or, at the top level (`top`),
/// the whole file, which is a node body without braces.
fn body(t: &mut Tokens, st: &mut State, top: bool) -> Result<()> {
    let mut def: Option<Vec<u8>> = None;
    loop {
        let Some((l, w)) = t.next() else {
            if top {
                return Ok(());
            }
            return Err(Error::parse(format!(
                "line {}: the file ends inside a node",
                t.line
            )));
        };
        match w {
            b"}" if top => {
                return Err(Error::parse(format!("line {l}: '}}' closes nothing")));
            }
            b"}" => return Ok(()),
            // Lists of child nodes are walked into; lists of numbers hold no node names.
            b"[" | b"]" => {}
            b"{" => t.skip_block(b'{')?,
            b"DEF" => {
                def = t.next().map(|(_, n)| n.to_vec());
                continue;
            }
            b"USE" => {
                t.next();
            }
            _ if w[0].is_ascii_uppercase() && t.peek_is(b"{") => {
                node(t, st, w, def.take())?;
            }
            _ => {}
        }
        def = None;
    }
}

fn face_set(t: &mut Tokens, st: &mut State) -> Result<()> {
    let mut indices: Option<Vec<(usize, &[u8])>> = None;
    let mut coords: Option<(usize, usize)> = None;
    let start = t.line;
    loop {
        let Some((l, w)) = t.next() else {
            return Err(Error::parse(format!(
                "line {start}: the file ends inside this IndexedFaceSet"
            )));
        };
        match w {
            b"}" => break,
            b"coordIndex" => indices = Some(t.list("coordIndex")?),
            b"coord" => {
                let Some((l2, n)) = t.next() else {
                    return Err(Error::parse(format!("line {l}: 'coord' without a value")));
                };
                match n {
                    b"USE" => {
                        let (l3, name) = t.next().ok_or_else(|| {
                            Error::parse(format!("line {l2}: 'USE' without a name"))
                        })?;
                        coords = Some(*st.defs.get(name).ok_or_else(|| {
                            Error::parse(format!(
                                "line {l3}: '{}' is not a DEF'd Coordinate",
                                show(name)
                            ))
                        })?);
                    }
                    b"DEF" => {
                        let (_, name) = t.next().ok_or_else(|| {
                            Error::parse(format!("line {l2}: 'DEF' without a name"))
                        })?;
                        let name = name.to_vec();
                        t.expect(b"Coordinate")?;
                        t.expect(b"{")?;
                        let c = coordinates(t, st)?;
                        st.defs.insert(name, c);
                        coords = Some(c);
                    }
                    b"Coordinate" => {
                        t.expect(b"{")?;
                        coords = Some(coordinates(t, st)?);
                    }
                    b"NULL" => {}
                    _ => {
                        return Err(Error::parse(format!(
                            "line {l2}: '{}' where a Coordinate node is expected",
                            show(n)
                        )));
                    }
                }
            }
            b"{" | b"[" => t.skip_block(w[0])?,
            _ => {}
        }
    }
    let Some(indices) = indices else {
        return Ok(());
    };
    let (base, count) = coords.or(st.current).ok_or_else(|| {
        Error::parse(format!(
            "line {start}: an IndexedFaceSet with no coordinates to index"
        ))
    })?;
    let mut face_start = st.soup.indices.len();
    let mut close = |st: &mut State, line: usize| -> Result<()> {
        if st.soup.indices.len() > face_start {
            st.faces += 1;
            if st.soup.end_face(line).is_err() {
                st.soup.indices.truncate(face_start);
                st.skipped += 1;
            }
        }
        face_start = st.soup.indices.len();
        Ok(())
    };
    let mut last = start;
    for (l, tok) in indices {
        last = l;
        let i = super::text::parse_i64(tok, l, "coordIndex")?;
        if i == -1 {
            close(st, l)?;
        } else if i < 0 || i as usize >= count {
            return Err(Error::parse(format!(
                "line {l}: coordIndex {i} is out of range (0..{count}, or -1)"
            )));
        } else {
            st.soup.indices.push((base + i as usize) as u32);
        }
    }
    close(st, last)
}

/// Parses a VRML or Open Inventor file into a mesh of its indexed face sets; faces with fewer
/// than three distinct vertices are dropped and counted as skipped.
pub fn parse(bytes: &[u8]) -> Result<MeshFile> {
    let header = bytes.split(|&b| b == b'\n').next().unwrap_or(b"");
    if !(header.starts_with(b"#VRML V2.0")
        || header.starts_with(b"#VRML V1.0")
        || header.starts_with(b"#Inventor"))
    {
        return Err(Error::parse(
            "line 1: not '#VRML V2.0', '#VRML V1.0' or '#Inventor' (binary Inventor is not read)",
        ));
    }
    if header.starts_with(b"#Inventor") && header.windows(6).any(|w| w == b"binary") {
        return Err(Error::parse("line 1: binary Inventor files are not read"));
    }
    let mut t = Tokens {
        bytes,
        pos: 0,
        line: 1,
    };
    let mut st = State {
        soup: FaceSoup::new(3),
        defs: HashMap::new(),
        current: None,
        skipped: 0,
        faces: 0,
    };
    body(&mut t, &mut st, true)?;
    let skipped = st.skipped;
    let mesh = st.soup.into_mesh()?;
    Ok(MeshFile {
        mesh,
        labels: Default::default(),
        skipped_elements: skipped,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vrml2_with_def_use_and_other_fields() {
        let s = b"#VRML V2.0 utf8\n# a comment\nTransform { children [\n\
Shape { appearance Appearance { material Material { diffuseColor 1 0 0 } }\n\
geometry IndexedFaceSet { coordIndex [ 0, 1, 2, -1, 0, 2, 3, -1 ]\n\
texCoord TextureCoordinate { point [ 0 0, 1 0 ] }\n\
coord DEF C Coordinate { point [ 0 0 0, 1 0 0, 1 1 0, 0 1 0 ] } } }\n\
Shape { geometry IndexedFaceSet { coord USE C coordIndex [ 0 1 3 0 -1 1 1 2 ] } }\n\
] }\n";
        let f = parse(s).unwrap();
        assert_eq!(f.mesh.num_vertices(), 4);
        assert_eq!(f.mesh.triangles(), &[[0, 1, 2], [0, 2, 3], [0, 1, 3]]);
        assert_eq!(f.skipped_elements, 1);
    }

    #[test]
    fn inventor_uses_the_current_coordinates() {
        let s = b"#Inventor V2.1 ascii\nSeparator {\n Coordinate3 { point [ 0 0 0, 1 0 0, 0 1 0, 0 0 1 ] }\n\
 IndexedFaceSet { coordIndex [ 0, 2, 1, -1, 0, 1, 3, -1, 1, 2, 3, -1, 0, 3, 2, -1 ] }\n}\n";
        let f = parse(s).unwrap();
        assert_eq!(f.mesh.num_triangles(), 4);
        assert_eq!(crate::mesh::topology(&f.mesh).genus, Some(0));
    }

    #[test]
    fn bad_files_name_the_line() {
        let e = parse(b"#VRML V2.0 utf8\nShape { geometry IndexedFaceSet {\ncoord Coordinate { point [ 0 0 0 ] }\ncoordIndex [ 0 5 0 ] } }\n").unwrap_err();
        assert!(e.message().starts_with("line 4:"), "{e}");
        let e = parse(b"#VRML V2.0 utf8\nShape { geometry IndexedFaceSet {\n").unwrap_err();
        assert!(e.message().contains("ends inside"), "{e}");
        assert!(parse(b"#VRML V2.0 utf8\n} ").is_err());
        assert!(parse(b"solid").is_err());
    }
}
