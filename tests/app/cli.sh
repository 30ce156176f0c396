#!/usr/bin/env bash
# The command line as a user meets it: exit statuses and messages. Usage: cli.sh RAINSLIDE
set -u
bin=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
expect() {  # expect STATUS PATTERN -- command...
  local want=$1 pattern=$2
  shift 3
  local out status
  out=$("$@" 2>&1 </dev/null)
  status=$?
  if [ "$status" -ne "$want" ] || ! grep -q -- "$pattern" <<<"$out"; then
    echo "FAIL: $* -> status $status (want $want), output:"; echo "$out" | head -5
    failures=$((failures + 1))
  else
    echo "ok: $* -> $status"
  fi
}
cd "$work"
expect 0 "rainslide" -- "$bin" --version
expect 0 "Subcommands" -- "$bin" --help
expect 2 "" -- "$bin" run --no-such-option
expect 2 "parameter mass" -- "$bin" run sim1 --until 1 --set mass=-1 --out out
expect 2 "did you mean 'slope_angle'" -- "$bin" run sim1 --until 1 --set slope_angel=30 --out out
expect 2 "expected KEY=VALUE" -- "$bin" run sim1 --until 1 --set slope_angle --out out
expect 2 "unknown preset" -- "$bin" run sim9 --until 1 --out out
printf 'scenario { name = "x" }\nset { slope_angle = }\n' > bad.lua
expect 3 "bad.lua:2:" -- "$bin" run bad.lua --until 1 --out out
printf 'scenario { name = "x" }\nat(0.5, function() error("boom") end)\n' > late.lua
expect 3 "late.lua:2: boom" -- "$bin" run late.lua --until 1 --out late
grep -q '"status": "script_error"' late/run.json || { echo "FAIL: run.json status"; failures=$((failures + 1)); }
expect 5 "/proc/nope" -- "$bin" run sim1 --until 1 --out /proc/nope/run
expect 0 "events" -- "$bin" run sim1 --until 1 --out ok --set grid_nx=5 --set grid_ny=5
expect 0 "headless" -- "$bin" --until 2 --out bare
[ -f bare/timeseries.csv ] || { echo "FAIL: bare command wrote no timeseries"; failures=$((failures + 1)); }
expect 0 "static_friction_dry" -- "$bin" params
# Comparison plots go under the first folder (never into the current one) and say where.
expect 0 "ok2" -- "$bin" run sim1 --until 1 --out ok2 --set grid_nx=5 --set grid_ny=5
expect 0 "files written to ok/comparison" -- "$bin" plot ok ok2
[ -f ok/comparison/compare_energy.gp ] && [ ! -e comparison ] ||
  { echo "FAIL: comparison plots not in ok/comparison (or a stray ./comparison)"; failures=$((failures + 1)); }
expect 0 "files written to ok/plots" -- "$bin" plot ok --log-energy --clock rain
grep -q 'logy = 1' ok/plots/energy.gp && grep -q 'clock = "rain"' ok/plots/energy.gp ||
  { echo "FAIL: --log-energy / --clock rain not in energy.gp"; failures=$((failures + 1)); }
expect 2 "" -- "$bin" plot ok --clock wall
echo "$((18 - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
