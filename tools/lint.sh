#!/usr/bin/env bash
# clang-tidy's default checks over every source file; fails on any warning.
#   bash tools/lint.sh   (configures build/lint, a compile database without precompiled headers)
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v clang-tidy >/dev/null; then
  sudo=""; [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq clang-tidy >/dev/null
fi
# The Release flags without precompiled headers (clang cannot read GCC's): configured only,
# nothing is built there.
cmake --preset release -B build/lint -DRAINSLIDE_PCH=OFF >/dev/null
report=$(ls src/*/*.cpp | xargs -P 2 -n 4 clang-tidy -p build/lint --quiet 2>/dev/null |
         grep -E "(warning|error):" || true)
if [ -n "$report" ]; then
  echo "$report"
  echo "clang-tidy: $(grep -c . <<<"$report") findings"
  exit 1
fi
echo "clang-tidy: clean ($(ls src/*/*.cpp | wc -l) files)"
