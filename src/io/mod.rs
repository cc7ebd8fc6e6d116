//! Mesh files: one module per format, chosen by file extension or by name.

pub mod airfoil;
pub mod binary;
#[cfg(feature = "cgns")]
pub mod cgns;
pub mod faces;
pub mod gmsh;
pub mod labels;
pub mod obj;
pub mod off;
pub mod ply;
pub mod points;
pub mod poly;
pub mod stl;
pub mod svg;
pub mod text;
pub mod triangle;
pub mod vrml;
pub mod vtk;

pub use labels::{Labels, MeshFile};

use crate::error::{Error, ErrorKind, Result};
use crate::mesh::TriMesh;
use std::io::{BufWriter, Write};
use std::path::Path;

/// A mesh file format, with the encoding a writer uses. Readers detect the encoding (ASCII or
/// binary, byte order, MSH version) from the content, so any variant of a family reads any
/// file of that family.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Format {
    /// Geomview OFF (`.off`), ASCII or binary on read, ASCII on write.
    Off,
    /// Wavefront OBJ (`.obj`).
    Obj,
    /// Binary STL (`.stl`); single-precision coordinates.
    StlBinary,
    /// ASCII STL.
    StlAscii,
    /// Binary little-endian PLY (`.ply`).
    PlyBinaryLittleEndian,
    /// Binary big-endian PLY.
    PlyBinaryBigEndian,
    /// ASCII PLY.
    PlyAscii,
    /// Triangle's `.node` + `.ele` (+ `.poly` for marked edges); planar meshes only.
    Triangle,
    /// Gmsh MSH 4.1 ASCII (`.msh`).
    Msh41Ascii,
    /// Gmsh MSH 4.1 binary.
    Msh41Binary,
    /// Gmsh MSH 2.2 ASCII.
    Msh22Ascii,
    /// Gmsh MSH 2.2 binary.
    Msh22Binary,
    /// Legacy VTK unstructured grid, binary (`.vtk`).
    VtkBinary,
    /// Legacy VTK unstructured grid, ASCII.
    VtkAscii,
    /// Legacy VTK polydata, binary.
    VtkPolydataBinary,
    /// Legacy VTK polydata, ASCII.
    VtkPolydataAscii,
    /// VTK XML unstructured grid with base64 binary arrays (`.vtu`); written, not read.
    VtuBinary,
    /// VTK XML unstructured grid with ASCII arrays; written, not read.
    VtuAscii,
    /// CGNS (`.cgns`), through libcgns (cargo feature `cgns`).
    Cgns,
    /// VRML 1.0 / 2.0 (`.wrl`); read, not written.
    Vrml,
    /// Open Inventor ASCII (`.iv`); read, not written.
    Inventor,
}

impl Format {
    /// Every format, in the order the documentation lists them.
    pub const ALL: [Format; 21] = [
        Format::Off,
        Format::Obj,
        Format::StlBinary,
        Format::StlAscii,
        Format::PlyBinaryLittleEndian,
        Format::PlyBinaryBigEndian,
        Format::PlyAscii,
        Format::Triangle,
        Format::Msh41Ascii,
        Format::Msh41Binary,
        Format::Msh22Ascii,
        Format::Msh22Binary,
        Format::VtkBinary,
        Format::VtkAscii,
        Format::VtkPolydataBinary,
        Format::VtkPolydataAscii,
        Format::VtuBinary,
        Format::VtuAscii,
        Format::Cgns,
        Format::Vrml,
        Format::Inventor,
    ];

    /// The format named by a file extension (case-insensitive, without the dot).
    pub fn from_extension(ext: &str) -> Option<Format> {
        Some(match ext.to_ascii_lowercase().as_str() {
            "off" => Format::Off,
            "obj" => Format::Obj,
            "stl" => Format::StlBinary,
            "ply" => Format::PlyBinaryLittleEndian,
            "ele" | "node" => Format::Triangle,
            "msh" => Format::Msh41Ascii,
            "vtk" => Format::VtkBinary,
            "vtu" => Format::VtuBinary,
            "cgns" | "adf" | "hdf" => Format::Cgns,
            "wrl" | "vrml" => Format::Vrml,
            "iv" => Format::Inventor,
            _ => return None,
        })
    }

    /// The format named by `name` (`stl`, `stl-ascii`, `ply-be`, `msh22-binary`, `vtk-polydata`
    /// …: [`Format::name`] of every variant), for command lines.
    pub fn from_name(name: &str) -> Option<Format> {
        Format::ALL
            .into_iter()
            .find(|f| f.name().eq_ignore_ascii_case(name))
    }

    /// A short name for messages and command lines.
    pub fn name(self) -> &'static str {
        match self {
            Format::Off => "off",
            Format::Obj => "obj",
            Format::StlBinary => "stl",
            Format::StlAscii => "stl-ascii",
            Format::PlyBinaryLittleEndian => "ply",
            Format::PlyBinaryBigEndian => "ply-be",
            Format::PlyAscii => "ply-ascii",
            Format::Triangle => "triangle",
            Format::Msh41Ascii => "msh",
            Format::Msh41Binary => "msh-binary",
            Format::Msh22Ascii => "msh22",
            Format::Msh22Binary => "msh22-binary",
            Format::VtkBinary => "vtk",
            Format::VtkAscii => "vtk-ascii",
            Format::VtkPolydataBinary => "vtk-polydata",
            Format::VtkPolydataAscii => "vtk-polydata-ascii",
            Format::VtuBinary => "vtu",
            Format::VtuAscii => "vtu-ascii",
            Format::Cgns => "cgns",
            Format::Vrml => "vrml",
            Format::Inventor => "inventor",
        }
    }

    /// The format of `path`, from its extension.
    pub fn from_path(path: &Path) -> Result<Format> {
        let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
        Format::from_extension(ext).ok_or_else(|| {
            Error::invalid_argument(format!(
                "'{}': unknown mesh file extension '{ext}' (known: .off .obj .stl .ply .ele .node \
.msh .vtk .vtu .cgns .wrl .iv)",
                path.display()
            ))
        })
    }

    /// The usual extension, without the dot.
    pub fn extension(self) -> &'static str {
        match self {
            Format::Off => "off",
            Format::Obj => "obj",
            Format::StlBinary | Format::StlAscii => "stl",
            Format::PlyBinaryLittleEndian | Format::PlyBinaryBigEndian | Format::PlyAscii => "ply",
            Format::Triangle => "ele",
            Format::Msh41Ascii | Format::Msh41Binary | Format::Msh22Ascii | Format::Msh22Binary => {
                "msh"
            }
            Format::VtkBinary
            | Format::VtkAscii
            | Format::VtkPolydataBinary
            | Format::VtkPolydataAscii => "vtk",
            Format::VtuBinary | Format::VtuAscii => "vtu",
            Format::Cgns => "cgns",
            Format::Vrml => "wrl",
            Format::Inventor => "iv",
        }
    }

    /// True when umesh reads this format.
    pub fn can_read(self) -> bool {
        !matches!(self, Format::VtuBinary | Format::VtuAscii)
    }

    /// True when umesh writes this format.
    pub fn can_write(self) -> bool {
        !matches!(self, Format::Vrml | Format::Inventor)
    }

    /// True when the format keeps vertex, triangle or edge markers.
    pub fn keeps_markers(self) -> bool {
        matches!(
            self,
            Format::Triangle
                | Format::Msh41Ascii
                | Format::Msh41Binary
                | Format::Msh22Ascii
                | Format::Msh22Binary
                | Format::VtkBinary
                | Format::VtkAscii
                | Format::VtkPolydataBinary
                | Format::VtkPolydataAscii
                | Format::Cgns
        )
    }
}

/// Parses a whole file's bytes in `format` (not Triangle's files, which come in several, nor
/// CGNS, which libcgns reads from a path).
pub fn parse(bytes: &[u8], format: Format) -> Result<TriMesh> {
    parse_file(bytes, format).map(|f| f.mesh)
}

/// Parses a whole file's bytes in `format`, with its markers.
pub fn parse_file(bytes: &[u8], format: Format) -> Result<MeshFile> {
    Ok(match format {
        Format::Off => MeshFile::plain(off::parse(bytes)?),
        Format::Obj => MeshFile::plain(obj::parse(bytes)?),
        Format::StlBinary | Format::StlAscii => MeshFile::plain(stl::parse(bytes)?),
        Format::PlyBinaryLittleEndian | Format::PlyBinaryBigEndian | Format::PlyAscii => {
            MeshFile::plain(ply::parse(bytes)?)
        }
        Format::Msh41Ascii | Format::Msh41Binary | Format::Msh22Ascii | Format::Msh22Binary => {
            gmsh::parse(bytes)?
        }
        Format::VtkBinary
        | Format::VtkAscii
        | Format::VtkPolydataBinary
        | Format::VtkPolydataAscii => vtk::parse(bytes)?,
        Format::Vrml | Format::Inventor => vrml::parse(bytes)?,
        Format::Triangle | Format::Cgns | Format::VtuBinary | Format::VtuAscii => {
            return Err(Error::invalid_argument(format!(
                "{} files are not parsed from one buffer: {}",
                format.name(),
                if format.can_read() {
                    "read them from their path"
                } else {
                    "umesh writes them but does not read them"
                }
            )));
        }
    })
}

/// Reads the mesh file at `path`, its format chosen by extension.
///
/// Errors: `InvalidArgument` for an unknown extension, `Io` when the file cannot be read,
/// `Parse` (with the line or byte offset) when it is malformed or truncated, `Limit` past
/// `i32::MAX` vertices or triangles. Every message starts with the path.
pub fn read(path: impl AsRef<Path>) -> Result<TriMesh> {
    read_file(path).map(|f| f.mesh)
}

/// Reads the mesh file at `path` in `format`, whatever its extension.
pub fn read_format(path: impl AsRef<Path>, format: Format) -> Result<TriMesh> {
    read_file_format(path, format).map(|f| f.mesh)
}

/// Reads the mesh file at `path` with its markers, its format chosen by extension.
pub fn read_file(path: impl AsRef<Path>) -> Result<MeshFile> {
    let path = path.as_ref();
    read_file_format(path, Format::from_path(path)?)
}

/// Reads the mesh file at `path` in `format` with its markers. For Triangle's files, `path` is
/// the `.ele` or the `.node` file and the others are found beside it (the `.poly` only when it
/// exists).
pub fn read_file_format(path: impl AsRef<Path>, format: Format) -> Result<MeshFile> {
    let path = path.as_ref();
    let context = |e: Error| e.context(format!("'{}'", path.display()));
    // The readers that open the file themselves name it in their `Io` errors already.
    let context_unless_io = |e: Error| {
        if e.kind() == ErrorKind::Io {
            e
        } else {
            context(e)
        }
    };
    match format {
        Format::Triangle => {
            let ele_path = path.with_extension("ele");
            let ele = read_bytes(&ele_path)?;
            let node = read_bytes(&path.with_extension("node"))?;
            let poly_path = path.with_extension("poly");
            let poly = if poly_path.exists() {
                Some(read_bytes(&poly_path)?)
            } else {
                None
            };
            triangle::parse(&ele, &node, poly.as_deref())
                .map_err(|e| e.context(format!("'{}'", ele_path.display())))
        }
        Format::Cgns => read_cgns(path).map_err(context),
        Format::Obj => Ok(MeshFile::plain(obj::read(path).map_err(context_unless_io)?)),
        Format::StlBinary | Format::StlAscii => {
            Ok(MeshFile::plain(stl::read(path).map_err(context_unless_io)?))
        }
        _ => {
            let bytes = read_bytes(path)?;
            parse_file(&bytes, format).map_err(context)
        }
    }
}

#[cfg(feature = "cgns")]
fn read_cgns(path: &Path) -> Result<MeshFile> {
    cgns::read(path)
}

#[cfg(not(feature = "cgns"))]
fn read_cgns(_: &Path) -> Result<MeshFile> {
    Err(no_cgns())
}

#[cfg(not(feature = "cgns"))]
fn no_cgns() -> Error {
    Error::invalid_argument("this umesh was built without CGNS support (cargo feature 'cgns')")
}

/// A whole file's bytes; `Io` naming the path when it cannot be read.
pub fn read_bytes(path: &Path) -> Result<Vec<u8>> {
    std::fs::read(path).map_err(|e| read_error(path, e))
}

/// The `Io` error of a file that cannot be read, naming it.
pub(crate) fn read_error(path: &Path, e: std::io::Error) -> Error {
    Error::new(
        ErrorKind::Io,
        format!("cannot read '{}': {e}", path.display()),
    )
}

/// Writes `mesh` to `path`, its format chosen by extension. Errors: `InvalidArgument` for an
/// unknown extension or a read-only format, `Io` when the file cannot be written (a partial
/// file is removed).
pub fn write(mesh: &TriMesh, path: impl AsRef<Path>) -> Result<()> {
    let path = path.as_ref();
    write_format(mesh, path, Format::from_path(path)?)
}

/// The format `path` will be written in, from its extension, checked before any work is done
/// for it: a long run should not end on an unknown or read-only extension.
///
/// Errors: `InvalidArgument` for an unknown extension or a format umesh only reads.
pub fn writable_format(path: impl AsRef<Path>) -> Result<Format> {
    let path = path.as_ref();
    let format = Format::from_path(path)?;
    check_writable(path, format)?;
    Ok(format)
}

fn check_writable(path: &Path, format: Format) -> Result<()> {
    if format.can_write() {
        Ok(())
    } else {
        Err(Error::invalid_argument(format!(
            "'{}': umesh reads {} files but does not write them",
            path.display(),
            format.name()
        )))
    }
}

/// Writes `mesh` to `path` in `format`, whatever its extension.
pub fn write_format(mesh: &TriMesh, path: impl AsRef<Path>, format: Format) -> Result<()> {
    write_file(mesh, &Labels::default(), path, format)
}

/// Writes `mesh` and its markers to `path` in `format`; formats without markers drop them.
/// Triangle's files are written beside each other from `path`'s stem (`.node`, `.ele`, and a
/// `.poly` when there are marked edges).
///
/// Errors: `InvalidArgument` for a read-only format, a 3D mesh in Triangle's planar format,
/// or labels that do not fit the mesh; `Io` when a file cannot be written (partial files are
/// removed).
pub fn write_file(
    mesh: &TriMesh,
    labels: &Labels,
    path: impl AsRef<Path>,
    format: Format,
) -> Result<()> {
    let path = path.as_ref();
    check_writable(path, format)?;
    labels
        .check(mesh)
        .map_err(|e| Error::invalid_argument(e.message()))?;
    match format {
        Format::Triangle => {
            if mesh.dim() != 2 {
                return Err(Error::invalid_argument(format!(
                    "'{}': Triangle's files hold planar meshes; this one is 3D",
                    path.display()
                )));
            }
            let node = path.with_extension("node");
            let ele = path.with_extension("ele");
            write_with(&node, |o| triangle::write_node(mesh, labels, o))?;
            write_with(&ele, |o| triangle::write_ele(mesh, labels, o)).inspect_err(|_| {
                let _ = std::fs::remove_file(&node);
            })?;
            if !labels.edges.is_empty() {
                write_with(&path.with_extension("poly"), |o| {
                    triangle::write_poly(labels, o)
                })
                .inspect_err(|_| {
                    let _ = std::fs::remove_file(&node);
                    let _ = std::fs::remove_file(&ele);
                })?;
            }
            Ok(())
        }
        Format::Cgns => write_cgns(mesh, labels, path),
        _ => write_with(path, |out| match format {
            Format::Off => off::write(mesh, out),
            Format::Obj => obj::write(mesh, out),
            Format::StlBinary => stl::write_binary(mesh, out),
            Format::StlAscii => stl::write_ascii(mesh, out),
            Format::PlyBinaryLittleEndian => {
                ply::write(mesh, ply::Encoding::BinaryLittleEndian, out)
            }
            Format::PlyBinaryBigEndian => ply::write(mesh, ply::Encoding::BinaryBigEndian, out),
            Format::PlyAscii => ply::write(mesh, ply::Encoding::Ascii, out),
            Format::Msh41Ascii => gmsh::write(mesh, labels, gmsh::Version::V41, false, out),
            Format::Msh41Binary => gmsh::write(mesh, labels, gmsh::Version::V41, true, out),
            Format::Msh22Ascii => gmsh::write(mesh, labels, gmsh::Version::V22, false, out),
            Format::Msh22Binary => gmsh::write(mesh, labels, gmsh::Version::V22, true, out),
            Format::VtkBinary
            | Format::VtkAscii
            | Format::VtkPolydataBinary
            | Format::VtkPolydataAscii => {
                let layout = vtk::Layout {
                    binary: matches!(format, Format::VtkBinary | Format::VtkPolydataBinary),
                    polydata: matches!(
                        format,
                        Format::VtkPolydataBinary | Format::VtkPolydataAscii
                    ),
                };
                vtk::write(mesh, labels, layout, None, out)
            }
            Format::VtuBinary => vtk::write_vtu(mesh, labels, true, out),
            Format::VtuAscii => vtk::write_vtu(mesh, labels, false, out),
            Format::Triangle | Format::Cgns | Format::Vrml | Format::Inventor => {
                unreachable!("handled above")
            }
        }),
    }
}

#[cfg(feature = "cgns")]
fn write_cgns(mesh: &TriMesh, labels: &Labels, path: &Path) -> Result<()> {
    cgns::write(mesh, labels, path)
}

#[cfg(not(feature = "cgns"))]
fn write_cgns(_: &TriMesh, _: &Labels, _: &Path) -> Result<()> {
    Err(no_cgns())
}

/// Creates `path` and runs `body` on a buffered writer; a failure removes the partial file.
pub fn write_with(
    path: &Path,
    body: impl FnOnce(&mut BufWriter<std::fs::File>) -> std::io::Result<()>,
) -> Result<()> {
    let io_error = |e: std::io::Error| {
        Error::new(
            ErrorKind::Io,
            format!("cannot write '{}': {e}", path.display()),
        )
    };
    let file = std::fs::File::create(path).map_err(io_error)?;
    let mut out = BufWriter::with_capacity(1 << 16, file);
    let written = body(&mut out).and_then(|_| out.flush());
    if let Err(e) = written {
        drop(out);
        let _ = std::fs::remove_file(path);
        return Err(io_error(e));
    }
    Ok(())
}
