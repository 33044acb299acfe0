#!/bin/sh
# The command-line tool end to end: the manikin written as OBJ, PLY and the
# fixture JSON and read back through the ABI, the pose list, the importance
# map, the template seat (its OBJ, JSON, fixture and glTF round trips, its
# .glb and printable STL), and the exit codes and messages of bad input.
# Usage: cli_test.sh PATH/TO/seat
set -eu
seat=$1
case $seat in */*) seat=$(cd "$(dirname "$seat")" && pwd)/$(basename "$seat") ;; esac  # some checks cd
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
# seat generate: the template seat on the default manikin, its files, JSON and exit codes
(cd "$work" && "$seat" generate > generate.txt) || fail "generate: exit $?"
test -s "$work/seat.obj" || fail "generate: no seat.obj"
head -1 "$work/seat.obj" | grep -q '^# seat generate' || fail "seat.obj lacks its header"
grep -q '^usemtl support' "$work/seat.obj" || fail "seat.obj has no support faces"
grep -q '^supported weight share ' "$work/generate.txt" || fail "generate: no weight share line"
"$seat" generate --json -o "" > "$work/generate.json"
# the number of faces of the smooth surface seat.obj holds, rows x cols,
# from --json
faces_in_json() {
  if command -v python3 > /dev/null 2>&1; then
    python3 -c 'import json, sys; g = json.load(sys.stdin)["surface"]; print(g["rows"] * g["cols"])' < "$1"
  else
    sed -n '/"surface"/,/}/s/^ *"faces": \([0-9]*\),*$/\1/p' "$1"
  fi
}
faces=$(faces_in_json "$work/generate.json")
[ -n "$faces" ] && [ "$faces" -gt 0 ] || fail "generate --json: no grid"
obj_faces=$(grep -c '^f ' "$work/seat.obj")
[ "$obj_faces" -eq "$faces" ] || fail "seat.obj has $obj_faces faces, --json says the surface's rows x cols = $faces"
# the control mesh: --cage-out, rows x cols of "grid"; --no-weighted-fitting:
# the surface is the control mesh itself
"$seat" generate --json -o "" --cage-out "$work/cage.obj" > "$work/cage.json" ||
  fail "generate --cage-out: exit $?"
grid_faces=$(python3 -c 'import json, sys; g = json.load(sys.stdin)["grid"]; print(g["rows"] * g["cols"])' < "$work/cage.json")
[ "$(grep -c '^f ' "$work/cage.obj")" -eq "$grid_faces" ] || fail "cage.obj is not the grid's $grid_faces faces"
"$seat" generate --json -o "" --no-weighted-fitting > "$work/plain.json" ||
  fail "generate --no-weighted-fitting: exit $?"
grep -q '"status": "off"' "$work/plain.json" || fail "--no-weighted-fitting: the stage ran"
# the initial model's armrests: faces outside the grid, in the OBJ after it
"$seat" generate --pose forearms_on_armrests --model-variant initial --json -o "$work/initial.obj" \
  > "$work/initial.json" || fail "generate --model-variant initial: exit $?"
extra=$(sed -n 's/^ *"extra_faces": \([0-9]*\),*$/\1/p' "$work/initial.json")
[ "$extra" = 4 ] || fail "initial model: $extra faces outside the grid, expected 4 (two armrests, two connectors)"
obj_faces=$(grep -c '^f ' "$work/initial.obj")
[ "$obj_faces" -eq $(($(faces_in_json "$work/initial.json") + 4)) ] || fail "initial.obj has $obj_faces faces"
grep -q '^g armrest' "$work/initial.obj" || fail "initial.obj has no armrest group"
set +e
"$seat" generate --vertices 10 > /dev/null 2> "$work/err.txt"; code=$?
set -e
[ $code -ne 0 ] || fail "generate --vertices 10: exit 0"
grep -q 'SEAT_ERR_OUT_OF_RANGE: target_vertices' "$work/err.txt" || fail "generate --vertices 10: message"
set +e
"$seat" generate --model-variant fancy > /dev/null 2> "$work/err.txt"; code=$?
set -e
[ $code -eq 2 ] || fail "generate --model-variant fancy: exit $code, expected 2"
set +e
# A device as the destination is written in place, not replaced by a file.
mkfifo "$work/pipe"
timeout 120 cat "$work/pipe" > "$work/piped.obj" &
reader=$!
"$seat" generate --vertices 3000 -o "$work/pipe" > /dev/null || fail "generate -o PIPE failed"
if [ ! -p "$work/pipe" ]; then
  kill "$reader" 2> /dev/null
  fail "generate -o PIPE replaced the pipe with a file"
fi
wait "$reader"
grep -q '^f ' "$work/piped.obj" || fail "generate -o PIPE: no faces came through the pipe"
[ ! -e "$work/pipe.mtl" ] || fail "generate -o PIPE wrote a material file beside the pipe"
"$seat" generate --pose standing -o "" > /dev/null 2> "$work/err.txt"; code=$?
set -e
[ $code -eq 3 ] || fail "generate --pose standing: exit $code, expected 3"
grep -q 'SEAT_ERR_UNSUPPORTED_POSE' "$work/err.txt" || fail "generate --pose standing: status"
grep -q 'no seat contact' "$work/err.txt" || fail "generate --pose standing: reason"

# --bone aims a bone of the manikin, --floor-height lowers the floor
"$seat" generate --bone shin_l=-1,0,0 --bone shin_r=-1,0,0 --floor-height -0.3 --json -o "" \
  > "$work/bone.json" || fail "generate --bone --floor-height: exit $?"
grep -q '"leg_rest": true' "$work/bone.json" || fail "generate --bone: the shins are not stretched out"
set +e
"$seat" generate --bone shank_l=1,0,0 > /dev/null 2> "$work/err.txt"; code=$?
set -e
[ $code -eq 2 ] || fail "generate --bone shank_l: exit $code, expected 2"
grep -q 'expected ROLE=X,Y,Z' "$work/err.txt" || fail "generate --bone shank_l: message"

# --body-out writes the posed body as a fixture; the seat fitted to it has the same grid
"$seat" generate --body-out "$work/posed" --json -o "" > "$work/posed.json"
test -s "$work/posed.obj" && test -s "$work/posed.skel.json" || fail "generate --body-out: no fixture"
"$seat" body "$work/posed" --check-volume > /dev/null || fail "generate --body-out: unreadable fixture"
"$seat" generate "$work/posed" --json -o "" > "$work/reread.json"
[ "$(faces_in_json "$work/posed.json")" = "$(faces_in_json "$work/reread.json")" ] \
  || fail "generate --body-out: the fixture gives another grid"

# a rigged glTF (the manikin with Mixamo bone names) through assimp
"$seat" body --gltf "$work/manikin.gltf" > /dev/null
"$seat" generate --model "$work/manikin.gltf" --json -o "" > "$work/gltf.json" || fail "generate --model: exit $?"
[ "$(faces_in_json "$work/gltf.json")" -gt 0 ] || fail "generate --model: no grid"
sed 's/mixamorig:LeftFoot"/mixamorig:LeftPaw"/' "$work/manikin.gltf" > "$work/pawed.gltf"
set +e
"$seat" generate --model "$work/pawed.gltf" -o "" > /dev/null 2> "$work/err.txt"; code=$?
set -e
[ $code -eq 1 ] || fail "generate --model without a left foot: exit $code, expected 1"
grep -q 'required roles foot_l' "$work/err.txt" || fail "generate --model without a left foot: message"
grep -q 'mixamorig:LeftPaw' "$work/err.txt" || fail "generate --model: unmapped bones not listed"

# the files people open (docs/viewer.md, docs/solid.md): the README's main
# command with --glb, the printable solid, and bad input, which leaves no file
(cd "$work" && "$seat" generate -o main.obj --png main.png --glb main.glb > /dev/null) \
  || fail "generate --glb: exit $?"
for f in main.obj main.png main.glb; do test -s "$work/$f" || fail "the main command wrote no $f"; done
[ "$(head -c 4 "$work/main.glb")" = glTF ] || fail "main.glb is not a glTF binary"
"$seat" generate -o "" --glb "$work/again.glb" > /dev/null
cmp -s "$work/main.glb" "$work/again.glb" || fail "generate --glb: not the same bytes twice"
# the template grid's solid (a fitted surface's tightest bend limits its
# thickness: docs/subdivide.md, "Known gaps")
"$seat" generate -o "" --no-weighted-fitting --stl "$work/seat.stl" --thickness 8 --json > "$work/solid.json"
json_field() {  # the last "NAME": NUMBER of a JSON file (the solid comes last)
  sed -n "s/^ *\"$2\": \([-0-9.e+]*\),*\$/\1/p" "$1" | tail -1
}
triangles=$(json_field "$work/solid.json" triangles)
[ -n "$triangles" ] && [ "$triangles" -gt 100 ] || fail "--stl --json: no solid triangles"
[ "$(wc -c < "$work/seat.stl")" -eq $((84 + 50 * triangles)) ] || fail "seat.stl is not $triangles triangles of binary STL"
[ "$(json_field "$work/solid.json" thickness_mm)" = 8.0 ] || fail "--thickness 8: the solid is not 8 mm"
volume=$(json_field "$work/solid.json" volume_cm3)
awk -v v="$volume" 'BEGIN { exit !(v > 1000 && v < 100000) }' || fail "the solid's volume is $volume cm3"
grep -q '"bbox_min_mm"' "$work/solid.json" || fail "--stl --json: no bounding box"
for bad in 0 nan -1 abc; do
  set +e
  "$seat" generate -o "$work/bad.obj" --stl "$work/bad.stl" --thickness "$bad" > /dev/null 2> "$work/err.txt"; code=$?
  set -e
  [ $code -eq 2 ] || fail "--thickness $bad: exit $code, expected 2"
  grep -q 'must be a positive number of millimetres' "$work/err.txt" || fail "--thickness $bad: message"
done
set +e
"$seat" generate -o "$work/bad.obj" --stl "$work/bad.stl" --thickness 300 > /dev/null 2> "$work/err.txt"; code=$?
set -e
[ $code -eq 1 ] || fail "--thickness 300: exit $code, expected 1"
grep -q 'SEAT_ERR_OUT_OF_RANGE: thickness 0.3 is more than the seat surface can take' "$work/err.txt" \
  || fail "--thickness 300: message"
grep -q 'the largest that works is .* mm' "$work/err.txt" || fail "--thickness 300: no largest thickness"
[ ! -e "$work/bad.stl" ] && [ ! -e "$work/bad.obj" ] || fail "--thickness 300 wrote a file"
mkdir "$work/adir"
set +e
"$seat" generate -o "" --glb "$work/adir" > /dev/null 2> "$work/err.txt"; code=$?
set -e
[ $code -eq 1 ] || fail "--glb onto a folder: exit $code, expected 1"
grep -q "cannot write $work/adir" "$work/err.txt" || fail "--glb onto a folder: message"
set +e
"$seat" generate -o "" --stl "$work/no/such/folder/x.stl" > /dev/null 2> "$work/err.txt"; code=$?
set -e
[ $code -eq 1 ] || fail "--stl into a missing folder: exit $code, expected 1"
[ -z "$(ls -A "$work" | grep '^\.')" ] || fail "a temporary file was left: $(ls -A "$work" | grep '^\.')"

rows=$("$seat" bench-generate --vertices 3000 --repeat 1 | grep -c -E '^[a-z_0-9]+ +(ok|unsupported|error)')
[ "$rows" -eq 20 ] || fail "bench-generate prints $rows rows, not one a pose (20)"
# seat bench: the thesis's Tables 7.1/7.2, one table per f_D, and the optimisation options
"$seat" bench --vertices 3000 --one-shape --repeat 1 > "$work/bench.txt" || fail "bench failed"
rows=$(grep -c -E '^[a-z_0-9]+ +m1\.75/75 +[a-z_]+' "$work/bench.txt")
[ "$rows" -eq 40 ] || fail "bench prints $rows rows, not one a pose and f_D (2 x 20)"
[ "$(grep -c '^summary f_D [52]:' "$work/bench.txt")" -eq 2 ] || fail "bench: no summary per f_D"
grep -q '^machine: .*build: ' "$work/bench.txt" || fail "bench: no machine line"
[ "$(grep -c 'new penetration/validity flags 0;' "$work/bench.txt")" -eq 2 ] || fail "bench: the optimisation added a cut"
"$seat" bench --vertices 3000 --one-shape --repeat 1 --no-poses --fixtures "$work" --fd 2 --json | grep -q '"data_factor": 2' || fail "bench --json"
"$seat" generate --vertices 3000 -o "" --no-optimize | grep -q '^optimisation  *off' || fail "generate --no-optimize"
"$seat" generate --vertices 3000 -o "" --fd 2 --json | grep -q '"data_factor": 2' || fail "generate --fd: params"
# A command that must fail with this exit status and say this.
expect_fail() {
  want=$1 fragment=$2
  shift 2
  set +e
  "$@" > /dev/null 2> "$work/err.txt"; code=$?
  set -e
  [ $code -eq "$want" ] || fail "$*: exit $code, expected $want ($(cat "$work/err.txt"))"
  grep -q -- "$fragment" "$work/err.txt" || fail "$*: message lacks \"$fragment\": $(cat "$work/err.txt")"
}

# The fixture reader checks the OBJ against its .skel.json: a truncated OBJ is
# a file error (exit 1), not a pose the template cannot seat (exit 3); another
# body's skeleton, other units, an empty, garbage or endless OBJ, and a parent
# that is no whole number are refused with what is wrong.
"$seat" body --vertices 3000 -o "$work/male" > /dev/null
"$seat" body --vertices 3000 --sex female -o "$work/female" > /dev/null
mkdir "$work/cut" "$work/empty" "$work/junk" "$work/endless" "$work/mm" "$work/far"
head -n 8000 "$work/male.obj" > "$work/cut/male.obj"
for d in cut empty junk endless mm far; do cp "$work/male.skel.json" "$work/$d/"; done
expect_fail 1 "cut/male.obj has 2920 vertices and [0-9]* triangles, but .* says 2920 and 5844 (a truncated file" "$seat" generate "$work/cut/male" -o ""
cp "$work/male.skel.json" "$work/female.skel.json"
expect_fail 1 'female.skel.json describes "male.obj", not female.obj' "$seat" generate "$work/female" -o ""
sed 's/"units": "m"/"units": "mm"/' "$work/male.skel.json" > "$work/mm/male.skel.json"
cp "$work/male.obj" "$work/mm/"
expect_fail 1 'units "mm": the fixture format is in metres' "$seat" body "$work/mm/male"
: > "$work/empty/male.obj"
expect_fail 1 "empty/male.obj has no vertices" "$seat" body "$work/empty/male"
printf 'not an obj\nat all\n' > "$work/junk/male.obj"
expect_fail 1 "junk/male.obj has no vertices" "$seat" body "$work/junk/male"
ln -s /dev/zero "$work/endless/male.obj"
expect_fail 1 "endless/male.obj:1: a line longer than 4096 bytes" timeout 60 "$seat" body "$work/endless/male"
sed 's/"parent":-1/"parent":1e30/' "$work/male.skel.json" > "$work/far/male.skel.json"
cp "$work/male.obj" "$work/far/"
expect_fail 1 "parent is not a whole number" "$seat" body "$work/far/male"

# Every option's range is checked: no silent default, no wrapping.
expect_fail 2 "--mass: nan is not a finite number" "$seat" body --mass nan
expect_fail 2 "--mass: 0 is outside (0, 1e+06]" "$seat" body --mass 0
expect_fail 2 "--mass: -5 is outside (0, 1e+06]" "$seat" body --mass -5
expect_fail 2 "--seed: -1 is not a whole number" "$seat" generate --seed -1 -o ""
expect_fail 2 "--frame requires --bvh" "$seat" body --frame 2
expect_fail 2 "--smoothing-factor: 0 is outside (0, 1e+06]" "$seat" generate --fs 0 -o ""
expect_fail 2 "--vertices: -1 is not a whole number" "$seat" body --vertices -1
expect_fail 2 "--optimize-iterations: -1 is not a whole number 1..1000" "$seat" generate --optimize-iterations -1 -o ""

echo "cli_test: all checks passed"
