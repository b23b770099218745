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
  time    # GNU time: the benchmark measures every code's peak memory with it (validation/bench/)
  python3-vtk9 xvfb   # read and render the ParaView output in its test (tests/vtk_check.py, vtk_render.py)
  python3-sphinx python3-myst-parser   # the HTML reference (scripts/build_docs.sh)
  yade    # the cross-check code (validation/yade/, and its CI subset)
  lammps openmpi-bin   # the benchmark's second reference code (validation/bench/)
)
source scripts/apt_install.sh
apt_install "${packages[@]}"

build=${GOUGE_BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)"
echo "setup: gouge built in $build/ (runner: $build/bin/gouge, plugins: $build/lib/gouge/plugins)"
