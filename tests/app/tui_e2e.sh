#!/usr/bin/env bash
# End-to-end test of the live view: drives the real binary in tmux as a person would.
#
#   tests/app/tui_e2e.sh BINARY SCENARIO [EXTRA ARGS...]
#
# Starts `BINARY SCENARIO --out DIR --seed 1 [EXTRA ARGS]` in a detached tmux session of 100 x 30
# on a private tmux server, then: map, status (with units) and legend present; pause; single
# step advances the step counter by exactly one and the dynamics clock by exactly dt = 0.01;
# `:rain(0)` gives intensity 0; every view cycles and shows its legend (the water, pore-pressure
# and both factor-of-safety views name their fixed bins, and the water legend does not change
# while the run steps); `e` exports: every plot's .dat and .gp and, with gnuplot, a real PNG,
# all newer than the key press; shrinking to 30 x 8 shows the
# size notice; 80 x 24 keeps the most important status lines and its help scrolls to the views;
# the untouched lattice draws without gaps; growing back restores the view;
# `q` exits with status 0 and the terminal is restored (alternate screen off, cursor visible).
# Then once more in the C locale with NO_COLOR: only ASCII on screen in every view, no colour
# code (the terminal's own foreground and background stay), and SIGTERM
# exits 143 with the terminal restored.
# Exit 0 = pass, 1 = fail,
# 77 = skipped (no tmux), for ctest's SKIP_RETURN_CODE.
set -euo pipefail

if [[ $# -lt 2 ]]; then
  echo "usage: $0 BINARY SCENARIO [EXTRA ARGS...]" >&2
  exit 2
fi
command -v tmux >/dev/null || { echo "SKIP: tmux not installed"; exit 77; }
BIN=$(realpath "$1")
SCENARIO=$2
[[ -f $SCENARIO ]] && SCENARIO=$(realpath "$SCENARIO")
shift 2
EXTRA=("$@")
[[ -x $BIN ]] || { echo "FAIL: $BIN is not an executable" >&2; exit 1; }

WORK=$(mktemp -d "${TMPDIR:-/tmp}/rainslide-e2e.XXXXXX")
OUT=$WORK/out
SOCKET=rainslide-e2e-$$      # a private tmux server: never touches the user's sessions
T=main
tm() { tmux -L "$SOCKET" "$@"; }
cleanup() {
  # A view stuck in a step ignores one signal; the second restores the terminal and exits.
  local pane_pid child
  pane_pid=$(tm display-message -p -t "$T" '#{pane_pid}' 2>/dev/null || true)
  if [[ -n $pane_pid ]]; then
    for child in $(pgrep -P "$pane_pid" 2>/dev/null || true); do
      kill -TERM "$child" 2>/dev/null || continue
      sleep 0.2
      kill -TERM "$child" 2>/dev/null || continue
      sleep 0.2
      kill -KILL "$child" 2>/dev/null || true
    done
  fi
  tm kill-server >/dev/null 2>&1 || true
  if [[ ${KEEP_WORK:-0} == 1 ]]; then echo "work folder kept: $WORK"; else rm -rf "$WORK"; fi
}
trap cleanup EXIT

fail() {
  echo "FAIL: $*" >&2
  echo "----- screen -----" >&2
  tm capture-pane -p -t "$T" >&2 2>/dev/null || true
  echo "------------------" >&2
  exit 1
}
pass() { echo "ok: $*"; }
screen() { tm capture-pane -p -t "$T"; }

# wait_for REGEX [SECONDS]: until the screen matches (extended regex).
wait_for() {
  local regex=$1 limit=${2:-10} i
  for ((i = 0; i < limit * 20; i++)); do
    if screen | grep -Eq -- "$regex"; then return 0; fi
    sleep 0.05
  done
  fail "timed out after ${limit}s waiting for /$regex/"
}

# value LABEL: the first number after a status label, e.g. value "step".
value() {
  screen | sed -nE "s/.*│?$1 +([0-9.eE+-]+).*/\1/p; s/.*\|$1 +([0-9.eE+-]+).*/\1/p" | head -n 1
}

# The wrapper records the exit status, then marks the pane so the restored terminal can be seen.
{
  echo '#!/usr/bin/env bash'
  printf '%q ' "$BIN" "$SCENARIO" --out "$OUT" --seed 1 ${EXTRA[@]+"${EXTRA[@]}"}
  echo
} >"$WORK/run.sh"
cat >>"$WORK/run.sh" <<WRAP
echo \$? > "$WORK/status"
echo AFTER-EXIT
exec sleep 600
WRAP
chmod +x "$WORK/run.sh"

# A UTF-8 locale and a 256-colour terminal, as in a classroom; NO_COLOR must not leak in.
tm -f /dev/null new-session -d -s "$T" -x 100 -y 30 \
  "env -u NO_COLOR LC_ALL=C.UTF-8 TERM=tmux-256color $WORK/run.sh"
tm set-option -t "$T" remain-on-exit on >/dev/null

# 1. The screen appears; pause at once so the run stays put while we look.
wait_for 'status' 15
tm send-keys -t "$T" Space
wait_for 'PAUSED' 5
pass "live view started and paused"

# 2. Map, status and legend.
screen | grep -q 'slope: at rest / moving' || fail "no map title"
screen | grep -q '●' || fail "no particles on the map"
for label in 'rain clock' 'dyn. clock' 'step' 'slope' 'rain I' 'water' 'r_u' 'inf-slope FS' \
  'eff. mu_s' 'eff. mu_d' 'kinetic E' 'moving' 'left'; do
  screen | grep -q "$label" || fail "status lacks '$label'"
done
# The default reading is cgs: clocks in s, energy in erg; "eff." is explained in the border.
screen | grep -Eq 'rain clock +[0-9.]+ s of [0-9.]+ s' || fail "rain clock without its unit"
screen | grep -Eq 'dyn\. clock +[0-9.]+ s' || fail "dynamics clock without its unit"
screen | grep -Eq 'kinetic E +[0-9.e+-]+ erg' || fail "kinetic energy without its unit"
screen | grep -Eq 'inf-slope FS +[0-9.]+ min \([0-9]+ < 1\)' || fail "no least infinite-slope FS"
screen | grep -q 'eff. mu = mu f (1 - r_u)' || fail "the status does not say what eff. mu is"
screen | grep -q 'FS>1' || fail "the strip chart has no factor-of-safety rows"
screen | grep -q 'legend: at rest / moving' || fail "no legend"
screen | grep -q 'at rest (held by friction)' || fail "legend has no entries"
pass "map, status (with units), chart and legend present"

# 2b. The untouched lattice draws as a uniform block (no false cracks from resampling): in
# every map row with particles they run without a gap, and every such row spans the same width.
lattice_rows() { screen | sed -n 's/^│\([^│]*\)│.*/\1/p' | grep '●' | sed -E 's/^[^●]*//; s/[^●]*$//'; }
[[ -n $(lattice_rows) ]] || fail "no lattice rows on the map"
gaps=$(lattice_rows | grep -v -E '^(●)+$' || true)
[[ -z $gaps ]] || fail "the untouched lattice has gaps on the map: $gaps"
[[ $(lattice_rows | awk '{ print length($0) }' | sort -u | wc -l) -eq 1 ]] ||
  fail "the untouched lattice's rows differ in width"
pass "the untouched lattice draws as a uniform block ($(lattice_rows | wc -l) rows)"

# 3. Single step: exactly one step, exactly dt on the dynamics clock.
sleep 0.3
step0=$(value step)
dyn0=$(value 'dyn\. clock')
[[ -n $step0 && -n $dyn0 ]] || fail "cannot read step / dynamics clock"
sleep 0.3
[[ $(value step) == "$step0" ]] || fail "still running while paused"
tm send-keys -t "$T" .
for ((i = 0; i < 100; i++)); do [[ $(value step) != "$step0" ]] && break; sleep 0.05; done
step1=$(value step)
dyn1=$(value 'dyn\. clock')
[[ $step1 -eq $((step0 + 1)) ]] || fail "single step went from step $step0 to $step1"
expected=$(awk -v t="$dyn0" 'BEGIN { printf "%.2f", t + 0.01 }')
[[ $dyn1 == "$expected" ]] || fail "dynamics clock went from $dyn0 to $dyn1, expected $expected"
sleep 0.3
[[ $(value step) == "$step1" ]] || fail "kept running after a single step"
pass "single step: step $step0 -> $step1, dynamics clock $dyn0 -> $dyn1"

# 4. Stop the rain from the ':' line.
tm send-keys -t "$T" :
wait_for '^:' 3
tm send-keys -t "$T" -l 'rain(0)'
tm send-keys -t "$T" Enter
tm send-keys -t "$T" .   # one step, in case the command takes effect at the next step
wait_for 'rain I +0 +\(dry\)' 5
pass "':rain(0)' stopped the rain"

# 5. Every view, and back to the first; the new views say what they show and on which bins.
# The legend's bin lines: "glyph range" at the end of a row, inside the right column's box.
legend_bins() { screen | sed -n 's/.*│ \(. [^│]*\)│$/\1/p' | grep -E '\.\.|>='; }
declare -A must=(
  ['water content']='saturation S = water/capacity|>= 0.99: saturated|0.4 .. 0.6|fixed bins, mean/cell'
  ['pore pressure r_u']='r_u = u / sigma_n at the base|lags the water|0.2 .. 0.3|>= 0.5: near saturated'
  ['infinite-slope FS']='the ground alone, no contacts|0.9 .. 1: neighbours hold it|1 .. 1.1: just holds|flat runout: no slope|moving: no static FS|TRIGRS, fixed, min/cell'
  ['particle FS (Eq. 2)']='Eq. 2 with the contact forces|0.9 .. 1: slides|1 .. 1.1: just holds|moving: no static FS|fixed bins, min/cell'
)
for view in 'water content' 'pore pressure r_u' 'infinite-slope FS' 'particle FS (Eq. 2)' \
  'static friction field' 'cohesion field' 'particle density' 'at rest / moving'; do
  tm send-keys -t "$T" v
  wait_for "slope: ${view//[().]/.}" 3
  screen | grep -q "legend: ${view%% (*}" || fail "no legend in view '$view'"
  if [[ -n ${must[$view]:-} ]]; then
    IFS='|' read -ra lines <<<"${must[$view]}"
    for line in "${lines[@]}"; do
      screen | grep -qF -- "$line" || fail "the legend of '$view' lacks '$line'"
    done
  fi
  if [[ $view == 'water content' ]]; then  # fixed bins: stepping does not move them
    before=$(legend_bins)
    for ((k = 0; k < 5; k++)); do tm send-keys -t "$T" .; done
    sleep 0.5
    after=$(legend_bins)
    [[ $(wc -l <<<"$before") == 6 ]] || fail "expected the water legend's six bins, got: $before"
    [[ $before == "$after" ]] || fail "the water legend changed while stepping"
  fi
done
tm send-keys -t "$T" Tab
wait_for 'slope: water content' 3
tm send-keys -t "$T" V
wait_for 'slope: at rest / moving' 3
pass "all eight views cycle (v, Tab, V); the hydrology and FS legends name their fixed bins"

# 6. Export: this export writes every plot of the run so far into DIR/plots: each
# .png with its .dat and .gp, each a real PNG (its 8-byte signature), all newer than the key press.
mkdir -p "$OUT"
touch "$WORK/before-export"
sleep 1.1   # file times have a resolution of at most a second on some file systems
tm send-keys -t "$T" e
# (water is skipped while no water has entered the soil, which depends on when the pause came)
expected=(energy moving friction mean_velocity positions stability)
newer() { [[ -f $1 && $1 -nt $WORK/before-export ]]; }
done_export=""
for ((i = 0; i < 600; i++)); do
  done_export=1
  for name in "${expected[@]}"; do newer "$OUT/plots/$name.gp" || done_export=""; done
  [[ -n $done_export ]] && break
  sleep 0.05
done
[[ -n $done_export ]] || fail "the export did not write ${expected[*]} (.gp) into $OUT/plots within 30 s"
if command -v gnuplot >/dev/null; then
  png_signature=$(printf '\x89PNG\r\n\x1a\n' | od -An -tx1)
  for ((i = 0; i < 600; i++)); do
    missing=""
    for name in "${expected[@]}"; do newer "$OUT/plots/$name.png" || missing+=" $name"; done
    [[ -z $missing ]] && break
    sleep 0.05
  done
  [[ -z $missing ]] || fail "gnuplot is installed but the export rendered no PNG for:$missing"
  sleep 0.5   # the last PNG may still be being written
  for png in "$OUT"/plots/*.png; do
    newer "$png" || fail "$png is left from before this export"
    newer "${png%.png}.dat" && newer "${png%.png}.gp" || fail "$png without a new .dat and .gp"
    [[ $(head -c 8 "$png" | od -An -tx1) == "$png_signature" ]] || fail "$png is not a PNG"
  done
fi
pass "export: $(find "$OUT/plots" -type f -newer "$WORK/before-export" | wc -l) files in $OUT/plots"

# 7. Too small, then back.
tm resize-window -t "$T" -x 30 -y 8
wait_for 'terminal too small: 30 x 8' 5
screen | grep -q 'need ' || fail "the size notice does not say what it needs"
pass "30 x 8 shows the size notice"
tm resize-window -t "$T" -x 80 -y 24
wait_for 'slope: at rest / moving' 5
for label in 'rain clock' 'rain I' 'inf-slope FS' 'water' 'slope'; do
  screen | grep -q "$label" || fail "80 x 24: status lacks '$label'"
done
screen | grep -q 'legend: ' || fail "80 x 24: no legend"
pass "80 x 24 keeps the main status lines and the legend"
# A help taller than 80 x 24 scrolls: its border says which rows, PgDn reaches the views.
tm send-keys -t "$T" '?'
wait_for 'help 1-[0-9]+ of [0-9]+' 3
screen | grep -q 'infinite-slope FS' && fail "80 x 24: the help's first page should not reach the views"
for ((i = 0; i < 3; i++)); do tm send-keys -t "$T" PageDown; done
wait_for 'infinite-slope FS +FS of the ground alone' 3
tm send-keys -t "$T" Escape
sleep 0.3
screen | grep -Eq 'help [0-9]+-[0-9]+ of' && fail "Esc did not close the help"
pass "80 x 24: the help scrolls (PgDn) to the views and their captions; Esc closes it"
tm resize-window -t "$T" -x 100 -y 30
wait_for 'slope: at rest / moving' 5
wait_for 'legend: ' 5
wait_for 'eff. mu_d' 5
pass "100 x 30 restores the view"

# 8. Quit: exit status 0 and the terminal restored.
tm send-keys -t "$T" q
for ((i = 0; i < 200; i++)); do [[ -s $WORK/status ]] && break; sleep 0.05; done
[[ -s $WORK/status ]] || fail "did not exit within 10 s of 'q'"
status=$(cat "$WORK/status")
[[ $status == 0 ]] || fail "exit status $status after 'q'"
wait_for 'AFTER-EXIT' 5
[[ $(tm display-message -p -t "$T" '#{alternate_on}') == 0 ]] || fail "still on the alternate screen"
[[ $(tm display-message -p -t "$T" '#{cursor_flag}') == 1 ]] || fail "cursor left hidden"
pass "q: exit status 0, terminal restored"

# 9. A plain terminal: C locale (ASCII glyphs) and NO_COLOR; then SIGTERM restores it too.
rm -f "$WORK/status"
tm respawn-pane -k -t "$T" "env NO_COLOR=1 LC_ALL=C TERM=tmux-256color $WORK/run.sh"
wait_for 'status' 15
screen | grep -q '+- slope: at rest / moving' || fail "no ASCII frame in the C locale"
if screen | LC_ALL=C grep -q '[^ -~]'; then fail "non-ASCII output in the C locale"; fi
# NO_COLOR keeps the terminal's own colours (a light projector theme stays light): no foreground
# or background colour code, only the defaults 39 / 49 and attributes.
colour_codes=$(tm capture-pane -e -p -t "$T" |
  grep -oP '\e\[([0-9;]*;)?(3[0-8]|4[0-8]|9[0-7]|10[0-7])(;[0-9;]*)?m' | sort -u | cat -v | tr '\n' ' ' || true)
[[ -z $colour_codes ]] || fail "NO_COLOR: colour codes on screen: $colour_codes"
for ((k = 0; k < 8; k++)); do  # every view, back to the first
  tm send-keys -t "$T" v
  sleep 0.3
  if screen | LC_ALL=C grep -q '[^ -~]'; then fail "non-ASCII output in the C locale, view $((k + 1))"; fi
done
wait_for '[+]- slope: at rest / moving' 3
[[ $(tm display-message -p -t "$T" '#{alternate_on}') == 1 ]] || fail "the view is not on the alternate screen"
pane_pid=$(tm display-message -p -t "$T" '#{pane_pid}')
app_pid=$(pgrep -P "$pane_pid" | head -n 1)
[[ -n $app_pid ]] || fail "cannot find the process of the view"
kill -TERM "$app_pid"
for ((i = 0; i < 200; i++)); do [[ -s $WORK/status ]] && break; sleep 0.05; done
[[ -s $WORK/status ]] || fail "did not exit within 10 s of SIGTERM"
status=$(cat "$WORK/status")
[[ $status == 143 ]] || fail "exit status $status after SIGTERM, expected 143 (128 + 15)"
wait_for 'AFTER-EXIT' 5
[[ $(tm display-message -p -t "$T" '#{alternate_on}') == 0 ]] || fail "SIGTERM left the alternate screen on"
pass "C locale + NO_COLOR: ASCII only; SIGTERM: exit 143, terminal restored"
# Errors pause, the log scrolls, keys for rain intensity and slope (issue 11), at 160 x 48 on a
# scenario file of our own so that it can be saved broken.
cat >"$WORK/lesson.lua" <<'LUA'
scenario { name = "e2e_lesson", horizon = 3000 }
at(5000, function() say("never") end)
LUA
{
  echo '#!/usr/bin/env bash'
  printf '%q ' "$BIN" "$WORK/lesson.lua" --out "$WORK/out_lesson" --seed 1
  echo
  echo "echo \$? > \"$WORK/status2\"; exec sleep 600"
} >"$WORK/lesson.sh"
chmod +x "$WORK/lesson.sh"
tm resize-window -t "$T" -x 160 -y 48 >/dev/null 2>&1 || true
tm respawn-pane -k -t "$T" "env -u NO_COLOR LC_ALL=C.UTF-8 TERM=tmux-256color $WORK/lesson.sh"
wait_for 'e2e_lesson.*RUNNING' 15
tm send-keys -t "$T" ':'
tm send-keys -t "$T" -l 'when(function() return state.movng > 25 end, function() pause() end)'
tm send-keys -t "$T" Enter
wait_for 'e2e_lesson.*PAUSED' 5
wait_for "state has no field 'movng'" 3
screen | grep -q 'the run is over' && fail "a script error ended the run"
tm send-keys -t "$T" Space
wait_for 'e2e_lesson.*RUNNING' 3
tm send-keys -t "$T" ':'
tm send-keys -t "$T" -l 'callbacks()'
tm send-keys -t "$T" Enter
wait_for 'when +\(console\):1 +disabled' 3
pass "a typo in a when() pauses the run with the error; space resumes; callbacks() lists it disabled"

rain_before=$(value 'rain I')
tm send-keys -t "$T" I
wait_for 'rain I = 2 \(was 1' 3
[[ $(value 'rain I') == 2 ]] || fail "rain I reads $(value 'rain I') after I, expected 2 (was $rain_before)"
tm send-keys -t "$T" i i
wait_for 'rain I = 0.5 \(was 1' 3
[[ $(value 'rain I') == 0.5 ]] || fail "rain I reads $(value 'rain I') after I i i, expected 0.5"
slope_before=$(value 'slope')
tm send-keys -t "$T" A
wait_for "slope angle $((slope_before + 1)) deg \(was $slope_before deg\)" 3
[[ $(value 'slope') == $((slope_before + 1)) ]] || fail "slope reads $(value 'slope') after A, expected $((slope_before + 1))"
tm send-keys -t "$T" a
wait_for "slope angle $slope_before deg" 3
pass "I / i step the rain intensity (1 -> 2 -> 1 -> 0.5), A / a the slope angle, on screen"

# Saving the file with a syntax error keeps the old run going.
sleep 1.1  # a newer modification time than the one watched
printf 'scenario { name = "e2e_lesson", horizon = 3000 }\nat(5000, function() say("never") end\n' >"$WORK/lesson.lua"
wait_for 'reload failed, the current run goes on' 5
wait_for 'lesson.lua:[0-9]+:' 2
step_a=$(value 'step')
sleep 0.5
step_b=$(value 'step')
screen | grep -Eq 'e2e_lesson.*RUNNING' || fail "the run is not running after a failed reload"
[[ $step_b != "$step_a" ]] || fail "the old run stopped stepping after a failed reload (step $step_a)"
pass "a reload that does not parse names file:line and the old run goes on"
# Saving it fixed reloads it into a folder of its own; the first run's folder stays as it was.
sleep 1.1
printf 'scenario { name = "e2e_lesson", horizon = 3000 }\nat(5000, function() say("never") end)\n' >"$WORK/lesson.lua"
wait_for 'reloaded e2e_lesson' 5
for ((i = 0; i < 40; i++)); do [[ -f $WORK/out_lesson.2/timeseries.csv ]] && break; sleep 0.05; done
[[ -f $WORK/out_lesson.2/timeseries.csv ]] || fail "the reloaded run writes no $WORK/out_lesson.2"
grep -q '"status": "interrupted"' "$WORK/out_lesson/run.json" || fail "the first run's run.json was not finished"
pass "a reload that loads writes a new folder (out_lesson.2), the first run's folder is finished"

# The log scrolls back and returns to live.
tm send-keys -t "$T" Space
for ((k = 0; k < 12; k++)); do tm send-keys -t "$T" ':' && tm send-keys -t "$T" -l "say('line $k')" && tm send-keys -t "$T" Enter; done
wait_for 'line 11' 3
tm send-keys -t "$T" PPage
wait_for '(↑|\^) [0-9]+ older' 3
wait_for '(↓|v) [0-9]+ newer, End: live' 3
tm send-keys -t "$T" End
sleep 0.3
screen | grep -q 'newer, End: live' && fail "End did not return the log to live"
tm send-keys -t "$T" L
wait_for 'line 3' 3
tm send-keys -t "$T" Escape
tm send-keys -t "$T" q
for ((i = 0; i < 100; i++)); do [[ -s $WORK/status2 ]] && break; sleep 0.05; done
[[ $(cat "$WORK/status2" 2>/dev/null) == 0 ]] || fail "q did not exit 0 from the lesson"
grep -q "error: (console):1: state has no field 'movng'" "$WORK/out_lesson/log.txt" ||
  fail "log.txt lacks the error"
pass "PgUp scrolls the log back with a marker, End returns to live, L shows the big log; log.txt has the error"

# Rewind (issue 12): a bookmark, run on, '<' goes back to the previous snapshot and the run goes
# on from there; :restore("b1") returns to the bookmark's step; the rewound run writes DIR.2.
{
  echo '#!/usr/bin/env bash'
  printf '%q ' "$BIN" sim1 --out "$WORK/out_rewind" --seed 1
  echo
  echo "echo \$? > \"$WORK/status3\"; exec sleep 600"
} >"$WORK/rewind.sh"
chmod +x "$WORK/rewind.sh"
tm respawn-pane -k -t "$T" "env -u NO_COLOR LC_ALL=C.UTF-8 TERM=tmux-256color $WORK/rewind.sh"
wait_for 'sim1.*RUNNING' 15
sleep 1
tm send-keys -t "$T" b
wait_for 'bookmark b1 at t = ' 3
sleep 1.5
tm send-keys -t "$T" Space
wait_for 'sim1.*PAUSED' 3
before=$(value 'step')
tm send-keys -t "$T" '<'
wait_for 'rewound to t = ' 20
back=$(value 'step')
((back < before)) || fail "'<' left the step at $back (was $before)"
tm send-keys -t "$T" Space
wait_for 'sim1.*RUNNING' 3
sleep 1
((  $(value 'step') > back )) || fail "the rewound run does not step on from $back"
[[ -f $WORK/out_rewind.2/timeseries.csv ]] || fail "the rewound run writes no $WORK/out_rewind.2"
tm send-keys -t "$T" B
wait_for 'bookmark b1: t = ' 3
b1=$(sed -nE 's/.*bookmark b1: t = [0-9.]+, dynamics [0-9.]+, step ([0-9]+).*/\1/p' "$WORK/out_rewind.2/log.txt" | tail -n 1)
[[ -n $b1 ]] || fail "B did not list b1 with its step in log.txt"

tm send-keys -t "$T" ':'
tm send-keys -t "$T" -l 'restore("b1")'
tm send-keys -t "$T" Enter
wait_for 'restored b1' 20
[[ $(value 'step') == "$b1" ]] || fail ":restore(\"b1\") went to step $(value 'step'), the bookmark is at $b1"
tm send-keys -t "$T" q
for ((i = 0; i < 100; i++)); do [[ -s $WORK/status3 ]] && break; sleep 0.05; done
[[ $(cat "$WORK/status3" 2>/dev/null) == 0 ]] || fail "q did not exit 0 after rewinding"
[[ -f $WORK/out_rewind.3/run.json && -f $WORK/out_rewind/run.json ]] || fail "a rewind overwrote a run folder"
pass "b bookmarks, < rewinds and the run goes on (in DIR.2), B lists, :restore(\"b1\") returns to its step"

# Run to the next avalanche (issue 12): N runs at full speed until an event starts, watches it
# at 5x and pauses when it ends, with nothing moving.
{
  echo '#!/usr/bin/env bash'
  printf '%q ' "$BIN" sim1 --out "$WORK/out_chase" --seed 1
  echo
  echo "echo \$? > \"$WORK/status4\"; exec sleep 600"
} >"$WORK/chase.sh"
chmod +x "$WORK/chase.sh"
tm respawn-pane -k -t "$T" "env -u NO_COLOR LC_ALL=C.UTF-8 TERM=tmux-256color $WORK/chase.sh"
wait_for 'sim1.*RUNNING' 15
tm send-keys -t "$T" N
wait_for 'running at full speed to the next avalanche' 3
wait_for 'avalanche [0-9]+ ended \([0-9]+ particles?\): paused' 90
screen | grep -Eq 'sim1 +seed 1 +PAUSED' || fail "N did not pause at the avalanche's end"
grep -q 'started: watching at 5x' "$WORK/out_chase/log.txt" || fail "N did not slow down to watch the avalanche"
(( $(value 'events') >= 1 )) || fail "no event counted after N"
[[ $(value 'moving') == 0 ]] || fail "particles still move when N paused ($(value 'moving'))"
tm send-keys -t "$T" q
for ((i = 0; i < 100; i++)); do [[ -s $WORK/status4 ]] && break; sleep 0.05; done
[[ $(cat "$WORK/status4" 2>/dev/null) == 0 ]] || fail "q did not exit 0 after N"
pass "N runs to the next avalanche, watches it at 5x and pauses at its end with nothing moving"

# Branches (issue 12): F forks lane B with the rain stopped; both slopes on screen with their own
# status lines, a ':' line runs in both lanes, X closes B with its folder complete.
{
  echo '#!/usr/bin/env bash'
  printf '%q ' "$BIN" sim1 --out "$WORK/out_branch" --seed 1
  echo
  echo "echo \$? > \"$WORK/status5\"; exec sleep 600"
} >"$WORK/branch.sh"
chmod +x "$WORK/branch.sh"
tm respawn-pane -k -t "$T" "env -u NO_COLOR LC_ALL=C.UTF-8 TERM=tmux-256color $WORK/branch.sh"
wait_for 'sim1.*RUNNING' 15
sleep 0.5
tm send-keys -t "$T" F
wait_for 'lane B: rain stopped at t = ' 10
wait_for 'A: as it was' 3
wait_for 'B: rain stopped at t = ' 3
screen | grep -Eq '└─ A .*I 1' || fail "lane A's status line does not show its rain"
screen | grep -Eq '└─ B .*I 0 \(dry\)' || fail "lane B's status line does not show the rain stopped"
[[ -f $WORK/out_branch.2/timeseries.csv ]] || fail "lane B writes no $WORK/out_branch.2"
tm send-keys -t "$T" ':'
tm send-keys -t "$T" -l "say('to both lanes')"
tm send-keys -t "$T" Enter
wait_for '\[B\] to both lanes' 3
grep -q 'to both lanes' "$WORK/out_branch/log.txt" || fail "lane A did not run the ':' line"
grep -q 'to both lanes' "$WORK/out_branch.2/log.txt" || fail "lane B did not run the ':' line"
tm send-keys -t "$T" X
wait_for 'lane B closed; its files are complete' 5
grep -q '"status": "interrupted"' "$WORK/out_branch.2/run.json" || fail "closing lane B did not finish its run.json"
wait_for '─ status ─' 3
# W saves a snapshot file that `rainslide run --resume` takes (issue 12 item 6).
tm send-keys -t "$T" Space
tm send-keys -t "$T" W
for ((i = 0; i < 100; i++)); do compgen -G "$WORK/out_branch/step*.snapshot" >/dev/null && break; sleep 0.05; done
snap=$(ls "$WORK"/out_branch/step*.snapshot 2>/dev/null | head -n 1)
grep -q "saved $snap" "$WORK/out_branch/log.txt" || fail "the log does not name the snapshot file"
[[ -n $snap ]] || fail "W wrote no DIR/stepN.snapshot"
"$BIN" run --resume "$snap" --until 40 --out "$WORK/resumed" -q >/dev/null 2>&1 </dev/null ||
  fail "rainslide run --resume $snap failed"
[[ -f $WORK/resumed/run.json ]] || fail "the resumed run wrote no run.json"
tm send-keys -t "$T" q
for ((i = 0; i < 100; i++)); do [[ -s $WORK/status5 ]] && break; sleep 0.05; done
[[ $(cat "$WORK/status5" 2>/dev/null) == 0 ]] || fail "q did not exit 0 after a branch"
pass "F forks lane B (rain stopped) with its own status and folder, ':' runs in both, X closes it; W saves a snapshot file that --resume takes"
echo "PASS: tui end-to-end"
