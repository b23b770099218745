#!/usr/bin/env bash
# Installs gouge into a temporary prefix, builds docs/examples/anchor_spring_plugin
# against it with find_package(gouge), and runs the installed runner on the
# example scene with the plugin found through GOUGE_PLUGIN_PATH.
set -euo pipefail
src=$1 build=$2
source "$(dirname "$0")/install_example.sh"
# Configured without a build type, the plugin is built as Release, like gouge's own.
install_example "$src" "$build" "$src/docs/examples/anchor_spring_plugin"
test -f "$work/example/gouge_anchor_spring.so"
# The build tree is not a package: no config without its targets.
test ! -e "$build/gougeConfig.cmake" || { echo "$build/gougeConfig.cmake: a config without gougeTargets.cmake"; exit 1; }
cd "$work"
# Capture first: `gouge plugins | grep -q` would fail under pipefail when grep
# exits at the first match and gouge gets SIGPIPE.
listing=$(GOUGE_PLUGIN_PATH="$work/example" "$work/prefix/bin/gouge" plugins)
grep -q "engine anchor_spring" <<< "$listing"
GOUGE_PLUGIN_PATH="$work/example" "$work/prefix/bin/gouge" run "$src/docs/examples/anchor_spring_plugin/scene.yaml" --quiet
/usr/bin/python3 "$src/docs/examples/anchor_spring_plugin/check_period.py" anchor_spring.h5
