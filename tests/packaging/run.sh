#!/usr/bin/env bash
# Packaging test: install rptdem to a scratch prefix, build a consumer with find_package,
# check the version file refuses an incompatible version, and build the consumer again
# with add_subdirectory. Usage: run.sh SOURCE_DIR BINARY_DIR
set -euo pipefail
src=$1
work=$2/packaging
rm -rf "$work"
mkdir -p "$work"
quiet() { "$@" > "$work/last.log" 2>&1 || { cat "$work/last.log"; return 1; }; }

quiet cmake -S "$src" -B "$work/lib" -DRPTDEM_BUILD_TESTS=OFF -DRPTDEM_BUILD_EXAMPLES=OFF \
  -DRPTDEM_BUILD_BENCHMARKS=OFF
quiet cmake --install "$work/lib" --prefix "$work/prefix"
test -f "$work/prefix/include/rptdem/rptdem.hpp"
test -f "$work/prefix/share/cmake/rptdem/rptdemConfigVersion.cmake"

quiet cmake -S "$src/tests/packaging/consumer" -B "$work/find" -DCMAKE_PREFIX_PATH="$work/prefix"
quiet cmake --build "$work/find"
"$work/find/consumer"

if cmake -S "$src/tests/packaging/consumer" -B "$work/too_new" -DCMAKE_PREFIX_PATH="$work/prefix" \
     -DRPTDEM_REQUIRED_VERSION=9.0 > "$work/too_new.log" 2>&1; then
  echo "find_package(rptdem 9.0) should have failed"; exit 1
fi

quiet cmake -S "$src/tests/packaging/consumer" -B "$work/subdir" -DRPTDEM_CONSUMER_MODE=subdirectory \
  -DRPTDEM_SOURCE_DIR="$src"
quiet cmake --build "$work/subdir"
"$work/subdir/consumer"
echo "packaging: OK"
