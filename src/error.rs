//! The one error type of the Rust API; each kind maps to a C status code.

use std::fmt;

/// What went wrong, in the categories the C ABI reports as `umesh_status`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ErrorKind {
    /// An argument is unusable on its face: a NULL pointer, a negative count, a bad enum value.
    InvalidArgument,
    /// The data is well-formed but wrong: NaN coordinates, out-of-range indices, crossing constraints.
    InvalidInput,
    /// The operating system refused to read or write a file.
    Io,
    /// A file's contents are malformed or truncated.
    Parse,
    /// The mesh's topology does not allow the operation (e.g. non-manifold where manifold is required).
    Topology,
    /// A size or budget limit was reached.
    Limit,
    /// A progress callback asked to stop.
    Cancelled,
    /// An allocation failed.
    OutOfMemory,
    /// A caller's buffer is too small for the result.
    BufferTooSmall,
    /// A bug in umesh (a caught panic).
    Internal,
}

/// An error with its kind and a message that names the argument, index or file line at fault.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Error {
    kind: ErrorKind,
    message: String,
}

impl Error {
    /// An error of `kind` with a human-readable `message`.
    pub fn new(kind: ErrorKind, message: impl Into<String>) -> Self {
        Error {
            kind,
            message: message.into(),
        }
    }

    /// Shorthand for [`ErrorKind::InvalidArgument`].
    pub fn invalid_argument(message: impl Into<String>) -> Self {
        Self::new(ErrorKind::InvalidArgument, message)
    }

    /// Shorthand for [`ErrorKind::InvalidInput`].
    pub fn invalid_input(message: impl Into<String>) -> Self {
        Self::new(ErrorKind::InvalidInput, message)
    }

    /// Shorthand for [`ErrorKind::Parse`].
    pub fn parse(message: impl Into<String>) -> Self {
        Self::new(ErrorKind::Parse, message)
    }

    /// Shorthand for [`ErrorKind::Limit`].
    pub fn limit(message: impl Into<String>) -> Self {
        Self::new(ErrorKind::Limit, message)
    }

    /// The category of the error.
    pub fn kind(&self) -> ErrorKind {
        self.kind
    }

    /// The message, naming what was wrong.
    pub fn message(&self) -> &str {
        &self.message
    }

    /// The same error with `context: ` put in front of its message.
    pub fn context(mut self, context: impl fmt::Display) -> Self {
        self.message = format!("{context}: {}", self.message);
        self
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Error {}

/// The result type of the Rust API.
pub type Result<T> = std::result::Result<T, Error>;
