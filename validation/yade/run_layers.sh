#!/usr/bin/env bash
# Sheared layers in gouge and YADE from one identical starting packing
# (validation/yade/layers/layer.yaml), for the µp values and rolling cases
# given (default: µp 0.3, rotations fixed and free, 30 % strain), each case's
# gouge and YADE runs side by side on the two cores; then the comparison.
#   MU="0.3 0.5 0.1 0.8" STRAIN=1.0 OUT=out/validation/yade/layers_full TAG=full bash validation/yade/run_layers.sh
#   (the full study: about 6 min per case on the two cores)
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${OUT:-out/validation/yade/layers}
mkdir -p "$out"
MU=${MU:-0.3}
ROLL=${ROLL:-"0 1"}
STRAIN=${STRAIN:-0.3}
for mu in $MU; do
  for roll in $ROLL; do
    name="mu${mu}_roll${roll}"
    sets=(--set engines.cundall_strack.friction="$mu" --set engines.newton.rolling="$roll"
          --set "engines.wall.program=[{velocity: 0.1 um/s, strain: $STRAIN}]")
    bash validation/yade/run_case.sh "$out" "$name" "${sets[@]}"
  done
done
/usr/bin/python3 validation/yade/compare_layers.py "$out" ${TAG:-}
