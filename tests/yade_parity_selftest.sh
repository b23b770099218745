#!/usr/bin/env bash
# CI subset of the YADE cross-check: three small scenes and a short stretch
# of a sheared 30-disk assembly (3000 steps, before its round-off horizon near
# step 5000), step by step in gouge and YADE (Debian's yade): every position,
# velocity and spin within 1e-9 relative at every step.
set -euo pipefail
src=$1 build=$2
command -v yade >/dev/null || { echo "yade is not installed (bash scripts/setup.sh installs it)"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$src"
for s in head_on oblique periodic sheared_small; do
  extra=()
  [ "$s" = sheared_small ] && extra=(--set run.steps=3000)
  "$build/bin/gouge" run "validation/yade/parity/$s.yaml" --quiet -o "$work/$s.gouge.h5" "${extra[@]}"
  steps=$(/usr/bin/python3 -c "import h5py; print(int(h5py.File('$work/$s.gouge.h5')['series/step'][-1]))")
  yade -n -x validation/yade/yade_scene.py "$work/$s.gouge.h5" "$work/$s.yade.h5" --steps "$steps" --per-step > "$work/$s.log" 2>&1 \
    || { cat "$work/$s.log"; exit 1; }
  /usr/bin/python3 validation/yade/compare_parity.py "$work/$s.gouge.h5" "$work/$s.yade.h5" | tee "$work/$s.json"
  /usr/bin/python3 -c "import json,sys; r=json.load(open('$work/$s.json')); sys.exit(0 if r['horizon'] is None else 1)"
done
# A YADE record that stopped early must not pass on its shorter length.
/usr/bin/python3 - "$work/head_on.yade.h5" "$work/short.yade.h5" <<'PY'
import sys, h5py
with h5py.File(sys.argv[1], "r") as a, h5py.File(sys.argv[2], "w") as b:
    for k, v in a.attrs.items():
        b.attrs[k] = v
    g = b.create_group("per_step")
    for k in a["per_step"]:
        d = a["per_step"][k][()]
        g[k] = d[: len(d) // 2]
PY
if /usr/bin/python3 validation/yade/compare_parity.py "$work/head_on.gouge.h5" "$work/short.yade.h5" > "$work/short.log" 2>&1; then
  echo "compare_parity accepted a YADE record of half the length"; exit 1
fi
grep -q "must cover the same steps" "$work/short.log"
# The translator refuses what it cannot reproduce, naming it: the servo and
# the viscous dashpot of this scene.
"$build/bin/gouge" run scenes/shear_basic.yaml --quiet -o "$work/servo.h5" --set run.steps=0 \
  --set engines.cundall_strack.restitution=0.5 --set output.writers=[]
if yade -n -x validation/yade/yade_scene.py "$work/servo.h5" "$work/servo.yade.h5" > "$work/servo.log" 2>&1; then
  echo "yade_scene.py accepted a servo-controlled wall"; exit 1
fi
grep -q "normal_control = servo" "$work/servo.log" && grep -q "restitution" "$work/servo.log" \
  || { cat "$work/servo.log"; exit 1; }
echo "yade parity selftest ok"
