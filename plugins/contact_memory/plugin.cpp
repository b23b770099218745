// Plugin entry point: contact memory (healing, static/dynamic friction).
#include "contact_memory.hpp"
#include "gouge/plugin.hpp"

namespace {
void register_components(gouge::ComponentRegistry& r) {
  using namespace gouge::memory;
  r.add_engine<ContactHealing>("contact_healing",
                               "time-dependent contact healing µ = µ0 + b ln(t/t0): the healing updater, after the law");
  r.add_engine<StaticDynamicFriction>("static_dynamic_friction", "static friction while stuck, dynamic while sliding");
}
}  // namespace

GOUGE_PLUGIN_EXPORT const gouge::PluginInfo* gouge_plugin_info() {
  static const gouge::PluginInfo info = gouge::make_plugin_info(
      "contact_memory", "0.1.0", "contacts that remember: log-time healing and static/dynamic friction", &register_components);
  return &info;
}
