// A minimal valid plugin for loader tests: one engine that counts its calls
// and publishes the count, so tests can see it really ran. With
// `undeclared_write: true` it also changes the particles' velocities without
// declaring it, and with `undeclared_read: true` it changes them (declared)
// by an amount that depends on their positions (not declared): the contract
// check must catch both.
#include "gouge/engine.hpp"
#include "gouge/plugin.hpp"

namespace {
using namespace gouge;

class CallCounter final : public Engine {
 public:
  static const ParamList& params() {
    static const ParamList p = {Param::integer("increment", "added per call").def("1"),
                                Param::boolean("undeclared_write", "also add 1e-12 m/s to vx, undeclared").def("false"),
                                Param::boolean("undeclared_read", "also add 1e-12 x/s to vx, the read of x undeclared")
                                    .def("false")};
    return p;
  }
  CallCounter(const Params& p, Scene&)
      : inc_(static_cast<double>(p.integer("increment"))),
        nudge_(p.boolean("undeclared_write")),
        read_(p.boolean("undeclared_read")) {}
  Contract contract() const override {
    if (read_) return {{res::velocity, Access::Write}};
    return {};
  }
  void setup(Scene& s) override { q_ = s.publish("call_counter.count", "", "calls so far", "call_counter"); }
  void step(Scene& s) override {
    s.quantities[q_].value += inc_;
    if (nudge_)
      for (double& v : s.particles.col(s.p.vx)) v += 1e-12;
    if (read_) {
      auto& vx = s.particles.col(s.p.vx);
      const auto& x = s.particles.col(s.p.x);
      for (std::size_t i = 0; i < vx.size(); ++i) vx[i] += 1e-12 * x[i];
    }
  }

 private:
  double inc_;
  bool nudge_, read_;
  std::size_t q_ = 0;
};

void register_components(ComponentRegistry& r) { r.add_engine<CallCounter>("call_counter", "counts its calls"); }
}  // namespace

GOUGE_PLUGIN_EXPORT const gouge::PluginInfo* gouge_plugin_info() {
  static const gouge::PluginInfo info = gouge::make_plugin_info("good_test", "1.2.3", "test plugin", &register_components);
  return &info;
}
