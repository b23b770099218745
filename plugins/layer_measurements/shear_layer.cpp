#include <cmath>

#include "layer_measurements.hpp"

namespace gouge::layer {

const ParamList& ShearLayer::params() {
  static const ParamList p = [] {
    ParamList l = Walls::params();
    l.push_back(Param::real("thickness", "m", "out-of-plane thickness t: stress = force / (period_x · t)").def("1 m").above(0));
    l.push_back(Param::string("prefix", "prefix of the series names (to measure several layers)").def(""));
    return l;
  }();
  return p;
}

ShearLayer::ShearLayer(const Params& p, const Scene& s)
    : prefix_(p.str("prefix")),
      walls_(p, s),
      length_(require_period_x(p, s, "wall")),
      thickness_(p.real("thickness")) {}

void ShearLayer::setup(const Scene& s) { walls_.setup(s); }

std::vector<SeriesSpec> ShearLayer::series() const {
  return {
      {prefix_ + "friction", "", "shear over normal force on the moving wall, -Fx/N, N = dir·Fy (NaN if N = 0)"},
      {prefix_ + "friction_bottom", "", "shear over normal force on the base, Fx/N, N = -dir·Fy (NaN if N = 0)"},
      {prefix_ + "normal_stress", "Pa", "normal force on the moving wall / (period_x · t), compression > 0"},
      {prefix_ + "shear_stress", "Pa", "shear force of the layer resisting the wall / (period_x · t)"},
      {prefix_ + "layer_thickness", "m", "h: distance between the wall surfaces (centre lines minus mean radii)"},
      {prefix_ + "volume_strain", "", "(h - h0)/h0: 2D volume strain = thickness strain at fixed period; dilation > 0"},
      {prefix_ + "shear_strain", "", "displacement of the wall's mean x since the start / h0"},
      {prefix_ + "porosity", "", "1 - area of layer disks centred between the wall surfaces / (period_x · h)"},
  };
}

void ShearLayer::sample(const Scene& s, double* out) const {
  const WallState w = walls_.state(s);
  const double dir = walls_.dir();
  const double h = walls_.thickness(w);
  const double area = length_ * thickness_;
  const double N = dir * w.fy_wall, Nb = -dir * w.fy_base;
  out[0] = N != 0.0 ? -kShearSign * w.fx_wall / N : kNaN;
  out[1] = Nb != 0.0 ? kShearSign * w.fx_base / Nb : kNaN;
  out[2] = N / area;
  out[3] = -kShearSign * w.fx_wall / area;
  out[4] = h;
  out[5] = (h - walls_.h0()) / walls_.h0();
  out[6] = (w.x_wall - walls_.x0()) / walls_.h0();

  const double yb = walls_.base_surface(w), yw = walls_.wall_surface(w);
  const double lo = std::fmin(yb, yw), hi = std::fmax(yb, yw);
  const auto& P = s.particles;
  const double* y = P.col(s.p.y).data();
  const double* r = P.col(s.p.radius).data();
  const std::int32_t* g = P.col(s.p.group).data();
  double solid = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (walls_.in_layer(g[i]) && y[i] >= lo && y[i] <= hi) solid += M_PI * r[i] * r[i];
  out[7] = h > 0.0 ? 1.0 - solid / (length_ * h) : kNaN;
}

}  // namespace gouge::layer
