// Plugin entry point: the integrator engines.
#include "force_resetter.hpp"
#include "gouge/plugin.hpp"
#include "newton.hpp"

namespace {
void register_components(gouge::ComponentRegistry& r) {
  using namespace gouge::integrator;
  r.add_engine<ForceResetter>("force_resetter", "zeroes forces and torques at the start of each step");
  r.add_engine<Newton>("newton", "leapfrog integrator with Cundall local damping and blocked DOFs (YADE's)");
}
}  // namespace

GOUGE_PLUGIN_EXPORT const gouge::PluginInfo* gouge_plugin_info() {
  static const gouge::PluginInfo info = gouge::make_plugin_info(
      "integrator", "0.1.0", "time integration: force reset and the leapfrog Newton integrator", &register_components);
  return &info;
}
