// A split of a loop's fixed blocks over the threads that follows their
// speeds, for the same bits on any split.
//
// The parallel loops cut their work into fixed blocks (256 contacts, 128
// particles, ...) whose results do not depend on which thread computes
// them, and combine the blocks' sums in block order. `schedule(static)`
// gives each thread an equal contiguous range of blocks. On a shared VM the
// two vCPUs are not equally fast, and not for long: two threads doing the
// same work took 0.030 and 0.060 s, then the other way round, episodes of
// a few tenths of a second (docs/performance.md, "The AMD EPYC machine,
// sixth session"), and a static split waits for the slower (15 % of a
// two-thread run's samples at 1e4 disks in libgomp, waiting).
// `dynamic` scheduling balances but moves rows between cores every step
// (slower, measured). A BalancedSplit keeps contiguous ranges, times each
// thread's range, and moves the boundaries a little towards equal times
// for the next call: a row stays on its core while the speeds stay, and
// the bits never depend on where a boundary falls.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <vector>

#include "gouge/thread_team.hpp"

namespace gouge {

// The blocks of the loops over particles that share Scene::particle_split:
// 16 blocks at 2e3 disks, enough to follow two threads' speeds.
inline constexpr std::size_t kParticleBlock = 128;

class BalancedSplit {
 public:
  // body(b) for b in [0, blocks): on the team's threads (thread_team.hpp)
  // when `worth` and there are threads to share it, each thread a contiguous range of
  // blocks; serially otherwise.
  template <class Body>
  void for_blocks(std::size_t blocks, bool worth, Body&& body) {
    ThreadTeam& tm = team();
    const int wanted = worth ? tm.width() : 1;
    if (wanted <= 1 || blocks < 2) {
      for (std::size_t b = 0; b < blocks; ++b) body(b);
      return;
    }
    // With few blocks a thread's range would move by a large part of the
    // work on one noisy timing (on two threads below about 1700 disks for
    // the contact loop's blocks of 256 rows, 1900 for the particles' blocks
    // of 128): an even split, as schedule(static) gives.
    const bool balance = blocks >= kMinBlocksPerThread * static_cast<std::size_t>(wanted);
    prepare(wanted, blocks, balance);
    tm.run([&](int t, int) { run_range(t, body); });
    if (balance && !leader_) learn();
  }

  // first.for_blocks(blocks_a, ..., body_a), then second.for_blocks(blocks_b,
  // ..., body_b), in one run() of the team with a barrier between (body_b
  // may read what body_a wrote): one fork and join instead of two, where a
  // run() costs about three barriers (0.90 against 0.33 us on the Zen 5 VM:
  // gouge_microbench BM_TeamRun, BM_TeamBarrier). Each split takes its ranges,
  // times them and learns as for_blocks does, so the same blocks run as in
  // the two calls, and the same bits.
  template <class BodyA, class BodyB>
  static void for_blocks_then(BalancedSplit& first, std::size_t blocks_a, BodyA&& body_a, BalancedSplit& second,
                              std::size_t blocks_b, BodyB&& body_b, bool worth) {
    ThreadTeam& tm = team();
    const int wanted = worth ? tm.width() : 1;
    if (wanted <= 1) {
      first.for_blocks(blocks_a, false, body_a);
      second.for_blocks(blocks_b, false, body_b);
      return;
    }
    const std::size_t per = kMinBlocksPerThread * static_cast<std::size_t>(wanted);
    const bool balance_a = blocks_a >= per, balance_b = blocks_b >= per;
    first.prepare(wanted, blocks_a, balance_a);
    second.prepare(wanted, blocks_b, balance_b);
    tm.run([&](int t, int nt) {
      first.run_range(t, body_a);
      tm.barrier(t, nt);
      second.run_range(t, body_b);
    });
    if (balance_a && !first.leader_) first.learn();
    if (balance_b && !second.leader_) second.learn();
  }

  // Each thread's share of the blocks now (tests, reports).
  const std::vector<double>& shares() const { return share_; }

  // From now on take `leader`'s shares at every call and do not learn: a
  // loop whose rows belong to the leader's rows (the contacts of a range of
  // particles, sorted by id1) keeps them on the same core.
  void follow(const BalancedSplit* leader) { leader_ = leader; }

 private:
  static constexpr std::size_t kMinBlocksPerThread = 8;

  // Thread t's range of the blocks (prepare()'s edges), timed.
  template <class Body>
  void run_range(int t, Body& body) {
    const std::size_t lo = edge_[static_cast<std::size_t>(t)], hi = edge_[static_cast<std::size_t>(t) + 1];
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t b = lo; b < hi; ++b) body(b);
    seconds_[static_cast<std::size_t>(t)] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  // Shares start equal; the edges of `blocks` blocks from the shares, or
  // even ones.
  void prepare(int threads, std::size_t blocks, bool balance) {
    const std::size_t t = static_cast<std::size_t>(threads);
    if (leader_ && leader_->share_.size() == t) share_ = leader_->share_;
    if (share_.size() != t) share_.assign(t, 1.0 / static_cast<double>(t));
    seconds_.assign(t, 0.0);
    edge_.assign(t + 1, 0);
    double cum = 0.0;
    for (std::size_t i = 1; i < t; ++i) {
      cum += balance ? share_[i - 1] : 1.0 / static_cast<double>(t);
      const auto e = static_cast<std::size_t>(cum * static_cast<double>(blocks) + 0.5);
      edge_[i] = std::clamp(e, edge_[i - 1], blocks);
    }
    edge_[t] = blocks;
  }

  // Moves the shares a quarter of the way towards the ones that would have
  // made this call's times equal (each thread's blocks per second): a
  // single noisy timing moves an edge little, an episode of a few hundred
  // steps moves it all the way. Keeps each thread at least a twentieth: a
  // thread is never starved of the blocks that would show it got faster.
  void learn() {
    const std::size_t t = share_.size();
    rate_.assign(t, -1.0);
    double known = 0.0;
    std::size_t timed = 0;
    for (std::size_t i = 0; i < t; ++i) {
      const double n = static_cast<double>(edge_[i + 1] - edge_[i]);
      if (n > 0.0 && seconds_[i] > 0.0) rate_[i] = n / seconds_[i], known += rate_[i], ++timed;
    }
    if (timed == 0) return;
    // A thread without blocks this time (few blocks) is taken to run at
    // the others' mean rate: its share comes back.
    double total = 0.0;
    for (double& r : rate_) total += (r = r < 0.0 ? known / static_cast<double>(timed) : r);
    double sum = 0.0;
    for (std::size_t i = 0; i < t; ++i) {
      share_[i] = std::max(0.05, 0.75 * share_[i] + 0.25 * rate_[i] / total);
      sum += share_[i];
    }
    for (double& s : share_) s /= sum;
  }

  std::vector<double> share_, seconds_, rate_;
  std::vector<std::size_t> edge_;
  const BalancedSplit* leader_ = nullptr;
};

// body(b) for b in [0, blocks): through `split` when given, else in an even
// static split over the team's threads when `worth`. The loops that may
// take a BalancedSplit call this.
template <class Body>
void for_blocks(BalancedSplit* split, std::size_t blocks, bool worth, Body&& body) {
  if (split) {
    split->for_blocks(blocks, worth, body);
    return;
  }
  parallel_ranges(blocks, worth, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t b = lo; b < hi; ++b) body(b);
  });
}

}  // namespace gouge
