#!/usr/bin/env bash
# Installs the Debian packages seat needs to build, test, fuzz and
# memory-check, and any named as arguments (scripts/install-node-deps.sh
# names Node's and Chromium's), skipping those already installed. Run as root
# (or with sudo).
set -euo pipefail
packages=(
  build-essential cmake pkg-config git binutils
  libeigen3-dev libceres-dev libcmocka-dev meson ninja-build valgrind
  libosd-dev libnanoflann-dev
  clang libfuzzer-14-dev libclang-rt-14-dev
  nlohmann-json3-dev libcli11-dev zlib1g-dev libassimp-dev libtinygltf-dev
  python3 clang-format-14
  # the wrappers (bindings/): C# on Mono with NUnit, Rust, Python with numpy and Dask
  mono-devel nunit-console libnunit-cil-dev libmono-system-json4.0-cil
  cargo rustc
  python3-numpy python3-pytest python3-distributed python3-venv python3-pip
  "$@"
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
