#!/usr/bin/env bash
# Runs the main example end to end: installs what is missing, builds, runs.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
jobs=$(nproc 2> /dev/null || echo 2)
build=${RPTDEM_BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo > /dev/null
cmake --build "$build" -j "$jobs" --target rptdem_embed
"$build/examples/embed/rptdem_embed"
