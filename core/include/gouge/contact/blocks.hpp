// The loop over contacts in fixed blocks, with this step's energies summed
// per block and the blocks summed in order: the same bits for any number of
// threads.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "gouge/error.hpp"
#include "gouge/reduce.hpp"
#include "gouge/team.hpp"

namespace gouge::contact {

// This step's energies, summed over contacts (J).
struct EnergySums {
  double friction = 0.0;  // slip times the shear force after it
  double viscous = 0.0;   // the normal dashpot's dissipation
  double onset = 0.0;     // ½ kn δ² of the contacts that formed this step
};

// Calls block(lo, hi, sums) for fixed blocks [lo, hi) of kContactBlock rows
// covering [0, m), the blocks in parallel, each adding its energies to its
// own sums, and adds the block sums in block order: the sums have the same
// bits for any number of threads. The energies never go through per-contact
// columns (memory traffic the loop does not need).
inline constexpr std::size_t kContactBlock = 512;
inline std::size_t contact_blocks(std::size_t m) { return (m + kContactBlock - 1) / kContactBlock; }
// In a team (team.hpp) the blocks are shared out and `partial` is shared:
// size it to contact_blocks(m) beforehand, in a single. Every thread
// returns the same total.
template <class Block>
EnergySums for_each_block(std::size_t m, std::vector<EnergySums>& partial, Block&& block) {
  const std::size_t blocks = contact_blocks(m);
  if (!team::here()) partial.resize(blocks);
  if (partial.size() < blocks) throw Error("contact::for_each_block in a team: the block sums were not sized");
  EnergySums* part = partial.data();
  team::for_each(blocks, worth_threads(m), [&](std::size_t b) {
    EnergySums e;
    block(b * kContactBlock, std::min(m, (b + 1) * kContactBlock), e);
    part[b] = e;
  });
  EnergySums total;
  for (std::size_t b = 0; b < blocks; ++b) {
    total.friction += part[b].friction;
    total.viscous += part[b].viscous;
    total.onset += part[b].onset;
  }
  return total;
}

// Calls body(k, sums) for every contact k in [0, m), in for_each_block's
// blocks, each block's energies summed in row order.
template <class Body>
EnergySums for_each_contact(std::size_t m, std::vector<EnergySums>& partial, Body&& body) {
  return for_each_block(m, partial, [&](std::size_t lo, std::size_t hi, EnergySums& e) {
    for (std::size_t k = lo; k < hi; ++k) body(k, e);
  });
}

}  // namespace gouge::contact
