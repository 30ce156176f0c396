#!/usr/bin/env bash
# The reproduction commands of docs/reproduction.md at a reduced horizon, with their qualitative
# promises checked on the CSVs. Usage: tests/app/reproduction.sh path/to/rainslide [workdir]
set -uo pipefail   # no -e: each check reports its own failure

bin=${1:?usage: reproduction.sh path/to/rainslide [workdir]}
here=$(cd "$(dirname "$0")/../.." && pwd)   # the source tree (scenarios/ lives there)
work=${2:-$(mktemp -d)}
mkdir -p "$work"
fail=0
check() {  # check "message" condition-exit-status
  if [ "$2" -eq 0 ]; then echo "ok:   $1"; else echo "FAIL: $1"; fail=1; fi
}
run() {  # run NAME SCENARIO HORIZON
  "$bin" run "$2" --out "$work/$1" --until "$3" --quiet >"$work/$1.log" 2>&1 ||
    { echo "FAIL: rainslide run $2 --until $3 failed:"; tail -5 "$work/$1.log"; exit 1; }
}

cd "$here"
run sim1 sim1 1500
run sim2 sim2 2200
run sim3 sim3 1500
run sim1b sim1b 60
run tvs scenarios/trigger_vs_slope.lua 500

# first trigger time (rain clock) and number of distinct particles that moved
first() { awk -F, 'NR == 2 { print $1; exit } END { if (NR < 2) print "inf" }' "$work/$1/triggers.csv"; }
moved() { awk -F, 'NR > 1 && !seen[$3]++ { n++ } END { print n + 0 }' "$work/$1/triggers.csv"; }
events() { awk 'END { print NR - 1 }' "$work/$1/events.csv"; }
left() { awk -F, 'END { print $7 }' "$work/$1/timeseries.csv"; }
t1=$(first sim1); t2=$(first sim2); t3=$(first sim3)
m1=$(moved sim1); m3=$(moved sim3); e1=$(events sim1); l1=$(left sim1)
echo "sim1: first trigger t=$t1, $e1 events, $m1 particles moved, $l1 left by t=1500"
echo "sim2: first trigger t=$t2; sim3: first trigger t=$t3, $m3 particles moved by t=1500"

# Sim 1: stick-slip = many separate small events, and sliders come to rest on the slope.
awk -v e="$e1" 'BEGIN { exit !(e >= 20) }'
check "sim1 has many events by t=1500 (>= 20, got $e1)" $?
awk -v m="$m1" -v l="$l1" 'BEGIN { exit !(m > 0 && l < m / 2) }'
check "sim1: most particles that moved stopped again on the slope (moved $m1, left $l1)" $?
med=$(awk -F, 'NR > 1 { print $6 }' "$work/sim1/events.csv" | sort -n |
  awk '{ v[NR] = $1 } END { print (NR ? v[int((NR + 1) / 2)] : "none") }')
awk -v m="$med" 'BEGIN { exit !(m != "none" && m <= 5) }'
check "sim1: the median event involves <= 5 particles (small events; got $med)" $?

# Sim 2: cohesion c' = 1 translates the events to later times.
awk -v a="$t1" -v b="$t2" 'BEGIN { exit !(b != "inf" && a != "inf" && b > a + 400) }'
check "sim2's first event ($t2) is > 400 later than sim1's ($t1)" $?

# Sim 3: lower friction sets particles moving earlier, and more of them.
awk -v a="$t1" -v b="$t3" 'BEGIN { exit !(b < a) }'
check "sim3's first event ($t3) is earlier than sim1's ($t1)" $?
awk -v a="$m1" -v b="$m3" 'BEGIN { exit !(b > a) }'
check "sim3 moved more particles than sim1 by t=1500 ($m3 > $m1)" $?

# Sim 1b: the rain stops at t = 20; no water is added afterwards.
awk -F, 'NR > 1 && $2 > 20.005 { if (w == "") w = $10; else if ($10 != w) bad = 1; if ($13 != 0) bad = 1; n++ }
         END { exit !(n > 0 && !bad) }' "$work/sim1b/timeseries.csv"
check "sim1b: water constant and rain intensity 0 after t=20" $?
awk -F, 'NR > 1 && $2 > 0.005 && $2 < 19.995 && $13 == 0 { bad = 1 } END { exit bad }' "$work/sim1b/timeseries.csv"
check "sim1b: it rains before t=20" $?

# Fig. 3b: the isolated particle triggers at Eq. 18's time (scenario: slope 40, m = 0.01, c' = 0.01,
# mu_s 1.15 -> 0.45, w0 = 0.01, g = 9.81), within two steps.
awk -F, 'NR == 2 { t = $1 } END {
  pi = atan2(0, -1); a = 40 * pi / 180; g = 9.81
  x = (sin(a) / cos(a) - 0.01 / (0.01 * g * cos(a)) - 0.45) / (1.15 - 0.45)
  T = -log(x) / 0.01; d = t - T; if (d < 0) d = -d
  printf "trigger_vs_slope: simulated %s, Eq. 18 %.3f\n", t, T
  exit !(t != "" && d <= 0.02) }' "$work/tvs/triggers.csv"
check "trigger_vs_slope at 40 deg matches Eq. 18 within 0.02" $?

if [ "$fail" -ne 0 ]; then echo "reproduction: FAILED (runs in $work)"; exit 1; fi
echo "reproduction: all promises hold"
