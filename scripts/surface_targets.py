#!/usr/bin/env python3
"""The weighted fitting's targets per body (docs/subdivide.md, "Targets"): seats every body
with the CLI, then measures each smooth seat with the library's own elastic bed (the CLI's
--json) and with the independent checks ../shared/tools/bed_check.py (default stiffness) and
seat_check.py --softness 0.03, and prints one row per body and the medians and worst values
against the targets.

usage: scripts/surface_targets.py SEAT_CLI TOOLS_DIR OUT_DIR [--poses] [--shapes all|default]
           [--fixtures DIR] [--bvh-dir DIR] [--only TEXT] [--extra "ARGS"] [--jobs N] [--json FILE]

Bodies: --poses takes the library poses (the five test shapes with --shapes all), each written
with `seat generate --body-out` so the checks read the same body; --fixtures every posed
fixture (rest poses left out); --bvh-dir every frame of every clip, as bench-generate --data.
Unsupported poses are listed and left out of the figures.
"""
import argparse, concurrent.futures, json, os, statistics, subprocess, sys

POSES = ["upright", "reclined_100", "reclined_110", "reclined_120", "legs_on_footrest",
         "asymmetric_legs", "one_leg_stretched", "hands_on_lap", "forearms_on_armrests",
         "slouched", "crossed_legs", "ankle_on_knee", "lean_forward_elbows_on_knees",
         "lean_forward_no_back", "sideways", "feet_tucked_under", "high_stool_dangling",
         "half_standing_wall", "chaise_lying_back", "standing"]
SHAPES = [("m1.75/75", "male", 1.75, 75), ("f1.62/62", "female", 1.62, 62),
          ("m1.95/100", "male", 1.95, 100), ("f1.50/48", "female", 1.50, 48),
          ("m1.70/110", "male", 1.70, 110)]


def bvh_frames(path):
    with open(path) as f:
        for line in f:
            if line.strip().startswith("Frames:"):
                return int(line.split()[1])
    return 0


def bodies(a):
    out = []
    if a.poses:
        shapes = SHAPES if a.shapes == "all" else SHAPES[:1]
        for label, sex, stature, mass in shapes:
            for p in POSES:
                name = f"{p}@{label.replace('/', '_')}"
                out.append((name, ["--pose", p, "--sex", sex, "--stature", str(stature),
                                   "--mass", str(mass)], None))
    if a.fixtures:
        for f in sorted(os.listdir(a.fixtures)):
            if f.endswith(".obj") and "_rest" not in f:
                stem = os.path.join(a.fixtures, f[:-4])
                out.append((f[:-4], ["--input", stem + ".obj", "--skel", stem + ".skel.json"], stem))
    if a.bvh_dir:
        for f in sorted(os.listdir(a.bvh_dir)):
            if f.endswith(".bvh"):
                for k in range(bvh_frames(os.path.join(a.bvh_dir, f))):
                    out.append((f"{f}:{k}", ["--bvh", os.path.join(a.bvh_dir, f), "--frame", str(k)], None))
    return [b for b in out if a.only in b[0]]


def run_json(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True)
    try:
        return json.loads(p.stdout), p
    except Exception:
        return None, p


def judge(a, body):
    name, args, stem = body
    safe = name.replace(":", "_").replace("/", "_")
    seat = os.path.join(a.out, safe + ".seat.obj")
    cmd = [a.seat, "generate"] + args + ["-o", seat, "--json"] + a.extra.split()
    if stem is None:
        stem = os.path.join(a.out, safe + ".body")
        cmd += ["--body-out", stem]
    gen, p = run_json(cmd)
    row = {"name": name, "exit": p.returncode}
    if gen is None or p.returncode != 0:
        row["status"] = (p.stderr.strip().splitlines() or ["?"])[-1][:80]
        return row
    m, w = gen["metrics"], gen.get("weighted_fitting", {})
    row.update({"status": w.get("status", "?"), "lib_sink": m["contact_sink_mm"],
                "lib_mean": m["contact_mean_pressure_kpa"], "lib_peak": m["contact_peak_pressure_kpa"],
                "lib_pan": m["contact_load_share"]["seat_pan"], "lib_back": m["contact_load_share"]["back"],
                "lib_feet": m["contact_load_share"]["feet"], "lib_valid": gen["validity"]["valid"],
                "lib_pen": m["penetrating_vertices"], "gen_ms": gen["times_ms"]["generate"]})
    tools = a.tools
    bed, _ = run_json([sys.executable, os.path.join(tools, "bed_check.py"), "--body", stem + ".obj",
                       "--skel", stem + ".skel.json", "--seat", seat, "--json"])
    if bed and bed.get("carried"):
        ls = bed["load_share"]
        row.update({"chk_sink": bed["sink_mm"], "chk_mean": bed["mean_kpa"], "chk_peak": bed["peak_kpa"],
                    "chk_pan": ls.get("seat_pan", 0), "chk_back": ls.get("back", 0), "chk_feet": ls.get("feet", 0)})
    elif bed:
        row["chk_carried"] = False
    chk, _ = run_json([sys.executable, os.path.join(tools, "seat_check.py"), "--body", stem + ".obj",
                       "--skel", stem + ".skel.json", "--seat", seat, "--json", "--softness", "0.03"])
    if chk:
        row.update({"chk_valid": chk["seat_mesh"]["valid"],
                    "chk_selfx": chk["seat_mesh"]["self_intersecting_triangle_pairs"],
                    "chk_pen": chk["penetration"]["penetrating_vertices"],
                    "chk_share": chk["support"]["supported_vertical_share_of_weight"]})
    return row


def fmt(v, spec):
    return "-" if v is None else format(v, spec)


def summary(rows, key, agg):
    vals = [r[key] for r in rows if r.get(key) is not None]
    if not vals:
        return None
    return {"median": statistics.median(vals), "max": max(vals), "min": min(vals)}[agg]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("seat")
    ap.add_argument("tools")
    ap.add_argument("out")
    ap.add_argument("--poses", action="store_true")
    ap.add_argument("--shapes", default="all", choices=["all", "default"])
    ap.add_argument("--fixtures", default="")
    ap.add_argument("--bvh-dir", default="")
    ap.add_argument("--only", default="")
    ap.add_argument("--extra", default="")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--json", default="")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    todo = bodies(a)
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        rows = list(pool.map(lambda b: judge(a, b), todo))
    cols = [("lib_sink", ".1f"), ("lib_mean", ".2f"), ("lib_peak", ".2f"), ("lib_pan", ".2f"),
            ("lib_back", ".2f"), ("lib_feet", ".2f"), ("chk_sink", ".1f"), ("chk_mean", ".2f"),
            ("chk_peak", ".2f"), ("chk_pan", ".2f"), ("chk_back", ".2f"), ("chk_feet", ".2f"),
            ("chk_valid", ""), ("chk_selfx", "d"), ("chk_pen", "d"), ("chk_share", ".2f")]
    print("| body | surface | " + " | ".join(c for c, _ in cols) + " |")
    print("|" + "---|" * (len(cols) + 2))
    seated = [r for r in rows if r.get("exit") == 0]
    for r in rows:
        if r.get("exit") != 0:
            print(f"| {r['name']} | {r.get('status')} |" + " |" * len(cols))
            continue
        cells = [fmt(r.get(c), f) if f else str(r.get(c, "-")) for c, f in cols]
        print(f"| {r['name']} | {r['status']} | " + " | ".join(cells) + " |")
    for r in seated:
        for p in ("lib", "chk"):
            if r.get(p + "_pan") is not None:
                r[p + "_panback"] = r[p + "_pan"] + r[p + "_back"]
    print(f"\n{len(rows)} bodies, {len(seated)} seated")
    checks = [("sink median <= 15 mm", "sink", "median", lambda v: v <= 15),
              ("sink worst <= 25 mm", "sink", "max", lambda v: v <= 25),
              ("peak worst <= 6.7 kPa", "peak", "max", lambda v: v <= 6.7),
              ("mean median <= 2.4 kPa", "mean", "median", lambda v: v <= 2.4),
              ("feet worst <= 25 %", "feet", "max", lambda v: v <= 0.25),
              ("pan + back worst >= 70 %", "panback", "min", lambda v: v >= 0.70)]
    for label, key, agg, ok in checks:
        lib, chk = summary(seated, "lib_" + key, agg), summary(seated, "chk_" + key, agg)
        print(f"{label:28s} library {fmt(lib, '.3g'):>7s} {'ok' if lib is not None and ok(lib) else 'MISSED'}"
              f"   bed_check {fmt(chk, '.3g'):>7s} {'ok' if chk is not None and ok(chk) else 'MISSED'}")
    within = sum(1 for r in seated if r.get("chk_peak") is not None and r["chk_peak"] <= 6.7)
    print(f"peak <= 6.7 kPa (bed_check): {within} of {len(seated)} bodies")
    valid = sum(1 for r in seated if r.get("chk_valid"))
    selfx = sum(r.get("chk_selfx") or 0 for r in seated)
    pen = sum(r.get("chk_pen") or 0 for r in seated)
    share = summary(seated, "chk_share", "median")
    print(f"seat_check --softness 0.03: valid {valid} of {len(seated)}; self-intersecting pairs {selfx}; "
          f"penetrating vertices {pen}; vertical share median {fmt(share, '.3f')} (target 0.60)")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
