#!/usr/bin/env bash
# The whole YADE cross-check, one command (docs/validation-yade.md):
#   1. step-by-step parity on the small scenes of validation/yade/parity/;
#   2. the round-off horizon of a sheared 30-disk assembly, against YADE
#      with Young's modulus one ulp higher;
#   3. sheared 2000-disk layers, µp 0.1 0.3 0.5 0.8, rotations fixed and
#      free, to 100 % strain (about 50 minutes on two cores);
#   4. µp 0.8 without rolling from four starting packings, in both codes
#      (run_ensemble.sh with its defaults; about 25 minutes more).
set -euo pipefail
cd "$(dirname "$0")/../.."
bash validation/yade/run_parity.sh head_on oblique sliding_rolling periodic cluster
o=out/validation/yade/horizon
mkdir -p "$o"
build/bin/gouge run validation/yade/parity/sheared_small.yaml --quiet -o "$o/ss.gouge.h5"
yade -n -x validation/yade/yade_scene.py "$o/ss.gouge.h5" "$o/ss.yade.h5" --steps 30000 --per-step > "$o/y1.log" 2>&1 &
yade -n -x validation/yade/yade_scene.py "$o/ss.gouge.h5" "$o/ss.yade_ulp.h5" --steps 30000 --per-step --perturb > "$o/y2.log" 2>&1
wait
echo "gouge vs YADE:"; /usr/bin/python3 validation/yade/compare_parity.py "$o/ss.gouge.h5" "$o/ss.yade.h5"
echo "YADE vs YADE with E one ulp higher:"
/usr/bin/python3 validation/yade/compare_parity.py "$o/ss.yade_ulp.h5" "$o/ss.yade.h5" --radii "$o/ss.gouge.h5"
MU="0.3 0.5 0.1 0.8" STRAIN=1.0 OUT=out/validation/yade/layers_full TAG=full bash validation/yade/run_layers.sh
bash validation/yade/run_ensemble.sh
