#!/usr/bin/env bash
# Sessions and snapshot files through the real binary: session.lua and --save-at/--resume give
# the same data files byte for byte; a broken snapshot file is exit 2 with the file and the
# reason. Usage: resume.sh RAINSLIDE
set -u
bin=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "${BASH_SOURCE[0]}")/expect.sh"
same_data() {  # same_data DIR1 DIR2: the data files equal byte for byte, run.json but wall time
  local f
  for f in timeseries.csv events.csv triggers.csv particles.csv frames.xyz; do
    cmp -s "$1/$f" "$2/$f" || { echo "FAIL: $1/$f and $2/$f differ"; failures=$((failures + 1)); }
  done
  diff <(grep -v wall_seconds "$1/run.json") <(grep -v wall_seconds "$2/run.json") >/dev/null ||
    { echo "FAIL: $1/run.json and $2/run.json differ beyond the wall time"; failures=$((failures + 1)); }
}
cd "$work"
small="--set grid_nx=6 --set grid_ny=6 --set slope_angle=36 --frames 5"
# shellcheck disable=SC2086
expect 0 "saved lesson.snap" -- "$bin" run sim1 --until 40 $small --save-at 20 lesson.snap --out a
expect 0 "events" -- "$bin" run --resume lesson.snap --out b
same_data a b
expect 0 "events" -- "$bin" run a/session.lua --out c
same_data a c
grep -q 'scenario = "sim1"' a/session.lua || { echo "FAIL: a/session.lua names no preset"; failures=$((failures + 1)); }

size=$(wc -c <lesson.snap)
head -c $((size - 40)) lesson.snap >truncated.snap
expect 2 "truncated.snap: truncated" -- "$bin" run --resume truncated.snap --out x
sed 's/slope_angle", "36"/slope_angle", "37"/' lesson.snap >tampered.snap
cmp -s lesson.snap tampered.snap && { echo "FAIL: the tampering changed nothing"; failures=$((failures + 1)); }
expect 2 "tampered.snap: the checksum does not match" -- "$bin" run --resume tampered.snap --out x
sed 's/^format 1$/format 7/' lesson.snap >other.snap
expect 2 "other.snap: snapshot format 7" -- "$bin" run --resume other.snap --out x
expect 2 "not a rainslide snapshot file" -- "$bin" run --resume a/session.lua --out x
: >empty.snap
expect 2 "empty.snap: truncated" -- "$bin" run --resume empty.snap --out x
expect 2 "leave out --seed" -- "$bin" run --resume lesson.snap --seed 3 --out x
expect 2 "T must be a finite time" -- "$bin" run sim1 --save-at soon x.snap --out x
[ ! -e x ] || { echo "FAIL: a refused resume made its folder"; failures=$((failures + 1)); }
echo "$failures failure(s)"
[ "$failures" -eq 0 ]
