#!/usr/bin/env bash
# The Morgan (2002) reproduction (issue P4). Run from anywhere.
#
#   bash validation/morgan2002/run.sh              # the full set (resumable sweeps; see docs/reproduction.md)
#   bash validation/morgan2002/run.sh --extended   # the full set and the extra studies below
#   bash validation/morgan2002/run.sh --quick      # a 450-disk layer, a few cases, ~5 min; checked in CI
#
# The healing rule of the main summary is the paper's: friction grows with
# the contact's duration, the age counted from when the contact formed
# (contact_healing.reset: never, the variant_reset_never_* sweeps). The b 0
# controls do not depend on the rule and come from the fig* sweeps, whose
# healing cases are the other rule (the age reset by slip, the engine's
# default): --extended runs those too and writes reset_sliding/. The full
# set, in order (each sweep skips finished cases and resumes interrupted
# ones, so the script can be run again after any interruption):
#   fig1.yaml                      Figure 1
#   fig3_slide.yaml                slides to 138 %: the b 0 controls (--extended: the slip-reset rule too)
#   fig3_continue.yaml             their continuations to 150 % (158 % at 0.1 um/s)
#   fig5_holds_static.yaml         slide-hold-slide, ramps of 1000 t_c (static on every packing): the control
#   fig7_down.yaml, fig7_up.yaml   velocity steps (Figure 7): the control legs
#   fig7_stay.yaml                 the slow legs continued, the steps up's paired control (its b 0 cases)
#   variant_reset_never_*.yaml     the paper's rule: slides, holds, continuations, steps (three packings)
#   more_packings_{slide,holds}.yaml  packings 4-9 for the hold test (b 0.03, 0.01 and the control)
#   variant_static_dynamic_*.yaml  static/dynamic friction, the paper's option 1 (three packings)
# --extended adds the healing cases of the fig* sweeps (the age reset by
# slip: slides, continuations, holds, steps) and
#   fig5_holds.yaml                the holds with 300 t_c ramps (static on two packings of three)
#   fig5_holds_slow.yaml           holds at I ~ 1e-5 from the fixed-density steps down (slip-reset rule)
#   fig1_kappa.yaml                Figure 1's end members (mu_p 0.3, rolling free and none) at kappa 1e5
#   more_packings_{continue,steps_*}.yaml  Figure 7 on packings 4-9 (b 0.01 and the control; ~1.4 h):
#                                  with packings 1-3, nine per step (steps_nine/)
# then the analyses, which write summary.json, the tables and the PNGs.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
gouge=${GOUGE:-$root/build/bin/gouge}
mode=${1:-full}
case $mode in full|--extended|--quick) ;; *) echo "usage: run.sh [--extended | --quick]" >&2; exit 2;; esac
cd "$root"
m=validation/morgan2002
py=/usr/bin/python3
if [ "$mode" != --quick ]; then
  for s in 4 5 6 7 8 9; do  # packings 4-9, for the hold test
    [ -s scenes/morgan2002/packings/seed$s.txt ] && continue
    "$gouge" run scenes/morgan2002/consolidate.yaml -q --set particles.0.seed=$s -o out/morgan2002/consolidate_seed$s.h5
    cp out/morgan2002/consolidate_seed$s.packing.txt scenes/morgan2002/packings/seed$s.txt
  done
  # The full set takes only the b 0 controls from the fig* sweeps (which
  # also hold the other rule's healing cases); --extended runs them whole.
  sweep() { "$gouge" sweep "$m/$1.yaml" -j "${JOBS:-2}" "${@:2}"; }
  controls() { if [ "$mode" = --extended ]; then sweep "$1"; else sweep "$1" --only "$2"; fi; }
  sweep fig1
  controls fig3_slide '*_b0'
  controls fig3_continue '*_b0'
  controls fig5_holds_static 'control_*'
  controls fig7_down '*_b0'
  controls fig7_up '*_b0'
  controls fig7_stay '*_b0'
  for s in variant_reset_never_slide variant_reset_never_holds variant_reset_never_continue \
           variant_reset_never_steps_down variant_reset_never_steps_up variant_reset_never_steps_stay \
           more_packings_slide more_packings_holds \
           variant_static_dynamic_slide variant_static_dynamic_holds; do
    sweep $s
  done
  if [ "$mode" = --extended ]; then
    sweep fig5_holds
    sweep fig5_holds_slow
    sweep fig1_kappa
    for s in more_packings_continue more_packings_steps_down more_packings_steps_up more_packings_steps_stay; do
      sweep $s
    done
  fi
  # Static holds: ramps of 2755 s (1000 t_c) cover 1.5 % strain on
  # reloading, so the peak is taken within 1.6 % (and 3.1 %).
  static="--ramp 2755 --peak-window 0.016 --peak-window-wide 0.031"
  o=out/morgan2002
  # The paper's rule beside the b 0 controls, linked from the fig* sweeps.
  v=$o/reset_never
  for part in slide continue steps_down steps_up steps_stay; do
    mkdir -p $v/$part
    for f in $o/$part/*_b0.h5 $o/$part/*_b0.status; do ln -sf "$root/$f" $v/$part/; done
  done
  for f in $o/holds_static/control_*.h5 $o/holds_static/control_*.status; do ln -sf "$root/$f" $v/holds_static/; done
  # Nine packings for Figures 5-6: 1-3 (and their stopped-clock family) and
  # 4-9 from more_packings_*.yaml, over the six holds all of them have.
  b9=$o/reset_never_9; mkdir -p $b9
  for f in $v/holds_static/*_seed[123]_* $o/more_packings/holds_static/*_seed[456789]_*; do
    case $f in *.h5|*.status) ln -sf "$root/$f" $b9/;; esac
  done
  rm -f $m/summary.json  # every key is written again below
  $py $m/analyze_fig1.py
  $py $m/analyze_fig3.py --out $v
  $py $m/analyze_fig7.py --out $v
  $py $m/analyze_fig5.py --holds $b9 --seeds 1,2,3,4,5,6,7,8,9 $static --hold-times 0,1,10,100,1000,10000 \
    --label "Static holds (1000 t_c ramps) at 138 % strain, 0.1 µm/s, age from contact formation, nine packings"
  # The same without the longest hold: is the growth log-linear from 1 s?
  mkdir -p $m/holds_to_1000s
  $py $m/analyze_fig5.py --holds $b9 --seeds 1,2,3,4,5,6,7,8,9 $static --hold-times 0,1,10,100,1000 \
    --summary $m/holds_to_1000s/summary.json --label "Static holds 0-1000 s, age from contact formation, nine packings"
  # Ten holds 0-10^4 s on packings 1-3 (the finer hold series).
  mkdir -p $m/holds_ten
  $py $m/analyze_fig5.py --holds $v/holds_static --seeds 1,2,3 $static --summary $m/holds_ten/summary.json \
    --label "Static holds (ten, 0-10^4 s), age from contact formation, packings 1-3"
  $py $m/analyze_divergence.py --holds $v/holds_static --ramp 2755
  $py $m/analyze_static_dynamic.py
  if [ "$mode" = --extended ]; then
    # The other rule: the age reset by slip (the engine's default), the same experiments.
    r=$m/reset_sliding; mkdir -p $r
    rm -f $r/summary.json
    $py $m/analyze_fig3.py --out $o --summary $r/summary.json
    $py $m/analyze_fig7.py --out $o --summary $r/summary.json
    $py $m/analyze_fig5.py --holds $o/holds_static $static --summary $r/summary.json \
      --label "Static holds (1000 t_c ramps) at 138 % strain, 0.1 µm/s, age reset by slip"
    $py $m/analyze_divergence.py --holds $o/holds_static --ramp 2755 --dest $r
    # The holds with the shorter 830 s (300 t_c) ramps, static on two packings of three.
    mkdir -p $r/holds_300tc
    $py $m/analyze_fig5.py --holds $o/holds --summary $r/holds_300tc/summary.json \
      --label "Holds with 300 t_c ramps at 138 % strain, 0.1 µm/s, age reset by slip"
    $py $m/analyze_divergence.py --holds $o/holds --ramp 830 --dest $r/holds_300tc
    # Holds at I ~ 1e-5 (three packings), reloaded at 0.001 um/s.
    mkdir -p $r/holds_slow
    $py $m/analyze_fig5.py --holds $o/holds_slow --seeds 1,2,3 --hold-times 0,10,100,300,1000,3000,10000 \
      --summary $r/holds_slow/summary.json \
      --label "Holds at I ~ 1e-5 from the fixed-density steps down (144 % strain), reloaded at 0.001 µm/s, age reset by slip"
    # Figure 1's end members at kappa 1e5.
    mkdir -p $m/fig1_kappa
    $py $m/analyze_fig1.py $o/fig1_kappa --summary $m/fig1_kappa/summary.json
    # Figure 7 on nine packings: 1-3 (the paper's rule and the controls, as
    # linked above) and 4-9 from more_packings_*.yaml.
    s9=$o/steps_9
    for part in slide continue steps_down steps_up steps_stay; do
      mkdir -p $s9/$part
      for f in $v/$part/*seed[123]_* $o/more_packings/$part/*seed[456789]_*; do
        case $f in *.h5|*.status) ln -sf "$(readlink -f "$f")" $s9/$part/;; esac
      done
    done
    mkdir -p $m/steps_nine; rm -f $m/steps_nine/summary.json
    $py $m/analyze_fig7.py --out $s9 --seeds 1,2,3,4,5,6,7,8,9 --summary $m/steps_nine/summary.json
    # The summary's Figure 7 keys become the nine packings' (fig7_packings
    # says how many; the full set alone leaves three).
    $py $m/merge_fig7_nine.py
  fi
  $py $m/write_report.py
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
for sweep in quick_slide fig5_holds fig7_down fig7_up fig7_stay; do
  "$gouge" sweep "$out/$sweep.yaml" -j "${JOBS:-2}"
done
m=validation/morgan2002
/usr/bin/python3 $m/analyze_fig1.py "$out/fig1" --summary "$out/summary.json" --quick --window 0.1:0.3
/usr/bin/python3 $m/analyze_fig3.py --out "$out" --summary "$out/summary.json" --seeds 1 --velocities 0.1,0.001 --window 0.1:0.25
/usr/bin/python3 $m/analyze_fig5.py --holds "$out/holds" --summary "$out/summary.json" --seeds 1 --hold-times 0,100,1000,10000
/usr/bin/python3 $m/analyze_fig7.py --out "$out" --summary "$out/summary.json" --seeds 1
/usr/bin/python3 $m/check_quick.py "$out/summary.json"
