// The loop over contacts in fixed blocks, with this step's energies summed
// per block and the blocks summed in order: the same bits for any number of
// threads.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "gouge/balance.hpp"
#include "gouge/reduce.hpp"

namespace gouge::contact {

// This step's energies, summed over contacts (J).
struct EnergySums {
  double friction = 0.0;  // slip times the shear force after it
  double viscous = 0.0;   // the normal dashpot's dissipation
  double onset = 0.0;     // ½ kn δ² of the contacts that formed this step
};

inline constexpr std::size_t kContactBlock = 256;

// for_each_block in parts, for a caller that runs the blocks in a loop of
// its own (ForceReduction::apply_rows_after): count() blocks, run(b, block)
// for each, then total(), the block sums added in block order.
class EnergyBlocks {
 public:
  EnergyBlocks(std::size_t m, std::vector<EnergySums>& partial)
      : m_(m), blocks_((m + kContactBlock - 1) / kContactBlock), partial_(partial) {
    partial_.assign(blocks_, EnergySums{});
  }
  std::size_t count() const { return blocks_; }
  template <class Block>
  void run(std::size_t b, Block& block) {
    EnergySums e;
    block(b * kContactBlock, std::min(m_, (b + 1) * kContactBlock), e);
    partial_[b] = e;
  }
  EnergySums total() const {
    EnergySums t;
    for (const EnergySums& e : partial_) {
      t.friction += e.friction;
      t.viscous += e.viscous;
      t.onset += e.onset;
    }
    return t;
  }

 private:
  std::size_t m_, blocks_;
  std::vector<EnergySums>& partial_;
};

// Calls block(lo, hi, sums) for fixed blocks [lo, hi) of kContactBlock rows
// covering [0, m), the blocks in parallel, each adding its energies to its
// own sums, and adds the block sums in block order: the sums have the same
// bits for any number of threads. The energies never go through per-contact
// columns (memory traffic the loop does not need).
// With a BalancedSplit (balance.hpp) the threads' ranges of blocks follow
// their speeds; without, an even static split. The same bits either way.
template <class Block>
EnergySums for_each_block(std::size_t m, std::vector<EnergySums>& partial, Block&& block,
                          BalancedSplit* split = nullptr) {
  EnergyBlocks blocks(m, partial);
  for_blocks(split, blocks.count(), worth_threads(m), [&](std::size_t b) { blocks.run(b, block); });
  return blocks.total();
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
