// The contract check (`gouge check SCENE --contracts N`): runs N steps with
// a hash of every column of the scene taken before and after each engine,
// and reports each change that the engine's contract does not declare (a
// Write, Accumulate or Reset of the resource the column belongs to). The
// load-time order check (engine_order.cpp) trusts the contracts; this is
// what keeps them truthful. An undeclared read changes nothing that a hash
// can see, so reads are found by their effect: before each engine's step the
// state is saved (the scene, and the engine's own through save_state), and
// for every resource the engine does not declare at all, the engine steps
// again from that state with the resource's columns nudged (reals by 1e-9 of
// their scale, 0/1 flags flipped); if anything else it produces differs from
// its real step, it read the resource. Structure is never nudged (the pairs'
// ids and images, uid, group, dofs).
//
// Which resource a column belongs to (resource_of): the core columns map to
// the core resources (x, y, theta: particle.position, ...); a particle's
// row order (the uid column's order) is particle.order; the contact law's
// columns to contact.state (real), contact.force (nx, ny, fn, fs_*, f_*,
// torque*), contact.stiffness (kn, ks), contact.slip (slip); any other
// column `c` of the contact table to contact.<c> and of the particle table
// to particle.<c>. Flat walls: flat_wall.position, flat_wall.force. An
// engine that writes `contacts` (the collider) may change every contact
// column: a rebuild carries the history of the pairs it keeps.
#pragma once

#include <string>
#include <vector>

#include "gouge/simulation.hpp"

namespace gouge {

// The resource a column of the particle or contact table belongs to.
std::string resource_of(const Table& t, const std::string& column);

struct ContractViolation {
  std::int64_t step;
  std::string engine, resource, what;  // what: "column vx of particles", ...
  bool read = false;  // an undeclared read (`what` is what the nudge changed), not a write
};

// Runs `steps` steps of `sim` (fewer if it finishes), each engine between
// two hashes of the state and, with `reads`, probed for undeclared reads;
// returns every undeclared write and read, once per engine and resource.
std::vector<ContractViolation> check_contracts(Simulation& sim, std::int64_t steps, bool reads = true);

}  // namespace gouge
