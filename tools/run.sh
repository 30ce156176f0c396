#!/usr/bin/env bash
# Installs what is missing, builds (Release) and launches rainslide; arguments go to the app.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target rainslide
exec ./build/release/src/app/rainslide "$@"
