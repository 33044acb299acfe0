#!/usr/bin/env bash
# Installs the Debian packages seat needs to build, test, fuzz and
# memory-check, skipping those already installed. Run as root (or with sudo).
set -euo pipefail
packages=(
  build-essential cmake pkg-config git binutils
  libeigen3-dev libceres-dev libcmocka-dev meson ninja-build valgrind
  libosd-dev libnanoflann-dev
  clang libfuzzer-14-dev libclang-rt-14-dev
  nlohmann-json3-dev libcli11-dev zlib1g-dev libassimp-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
