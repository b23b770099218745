// newton: the leapfrog integrator of YADE's NewtonIntegrator, reduced to 2D
// (docs/formulation.md, ../shared design notes):
//
//   a = F/m;  a <- a (1 - λ sign(a (v + dt a / 2)))   (Cundall local damping, per DOF)
//   v <- v + dt a;  x <- x + dt v
//
// and the same about z with T/I, λ_rot and ω. A blocked DOF gets no
// acceleration and keeps the velocity it was given (that is how
// velocity-driven walls move). sign(0) = 0.
#pragma once

#include "gouge/engine.hpp"

namespace gouge::integrator {

class Newton final : public Engine {
 public:
  static const ParamList& params();
  Newton(const Params& p, Scene&);
  Contract contract() const override;
  void step(Scene& s) override;
  void report(const Scene& s, Report& r) const override;

 private:
  double damping_;
  double rot_damping_;
};

}  // namespace gouge::integrator
