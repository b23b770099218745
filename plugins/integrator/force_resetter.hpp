// force_resetter: resets every particle's force and torque to zero at the
// start of a step, so force producers can add to them (YADE's
// ForceResetter). The zeroing is deferred (Scene::force_reset_pending): the
// first engine after it that touches the forces finds them zeroed, or puts
// its sums in their place (Engine::starts_force_sums).
#pragma once

#include "gouge/engine.hpp"

namespace gouge::integrator {

class ForceResetter final : public Engine {
 public:
  static const ParamList& params();
  ForceResetter(const Params&, Scene&) {}
  Contract contract() const override { return {{res::force, Access::Reset}}; }
  void step(Scene& s) override;
};

}  // namespace gouge::integrator
