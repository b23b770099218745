// Sums whose bits do not depend on the thread count. OpenMP's reduction
// clause adds partial sums in an order that changes with the number of
// threads; these helpers split the range into fixed blocks, sum each block
// in index order (in parallel), then add the block sums in block order.
#pragma once

#include <cstddef>
#include <vector>

#include "gouge/balance.hpp"

namespace gouge {

inline constexpr std::size_t kSumBlock = 1024;  // small enough to split 1e4 particles evenly over threads

// Whether a loop over `items` rows is worth the thread team: below
// `run.parallel_min_items` (default 1024) a fork and join (0.9 us on the
// Zen 5 VM; an OpenMP region's 1-3 us before) costs more than a second
// thread saves (a 1e3-disk layer ran 0.82x as fast on two threads as on
// one, with OpenMP). Only where the work runs changes, never its blocks or
// its order: the bits do not depend on it. Process-wide, like the thread
// count; the runner sets it from the scene.
std::size_t parallel_min_items();
void set_parallel_min_items(std::size_t items);
inline bool worth_threads(std::size_t items) { return items >= parallel_min_items(); }
// For a light loop (a load and a compare per item, say): eight times as many
// items before a fork of the thread team pays.
inline bool worth_threads_light(std::size_t items) { return items >= 8 * parallel_min_items(); }

// Sum of a[0..n) in a fixed order that does not depend on the thread count
// or the SIMD width: eight interleaved partial sums (lane l takes entries
// l, l + 8, ...: one 512-bit add, two 256-bit or four 128-bit ones per
// eight entries, lane by lane, so the same bits), then a fixed tree. For
// per-row energies: one running sum is a chain of n dependent adds (6 % of
// a step at 1e3 disks in the contact law's four-lane form before).
inline constexpr std::size_t kSumLanes = 8;
// The fixed tree over lane_sum's eight partial sums: a kernel that keeps
// the partials itself (entry i added to s[i % kSumLanes], in order) ends
// with it and has lane_sum's bits.
inline double lane_partials_total(const double* s) {
  return ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7]));
}
inline double lane_sum(const double* a, std::size_t n) {
  double s[kSumLanes] = {};
  std::size_t i = 0;
  for (; i + kSumLanes <= n; i += kSumLanes)
    for (std::size_t l = 0; l < kSumLanes; ++l) s[l] += a[i + l];
  for (std::size_t l = 0; i < n; ++i, ++l) s[l] += a[i];
  return lane_partials_total(s);
}

// Σ over [0, n) of block(lo, hi), the in-order sum of one fixed block
// [lo, hi) of kSumBlock indices: the blocks in parallel, their sums added in
// block order. For kernels that work on a block at a time (two lanes, say)
// and sum their per-index values in index order themselves.
// With a BalancedSplit (balance.hpp) the threads' ranges of blocks follow
// their speeds; without, an even static split. The same bits either way.
// `block_size` sets the blocks, and so the sum's rounding: a caller keeps
// one size (newton: kParticleBlock, its per-block array's length).
template <class Block>
double fixed_order_block_sum(std::size_t n, Block&& block, BalancedSplit* split = nullptr,
                             std::size_t block_size = kSumBlock) {
  const std::size_t blocks = (n + block_size - 1) / block_size;
  if (blocks <= 1) return block(std::size_t{0}, n);
  std::vector<double> partial(blocks, 0.0);
  auto one = [&](std::size_t b) {
    const std::size_t lo = b * block_size, hi = lo + block_size < n ? lo + block_size : n;
    partial[b] = block(lo, hi);
  };
  for_blocks(split, blocks, worth_threads(n), one);
  double s = 0.0;
  for (double p : partial) s += p;
  return s;
}

// Σ f(i) for i in [0, n), deterministic for any thread count.
template <class F>
double fixed_order_sum(std::size_t n, F&& f) {
  return fixed_order_block_sum(n, [&](std::size_t lo, std::size_t hi) {
    double s = 0.0;
    for (std::size_t i = lo; i < hi; ++i) s += f(i);
    return s;
  });
}

}  // namespace gouge
