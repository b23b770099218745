// Sums whose bits do not depend on the thread count. OpenMP's reduction
// clause adds partial sums in an order that changes with the number of
// threads; these helpers split the range into fixed blocks, sum each block
// in index order (in parallel), then add the block sums in block order.
#pragma once

#include <cstddef>
#include <vector>

namespace gouge {

inline constexpr std::size_t kSumBlock = 1024;  // small enough to split 1e4 particles evenly over threads

// Σ f(i) for i in [0, n), deterministic for any thread count.
template <class F>
double fixed_order_sum(std::size_t n, F&& f) {
  const std::size_t blocks = (n + kSumBlock - 1) / kSumBlock;
  if (blocks <= 1) {
    double s = 0.0;
    for (std::size_t i = 0; i < n; ++i) s += f(i);
    return s;
  }
  std::vector<double> partial(blocks, 0.0);
#pragma omp parallel for schedule(static)
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t lo = b * kSumBlock, hi = lo + kSumBlock < n ? lo + kSumBlock : n;
    double s = 0.0;
    for (std::size_t i = lo; i < hi; ++i) s += f(i);
    partial[b] = s;
  }
  double s = 0.0;
  for (double p : partial) s += p;
  return s;
}

}  // namespace gouge
