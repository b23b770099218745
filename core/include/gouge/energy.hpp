// Energy sums shared by the core's stability guard and the measurements
// (energy_balance), so the two can never disagree on what "kinetic" means.
#pragma once

#include "gouge/reduce.hpp"
#include "gouge/scene.hpp"

namespace gouge {

// ½ m v² of particles with free translation + ½ I ω² of free rotation, summed
// in row order (the same bits for any thread count). Driven particles
// (blocked DOFs) are left out: their imposed motion is work, not energy of
// the assembly.
inline double free_kinetic_energy(const Scene& s) {
  const auto& P = s.particles;
  const double* vx = P.col(s.p.vx).data();
  const double* vy = P.col(s.p.vy).data();
  const double* w = P.col(s.p.omega).data();
  const double* m = P.col(s.p.mass).data();
  const double* I = P.col(s.p.inertia).data();
  const std::int32_t* dofs = P.col(s.p.dofs).data();
  return fixed_order_sum(P.size(), [&](std::size_t i) {
    double e = 0.0;
    if (dof::translation_free(dofs[i])) e += 0.5 * m[i] * (vx[i] * vx[i] + vy[i] * vy[i]);
    if (!(dofs[i] & dof::rz)) e += 0.5 * I[i] * w[i] * w[i];
    return e;
  });
}

}  // namespace gouge
