#!/usr/bin/env bash
# Installs gouge into a temporary prefix, builds docs/examples/anchor_spring_plugin
# against it with find_package(gouge), and runs the installed runner on the
# example scene with the plugin found through GOUGE_PLUGIN_PATH.
set -euo pipefail
src=$1 build=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
# The same C++ compiler as gouge's: the loader refuses a plugin of another
# compiler ABI (a clang-built sanitizer tree, say).
cxx=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt")
cmake -S "$src/docs/examples/anchor_spring_plugin" -B "$work/plugin" -DCMAKE_PREFIX_PATH="$work/prefix" \
      ${cxx:+-DCMAKE_CXX_COMPILER="$cxx"} >/dev/null
cmake --build "$work/plugin" >/dev/null
test -f "$work/plugin/gouge_anchor_spring.so"
# Configured without a build type, the plugin is built as Release, like gouge's own.
grep -q '^CMAKE_BUILD_TYPE:STRING=Release$' "$work/plugin/CMakeCache.txt" ||
  { echo "the out-of-tree plugin was not configured as Release"; exit 1; }
# The build tree is not a package: no config without its targets.
test ! -e "$build/gougeConfig.cmake" || { echo "$build/gougeConfig.cmake: a config without gougeTargets.cmake"; exit 1; }
cd "$work"
# Capture first: `gouge plugins | grep -q` would fail under pipefail when grep
# exits at the first match and gouge gets SIGPIPE.
listing=$(GOUGE_PLUGIN_PATH="$work/plugin" "$work/prefix/bin/gouge" plugins)
grep -q "engine anchor_spring" <<< "$listing"
GOUGE_PLUGIN_PATH="$work/plugin" "$work/prefix/bin/gouge" run "$src/docs/examples/anchor_spring_plugin/scene.yaml" --quiet
/usr/bin/python3 "$src/docs/examples/anchor_spring_plugin/check_period.py" anchor_spring.h5
