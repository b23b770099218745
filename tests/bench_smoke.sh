#!/usr/bin/env bash
# The benchmark harness end to end, small: a ~1e3-disk layer cut from a
# briefly sheared 2000-disk layer, warmed up by every code as the benchmark
# does (20000 steps, once per code), then stepped 200 timed steps by gouge,
# YADE and LAMMPS with 1 and 2 threads, once each. The table must have a row
# per code and thread count, the ratios against both codes, and the fairness
# check must have compared both codes' work with gouge's and passed (bench.py
# exits 3 when a code's pairs or contacts per disk differ by more than the
# tolerance). The tolerance here is 10 %, not the harness's 5 %: this layer
# is cut from a source the build under test makes, one trajectory per code,
# and its jammed state scatters: gouge alone ended its warm-up at 1.46 to
# 1.57 contacts per disk on one source as only the rows' sort interval
# (0, 1, 5, 10, 20 rebuilds) or their order (Morton, strips) changed the
# rounding (2026-12-18). A code doing other work (the unjammed layer of
# docs/performance.md, 0.03 contacts per disk) still fails it.
# This checks the pipeline (the packing cut, the warm-up states, gouge's
# resumed timing run, the YADE and LAMMPS translators, the summary), not
# speed: timings belong to validation/bench/run.sh on a quiet machine
# (docs/performance.md).
#   bench_smoke.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1
build=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$build/bin/gouge" run "$src/validation/yade/layers/layer.yaml" --quiet -o "$tmp/source.h5" \
  --set engines.newton.rolling=1 --set "engines.wall.program=[{velocity: 0.1 um/s, strain: 0.01}]"
GOUGE_BUILD_DIR="$build" /usr/bin/python3 "$src/validation/bench/bench.py" --sizes 1e3 --rounds 1 --threads 1,2 \
  --work 1 --tolerance 0.10 --out "$tmp" > "$tmp/log" 2>&1 || { cat "$tmp/log"; exit 1; }
status=0
for code in gouge yade lammps; do
  for t in 1 2; do
    grep -Eq "^\| [0-9]+ \| $code \| $t \| [0-9.e+]+ \|" "$tmp/table.md" || { echo "bench_smoke: no row for $code, $t thread(s)"; status=1; }
  done
done
for other in yade lammps; do
  grep -Eq "gouge / $other = [0-9]" "$tmp/table.md" || { echo "bench_smoke: no gouge / $other ratio"; status=1; }
done
for other in yade lammps; do
  for key in pairs contacts_start contacts; do
    grep -Eq "^- 1e3 disks, 1 thread\(s\), $key: $other [0-9.]+, gouge [0-9.]+ .* ok$" "$tmp/table.md" ||
      { echo "bench_smoke: no passed fairness line for $other, $key"; status=1; }
  done
done
[ $status -eq 0 ] || cat "$tmp/log"
exit $status
