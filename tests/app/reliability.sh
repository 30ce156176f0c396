#!/usr/bin/env bash
# Issue 13's budget and signal reproducers through the real binary: exit statuses, messages and
# what the output folder holds. Usage: reliability.sh RAINSLIDE
set -u
bin=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "${BASH_SOURCE[0]}")/expect.sh"
# Starts a run in the background (pid in $run_pid) and waits until its folder has rows.
start_run() {  # start_run OUT LOG args...
  local out=$1 log=$2
  shift 2
  "$bin" run "$@" --out "$out" >"$log" 2>&1 </dev/null &
  run_pid=$!
  for _ in $(seq 200); do [ -s "$out/timeseries.csv" ] && break; sleep 0.05; done
}
# Every line of a CSV file has as many fields as its header (no torn or interleaved rows).
whole_rows() {
  awk -F, 'NR == 1 { n = NF } NF != n { bad = 1 } END { exit bad }' "$1"
}
cd "$work"
small="--set grid_nx=5 --set grid_ny=5"

# SIGINT while callbacks run, each well inside its own budget (20 on_step handlers of about
# 4e7 instructions): the one running ends at the signal, with its line, and the run ends
# interrupted (exit 130) with every file complete up to the step. Before, the signal waited
# for the step's callbacks (5.5 s).
cat > spin.lua <<'EOF'
for k = 1, 20 do
  on_step(function()
    local x = 0
    for i = 1, 2e7 do x = x + i end
  end)
end
EOF
start_run spin spin.out spin.lua --until 100 $small
kill -INT "$run_pid"
wait "$run_pid"
status=$?
[ "$status" -eq 130 ] || fail "SIGINT in a callback -> status $status (want 130)"
grep -q "spin.lua:4: interrupted (SIGINT or SIGTERM) while this callback ran" spin.out ||
  { fail "SIGINT in a callback: not ended at its line"; head -3 spin.out; }
grep -q '"status": "interrupted"' spin/run.json || fail "SIGINT in a callback: run.json status"
for f in timeseries.csv events.csv particles.csv; do whole_rows "spin/$f" || fail "spin/$f: torn rows"; done
expect 0 "files written to spin/plots" -- "$bin" plot spin

# A second signal exits at once, wherever the run is: stopped, it gets SIGINT and SIGTERM
# (two signals, so neither merges into the other), and on SIGCONT the second handler exits.
start_run twice twice.out sim1 --until 3000 $small
kill -STOP "$run_pid"
kill -INT "$run_pid"
kill -TERM "$run_pid"
kill -CONT "$run_pid"
wait "$run_pid"
status=$?
{ [ "$status" -eq 143 ] || [ "$status" -eq 130 ]; } || fail "two signals -> status $status (want 130 or 143)"
grep -q "second signal: exit at once" twice.out || fail "two signals: no word of the second"
expect 0 "files written to twice/plots" -- "$bin" plot twice

# say() in a loop (4 MB a step): the terminal gets 1 MiB and one line counting the rest;
# log.txt keeps 64 MiB of it and says where it stopped.
cat > flood.lua <<'EOF'
local line = string.rep("x", 4000)
on_step(function() for i = 1, 1000 do say(line) end end)
EOF
"$bin" run flood.lua --until 0.2 --out flood $small -q >flood.out 2>&1
status=$?
[ "$status" -eq 0 ] || fail "say() flood -> status $status"
size=$(wc -c <flood.out)
[ "$size" -lt 1200000 ] || fail "say() flood: $size bytes reached the terminal"
grep -q "more bytes of say() output not shown (flood/log.txt keeps the first 64 MiB)" flood.out ||
  fail "say() flood: no count of what was not shown"
log=$(wc -c <flood/log.txt)
[ "$log" -lt 68000000 ] && [ "$log" -gt 67000000 ] || fail "say() flood: log.txt has $log bytes"
grep -q "say() text beyond 64 MiB is not kept in log.txt" flood/log.txt || fail "say() flood: log.txt note"

# An error hyetograph{} (the prelude) raises for the script names the script's line.
printf 'set { grid_nx = 4, grid_ny = 4 }\n\nhyetograph { {0/0, 1} }\n' > hy.lua
expect 3 "hy.lua:3: hyetograph: entry 1: time .*nan must be a finite number" -- "$bin" run hy.lua --until 1 --out hy
[ -e hy ] && fail "hyetograph error: a folder was made"

# A horizon past the longest one is refused before anything runs.
expect 2 "--until: '2e6' is longer than the longest horizon, 1e6" -- "$bin" run sim1 --until 2e6 --out n
[ -e n ] && fail "--until 2e6: a folder was made"
echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
