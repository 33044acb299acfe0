"""Finding libseat, and turning its statuses into exceptions."""
import ctypes
import ctypes.util
import os
import threading

from . import _abi

_lock = threading.Lock()
_lib = None


def load_library(path=None):
    """Loads libseat once per process: `path`, else $SEAT_LIBRARY, else
    libseat.so.0 from the loader's search path (LD_LIBRARY_PATH, the system),
    else whatever ctypes.util.find_library('seat') finds. Refuses a library of
    another major version or older than the header this module was written
    for (within a major version the ABI only grows: docs/abi.md)."""
    global _lib
    with _lock:
        if _lib is not None:
            return _lib
        candidates = [path or os.environ.get("SEAT_LIBRARY"), "libseat.so.0", "libseat.dylib",
                      "seat.dll", ctypes.util.find_library("seat")]
        errors = []
        for name in [c for c in candidates if c]:
            try:
                lib = _abi.bind(ctypes.CDLL(name))
                break
            except OSError as e:
                errors.append(str(e))
        else:
            raise OSError("libseat not found (set SEAT_LIBRARY to its path): " + "; ".join(errors))
        version = lib.seat_version_number()
        if version // 10000 != _abi.SEAT_VERSION_MAJOR or version < _abi.SEAT_VERSION_NUMBER:
            raise OSError("libseat %s is not compatible with this wrapper (written for %d.%d.%d)"
                          % (lib.seat_version_string().decode(), _abi.SEAT_VERSION_MAJOR,
                             _abi.SEAT_VERSION_MINOR, _abi.SEAT_VERSION_PATCH))
        _lib = lib
        return lib


def lib():
    return _lib if _lib is not None else load_library()


class SeatError(Exception):
    """A failed call: `status` (SEAT_ERR_*), `status_name` ("SEAT_ERR_NOT_FINITE")
    and the library's `message`, which names the field and index."""

    def __init__(self, status, message):
        self.status = status
        self.status_name = lib().seat_status_string(status).decode()
        self.message = message
        super().__init__("%s: %s" % (self.status_name, message) if message else self.status_name)


def check(status, ctx=None):
    """Raises SeatError for a status other than SEAT_OK, with the context's
    message when there is one (calls without a context carry only the code)."""
    if status != _abi.SEAT_OK:
        message = lib().seat_context_last_error(ctx).decode("utf-8", "replace") if ctx else ""
        raise SeatError(status, message)
