#!/usr/bin/env bash
# Builds the libFuzzer targets (preset "fuzz": clang, ASan + UBSan) and runs each for SECONDS
# from its seed corpus (fuzz/corpus/<target>/, read only; what the run adds goes to
# build/fuzz/corpus/<target>/). Prints each target's execs and findings; exits 1 when one
# crashed, leaked, hung (25 s on one input) or ran out of memory, the input kept in
# build/fuzz/findings/<target>/ (add it to fuzz/corpus/<target>/ with the fix).
#   bash tools/fuzz.sh [SECONDS] [TARGET...]   (default 60 seconds, every target)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(xyz run_folder scenario)
case "$seconds" in ''|*[!0-9]*) echo "usage: bash tools/fuzz.sh [SECONDS] [TARGET...]" >&2; exit 2 ;; esac

# Only the fuzz path needs clang's libFuzzer runtime (Debian: clang-14, libclang-rt-14-dev).
missing=()
for p in clang-14 libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "rainslide: installing ${missing[*]}" >&2
  sudo=""; [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
bash tools/install-deps.sh

start=$(date +%s)
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz >/dev/null
echo "fuzz: built in $(( $(date +%s) - start )) s"

# Seeds kept where they live, not copied: the shipped scenarios, and every ```lua block of the
# docs (extracted afresh, so the seeds follow the docs).
seeds=build/fuzz/seeds/scenario
rm -rf "$seeds"
mkdir -p "$seeds"
for doc in docs/lua-api.md docs/classroom.md; do
  awk -v out="$seeds/$(basename "$doc" .md)" '
    /^ *```lua$/ { n++; inside = 1; next }
    /^ *```$/ { inside = 0; next }
    inside { print > (out "-" n ".lua") }' "$doc"
done
extra() { [ "$1" = scenario ] && echo "scenarios $seeds"; }

failed=0
for t in "${targets[@]}"; do
  work=build/fuzz/corpus/$t findings=build/fuzz/findings/$t log=build/fuzz/fuzz-$t.log
  rm -rf "$findings"
  mkdir -p "$work" "$findings"
  status=0
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "build/fuzz/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=25 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$findings/" "$work" "fuzz/corpus/$t" $(extra "$t") >"$log" 2>&1 ||
    status=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  # shellcheck disable=SC2046
  corpus=$(find "$work" "fuzz/corpus/$t" $(extra "$t") -type f | wc -l)
  found=$(find "$findings" -type f | wc -l)
  echo "fuzz: $t: ${execs:-?} execs in $seconds s (${rate:-?}/s), corpus $corpus inputs," \
       "status $status, findings in $findings: $found"
  if [ "$status" -ne 0 ]; then
    failed=1
    grep -E "ERROR|SUMMARY|runtime error|Test unit written|timeout" "$log" | head -20 >&2 || true
  fi
done
exit "$failed"
