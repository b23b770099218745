#!/usr/bin/env bash
# Step-by-step parity with YADE on small deterministic scenes: each scene in
# validation/yade/parity/ runs in gouge (a snapshot every step) and, built from
# gouge's export of the same scene, in YADE; then the per-step comparison.
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${OUT:-out/validation/yade/parity}
mkdir -p "$out"
scenes=${*:-head_on oblique sliding_rolling periodic cluster}
for s in $scenes; do
  build/bin/gouge run "validation/yade/parity/$s.yaml" --quiet -o "$out/$s.gouge.h5"
  steps=$(/usr/bin/python3 -c "import h5py; print(int(h5py.File('$out/$s.gouge.h5')['series/step'][-1]))")
  yade -n -x validation/yade/yade_scene.py "$out/$s.gouge.h5" "$out/$s.yade.h5" --steps "$steps" --per-step \
    > "$out/$s.yade.log" 2>&1 || { cat "$out/$s.yade.log"; exit 1; }
  /usr/bin/python3 validation/yade/compare_parity.py "$out/$s.gouge.h5" "$out/$s.yade.h5" | tee "$out/$s.parity.json"
done
