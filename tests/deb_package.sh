#!/usr/bin/env bash
# The Debian package (issue P9): cpack builds the .deb from the build tree;
# it is unpacked into an empty directory (dpkg-deb -x, standing in for a
# clean machine's /usr), and the unpacked files alone run: `gouge plugins`
# finds the packaged plugins, a packaged scene runs, `gouge plot` uses the
# packaged Python package and python3 imports it, and the out-of-tree example plugin builds against
# the packaged headers and CMake package and runs.
set -euo pipefail
src=$1 build=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$build" && cpack -G DEB -B "$work/pkg" >"$work/cpack.log" 2>&1) || { cat "$work/cpack.log"; exit 1; }
deb=$(ls "$work"/pkg/gouge_*.deb)
info=$(dpkg-deb --info "$deb")
grep -q "Depends:.*libhdf5" <<< "$info" || { echo "$info"; echo "no shared-library dependencies found"; exit 1; }
grep -q "python3-h5py" <<< "$info"
files=$(dpkg-deb -c "$deb")
for f in ./usr/bin/gouge ./usr/lib/gouge/plugins/gouge_cundall_strack.so ./usr/include/gouge/contact.hpp \
         ./usr/lib/cmake/gouge/gougeConfig.cmake ./usr/share/gouge/python/gouge/plot.py \
         ./usr/share/gouge/scenes/shear_basic.yaml ./usr/share/doc/gouge/plugins.md; do
  grep -q " $f\$" <<< "$files" || { echo "the package lacks $f"; exit 1; }
done
dpkg-deb -x "$deb" "$work/root"
usr=$work/root/usr
cd "$work"
listing=$(env -u GOUGE_PLUGIN_PATH "$usr/bin/gouge" plugins)
grep -q "engine cundall_strack" <<< "$listing"
grep -q "$usr/lib/gouge/plugins" <<< "$listing" || { echo "$listing"; echo "not the packaged plugins"; exit 1; }
env -u GOUGE_PLUGIN_PATH "$usr/bin/gouge" run "$usr/share/gouge/scenes/falling_disks.yaml" -o "$work/f.h5" --quiet
env -u PYTHONPATH "$usr/bin/gouge" plot "$work/f.h5" kinetic_energy --against time -o "$work/f.png" >/dev/null
test -s "$work/f.png"
# The three lines of docs/python.md, with the package where the .deb puts it
# on Debian's python3 path (/usr/lib/python3/dist-packages).
PYTHONPATH="$usr/lib/python3/dist-packages" /usr/bin/python3 -c "
import gouge
run = gouge.open('$work/f.h5')
assert run.status == 'finished' and len(run.series['kinetic_energy']) > 10, run
assert gouge.__file__.startswith('$usr/lib/python3/dist-packages/'), gouge.__file__"
cxx=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt")
cmake -S "$src/docs/examples/anchor_spring_plugin" -B "$work/example" -DCMAKE_PREFIX_PATH="$usr" \
  ${cxx:+-DCMAKE_CXX_COMPILER="$cxx"} >/dev/null
cmake --build "$work/example" >/dev/null
GOUGE_PLUGIN_PATH="$work/example" "$usr/bin/gouge" run "$src/docs/examples/anchor_spring_plugin/scene.yaml" --quiet
/usr/bin/python3 "$src/docs/examples/anchor_spring_plugin/check_period.py" anchor_spring.h5
echo "deb package ok: $(basename "$deb"), $(grep -c . <<< "$files") entries"
