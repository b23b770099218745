#include "force_resetter.hpp"

#include "gouge/reduce.hpp"

namespace gouge::integrator {

const ParamList& ForceResetter::params() {
  static const ParamList p = {};
  return p;
}

// In parallel from worth_threads_light's size on (8192 particles by
// default), split as the force reduction and the integrator split the
// particles (static, by row), so that each thread zeroes the rows it then
// sums into and integrates. Serial in a two-thread run, the fills pulled
// the other core's lines across: at 1e4 disks 29 µs a step against 6 µs in
// a one-thread run; in parallel 9 µs, the step 0.959x (interleaved A/B, 11
// rounds, same bits). At 2e3 disks in parallel they were no faster.
void ForceResetter::step(Scene& s) {
  auto& P = s.particles;
  double* fx = P.col(s.p.fx).data();
  double* fy = P.col(s.p.fy).data();
  double* tq = P.col(s.p.torque).data();
  const std::size_t n = P.size();
#pragma omp parallel for schedule(static) if (worth_threads_light(n))
  for (std::size_t i = 0; i < n; ++i) {
    fx[i] = 0.0;
    fy[i] = 0.0;
    tq[i] = 0.0;
  }
}

}  // namespace gouge::integrator
