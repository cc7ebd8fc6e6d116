//! The one guard every `extern "C"` body runs in, and the thread-local last error.
//!
//! A panic must never unwind into C: the guard catches it and reports `UMESH_ERR_INTERNAL`
//! with the panic's text. The last-error message is the library's only mutable state, and it
//! is per thread.

use super::status::umesh_status;
use crate::error::{Error, Result};
use std::cell::RefCell;
use std::ffi::{CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};

thread_local! {
    static LAST_ERROR: RefCell<CString> = RefCell::new(CString::default());
}

fn set_last_error(message: &str) {
    let text = CString::new(message.replace('\0', "\\0")).unwrap_or_default();
    LAST_ERROR.with(|e| *e.borrow_mut() = text);
}

fn clear_last_error() {
    LAST_ERROR.with(|e| {
        let mut e = e.borrow_mut();
        if !e.as_bytes().is_empty() {
            *e = CString::default();
        }
    });
}

/// The message of the last failure on this thread ("" after a success).
pub(crate) fn last_error_ptr() -> *const c_char {
    LAST_ERROR.with(|e| e.borrow().as_ptr())
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    let text = payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".to_string());
    format!("internal error (a bug in umesh, please report it): {text}")
}

/// Runs a fallible entry point: success clears the last error, failure records its message and
/// returns its status, a panic becomes `UMESH_ERR_INTERNAL`.
pub(crate) fn ffi_guard(body: impl FnOnce() -> Result<()>) -> umesh_status {
    match catch_unwind(AssertUnwindSafe(body)) {
        Ok(Ok(())) => {
            clear_last_error();
            umesh_status::UMESH_OK
        }
        Ok(Err(e)) => {
            set_last_error(e.message());
            umesh_status::from(e.kind())
        }
        Err(payload) => {
            set_last_error(&panic_text(payload.as_ref()));
            umesh_status::UMESH_ERR_INTERNAL
        }
    }
}

/// Runs an entry point that cannot fail (a getter): a panic records its message and yields
/// `fallback`; the last error is otherwise left as it was, so that getters may be called
/// between a failure and the reading of its message.
pub(crate) fn ffi_guard_value<T>(fallback: T, body: impl FnOnce() -> T) -> T {
    match catch_unwind(AssertUnwindSafe(body)) {
        Ok(v) => v,
        Err(payload) => {
            set_last_error(&panic_text(payload.as_ref()));
            fallback
        }
    }
}

/// A caller's array as a slice: NULL is allowed only for an empty array, and the pointer must
/// be aligned for `T`.
///
/// # Safety
/// When non-NULL, `ptr` must point to `len` readable values of `T` that live as long as `'a`.
pub(crate) unsafe fn input_slice<'a, T>(ptr: *const T, len: usize, name: &str) -> Result<&'a [T]> {
    if ptr.is_null() {
        if len == 0 {
            return Ok(&[]);
        }
        return Err(Error::invalid_argument(format!(
            "argument '{name}' is NULL"
        )));
    }
    if !ptr.is_aligned() {
        return Err(Error::invalid_argument(format!(
            "argument '{name}' is not aligned"
        )));
    }
    // SAFETY: non-null and aligned, and the caller promises `len` readable values.
    Ok(unsafe { std::slice::from_raw_parts(ptr, len) })
}

/// A count argument: negative is `INVALID_ARGUMENT` naming it.
pub(crate) fn count_arg(value: i32, name: &str) -> Result<usize> {
    usize::try_from(value).map_err(|_| {
        Error::invalid_argument(format!("argument '{name}' is {value}; it must be >= 0"))
    })
}

/// An index argument: `INVALID_ARGUMENT` naming it unless it is in `0..len`.
pub(crate) fn index_arg(value: i32, len: usize, name: &str) -> Result<usize> {
    usize::try_from(value)
        .ok()
        .filter(|&v| v < len)
        .ok_or_else(|| {
            Error::invalid_argument(format!(
                "argument '{name}' is {value}; it must be in 0..{len}"
            ))
        })
}

/// A caller's list of `count` indices (NULL when empty): `INVALID_ARGUMENT` naming the count
/// when negative, or the entry when negative.
///
/// # Safety
/// When non-NULL, `ptr` must point to `count` readable ints.
pub(crate) unsafe fn index_list(
    ptr: *const i32,
    count: i32,
    count_name: &str,
    name: &str,
) -> Result<Vec<u32>> {
    let n = count_arg(count, count_name)?;
    // SAFETY: the caller promises `count` ints.
    let values = unsafe { input_slice(ptr, n, name) }?;
    values
        .iter()
        .enumerate()
        .map(|(i, &v)| {
            u32::try_from(v).map_err(|_| Error::invalid_argument(format!("{name}[{i}] is {v}")))
        })
        .collect()
}

/// Fails with `INVALID_ARGUMENT` naming `name` when `ptr` is NULL.
pub(crate) fn non_null<T>(ptr: *const T, name: &str) -> Result<()> {
    if ptr.is_null() {
        return Err(Error::invalid_argument(format!(
            "argument '{name}' is NULL"
        )));
    }
    Ok(())
}

/// A borrowed view of `values` for C: their address, or NULL when there are none.
pub(crate) fn view_or_null<T>(values: &[T]) -> *const T {
    if values.is_empty() {
        std::ptr::null()
    } else {
        values.as_ptr()
    }
}

/// Writes [`view_or_null`] of `values` through an optional out-parameter (NULL: not wanted).
///
/// # Safety
/// `out` must be NULL or writable.
pub(crate) unsafe fn put_view<T>(out: *mut *const T, values: &[T]) {
    if !out.is_null() {
        // SAFETY: non-NULL and writable by contract.
        unsafe { out.write_unaligned(view_or_null(values)) };
    }
}

/// Releases a handle made by `Box::into_raw` in this library; NULL is a no-op.
///
/// # Safety
/// `ptr` must be NULL or a live handle of type `T` from this library, not used afterwards.
pub(crate) unsafe fn release<T>(ptr: *mut T) {
    if !ptr.is_null() {
        // SAFETY: from Box::into_raw in this library, freed once by contract.
        drop(unsafe { Box::from_raw(ptr) });
    }
}

/// A copy of a caller's array that reports failure to allocate instead of aborting.
pub(crate) fn try_copy<T: Copy>(values: &[T], name: &str) -> Result<Vec<T>> {
    let mut v = Vec::new();
    v.try_reserve_exact(values.len()).map_err(|_| {
        Error::new(
            crate::ErrorKind::OutOfMemory,
            format!(
                "cannot allocate a copy of '{name}' ({} values)",
                values.len()
            ),
        )
    })?;
    v.extend_from_slice(values);
    Ok(v)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::ffi::CStr;

    fn last() -> String {
        // SAFETY: the pointer is to this thread's live message.
        unsafe { CStr::from_ptr(last_error_ptr()) }
            .to_string_lossy()
            .into_owned()
    }

    #[test]
    fn panics_become_internal_errors() {
        let s = ffi_guard(|| panic!("boom {}", 42));
        assert_eq!(s, umesh_status::UMESH_ERR_INTERNAL);
        assert!(last().contains("boom 42"));
        assert_eq!(ffi_guard(|| Ok(())), umesh_status::UMESH_OK);
        assert_eq!(last(), "");
        assert_eq!(ffi_guard_value(7, || panic!("getter")), 7);
        assert!(last().contains("getter"));
    }

    #[test]
    fn errors_set_the_message_per_thread() {
        let s = ffi_guard(|| Err(Error::parse("line 3: bad\0byte")));
        assert_eq!(s, umesh_status::UMESH_ERR_PARSE);
        assert_eq!(last(), "line 3: bad\\0byte");
        std::thread::spawn(|| assert_eq!(last(), ""))
            .join()
            .unwrap();
    }
}
