// A minimal valid plugin for loader tests: one engine that counts its calls
// and publishes the count, so tests can see it really ran.
#include "gouge/engine.hpp"
#include "gouge/plugin.hpp"

namespace {
using namespace gouge;

class CallCounter final : public Engine {
 public:
  static const ParamList& params() {
    static const ParamList p = {Param::integer("increment", "added per call").def("1")};
    return p;
  }
  CallCounter(const Params& p, Scene&) : inc_(static_cast<double>(p.integer("increment"))) {}
  Contract contract() const override { return {}; }
  void setup(Scene& s) override { q_ = s.publish("call_counter.count", "", "calls so far", "call_counter"); }
  void step(Scene& s) override { s.quantities[q_].value += inc_; }

 private:
  double inc_;
  std::size_t q_ = 0;
};

void register_components(ComponentRegistry& r) { r.add_engine<CallCounter>("call_counter", "counts its calls"); }
}  // namespace

GOUGE_PLUGIN_EXPORT const gouge::PluginInfo* gouge_plugin_info() {
  static const gouge::PluginInfo info = gouge::make_plugin_info("good_test", "1.2.3", "test plugin", &register_components);
  return &info;
}
