// Plugin entry point: the collider.
#include "gouge/plugin.hpp"
#include "verlet_collider.hpp"

namespace {
void register_components(gouge::ComponentRegistry& r) {
  r.add_engine<gouge::collider::VerletCollider>(
      "verlet_collider", "cell-grid pair search with a Verlet skin; periodic per axis; keeps contact history across rebuilds");
}
}  // namespace

GOUGE_PLUGIN_EXPORT const gouge::PluginInfo* gouge_plugin_info() {
  static const gouge::PluginInfo info =
      gouge::make_plugin_info("collider", "0.1.0", "contact detection (Verlet list on a cell grid)", &register_components);
  return &info;
}
