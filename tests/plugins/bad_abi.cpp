// A plugin claiming a future ABI version: the loader must refuse it.
#include "gouge/plugin.hpp"

namespace {
void register_components(gouge::ComponentRegistry&) {}
}  // namespace

GOUGE_PLUGIN_EXPORT const gouge::PluginInfo* gouge_plugin_info() {
  static gouge::PluginInfo info = gouge::make_plugin_info("bad_abi", "0", "claims ABI 999", &register_components);
  info.abi_version = 999;
  return &info;
}
