#!/usr/bin/env bash
# docs/performance.md, "Snapshots and rewind": a copy of the engine does not grow with the
# trigger log past the chunk being filled (engine/trigger_log.hpp), and the log's copy holds
# what the vector of its records holds. Bytes, not times: times go to the figures only.
# Usage: bench_snapshot.sh BENCH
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
echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
