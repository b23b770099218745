// Plugin entry point: rate-and-state friction at contacts.
#include "gouge/plugin.hpp"
#include "rate_state.hpp"

namespace {
void register_components(gouge::ComponentRegistry& r) {
  r.add_engine<gouge::ratestate::RateStateContacts>(
      "rate_state_contacts", "contact law with Dieterich-Ruina rate-and-state friction (aging or slip law) at every contact");
}
}  // namespace

GOUGE_PLUGIN_EXPORT const gouge::PluginInfo* gouge_plugin_info() {
  static const gouge::PluginInfo info = gouge::make_plugin_info(
      "rate_state", "0.1.0", "rate-and-state friction at contacts", &register_components);
  return &info;
}
