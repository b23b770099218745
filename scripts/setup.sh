#!/usr/bin/env bash
# Installs gouge's dependencies from Debian's archive and builds gouge in
# ./build (Release). Safe to run again: it installs only what is missing and
# rebuilds only what changed.
#
#   bash scripts/setup.sh            # install + build
#   GOUGE_BUILD_DIR=b bash scripts/setup.sh
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev libboost-dev libhdf5-dev hdf5-tools libyaml-cpp-dev
  googletest libgtest-dev libbenchmark-dev
  python3-h5py python3-numpy python3-matplotlib
  yade    # the cross-check code (validation/yade/, and its CI subset)
  lammps openmpi-bin   # the benchmark's second reference code (validation/bench/)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

build=${GOUGE_BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)"
echo "setup: gouge built in $build/ (runner: $build/bin/gouge, plugins: $build/lib/gouge/plugins)"
