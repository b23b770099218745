#!/usr/bin/env bash
# An ensemble of starting packings, each sheared in gouge and in YADE: the
# check for a case where one packing cannot settle the comparison (µp 0.8
# without rolling, docs/validation-yade.md). Each packing is a consolidation
# (scenes/consolidate.yaml) with a different random_disks seed; seed 2026 is
# the packing of scenes/packings/layer_2000.txt, taken as it is.
#   SEEDS="2026 2027 2028 2029" MU=0.8 ROLL=0 bash validation/yade/run_ensemble.sh
#   SEEDS="2026 2027 2028 2029 2030" MU=0.3 ROLL="0 1" TOL=0.015 TAG=mu03 \
#     OUT=out/validation/yade/ensemble_mu03 bash validation/yade/run_ensemble.sh   (issue P5b)
# Per packing: ~1 min of consolidation, then gouge and YADE side by side on
# the two cores (~7 min at µp 0.8, dominated by YADE).
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${OUT:-out/validation/yade/ensemble}
mkdir -p "$out"
SEEDS=${SEEDS:-"2026 2027 2028 2029"}
MU=${MU:-0.8}
ROLL=${ROLL:-0}
STRAIN=${STRAIN:-1.0}
finished() {  # finished FILE: the run's output is closed with status "finished..."
  [ -s "$1" ] && /usr/bin/python3 -c "import h5py,sys; s=h5py.File(sys.argv[1],'r').attrs.get('status',b''); s=s.decode() if isinstance(s,bytes) else str(s); sys.exit(0 if s.startswith('finished') else 1)" "$1" 2>/dev/null
}
for seed in $SEEDS; do
  pack="$PWD/$out/pack$seed.packing.txt"
  if [ "$seed" = 2026 ]; then
    cp scenes/packings/layer_2000.txt "$pack"
  elif [ ! -s "$pack" ]; then
    build/bin/gouge run scenes/consolidate.yaml --quiet -o "$out/pack$seed.h5" \
      --set particles.random_disks.seed="$seed"
  fi
  for mu in $MU; do
    for roll in $ROLL; do
      name="seed${seed}_mu${mu}_roll${roll}"
      sets=(--set particles.text_file.file="$pack"
            --set engines.cundall_strack.friction="$mu" --set engines.newton.rolling="$roll"
            --set "engines.wall.program=[{velocity: 0.1 um/s, strain: $STRAIN}]")
      # Resumable: a case is skipped only when both runs finished (a run
      # killed half-way is run again).
      finished "$out/$name.yade.h5" && finished "$out/$name.gouge.h5" && continue
      bash validation/yade/run_case.sh "$out" "$name" "${sets[@]}"
    done
  done
done
/usr/bin/python3 validation/yade/compare_ensemble.py "$out" ${TAG:-} ${TOL:+--tol "$TOL"}
