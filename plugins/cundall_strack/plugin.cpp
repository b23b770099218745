// Plugin entry point: the Cundall-Strack contact law.
#include "cundall_strack.hpp"
#include "gouge/plugin.hpp"

namespace {
void register_components(gouge::ComponentRegistry& r) {
  r.add_engine<gouge::cundall::CundallStrack>(
      "cundall_strack", "linear elastic-frictional contacts (YADE's Law2_ScGeom_FrictPhys_CundallStrack, in 2D)");
}
}  // namespace

GOUGE_PLUGIN_EXPORT const gouge::PluginInfo* gouge_plugin_info() {
  static const gouge::PluginInfo info = gouge::make_plugin_info(
      "cundall_strack", "0.1.0", "Cundall-Strack linear spring / Coulomb slider contact law", &register_components);
  return &info;
}
