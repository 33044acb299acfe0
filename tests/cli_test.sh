#!/bin/sh
# The command-line tool end to end: the manikin written as OBJ, PLY and the
# fixture JSON and read back through the ABI, the pose list, and the exit
# codes and messages of bad input. Usage: cli_test.sh PATH/TO/seat
set -eu
seat=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "cli_test: $*" >&2; exit 1; }

"$seat" body --sex female --stature 1.65 --mass 60 --pose crossed_legs --vertices 3000 \
  -o "$work/body.obj" --png "$work/body.png" > "$work/made.txt"
for f in body.obj body.ply body.skel.json body.png; do test -s "$work/$f" || fail "no $f"; done
grep -q '^crossed_legs ' "$work/made.txt" || fail "no statistics row"
head -1 "$work/body.ply" | grep -q '^ply$' || fail "body.ply is not a PLY file"
grep -q 'property uchar red' "$work/body.ply" || fail "body.ply has no colours"

# the fixture round trip: the same vertex count, and the volume it states
"$seat" body --input "$work/body.obj" --skel "$work/body.skel.json" --check-volume > "$work/read.txt"
made=$(awk 'NR == 2 {print $2}' "$work/made.txt")
read=$(awk 'NR == 2 {print $2}' "$work/read.txt")
[ "$made" = "$read" ] || fail "wrote $made vertices, read back $read"

"$seat" body --json --vertices 3000 | grep -q '"max_influences": 4' || fail "--json lacks max_influences"
[ "$("$seat" body --list-poses | wc -l)" -eq 20 ] || fail "--list-poses does not list 20 poses"

set +e
"$seat" body --pose sitting_on_air > /dev/null 2> "$work/err.txt"; code=$?
set -e
[ $code -eq 2 ] || fail "unknown pose: exit $code, expected 2"
grep -q 'unknown pose "sitting_on_air"' "$work/err.txt" || fail "unknown pose: message"
set +e
"$seat" body --stature 0.3 > /dev/null 2> "$work/err.txt"; code=$?
set -e
[ $code -eq 1 ] || fail "stature 0.3: exit $code, expected 1"
grep -q 'SEAT_ERR_OUT_OF_RANGE: stature_m 0.3 is outside 1.4-2.1' "$work/err.txt" || fail "stature 0.3: message"

# seat pressure: the importance map of the manikin, its files and its errors
"$seat" pressure --vertices 3000 -o "$work/pressure.ply" --png "$work/pressure.png" > "$work/pressure.txt"
grep -q '^force residual N ' "$work/pressure.txt" || fail "pressure: no force residual"
test -s "$work/pressure.png" || fail "pressure: no picture"
head -1 "$work/pressure.ply" | grep -q '^ply$' || fail "pressure.ply is not a PLY file"
body_vertices=$("$seat" body --vertices 3000 | awk 'NR == 2 {print $2}')
ply_vertices=$(awk '$1 == "element" && $2 == "vertex" {print $3}' "$work/pressure.ply")
[ "$ply_vertices" = "$body_vertices" ] || fail "pressure.ply has $ply_vertices vertices, the body $body_vertices"
"$seat" pressure --vertices 3000 --frictionless --json | grep -q '"loaded_area_cm2"' \
  || fail "pressure --json lacks loaded_area_cm2"
rows=$("$seat" bench-pressure --vertices 3000 --repeat 1 | tail -n +5 | wc -l)
[ "$rows" -eq 20 ] || fail "bench-pressure prints $rows rows, not one a pose (20)"
set +e
"$seat" pressure --vertices 3000 --roles none > /dev/null 2> "$work/err.txt"; code=$?
set -e
[ $code -eq 1 ] || fail "pressure --roles none: exit $code, expected 1"
grep -q 'SEAT_ERR_UNSUPPORTABLE' "$work/err.txt" || fail "pressure --roles none: message"
echo "cli_test: all checks passed"
