# Sourced by the out-of-tree tests: `install_example SRC BUILD EXAMPLE_DIR`
# installs gouge (the build tree BUILD) into a temporary prefix $work/prefix
# and builds the example directory against it with find_package(gouge) into
# $work/example, configured without a build type (so it must come out
# Release). $work is removed on exit.
install_example() {
  local src=$1 build=$2 example=$3
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  cmake --install "$build" --prefix "$work/prefix" >/dev/null
  # The same C++ compiler as gouge's: the loader refuses a plugin of another
  # compiler ABI (a clang-built sanitizer tree, say).
  local cxx
  cxx=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt")
  cmake -S "$example" -B "$work/example" -DCMAKE_PREFIX_PATH="$work/prefix" ${cxx:+-DCMAKE_CXX_COMPILER="$cxx"} >/dev/null
  cmake --build "$work/example" >/dev/null
  grep -q '^CMAKE_BUILD_TYPE:STRING=Release$' "$work/example/CMakeCache.txt" ||
    { echo "the out-of-tree plugin was not configured as Release"; return 1; }
}
