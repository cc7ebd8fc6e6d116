//! `umesh_status`: the result code of every fallible C function.

use crate::error::ErrorKind;

/// The result of a fallible umesh function. 0 is success; the values are fixed and never
/// renumbered. On failure umesh_last_error_message() says what was wrong.
#[repr(C)]
#[allow(non_camel_case_types)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum umesh_status {
    /// Success.
    UMESH_OK = 0,
    /// An argument is unusable: a NULL pointer, a negative count, an unknown option value.
    UMESH_ERR_INVALID_ARGUMENT = 1,
    /// The data is wrong: NaN or infinite coordinates, indices out of range, repeated vertices.
    UMESH_ERR_INVALID_INPUT = 2,
    /// A file could not be opened, read or written.
    UMESH_ERR_IO = 3,
    /// A file is malformed or truncated; the message gives the line or byte offset.
    UMESH_ERR_PARSE = 4,
    /// The mesh's topology does not allow the operation.
    UMESH_ERR_TOPOLOGY = 5,
    /// A size limit or budget was reached.
    UMESH_ERR_LIMIT = 6,
    /// A progress callback cancelled the operation.
    UMESH_ERR_CANCELLED = 7,
    /// Memory could not be allocated.
    UMESH_ERR_OUT_OF_MEMORY = 8,
    /// A caller's buffer is too small; the size needed is reported.
    UMESH_ERR_BUFFER_TOO_SMALL = 9,
    /// A bug in umesh; the message says where.
    UMESH_ERR_INTERNAL = 255,
}

impl From<ErrorKind> for umesh_status {
    fn from(kind: ErrorKind) -> Self {
        match kind {
            ErrorKind::InvalidArgument => umesh_status::UMESH_ERR_INVALID_ARGUMENT,
            ErrorKind::InvalidInput => umesh_status::UMESH_ERR_INVALID_INPUT,
            ErrorKind::Io => umesh_status::UMESH_ERR_IO,
            ErrorKind::Parse => umesh_status::UMESH_ERR_PARSE,
            ErrorKind::Topology => umesh_status::UMESH_ERR_TOPOLOGY,
            ErrorKind::Limit => umesh_status::UMESH_ERR_LIMIT,
            ErrorKind::Cancelled => umesh_status::UMESH_ERR_CANCELLED,
            ErrorKind::OutOfMemory => umesh_status::UMESH_ERR_OUT_OF_MEMORY,
            ErrorKind::BufferTooSmall => umesh_status::UMESH_ERR_BUFFER_TOO_SMALL,
            ErrorKind::Internal => umesh_status::UMESH_ERR_INTERNAL,
        }
    }
}
