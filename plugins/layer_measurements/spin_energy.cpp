#include <cmath>

#include "layer_measurements.hpp"

namespace gouge::layer {

const ParamList& SpinEnergy::params() {
  static const ParamList p = [] {
    ParamList l = Walls::params();
    l.push_back(Param::real("thickness", "m", "out-of-plane thickness t of the disks (for ρ and σ)").def("1 m").above(0));
    l.push_back(Param::string("prefix", "prefix of the series names").def(""));
    return l;
  }();
  return p;
}

SpinEnergy::SpinEnergy(const Params& p, const Scene& s)
    : prefix_(p.str("prefix")),
      walls_(p, s),
      length_(require_period_x(p, s, "wall")),
      thickness_(p.real("thickness")) {}

void SpinEnergy::setup(const Scene& s) { walls_.setup(s); }

std::vector<SeriesSpec> SpinEnergy::series() const {
  return {
      {prefix_ + "mean_spin", "rad/s", "mean |ω| of the layer particles"},
      {prefix_ + "kinetic_energy", "J", "Σ ½ m v² + ½ I ω² over the layer particles (half-step velocities)"},
      {prefix_ + "inertial_number", "",
       "I = γ̇ d̄ / sqrt(σ/ρ), γ̇ = |v̄x wall - v̄x base|/h, σ = |N|/(period_x · t) (NaN if σ = 0)"},
  };
}

void SpinEnergy::sample(const Scene& s, double* out) const {
  const auto& P = s.particles;
  const double* vx = P.col(s.p.vx).data();
  const double* vy = P.col(s.p.vy).data();
  const double* w = P.col(s.p.omega).data();
  const double* m = P.col(s.p.mass).data();
  const double* I = P.col(s.p.inertia).data();
  const double* r = P.col(s.p.radius).data();
  const std::int32_t* g = P.col(s.p.group).data();
  double spin = 0, ke = 0, msum = 0, asum = 0, dsum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!walls_.in_layer(g[i])) continue;
    ++n;
    spin += std::fabs(w[i]);
    ke += 0.5 * m[i] * (vx[i] * vx[i] + vy[i] * vy[i]) + 0.5 * I[i] * w[i] * w[i];
    msum += m[i];
    asum += M_PI * r[i] * r[i];
    dsum += 2.0 * r[i];
  }
  out[0] = n > 0 ? spin / static_cast<double>(n) : kNaN;
  out[1] = ke;
  const WallState ws = walls_.state(s);
  const double h = walls_.thickness(ws);
  const double sigma = std::fabs(walls_.dir() * ws.fy_wall) / (length_ * thickness_);
  if (n == 0 || !(sigma > 0.0) || !(h > 0.0)) {
    out[2] = kNaN;
  } else {
    const double rate = std::fabs(ws.vx_wall - ws.vx_base) / h;
    const double d = dsum / static_cast<double>(n);
    const double rho = msum / (asum * thickness_);
    out[2] = rate * d / std::sqrt(sigma / rho);
  }
}

}  // namespace gouge::layer
