#!/usr/bin/env bash
# The command line as a user meets it: exit statuses and messages. Usage: cli.sh RAINSLIDE
set -u
bin=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "${BASH_SOURCE[0]}")/expect.sh"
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
# Sizes (issue 13 item 1): refused before any allocation, the parameters named, exit 2.
expect 2 "grid_nx \* grid_ny = 50000000000 particles" -- "$bin" run sim1 --until 1 --out big \
  --set grid_nx=1000000000 --set slope_length=1e9
[ ! -e big ] || { echo "FAIL: a refused run made its folder"; failures=$((failures + 1)); }
expect 2 "5000000000 surface cells" -- "$bin" run sim1 --until 1 --out big --set surface_cell=1e-3
printf 'scenario { name = "g" }\nset { grid_nx = 65536, grid_ny = 65537, slope_length = 65536, slope_width = 65537 }\n' > grid.lua
# From a scenario's set{} it is the scenario's error (exit 3), at its line.
expect 3 "grid.lua:2: set{}: grid_nx \* grid_ny = 4295032832 particles" -- "$bin" run grid.lua --until 1 --out big
# Numbers (item 4): rain bounded where Eq. 5 stops meaning anything, dt floored, exit 2 up front;
# a frame whose values are not finite or overflow is a numerical failure (exit 4).
small="--set grid_nx=4 --set grid_ny=4"
expect 2 "rain_intensity \* rain_rate \* dt = 1000 " -- "$bin" run sim1 --until 1 --out n \
  --set rain_rate=1e3 --set rain_intensity=100
expect 2 "parameter rain_rate = 1e+300" -- "$bin" run sim1 --until 1 --out n --set rain_rate=1e300
expect 2 "parameter dt = 1e-300: must be in \[1e-06, 10\]" -- "$bin" run sim1 --until 1 --out n --set dt=1e-300
printf 'scenario { name = "r" }\nset { grid_nx = 4, grid_ny = 4 }\nat(0.1, function() rain(1e308) end)\n' > r.lua
expect 3 "r.lua:3: rain(): parameter rain_intensity = 1e+308: must be <= 1000" -- "$bin" run r.lua --until 1 --out r
grep -q 'inf' r/timeseries.csv && { echo "FAIL: inf in r/timeseries.csv"; failures=$((failures + 1)); }
expect 0 "" -- "$bin" run sim1 --until 0.5 --out fr $small --frames 0.5 --quiet
sed 's/^\(P 0 [^ ]* [^ ]* [^ ]* \)[^ ]*/\11e308/' fr/frames.xyz > fast.xyz
expect 4 "initial particle 0: .* velocity (1e+308, 0) overflow" -- "$bin" run sim1 --until 1 --out n $small --from fast.xyz
printf '1\nProperties=species:S:1:pos:R:3\nP 1 inf 0\n' > inf.xyz
expect 4 "inf.xyz:3: 'inf' is not a finite number" -- "$bin" run sim1 --until 1 --out n --from inf.xyz
# CLI hygiene (item 5): every option checked like --set, exit 2 with the reason.
for bad in -1 nan 0; do
  expect 2 "--until: '$bad' must be a finite number > 0" -- "$bin" run sim1 --until "$bad" --out n
  expect 2 "--frames: '$bad' must be a finite number > 0" -- "$bin" run sim1 --until 1 --frames "$bad" --out n
done
expect 2 "--seed -1: expected an integer in \[0, 18446744073709551615\]" -- "$bin" run sim1 --until 1 --seed -1 --out n
expect 2 "--out: must not be empty" -- "$bin" run sim1 --until 1 --out ""
expect 2 "--quiet-stride: '0' must be a whole number" -- "$bin" run sim1 --until 1 --quiet-stride 0 --out n
[ ! -e n ] && [ ! -e runs ] || { echo "FAIL: a refused run wrote a folder"; failures=$((failures + 1)); }
printf '1\nProperties=species:S:1:pos:R:3\nP 1 x 0\n' > bad.xyz
expect 2 "bad.xyz:3: malformed particle line: 'x' is not a number" -- "$bin" run sim1 --until 1 --out n --from bad.xyz
printf '99999999999\nProperties=species:S:1:pos:R:3\nP 1 1 0\n' > huge.xyz
expect 2 "huge.xyz:1: the frame's particle count = 99999999999 particles" -- "$bin" run sim1 --until 1 --out n --from huge.xyz
# Standard extended XYZ as OVITO and ASE write it (no id, velo or mass); its Lattice and pbc
# must be the run's slope (sim1: 100 x 50, open), else exit 2 with the --set that matches.
printf '2\nLattice="100.0 0.0 0.0 0.0 50.0 0.0 0.0 0.0 1.0" Origin="0 0 0" Properties=species:S:1:pos:R:3\nSi 0.5 0.5 0\nSi 1.5 0.5 0\n' > ovito.xyz
expect 0 "" -- "$bin" run sim1 --until 0.5 --out ov --from ovito.xyz --quiet
grep -q '^1,.*,resting' ov/particles.csv || { echo "FAIL: ov/particles.csv lacks the frame's particles"; failures=$((failures + 1)); }
printf '1\nLattice="10 0 0 0 5 0 0 0 0" Properties=species:S:1:pos:R:3 pbc="F F F"\nH 0.5 0.5 0\n' > ase.xyz
expect 2 "ase.xyz:2: the frame's Lattice is a slope of 10 x 5.*--set slope_length=10 --set slope_width=5" -- "$bin" run sim1 --until 1 --out n --from ase.xyz
printf '1\nLattice="100 0 0 0 50 0 0 0 0" Properties=species:S:1:pos:R:3 pbc="T F F"\nH 0.5 0.5 0\n' > wrap.xyz
expect 2 "wrap.xyz:2: the frame's pbc=\"T F ...\"" -- "$bin" run sim1 --until 1 --out n --from wrap.xyz
[ ! -e n ] || { echo "FAIL: a refused --from wrote a folder"; failures=$((failures + 1)); }
# Run-folder schema: a folder without "schema" (version 1) still plots; a newer one is refused.
cp -r ov ov1 && sed -i '/"schema": 2,/d' ov1/run.json
expect 0 "" -- "$bin" plot ov1
cp -r ov ov3 && sed -i 's/"schema": 2,/"schema": 3,/' ov3/run.json
expect 5 "ov3/run.json: run folder schema 3: this build of rainslide reads schemas 1 to 2" -- "$bin" plot ov3
# Headless text: a scenario's controls are shown escaped and never reach the terminal raw.
printf 'scenario { name = "s" }\nset { grid_nx = 4, grid_ny = 4 }\nat(0.1, function() say("\\27]52;c;aGVsbG8=\\7\\27[2J") end)\nat(0.2, function() error("\\27[2Jgone") end)\n' > say.lua
expect 3 '\\x1b]52;c;aGVsbG8=\\x07\\x1b\[2J' -- "$bin" run say.lua --until 1 --out say
"$bin" run say.lua --until 1 --out say >say.out 2>&1
grep -q "$(printf '\033')" say.out && { echo "FAIL: an ESC reached the terminal"; failures=$((failures + 1)); }
grep -q 'say.lua:4: \\x1b\[2Jgone' say.out || { echo "FAIL: error text not escaped"; failures=$((failures + 1)); }
# Outputs (item 3): a file that cannot be written is exit 5 naming it; run.json stays whole.
for f in timeseries.csv events.csv triggers.csv frames.xyz run.json.tmp particles.csv.tmp; do
  rm -rf full && mkdir full && ln -s /dev/full "full/$f"
  expect 5 "cannot write full/$f: No space left on device" -- "$bin" run sim1 --until 1 --out full $small --frames 0.5
done
# A disk that fills mid-run (a file size limit): the run stops at once, exit 5; what was flushed
# reads back, the torn last row dropped with a note.
(trap '' XFSZ; ulimit -f 16; "$bin" run sim1 --until 100 --out lim $small --quiet-stride 1 -q >lim.out 2>&1)
status=$?
[ "$status" -eq 5 ] && grep -q "cannot write lim/timeseries.csv: File too large" lim.out &&
  grep -q '"message": "cannot write lim/timeseries.csv' lim/run.json ||
  { echo "FAIL: file size limit -> $status"; cat lim.out; failures=$((failures + 1)); }
expect 0 "timeseries.csv:[0-9]*: the last line is incomplete" -- "$bin" plot lim
# Bytes that are not UTF-8 in an error: run.json is valid JSON with U+FFFD, the plot reads it.
printf 'scenario { name = "u" }\nset { grid_nx = 4, grid_ny = 4 }\nat(0.2, function() error("bad bytes \\255\\254 here") end)\n' > utf.lua
expect 3 'utf.lua:3: bad bytes \\xff\\xfe here' -- "$bin" run utf.lua --until 1 --out utf
grep -q "bad bytes $(printf '\357\277\275\357\277\275') here" utf/run.json ||
  { echo "FAIL: run.json message not sanitised"; failures=$((failures + 1)); }
expect 0 "files written to utf/plots" -- "$bin" plot utf
odd=$(printf 'sc\377n.lua')
printf 'scenario { name = "p" }\nset { grid_nx = 4, grid_ny = 4 }\n' > "$odd"
expect 0 "" -- "$bin" run "$odd" --until 0.5 --out odd -q
grep -q "\"scenario\": \"sc$(printf '\357\277\275')n.lua\"" odd/run.json ||
  { echo "FAIL: a scenario path with byte 0xff: run.json"; failures=$((failures + 1)); }
# A run killed mid-write: the torn last line of events.csv is dropped, the folder still plots.
expect 0 "" -- "$bin" run sim1 --until 1 --out torn $small -q
printf '1,2.5,3' >> torn/events.csv
expect 0 "events.csv:2: the last line is incomplete" -- "$bin" plot torn
# Two runs into one folder: the second is refused (exit 5, the holder's pid) before it truncates
# anything. After a SIGKILL the kernel drops the lock: a new run starts, the torn folder plots.
"$bin" run sim1 --until 3000 --out busy -q >/dev/null 2>&1 &
holder=$!
for _ in $(seq 100); do [ -s busy/.lock ] && [ -s busy/timeseries.csv ] && break; sleep 0.05; done
expect 5 "output folder busy is in use by another run (pid $holder)" -- "$bin" run sim1 --until 1 --out busy
kill -KILL "$holder"; wait "$holder" 2>/dev/null
expect 0 "files written to busy/plots" -- "$bin" plot busy
expect 0 "" -- "$bin" run sim1 --until 1 --out busy $small -q
# Branches (issue 12): --branch-at T --branch CODE runs lanes A and B into OUT/A and OUT/B; up
# to T they are the same run, byte for byte; B ran CODE there.
expect 0 "" -- "$bin" run sim1 --until 1 --branch-at 0.5 --branch 'rain(0)' --out br $small -q
if [ -f br/A/timeseries.csv ] && [ -f br/B/timeseries.csv ]; then
  upto=$(awk -F, 'NR > 1 && $2 <= 0.5' br/A/timeseries.csv | wc -l)
  cmp -s <(head -n "$((upto + 1))" br/A/timeseries.csv) <(head -n "$((upto + 1))" br/B/timeseries.csv) ||
    { echo "FAIL: the lanes differ before the branch"; failures=$((failures + 1)); }
  col=$(head -n 1 br/A/timeseries.csv | tr ',' '\n' | grep -n '^rain_intensity$' | cut -d: -f1)
  [ "$(tail -n 1 br/B/timeseries.csv | cut -d, -f"$col")" = 0 ] && [ "$(tail -n 1 br/A/timeseries.csv | cut -d, -f"$col")" != 0 ] ||
    { echo "FAIL: lane B's rain was not stopped (or lane A's was)"; failures=$((failures + 1)); }
else
  echo "FAIL: --branch-at wrote no br/A and br/B"; failures=$((failures + 1))
fi
expect 2 "needs --branch CODE" -- "$bin" run sim1 --until 1 --branch-at 0.5 --out brx
expect 2 "branch:1: unexpected symbol" -- "$bin" run sim1 --until 1 --branch-at 0.5 --branch 'rain(' --out brx
expect 2 "before the branch" -- "$bin" run sim1 --until 1 --branch-at 5 --branch 'rain(0)' --out bry $small -q
echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
