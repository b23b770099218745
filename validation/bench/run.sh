#!/usr/bin/env bash
# The benchmark, one command (docs/performance.md):
#   bash validation/bench/run.sh                      # 1e3..1e6 disks, gouge, YADE, LAMMPS, 1 and 2 threads
#   bash validation/bench/run.sh --sizes 1e3,1e4 --rounds 5
# Run it on a quiet machine: nothing else running while it times.
# First makes out/bench/source.h5, the 2000-disk layer sheared to 15 % strain
# (its steady state), which every benchmark layer is cut from; then
# bench.py (its options pass through). Needs yade and lammps (apt-get).
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${GOUGE_BUILD_DIR:-build}
command -v lmp >/dev/null || { echo "run.sh: LAMMPS missing: apt-get install lammps" >&2; exit 2; }
command -v yade >/dev/null || { echo "run.sh: YADE missing: apt-get install yade" >&2; exit 2; }
mkdir -p out/bench
if [ ! -s out/bench/source.h5 ]; then
  "$build/bin/gouge" run validation/yade/layers/layer.yaml --quiet -o out/bench/source.h5 \
    --set engines.newton.rolling=1 --set "engines.wall.program=[{velocity: 0.1 um/s, strain: 0.15}]"
fi
/usr/bin/python3 validation/bench/bench.py "$@"
