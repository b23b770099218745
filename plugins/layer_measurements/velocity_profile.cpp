#include <algorithm>
#include <cmath>
#include <cstdio>

#include "layer_measurements.hpp"

namespace gouge::layer {

const ParamList& VelocityProfile::params() {
  static const ParamList p = [] {
    ParamList l = Walls::params();
    l.push_back(Param::integer("bins", "number of slabs of equal height between the base and wall surfaces")
                    .def("10")
                    .bounds(2, 100));
    l.push_back(Param::string("prefix", "prefix of the series names").def(""));
    return l;
  }();
  return p;
}

VelocityProfile::VelocityProfile(const Params& p, const Scene& s)
    : prefix_(p.str("prefix")), walls_(p, s), bins_(static_cast<std::size_t>(p.integer("bins"))) {}

void VelocityProfile::setup(const Scene& s) { walls_.setup(s); }

std::vector<SeriesSpec> VelocityProfile::series() const {
  std::vector<SeriesSpec> v;
  for (std::size_t k = 0; k < bins_; ++k) {
    char name[24];
    std::snprintf(name, sizeof name, "%02zu", k);
    v.push_back({prefix_ + "vprofile_" + name, "",
                 "slab " + std::to_string(k) + " of " + std::to_string(bins_) +
                     " from the base: (mean vx of its layer particles - base vx)/(wall vx - base vx)"});
  }
  v.push_back({prefix_ + "localization", "",
               "(1 - PR)/(1 - 1/B) clipped to [0, 1], PR = (Σ g Δu)²/Σ g² Δu over the shear rates g of the "
               "normalized profile between slab centres, base (0) and wall (1): 0 uniform shear, 1 one slab"});
  return v;
}

void VelocityProfile::sample(const Scene& s, double* out) const {
  const WallState ws = walls_.state(s);
  const double h = walls_.thickness(ws);
  const double yb = walls_.base_surface(ws), dir = walls_.dir();
  const double vshear = ws.vx_wall - ws.vx_base;
  const auto& P = s.particles;
  const double* y = P.col(s.p.y).data();
  const double* vx = P.col(s.p.vx).data();
  const std::int32_t* g = P.col(s.p.group).data();
  const std::size_t B = bins_;
  std::vector<double> sum(B, 0.0);
  std::vector<std::size_t> count(B, 0);
  if (h > 0.0) {
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (!walls_.in_layer(g[i])) continue;
      const double u = dir * (y[i] - yb) / h;
      if (!(u >= 0.0 && u <= 1.0)) continue;
      const std::size_t k = std::min(B - 1, static_cast<std::size_t>(u * static_cast<double>(B)));
      sum[k] += vx[i];
      ++count[k];
    }
  }
  // Normalized profile, sampled at slab centres u_k = (k + 1/2)/B between
  // the base (u = 0, v = 0) and the wall (u = 1, v = 1). Shear rate of each
  // interval g_i = |Δv|/Δu; participation ratio over the height
  // PR = (Σ g_i Δu_i)² / Σ g_i² Δu_i: 1 for uniform shear, Δu for all the
  // shear in one interval. localization = (1 - PR)/(1 - 1/B), clipped to [0, 1].
  double prev_v = 0.0, prev_u = 0.0, s1 = 0.0, s2 = 0.0;
  std::size_t filled = 0;
  auto interval = [&](double u, double v) {
    const double du = u - prev_u;
    if (du > 0.0) {
      const double rate = std::fabs(v - prev_v) / du;
      s1 += rate * du;
      s2 += rate * rate * du;
    }
    prev_u = u;
    prev_v = v;
  };
  for (std::size_t k = 0; k < B; ++k) {
    if (count[k] == 0 || vshear == 0.0) {
      out[k] = kNaN;
      continue;
    }
    const double v = (sum[k] / static_cast<double>(count[k]) - ws.vx_base) / vshear;
    out[k] = v;
    ++filled;
    interval((static_cast<double>(k) + 0.5) / static_cast<double>(B), v);
  }
  if (filled == 0) {
    out[B] = kNaN;
    return;
  }
  interval(1.0, 1.0);
  const double pr = s2 > 0.0 ? s1 * s1 / s2 : 1.0;
  const double loc = (1.0 - pr) / (1.0 - 1.0 / static_cast<double>(B));
  out[B] = std::clamp(loc, 0.0, 1.0);
}

}  // namespace gouge::layer
