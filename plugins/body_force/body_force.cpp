// body_force: adds a uniform acceleration field (gravity) and/or a constant
// force to every particle of a group, each step. It publishes the work it has
// done, for energy balances.
#include <cmath>

#include "gouge/checkpoint.hpp"
#include "gouge/engine.hpp"
#include "gouge/plugin.hpp"

namespace {
using namespace gouge;

class BodyForce final : public Engine {
 public:
  static const ParamList& params() {
    static const ParamList p = {
        Param::vec2("acceleration", "m/s^2", "acceleration field, e.g. gravity [0 m/s^2, -9.81 m/s^2]").def("[0 m/s^2, 0 m/s^2]"),
        Param::vec2("force", "N", "constant force added to each particle").def("[0 N, 0 N]"),
        Param::string("group", "only particles of this group; empty: all").def(""),
    };
    return p;
  }
  BodyForce(const Params& p, Scene& s) : acc_(p.vec2("acceleration")), force_(p.vec2("force")) {
    group_name_ = p.str("group");
    if (!group_name_.empty() && s.group_id(group_name_) < 0) {
      std::string groups;
      for (const auto& g : s.group_names) groups += " " + g;
      throw p.error("group", "no particle group '" + group_name_ + "' in this scene (groups:" + groups + ")");
    }
    group_ = group_name_.empty() ? -1 : s.group_id(group_name_);
    work_q_ = s.publish(p.label() + ".work", "J", "work done by the body force since the start", p.label());
  }
  Contract contract() const override {
    return {{res::force, Access::Accumulate}, {res::mass, Access::Read}, {res::velocity, Access::Read}};
  }
  void step(Scene& s) override {
    auto& P = s.particles;
    const std::size_t n = P.size();
    double* fx = P.col(s.p.fx).data();
    double* fy = P.col(s.p.fy).data();
    const double* m = P.col(s.p.mass).data();
    const double* vx = P.col(s.p.vx).data();
    const double* vy = P.col(s.p.vy).data();
    const std::int32_t* g = P.col(s.p.group).data();
    double power = 0.0;
    // Serial on purpose: the work sum must not depend on the thread count.
    for (std::size_t i = 0; i < n; ++i) {
      if (group_ >= 0 && g[i] != group_) continue;
      const double ax = m[i] * acc_[0] + force_[0], ay = m[i] * acc_[1] + force_[1];
      fx[i] += ax;
      fy[i] += ay;
      power += ax * vx[i] + ay * vy[i];
    }
    s.quantities[work_q_].value += power * s.dt;
  }

 private:
  std::array<double, 2> acc_, force_;
  std::string group_name_;
  std::int32_t group_ = -1;
  std::size_t work_q_ = 0;
};

void register_components(ComponentRegistry& r) {
  r.add_engine<BodyForce>("body_force", "uniform acceleration (gravity) and/or constant force on a group");
}
}  // namespace

GOUGE_PLUGIN_EXPORT const gouge::PluginInfo* gouge_plugin_info() {
  static const gouge::PluginInfo info =
      gouge::make_plugin_info("body_force", "0.1.0", "body forces: gravity and constant forces", &register_components);
  return &info;
}
