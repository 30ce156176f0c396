#!/usr/bin/env bash
# Installs what is missing, builds and runs the whole test suite.
#   bash tools/test.sh             Release build, every test (unit, Lua, UI in tmux, reproduction)
#   bash tools/test.sh --sanitize  the same under AddressSanitizer + UndefinedBehaviorSanitizer
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
preset=release
[ "${1:-}" = "--sanitize" ] && preset=sanitize
cmake --workflow --preset "$preset"
