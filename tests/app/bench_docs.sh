#!/usr/bin/env bash
# The bench cases docs/performance.md quotes, and what its text says of them (counts and bytes,
# not times: times go to the figures only).
# 1. "Snapshots and rewind": a copy of the engine does not grow with the trigger log past the
#    chunk being filled (engine/trigger_log.hpp); bench log prints both copies.
# 2. "Sim 1 on 500 x 500": bench band is a small avalanche that never stops, on the sparse path.
# Usage: bench_docs.sh BENCH
set -u
bench=$1
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
. "$here/expect.sh"
chunk=$((8192 * 48))  # TriggerLog::kChunk records of 48 bytes
# bench snapshot N TRIGGERS: "snapshot N triggers snapshot_bytes copy_ms"
few=$("$bench" snapshot 2500 20000 1) || fail "bench snapshot 2500 20000 exited $?"
many=$("$bench" snapshot 2500 400000 1) || fail "bench snapshot 2500 400000 exited $?"
read -r _ _ few_triggers few_bytes _ <<<"$few"
read -r _ _ many_triggers many_bytes _ <<<"$many"
check "the second run logged 20 times the triggers ($few_triggers, $many_triggers)" -- \
  test "$many_triggers" -ge $((20 * few_triggers - 2500))
# 380 000 more records (18 MB as a vector) add at most a chunk and a pointer per chunk.
grown=$((many_bytes - few_bytes))
check "a copy grew by $grown bytes, at most one chunk ($chunk) and the pointers" -- \
  test "$grown" -le $((chunk + 16 * (many_triggers / 8192)))
# bench log N COPIES: "log N copies vector_copy_ms log_copy_ms"
log=$("$bench" log 100000 3) || fail "bench log 100000 3 exited $?"
check "bench log prints both copies' times ($log)" -- \
  awk '{ exit !($1 == "log" && $2 == 100000 && $4 > 0 && $5 >= 0) }' <<<"$log"
# bench band N STEPS: "band N steps seconds rate substeps bytes threads"; 2 000 movers of
# 250 000, fewer than 1/8: motion in every step, on the movers' neighbourhood path.
band=$("$bench" band 250000 50 1) || fail "bench band 250000 50 exited $?"
check "bench band moves in every one of its 50 steps ($band)" -- \
  awk '{ exit !($1 == "band" && $3 == 50 && $6 >= 50) }' <<<"$band"
echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
