"""The Dask population example on a small population: a LocalCluster of two
worker processes, each with its own context, gives one table whose rows are
the seats this process fits to the same members."""
import importlib.util
import math
import os
import sys

import pytest

import seat
from conftest import REPO

pytest.importorskip("distributed")
_spec = importlib.util.spec_from_file_location(
    "population", os.path.join(REPO, "bindings", "python", "examples", "population.py"))
population = importlib.util.module_from_spec(_spec)
sys.modules["population"] = population  # so its functions travel to the workers by value
_spec.loader.exec_module(population)


def test_population_on_two_worker_processes(tmp_path):
    poses = [seat.SEAT_POSE_UPRIGHT, seat.SEAT_POSE_STANDING, seat.SEAT_POSE_RECLINED_110]
    members = population.population([1.6, 1.8], [70.0], [0.0], poses)
    rows, wall = population.seat_population(members, workers=2, batch=2)
    assert [r["member"] for r in rows] == list(range(6)) and wall > 0
    with seat.Context() as ctx:
        for row, member in zip(rows, members):
            here = population.seat_one(ctx, member)
            assert row["status"] == here["status"]
            if row["status"] == "ok":
                assert row["supported_weight_share"] == here["supported_weight_share"]
                assert 0 < row["supported_weight_share"] < 1 and row["rows"] >= 4
            else:
                assert math.isnan(row["supported_weight_share"])
            assert row["seconds"] > 0
    standing = [r["status"] for r in rows if r["pose"] == "standing"]
    assert standing == ["SEAT_ERR_UNSUPPORTED_POSE"] * 2
    path = tmp_path / "table.csv"
    population.write_csv(rows, str(path))
    assert len(path.read_text().splitlines()) == 7
