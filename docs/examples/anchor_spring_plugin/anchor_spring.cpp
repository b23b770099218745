// anchor_spring: an example gouge plugin. Each particle of a group is tied to
// the point where it started by a linear spring, F = -k (x - x0). A free disk
// on such a spring oscillates with period T = 2π sqrt(m/k), which the test of
// this example checks.
//
// Everything a plugin needs is here:
//   1. a component class with a static parameter list and a (Params, Scene) constructor,
//   2. its contract (what it reads and writes each step), checked at load,
//   3. its own particle columns (here the anchor points), added in the constructor,
//   4. step(), working on whole columns (no lookups per particle),
//   5. the one extern "C" entry point returning the versioned plugin description.
#include "gouge/checkpoint.hpp"
#include "gouge/engine.hpp"
#include "gouge/plugin.hpp"

namespace {
using namespace gouge;

class AnchorSpring final : public Engine {
 public:
  // One declaration per parameter: name, type, unit, default, bounds, doc.
  static const ParamList& params() {
    static const ParamList p = {
        Param::real("stiffness", "N/m", "spring stiffness k").above(0),
        Param::string("group", "particles tied to their start point; empty: all").def(""),
    };
    return p;
  }

  AnchorSpring(const Params& p, Scene& s) : k_(p.real("stiffness")) {
    const std::string& g = p.str("group");
    if (!g.empty() && s.group_id(g) < 0) throw p.error("group", "no particle group '" + g + "'");
    group_ = g.empty() ? -1 : s.group_id(g);
    // Plugin columns are added in the constructor, so engines earlier in the
    // list can find them in their setup(); only scenes using this plugin
    // carry them, and checkpoints store them.
    auto& P = s.particles;
    ax_ = P.add<double>({"anchor_x", ColumnType::Real, "m", "anchor point x of anchor_spring"});
    ay_ = P.add<double>({"anchor_y", ColumnType::Real, "m", "anchor point y of anchor_spring"});
  }

  // Adds to forces (so a force_resetter must come before) and reads positions.
  Contract contract() const override { return {{res::force, Access::Accumulate}, {res::position, Access::Read}}; }

  // setup() runs once, after every engine is constructed and before step 0;
  // on --resume the checkpoint then overwrites the anchors with its own.
  void setup(Scene& s) override {
    auto& P = s.particles;
    P.col(ax_) = P.col(s.p.x);
    P.col(ay_) = P.col(s.p.y);
  }

  void step(Scene& s) override {
    auto& P = s.particles;
    const double* x = P.col(s.p.x).data();
    const double* y = P.col(s.p.y).data();
    const double* x0 = P.col(ax_).data();
    const double* y0 = P.col(ay_).data();
    const std::int32_t* g = P.col(s.p.group).data();
    double* fx = P.col(s.p.fx).data();
    double* fy = P.col(s.p.fy).data();
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (group_ >= 0 && g[i] != group_) continue;
      fx[i] -= k_ * (x[i] - x0[i]);
      fy[i] -= k_ * (y[i] - y0[i]);
    }
  }

  // Printed at start and stored in /derived of the output.
  void report(const Scene&, Report& r) const override { r.add("anchor_stiffness", k_, "N/m", "anchor_spring k"); }

 private:
  double k_;
  std::int32_t group_ = -1;
  ColumnId<double> ax_, ay_;
};

void register_components(ComponentRegistry& r) {
  r.add_engine<AnchorSpring>("anchor_spring", "ties particles to their start points with linear springs");
}
}  // namespace

// The entry point: make_plugin_info() stamps the ABI version and compiler ABI
// of the headers this file was compiled with; the loader refuses a mismatch.
GOUGE_PLUGIN_EXPORT const gouge::PluginInfo* gouge_plugin_info() {
  static const gouge::PluginInfo info = gouge::make_plugin_info(
      "anchor_spring", "1.0.0", "example out-of-tree plugin: particles on springs", &register_components);
  return &info;
}
