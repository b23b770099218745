#!/usr/bin/env bash
# The realization control of an ensemble (run_ensemble.sh): each case run in
# gouge again with the particle rows left unsorted (verlet_collider
# sort_every 0), which changes only the order in which forces are summed —
# another realization of the same scene from the same packing, as YADE's
# run is. Its difference from the first gouge run is what two correct runs
# of one scene differ by; compare_ensemble.py sets the codes' difference
# beside it.
#   SEEDS="2026 2027 2028 2029 2030" MU=0.3 ROLL="0 1" OUT=out/validation/yade/ensemble_mu03 \
#     bash validation/yade/run_realizations.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${OUT:-out/validation/yade/ensemble_mu03}
SEEDS=${SEEDS:-"2026 2027 2028 2029 2030"}
MU=${MU:-0.3}
ROLL=${ROLL:-"0 1"}
STRAIN=${STRAIN:-1.0}
for seed in $SEEDS; do
  for roll in $ROLL; do
    name="seed${seed}_mu${MU}_roll${roll}"
    [ -s "$out/pack$seed.packing.txt" ] || { echo "no packing for seed $seed in $out (run run_ensemble.sh first)"; exit 1; }
    if /usr/bin/python3 -c "import h5py,sys; s=h5py.File(sys.argv[1],'r').attrs.get('status',b''); s=s.decode() if isinstance(s,bytes) else s; sys.exit(0 if s.startswith('finished') else 1)" "$out/$name.gouge_unsorted.h5" 2>/dev/null; then
      continue
    fi
    build/bin/gouge run validation/yade/layers/layer.yaml --quiet -o "$out/$name.gouge_unsorted.h5" \
      --set particles.text_file.file="$PWD/$out/pack$seed.packing.txt" \
      --set engines.cundall_strack.friction="$MU" --set engines.newton.rolling="$roll" \
      --set "engines.wall.program=[{velocity: 0.1 um/s, strain: $STRAIN}]" \
      --set engines.verlet_collider.sort_every=0
  done
done
