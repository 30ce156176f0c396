#!/usr/bin/env bash
# The sweep driver's speed: a 40-point sweep with --jobs 1 and --jobs 2 (alternated, REPEATS
# times each, medians), and the driver's overhead per point against the same 40 command lines
# run one after another by a shell loop. docs/performance.md quotes its output.
#   bash bench/sweep.sh [RAINSLIDE] [REPEATS]
set -euo pipefail
bin=${1:-build/release/src/app/rainslide}
repeats=${2:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# 40 points of about a quarter second each: Sim 1 on a 20 x 20 grid to t = 150.
plan=(sim1 --vary slope_angle=20:39:1 --seeds 1..2 --until 150 --set grid_nx=20 --set grid_ny=20)
seconds() { local s e; s=$(date +%s.%N); "$@" >"$work/out.txt" 2>&1; e=$(date +%s.%N); echo "$e - $s" | bc; }
summary_seconds() { sed -n 's/^summary and plots in \([0-9.e+-]*\) s$/\1/p' "$work/out.txt"; }
"$bin" sweep "${plan[@]}" --out "$work/emit" --emit >/dev/null
one=() two=() loop=() summ=()
for k in $(seq "$repeats"); do
  rm -rf "$work/j1" "$work/j2" "$work/emit/runs"/*
  one+=("$(seconds "$bin" sweep "${plan[@]}" --jobs 1 --out "$work/j1")")
  summ+=("$(summary_seconds)")
  two+=("$(seconds "$bin" sweep "${plan[@]}" --jobs 2 --out "$work/j2")")
  loop+=("$(seconds bash "$work/emit/commands.txt")")
done
median() { printf '%s\n' "$@" | sort -g | awk -v r="$repeats" 'NR == int((r + 1) / 2)'; }
m1=$(median "${one[@]}") m2=$(median "${two[@]}") ml=$(median "${loop[@]}") ms=$(median "${summ[@]}")
echo "cores: $(nproc); 40 points; medians of $repeats"
echo "  --jobs 1: ${m1} s   (runs: ${one[*]})"
echo "  --jobs 2: ${m2} s   (runs: ${two[*]})"
echo "  shell loop over commands.txt: ${ml} s   (runs: ${loop[*]})"
echo "  of --jobs 1, the summary (sweep.csv and plots): ${ms} s"
awk -v a="$m1" -v b="$m2" -v l="$ml" -v s="$ms" 'BEGIN {
  printf "  speed-up --jobs 2 / --jobs 1: %.2fx (running the points only: %.2fx)\n", a / b, (a - s) / (b - s)
  printf "  driver overhead per point (--jobs 1 - summary - loop) / 40: %.1f ms\n", (a - s - l) / 40 * 1000
}'
