#!/usr/bin/env bash
# The Morgan (2002) reproduction (issue P4). Run from anywhere.
#
#   bash validation/morgan2002/run.sh           # the full set (resumable sweeps; see docs/reproduction.md)
#   bash validation/morgan2002/run.sh --quick   # a 450-disk layer, a few cases, ~1 min; checked in CI
#
# The full set, in order (each sweep skips finished cases and resumes
# interrupted ones, so the script can be run again after any interruption):
#   fig1.yaml                    Figure 1
#   fig3_slide.yaml              slides to 138 % (Figures 2-4; the branch points of 5-7)
#   fig3_continue.yaml           their continuations to 150 % (158 % at 0.1 um/s)
#   fig5_holds.yaml              slide-hold-slide (Figures 5-6), ramps of 300 t_c
#   fig5_holds_static.yaml       the same with ramps of 1000 t_c (static on every packing)
#   fig7_down.yaml, fig7_up.yaml velocity steps (Figure 7)
#   fig5_holds_slow.yaml         holds at I ~ 1e-5 from the fixed-density steps down
#   variant_reset_never_*.yaml   the healing age from contact formation (three packings)
#   variant_static_dynamic_*.yaml static/dynamic friction, the paper's option 1 (three packings)
#   more_packings_*.yaml          packings 4-9 for the hold test of reset: never (b 0.03, 0.01) and the control
# then the analyses, which write summary.json, the tables and the PNGs.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
gouge=${GOUGE:-$root/build/bin/gouge}
quick=0
[ "${1:-}" = "--quick" ] && quick=1
cd "$root"
if [ $quick = 0 ]; then
  for s in 4 5 6 7 8 9; do  # packings 4-9, for the hold test of reset: never
    [ -s scenes/morgan2002/packings/seed$s.txt ] && continue
    "$gouge" run scenes/morgan2002/consolidate.yaml -q --set particles.0.seed=$s -o out/morgan2002/consolidate_seed$s.h5
    cp out/morgan2002/consolidate_seed$s.packing.txt scenes/morgan2002/packings/seed$s.txt
  done
  for sweep in fig1 fig3_slide fig3_continue fig5_holds_static fig5_holds fig7_down fig7_up fig5_holds_slow \
               variant_reset_never_slide variant_reset_never_holds variant_reset_never_continue \
               variant_reset_never_steps_down variant_reset_never_steps_up variant_static_dynamic_slide \
               variant_static_dynamic_holds more_packings_slide more_packings_holds; do
    "$gouge" sweep "validation/morgan2002/$sweep.yaml" -j "${JOBS:-2}"
  done
  for analysis in analyze_fig1 analyze_fig3 analyze_fig7; do
    /usr/bin/python3 "validation/morgan2002/$analysis.py"
  done
  # Figures 5-6 from the static holds: ramps of 2755 s (1000 t_c) cover 1.5 %
  # strain on reloading, so the peak is taken within 1.6 % (and 3.1 %).
  static="--ramp 2755 --peak-window 0.016 --peak-window-wide 0.031"
  /usr/bin/python3 validation/morgan2002/analyze_fig5.py --holds out/morgan2002/holds_static $static \
    --label "Static holds (1000 t_c ramps) at 138 % strain, 0.1 µm/s"
  /usr/bin/python3 validation/morgan2002/analyze_divergence.py --holds out/morgan2002/holds_static --ramp 2755
  # The same holds with the shorter 830 s (300 t_c) ramps, static on two packings of three.
  mkdir -p validation/morgan2002/holds_300tc
  /usr/bin/python3 validation/morgan2002/analyze_fig5.py --holds out/morgan2002/holds \
    --summary validation/morgan2002/holds_300tc/summary.json --label "Holds with 300 t_c ramps at 138 % strain, 0.1 µm/s"
  /usr/bin/python3 validation/morgan2002/analyze_divergence.py --holds out/morgan2002/holds --ramp 830 \
    --dest validation/morgan2002/holds_300tc
  # Holds at I ~ 1e-5 (three packings), reloaded at 0.001 um/s.
  mkdir -p validation/morgan2002/holds_slow
  /usr/bin/python3 validation/morgan2002/analyze_fig5.py --holds out/morgan2002/holds_slow --seeds 1,2,3 \
    --hold-times 0,10,100,300,1000,3000,10000 --summary validation/morgan2002/holds_slow/summary.json \
    --label "Holds at I ~ 1e-5 from the fixed-density steps down (144 % strain), reloaded at 0.001 µm/s"
  # The reset: never variant against the same b 0 controls, which do not
  # depend on the rule: linked from the main sweeps.
  v=out/morgan2002/reset_never
  for f in out/morgan2002/slide/seed*_v*_b0.{h5,status}; do  # slides only: the variant has no continuation
    d=$v/$(basename "$(dirname "$f")"); mkdir -p "$d"; ln -sf "$root/$f" "$d/"
  done
  for f in out/morgan2002/holds_static/control_*.{h5,status}; do ln -sf "$root/$f" "$v/holds_static/"; done
  mkdir -p validation/morgan2002/reset_never
  /usr/bin/python3 validation/morgan2002/analyze_fig3.py --out $v --seeds 1,2,3 --window 0.3:1.38 \
    --summary validation/morgan2002/reset_never/summary.json
  /usr/bin/python3 validation/morgan2002/analyze_fig5.py --holds $v/holds_static --seeds 1,2,3 $static \
    --summary validation/morgan2002/reset_never/summary.json \
    --label "Static holds (1000 t_c ramps) with the age from contact formation (reset: never), 138 %, 0.1 µm/s"
  # The hold test of reset: never (b 0.03 and 0.01) on nine packings (1-3
  # above, 4-9 from more_packings_*.yaml), over the six holds all of them have.
  b9=out/morgan2002/reset_never_9; mkdir -p $b9 validation/morgan2002/reset_never_9
  for f in $v/holds_static/healing0.0[13]_seed[123]_* out/morgan2002/holds_static/control_seed[123]_* \
           out/morgan2002/more_packings/holds_static/*_seed[456789]_*; do
    case $f in *.h5|*.status) ln -sf "$root/$f" $b9/;; esac
  done
  /usr/bin/python3 validation/morgan2002/analyze_fig5.py --holds $b9 --seeds 1,2,3,4,5,6,7,8,9 $static \
    --hold-times 0,1,10,100,1000,10000 --summary validation/morgan2002/reset_never_9/summary.json \
    --label "Static holds, reset: never b 0.03 and 0.01 against the b 0 control, nine packings"
  # The same without the longest hold: is the growth log-linear from 1 s?
  mkdir -p validation/morgan2002/reset_never_9/holds_to_1000s
  /usr/bin/python3 validation/morgan2002/analyze_fig5.py --holds $b9 --seeds 1,2,3,4,5,6,7,8,9 $static \
    --hold-times 0,1,10,100,1000 --summary validation/morgan2002/reset_never_9/holds_to_1000s/summary.json \
    --label "Static holds 0-1000 s, reset: never b 0.03 and 0.01 against the b 0 control, nine packings"
  /usr/bin/python3 validation/morgan2002/analyze_static_dynamic.py
  /usr/bin/python3 validation/morgan2002/write_report.py
  exit 0
fi
# Quick: one packing of 450 disks (2 mm period, the same 9 mm gap),
# consolidated here, then mu_p 0.1, 0.3, 0.8 x rolling free / none to 30 %
# (Figure 1) and the small versions of Figures 2-7.
out=${QUICK_OUT:-$root/out/morgan2002_quick}
mkdir -p "$out"
if [ ! -s "$out/packing.txt" ]; then
  "$gouge" run scenes/morgan2002/consolidate.yaml -q -o "$out/consolidate.h5" \
    --set domain.period_x=2mm --set particles.0.count=450
  cp "$out/consolidate.packing.txt" "$out/packing.txt"
fi
cat > "$out/fig1_quick.yaml" <<YAML
sweep: 1
scene: $root/scenes/morgan2002/base.yaml
output_dir: $out/fig1
threads: 1
set: [output.snapshot_every=0, output.every=500, domain.period_x=2mm, particles.0.file=$out/packing.txt,
      "engines.wall.program=[{velocity: 0.1 um/s, strain: 0.3}]"]
grid:
  engines.cundall_strack.friction: [0.1, 0.3, 0.8]
  engines.newton.rolling: [1, 0]
YAML
"$gouge" sweep "$out/fig1_quick.yaml" -j "${JOBS:-2}"
# Figures 2-7 in small: slides at 0.1 and 0.001 um/s (fixed inertia) with and
# without healing to 25 %, holds of 0, 100, 1000 and 10000 s from their ends, and
# fixed-inertia velocity steps (make_branch_sweeps.py --quick).
/usr/bin/python3 validation/morgan2002/make_branch_sweeps.py --quick "$out" > /dev/null
for sweep in quick_slide fig5_holds fig7_down fig7_up; do
  "$gouge" sweep "$out/$sweep.yaml" -j "${JOBS:-2}"
done
m=validation/morgan2002
/usr/bin/python3 $m/analyze_fig1.py "$out/fig1" --summary "$out/summary.json" --quick --window 0.1:0.3
/usr/bin/python3 $m/analyze_fig3.py --out "$out" --summary "$out/summary.json" --seeds 1 --velocities 0.1,0.001 --window 0.1:0.25
/usr/bin/python3 $m/analyze_fig5.py --holds "$out/holds" --summary "$out/summary.json" --seeds 1 --hold-times 0,100,1000,10000
/usr/bin/python3 $m/analyze_fig7.py --out "$out" --summary "$out/summary.json" --seeds 1
/usr/bin/python3 $m/check_quick.py "$out/summary.json"
