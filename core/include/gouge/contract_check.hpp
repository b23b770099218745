// The contract check (`gouge check SCENE --contracts N`): runs N steps with
// a hash of every column of the scene taken before and after each engine,
// and reports each change that the engine's contract does not declare (a
// Write, Accumulate or Reset of the resource the column belongs to). The
// load-time order check (engine_order.cpp) trusts the contracts; this is
// what keeps them truthful. Reads are not checked: an undeclared read
// changes nothing that a hash can see.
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
};

// Runs `steps` steps of `sim` (fewer if it finishes), each engine between
// two hashes of the state; returns every undeclared write, once per engine
// and resource.
std::vector<ContractViolation> check_contracts(Simulation& sim, std::int64_t steps);

}  // namespace gouge
