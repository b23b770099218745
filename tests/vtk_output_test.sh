#!/usr/bin/env bash
# ParaView output (issue P9): a sheared periodic assembly run with the
# vtk_snapshots writer, the same run's HDF5 converted by `gouge export-vtk`
# (the two must be byte-identical), and both read back with VTK's own
# reader (Debian's python3-vtk9) and checked against the HDF5 snapshots by
# tests/vtk_check.py; then a dense layer's snapshot is rendered offscreen
# (tests/vtk_render.py, under xvfb-run) and the picture checked.
set -euo pipefail
src=$1 gouge=$2
/usr/bin/python3 -c "import vtk" 2>/dev/null || { echo "python3-vtk9 is not installed (bash scripts/setup.sh installs it)"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$src"
"$gouge" run validation/yade/parity/sheared_small.yaml --quiet -o "$work/run.h5" --set run.steps=3000 \
  --set output.snapshot_every=500 --set output.snapshot_contacts=true \
  --set 'plugins=[integrator, collider, cundall_strack, walls, packing, vtk_writer]' \
  --set 'output.writers=[{type: vtk_snapshots}]'
"$gouge" export-vtk "$work/run.h5" -o "$work/converted" --quiet
n=0
for f in "$work"/run_vtk/*.vtp "$work"/run_vtk/*.pvd; do
  cmp -s "$f" "$work/converted/$(basename "$f")" || { echo "export-vtk differs from the writer: $(basename "$f")"; exit 1; }
  n=$((n + 1))
done
[ "$n" -eq 16 ] || { echo "expected 16 files (7 snapshots of particles and contacts, 2 collections), got $n"; exit 1; }
/usr/bin/python3 tests/vtk_check.py "$work/run.h5" "$work/run_vtk"
# --every 3: snapshots 0, 3, 6 (and the last).
"$gouge" export-vtk "$work/run.h5" -o "$work/every3" --every 3 --quiet
[ "$(grep -c DataSet "$work/every3/particles.pvd")" -eq 3 ] || { cat "$work/every3/particles.pvd"; exit 1; }
# A picture, as ParaView's Glyph filter would draw it, rendered offscreen by
# VTK under a virtual X server: the dense 2000-disk layer of shear_basic.
command -v xvfb-run >/dev/null || { echo "xvfb-run is not installed (bash scripts/setup.sh installs xvfb)"; exit 1; }
"$gouge" run scenes/shear_basic.yaml --quiet -o "$work/layer.h5" --set run.steps=1000 --set output.writers=[]
"$gouge" export-vtk "$work/layer.h5" --quiet
xvfb-run -a /usr/bin/python3 tests/vtk_render.py "$work/layer_vtk" "$work/layer.png"
echo "vtk output ok"
