// force_resetter: zeroes every particle's force and torque at the start of a
// step, so force producers can add to them (YADE's ForceResetter).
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
