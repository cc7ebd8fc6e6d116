//! Triangle's mesh files: `.node` (vertices, boundary markers), `.ele` (triangles, region
//! attribute) and, when present, `.poly` (segments with their markers).

use super::labels::{Labels, MeshFile, check_element};
use super::text::{Lines, parse_count, parse_f64, parse_i64, tokens};
use crate::error::{Error, Result};
use crate::mesh::TriMesh;
use std::io::Write;

/// Parses a mesh from the `.ele` text and its `.node` text, with segments from the `.poly`
/// text when given. Indices count from the `.node` file's first index (0 or 1). Vertex
/// boundary markers become vertex markers, the first triangle attribute (an integer) the
/// triangle marker, segment markers edge markers. Second-order (6-node) triangles keep their
/// corners.
pub fn parse(ele: &[u8], node: &[u8], poly: Option<&[u8]>) -> Result<MeshFile> {
    let (points, first) =
        super::poly::parse_node_points(node).map_err(|e| e.context("the .node file"))?;
    let nv = points.points.len();
    let coords: Vec<f64> = points.points.iter().flatten().copied().collect();
    let mut labels = Labels {
        vertex_markers: points.point_markers,
        ..Labels::default()
    };
    let mut rows = Lines::new(ele)
        .map(|(n, l)| (n, tokens(l).collect::<Vec<_>>()))
        .filter(|(_, t)| !t.is_empty());
    let (hl, h) = rows
        .next()
        .ok_or_else(|| Error::parse("the .ele file is empty"))?;
    let nt = parse_count(h[0], hl, "triangle count")?;
    let corners = h
        .get(1)
        .map_or(Ok(3), |t| parse_count(t, hl, "nodes per triangle"))?;
    if corners != 3 && corners != 6 {
        return Err(Error::parse(format!(
            "line {hl}: {corners} nodes per triangle; 3 or 6 are allowed"
        )));
    }
    let attributes = h
        .get(2)
        .map_or(Ok(0), |t| parse_count(t, hl, "attribute count"))?;
    let mut tris = Vec::with_capacity(nt.min(ele.len() / 4));
    for k in 0..nt {
        let (l, t) = rows.next().ok_or_else(|| {
            Error::parse(format!("the .ele file ends after {k} of {nt} triangles"))
        })?;
        if t.len() != 1 + corners + attributes {
            return Err(Error::parse(format!(
                "line {l}: expected {} values (index, {corners} nodes, {attributes} attributes), found {}",
                1 + corners + attributes,
                t.len()
            )));
        }
        // Triangle numbers triangles consecutively from the file's base; the number itself
        // carries nothing the order does not.
        parse_i64(t[0], l, "triangle index")?;
        let mut tri = [0u32; 3];
        for c in 0..3 {
            let v = parse_i64(t[1 + c], l, "vertex index")? - first;
            if v < 0 || v as usize >= nv {
                return Err(Error::parse(format!(
                    "line {l}: vertex index {} is out of range ({first}..{})",
                    v + first,
                    nv as i64 + first
                )));
            }
            tri[c] = v as u32;
        }
        for extra in &t[4..=corners] {
            parse_i64(extra, l, "vertex index")?;
        }
        check_element(tri, nv, || format!("line {l}"))?;
        tris.push(tri);
        if attributes > 0 {
            let a = parse_f64(t[1 + corners], l, "attribute")?;
            if a.fract() != 0.0 || a.abs() > i32::MAX as f64 {
                return Err(Error::parse(format!(
                    "line {l}: attribute {a} is not an integer region marker"
                )));
            }
            labels.triangle_markers.push(a as i32);
            for a in &t[2 + corners..] {
                parse_f64(a, l, "attribute")?;
            }
        }
    }
    if let Some((l, _)) = rows.next() {
        return Err(Error::parse(format!(
            "line {l}: content after the {nt} triangles"
        )));
    }
    if let Some(poly) = poly {
        let pslg = super::poly::parse_poly(poly, || Ok(node.to_vec()))
            .map_err(|e| e.context("the .poly file"))?;
        if pslg.points.len() != nv && !pslg.points.is_empty() {
            return Err(Error::parse(format!(
                "the .poly file lists {} points, the .node file {nv}",
                pslg.points.len()
            )));
        }
        let n = pslg.segments.len();
        labels.edges = pslg.segments;
        labels.edge_markers = if pslg.segment_markers.is_empty() {
            vec![0; n]
        } else {
            pslg.segment_markers
        };
    }
    let mesh = TriMesh::new(2, coords, tris).map_err(|e| Error::parse(e.message()))?;
    Ok(MeshFile {
        mesh,
        labels,
        skipped_elements: 0,
    })
}

/// Writes the `.node` file of a planar mesh (with its vertex markers when there are some).
pub fn write_node(mesh: &TriMesh, labels: &Labels, out: &mut impl Write) -> std::io::Result<()> {
    let markers = !labels.vertex_markers.is_empty();
    writeln!(out, "{} 2 0 {}", mesh.num_vertices(), markers as u8)?;
    for v in 0..mesh.num_vertices() {
        let p = mesh.point(v);
        if markers {
            writeln!(
                out,
                "{v} {:?} {:?} {}",
                p[0], p[1], labels.vertex_markers[v]
            )?;
        } else {
            writeln!(out, "{v} {:?} {:?}", p[0], p[1])?;
        }
    }
    writeln!(out, "# written by umesh {}", env!("CARGO_PKG_VERSION"))
}

/// Writes the `.ele` file (with the triangle markers as the one attribute when there are some).
pub fn write_ele(mesh: &TriMesh, labels: &Labels, out: &mut impl Write) -> std::io::Result<()> {
    let markers = !labels.triangle_markers.is_empty();
    writeln!(out, "{} 3 {}", mesh.num_triangles(), markers as u8)?;
    for (k, t) in mesh.triangles().iter().enumerate() {
        if markers {
            writeln!(
                out,
                "{k} {} {} {} {}",
                t[0], t[1], t[2], labels.triangle_markers[k]
            )?;
        } else {
            writeln!(out, "{k} {} {} {}", t[0], t[1], t[2])?;
        }
    }
    Ok(())
}

/// Writes the `.poly` file of the marked edges (points in the `.node` file, no holes).
pub fn write_poly(labels: &Labels, out: &mut impl Write) -> std::io::Result<()> {
    writeln!(out, "0 2 0 1")?;
    writeln!(out, "{} 1", labels.edges.len())?;
    for (k, (e, m)) in labels.edges.iter().zip(&labels.edge_markers).enumerate() {
        writeln!(out, "{k} {} {} {m}", e[0], e[1])?;
    }
    writeln!(out, "0")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_based_with_markers_and_segments() {
        let node = b"4 2 1 1\n1 0 0 5 1\n2 1 0 5 1\n3 1 1 5 0\n4 0 1 5 2\n";
        let ele = b"2 3 1\n1 1 2 3 7\n2 1 3 4 8\n";
        let poly = b"0 2 0 1\n2 1\n1 1 2 3\n2 2 3 4\n0\n";
        let f = parse(ele, node, Some(poly)).unwrap();
        assert_eq!(f.mesh.triangles(), &[[0, 1, 2], [0, 2, 3]]);
        assert_eq!(f.labels.vertex_markers, vec![1, 1, 0, 2]);
        assert_eq!(f.labels.triangle_markers, vec![7, 8]);
        assert_eq!(f.labels.edges, vec![[0, 1], [1, 2]]);
        assert_eq!(f.labels.edge_markers, vec![3, 4]);
        let (mut n, mut e, mut p) = (Vec::new(), Vec::new(), Vec::new());
        write_node(&f.mesh, &f.labels, &mut n).unwrap();
        write_ele(&f.mesh, &f.labels, &mut e).unwrap();
        write_poly(&f.labels, &mut p).unwrap();
        let back = parse(&e, &n, Some(&p)).unwrap();
        assert_eq!(back.mesh, f.mesh);
        assert_eq!(back.labels, f.labels);
    }

    #[test]
    fn bad_files_name_the_line() {
        let node = b"3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n";
        let e = parse(b"1 3 0\n0 0 1 3\n", node, None).unwrap_err();
        assert!(e.message().starts_with("line 2:"), "{e}");
        let e = parse(b"1 3 0\n0 0 1 1\n", node, None).unwrap_err();
        assert!(e.message().contains("repeats"), "{e}");
        let e = parse(b"2 3 0\n0 0 1 2\n", node, None).unwrap_err();
        assert!(e.message().contains("ends after 1 of 2"), "{e}");
        assert!(parse(b"1 3 1\n0 0 1 2 0.5\n", node, None).is_err());
    }
}
