#include "measurements.hpp"

namespace gouge::basic {

const ParamList& Probe::params() {
  static const ParamList p = {
      Param::integer("particle", "the particle to follow: its uid (its row when the scene was built)").at_least(0),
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
  const auto& uid = P.col(s.p.uid);
  // The collider may have re-sorted the rows: find the particle again.
  if (row_generation_ != s.particles_generation || uid[row_] != static_cast<std::int32_t>(index_)) {
    for (std::size_t i = 0; i < uid.size(); ++i)
      if (uid[i] == static_cast<std::int32_t>(index_)) row_ = i;
    row_generation_ = s.particles_generation;
  }
  const std::size_t i = row_;
  out[0] = P.col(s.p.x)[i];
  out[1] = P.col(s.p.y)[i];
  out[2] = P.col(s.p.vx)[i];
  out[3] = P.col(s.p.vy)[i];
  out[4] = P.col(s.p.omega)[i];
  out[5] = P.col(s.p.theta)[i];
}

}  // namespace gouge::basic
