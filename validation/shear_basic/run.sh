#!/usr/bin/env bash
# The shear_basic study: both rolling cases to 100 % strain (about a minute
# each on one core), then the analysis (report.md, friction.png, particles.png).
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${OUT:-out/validation/shear_basic}
mkdir -p "$out"
build/bin/gouge run scenes/shear_basic.yaml --quiet -o "$out/noroll.h5" --set output.writers=[] &
build/bin/gouge run scenes/shear_basic.yaml --quiet -o "$out/roll.h5" --set output.writers=[] --set engines.newton.rolling=1 &
wait
/usr/bin/python3 validation/shear_basic/analyze.py "$out/noroll.h5" "$out/roll.h5"
