// libFuzzer target: a whole scene file through the loader (YAML, includes,
// units, parameter bounds, plugins, generators, engine order). Seed corpus:
// the repository's scenes (scripts/fuzz.sh).
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gouge::fuzz::load(gouge::fuzz::text(data, size));
  return 0;
}
