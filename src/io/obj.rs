//! Wavefront OBJ: `v` and `f` (with `v/vt/vn` forms and negative indices) read; everything
//! else that the format defines is recognised and skipped.

use super::faces::FaceSoup;
use super::text::{Lines, parse_f64, parse_i64, show, tokens};
use crate::error::{Error, Result};
use crate::mesh::TriMesh;
use std::io::Write;
use std::path::Path;

/// Statements of the OBJ format that carry nothing a triangle mesh keeps.
const SKIPPED: &[&[u8]] = &[
    b"vt",
    b"vn",
    b"vp",
    b"l",
    b"p",
    b"g",
    b"o",
    b"s",
    b"mg",
    b"usemtl",
    b"mtllib",
    b"usemap",
    b"maplib",
    b"cstype",
    b"deg",
    b"bmat",
    b"step",
    b"curv",
    b"curv2",
    b"surf",
    b"parm",
    b"trim",
    b"hole",
    b"scrv",
    b"sp",
    b"end",
    b"con",
    b"bevel",
    b"c_interp",
    b"d_interp",
    b"lod",
    b"shadow_obj",
    b"trace_obj",
    b"ctech",
    b"stech",
    b"call",
    b"csh",
];

/// Resolves an OBJ index (1-based, or negative counting back from the last one defined).
fn resolve(token: &[u8], count: usize, line: usize, what: &str) -> Result<u32> {
    let i = parse_i64(token, line, what)?;
    let r = if i > 0 { i - 1 } else { count as i64 + i };
    if i == 0 || r < 0 || r >= count as i64 {
        return Err(Error::parse(format!(
            "line {line}: {what} {i} is out of range ({count} defined so far)"
        )));
    }
    Ok(r as u32)
}

/// Parses an OBJ file held in `bytes`. The mesh is 2D when every vertex has two coordinates,
/// else 3D (a two-coordinate vertex then gets z = 0). Faces with more than three vertices are
/// split as [`FaceSoup::into_mesh`] says. A line ending in `\` continues on the next.
pub fn parse(bytes: &[u8]) -> Result<TriMesh> {
    let mut r = Reader::new();
    r.lines(bytes, 0)?;
    r.finish()
}

/// [`parse`] of the file at `path`, read a few megabytes at a time so that the file is never
/// held whole beside the mesh. Errors: `Io` when it cannot be read, else those of `parse`.
pub fn read(path: &Path) -> Result<TriMesh> {
    read_in_pieces(path, super::text::LINE_CHUNK)
}

fn read_in_pieces(path: &Path, piece: usize) -> Result<TriMesh> {
    let mut r = Reader::new();
    let mut line = 0;
    super::text::for_each_line_chunk(path, piece, |chunk| {
        line = r.lines(chunk, line)?;
        Ok(())
    })?;
    r.finish()
}

/// What an OBJ parse has gathered so far; lines come in whole (a continued line whole too).
struct Reader {
    soup: FaceSoup,
    all_2d: bool,
    num_vt: usize,
    num_vn: usize,
    joined: Vec<u8>,
}

impl Reader {
    fn new() -> Self {
        Reader {
            soup: FaceSoup::new(3),
            all_2d: true,
            num_vt: 0,
            num_vn: 0,
            joined: Vec::new(),
        }
    }

    /// Parses the lines of `bytes`, numbered on from `line`; returns the last line's number.
    fn lines(&mut self, bytes: &[u8], line: usize) -> Result<usize> {
        // Taken out for the loop, so that a joined line can be handed to `statement`.
        let mut joined = std::mem::take(&mut self.joined);
        let mut lines = Lines::new(bytes).numbered_after(line);
        while let Some((number, mut line)) = lines.next() {
            if line.last() == Some(&b'\\') {
                joined.clear();
                joined.extend_from_slice(&line[..line.len() - 1]);
                for (_, more) in lines.by_ref() {
                    joined.push(b' ');
                    if more.last() == Some(&b'\\') {
                        joined.extend_from_slice(&more[..more.len() - 1]);
                    } else {
                        joined.extend_from_slice(more);
                        break;
                    }
                }
                line = &joined;
            }
            self.statement(number, line)?;
        }
        self.joined = joined;
        Ok(lines.number())
    }

    /// One whole (joined) line, `number` for messages.
    fn statement(&mut self, number: usize, line: &[u8]) -> Result<()> {
        let mut tok = tokens(line);
        let Some(key) = tok.next() else {
            return Ok(());
        };
        match key {
            b"v" => self.vertex(number, tok),
            b"f" | b"fo" => self.face(number, tok),
            b"vt" => {
                self.num_vt += 1;
                Ok(())
            }
            b"vn" => {
                self.num_vn += 1;
                Ok(())
            }
            k if SKIPPED.contains(&k) => Ok(()),
            k => Err(Error::parse(format!(
                "line {number}: unknown statement '{}'",
                show(k)
            ))),
        }
    }

    fn vertex<'a>(&mut self, number: usize, mut tok: impl Iterator<Item = &'a [u8]>) -> Result<()> {
        let mut p = [0.0; 3];
        let mut n = 0;
        for t in tok.by_ref().take(3) {
            p[n] = parse_f64(t, number, "coordinate")?;
            n += 1;
        }
        if n < 2 {
            return Err(Error::parse(format!(
                "line {number}: a vertex needs 3 coordinates, found {n}"
            )));
        }
        // A weight or a colour may follow; they are checked, then dropped.
        let extra = tok.try_fold(0usize, |k, t| {
            parse_f64(t, number, "vertex value").map(|_| k + 1)
        })?;
        if n == 3 || extra > 0 {
            self.all_2d = false;
        }
        self.soup.push_vertex(&p, number)
    }

    fn face<'a>(&mut self, number: usize, tok: impl Iterator<Item = &'a [u8]>) -> Result<()> {
        let nv = self.soup.num_vertices();
        let mut count = 0;
        for t in tok {
            let mut parts = t.split(|&b| b == b'/');
            let v = parts.next().unwrap_or_default();
            self.soup
                .indices
                .push(resolve(v, nv, number, "vertex index")?);
            if let Some(vt) = parts.next().filter(|p| !p.is_empty()) {
                resolve(vt, self.num_vt, number, "texture index")?;
            }
            if let Some(vn) = parts.next().filter(|p| !p.is_empty()) {
                resolve(vn, self.num_vn, number, "normal index")?;
            }
            if parts.next().is_some() {
                return Err(Error::parse(format!(
                    "line {number}: malformed face corner '{}'",
                    show(t)
                )));
            }
            count += 1;
        }
        if count < 3 {
            return Err(Error::parse(format!(
                "line {number}: a face needs at least 3 vertices, found {count}"
            )));
        }
        self.soup.end_face(number)
    }

    fn finish(mut self) -> Result<TriMesh> {
        let soup = &mut self.soup;
        if self.all_2d && soup.num_vertices() > 0 {
            soup.coords = soup
                .coords
                .chunks_exact(3)
                .flat_map(|p| [p[0], p[1]])
                .collect();
            soup.dim = 2;
        }
        self.soup.into_mesh()
    }
}

/// Writes `mesh` as OBJ: `v x y z` lines (z = 0 for a 2D mesh, for other readers' sake) with
/// the shortest decimal form that reads back to the same double, then `f` lines, 1-based.
pub fn write(mesh: &TriMesh, out: &mut impl Write) -> std::io::Result<()> {
    writeln!(out, "# written by umesh {}", env!("CARGO_PKG_VERSION"))?;
    for v in 0..mesh.num_vertices() {
        let [x, y, z] = mesh.point3(v);
        writeln!(out, "v {x} {y} {z}")?;
    }
    for t in mesh.triangles() {
        writeln!(out, "f {} {} {}", t[0] + 1, t[1] + 1, t[2] + 1)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_corner_forms_negative_indices_and_crlf() {
        let m =
            parse(b"v 0 0 0\r\nv 1 0 0\r\nvt 0 0\r\nvn 0 0 1\r\nv 0 1 0\r\nf 1/1/1 2//1 -1/1\r\n")
                .unwrap();
        assert_eq!(
            (m.dim(), m.num_vertices(), m.triangles()),
            (3, 3, &[[0, 1, 2]][..])
        );
    }

    #[test]
    fn two_coordinate_vertices_make_a_2d_mesh() {
        let m = parse(b"v 0 0\nv 1 0\nv 1 1\nv 0 1\nf 1 2 3 4\n").unwrap();
        assert_eq!((m.dim(), m.num_triangles()), (2, 2));
    }

    #[test]
    fn continuation_lines() {
        let m = parse(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 \\\n 2 3\n").unwrap();
        assert_eq!(m.num_triangles(), 1);
    }

    #[test]
    fn errors_name_the_line() {
        for (text, line, what) in [
            (&b"v 0 0 0\nv 1 0\nv 1 x 0\n"[..], 3, "not a number"),
            (b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", 4, "out of range"),
            (b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", 4, "at least 3"),
            (b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n", 4, "out of range"),
            (
                b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/2 2 3\n",
                4,
                "texture index",
            ),
            (b"v 0 0 0\nbogus 1\n", 2, "unknown statement"),
            (b"v 0 0\nv 1\n", 2, "needs 3"),
            (b"v 0 0 inf\n", 1, "not finite"),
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
    fn round_trips_exactly() {
        let m = TriMesh::new(
            3,
            vec![0.1, 1e-300, -3.5, 1.0 / 3.0, 2.0, 7e20, 5.0, 6.0, 7.0],
            vec![[0, 1, 2]],
        )
        .unwrap();
        let mut buf = Vec::new();
        write(&m, &mut buf).unwrap();
        assert_eq!(parse(&buf).unwrap(), m);
    }

    /// Reading the file a few bytes at a time gives what parsing it whole gives, continued
    /// lines, comments, CRLF and a missing last newline included, and errors name the same
    /// line.
    #[test]
    fn reading_in_pieces_equals_parsing_whole() {
        let dir = std::env::temp_dir().join(format!("umesh-obj-pieces-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let good: &[u8] = b"# a comment \\\nv 0 0 0\r\nv 1 0 0 # x\nv 0 1 0\nv 1 1 \\#c\n 0\n\
            f 1 \\\r\n 2 \\\n 3\nvt 0 0\nf 2 4 3/1";
        let bad: &[u8] = b"v 0 0 0\nv 1 0 0\nv 0 1 \\\n0\nf 1 \\\n 2 \\\n 5\n";
        let whole = parse(good).unwrap();
        let whole_err = parse(bad).unwrap_err();
        assert_eq!(whole.num_triangles(), 2);
        let (pg, pb) = (dir.join("good.obj"), dir.join("bad.obj"));
        std::fs::write(&pg, good).unwrap();
        std::fs::write(&pb, bad).unwrap();
        for piece in [1, 2, 3, 5, 8, 13, 1000] {
            let m = read_in_pieces(&pg, piece).unwrap();
            assert_eq!(
                (m.coords(), m.triangles()),
                (whole.coords(), whole.triangles()),
                "piece {piece}"
            );
            let e = read_in_pieces(&pb, piece).unwrap_err();
            assert_eq!(e.message(), whole_err.message(), "piece {piece}");
        }
        assert!(whole_err.message().starts_with("line 5:"), "{whole_err}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
