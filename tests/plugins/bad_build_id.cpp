// A plugin built "by another compiler" (wrong build id): the loader must refuse it.
#include "gouge/plugin.hpp"

namespace {
void register_components(gouge::ComponentRegistry&) {}
}  // namespace

GOUGE_PLUGIN_EXPORT const gouge::PluginInfo* gouge_plugin_info() {
  static gouge::PluginInfo info = gouge::make_plugin_info("bad_build_id", "0", "wrong compiler ABI", &register_components);
  info.build_id = "some-other-compiler";
  return &info;
}
