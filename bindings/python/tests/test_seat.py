"""The Python wrapper on the built-in manikin and a fixture body: the seat, its
arrays, every error path with the library's message, progress and
cancellation from another thread. The same cases as bindings/csharp and
bindings/rust (docs/bindings.md, 'What each wrapper's tests cover')."""
import json
import os
import re
import subprocess
import sys
import threading

import numpy as np
import pytest

import seat
from conftest import REPO, fixtures_dir
from fixture_reader import read_fixture

FIXTURE = "male_75_17_f0"


def check_seat(result):
    """What holds for every seat: array shapes agree with the grid, indices
    stay in range, faces outside the grid count on from its vertices."""
    rows, cols = result.grid_dims()
    vertices, quads, faces = result.vertices(), result.quads(), result.faces()
    assert vertices.shape == ((rows + 1) * (cols + 1), 3)
    assert quads.shape == (rows * cols, 4) and len(faces) == rows * cols
    assert quads.max() < len(vertices)
    extra_v, extra_q, extra_f = result.extra_vertices(), result.extra_quads(), result.extra_faces()
    assert len(extra_q) == len(extra_f)
    if len(extra_q):
        assert extra_q.max() < len(vertices) + len(extra_v)
        assert (extra_f["column"] == -1).all()
    assert np.isfinite(vertices).all()
    return result.metrics()


def test_manikin_seat(ctx, manikin):
    result = ctx.generate(manikin)
    m = check_seat(result)
    # the 3 x 7 template with border and ground rings, refined once as the
    # weighted fitting's control mesh
    assert m.surface_status == seat.SEAT_SURFACE_FITTED
    assert result.grid_dims() == (22, 14)
    assert m.rows == 7 and m.validity == 0 and m.penetrating_vertices == 0
    assert m.optimize_status == seat.SEAT_OPTIMIZE_APPLIED
    assert 0.5 < m.supported_weight_share < 0.95
    assert 1000 < m.contact_peak_pressure_pa < 50000
    kinds = set(result.faces()["kind"])
    assert {seat.SEAT_FACE_SUPPORT, seat.SEAT_FACE_BORDER, seat.SEAT_FACE_GROUND} <= kinds
    assert len(result.planes()) > 0
    assert len(result.extra_quads()) == 0  # the advanced model has no faces outside the grid
    again = ctx.generate(manikin)
    assert again.vertices().tobytes() == result.vertices().tobytes()  # deterministic


def test_initial_model_has_armrests_outside_the_grid(ctx):
    body = ctx.manikin(pose="forearms_on_armrests")
    result = ctx.generate(body, model=seat.SEAT_MODEL_INITIAL)
    check_seat(result)
    kinds = sorted(result.extra_faces()["kind"])
    assert kinds.count(seat.SEAT_FACE_ARMREST) == 2
    assert kinds.count(seat.SEAT_FACE_CONNECTOR) == 2


def test_body_arrays_round_trip_in_place(ctx, manikin):
    """A body handed over as numpy views (a strided column slice, float32)
    equals the manikin it was copied from."""
    positions = manikin.positions()
    joints = manikin.joints()
    influence_joints, weights = manikin.influences()
    wide = np.zeros((len(positions), 5))
    wide[:, 1:4] = positions  # rows 40 bytes apart: read in place, not copied
    body = ctx.body(positions=wide[:, 1:4], triangles=manikin.triangles(),
                    skin_weights=weights.astype(np.float32), skin_joints=influence_joints,
                    joint_parents=joints["parent"], joint_roles=joints["role"],
                    joint_heads=joints["head"], joint_tails=joints["tail"], mass_kg=75)
    assert np.array_equal(body.positions(), positions)
    assert np.array_equal(body.triangles(), manikin.triangles())
    assert body.stats().vertex_count == manikin.stats().vertex_count
    assert abs(body.stats().volume - manikin.stats().volume) < 1e-12


def test_pose_moves_the_rest_body(ctx, manikin):
    """Identity rotations and a root translation move every vertex by it."""
    rotations = np.tile([0.0, 0.0, 0.0, 1.0], (len(manikin.joints()), 1))
    posed = ctx.pose(manikin, rotations, root_translation=(0.1, 0.0, 0.0))
    moved = posed.positions() - manikin.positions()
    assert np.allclose(moved, [0.1, 0.0, 0.0], atol=1e-12)


def test_importance_map(ctx, manikin):
    imp = ctx.importance(manikin)
    summary = imp.summary()
    n = manikin.stats().vertex_count
    assert imp.pressure().shape == (n,) and imp.forces().shape == (n, 3)
    assert summary.peak_pressure_pa == pytest.approx(imp.pressure().max())
    assert sum(summary.vertical_load_per_role_n) == pytest.approx(summary.body_weight_n, rel=1e-6)
    with_map = ctx.generate(manikin, importance=imp).metrics()
    assert with_map.supported_weight_share == ctx.generate(manikin).metrics().supported_weight_share


def test_progress_reports_every_stage_in_order(ctx, manikin):
    seen = []
    ctx.generate(manikin, progress=lambda stage, fraction: seen.append((stage, fraction)))
    stages = [s for s, _ in seen]
    # the order they run in: the weighted fitting (4) before the metrics (3)
    order = [0, 1, 2, 4, 3]
    assert [order[s] for s in stages] == sorted(order[s] for s in stages)
    assert set(stages) == {seat.SEAT_STAGE_IMPORTANCE, seat.SEAT_STAGE_FIT,
                           seat.SEAT_STAGE_OPTIMIZE, seat.SEAT_STAGE_WEIGHTED_FIT,
                           seat.SEAT_STAGE_METRICS}
    for stage in set(stages):
        fractions = [f for s, f in seen if s == stage]
        assert fractions == sorted(fractions) and fractions[0] == 0 and fractions[-1] == 1


def fixture_stem():
    folder = fixtures_dir()
    if folder is None:
        pytest.skip("no fixture bodies (../shared/data/fixtures or $SEAT_FIXTURES)")
    return os.path.join(folder, FIXTURE)


def test_fixture_body(ctx):
    fixture = read_fixture(fixture_stem())
    body = ctx.body(**fixture["arrays"])
    stats = body.stats()
    assert stats.vertex_count == fixture["vertex_count"] == 13380
    assert stats.triangle_count == fixture["triangle_count"]
    assert stats.volume == pytest.approx(fixture["volume_m3"], abs=1e-6)  # 6 decimals in the JSON
    m = check_seat(ctx.generate(body))
    assert m.validity == 0 and 0.3 < m.supported_weight_share < 0.95


def test_fixture_seat_equals_the_command_line_tools(ctx):
    """The fixture read here and by the C++ tool gives the same seat."""
    stem = fixture_stem()
    cli = os.environ.get("SEAT_CLI") or os.path.join(REPO, "build", "apps", "seat", "seat")
    if not os.path.exists(cli):
        pytest.skip("no command-line tool (build/apps/seat/seat or $SEAT_CLI)")
    out = subprocess.run([cli, "generate", stem, "-o", "", "--json"], capture_output=True,
                         text=True, check=True).stdout
    theirs = json.loads(out)["metrics"]
    ours = ctx.generate(ctx.body(**read_fixture(stem)["arrays"])).metrics()
    for name in ("supported_weight_share", "total_support", "support_fraction",
                 "supported_vertices", "contact_load_n"):
        assert getattr(ours, name) == theirs[name], name


def manikin_desc(body):
    joints = body.joints()
    influence_joints, weights = body.influences()
    return dict(positions=body.positions(), triangles=body.triangles(), skin_weights=weights,
                skin_joints=influence_joints, joint_parents=joints["parent"].copy(),
                joint_roles=joints["role"].copy(), joint_heads=joints["head"].copy(),
                joint_tails=joints["tail"].copy())


def changed(array, index, value):
    a = np.array(array)
    a[index] = value
    return a


# (label, what to change in the manikin's desc, status, a piece of the message)
BODY_ERRORS = [
    ("not finite", lambda d: dict(positions=changed(d["positions"], (5, 1), np.nan)),
     seat.SEAT_ERR_NOT_FINITE, "positions[5] is not finite"),
    ("zero normal", lambda d: dict(normals=changed(d["positions"] * 0 + 1, 7, 0)),
     seat.SEAT_ERR_ZERO_NORMAL, "normals[7] has zero length"),
    ("index", lambda d: dict(triangles=changed(d["triangles"], (3, 2), len(d["positions"]))),
     seat.SEAT_ERR_INDEX_OUT_OF_RANGE, "triangles[3][2]"),
    ("negative weight", lambda d: dict(skin_weights=changed(d["skin_weights"], (4, 0), -0.5)),
     seat.SEAT_ERR_NEGATIVE_WEIGHT, "skin_weights[4][0] = -0.5 is negative"),
    ("zero weight sum", lambda d: dict(skin_weights=changed(d["skin_weights"], 4, 0)),
     seat.SEAT_ERR_ZERO_WEIGHT_SUM, "skin_weights[4] sums to zero"),
    ("bad parent", lambda d: dict(joint_parents=changed(d["joint_parents"], 3, 99)),
     seat.SEAT_ERR_BAD_PARENT, "joint_parents[3] = 99"),
    ("cycle", lambda d: dict(joint_parents=changed(d["joint_parents"], 0, 2)),
     seat.SEAT_ERR_SKELETON_CYCLE, "is on a cycle"),
    ("bad role", lambda d: dict(joint_roles=changed(d["joint_roles"], 2, 77)),
     seat.SEAT_ERR_BAD_ROLE, "joint_roles[2] = 77"),
    ("missing role", lambda d: dict(joint_roles=changed(d["joint_roles"], 0, 0)),
     seat.SEAT_ERR_MISSING_ROLE, "required role pelvis"),
    ("scale", lambda d: dict(units_per_metre=0.001),
     seat.SEAT_ERR_BODY_SCALE, "set units_per_metre = 1"),
    ("rotated", lambda d: dict(forward_axis=seat.SEAT_AXIS_POS_X),
     seat.SEAT_ERR_ROTATED, "the body looks rotated"),
    ("inverted", lambda d: dict(triangles=d["triangles"][:, ::-1]),
     seat.SEAT_ERR_INVERTED_MESH, "wound clockwise"),
    ("count",
     lambda d: dict(skin_weights=d["skin_weights"][:-1], skin_joints=d["skin_joints"][:-1]),
     seat.SEAT_ERR_BAD_COUNT, "must equal positions.count"),
    ("array type", lambda d: dict(triangles=d["triangles"][:, :2]),
     seat.SEAT_ERR_BAD_ARRAY_TYPE, "triangles.components is 2"),
    ("argument", lambda d: dict(up_axis=9),
     seat.SEAT_ERR_INVALID_ARGUMENT, "up_axis 9 is not a SEAT_AXIS_* value"),
]


@pytest.mark.parametrize("label,change,status,message", BODY_ERRORS,
                         ids=[e[0] for e in BODY_ERRORS])
def test_body_errors(ctx, manikin, label, change, status, message):
    desc = manikin_desc(manikin)
    desc.update(change(desc))
    with pytest.raises(seat.SeatError) as e:
        ctx.body(**desc)
    assert (e.value.status, e.value.status_name) == (status, seat.status_name(status))
    assert message in e.value.message and message in str(e.value)
    assert ctx.last_error == e.value.message


CALL_ERRORS = [
    ("manikin out of range", lambda ctx, body: ctx.manikin(stature_m=3),
     seat.SEAT_ERR_OUT_OF_RANGE, "stature_m 3 is outside"),
    ("unsupported pose", lambda ctx, body: ctx.generate(ctx.manikin(pose="standing")),
     seat.SEAT_ERR_UNSUPPORTED_POSE, "no seat contact"),
    ("generate flags", lambda ctx, body: ctx.generate(body, flags=1 << 20),
     seat.SEAT_ERR_INVALID_ARGUMENT, "flags 0x100000"),
    ("unsupportable", lambda ctx, body: ctx.importance(body, supported_roles=seat.SEAT_ROLES_NONE),
     seat.SEAT_ERR_UNSUPPORTABLE, "no vertex may be supported"),
    ("no convergence", lambda ctx, body: ctx.importance(body, max_iterations=1),
     seat.SEAT_ERR_NO_CONVERGENCE, "reached max_iterations (1)"),
    ("cancelled by progress", lambda ctx, body: ctx.generate(body, progress=lambda s, f: True),
     seat.SEAT_ERR_CANCELLED, "cancelled by the progress callback"),
    ("pose rotations", lambda ctx, body: ctx.pose(body, np.zeros((3, 4))),
     seat.SEAT_ERR_BAD_COUNT, "rotations"),
]


@pytest.mark.parametrize("label,call,status,message", CALL_ERRORS,
                         ids=[e[0] for e in CALL_ERRORS])
def test_call_errors(ctx, manikin, label, call, status, message):
    with pytest.raises(seat.SeatError) as e:
        call(ctx, manikin)
    assert e.value.status == status and e.value.status_name == seat.status_name(status)
    assert message in e.value.message


def test_every_status_has_its_name():
    codes = {v: k for k, v in vars(seat).items() if k.startswith("SEAT_ERR_")}
    assert len(codes) == 27
    for code, name in codes.items():
        assert seat.SeatError(code, "m").status_name == name
    assert seat.SeatError(999, "m").status_name == "SEAT_ERR_UNKNOWN"


def test_wrapper_errors(ctx, manikin):
    desc = manikin_desc(manikin)
    desc["positions"] = desc["positions"].ravel()[:-1]
    with pytest.raises(ValueError, match="positions: .* not rows of 3"):
        ctx.body(**desc)
    with pytest.raises(TypeError, match="no field 'statue_m'"):
        ctx.manikin(statue_m=1.8)
    with pytest.raises(ValueError, match="unknown pose"):
        ctx.manikin(pose="lotus")
    result = ctx.generate(manikin)
    result.close()
    with pytest.raises(ValueError, match="Result is closed"):
        result.vertices()


def test_callback_exception_is_raised_after_the_call(ctx, manikin):
    def progress(stage, fraction):
        raise KeyError("from the callback")
    with pytest.raises(KeyError, match="from the callback"):
        ctx.generate(manikin, progress=progress)
    assert ctx.generate(manikin).metrics().rows == 7  # the context still works


def test_cancel_from_another_thread(ctx, manikin):
    """The other thread cancels while the optimisation runs: the progress
    callback waits until it has, so the test does not depend on timing."""
    started, sent = threading.Event(), threading.Event()

    def progress(stage, fraction):
        if stage == seat.SEAT_STAGE_OPTIMIZE and not started.is_set():
            started.set()
            assert sent.wait(10)

    def canceller():
        assert started.wait(10)
        ctx.request_cancel()
        sent.set()

    thread = threading.Thread(target=canceller)
    thread.start()
    with pytest.raises(seat.SeatError) as e:
        ctx.generate(manikin, progress=progress)
    thread.join()
    assert e.value.status == seat.SEAT_ERR_CANCELLED
    assert "cancel" in e.value.message
    assert ctx.generate(manikin).metrics().rows == 7  # the request does not outlive its call


def test_readme_example_runs():
    """bindings/python/examples/readme.py is the README's Python example
    (scripts/check_readme_examples.py checks that they are the same text)."""
    path = os.path.join(REPO, "bindings", "python", "examples", "readme.py")
    out = subprocess.run([sys.executable, path], capture_output=True, text=True, check=True).stdout
    match = re.fullmatch(r"supported share of body weight: (\d+\.\d) %\n", out)
    assert match, out
    with seat.Context() as ctx:
        share = ctx.generate(ctx.manikin(stature_m=1.75, mass_kg=75)).metrics()
    assert float(match.group(1)) == round(100 * share.supported_weight_share, 1)
