// Plugin entry point: basic measurements.
#include "gouge/plugin.hpp"
#include "measurements.hpp"

namespace {
void register_components(gouge::ComponentRegistry& r) {
  using namespace gouge::basic;
  r.add_measurement<KineticEnergy>("kinetic_energy", "kinetic energy and momentum of a group");
  r.add_measurement<Probe>("probe", "position, velocity and rotation of one particle");
  r.add_measurement<QuantitySampler>("quantity", "samples quantities published by engines (wall force, work, ...)");
}
}  // namespace

GOUGE_PLUGIN_EXPORT const gouge::PluginInfo* gouge_plugin_info() {
  static const gouge::PluginInfo info = gouge::make_plugin_info(
      "basic_measurements", "0.1.0", "kinetic energy, momentum, particle probes, published quantities", &register_components);
  return &info;
}
