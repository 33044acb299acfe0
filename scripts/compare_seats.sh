#!/usr/bin/env bash
# Compares the seats of two builds, byte for byte: the OBJ (and its .mtl), the
# --json output without its times, the exit status and the message of
# `seat generate`, for every pose of the library in the five test shapes
# (tests/test_generate.c), in both template models, and for every body of a
# fixture folder. A refactor must report "0 differ".
#
# usage: scripts/compare_seats.sh OLD_BUILD NEW_BUILD [FIXTURE_DIR] [-- EXTRA ARGS]
#   OLD_BUILD, NEW_BUILD: CMake build folders (BUILD/apps/seat/seat and its
#   libseat.so.0 beside it in BUILD); FIXTURE_DIR defaults to ../shared/data/fixtures
#   when it exists. EXTRA ARGS go to every `seat generate`.
set -euo pipefail
[ $# -ge 2 ] || {
  sed -n '2,12p' "$0"
  exit 2
}
old=$(cd "$1" && pwd)
new=$(cd "$2" && pwd)
shift 2
fixtures=""
if [ $# -gt 0 ] && [ "$1" != "--" ]; then
  fixtures=$1
  shift
elif [ -d "$(dirname "$0")/../../shared/data/fixtures" ]; then
  fixtures=$(cd "$(dirname "$0")/../../shared/data/fixtures" && pwd)
fi
[ "${1:-}" = "--" ] && shift
extra=("$@")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# One body: run both builds in their own folder, compare what they wrote.
same=0 differ=0
compare() {
  local name=$1
  shift
  local side
  for side in old new; do
    local build=$old
    [ $side = new ] && build=$new
    mkdir -p "$work/$side"
    local rc=0
    (cd "$work/$side" && LD_LIBRARY_PATH="$build" "$build/apps/seat/seat" generate -o seat.obj \
      --json "$@" "${extra[@]}" >out.json 2>err.txt) || rc=$?
    echo "exit $rc" >>"$work/$side/err.txt"
  done
  # times_ms holds the only figures that may differ between identical runs;
  # a key only one build writes is a new output, not a changed seat, and the
  # version in the OBJ's first line is not the seat's.
  python3 - "$work/old" "$work/new" <<'EOF'
import json, os, re, sys
old, new = sys.argv[1], sys.argv[2]
def load(side):
    try:
        d = json.load(open(os.path.join(side, "out.json")))
    except Exception:
        return None
    d.pop("times_ms", None)
    d.get("outputs", {}).clear()
    return d
def common(a, b):
    if isinstance(a, dict) and isinstance(b, dict):
        keys = a.keys() & b.keys()
        pairs = {k: common(a[k], b[k]) for k in keys}
        return {k: p[0] for k, p in pairs.items()}, {k: p[1] for k, p in pairs.items()}
    return a, b
a, b = load(old), load(new)
if a is not None and b is not None:
    a, b = common(a, b)
    for side, d in ((old, a), (new, b)):
        json.dump(d, open(os.path.join(side, "out.json"), "w"), indent=1, sort_keys=True)
for side in (old, new):
    for name in ("seat.obj", "seat.mtl"):
        path = os.path.join(side, name)
        if os.path.exists(path):
            text = open(path).read()
            text = re.sub(r"written by seat [0-9.]+", "written by seat", text, count=1)
            open(path, "w").write(text)
EOF
  local ok=1 f
  for f in out.json err.txt seat.obj seat.mtl; do
    if [ -e "$work/old/$f" ] || [ -e "$work/new/$f" ]; then
      cmp -s "$work/old/$f" "$work/new/$f" || {
        ok=0
        echo "DIFFER $name: $f"
      }
    fi
  done
  if [ $ok = 1 ]; then same=$((same + 1)); else differ=$((differ + 1)); fi
  rm -rf "$work/old" "$work/new"
}

shapes=("0 1.75 75" "1 1.62 62" "0 1.95 100" "1 1.50 48" "0 1.70 110")
poses=$(LD_LIBRARY_PATH="$new" "$new/apps/seat/seat" body --list-poses | awk '{print $2}')
for model in advanced initial; do
  for pose in $poses; do
    for s in "${shapes[@]}"; do
      read -r sex stature mass <<<"$s"
      compare "$model $pose $sex/$stature/$mass" --model-variant "$model" --pose "$pose" \
        --sex "$sex" --stature "$stature" --mass "$mass"
    done
  done
done
if [ -n "$fixtures" ]; then
  for obj in "$fixtures"/*.obj; do
    compare "fixture $(basename "$obj" .obj)" --input "$obj" --skel "${obj%.obj}.skel.json"
  done
fi
echo "compare_seats: $((same + differ)) seats, $same identical, $differ differ"
[ $differ = 0 ]
