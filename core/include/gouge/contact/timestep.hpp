// A law's critical timestep from its contacts' tangent stiffnesses.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "gouge/contact/columns.hpp"
#include "gouge/contact/stiffness.hpp"
#include "gouge/contact/stiffness_view.hpp"
#include "gouge/scene.hpp"

namespace gouge::contact {

// Per particle: dt_i = min(sqrt(m/K_t), sqrt(I/K_r)) with K summed over its
// contacts' tangent stiffnesses kn, ks (YADE's GlobalStiffnessTimeStepper
// convention), and at least `floor(r)` (N/m) per contact of 4 (times
// 1 + ks_ratio for translation), so a loose packing that will densify is
// not given a timestep it cannot keep. `floor(r)`: the normal stiffness of
// a contact with an equal disk of radius r. Called between steps: the
// per-particle sums live in the scene's workspace (three arrays of n doubles
// were 24 B per disk of the run's peak at 1e6 disks).
template <class Floor>
inline double critical_timestep(const Scene& s, const Columns& c, double ks_ratio, Floor&& floor) {
  const auto& P = s.particles;
  const auto& C = s.contacts;
  const std::size_t n = s.size(), m = C.size();
  double* const kx = s.workspace.doubles(3 * n);
  double* const ky = kx + n;
  double* const kr = ky + n;
  std::fill(kx, kx + 3 * n, 0.0);
  const auto& id1 = C.col(s.c.id1);
  const auto& id2 = C.col(s.c.id2);
  const auto& real = C.col(c.real);
  const auto& cnx = C.col(c.nx);
  const auto& cny = C.col(c.ny);
  const StiffnessView k_of(s, StiffnessColumns::of(c.kn, c.ks));
  const auto& r = P.col(s.p.radius);
  for (std::size_t q = 0; q < m; ++q) {
    if (real[q] <= 0) continue;
    const double nx2 = cnx[q] * cnx[q], ny2 = cny[q] * cny[q];
    const double kn = k_of.kn(q), ks = k_of.ks(q);
    for (std::int32_t p : {id1[q], id2[q]}) {
      if (p < 0) continue;
      kx[p] += kn * nx2 + ks * ny2;
      ky[p] += kn * ny2 + ks * nx2;
      kr[p] += ks * r[p] * r[p];
    }
  }
  const auto& mass = P.col(s.p.mass);
  const auto& inertia = P.col(s.p.inertia);
  const auto& dofs = P.col(s.p.dofs);
  double dt = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const double kself = floor(r[i]);
    const double k_floor = 4.0 * kself * (1.0 + ks_ratio);
    if ((dofs[i] & (dof::x | dof::y)) != (dof::x | dof::y))
      dt = std::min(dt, std::sqrt(mass[i] / std::max({kx[i], ky[i], k_floor})));
    if (!(dofs[i] & dof::rz) && ks_ratio > 0.0)
      dt = std::min(dt, std::sqrt(inertia[i] / std::max(kr[i], 4.0 * kself * ks_ratio * r[i] * r[i])));
  }
  return dt;
}

// The linear laws' form: the floor from their stiffness rule.
inline double critical_timestep(const Scene& s, const Columns& c, const Stiffness& k) {
  return critical_timestep(s, c, k.ks_ratio, [&](double r) { return k.self(r); });
}

}  // namespace gouge::contact
