#!/bin/bash
# The seed spread of total support (docs/template.md, "Determinism"): for every seated pose of
# the library, `seat generate` with 12 seeds (0, 7919, ..., 87109), and the
# spread (max - min) / mean of the total support TS.
# usage: scripts/seed_spread.sh [SEAT_BINARY] [extra `seat generate` options]
set -eu
seat=${1:-build/apps/seat/seat}
shift || true
poses="upright reclined_100 reclined_110 reclined_120 legs_on_footrest asymmetric_legs
one_leg_stretched hands_on_lap forearms_on_armrests slouched crossed_legs ankle_on_knee
lean_forward_elbows_on_knees lean_forward_no_back high_stool_dangling chaise_lying_back"
printf '%-30s %8s %10s %8s\n' pose spread% mean_TS refused
for pose in $poses; do
  values=""
  for k in 0 1 2 3 4 5 6 7 8 9 10 11; do
    ts=$("$seat" generate --pose "$pose" --seed $((k * 7919)) --json -o "" "$@" 2>/dev/null |
      sed -n 's/^ *"total_support": \([-0-9.e+]*\),*$/\1/p')
    values="$values ${ts:-refused}"
  done
  echo "$pose $values" | awk '{
    lo = 1e300; hi = -1e300; sum = 0; n = 0; refused = 0
    for (i = 2; i <= NF; ++i) {
      if ($i == "refused") { ++refused; continue }
      v = $i + 0; sum += v; ++n; if (v < lo) lo = v; if (v > hi) hi = v
    }
    if (n == 0) printf "%-30s %8s %10s %8d\n", $1, "-", "-", refused
    else printf "%-30s %8.2f %10.4g %8d\n", $1, 100 * (hi - lo) / (sum / n), sum / n, refused
  }'
done
