#!/usr/bin/env bash
# The contract check on every in-tree scene (scenes/, the restart matrix's
# scenes, the examples with their plugins built by the out-of-tree tests
# skipped): `gouge check SCENE --contracts 30` must report no undeclared
# write or read. A failure names the engine, the column and the resource.
set -euo pipefail
src=$1 gouge=$2
cd "$src"
n=0
for scene in scenes/*.yaml scenes/base/*.yaml scenes/morgan2002/*.yaml tests/restart/*.yaml; do
  if ! out=$("$gouge" check "$scene" --contracts 30 2>&1); then
    echo "$scene:"; echo "$out" | sed -n '/^contracts:/,$p'; echo "$out" | grep -i error || true
    exit 1
  fi
  grep -q "0 undeclared writes, 0 undeclared reads" <<< "$out"
  n=$((n + 1))
done
echo "$n scenes: every engine's writes and reads declared"
