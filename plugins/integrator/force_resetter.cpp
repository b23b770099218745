#include "force_resetter.hpp"


namespace gouge::integrator {

const ParamList& ForceResetter::params() {
  static const ParamList p = {};
  return p;
}

// The reset is deferred (Scene::force_reset_pending): the force reduction of
// a contact law that starts the sums (cundall_strack) assigns where it would
// add, which saves a pass over the forces (24 B per particle written; at 1e6
// disks 2 % of a step); before any other engine that touches the forces the
// core zeroes them (Scene::zero_forces).
void ForceResetter::step(Scene& s) { s.force_reset_pending = true; }

}  // namespace gouge::integrator
