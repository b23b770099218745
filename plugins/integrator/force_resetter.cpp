#include "force_resetter.hpp"


namespace gouge::integrator {

const ParamList& ForceResetter::params() {
  static const ParamList p = {};
  return p;
}

// The reset is deferred (Scene::force_reset_pending): the force reduction of
// a contact law that starts the sums (cundall_strack) assigns where it would
// add, and saves a pass over the forces (at 1e6 disks, 4 % of a step: 24 B
// per particle written, and read back by the reduction); before any other
// engine that touches the forces the core zeroes them (Scene::zero_forces).
void ForceResetter::step(Scene& s) { s.force_reset_pending = true; }

}  // namespace gouge::integrator
