"""Reads a body in the fixture format (data README section 7: NAME.obj with
v, vn and f a//a lines, 1-based; NAME.skel.json with the joints and up to four
weighted influences a vertex) into the arrays Context.body takes."""
import json

import numpy as np

import seat

INFLUENCES = 4


def read_fixture(stem):
    positions, normals, triangles = [], [], []
    with open(stem + ".obj") as f:
        for line in f:
            kind, _, rest = line.partition(" ")
            if kind == "v":
                positions.append([float(x) for x in rest.split()])
            elif kind == "vn":
                normals.append([float(x) for x in rest.split()])
            elif kind == "f":
                triangles.append([int(c.split("/")[0]) - 1 for c in rest.split()])
    with open(stem + ".skel.json") as f:
        skel = json.load(f)
    roles = {seat.role_name(r): r for r in range(seat.SEAT_ROLE_COUNT)}
    joints = skel["joints"]
    rows = skel["weights"]
    # float32, as the command-line tool reads them, so both give the same seat
    weights = np.zeros((len(positions), INFLUENCES), np.float32)
    influence_joints = np.full((len(positions), INFLUENCES), -1, np.int32)
    for v, (js, ws) in enumerate(zip(rows["joint_indices"], rows["joint_weights"])):
        influence_joints[v, :len(js)] = js
        weights[v, :len(ws)] = ws
    return dict(
        arrays=dict(positions=np.array(positions), normals=np.array(normals),
                    triangles=np.array(triangles, np.uint32), skin_weights=weights,
                    skin_joints=influence_joints,
                    joint_parents=np.array([j["parent"] for j in joints], np.int32),
                    joint_roles=np.array([roles[j["role"]] for j in joints], np.int32),
                    joint_heads=np.array([j["head"] for j in joints]),
                    joint_tails=np.array([j["tail"] for j in joints])),
        vertex_count=skel["vertex_count"], triangle_count=skel["triangle_count"],
        volume_m3=skel["volume_m3"])
