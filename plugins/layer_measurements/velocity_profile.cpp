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
               "(1 - PR)/(1 - 1/B), PR = (Σg)²/(B Σg²) over the B increments g of the normalized profile "
               "from base (0) to wall (1); 1: all shear in one increment"});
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
  // Normalized profile; the increments run 0 (base), non-empty slabs, 1 (wall).
  double prev = 0.0, sg = 0.0, sg2 = 0.0;
  std::size_t incs = 0, filled = 0;
  for (std::size_t k = 0; k < B; ++k) {
    if (count[k] == 0 || vshear == 0.0) {
      out[k] = kNaN;
      continue;
    }
    const double v = (sum[k] / static_cast<double>(count[k]) - ws.vx_base) / vshear;
    out[k] = v;
    const double gk = std::fabs(v - prev);
    sg += gk;
    sg2 += gk * gk;
    ++incs;
    ++filled;
    prev = v;
  }
  if (filled == 0) {
    out[B] = kNaN;
    return;
  }
  const double gk = std::fabs(1.0 - prev);
  sg += gk;
  sg2 += gk * gk;
  ++incs;
  const double nb = static_cast<double>(incs);
  const double pr = sg * sg / (nb * sg2);  // sg >= 1 > 0: the increments span 0 to 1
  out[B] = (1.0 - pr) / (1.0 - 1.0 / nb);
}

}  // namespace gouge::layer
