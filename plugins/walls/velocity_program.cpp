#include "velocity_program.hpp"

#include <cmath>

#include "gouge/error.hpp"

namespace gouge::walls {

ParamList VelocityProgram::segment_params() {
  return {
      Param::real("velocity", "m/s", "shear velocity of the wall along +x; 0 is a hold"),
      Param::real("duration", "s", "segment length in time").opt().above(0),
      Param::real("displacement", "m", "segment length in wall displacement").opt().above(0),
      Param::real("strain", "", "segment length in shear strain (displacement / initial layer thickness)").opt().above(0),
      Param::real("ramp", "s", "reach the velocity linearly from the previous segment's (the first segment: from rest, "
                  "or from the wall's velocity at a branch point) over this time; 0: at once")
          .def("0 s").at_least(0),
  };
}

VelocityProgram::VelocityProgram(const std::vector<Params>& segs) {
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const Params& p = segs[i];
    Segment s;
    s.velocity = p.real("velocity");
    int given = 0;
    if (p.has("duration")) {
      s.until = Segment::Until::Duration;
      s.amount = p.real("duration");
      ++given;
    }
    if (p.has("displacement")) {
      s.until = Segment::Until::Displacement;
      s.amount = p.real("displacement");
      ++given;
    }
    if (p.has("strain")) {
      s.until = Segment::Until::Strain;
      s.amount = p.real("strain");
      ++given;
    }
    if (given > 1) throw p.error("velocity", "give one of duration, displacement or strain per segment");
    s.ramp = p.real("ramp");
    if (s.until == Segment::Until::Duration && s.ramp > s.amount)
      throw p.error("ramp", "the ramp (" + std::to_string(s.ramp) + " s) is longer than the segment's duration (" +
                                std::to_string(s.amount) + " s)");
    if (given == 0 && i + 1 != segs.size())
      throw p.error("velocity", "only the last segment may run forever (no duration, displacement or strain)");
    if ((s.until == Segment::Until::Displacement || s.until == Segment::Until::Strain) && !(s.velocity > 0))
      throw p.error("velocity", "a segment measured in displacement or strain needs a positive velocity");
    segments_.push_back(s);
  }
}

double VelocityProgram::velocity() const {
  if (done()) return 0.0;
  const Segment& s = segments_[index_];
  if (!(s.ramp > 0) || elapsed_ >= s.ramp) return s.velocity;
  const double from = index_ == 0 ? v_initial_ : segments_[index_ - 1].velocity;
  return from + (s.velocity - from) * (elapsed_ / s.ramp);
}

void VelocityProgram::advance(double dt, double dx, double h0) {
  if (done()) return;
  elapsed_ += dt;
  displaced_ += dx;
  const Segment& s = segments_[index_];
  bool over = false;
  // A relative tolerance so round-off in the sums cannot add a step.
  switch (s.until) {
    case Segment::Until::Duration: over = elapsed_ >= s.amount * (1 - 1e-12); break;
    case Segment::Until::Displacement: over = displaced_ >= s.amount * (1 - 1e-12); break;
    case Segment::Until::Strain: over = displaced_ / h0 >= s.amount * (1 - 1e-12); break;
    case Segment::Until::Forever: break;
  }
  if (over) {
    ++index_;
    elapsed_ = displaced_ = 0;
  }
}

double VelocityProgram::fraction(double h0) const {
  if (segments_.empty()) return 1.0;
  if (done()) return 1.0;
  const Segment& s = segments_[index_];
  double f = 0.0;
  switch (s.until) {
    case Segment::Until::Duration: f = elapsed_ / s.amount; break;
    case Segment::Until::Displacement: f = displaced_ / s.amount; break;
    case Segment::Until::Strain: f = h0 > 0 ? displaced_ / h0 / s.amount : 0.0; break;
    case Segment::Until::Forever: f = 0.0; break;
  }
  return (static_cast<double>(index_) + std::min(1.0, f)) / static_cast<double>(segments_.size());
}

void VelocityProgram::set_state(const std::vector<double>& s) {
  // Checkpoints before the ramp option have three entries (no ramp: the
  // initial velocity never matters).
  if (s.size() != 3 && s.size() != 4) throw Error("bad velocity program state in checkpoint");
  index_ = static_cast<std::size_t>(s[0]);
  elapsed_ = s[1];
  displaced_ = s[2];
  v_initial_ = s.size() == 4 ? s[3] : 0.0;
}

}  // namespace gouge::walls
