#include "measurements.hpp"

namespace gouge::basic {

std::int32_t resolve_group(const Params& p, const Scene& s) {
  const std::string& g = p.str("group");
  if (g.empty()) return -1;
  std::int32_t id = s.group_id(g);
  if (id < 0) {
    std::string groups;
    for (const auto& n : s.group_names) groups += " " + n;
    throw p.error("group", "no particle group '" + g + "' in this scene (groups:" + groups + ")");
  }
  return id;
}

const ParamList& KineticEnergy::params() {
  static const ParamList p = {
      Param::string("group", "only particles of this group; empty: all").def(""),
      Param::string("prefix", "prefix of the series names (to measure several groups)").def(""),
  };
  return p;
}

KineticEnergy::KineticEnergy(const Params& p, const Scene& s) : prefix_(p.str("prefix")), group_(resolve_group(p, s)) {}

std::vector<SeriesSpec> KineticEnergy::series() const {
  return {{prefix_ + "kinetic_energy", "J", "translational kinetic energy ½ Σ m v² (leapfrog half-step velocities)"},
          {prefix_ + "rotational_energy", "J", "rotational kinetic energy ½ Σ I ω²"},
          {prefix_ + "momentum_x", "kg m/s", "Σ m vx"},
          {prefix_ + "momentum_y", "kg m/s", "Σ m vy"}};
}

void KineticEnergy::sample(const Scene& s, double* out) const {
  const auto& P = s.particles;
  const double* m = P.col(s.p.mass).data();
  const double* I = P.col(s.p.inertia).data();
  const double* vx = P.col(s.p.vx).data();
  const double* vy = P.col(s.p.vy).data();
  const double* w = P.col(s.p.omega).data();
  const std::int32_t* g = P.col(s.p.group).data();
  double kt = 0, kr = 0, px = 0, py = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (group_ >= 0 && g[i] != group_) continue;
    kt += 0.5 * m[i] * (vx[i] * vx[i] + vy[i] * vy[i]);
    kr += 0.5 * I[i] * w[i] * w[i];
    px += m[i] * vx[i];
    py += m[i] * vy[i];
  }
  out[0] = kt;
  out[1] = kr;
  out[2] = px;
  out[3] = py;
}

}  // namespace gouge::basic
