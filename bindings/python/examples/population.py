#!/usr/bin/env python3
"""Seats a population on a Dask cluster: a grid of statures, masses and sexes
times the library's poses, each seat fitted to the built-in manikin. Every
worker owns one seat.Context (a worker plugin makes it when the worker
starts); the rows come back into one table: status, supported share of body
weight, peak contact pressure and the time each seat took on its worker.

  population.py --workers 2                      a LocalCluster of 2 processes
  population.py --scheduler tcp://host:8786      an existing (multi-machine) cluster;
                                                 its workers need `seat` and libseat
  population.py --cli build/apps/seat/seat       also time the C command-line tool
                                                 (`seat generate`) on the same population
"""
import argparse
import csv
import itertools
import os
import subprocess
import sys
import time

import seat

DEFAULT_STATURES = "1.55,1.70,1.85,2.00"
DEFAULT_MASSES = "55,75,95"


class SeatContextPlugin:
    """A Dask worker plugin: one seat.Context per worker process, made when the
    worker starts and closed when it stops (a context is used by one thread at
    a time, so the workers run one thread each)."""
    name = "seat-context"

    def setup(self, worker):
        worker.seat_context = seat.Context()

    def teardown(self, worker):
        worker.seat_context.close()


def population(statures, masses, sexes, poses):
    keys = ("stature_m", "mass_kg", "female", "pose")
    return [dict(zip(keys, m), member=i)
            for i, m in enumerate(itertools.product(statures, masses, sexes, poses))]


def seat_one(ctx, member):
    """One row of the table: the member and its seat's figures."""
    start = time.perf_counter()
    row = dict(member, pose=seat.pose_name(member["pose"]), status="ok", rows=0,
               supported_weight_share=float("nan"), peak_pressure_kpa=float("nan"))
    try:
        body = ctx.manikin(stature_m=member["stature_m"], mass_kg=member["mass_kg"],
                           female=member["female"], pose=member["pose"])
        with body, ctx.generate(body) as result:
            m = result.metrics()
            row.update(rows=m.rows, supported_weight_share=m.supported_weight_share,
                       peak_pressure_kpa=m.contact_peak_pressure_pa / 1000)
    except seat.SeatError as e:
        row["status"] = e.status_name
    row["seconds"] = time.perf_counter() - start
    return row


def seat_batch(members):
    """A task: several members, on the context of the worker that runs it."""
    from distributed import get_worker
    ctx = get_worker().seat_context
    return [seat_one(ctx, m) for m in members]


def run_on_dask(client, members, batch):
    if __name__ != "__main__":  # imported (by the tests): workers cannot import this file
        import cloudpickle
        cloudpickle.register_pickle_by_value(sys.modules[__name__])
    client.register_worker_plugin(SeatContextPlugin(), name=SeatContextPlugin.name)
    batches = [members[i:i + batch] for i in range(0, len(members), batch)]
    start = time.perf_counter()
    futures = client.map(seat_batch, batches, pure=False)
    rows = [row for part in client.gather(futures) for row in part]
    wall = time.perf_counter() - start
    return sorted(rows, key=lambda r: r["member"]), wall


def seat_population(members, workers=1, scheduler=None, batch=4):
    """(rows, wall seconds) for the population on a new LocalCluster of
    `workers` processes, or on the cluster at `scheduler`."""
    from distributed import Client, LocalCluster
    if scheduler:
        with Client(scheduler) as client:
            return run_on_dask(client, members, batch)
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        client.wait_for_workers(workers)
        return run_on_dask(client, members, batch)


def time_cli(cli, members):
    """Seats per second of `seat generate` (one process a seat, no output
    file) on the same members, one after another."""
    start = time.perf_counter()
    for m in members:
        subprocess.run([cli, "generate", "--stature", str(m["stature_m"]), "--mass",
                        str(m["mass_kg"]), "--sex", str(m["female"]), "--pose",
                        seat.pose_name(m["pose"]), "-o", ""],
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start


COLUMNS = [("member", "%6d"), ("stature_m", "%9.2f"), ("mass_kg", "%7.0f"), ("female", "%6g"),
           ("pose", "%-30s"), ("status", "%-26s"), ("rows", "%4d"),
           ("supported_weight_share", "%22.3f"), ("peak_pressure_kpa", "%17.2f"),
           ("seconds", "%8.4f")]


def print_table(rows, out=sys.stdout):
    header = []
    for name, fmt in COLUMNS:
        width = int("".join(c for c in fmt.split(".")[0] if c.isdigit()) or len(name))
        header.append(name.rjust(width) if "-" not in fmt else name.ljust(width))
    print(" ".join(header), file=out)
    for r in rows:
        print(" ".join(fmt % r[name] for name, fmt in COLUMNS), file=out)


def write_csv(rows, path):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=[name for name, _ in COLUMNS])
        w.writeheader()
        for r in rows:
            w.writerow({name: r[name] for name, _ in COLUMNS})


def floats(text):
    return [float(x) for x in text.split(",")]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--statures", type=floats, default=floats(DEFAULT_STATURES))
    ap.add_argument("--masses", type=floats, default=floats(DEFAULT_MASSES))
    ap.add_argument("--sexes", type=floats, default=[0.0, 1.0], help="0 male .. 1 female")
    ap.add_argument("--poses", default="all", help="comma-separated pose names, or all")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes")
    ap.add_argument("--scheduler", help="address of an existing Dask scheduler")
    ap.add_argument("--batch", type=int, default=4, help="members per Dask task")
    ap.add_argument("--csv", help="write the table here")
    ap.add_argument("--quiet", action="store_true", help="print the summary only")
    ap.add_argument("--cli", help="also time this `seat` command-line tool on the population")
    args = ap.parse_args()
    poses = list(range(seat.SEAT_POSE_COUNT)) if args.poses == "all" else args.poses.split(",")
    poses = [seat.manikin_params(pose=p).pose for p in poses]
    members = population(args.statures, args.masses, args.sexes, poses)
    rows, wall = seat_population(members, args.workers, args.scheduler, args.batch)
    if not args.quiet:
        print_table(rows)
    if args.csv:
        write_csv(rows, args.csv)
    seated = sum(r["status"] == "ok" for r in rows)
    where = args.scheduler or "LocalCluster of %d worker processes" % args.workers
    print("%d seats (%d seated) on %s: %.2f s, %.1f seats/s, %.1f ms a seat on its worker"
          % (len(rows), seated, where, wall, len(rows) / wall,
             1000 * sum(r["seconds"] for r in rows) / len(rows)))
    if args.cli:
        cli_wall = time_cli(args.cli, members)
        print("%s generate, one process a seat: %.2f s, %.1f seats/s"
              % (os.path.basename(args.cli), cli_wall, len(members) / cli_wall))
    return 0


if __name__ == "__main__":
    sys.exit(main())
