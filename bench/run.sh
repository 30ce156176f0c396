#!/usr/bin/env bash
# Runs every benchmark case several times and prints the median line of each (one run, one table).
#   bash bench/run.sh [BENCH_BINARY] [REPEATS]
set -euo pipefail
bench=${1:-build/release/bench/bench}
repeats=${2:-5}
run_case() {  # case N steps
  for _ in $(seq "$repeats"); do "$bench" "$@"; done | sort -k5 -g | awk -v r="$repeats" 'NR == int((r + 1) / 2)'
}
echo "# case N steps seconds particle_steps_per_s substeps bytes_per_particle (median of $repeats)"
run_case gas 2500 4000
run_case gas 250000 40
run_case sliding 2500 4000
run_case sliding 250000 40
run_case sim1 2500 300000
run_case sim1 250000 3000
# The headless app end to end: Sim 1 to t = 3000 on the rain clock, outputs included.
app=${bench%/bench/bench}/src/app/rainslide
if [ -x "$app" ]; then
  out=$(mktemp -d)
  for _ in $(seq "$repeats"); do
    start=$(date +%s.%N)
    "$app" run sim1 --until 3000 --quiet --out "$out/sim1" </dev/null
    awk -v a="$(date +%s.%N)" -v b="$start" "BEGIN { print a - b }"
  done | sort -g | awk -v r="$repeats" 'NR == int((r + 1) / 2) { print "app_sim1_t3000_seconds " $1 }'
  rm -rf "$out"
fi
