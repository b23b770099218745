#!/usr/bin/env bash
# CI subset of the YADE cross-check: small scenes and short stretches of a
# sheared 30-disk assembly (3000 and 2000 steps, before their round-off
# horizons near steps 5100 and 2800), step by step in gouge and YADE (Debian's yade): every position,
# velocity, spin, particle force and torque, and every contact's normal and
# shear force within 1e-9 relative at every step. The production paths are
# in it: local damping (cluster_damped), blocked rotations (cluster_blocked),
# the servo with both (sheared_production).
set -euo pipefail
src=$1 build=$2
command -v yade >/dev/null || { echo "yade is not installed (bash scripts/setup.sh installs it)"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$src"
for s in head_on oblique periodic cluster_damped cluster_blocked sheared_small sheared_production; do
  extra=()
  # Before each one's round-off horizon (docs/validation-yade.md): the
  # servo's force error amplifies the codes' summation-order differences.
  case $s in sheared_small) extra=(--set run.steps=3000) ;; sheared_production) extra=(--set run.steps=2000) ;; esac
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
        if isinstance(a["per_step"][k], h5py.Dataset):  # the contacts' group is left out
            d = a["per_step"][k][()]
            g[k] = d[: len(d) // 2]
PY
if /usr/bin/python3 validation/yade/compare_parity.py "$work/head_on.gouge.h5" "$work/short.yade.h5" > "$work/short.log" 2>&1; then
  echo "compare_parity accepted a YADE record of half the length"; exit 1
fi
grep -q "must cover the same steps" "$work/short.log"
# Every comparison ran on all three parts (a record without forces or
# contacts would compare the state alone).
for s in cluster_damped sheared_production; do
  /usr/bin/python3 -c "import json,sys; r=json.load(open('$work/$s.json')); sys.exit(0 if r['compared'] == ['contacts', 'forces', 'state'] and r['contacts']['max_count'] > 0 else 1)" \
    || { echo "$s: not every part was compared"; exit 1; }
done
# The translator refuses what it cannot reproduce, naming it: the viscous
# dashpot and the partial rolling of this scene.
"$build/bin/gouge" run scenes/shear_basic.yaml --quiet -o "$work/refused.h5" --set run.steps=0 \
  --set engines.cundall_strack.restitution=0.5 --set engines.newton.rolling=0.5 --set output.writers=[]
if yade -n -x validation/yade/yade_scene.py "$work/refused.h5" "$work/refused.yade.h5" > "$work/refused.log" 2>&1; then
  echo "yade_scene.py accepted a viscous dashpot and partial rolling"; exit 1
fi
grep -q "restitution" "$work/refused.log" && grep -q "rolling = 0.5" "$work/refused.log" \
  || { cat "$work/refused.log"; exit 1; }
echo "yade parity selftest ok"
