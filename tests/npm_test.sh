#!/bin/sh
# The npm-side tests (docs/viewer.md, "Tests"). Usage: npm_test.sh MODE PATH/TO/seat
#   files   `seat generate --glb` on three poses through the Khronos glTF
#           validator (0 errors, 0 warnings); each .glb to Rhino's .3dm
#           (tools/export_3dm.mjs) and read back with rhino3dm
#           (tools/check_3dm.mjs) in millimetres and metres; the exporter's
#           bad input.
#   viewer  two seats' .glb files shown by viewer/ in headless Chromium
#           through tools/viewer_test.mjs: the model loaded, the metrics
#           panel and the legend, the seat's and the body's colours in the
#           screenshots.
# They need node, the node_modules of tools/ (and viewer/), and for the
# viewer Chromium (CHROMIUM, default /usr/bin/chromium): without them the
# test is skipped (77), unless SEAT_REQUIRE_NPM=1 (.ci/run), which makes
# their absence a failure.
set -eu
mode=$1
seat=$2
case $seat in */*) seat=$(cd "$(dirname "$seat")" && pwd)/$(basename "$seat") ;; esac
root=$(cd "$(dirname "$0")/.." && pwd)
fail() { echo "npm_test $mode: $*" >&2; exit 1; }
need="$root/tools/node_modules/gltf-validator $root/tools/node_modules/rhino3dm"
[ "$mode" = viewer ] && need="$root/tools/node_modules/playwright-core $root/viewer/node_modules/three"
missing=""
command -v node > /dev/null 2>&1 || missing="node"
for d in $need; do [ -d "$d" ] || missing="$missing $d"; done
[ "$mode" = viewer ] && [ ! -x "${CHROMIUM:-/usr/bin/chromium}" ] && missing="$missing chromium"
if [ -n "$missing" ]; then
  [ "${SEAT_REQUIRE_NPM:-0}" = 1 ] && fail "missing:$missing (scripts/install-node-deps.sh)"
  echo "npm_test $mode: skipped: missing:$missing (scripts/install-node-deps.sh)"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

if [ "$mode" = viewer ]; then
  "$seat" generate -o "" --glb "$work/upright.glb" > /dev/null
  "$seat" generate --pose forearms_on_armrests --model-variant initial -o "" \
    --glb "$work/forearms_on_armrests_initial.glb" > /dev/null
  node "$root/tools/viewer_test.mjs" "$work/upright.glb" "$work/forearms_on_armrests_initial.glb"
  exit 0
fi
[ "$mode" = files ] || fail "unknown mode (files or viewer)"

"$seat" generate -o "" --glb "$work/upright.glb" > /dev/null
"$seat" generate --pose reclined_120 -o "" --glb "$work/reclined_120.glb" > /dev/null
"$seat" generate --pose forearms_on_armrests --model-variant initial -o "" \
  --glb "$work/forearms_on_armrests_initial.glb" > /dev/null
node "$root/tools/validate_glb.mjs" "$work"/*.glb || fail "the glTF validator reports errors or warnings"

for glb in "$work"/*.glb; do
  for unit in mm m; do
    node "$root/tools/export_3dm.mjs" "$glb" "$work/seat_$unit.3dm" --units "$unit" > /dev/null ||
      fail "export_3dm $glb --units $unit: exit $?"
    node "$root/tools/check_3dm.mjs" "$work/seat_$unit.3dm" "$glb" --units "$unit" ||
      fail "check_3dm $glb ($unit)"
  done
done

# bad input: an unknown unit (2), an unwritable path (1), a file that is no glb (1)
set +e
node "$root/tools/export_3dm.mjs" "$work/upright.glb" "$work/x.3dm" --units furlong 2> "$work/err.txt"; code=$?
set -e
[ $code -eq 2 ] || fail "export_3dm --units furlong: exit $code, expected 2"
grep -q 'unknown unit "furlong"' "$work/err.txt" || fail "export_3dm --units furlong: message"
[ ! -e "$work/x.3dm" ] || fail "export_3dm --units furlong wrote a file"
mkdir "$work/adir"
set +e
node "$root/tools/export_3dm.mjs" "$work/upright.glb" "$work/adir" 2> "$work/err.txt"; code=$?
set -e
[ $code -eq 1 ] || fail "export_3dm onto a folder: exit $code, expected 1"
grep -q "cannot write $work/adir" "$work/err.txt" || fail "export_3dm onto a folder: message"
[ -z "$(ls -A "$work" | grep '^\.')" ] || fail "export_3dm left a temporary file: $(ls -A "$work")"
set +e
node "$root/tools/export_3dm.mjs" "$work/err.txt" "$work/y.3dm" 2> "$work/err2.txt"; code=$?
set -e
[ $code -eq 1 ] || fail "export_3dm of a text file: exit $code, expected 1"
grep -q 'is not a glTF binary' "$work/err2.txt" || fail "export_3dm of a text file: message"
echo "npm_test files: all checks passed"
