#!/usr/bin/env bash
# Threads never change a bit, and no change of bits goes unnoticed.
# 1. An avalanche of 9 536 of 10 000 particles (past one block of the sums, on the Verlet-list
#    path) on 1, 2, 3 and 4 threads: every output file the same byte for byte (cmp).
# 2. bench/small_avalanche.lua (docs/performance.md): its counts, and the same bytes on 1 and 2.
# 3. The golden hash: Sim 1's data files to t = 1500 (the default reading, seed 1) hash to
#    tests/app/golden_sim1.sha256. A change of the model or of the order
#    of a sum changes them; then update that file in the commit that does it, with a line in its
#    message saying why the bits changed (as Box2D's cross-platform determinism test asks).
# Usage: threads.sh RAINSLIDE [--short]   (--short, under the sanitizers: a 40 x 40 avalanche
# and neither the small avalanche nor the golden hash, whose full-size runs take minutes there)
set -u
bin=$1
short=${2:-}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$here/expect.sh"
files="timeseries.csv events.csv triggers.csv particles.csv frames.xyz"
n=100
[ "$short" = --short ] && n=40
slope="--set grid_nx=$n --set grid_ny=$n --set slope_length=$((2 * n)) --set slope_width=$n
       --set toe=$((6 * n / 5)) --set slope_angle=40 --set cohesion=0
       --set time_scale_separation=false --until 0.4 --frames 0.1 --quiet"
for t in 1 2 3 4; do
  # shellcheck disable=SC2086
  "$bin" run sim1 $slope --threads "$t" --out "$work/t$t" </dev/null ||
    fail "the avalanche on $t threads exited $?"
done
moving=$(awk -F, 'NR > 1 && $5 > m { m = $5 } END { print m + 0 }' "$work/t1/timeseries.csv")
check "the avalanche moves most of the slope at once ($moving of $((n * n)))" -- \
  test "$moving" -gt $((n * n * 3 / 4))
for t in 2 3 4; do
  for f in $files; do
    check "$t threads: $f the same as on one thread" -- cmp -s "$work/t1/$f" "$work/t$t/$f"
  done
  check "$t threads: run.json records threads = $t" -- \
    grep -q "\"threads\": $t" "$work/t$t/run.json"
done
if [ "$short" != --short ]; then
  # docs/performance.md's small avalanche on the 500 x 500 slope: the sparse path (fewer than
  # 1/8 of the grains move), about 2 200 grains a step for 189 steps, the same bytes on 1 and 2.
  for t in 1 2; do
    "$bin" run "$here/../../bench/small_avalanche.lua" --until 0.02 --threads "$t" --quiet \
      --out "$work/small$t" </dev/null || fail "bench/small_avalanche.lua on $t threads exited $?"
  done
  read -r steps mean most < <(awk -F, 'NR > 1 && $5 > 0 { n++; s += $5; if ($5 > m) m = $5 }
    END { printf "%d %d %d\n", n, s / (n ? n : 1), m }' "$work/small1/timeseries.csv")
  check "small avalanche: 189 steps with motion ($steps)" -- test "$steps" -eq 189
  check "small avalanche: about 2 200 grains a step ($mean)" -- \
    test "$mean" -gt 1800 -a "$mean" -lt 2600
  check "small avalanche: on the sparse path, at most $most of 250 000 moving at once" -- \
    test "$most" -lt 31250
  for f in timeseries.csv events.csv triggers.csv particles.csv; do
    check "small avalanche: $f the same on 2 threads as on 1" -- \
      cmp -s "$work/small1/$f" "$work/small2/$f"
  done
  "$bin" run sim1 --until 1500 --quiet --out "$work/sim1" </dev/null || fail "Sim 1 exited $?"
  if (cd "$work/sim1" && sha256sum --quiet -c "$here/golden_sim1.sha256"); then
    echo "ok: Sim 1 to t = 1500 matches the golden hash"
    passes=$((passes + 1))
  else
    fail "Sim 1 to t = 1500: the bits changed (the files above). If the change is meant," \
         "update tests/app/golden_sim1.sha256 and say why in the commit message"
  fi
fi
echo "$failures failure(s), $passes passed"
[ "$failures" -eq 0 ]
