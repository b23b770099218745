// `gouge check SCENE --json`: the scene as loaded, as JSON: its plugins,
// generators, engines in step order with their contracts, measurements with
// their series, writers, and derived numbers. For tools that read a scene
// without parsing `gouge check`'s text (scripts/gen_docs.py builds the
// table of which scene uses which component from it).
#include <cmath>
#include <iostream>
#include <sstream>

#include "cli.hpp"
#include "gouge/simulation.hpp"

namespace gouge::cli {
namespace {

std::string q(const std::string& s) { return "\"" + json_escape(s) + "\""; }

std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

template <class Slots>
void slots_json(std::ostream& os, const Slots& slots) {
  os << "[";
  for (std::size_t i = 0; i < slots.size(); ++i)
    os << (i ? ", " : "") << "{\"type\": " << q(slots[i].type) << ", \"label\": " << q(slots[i].label)
       << ", \"plugin\": " << q(slots[i].plugin) << "}";
  os << "]";
}

}  // namespace

void print_setup_json(std::ostream& out, const Simulation& sim) {
  std::ostringstream os;
  os << "{\"scene\": " << q(sim.source.path) << ", \"title\": " << q(sim.core.str("title")) << ", \"plugins\": [";
  for (std::size_t i = 0; i < sim.plugin_names.size(); ++i) os << (i ? ", " : "") << q(sim.plugin_names[i]);
  os << "], \"particles\": " << sim.scene.size() << ", \"groups\": [";
  for (std::size_t i = 0; i < sim.scene.group_names.size(); ++i) os << (i ? ", " : "") << q(sim.scene.group_names[i]);
  os << "], \"generators\": ";
  slots_json(os, sim.generators);
  os << ", \"engines\": [";
  for (std::size_t i = 0; i < sim.engines.size(); ++i) {
    const EngineSlot& e = sim.engines[i];
    os << (i ? ", " : "") << "{\"type\": " << q(e.type) << ", \"label\": " << q(e.label) << ", \"plugin\": " << q(e.plugin)
       << ", \"every\": " << e.every << ", \"dead\": " << (e.dead ? "true" : "false") << ", \"contract\": [";
    const Contract c = e.engine->contract();
    for (std::size_t k = 0; k < c.size(); ++k)
      os << (k ? ", " : "") << "{\"access\": " << q(to_string(c[k].access)) << ", \"resource\": " << q(c[k].resource) << "}";
    os << "]}";
  }
  os << "], \"measurements\": [";
  for (std::size_t i = 0; i < sim.measurements.size(); ++i) {
    const MeasurementSlot& m = sim.measurements[i];
    os << (i ? ", " : "") << "{\"type\": " << q(m.type) << ", \"label\": " << q(m.label) << ", \"plugin\": " << q(m.plugin)
       << ", \"series\": [";
    for (std::size_t k = 0; k < m.series.size(); ++k)
      os << (k ? ", " : "") << "{\"name\": " << q(m.series[k].name) << ", \"unit\": " << q(m.series[k].unit)
         << ", \"doc\": " << q(m.series[k].doc) << "}";
    os << "]}";
  }
  os << "], \"writers\": ";
  slots_json(os, sim.writers);
  os << ", \"derived\": [";
  const Report r = sim.derived();
  for (std::size_t i = 0; i < r.items.size(); ++i)
    os << (i ? ", " : "") << "{\"name\": " << q(r.items[i].name) << ", \"value\": " << number(r.items[i].value)
       << ", \"unit\": " << q(r.items[i].unit) << ", \"note\": " << q(r.items[i].note) << "}";
  os << "], \"warnings\": [";
  for (std::size_t i = 0; i < sim.warnings.size(); ++i) os << (i ? ", " : "") << q(sim.warnings[i]);
  os << "], \"output\": " << q(sim.output.file) << "}\n";
  out << os.str();
}

}  // namespace gouge::cli
