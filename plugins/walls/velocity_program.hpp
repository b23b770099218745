// A shear velocity program: segments of constant velocity, each lasting a
// duration, a wall displacement or a shear strain. Velocity 0 is a hold, so
// constant-velocity shear, velocity steps and slide-hold-slide are one
// mechanism.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "gouge/params.hpp"

namespace gouge::walls {

struct Segment {
  double velocity = 0;  // m/s
  enum class Until { Duration, Displacement, Strain, Forever } until = Until::Forever;
  double amount = 0;    // s, m, or strain
};

class VelocityProgram {
 public:
  static ParamList segment_params();
  VelocityProgram() = default;
  explicit VelocityProgram(const std::vector<Params>& segments);

  bool done() const { return index_ >= segments_.size(); }
  double velocity() const { return done() ? 0.0 : segments_[index_].velocity; }
  std::size_t index() const { return index_; }
  std::size_t size() const { return segments_.size(); }
  const std::vector<Segment>& segments() const { return segments_; }

  // After a step of `dt` in which the wall moved `dx`; `h0` converts
  // displacement to strain. Moves to the next segment when this one is over.
  void advance(double dt, double dx, double h0);

  // Fraction of the program done: finished segments plus the fraction of the
  // current one (the last, open-ended segment counts as not started).
  double fraction(double h0) const;

  // State for checkpoints.
  std::vector<double> state() const { return {static_cast<double>(index_), elapsed_, displaced_}; }
  void set_state(const std::vector<double>& s);

 private:
  std::vector<Segment> segments_;
  std::size_t index_ = 0;
  double elapsed_ = 0, displaced_ = 0;  // within the current segment
};

}  // namespace gouge::walls
