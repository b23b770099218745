// Plugin entry point: rough walls and the wall controller.
#include "gouge/plugin.hpp"
#include "walls.hpp"

namespace {
void register_components(gouge::ComponentRegistry& r) {
  using namespace gouge::walls;
  r.add_generator<WallRow>("wall_row", "a rough rigid wall: a row of blocked disks along x");
  r.add_engine<WallController>("wall_controller",
                               "constant normal stress (servo or free wall) and a shear velocity program on a wall");
}
}  // namespace

GOUGE_PLUGIN_EXPORT const gouge::PluginInfo* gouge_plugin_info() {
  static const gouge::PluginInfo info =
      gouge::make_plugin_info("walls", "0.1.0", "rough walls of disks and the wall controller", &register_components);
  return &info;
}
