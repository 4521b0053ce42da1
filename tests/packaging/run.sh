#!/usr/bin/env bash
# Packaging test: install rptdem to a scratch prefix, build a consumer with find_package,
# check the version file refuses an incompatible version, and build the consumer again
# with add_subdirectory. With EXAMPLES=ON (BINARY_DIR builds the example programs), install
# BINARY_DIR's default component (the library, no programs) and its `examples` component,
# and run the installed rptdem_ucmct from an empty folder.
# Usage: run.sh SOURCE_DIR BINARY_DIR [EXAMPLES]
set -euo pipefail
src=$1
bin=$2
examples=${3:-OFF}
work=$bin/packaging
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

if [ "$examples" = ON ]; then
  programs=(rptdem_ucmct rptdem_engine_run rptdem_creep_signature rptdem_history_mean)
  quiet cmake --install "$bin" --prefix "$work/default" ||
    { echo "build the library's tree first: cmake --build $bin"; exit 1; }
  test -f "$work/default/include/rptdem/rptdem.hpp"
  test ! -e "$work/default/bin" || { echo "the default install holds programs"; exit 1; }
  quiet cmake --install "$bin" --component examples --prefix "$work/examples" ||
    { echo "build the programs first: cmake --build $bin --target ${programs[*]}"; exit 1; }
  for p in "${programs[@]}"; do test -x "$work/examples/bin/$p"; done
  test -f "$work/examples/share/rptdem/ucmct/ucmct.toml"
  test ! -e "$work/examples/include" || { echo "the examples component holds the library"; exit 1; }
  # From an empty folder, without --config: the program knows its presets.
  mkdir "$work/empty"
  cd "$work/empty"
  "$work/examples/bin/rptdem_ucmct" --list-presets > "$work/presets.txt"
  grep -q '^default  ' "$work/presets.txt" && grep -q '^quick  ' "$work/presets.txt" ||
    { echo "rptdem_ucmct --list-presets:"; cat "$work/presets.txt"; exit 1; }
  "$work/examples/bin/rptdem_ucmct" --help > "$work/help.txt"
  grep -q -- '--list-presets' "$work/help.txt" && grep -q 'built-in ucmct.toml' "$work/help.txt" ||
    { echo "rptdem_ucmct --help:"; cat "$work/help.txt"; exit 1; }
  test -z "$(ls -A)" || { echo "--list-presets or --help wrote into the folder"; exit 1; }
fi
echo "packaging: OK"
