#!/usr/bin/env bash
# One sheared-layer case in both codes: gouge exports the scene
# (validation/yade/layers/layer.yaml plus the given --set options) for
# 0 steps, then gouge and YADE run it side by side on the two cores.
#   run_case.sh OUT_DIR NAME [--set key=value ...]
# writes OUT_DIR/NAME.{export,gouge,yade}.h5 and NAME.yade.log. Used by
# run_layers.sh and run_ensemble.sh.
set -euo pipefail
cd "$(dirname "$0")/../.."
out=$1
name=$2
shift 2
build/bin/gouge run validation/yade/layers/layer.yaml --quiet -o "$out/$name.export.h5" "$@" --set run.steps=0
build/bin/gouge run validation/yade/layers/layer.yaml --quiet -o "$out/$name.gouge.h5" "$@" &
yade -n -x validation/yade/yade_scene.py "$out/$name.export.h5" "$out/$name.yade.h5" > "$out/$name.yade.log" 2>&1 &
wait
