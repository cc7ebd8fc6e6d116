//! Mesh files: one module per format, chosen by file extension or by name.

pub mod airfoil;
pub mod faces;
pub mod obj;
pub mod off;
pub mod points;
pub mod poly;
pub mod svg;
pub mod text;
pub mod vtk;

use crate::error::{Error, ErrorKind, Result};
use crate::mesh::TriMesh;
use std::io::{BufWriter, Write};
use std::path::Path;

/// A mesh file format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Geomview OFF (`.off`), ASCII or binary on read, ASCII on write.
    Off,
    /// Wavefront OBJ (`.obj`).
    Obj,
}

impl Format {
    /// Every format, in the order the documentation lists them.
    pub const ALL: [Format; 2] = [Format::Off, Format::Obj];

    /// The format named by a file extension (case-insensitive, without the dot).
    pub fn from_extension(ext: &str) -> Option<Format> {
        match ext.to_ascii_lowercase().as_str() {
            "off" => Some(Format::Off),
            "obj" => Some(Format::Obj),
            _ => None,
        }
    }

    /// The format of `path`, from its extension.
    pub fn from_path(path: &Path) -> Result<Format> {
        let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
        Format::from_extension(ext).ok_or_else(|| {
            Error::invalid_argument(format!(
                "'{}': unknown mesh file extension '{ext}' (known: .off, .obj)",
                path.display()
            ))
        })
    }

    /// The usual extension, without the dot.
    pub fn extension(self) -> &'static str {
        match self {
            Format::Off => "off",
            Format::Obj => "obj",
        }
    }
}

/// Parses a whole file's bytes in `format`.
pub fn parse(bytes: &[u8], format: Format) -> Result<TriMesh> {
    match format {
        Format::Off => off::parse(bytes),
        Format::Obj => obj::parse(bytes),
    }
}

/// Reads the mesh file at `path`, its format chosen by extension.
///
/// Errors: `InvalidArgument` for an unknown extension, `Io` when the file cannot be read,
/// `Parse` (with the line) when it is malformed or truncated, `Limit` past `i32::MAX` vertices
/// or triangles. Every message starts with the path.
pub fn read(path: impl AsRef<Path>) -> Result<TriMesh> {
    let path = path.as_ref();
    read_format(path, Format::from_path(path)?)
}

/// Reads the mesh file at `path` in `format`, whatever its extension.
pub fn read_format(path: impl AsRef<Path>, format: Format) -> Result<TriMesh> {
    let path = path.as_ref();
    let bytes = read_bytes(path)?;
    parse(&bytes, format).map_err(|e| e.context(format!("'{}'", path.display())))
}

/// A whole file's bytes; `Io` naming the path when it cannot be read.
pub fn read_bytes(path: &Path) -> Result<Vec<u8>> {
    std::fs::read(path).map_err(|e| {
        Error::new(
            ErrorKind::Io,
            format!("cannot read '{}': {e}", path.display()),
        )
    })
}

/// Writes `mesh` to `path`, its format chosen by extension. Errors: `InvalidArgument` for an
/// unknown extension, `Io` when the file cannot be written (a partial file is removed).
pub fn write(mesh: &TriMesh, path: impl AsRef<Path>) -> Result<()> {
    let path = path.as_ref();
    write_format(mesh, path, Format::from_path(path)?)
}

/// Writes `mesh` to `path` in `format`, whatever its extension.
pub fn write_format(mesh: &TriMesh, path: impl AsRef<Path>, format: Format) -> Result<()> {
    let path = path.as_ref();
    let io_error = |e: std::io::Error| {
        Error::new(
            ErrorKind::Io,
            format!("cannot write '{}': {e}", path.display()),
        )
    };
    let file = std::fs::File::create(path).map_err(io_error)?;
    let mut out = BufWriter::with_capacity(1 << 16, file);
    let written = match format {
        Format::Off => off::write(mesh, &mut out),
        Format::Obj => obj::write(mesh, &mut out),
    }
    .and_then(|_| out.flush());
    if let Err(e) = written {
        drop(out);
        let _ = std::fs::remove_file(path);
        return Err(io_error(e));
    }
    Ok(())
}
