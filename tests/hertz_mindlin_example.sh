#!/usr/bin/env bash
# The out-of-tree contact law (docs/examples/hertz_mindlin): installs gouge
# into a temporary prefix, builds the example against it with
# find_package(gouge) (no build type given: Release), runs the sheared layer
# of its scene with it and with the built-in cundall_strack at the same
# stiffness, then check_layer.py: mu_f in band and close to the built-in
# law's, the energy balance closed (< 1e-3 of the work in), and the step no
# more than 15 % slower than the built-in law's one-contact-at-a-time form
# (medians of interleaved runs).
set -euo pipefail
src=$1 build=$2
ex=$src/docs/examples/hertz_mindlin
source "$(dirname "$0")/install_example.sh"
install_example "$src" "$build" "$ex"
# The built-in law's scene: the same layer with cundall_strack, kn = ks = 8e10 N/m,
# computing one contact at a time as the example does (the built-in law's
# default runs the build's SIMD width, W lanes at once: the example, written
# one contact at a time, is timed against the same form of the built-in law;
# docs/plugin-guide.md gives the gap to the wide form).
sed -e 's/hertz_mindlin, walls/cundall_strack, walls/' -e 's/  - type: hertz_mindlin/  - type: cundall_strack/' \
    -e 's|    kn_h: .*|    kn: 8e10 N/m\n    one_at_a_time: true|' -e 's|    ks: .*|    ks_ratio: 1|' \
    -e "s|file: ../../../scenes|file: $src/scenes|" "$ex/scene.yaml" > "$work/builtin.yaml"
sed -e "s|file: ../../../scenes|file: $src/scenes|" "$ex/scene.yaml" > "$work/hertz.yaml"
grep -q "type: cundall_strack" "$work/builtin.yaml"
grep -q "one_at_a_time: true" "$work/builtin.yaml"
cd "$work"
gouge="$work/prefix/bin/gouge"
export GOUGE_PLUGIN_PATH="$work/example"
per_step() {  # seconds per step of a run's output
  /usr/bin/python3 -c "import h5py,sys; f=h5py.File(sys.argv[1]); print(f.attrs['wall_seconds'] / f['series/step'][-1])" "$1"
}
th="" tc=""
rounds() {  # interleaved timing runs, appended to th and tc
  for round in $(seq "$1" "$2"); do
    "$gouge" run hertz.yaml -q -o "hertz$round.h5" --set output.every=2000
    "$gouge" run builtin.yaml -q -o "builtin$round.h5" --set output.every=2000
    th+="${th:+,}$(per_step "hertz$round.h5")"
    tc+="${tc:+,}$(per_step "builtin$round.h5")"
  done
}
rounds 1 7
"$gouge" run hertz.yaml -q -o hertz.h5
"$gouge" run builtin.yaml -q -o builtin.h5
# A shared machine can slow one run of a pair: if the medians of seven
# rounds miss, seven more, and the medians of all fourteen decide.
/usr/bin/python3 "$ex/check_layer.py" hertz.h5 builtin.h5 --timings "$th" "$tc" && exit 0
echo "timing again (seven more rounds)"
rounds 8 14
/usr/bin/python3 "$ex/check_layer.py" hertz.h5 builtin.h5 --timings "$th" "$tc"
