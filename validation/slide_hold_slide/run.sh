#!/usr/bin/env bash
# Slide-hold-slide study: holds of 10, 100, 1000 and 10000 s, with contact
# healing (b = 0.01) and without (b = 0, the control), each at three points
# of the shear history (20, 25 and 30 % strain: an ensemble, because a
# 2000-disk layer stick-slips and one hold says little), all from the same
# packing; for one b and one hold strain every hold time shares a
# bit-identical history up to the hold. Two runs at a time (~4 min in all),
# then the analysis (report.md, figures).
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${OUT:-out/validation/slide_hold_slide}
mkdir -p "$out"
runs=()
for b in 0.01 0; do
  for at in 0.20 0.25 0.30; do
    for hold in 10 100 1000 10000; do
      runs+=("$b $at $hold")
    done
  done
done
run_one() {
  local b=$1 at=$2 hold=$3
  build/bin/gouge run scenes/slide_hold_slide.yaml --quiet -o "$out/b${b}_at${at}_hold${hold}.h5" \
    --set output.writers=[] --set engines.contact_healing.b="$b" \
    --set engines.wall.program.0.strain="$at" --set "engines.wall.program.1.duration=${hold} s"
}
for ((i = 0; i < ${#runs[@]}; i += 2)); do
  run_one ${runs[i]} &
  [ $((i + 1)) -lt ${#runs[@]} ] && run_one ${runs[i + 1]} &
  wait
done
/usr/bin/python3 validation/slide_hold_slide/analyze.py "$out"
