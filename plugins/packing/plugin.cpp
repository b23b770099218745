// Plugin entry point: packings and their import and export.
#include "gouge/plugin.hpp"
#include "packing.hpp"

namespace {
void register_components(gouge::ComponentRegistry& r) {
  using namespace gouge::packing;
  r.add_generator<RandomDisks>("random_disks", "seeded polydisperse disks (uniform or power-law radii) placed without overlap");
  r.add_generator<TextFile>("text_file", "particles from a text file: 'x y r [group]' or YADE's 'x y z r'");
  r.add_generator<Hdf5Snapshot>("hdf5_snapshot", "particles from a snapshot of an earlier run's HDF5 output");
  r.add_writer<PackingText>("packing_text", "the particles as a text packing at the end of the run");
}
}  // namespace

GOUGE_PLUGIN_EXPORT const gouge::PluginInfo* gouge_plugin_info() {
  static const gouge::PluginInfo info = gouge::make_plugin_info(
      "packing", "0.1.0", "packings: random polydisperse disks, text and HDF5 import, text export", &register_components);
  return &info;
}
