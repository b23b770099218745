#include "measurements.hpp"

namespace gouge::basic {

const ParamList& Probe::params() {
  static const ParamList p = {
      Param::integer("particle", "row index of the particle to follow").at_least(0),
      Param::string("prefix", "prefix of the series names; default: p<index>_").def(""),
  };
  return p;
}

Probe::Probe(const Params& p, const Scene& s) : index_(static_cast<std::size_t>(p.integer("particle"))) {
  if (index_ >= s.size())
    throw p.error("particle", "particle " + std::to_string(index_) + " does not exist (the scene has " +
                                  std::to_string(s.size()) + ")");
  prefix_ = p.str("prefix").empty() ? "p" + std::to_string(index_) + "_" : p.str("prefix");
}

std::vector<SeriesSpec> Probe::series() const {
  return {{prefix_ + "x", "m", "position x"},        {prefix_ + "y", "m", "position y"},
          {prefix_ + "vx", "m/s", "velocity x"},     {prefix_ + "vy", "m/s", "velocity y"},
          {prefix_ + "omega", "rad/s", "angular velocity"}, {prefix_ + "theta", "rad", "rotation"}};
}

void Probe::sample(const Scene& s, double* out) const {
  const auto& P = s.particles;
  out[0] = P.col(s.p.x)[index_];
  out[1] = P.col(s.p.y)[index_];
  out[2] = P.col(s.p.vx)[index_];
  out[3] = P.col(s.p.vy)[index_];
  out[4] = P.col(s.p.omega)[index_];
  out[5] = P.col(s.p.theta)[index_];
}

}  // namespace gouge::basic
