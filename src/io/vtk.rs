//! Legacy VTK files (ASCII, UNSTRUCTURED_GRID), written for viewers such as ParaView.

use crate::mesh::TriMesh;
use std::io::Write;

/// Writes `mesh` as a legacy ASCII VTK unstructured grid of triangles (cell type 5), with an
/// optional per-triangle scalar field.
pub fn write(
    mesh: &TriMesh,
    cell_scalars: Option<(&str, &[f64])>,
    out: &mut impl Write,
) -> std::io::Result<()> {
    writeln!(out, "# vtk DataFile Version 3.0")?;
    writeln!(out, "umesh {}", env!("CARGO_PKG_VERSION"))?;
    writeln!(out, "ASCII")?;
    writeln!(out, "DATASET UNSTRUCTURED_GRID")?;
    writeln!(out, "POINTS {} double", mesh.num_vertices())?;
    for v in 0..mesh.num_vertices() {
        let [x, y, z] = mesh.point3(v);
        writeln!(out, "{x} {y} {z}")?;
    }
    let nt = mesh.num_triangles();
    writeln!(out, "CELLS {nt} {}", 4 * nt)?;
    for t in mesh.triangles() {
        writeln!(out, "3 {} {} {}", t[0], t[1], t[2])?;
    }
    writeln!(out, "CELL_TYPES {nt}")?;
    for _ in 0..nt {
        writeln!(out, "5")?;
    }
    if let Some((name, values)) = cell_scalars {
        writeln!(out, "CELL_DATA {nt}")?;
        writeln!(out, "SCALARS {name} double 1")?;
        writeln!(out, "LOOKUP_TABLE default")?;
        for v in values {
            writeln!(out, "{v}")?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_a_grid_with_cell_data() {
        let m = TriMesh::new(2, vec![0., 0., 1., 0., 0., 1.], vec![[0, 1, 2]]).unwrap();
        let mut b = Vec::new();
        write(&m, Some(("min_angle", &[45.0])), &mut b).unwrap();
        let s = String::from_utf8(b).unwrap();
        assert!(
            s.contains("POINTS 3 double")
                && s.contains("CELLS 1 4")
                && s.contains("CELL_TYPES 1\n5")
        );
        assert!(s.contains("SCALARS min_angle double 1") && s.trim_end().ends_with("45"));
    }
}
