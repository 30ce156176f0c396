#!/usr/bin/env bash
# `rainslide sweep` as a user meets it: a local sweep, resume, refusals, the same points under GNU
# Parallel and a Slurm array (run by hand), collect, byte-identical points. Usage: sweep.sh RAINSLIDE
set -u
bin=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "${BASH_SOURCE[0]}")/expect.sh"
cd "$work"
# sweep.csv without its wall-time column (the last): what must not depend on how points ran.
table() { cut -d, -f1-16 "$1"; }
small=(--set grid_nx=4 --set grid_ny=4 --until 3)
plan=(sim1 --vary slope_angle=20:24:2 --vary rain_intensity=1,2 --seeds 1..2 "${small[@]}")

# 3 slopes x 2 intensities x 2 seeds, two at a time.
expect 0 "sweep.csv: 12 points, 12 completed, 0 failed, 0 missing" -- "$bin" sweep "${plan[@]}" --jobs 2 --out s
check "sweep.csv has a header and 12 rows" -- test "$(wc -l < s/sweep.csv)" -eq 13
check "every point's run.json says completed" -- test "$(grep -l '"status": "completed"' s/runs/*/run.json | wc -l)" -eq 12
check "the TO of 20:24:2 is included and the seeds vary last" -- \
  test "$(sed -n 2p s/sweep.csv | cut -d, -f1)" = "slope_angle=20_rain_intensity=1_seed=1" -a \
       "$(sed -n 13p s/sweep.csv | cut -d, -f1)" = "slope_angle=24_rain_intensity=2_seed=2"
check "a plot per figure and varied parameter, with its script" -- \
  test -f s/plots/final_min_fs_vs_slope_angle.gp -a -f s/plots/final_min_fs_vs_rain_intensity.dat
check "the axes carry the parameter's and the figure's units (sim1 reads cgs)" -- \
  grep -qx "set xlabel 'slope_angle \[deg\]'" s/plots/max_kinetic_energy_vs_slope_angle.gp
check "an energy axis in erg" -- \
  grep -qx "set ylabel 'largest kinetic energy \[erg\]'" s/plots/max_kinetic_energy_vs_slope_angle.gp
expect 0 "4 completed" -- "$bin" sweep sim1 --reading paper --vary cohesion=0.01,0.02 --seeds 1..2 "${small[@]}" --out sp
check "the paper reading's axes in model units" -- \
  grep -qx "set xlabel 'cohesion \[model units\]'" sp/plots/max_kinetic_energy_vs_cohesion.gp

# Resume: nothing to do the second time; a point whose folder is unfinished runs again.
expect 0 "12 of 12 points already complete: skipped" -- "$bin" sweep "${plan[@]}" --jobs 2 --out s
rm s/runs/slope_angle=22_rain_intensity=2_seed=1/run.json
expect 0 "11 of 12 points already complete: skipped" -- "$bin" sweep "${plan[@]}" --jobs 2 --out s
check "the re-run point completed" -- test -f s/runs/slope_angle=22_rain_intensity=2_seed=1/run.json

# The table does not depend on --jobs.
expect 0 "12 completed" -- "$bin" sweep "${plan[@]}" --jobs 1 --out s1
check "sweep.csv is the same with --jobs 1 and --jobs 2 (wall time aside)" -- cmp -s <(table s/sweep.csv) <(table s1/sweep.csv)

# Refusals: another plan in the same folder, bad specifications, a second sweep at once.
expect 2 "holds another sweep" -- "$bin" sweep sim1 --vary slope_angle=30,31 "${small[@]}" --out s
expect 2 "slope_angel" -- "$bin" sweep sim1 --vary slope_angel=1,2 "${small[@]}" --out bad
expect 2 "TO must not be below FROM" -- "$bin" sweep sim1 --vary slope_angle=5:1:1 "${small[@]}" --out bad
expect 2 "is not a whole number" -- "$bin" sweep sim1 --vary slope_angle=20 --seeds 1..x "${small[@]}" --out bad
expect 2 "parameter mass" -- "$bin" sweep sim1 --vary mass=-1,1 "${small[@]}" --out bad
"$bin" sweep sim1 --vary slope_angle=20 --seeds 1..4 --until 3000 --jobs 1 --out busy >/dev/null 2>&1 &
holder=$!
for _ in $(seq 100); do [ -s busy/.lock ] && break; sleep 0.05; done
expect 5 "in use by another run (pid $holder)" -- "$bin" sweep sim1 --vary slope_angle=20 --seeds 1..4 --until 3000 --out busy
# Ctrl-C (SIGINT): the point in flight stops, exit 130; the same command goes on later.
kill -INT "$holder"
wait "$holder"
check "an interrupted sweep exits 130" -- test $? -eq 130
check "an interrupted sweep still writes sweep.csv" -- test -f busy/sweep.csv

# The same points emitted: GNU Parallel runs them, --collect builds the same table.
expect 0 "12 points in e/commands.txt" -- "$bin" sweep "${plan[@]}" --out e --emit
check "commands.txt has one absolute command per point" -- test "$(grep -c "^$(cd "$(dirname "$bin")" && pwd)/rainslide run " e/commands.txt)" -eq 12
expect 1 "12 points still missing" -- "$bin" sweep --collect --out e
if command -v parallel >/dev/null; then
  (cd / && parallel --will-cite --jobs 2 < "$work/e/commands.txt")  # from another directory
  check "GNU Parallel ran every point" -- test "$(grep -l '"status": "completed"' e/runs/*/run.json | wc -l)" -eq 12
  expect 0 "12 completed, 0 failed, 0 missing" -- "$bin" sweep --collect --out e
  check "the table under GNU Parallel is the local sweep's" -- cmp -s <(table s/sweep.csv) <(table e/sweep.csv)
else
  echo "FAIL: GNU Parallel is not installed (tools/install-deps.sh installs it)"; failures=$((failures + 1))
fi
# A point's files are byte-identical whether the sweep ran it or it ran alone.
p=slope_angle=24_rain_intensity=1_seed=2
line=$(grep -n "/runs/$p " e/commands.txt | cut -d: -f1)
sed -n "${line}p" e/commands.txt | sed "s#$work/e/runs/$p#$work/alone#" > alone.sh
bash alone.sh >/dev/null 2>&1
for f in timeseries.csv events.csv triggers.csv particles.csv; do
  check "$f of $p alone equals the sweep's" -- cmp -s alone/$f s/runs/$p/$f
done

# The Slurm script: valid bash, and its tasks run the points when SLURM_ARRAY_TASK_ID is set.
expect 0 "points in f/commands.txt" -- "$bin" sweep sim1 --vary slope_angle=20,22 "${small[@]}" --out f --emit
check "slurm.sh is valid bash with an array of 2" -- bash -n f/slurm.sh
check "slurm.sh asks for --array=1-2" -- grep -q '^#SBATCH --array=1-2$' f/slurm.sh
for task in 1 2; do SLURM_ARRAY_TASK_ID=$task bash f/slurm.sh >/dev/null 2>&1; done
expect 0 "2 completed, 0 failed, 0 missing" -- "$bin" sweep --collect --out f
check "a task id beyond the array is refused" -- bash -c "! SLURM_ARRAY_TASK_ID=3 bash f/slurm.sh 2>/dev/null"

# A point that fails is recorded with its status, exit code and reason; the others run on.
cat > fails.lua <<'LUA'
scenario { name = "fails", preset = "sim1", horizon = 2 }
at(1, function() if param("slope_angle") > 20.5 then error("too steep for this test") end end)
LUA
expect 1 "point slope_angle=21_seed=1: failed (exit 3" -- "$bin" sweep fails.lua --vary slope_angle=20,21,22 --set grid_nx=3 --set grid_ny=3 --jobs 2 --out x
check "the failed points are rows with status, exit code and reason; the good one completed" -- \
  test "$(grep -c ',script_error,3,.*too steep for this test' x/sweep.csv)" -eq 2 -a \
       "$(grep -c '^slope_angle=20_seed=1,20,1,completed,0,' x/sweep.csv)" -eq 1

# A sweep file: its vary and seeds, the command line's --set after its set{}, and a summary.
cat > grains.lua <<'LUA'
sweep {
  scenario = "sim1",
  vary = { "slope_angle=20,21" },
  seeds = "1..2",
  horizon = 2,
  set = { grid_nx = 3, grid_ny = 3 },
  summary = function(run)
    if run.params.slope_angle > 20.5 then error("no figure at 21 degrees") end
    return { grains = #run.x, last_t = run.final.t }
  end,
}
LUA
expect 0 "4 completed" -- "$bin" sweep grains.lua --set grid_ny=4 --out g
check "the summary's figures are columns" -- grep -q ',grains,last_t$' <(head -n 1 g/sweep.csv)
check "grains = 3 x 4 particles, last_t = the horizon, at 20 degrees" -- \
  test "$(grep '^slope_angle=20_seed=1,' g/sweep.csv | awk -F, '{ print $(NF - 1) "," $NF }')" = "12,2"
check "a summary that fails says why in the reason column" -- grep -q 'slope_angle=21_seed=2,.*no figure at 21 degrees' g/sweep.csv
printf 'sweep { scenario = "sim1", vary = { 42 } }\n' > broken.lua
expect 3 "vary\[1\] must be a string" -- "$bin" sweep broken.lua --out gb

echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
