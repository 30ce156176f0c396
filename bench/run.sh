#!/usr/bin/env bash
# Runs every benchmark case several times and prints the median line of each (one run, one table).
#   bash bench/run.sh [BENCH_BINARY] [REPEATS] [BASELINE_BENCH_BINARY]
# Without a baseline it also prints the thread scaling of the large cases (1..nproc threads).
# With a baseline (e.g. the bench of an older commit) the two alternate run by run, and each case
# also prints the baseline's median and the ratio of the medians: noise on a shared machine then
# hits both alike.
set -euo pipefail
bench=${1:-build/release/bench/bench}
repeats=${2:-5}
baseline=${3:-}
median() { sort -k5 -g | awk -v r="$repeats" 'NR == int((r + 1) / 2)'; }
run_case() {  # case N steps
  local ours theirs
  ours=$(mktemp) theirs=$(mktemp)
  for _ in $(seq "$repeats"); do
    "$bench" "$@" >>"$ours"
    if [ -n "$baseline" ]; then "$baseline" "$@" >>"$theirs"; fi
  done
  local line
  line=$(median <"$ours")
  echo "$line"
  if [ -n "$baseline" ]; then
    local base
    base=$(median <"$theirs")
    echo "  baseline: $base"
    awk -v a="$(echo "$line" | awk '{ print $5 }')" -v b="$(echo "$base" | awk '{ print $5 }')" \
      'BEGIN { printf "  ratio of medians: %.2f\n", a / b }'
  fi
  rm -f "$ours" "$theirs"
}
echo "# case N steps seconds particle_steps_per_s substeps bytes_per_particle (median of $repeats)"
run_case gas 2500 4000
run_case gas 250000 40
run_case sliding 2500 4000
run_case sliding 250000 40
run_case sim1 2500 300000
run_case sim1 250000 3000
# Cases a baseline older than the water model does not have: then our figures only.
extra_case() { if [ -z "$baseline" ] || "$baseline" "$1" 4 1 >/dev/null 2>&1; then run_case "$@"; fi; }
extra_case sim1_paper 2500 300000
extra_case quiet 2500 100000
extra_case quiet_paper 2500 100000
# The memory ceiling at the gas's footprint: stream N steps seconds bytes_per_s (fastest pass).
if [ -z "$baseline" ]; then
  for n in 2500 250000; do
    for _ in $(seq "$repeats"); do "$bench" stream "$n" 20; done | sort -k5 -g | tail -1
  done
fi
# Thread scaling (our build only): each case on 1..cores threads, alternated run by run with the
# one-thread run, and the ratio of the medians to it.
scale_case() {  # case N steps
  local cores one
  cores=$(nproc)
  one=$(mktemp)
  declare -A many
  for t in $(seq 2 "$cores"); do many[$t]=$(mktemp); done
  for _ in $(seq "$repeats"); do
    "$bench" "$@" 1 >>"$one"
    for t in $(seq 2 "$cores"); do "$bench" "$@" "$t" >>"${many[$t]}"; done
  done
  local base
  base=$(median <"$one")
  echo "$base"
  for t in $(seq 2 "$cores"); do
    local line
    line=$(median <"${many[$t]}")
    echo "$line"
    awk -v a="$(echo "$line" | awk '{ print $5 }')" -v b="$(echo "$base" | awk '{ print $5 }')" \
      -v t="$t" 'BEGIN { printf "  %d threads / 1 thread: %.2f\n", t, a / b }'
    rm -f "${many[$t]}"
  done
  rm -f "$one"
}
if [ -z "$baseline" ]; then
  echo "# thread scaling: case N steps seconds particle_steps_per_s substeps bytes_per_particle threads"
  scale_case gas 25000 400
  scale_case gas 250000 40
  scale_case sliding 250000 40
  scale_case sim1 250000 3000
fi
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
# The live view at N = 250 000 during an avalanche (our build only): a frame's cost, then the
# live loop's pace for 10 s (frames/s, and the engine's steps/s with and without the view).
view=${bench%/bench}/view_bench
if [ -z "$baseline" ] && [ -x "$view" ]; then
  echo "# view N width height frames snapshot_ms draw_ms frame_ms frames_per_s moving"
  echo "# live N width height seconds frames_per_s steps steps_per_s steps_per_s_without_view moving"
  "$view" 250000 160 48 20 "$(nproc)" 10
fi
