// A shear velocity program: segments of constant velocity, each lasting a
// duration, a wall displacement or a shear strain. Velocity 0 is a hold, so
// constant-velocity shear, velocity steps and slide-hold-slide are one
// mechanism. A segment may reach its velocity by a linear ramp over its
// first `ramp` seconds instead of at once: a sudden change of the wall
// velocity by dV radiates a shear wave whose stress jump is the layer's
// impedance times dV (rho c dV, large in a density-scaled layer); a ramp
// longer than the wave's transit time across the layer keeps the change
// quasi-static (docs/reproduction.md, Figures 5-6).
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
  double ramp = 0;      // s: the velocity goes linearly from the previous one over this time
};

class VelocityProgram {
 public:
  static ParamList segment_params();
  VelocityProgram() = default;
  explicit VelocityProgram(const std::vector<Params>& segments);

  bool done() const { return index_ >= segments_.size(); }
  // The velocity for the step that starts now (ramped segments: the linear
  // ramp evaluated at the step's start, so the first step of a ramp keeps
  // the previous velocity and the velocity is continuous).
  double velocity() const;
  // The velocity the first segment ramps from: 0 at the start of a run (the
  // wall starts from rest), the wall's velocity at the branch point in a
  // branched run.
  void set_initial_velocity(double v) { v_initial_ = v; }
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
  std::vector<double> state() const { return {static_cast<double>(index_), elapsed_, displaced_, v_initial_}; }
  void set_state(const std::vector<double>& s);

 private:
  std::vector<Segment> segments_;
  std::size_t index_ = 0;
  double elapsed_ = 0, displaced_ = 0;  // within the current segment
  double v_initial_ = 0;                // what the first segment ramps from
};

}  // namespace gouge::walls
