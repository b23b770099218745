// libFuzzer target: a text packing file ('x y r [group]', or YADE's
// 'x y z r' when the first byte is odd) read by the packing plugin's
// text_file generator. Seed corpus: scenes/**/packings (scripts/fuzz.sh).
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gouge::fuzz;
  const bool yade = size > 0 && (data[0] & 1);
  write("pack.txt", text(data, size));
  load(std::string("plugins: [integrator, packing]\nparticles:\n  - {type: text_file, file: pack.txt, density: 2650 kg/m^3") +
       (yade ? ", format: yade" : "") + "}\nengines:\n  - type: force_resetter\n  - type: newton\nrun: {steps: 1}\ntime: {dt: 1 us}\n");
  return 0;
}
