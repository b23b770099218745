#!/usr/bin/env bash
# Whole-output self-test: the 2000-disk layer of scenes/shear_basic.yaml
# sheared to 25 % strain with rotations fixed or free; the mean friction over
# 10-25 % strain must fall in issue P2's band and the energy balance close.
set -euo pipefail
src=$1 gouge=$2 rolling=$3 lo=$4 hi=$5
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$gouge" run "$src/scenes/shear_basic.yaml" --quiet -o "$work/layer.h5" \
  --set output.writers=[] --set "engines.wall.program=[{velocity: 0.1 um/s, strain: 0.25}]" \
  --set engines.newton.rolling="$rolling"
/usr/bin/python3 "$src/validation/shear_basic/check_bands.py" "$work/layer.h5" --lo "$lo" --hi "$hi" --from 0.1
