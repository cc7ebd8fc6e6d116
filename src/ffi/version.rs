//! The library version and the last-error message.

use super::guard::{ffi_guard_value, last_error_ptr};
use std::ffi::c_char;

/// Major version of the header; the shared library's SONAME carries it.
pub const UMESH_VERSION_MAJOR: i32 = 0;
/// Minor version of the header.
pub const UMESH_VERSION_MINOR: i32 = 1;
/// Patch version of the header.
pub const UMESH_VERSION_PATCH: i32 = 0;

const VERSION_CSTR: &std::ffi::CStr = c"0.1.0";

/// The message of the last failed umesh call on this thread.
///
/// Returns a NUL-terminated string owned by the library, never NULL: "" before any failure and
/// after every successful fallible call. It stays valid until the next fallible umesh call on
/// the same thread; copy it to keep it. Getters (umesh_mesh_dim and the like) leave it as it
/// is. Thread-safe: each thread has its own message.
#[unsafe(no_mangle)]
pub extern "C" fn umesh_last_error_message() -> *const c_char {
    ffi_guard_value(c"".as_ptr(), last_error_ptr)
}

/// The library's version as "MAJOR.MINOR.PATCH".
///
/// Returns a static NUL-terminated string owned by the library (never freed, never NULL).
/// Compare with UMESH_VERSION_MAJOR/MINOR/PATCH to detect a header/library mismatch.
/// Thread-safe.
#[unsafe(no_mangle)]
pub extern "C" fn umesh_version_string() -> *const c_char {
    ffi_guard_value(VERSION_CSTR.as_ptr(), || VERSION_CSTR.as_ptr())
}

/// The library's version as three numbers.
///
/// major, minor, patch: each receives its part when not NULL (a NULL one is skipped).
/// Never fails. Thread-safe.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn umesh_version(major: *mut i32, minor: *mut i32, patch: *mut i32) {
    ffi_guard_value((), || {
        for (ptr, value) in [
            (major, UMESH_VERSION_MAJOR),
            (minor, UMESH_VERSION_MINOR),
            (patch, UMESH_VERSION_PATCH),
        ] {
            if !ptr.is_null() {
                // SAFETY: the caller passes NULL or a writable int32_t.
                unsafe { ptr.write_unaligned(value) };
            }
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constants_match_the_crate_version() {
        let v = format!("{UMESH_VERSION_MAJOR}.{UMESH_VERSION_MINOR}.{UMESH_VERSION_PATCH}");
        assert_eq!(v, env!("CARGO_PKG_VERSION"));
        assert_eq!(VERSION_CSTR.to_str().unwrap(), env!("CARGO_PKG_VERSION"));
    }
}
