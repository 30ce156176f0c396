#!/usr/bin/env bash
# The two examples of docs/sweeps.md, run as printed, and what their text promises.
# Usage: sweep_docs.sh RAINSLIDE SOURCE_DIR [full|sanitize]   (sanitize: skipped, exit 77)
set -u
bin=$1
src=$2
[ "${3:-full}" = sanitize ] && { echo "SKIP: six full-size sim1 runs; the Release build asserts them"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
run_example() {  # run_example COMMAND-AS-PRINTED
  grep -qxF -- "$1" "$src/docs/sweeps.md" || { fail "docs/sweeps.md no longer prints: $1"; return; }
  local cmd=${1/#rainslide /}
  cmd=${cmd//scenarios\//$src/scenarios/}
  cmd=${cmd//runs\//$work/runs/}
  # shellcheck disable=SC2086
  (cd "$work" && "$bin" $cmd >/dev/null 2>&1) || fail "the example failed: $1"
}
# rows NAME.dat INDEX: the data rows of one block of a sweep plot.
rows() { awk -v want="$2" '/^# index /{block=$3+0} !/^#/ && NF && block == want' "$1"; }

run_example "rainslide sweep sim1 --vary cohesion=0.01,0.012 --seeds 1..3 --until 1250 --out runs/cohesion"
csv=$work/runs/cohesion/sweep.csv
[ "$(awk -F, 'NR > 1 && $4 == "completed" && $7 != "NaN" && $7 < 1250' "$csv" | wc -l)" -eq 6 ] ||
  fail "not every cohesion run triggered before t = 1250"
read -r c1 m1 h1 _ < <(rows "$work/runs/cohesion/plots/first_trigger_time_vs_cohesion.dat" 0 | sed -n 1p)
read -r c2 m2 h2 _ < <(rows "$work/runs/cohesion/plots/first_trigger_time_vs_cohesion.dat" 0 | sed -n 2p)
echo "cohesion $c1: $m1 +- $h1; cohesion $c2: $m2 +- $h2"
awk -v m1="$m1" -v h1="$h1" -v m2="$m2" -v h2="$h2" 'BEGIN {
  d = m2 - m1
  exit !(d > 150 && d < 250 && m2 - h2 > m1 + h1 && m1 > 900 && m1 < 1000)
}' || fail "the stronger soil's first trigger is not about 200 s later with the intervals apart"

run_example "rainslide sweep scenarios/trigger_vs_slope.lua --vary slope_angle=26:48:2 --seeds 1..3 --out runs/fig3b"
dat=$work/runs/fig3b/plots/first_trigger_time_vs_slope_angle.dat
[ "$(rows "$dat" 0 | wc -l)" -eq 12 ] || fail "Fig. 3b: not 12 slopes from 26:48:2"
paste <(rows "$dat" 0) <(rows "$dat" 1) | awk '{
  if ($1 != $5 || $3 != 0 || $4 != 3) bad = 1             # same slope; no width; three seeds
  d = $2 - $6; if (d < 0) d = -d; if (d > 0.0100001) bad = 1  # within one step of Eq. 18
} END { exit bad }' || fail "Fig. 3b: a mean is not within one step of Eq. 18 (or has an interval)"

run_example "rainslide sweep scenarios/sweep_runout.lua --out runs/runout"
csv=$work/runs/runout/sweep.csv
col=$(head -n 1 "$csv" | tr ',' '\n' | grep -nx runout | cut -d: -f1)
[ -n "$col" ] || fail "sweep_runout: sweep.csv has no runout column"
declare -A runout
while IFS=, read -r point value; do
  # The runout recomputed from the point's particles.csv: the largest x - x0.
  f=$work/runs/runout/runs/$point/particles.csv
  expected=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
                      { d = $c["x"] - $c["x0"]; if (NR == 2 || d > m) m = d } END { printf "%.17g", m }' "$f")
  awk -v a="$value" -v b="$expected" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 1e-9 * (1 + (b < 0 ? -b : b))) }' ||
    fail "sweep_runout: $point has runout $value, its particles.csv says $expected"
  runout[$point]=$value
done < <(awk -F, -v c="$col" 'NR > 1 { print $1 "," $c }' "$csv")
awk -v a="${runout[slope_angle=22_seed=1]:-0}" -v b="${runout[slope_angle=22_seed=2]:-0}" \
    -v c="${runout[slope_angle=24_seed=1]:-0}" -v d="${runout[slope_angle=24_seed=2]:-0}" \
    'BEGIN { exit !(a < 0.1 && b < 0.1 && c > 10 && d > 10) }' ||
  fail "sweep_runout: not 'no grain moves a millimetre at 22 degrees, some 20 cm at 24'"

[ "$failures" -eq 0 ] && echo "PASS: docs/sweeps.md examples"
[ "$failures" -eq 0 ]
