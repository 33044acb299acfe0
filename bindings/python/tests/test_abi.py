"""One source of truth: the ctypes declarations (seat/_abi.py), read back by
reflection, must be exactly the ABI of seat.h as bindings/abi_manifest.py
reads it (names from the header, sizes, offsets and values from the C
compiler, functions checked against docs/symbols.txt). A function, struct
field or constant the wrapper does not know, or knows differently, fails.
$SEAT_ABI_HEADER and $SEAT_ABI_SYMBOLS point it at other copies."""
import ctypes
import importlib.util
import os
import struct

from conftest import REPO
from seat import _abi

_spec = importlib.util.spec_from_file_location(
    "abi_manifest", os.path.join(REPO, "bindings", "abi_manifest.py"))
abi_manifest = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(abi_manifest)

_SCALARS = {ctypes.c_int32: "int32_t", ctypes.c_uint32: "uint32_t", ctypes.c_uint64: "uint64_t",
            ctypes.c_uint8: "uint8_t", ctypes.c_float: "float", ctypes.c_double: "double",
            ctypes.c_void_p: "void*", ctypes.c_char_p: "char*", None: "void"}


def type_name(t):
    if t in _SCALARS:
        return _SCALARS[t]
    if t is _abi.seat_progress_fn:
        return "seat_progress_fn"
    if hasattr(t, "_length_"):
        return "%s[%d]" % (type_name(t._type_), t._length_)
    if hasattr(t, "contents"):  # a POINTER type
        return type_name(t._type_) + "*"
    if isinstance(t, type) and issubclass(t, ctypes.Structure):
        return t.__name__
    raise TypeError("no C name for %r" % (t,))


def signature(restype, argtypes):
    return "%s (%s)" % (type_name(restype), ", ".join(type_name(a) for a in argtypes))


def wrapper_manifest():
    out = []
    for name, value in vars(_abi).items():
        if not name.startswith("SEAT_"):
            continue
        if isinstance(value, int):
            out.append("const %s = %d" % (name, value))
        elif isinstance(value, float):  # the manifest writes a double's bits
            out.append("const %s = double:%s" % (name, struct.pack(">d", value).hex()))
        elif callable(value):
            out.append("macro %s(%d)" % (name, value.__code__.co_argcount))
    for name, value in vars(_abi).items():
        if name.startswith("seat_") and isinstance(value, type) and issubclass(
                value, ctypes.Structure):
            if "_fields_" not in vars(value):
                out.append("opaque %s" % name)
                continue
            out.append("struct %s: size %d" % (name, ctypes.sizeof(value)))
            for field, ftype in value._fields_:
                out.append("field %s.%s @%d: %s" % (name, field, getattr(value, field).offset,
                                                    type_name(ftype)))
    fn = _abi.seat_progress_fn
    out.append("callback seat_progress_fn: " + signature(fn._restype_, fn._argtypes_))
    out += ["function %s: %s" % (name, signature(r, a)) for name, r, a in _abi.FUNCTIONS]
    return sorted(out)


def test_ctypes_declarations_match_seat_h():
    header = os.environ.get("SEAT_ABI_HEADER", abi_manifest.DEFAULT_HEADER)
    symbols = os.environ.get("SEAT_ABI_SYMBOLS", abi_manifest.DEFAULT_SYMBOLS)
    expected = abi_manifest.manifest(header, symbols)
    report = abi_manifest.compare(expected, wrapper_manifest(), "bindings/python (seat/_abi.py)")
    assert not report, "\n" + report
    assert len(expected) > 300  # the whole header was read


def test_functions_bind_to_the_loaded_library():
    import seat
    lib = seat.load_library()
    for name, _, _ in _abi.FUNCTIONS:
        assert getattr(lib, name), name
    assert lib.seat_version_number() >= _abi.SEAT_VERSION_NUMBER


def test_a_planted_change_in_seat_h_is_reported(tmp_path):
    """The check can fail: a scratch header with a new function, a new field,
    a new enum value, a new floating-point #define and a changed signature
    gives exactly those lines."""
    with open(abi_manifest.DEFAULT_HEADER) as f:
        text = f.read()
    changes = [
        ("SEAT_API seat_status_t seat_result_metrics(",
         "SEAT_API seat_status_t seat_result_copy_planted_vertices(const seat_result_t* r, "
         "double* dst, uint64_t capacity, uint64_t* written);\n"
         "SEAT_API seat_status_t seat_result_metrics("),
        ("} seat_metrics_t;", "  double surface_error_m;\n} seat_metrics_t;"),
        ("  SEAT_FACE_GROUND = 4  /*", "  SEAT_FACE_SURFACE = 5,\n  SEAT_FACE_GROUND = 4  /*"),
        ("#define SEAT_ROLE_CAPACITY 32", "#define SEAT_ROLE_CAPACITY 32\n#define SEAT_X_M 1.40"),
        ("seat_result_grid_dims(const seat_result_t* result, uint32_t* rows",
         "seat_result_grid_dims(const seat_result_t* result, uint64_t* rows"),
    ]
    for old, new in changes:
        assert text.count(old) == 1, old
        text = text.replace(old, new)
    header = tmp_path / "seat.h"
    header.write_text(text)
    symbols = tmp_path / "symbols.txt"
    with open(abi_manifest.DEFAULT_SYMBOLS) as f:
        symbols.write_text(f.read() + "seat_result_copy_planted_vertices\n")
    report = abi_manifest.compare(abi_manifest.manifest(str(header), str(symbols)),
                                  wrapper_manifest(), "python")
    lacks = [l.split("lacks:")[1].strip() for l in report.splitlines() if "python lacks" in l]
    metrics_size = ctypes.sizeof(_abi.seat_metrics_t)  # the new field goes at its end
    assert lacks == [
        "const SEAT_FACE_SURFACE = 5",
        "const SEAT_X_M = double:3ff6666666666666  (1.4)",
        "field seat_metrics_t.surface_error_m @%d: double" % metrics_size,
        "function seat_result_copy_planted_vertices: "
        "int32_t (seat_result_t*, double*, uint64_t, uint64_t*)",
        "function seat_result_grid_dims: int32_t (seat_result_t*, uint64_t*, uint32_t*)",
        "struct seat_metrics_t: size %d" % (metrics_size + 8),
    ]
    assert "python has, seat.h lacks:   struct seat_metrics_t: size %d" % metrics_size in report
