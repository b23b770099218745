#!/usr/bin/env bash
# Step-by-step parity with YADE on small deterministic scenes: each scene in
# validation/yade/parity/ runs in gouge (a snapshot every step, contacts
# included) and, built from gouge's export of the same scene, in YADE, and in
# YADE with every Young's modulus one ulp higher (--perturb: the round-off
# horizon two correct codes can hope to agree to), the two YADE runs side by
# side; then the per-step comparisons and validation/yade/parity_table.md.
#   bash validation/yade/run_parity.sh [SCENE ...]     # default: every scene
#   STEPS=3000 bash validation/yade/run_parity.sh ...  # a shorter stretch
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${OUT:-out/validation/yade/parity}
mkdir -p "$out"
scenes=${*:-$(ls validation/yade/parity/*.yaml | xargs -n1 basename | sed 's/\.yaml$//' | grep -v '^base$')}
for s in $scenes; do
  extra=()
  [ -n "${STEPS:-}" ] && extra=(--set run.steps="$STEPS")
  build/bin/gouge run "validation/yade/parity/$s.yaml" --quiet -o "$out/$s.gouge.h5" "${extra[@]}"
  steps=$(/usr/bin/python3 -c "import h5py; print(int(h5py.File('$out/$s.gouge.h5')['series/step'][-1]))")
  yade -n -x validation/yade/yade_scene.py "$out/$s.gouge.h5" "$out/$s.yade.h5" --steps "$steps" --per-step \
    > "$out/$s.yade.log" 2>&1 &
  y1=$!
  yade -n -x validation/yade/yade_scene.py "$out/$s.gouge.h5" "$out/$s.yade_ulp.h5" --steps "$steps" --per-step --perturb \
    > "$out/$s.yade_ulp.log" 2>&1 &
  y2=$!
  wait $y1 || { cat "$out/$s.yade.log"; exit 1; }
  wait $y2 || { cat "$out/$s.yade_ulp.log"; exit 1; }
  /usr/bin/python3 validation/yade/compare_parity.py "$out/$s.gouge.h5" "$out/$s.yade.h5" > "$out/$s.parity.json"
  /usr/bin/python3 validation/yade/compare_parity.py "$out/$s.yade_ulp.h5" "$out/$s.yade.h5" --radii "$out/$s.gouge.h5" \
    > "$out/$s.self.json"
  echo "$s: $(cat "$out/$s.parity.json")"
done
/usr/bin/python3 validation/yade/parity_table.py "$out"
