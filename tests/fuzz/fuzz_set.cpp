// libFuzzer target: one --set key.path=value override (key paths, list
// indices and labels, units, YAML values) applied to a valid scene.
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gouge::fuzz::load(gouge::fuzz::kBaseScene, {gouge::fuzz::text(data, size)});
  return 0;
}
