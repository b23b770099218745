#!/usr/bin/env bash
# The Morgan (2002) reproduction (issue P4). Run from anywhere.
#
#   bash validation/morgan2002/run.sh           # the full set (resumable sweeps; see docs/reproduction.md)
#   bash validation/morgan2002/run.sh --quick   # a 450-disk layer, a few cases, ~1 min; checked in CI
#
# Done so far: Figure 1. The other figures' sweeps are not written yet.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
gouge=${GOUGE:-$root/build/bin/gouge}
quick=0
[ "${1:-}" = "--quick" ] && quick=1
cd "$root"
if [ $quick = 0 ]; then
  "$gouge" sweep validation/morgan2002/fig1.yaml -j "${JOBS:-2}"
  /usr/bin/python3 validation/morgan2002/analyze_fig1.py
  exit 0
fi
# Quick: one packing of 450 disks (2 mm period, the same 9 mm gap),
# consolidated here, then mu_p 0.1, 0.3, 0.8 x rolling free / none to 30 %.
out=${QUICK_OUT:-$root/out/morgan2002_quick}
mkdir -p "$out"
if [ ! -s "$out/packing.txt" ]; then
  "$gouge" run scenes/morgan2002/consolidate.yaml -q -o "$out/consolidate.h5" \
    --set domain.period_x=2mm --set particles.0.count=450
  cp "$out/consolidate.packing.txt" "$out/packing.txt"
fi
cat > "$out/fig1_quick.yaml" <<YAML
sweep: 1
scene: $root/scenes/morgan2002/base.yaml
output_dir: $out/fig1
threads: 1
set: [output.snapshot_every=0, output.every=500, domain.period_x=2mm, particles.0.file=$out/packing.txt,
      "engines.wall.program=[{velocity: 0.1 um/s, strain: 0.3}]"]
grid:
  engines.cundall_strack.friction: [0.1, 0.3, 0.8]
  engines.newton.rolling: [1, 0]
YAML
"$gouge" sweep "$out/fig1_quick.yaml" -j "${JOBS:-2}"
/usr/bin/python3 validation/morgan2002/analyze_fig1.py "$out/fig1" --summary "$out/summary.json" --quick --window 0.1:0.3
/usr/bin/python3 validation/morgan2002/check_quick.py "$out/summary.json"
