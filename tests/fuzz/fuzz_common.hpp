// Shared by the libFuzzer targets (issue P8): a private scratch directory,
// the plugins loaded once, and the rule every target checks. Any input must
// end in a loaded simulation or a gouge::Error (InputError included, the
// "clear error" outcome); a crash, a sanitizer report, a hang or any other
// exception is a bug, and libFuzzer stops on it.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "gouge/error.hpp"
#include "gouge/plugin_loader.hpp"
#include "gouge/simulation.hpp"

namespace gouge::fuzz {

// One directory per fuzzing process (libFuzzer -jobs runs several).
inline const std::string& scratch() {
  static const std::string dir = [] {
    std::string d = std::filesystem::temp_directory_path().string() + "/gouge-fuzz-" + std::to_string(::getpid());
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::string write(const std::string& name, const std::string& text) {
  const std::string path = scratch() + "/" + name;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  return path;
}

// Plugins stay loaded for the process (as in the runner), found next to the
// fuzzer binary like the runner's ($GOUGE_PLUGIN_PATH first).
inline PluginManager& plugins() {
  static PluginManager pm;
  return pm;
}

// Builds a simulation from scene text; a gouge::Error is an accepted outcome
// (returns null), anything else propagates to libFuzzer as a finding.
inline std::unique_ptr<Simulation> load(const std::string& scene_text, std::vector<std::string> overrides = {}) {
  LoadOptions lo;
  lo.overrides = std::move(overrides);
  lo.output = scratch() + "/out.h5";
  try {
    return std::make_unique<Simulation>(write("scene.yaml", scene_text), lo, plugins());
  } catch (const Error&) {
    return nullptr;
  }
}

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// A small valid scene: four disks in a compressed row between two flat
// walls, with friction and contact healing, so a checkpoint of it has
// contacts with history.
inline const char* kBaseScene = R"(plugins: [integrator, collider, cundall_strack, contact_memory]
domain:
  flat_walls: [{name: floor, point: [0 m, 0 m], normal: [0, 1]}]
time: {dt: 0.01 ms}
particles:
  - {type: inline, density: 1000 kg/m^3, xyr: [[0 mm, 0.99 mm, 1 mm], [1.98 mm, 0.99 mm, 1 mm], [3.96 mm, 0.99 mm, 1 mm], [5.94 mm, 0.99 mm, 1 mm]]}
engines:
  - type: force_resetter
  - type: verlet_collider
  - type: cundall_strack
    kn: 1e5 N/m
    friction: 0.3
  - type: contact_healing
    mu0: 0.3
    b: 0.01
    t0: 0.1 ms
  - type: newton
run: {steps: 50}
)";

}  // namespace gouge::fuzz
