#!/usr/bin/env bash
# Installs the Debian packages rptdem's build, tests and examples need, only those missing.
# Idempotent; safe without a TTY (CI). Extra package names may be passed as arguments.
set -euo pipefail
packages=(cmake g++ make libeigen3-dev libboost-dev doctest-dev libbenchmark-dev
          libtomlplusplus-dev libcli11-dev nlohmann-json3-dev gnuplot-nox "$@")
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install_deps: installing ${missing[*]}" >&2
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo > /dev/null || { echo "install_deps: need root or sudo to install ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo -n)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" > /dev/null
