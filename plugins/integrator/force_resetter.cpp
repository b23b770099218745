#include "force_resetter.hpp"

#include <algorithm>

namespace gouge::integrator {

const ParamList& ForceResetter::params() {
  static const ParamList p = {};
  return p;
}

void ForceResetter::step(Scene& s) {
  auto& P = s.particles;
  std::fill(P.col(s.p.fx).begin(), P.col(s.p.fx).end(), 0.0);
  std::fill(P.col(s.p.fy).begin(), P.col(s.p.fy).end(), 0.0);
  std::fill(P.col(s.p.torque).begin(), P.col(s.p.torque).end(), 0.0);
}

}  // namespace gouge::integrator
