"""numpy arrays in and out of the ABI: seat_array_t views of caller arrays
(no copy when the rows' elements are packed), copy-outs straight into new
arrays."""
import ctypes

import numpy as np

from . import _abi
from ._library import check

_SCALAR_TYPES = {np.dtype(np.float32): _abi.SEAT_SCALAR_F32,
                 np.dtype(np.float64): _abi.SEAT_SCALAR_F64,
                 np.dtype(np.int32): _abi.SEAT_SCALAR_I32,
                 np.dtype(np.uint32): _abi.SEAT_SCALAR_U32}


def view(array, components, default_dtype, name):
    """(seat_array_t, array it points into). `array` is (n, components), or
    (n,) when components is 1, or flat (n * components,). Rows may be strided
    (a column slice of a wider array) as long as a row's scalars are packed
    and rows do not overlap; otherwise, or for a dtype the ABI does not take, the array is copied to
    `default_dtype`. The library copies the data during the call, so the
    array only has to live until then."""
    a = np.asarray(array)
    if a.dtype not in _SCALAR_TYPES or not a.dtype.isnative:
        a = a.astype(default_dtype)
    if a.ndim == 1 and components > 1:
        if a.size % components:
            raise ValueError("%s: %d numbers are not rows of %d" % (name, a.size, components))
        a = a.reshape(-1, components)
    if a.ndim == 1:
        a = a.reshape(-1, 1)
    if a.ndim != 2:
        raise ValueError("%s: expected rows of %d, got shape %s" % (name, components, a.shape))
    if a.strides[1] != a.itemsize or a.strides[0] < a.itemsize * a.shape[1]:
        a = np.ascontiguousarray(a)
    arr = _abi.seat_array_t()
    arr.data = a.ctypes.data if a.shape[0] else None
    arr.count = a.shape[0]
    arr.stride_bytes = a.strides[0] if a.shape[0] > 1 else 0
    arr.scalar_type = _SCALAR_TYPES[a.dtype]
    arr.components = a.shape[1]
    return arr, a


def _pointer(a, ctype):
    return a.ctypes.data_as(ctypes.POINTER(ctype))


def copy_out(fn, handle, columns, dtype):
    """Calls a seat_*_copy_* function twice: for the size, then into a new
    (n, columns) array the library fills directly (columns 0: a flat array)."""
    ctype = np.ctypeslib.as_ctypes_type(np.dtype(dtype))
    written = ctypes.c_uint64()
    check(fn(handle, None, 0, ctypes.byref(written)))
    shape = (written.value // columns, columns) if columns else (written.value,)
    out = np.empty(shape, dtype=dtype)
    if written.value:
        check(fn(handle, _pointer(out, ctype), written.value, ctypes.byref(written)))
    return out


def copy_out_structs(fn, handle, struct, dtype):
    """As copy_out, for copy-outs that count structs: a numpy structured array
    whose fields and offsets are the struct's own (dtype built by struct_dtype)."""
    written = ctypes.c_uint64()
    check(fn(handle, None, 0, ctypes.byref(written)))
    out = np.zeros(written.value, dtype=dtype)
    if written.value:
        check(fn(handle, _pointer(out, struct), written.value, ctypes.byref(written)))
    return out


def struct_dtype(struct):
    """The numpy dtype with a ctypes Structure's field names and offsets."""
    names, formats, offsets = [], [], []
    for name, ctype in struct._fields_:
        names.append(name)
        offsets.append(getattr(struct, name).offset)
        if hasattr(ctype, "_length_"):
            formats.append((np.dtype(ctype._type_), (ctype._length_,)))
        else:
            formats.append(np.dtype(ctype))
    return np.dtype({"names": names, "formats": formats, "offsets": offsets,
                     "itemsize": ctypes.sizeof(struct)})
