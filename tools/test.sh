#!/usr/bin/env bash
# Installs what is missing, builds and runs the whole test suite.
#   bash tools/test.sh             Release build, every test (unit, Lua, UI in tmux, reproduction)
#   bash tools/test.sh --sanitize  the same under AddressSanitizer + UndefinedBehaviorSanitizer
#   bash tools/test.sh --sse2      the engine tests on a build without the AVX2 code paths
set -euo pipefail
cd "$(dirname "$0")/.."
case "${1:-}" in
  "") preset=release ;;
  --sanitize) preset=sanitize ;;
  --sse2) preset=sse2 ;;
  *) echo "usage: bash tools/test.sh [--sanitize | --sse2]" >&2; exit 2 ;;
esac
bash tools/install-deps.sh
cmake --workflow --preset "$preset"
