//! Failed calls: the status and the library's message.
use seat_sys as sys;
use std::ffi::CStr;
use std::fmt;

/// A failed call: the status (`SEAT_ERR_*`) and the library's message, which
/// names the offending field and index ("positions[5] is not finite ...").
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Error {
    status: i32,
    message: String,
}

pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    pub fn new(status: i32, message: impl Into<String>) -> Error {
        Error { status, message: message.into() }
    }
    /// The `SEAT_ERR_*` code.
    pub fn status(&self) -> i32 {
        self.status
    }
    /// "SEAT_ERR_NOT_FINITE"; "SEAT_ERR_UNKNOWN" for a code the library does not know.
    pub fn status_name(&self) -> &'static str {
        status_name(self.status)
    }
    /// The library's message ("" for calls that take no context).
    pub fn message(&self) -> &str {
        &self.message
    }
    pub fn is_cancelled(&self) -> bool {
        self.status == sys::SEAT_ERR_CANCELLED
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.message.is_empty() {
            write!(f, "{}", self.status_name())
        } else {
            write!(f, "{}: {}", self.status_name(), self.message)
        }
    }
}

impl std::error::Error for Error {}

/// A static string of the library, or None for NULL.
pub(crate) fn static_str(p: *const std::os::raw::c_char) -> Option<&'static str> {
    // SAFETY: the library's name functions return NULL or static, NUL-terminated ASCII.
    (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_str().unwrap_or("?"))
}

/// The name of a status code.
pub fn status_name(status: i32) -> &'static str {
    static_str(unsafe { sys::seat_status_string(status) }).unwrap_or("SEAT_ERR_UNKNOWN")
}

/// Ok for SEAT_OK, else the status with no message (calls without a context).
pub(crate) fn check(status: i32) -> Result<()> {
    if status == sys::SEAT_OK {
        Ok(())
    } else {
        Err(Error::new(status, ""))
    }
}
