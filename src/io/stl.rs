//! STL, ASCII and binary: triangle soups, welded on read (exactly equal positions merged).

use super::text::{Lines, parse_f64, show, tokens};
use crate::error::{Error, Result};
use crate::mesh::{MAX_COUNT, SoupWelder, TriMesh};
use std::io::Write;

/// True when `bytes` are a binary STL: the size is exactly 84 + 50 · (the count at byte 80).
/// That test, not the first word, decides: many binary files begin with "solid" too.
pub fn is_binary(bytes: &[u8]) -> bool {
    if bytes.len() < 84 {
        return false;
    }
    let n = u32::from_le_bytes(bytes[80..84].try_into().unwrap()) as u64;
    84 + 50 * n == bytes.len() as u64
}

/// Parses an STL file into a welded mesh: the soup's vertices at equal positions become one
/// vertex, triangles that collapse or repeat are dropped (as [`weld`](crate::mesh::weld()) does, but while
/// reading, so the soup is never stored).
pub fn parse(bytes: &[u8]) -> Result<TriMesh> {
    if is_binary(bytes) {
        let n = facet_count(bytes)?;
        let mut w = SoupWelder::with_capacity(n);
        read_facets(&bytes[84..], n, &mut w)?;
        return Ok(w.finish().0);
    }
    let mut w = SoupWelder::with_capacity(0);
    parse_ascii(bytes, &mut w)?;
    Ok(w.finish().0)
}

/// Reads and welds a binary STL file by streaming its facets (the file is not held in memory),
/// or parses an ASCII one.
pub fn read(path: &std::path::Path) -> Result<TriMesh> {
    use std::io::Read;
    let io = |e| super::read_error(path, e);
    let mut file = std::fs::File::open(path).map_err(io)?;
    let len = file.metadata().map_err(io)?.len();
    let mut head = [0u8; 84];
    let binary = len >= 84 && {
        file.read_exact(&mut head).map_err(io)?;
        let n = u32::from_le_bytes(head[80..84].try_into().unwrap()) as u64;
        84 + 50 * n == len
    };
    if !binary {
        return parse(&super::read_bytes(path)?);
    }
    let n = facet_count(&head)?;
    let mut w = SoupWelder::with_capacity(n);
    let mut reader = std::io::BufReader::with_capacity(1 << 20, file);
    let mut chunk = vec![0u8; 50 * 4096];
    let mut done = 0;
    while done < n {
        let k = (n - done).min(4096);
        reader.read_exact(&mut chunk[..50 * k]).map_err(io)?;
        read_facets(&chunk[..50 * k], k, &mut w).map_err(|e| {
            // Offsets in the chunk are offsets from the facet `done`.
            let at = e
                .message()
                .strip_prefix("byte ")
                .and_then(|r| r.split(':').next())
                .and_then(|b| b.parse::<usize>().ok())
                .map_or(0, |b| b + 50 * done);
            Error::parse(format!(
                "byte {at}: {}",
                e.message().split_once(": ").map_or(e.message(), |x| x.1)
            ))
        })?;
        done += k;
    }
    Ok(w.finish().0)
}

fn facet_count(bytes: &[u8]) -> Result<usize> {
    let n = u32::from_le_bytes(bytes[80..84].try_into().unwrap()) as usize;
    if 3 * n > MAX_COUNT {
        return Err(Error::limit(format!(
            "byte 80: {n} facets exceed the limit of {} triangles",
            MAX_COUNT / 3
        )));
    }
    Ok(n)
}

/// Welds `n` binary facet records (50 bytes each) into `w`; offsets in messages count from 84.
fn read_facets(records: &[u8], n: usize, w: &mut SoupWelder) -> Result<()> {
    for (f, rec) in records.chunks_exact(50).take(n).enumerate() {
        let mut c = [[0.0f64; 3]; 3];
        for k in 0..9 {
            let at = 12 + 4 * k;
            let x = f32::from_le_bytes(rec[at..at + 4].try_into().unwrap());
            if !x.is_finite() {
                return Err(Error::parse(format!(
                    "byte {}: facet {f} vertex {} coordinate {} is not finite",
                    84 + 50 * f + at,
                    k / 3,
                    k % 3
                )));
            }
            c[k / 3][k % 3] = x as f64;
        }
        w.push(c);
    }
    Ok(())
}

/// Welds the facets of ASCII STL text into `welder`.
fn parse_ascii(bytes: &[u8], welder: &mut SoupWelder) -> Result<()> {
    let mut lines = Lines::raw(bytes).filter(|(_, l)| tokens(l).next().is_some());
    let expect = |line: Option<(usize, &[u8])>, words: &[&[u8]], last: usize| -> Result<usize> {
        let Some((n, l)) = line else {
            return Err(Error::parse(format!(
                "line {last}: the file ends where '{}' is expected",
                words.iter().map(|w| show(w)).collect::<Vec<_>>().join(" ")
            )));
        };
        let mut t = tokens(l);
        for w in words {
            match t.next() {
                Some(x) if x.eq_ignore_ascii_case(w) => {}
                x => {
                    return Err(Error::parse(format!(
                        "line {n}: '{}' where '{}' is expected",
                        show(x.unwrap_or(b"")),
                        show(w)
                    )));
                }
            }
        }
        Ok(n)
    };
    let (first, head) = lines
        .next()
        .ok_or_else(|| Error::parse("the file is empty: no 'solid' line"))?;
    if !tokens(head)
        .next()
        .is_some_and(|w| w.eq_ignore_ascii_case(b"solid"))
    {
        return Err(Error::parse(format!(
            "line {first}: '{}' is neither 'solid' nor a binary STL header (a binary file's size must be 84 + 50 × its facet count)",
            show(tokens(head).next().unwrap_or(b""))
        )));
    }
    let mut facets = 0usize;
    let mut last = first;
    loop {
        let Some((n, l)) = lines.next() else {
            return Err(Error::parse(format!(
                "line {last}: the file ends without 'endsolid'"
            )));
        };
        last = n;
        let mut t = tokens(l);
        let w = t.next().unwrap_or(b"");
        if w.eq_ignore_ascii_case(b"endsolid") {
            break;
        }
        if !w.eq_ignore_ascii_case(b"facet") {
            return Err(Error::parse(format!(
                "line {n}: '{}' where 'facet' or 'endsolid' is expected",
                show(w)
            )));
        }
        last = expect(lines.next(), &[b"outer", b"loop"], last)?;
        let mut corners = [[0.0; 3]; 3];
        for corner in &mut corners {
            let Some((m, l)) = lines.next() else {
                return Err(Error::parse(format!(
                    "line {last}: the file ends inside a facet"
                )));
            };
            last = m;
            let t: Vec<&[u8]> = tokens(l).collect();
            if t.len() != 4 || !t[0].eq_ignore_ascii_case(b"vertex") {
                return Err(Error::parse(format!(
                    "line {m}: expected 'vertex x y z', found '{}'",
                    show(l)
                )));
            }
            for (k, name) in ["x", "y", "z"].iter().enumerate() {
                corner[k] = parse_f64(t[k + 1], m, name)?;
            }
        }
        facets += 1;
        if 3 * facets > MAX_COUNT {
            return Err(Error::limit(format!("line {last}: too many vertices")));
        }
        welder.push(corners);
        last = expect(lines.next(), &[b"endloop"], last)?;
        last = expect(lines.next(), &[b"endfacet"], last)?;
    }
    Ok(())
}

fn facet_normal(mesh: &TriMesh, t: &[u32; 3]) -> [f32; 3] {
    let n = crate::geom::vec3::triangle_normal(
        mesh.point3(t[0] as usize),
        mesh.point3(t[1] as usize),
        mesh.point3(t[2] as usize),
    );
    let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    if len > 0.0 {
        [
            (n[0] / len) as f32,
            (n[1] / len) as f32,
            (n[2] / len) as f32,
        ]
    } else {
        [0.0; 3]
    }
}

/// Writes binary STL (coordinates rounded to single precision, as the format stores them).
pub fn write_binary(mesh: &TriMesh, out: &mut impl Write) -> std::io::Result<()> {
    let mut header = [b' '; 80];
    let label = format!("binary STL written by umesh {}", env!("CARGO_PKG_VERSION"));
    header[..label.len()].copy_from_slice(label.as_bytes());
    out.write_all(&header)?;
    out.write_all(&(mesh.num_triangles() as u32).to_le_bytes())?;
    let mut rec = [0u8; 50];
    for t in mesh.triangles() {
        let n = facet_normal(mesh, t);
        let mut k = 0;
        for x in n {
            rec[k..k + 4].copy_from_slice(&x.to_le_bytes());
            k += 4;
        }
        for &v in t {
            for x in mesh.point3(v as usize) {
                rec[k..k + 4].copy_from_slice(&(x as f32).to_le_bytes());
                k += 4;
            }
        }
        out.write_all(&rec)?;
    }
    Ok(())
}

/// Writes ASCII STL with coordinates in the shortest form that reads back to the same double.
pub fn write_ascii(mesh: &TriMesh, out: &mut impl Write) -> std::io::Result<()> {
    writeln!(out, "solid umesh")?;
    for t in mesh.triangles() {
        let n = facet_normal(mesh, t);
        writeln!(out, "facet normal {} {} {}", n[0], n[1], n[2])?;
        writeln!(out, " outer loop")?;
        for &v in t {
            let [x, y, z] = mesh.point3(v as usize);
            writeln!(out, "  vertex {x:?} {y:?} {z:?}")?;
        }
        writeln!(out, " endloop")?;
        writeln!(out, "endfacet")?;
    }
    writeln!(out, "endsolid umesh")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tetra() -> TriMesh {
        TriMesh::new(
            3,
            vec![0., 0., 0., 1., 0., 0., 0., 1., 0., 0., 0., 1.],
            vec![[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]],
        )
        .unwrap()
    }

    #[test]
    fn both_encodings_weld_back() {
        let m = tetra();
        for binary in [false, true] {
            let mut b = Vec::new();
            if binary {
                write_binary(&m, &mut b).unwrap();
            } else {
                write_ascii(&m, &mut b).unwrap();
            }
            assert_eq!(is_binary(&b), binary);
            let back = parse(&b).unwrap();
            assert_eq!((back.num_vertices(), back.num_triangles()), (4, 4));
            // Vertices are numbered by first appearance; every triangle keeps its corners.
            for (a, b) in back.triangles().iter().zip(m.triangles()) {
                for k in 0..3 {
                    assert_eq!(back.point(a[k] as usize), m.point(b[k] as usize));
                }
            }
        }
    }

    #[test]
    fn binary_starting_with_solid_is_binary() {
        let mut b = Vec::new();
        write_binary(&tetra(), &mut b).unwrap();
        b[..5].copy_from_slice(b"solid");
        assert_eq!(parse(&b).unwrap().num_triangles(), 4);
    }

    #[test]
    fn errors_name_the_line() {
        let e = parse(b"solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0\n")
            .unwrap_err();
        assert!(e.message().starts_with("line 5:"), "{e}");
        let e = parse(b"solid x\nfacet normal 0 0 1\nouter loop\n").unwrap_err();
        assert!(e.message().contains("ends inside a facet"), "{e}");
        assert!(parse(b"hello").is_err());
    }
}
