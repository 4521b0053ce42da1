#!/usr/bin/env bash
# Fetches the LAMMPS headers that liblammps-dev does not ship (a history pair style needs
# fix_neigh_history.h, neigh_request.h, fmt/ ...) from Debian's source package of exactly
# the installed liblammps-dev version, into a private folder. The system's apt state is left
# untouched: sources, lists and caches all live under OUT. The headers are GPL-2 LAMMPS code;
# they are used at build time only and never copied into this repository.
#   usage: fetch_lammps_headers.sh OUT
# On success OUT/include holds the headers and OUT/include/.stamp the Debian version.
set -euo pipefail
out=${1:?usage: fetch_lammps_headers.sh OUT}
mkdir -p "$out"
out=$(cd "$out" && pwd)
version=$(dpkg-query -W -f='${Version}' liblammps-dev 2> /dev/null || true)
[ -n "$version" ] || { echo "fetch_lammps_headers: liblammps-dev is not installed" >&2; exit 1; }
# The binary package may carry a binNMU suffix (+b2) the source package does not.
src_version=${version%+b[0-9]*}
stamp="$out/include/.stamp"
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$src_version" ]; then
  exit 0
fi

apt_dir="$out/apt"
mkdir -p "$apt_dir/sources.list.d" "$apt_dir/lists/partial" "$apt_dir/cache/archives/partial"
system_sources=/etc/apt/sources.list.d/debian.sources
[ -f "$system_sources" ] || { echo "fetch_lammps_headers: $system_sources not found" >&2; exit 1; }
sed 's/^Types:.*/Types: deb-src/' "$system_sources" > "$apt_dir/sources.list.d/debian.sources"
apt_opts=(-o "Dir::Etc::SourceList=/dev/null"
          -o "Dir::Etc::SourceParts=$apt_dir/sources.list.d"
          -o "Dir::State::Lists=$apt_dir/lists"
          -o "Dir::Cache=$apt_dir/cache"
          -o "Debug::NoLocking=1"
          -o "APT::Sandbox::User=root")
apt-get "${apt_opts[@]}" update -qq
mkdir -p "$out/src"
(cd "$out/src" && apt-get "${apt_opts[@]}" source --download-only -qq "lammps=$src_version")

orig=$(ls "$out"/src/lammps_*.orig.tar.* 2> /dev/null | head -n 1)
[ -n "$orig" ] ||
  { echo "fetch_lammps_headers: no orig tarball for lammps $src_version" >&2; exit 1; }
rm -rf "$out/include" "$out/tree"
mkdir -p "$out/tree" "$out/include"
# Only src/*.h and src/fmt/ are needed.
tar -xf "$orig" -C "$out/tree" --strip-components=1 --wildcards --no-anchored \
  'src/*.h' 2> /dev/null || true
[ -d "$out/tree/src" ] || { echo "fetch_lammps_headers: no src/ in $orig" >&2; exit 1; }
find "$out/tree/src" -maxdepth 1 -name '*.h' -exec cp {} "$out/include/" \;
[ -d "$out/tree/src/fmt" ] && cp -r "$out/tree/src/fmt" "$out/include/"

# The fetched headers must be those the installed library was built from: every header
# both ship must be identical.
mismatch=0
for h in /usr/include/lammps/*.h; do
  f="$out/include/$(basename "$h")"
  if [ -f "$f" ] && ! cmp -s "$h" "$f"; then
    echo "fetch_lammps_headers: $(basename "$h") differs from the installed one" >&2
    mismatch=1
  fi
done
if [ "$mismatch" -ne 0 ]; then
  echo "fetch_lammps_headers: source $src_version does not match liblammps-dev $version" >&2
  exit 1
fi
for h in fix_neigh_history.h neigh_request.h; do
  [ -f "$out/include/$h" ] || { echo "fetch_lammps_headers: $h missing" >&2; exit 1; }
done
echo "$src_version" > "$stamp"
