"""seat: a personalised seating surface for one body in one sitting pose.

ctypes over libseat's C ABI (include/seat.h); numpy arrays in and out. Units
and axes are the ABI's: positions in the body's units (units_per_metre) and
axes (up_axis, forward_axis), physical quantities in SI. A Context, and the
Body, Importance and Result it makes, are used by one thread at a time;
distinct contexts run in parallel (ctypes releases the GIL during each call).

    import seat
    with seat.Context() as ctx:
        body = ctx.manikin(stature_m=1.62, female=1, pose="reclined_110")
        result = ctx.generate(body)
        print(result.metrics().supported_weight_share)
"""
import ctypes

import numpy as np

from . import _abi
from ._abi import *  # noqa: F401,F403 (every SEAT_* constant and raw struct)
from ._arrays import copy_out, copy_out_structs, struct_dtype, view
from ._library import SeatError, check, lib, load_library

__all__ = ["Context", "Body", "Importance", "Result", "SeatError", "load_library",
           "version", "pose_name", "role_name", "stage_name", "status_name",
           "manikin_params", "importance_params", "generate_params", "struct_to_dict"]

FACE_DTYPE = struct_dtype(_abi.seat_face_t)
PLANE_DTYPE = struct_dtype(_abi.seat_plane_t)
JOINT_DTYPE = struct_dtype(_abi.seat_joint_t)


def version():
    """The loaded library's version string ("0.8.0")."""
    return lib().seat_version_string().decode()


def _name(fn, value):
    raw = fn(value)
    return raw.decode() if raw is not None else None


def status_name(status):
    return _name(lib().seat_status_string, status)


def pose_name(pose):
    return _name(lib().seat_pose_name, pose)


def role_name(role):
    return _name(lib().seat_role_name, role)


def stage_name(stage):
    return _name(lib().seat_stage_name, stage)


def _pose_value(pose):
    if not isinstance(pose, str):
        return int(pose)
    for p in range(_abi.SEAT_POSE_COUNT):
        if pose_name(p) == pose:
            return p
    raise ValueError("unknown pose %r" % pose)


def _params(struct, init, fields):
    p = struct()
    init(ctypes.byref(p))
    known = {name for name, _ in struct._fields_}
    for key, value in fields.items():
        if key not in known:
            raise TypeError("%s has no field %r" % (struct.__name__, key))
        if isinstance(getattr(p, key), ctypes.Array):
            getattr(p, key)[:] = list(value)
        else:
            setattr(p, key, value)
    return p


def manikin_params(**fields):
    """seat_manikin_params_t with the defaults and these fields; `pose` may be
    a name ("reclined_110")."""
    if "pose" in fields:
        fields["pose"] = _pose_value(fields["pose"])
    return _params(_abi.seat_manikin_params_t, lib().seat_manikin_params_init, fields)


def importance_params(**fields):
    return _params(_abi.seat_importance_params_t, lib().seat_importance_params_init, fields)


def generate_params(**fields):
    """seat_generate_params_t with the defaults and these fields."""
    return _params(_abi.seat_generate_params_t, lib().seat_generate_params_init, fields)


def struct_to_dict(s):
    """A ctypes struct (metrics, stats, summary) as a dict; arrays as lists."""
    return {name: (list(getattr(s, name)) if isinstance(getattr(s, name), ctypes.Array)
                   else getattr(s, name)) for name, _ in s._fields_}


class _Handle:
    """Owns one library handle; close() (or the with block, or the garbage
    collector) destroys it once."""
    _destroy = None

    def __init__(self, ptr):
        self._ptr = ptr

    @property
    def handle(self):
        if not self._ptr:
            raise ValueError("%s is closed" % type(self).__name__)
        return self._ptr

    def close(self):
        if self._ptr:
            getattr(lib(), self._destroy)(self._ptr)
            self._ptr = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):
        if getattr(self, "_ptr", None) and _abi is not None:
            self.close()


def _summary(fn, handle, struct):
    s = struct()
    s.struct_size = ctypes.sizeof(struct)
    check(fn(handle, ctypes.byref(s)))
    return s


class Body(_Handle):
    """A validated posed body (seat_body_t)."""
    _destroy = "seat_body_destroy"

    def stats(self):
        """seat_body_stats_t, in the body's units and axes."""
        return _summary(lib().seat_body_stats, self.handle, _abi.seat_body_stats_t)

    def positions(self):
        return copy_out(lib().seat_body_copy_positions, self.handle, 3, np.float64)

    def normals(self):
        return copy_out(lib().seat_body_copy_normals, self.handle, 3, np.float64)

    def triangles(self):
        return copy_out(lib().seat_body_copy_triangles, self.handle, 3, np.uint32)

    def joints(self):
        """Structured array: parent, role, head[3], tail[3] per joint."""
        return copy_out_structs(lib().seat_body_copy_joints, self.handle, _abi.seat_joint_t,
                                JOINT_DTYPE)

    def influences(self, count=None):
        """(joints, weights): V x count arrays, largest weight first, padded
        with joint -1 and weight 0; count defaults to the stats' max_influences."""
        stats = self.stats()
        k = count or stats.max_influences
        n = stats.vertex_count
        joints = np.empty((n, k), np.int32)
        weights = np.empty((n, k), np.float64)
        written = ctypes.c_uint64()
        check(lib().seat_body_copy_influences(
            self.handle, k, joints.ctypes.data_as(ctypes.POINTER(ctypes.c_int32)),
            weights.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), n, ctypes.byref(written)))
        return joints, weights


class Importance(_Handle):
    """The importance map of a body (seat_importance_t)."""
    _destroy = "seat_importance_destroy"

    def summary(self):
        return _summary(lib().seat_importance_summary, self.handle,
                        _abi.seat_importance_summary_t)

    def pressure(self):
        """Pa per vertex, shape (V,)."""
        return copy_out(lib().seat_importance_copy_pressure, self.handle, 0, np.float64)

    def forces(self):
        return copy_out(lib().seat_importance_copy_forces, self.handle, 3, np.float64)

    def importance(self):
        return copy_out(lib().seat_importance_copy_importance, self.handle, 0, np.float64)


class Result(_Handle):
    """A fitted seat (seat_result_t): the grid (the control mesh), the faces
    outside it, planes and metrics."""
    _destroy = "seat_result_destroy"

    def grid_dims(self):
        """(rows, cols) of faces; the grid has (rows + 1) x (cols + 1) vertices."""
        rows, cols = ctypes.c_uint32(), ctypes.c_uint32()
        check(lib().seat_result_grid_dims(self.handle, ctypes.byref(rows), ctypes.byref(cols)))
        return rows.value, cols.value

    def vertices(self):
        return copy_out(lib().seat_result_copy_vertices, self.handle, 3, np.float64)

    def quads(self):
        return copy_out(lib().seat_result_copy_quads, self.handle, 4, np.uint32)

    def faces(self):
        """Structured array: kind, part, plane, column per grid face."""
        return copy_out_structs(lib().seat_result_copy_faces, self.handle, _abi.seat_face_t,
                                FACE_DTYPE)

    def planes(self):
        return copy_out_structs(lib().seat_result_copy_planes, self.handle, _abi.seat_plane_t,
                                PLANE_DTYPE)

    def extra_vertices(self):
        """Vertices of the faces outside the grid; their indices count on
        from the grid's."""
        return copy_out(lib().seat_result_copy_extra_vertices, self.handle, 3, np.float64)

    def extra_quads(self):
        return copy_out(lib().seat_result_copy_extra_quads, self.handle, 4, np.uint32)

    def extra_faces(self):
        return copy_out_structs(lib().seat_result_copy_extra_faces, self.handle,
                                _abi.seat_face_t, FACE_DTYPE)

    def metrics(self):
        """seat_metrics_t: support, shares, penetration, contact pressure, ..."""
        return _summary(lib().seat_result_metrics, self.handle, _abi.seat_metrics_t)


class Context(_Handle):
    """The library context: the error message, progress and cancel state.
    request_cancel() may be called from any thread while another runs a call."""
    _destroy = "seat_context_destroy"

    def __init__(self):
        desc = _abi.seat_context_desc_t()
        lib().seat_context_desc_init(ctypes.byref(desc))
        ptr = ctypes.POINTER(_abi.seat_context_t)()
        check(lib().seat_context_create(ctypes.byref(desc), ctypes.byref(ptr)))
        super().__init__(ptr)

    @property
    def last_error(self):
        return lib().seat_context_last_error(self.handle).decode("utf-8", "replace")

    def request_cancel(self):
        """Makes the call now running on this context return
        SEAT_ERR_CANCELLED (safe from any thread)."""
        check(lib().seat_context_request_cancel(self.handle))

    def manikin(self, params=None, **fields):
        """The built-in manikin: seat_manikin_params_t fields as keywords
        (stature_m, mass_kg, female, pose="upright", target_vertices, ...)."""
        p = params if params is not None else manikin_params(**fields)
        out = ctypes.POINTER(_abi.seat_body_t)()
        check(lib().seat_manikin_create(self.handle, ctypes.byref(p), ctypes.byref(out)),
              self.handle)
        return Body(out)

    def body(self, positions, triangles, skin_weights, joint_parents, joint_roles, joint_heads,
             joint_tails, normals=None, skin_joints=None, units_per_metre=0.0, up_axis=0,
             forward_axis=0, mass_kg=0.0):
        """A body from numpy arrays (seat_body_desc_t): positions (V, 3),
        triangles (T, 3), skin_weights (V, J) dense or (V, k) with skin_joints
        (V, k), joint_parents and joint_roles (J,), joint_heads and joint_tails
        (J, 3). float32/float64 and int32/uint32 arrays are read in place."""
        desc = _abi.seat_body_desc_t()
        lib().seat_body_desc_init(ctypes.byref(desc))
        keep = []
        weights = np.asarray(skin_weights)
        arrays = [("positions", positions, 3, np.float64),
                  ("normals", normals, 3, np.float64),
                  ("triangles", triangles, 3, np.uint32),
                  ("skin_weights", weights, weights.shape[1] if weights.ndim == 2 else 1,
                   np.float64),
                  ("skin_joints", skin_joints, weights.shape[1] if weights.ndim == 2 else 1,
                   np.int32),
                  ("joint_parents", joint_parents, 1, np.int32),
                  ("joint_roles", joint_roles, 1, np.int32),
                  ("joint_heads", joint_heads, 3, np.float64),
                  ("joint_tails", joint_tails, 3, np.float64)]
        for name, value, components, dtype in arrays:
            if value is not None:
                arr, a = view(value, components, dtype, name)
                setattr(desc, name, arr)
                keep.append(a)
        desc.units_per_metre = units_per_metre
        desc.up_axis = up_axis
        desc.forward_axis = forward_axis
        desc.mass_kg = mass_kg
        out = ctypes.POINTER(_abi.seat_body_t)()
        check(lib().seat_body_create(self.handle, ctypes.byref(desc), ctypes.byref(out)),
              self.handle)
        del keep
        return Body(out)

    def pose(self, rest, rotations, space=_abi.SEAT_ROTATION_LOCAL, root_translation=(0, 0, 0)):
        """seat_body_pose: rotations (J, 4) quaternions x, y, z, w or (J, 9)
        row-major matrices."""
        rot = np.asarray(rotations)
        arr, keep = view(rot, rot.shape[1] if rot.ndim == 2 else 4, np.float64, "rotations")
        p = _abi.seat_pose_t()
        lib().seat_pose_init(ctypes.byref(p))
        p.rotations = arr
        p.space = space
        p.root_translation[:] = list(root_translation)
        out = ctypes.POINTER(_abi.seat_body_t)()
        check(lib().seat_body_pose(self.handle, rest.handle, ctypes.byref(p), ctypes.byref(out)),
              self.handle)
        del keep
        return Body(out)

    def importance(self, body, params=None, progress=None, **fields):
        """seat_importance_compute; progress as for generate."""
        p = params if params is not None else importance_params(**fields)
        out = ctypes.POINTER(_abi.seat_importance_t)()
        self._run(progress, lambda: lib().seat_importance_compute(
            self.handle, body.handle, ctypes.byref(p), ctypes.byref(out)))
        return Importance(out)

    def generate(self, body, importance=None, params=None, progress=None, **fields):
        """seat_generate: the template seat fitted to the body. params is a
        generate_params() struct, or give its fields as keywords. progress,
        if given, is called as progress(stage, fraction) on this thread; a
        true return value cancels the call (SeatError SEAT_ERR_CANCELLED)."""
        p = params if params is not None else generate_params(**fields)
        out = ctypes.POINTER(_abi.seat_result_t)()
        self._run(progress, lambda: lib().seat_generate(
            self.handle, body.handle, importance.handle if importance else None, ctypes.byref(p),
            ctypes.byref(out)))
        return Result(out)

    def _run(self, progress, call):
        """Runs a call that reports progress. An exception in the callback
        cancels the call and is raised again after it returns."""
        raised = []

        def trampoline(user, stage, fraction):
            try:
                return 1 if progress(stage, fraction) else 0
            except BaseException as e:  # must not unwind through C frames
                raised.append(e)
                return 1

        fn = _abi.seat_progress_fn(trampoline) if progress else _abi.seat_progress_fn()
        check(lib().seat_context_set_progress(self.handle, fn, None), self.handle)
        try:
            status = call()
        finally:
            lib().seat_context_set_progress(self.handle, _abi.seat_progress_fn(), None)
        if raised:
            raise raised[0]
        check(status, self.handle)
