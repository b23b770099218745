// Dieterich-Ruina rate-and-state friction for one contact, regularised for
// V -> 0 (the arcsinh form of Rice & Ben-Zion / Lapusta):
//
//   µ(V, θ) = a asinh( V/(2 V0) · exp(Ψ/a) ),  Ψ = µ0 + b ln(V0 θ / Dc)
//           ≈ µ0 + a ln(V/V0) + b ln(V0 θ/Dc)   for V >> V0 exp(-Ψ/a)
//
// with the aging law dθ/dt = 1 - Vθ/Dc or the slip law
// dθ/dt = -(Vθ/Dc) ln(Vθ/Dc). For V constant over a step both have exact
// solutions, used here, so the state is integrated stably for any dt.
#pragma once

#include <cmath>

namespace gouge::rsf {

struct Law {
  double mu0, a, b, v0, dc;
  bool slip_law = false;

  double psi(double theta) const { return mu0 + b * std::log(v0 * theta / dc); }
  double mu(double v, double theta) const { return a * std::asinh(v / (2 * v0) * std::exp(psi(theta) / a)); }
  // The slip rate at which the contact has friction µ (the inverse of mu()).
  double rate(double mu_value, double theta) const { return 2 * v0 * std::sinh(mu_value / a) * std::exp(-psi(theta) / a); }
  // µ at steady state, θ = Dc/V.
  double steady_mu(double v) const { return mu(v, dc / v); }

  // θ after time h at constant slip rate v (exact).
  double evolve(double theta, double v, double h) const {
    if (!(v > 0)) return slip_law ? theta : theta + h;
    const double x = v * h / dc;
    if (slip_law) {
      const double phi = std::log(v * theta / dc);
      return dc / v * std::exp(phi * std::exp(-x));
    }
    return theta + (dc / v - theta) * (-std::expm1(-x));
  }
};

}  // namespace gouge::rsf
