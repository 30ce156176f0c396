#!/usr/bin/env bash
# clang-tidy's default checks over every source file; fails on any warning.
#   bash tools/lint.sh   (after a Release configure: it reads build/release/compile_commands.json)
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v clang-tidy >/dev/null; then
  sudo=""; [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq clang-tidy >/dev/null
fi
[ -f build/release/compile_commands.json ] || cmake --preset release >/dev/null
report=$(ls src/*/*.cpp | xargs -P 2 -n 4 clang-tidy -p build/release --quiet 2>/dev/null |
         grep -E "(warning|error):" || true)
if [ -n "$report" ]; then
  echo "$report"
  echo "clang-tidy: $(grep -c . <<<"$report") findings"
  exit 1
fi
echo "clang-tidy: clean ($(ls src/*/*.cpp | wc -l) files)"
