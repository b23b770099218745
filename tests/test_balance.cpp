// BalancedSplit (core/include/gouge/balance.hpp): the threads' contiguous
// ranges of a loop's fixed blocks follow their speeds. Every block must run
// once whatever the ranges, a slower thread must end up with fewer blocks,
// a loop of few blocks keeps the even split, a follower takes its leader's
// shares, and a sum over blocks has the same bits with the split as
// without, for 1 to 4 threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <vector>

#include "gouge/balance.hpp"
#include "gouge/random.hpp"
#include "gouge/reduce.hpp"
#include "gouge/thread_team.hpp"

namespace {
using namespace gouge;

template <class F>
void with_threads(int t, F&& f) {
  const int before = team().size();
  team().resize(t);
  f();
  team().resize(before);
}

void spin_for(double microseconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double, std::micro>(microseconds);
  while (std::chrono::steady_clock::now() < end) {
  }
}

TEST(BalancedSplit, EveryBlockRunsOnceOnAnySplit) {
  for (int t : {1, 2, 3, 4}) {
    with_threads(t, [t] {
      BalancedSplit split;
      for (int call = 0; call < 20; ++call)
        for (std::size_t blocks : {0u, 1u, 2u, 5u, 31u, 64u, 200u}) {
          std::vector<int> hits(blocks, 0);
          // Uneven work, so that the ranges move between calls.
          split.for_blocks(blocks, true, [&](std::size_t b) {
            ++hits[b];
            if (b % 7 == 0) spin_for(2.0);
          });
          for (std::size_t b = 0; b < blocks; ++b)
            ASSERT_EQ(hits[b], 1) << t << " threads, call " << call << ", block " << b << " of " << blocks;
        }
    });
  }
}

// for_blocks_then: every block of both loops once, on any split, and the
// second loop sees everything the first wrote (the barrier between them):
// the first loop's last blocks, on the last thread, are slow, so a second
// loop that started without waiting would read zeros on thread 0.
TEST(BalancedSplit, TwoLoopsInOneRegionRunEveryBlockOnceInOrder) {
  for (int t : {1, 2, 3, 4}) {
    with_threads(t, [t] {
      BalancedSplit first, second;
      first.follow(&second);
      for (int call = 0; call < 20; ++call)
        for (std::size_t blocks : {0u, 1u, 5u, 64u, 200u}) {
          const std::size_t blocks_b = blocks / 2 + 1;
          std::vector<int> hits_a(blocks, 0), hits_b(blocks_b, 0);
          std::vector<std::size_t> written(blocks, 0), seen(blocks_b, 0);
          BalancedSplit::for_blocks_then(
              first, blocks,
              [&](std::size_t b) {
                ++hits_a[b];
                if (b + 3 >= blocks) spin_for(200.0);
                written[b] = b + 1;
              },
              second, blocks_b,
              [&](std::size_t b) {
                ++hits_b[b];
                std::size_t sum = 0;
                for (std::size_t w : written) sum += w;
                seen[b] = sum;
              },
              true);
          const std::size_t all = blocks * (blocks + 1) / 2;
          for (std::size_t b = 0; b < blocks; ++b) ASSERT_EQ(hits_a[b], 1) << t << " threads, first loop, block " << b;
          for (std::size_t b = 0; b < blocks_b; ++b) {
            ASSERT_EQ(hits_b[b], 1) << t << " threads, second loop, block " << b;
            ASSERT_EQ(seen[b], all) << t << " threads, call " << call << ": block " << b << " of the second loop ran early";
          }
        }
    });
  }
}

// Thread 1's blocks take four times as long as thread 0's: its share falls
// from a half towards a fifth (at least below 0.4 after 40 calls, with
// room for a noisy machine), and the blocks still all run.
TEST(BalancedSplit, ASlowerThreadGetsFewerBlocks) {
  with_threads(2, [] {
    BalancedSplit split;
    for (int call = 0; call < 40; ++call)
      split.for_blocks(64, true, [](std::size_t) { spin_for(team().thread() == 1 ? 40.0 : 10.0); });
    ASSERT_EQ(split.shares().size(), 2u);
    EXPECT_LT(split.shares()[1], 0.4);
    EXPECT_GT(split.shares()[0], 0.6);
    EXPECT_NEAR(split.shares()[0] + split.shares()[1], 1.0, 1e-12);
  });
}

// A follower takes its leader's shares at each call and learns nothing of
// its own: the leader's slow thread 1 makes the follower's thread 1 take
// fewer blocks, though the follower's own blocks take as long on both.
TEST(BalancedSplit, AFollowerTakesItsLeadersShares) {
  with_threads(2, [] {
    BalancedSplit leader, follower;
    follower.follow(&leader);
    std::vector<int> owner(64, -1);
    for (int call = 0; call < 40; ++call) {
      leader.for_blocks(64, true, [](std::size_t) { spin_for(team().thread() == 1 ? 40.0 : 10.0); });
      follower.for_blocks(64, true, [&](std::size_t b) { owner[b] = team().thread(); });
    }
    ASSERT_EQ(follower.shares().size(), 2u);
    EXPECT_EQ(follower.shares()[0], leader.shares()[0]);  // taken at the follower's last call
    const auto ones = static_cast<double>(std::count(owner.begin(), owner.end(), 1));
    EXPECT_LT(ones / 64.0, 0.4);
    EXPECT_NEAR(ones / 64.0, leader.shares()[1], 0.1);
  });
}

// Below eight blocks per thread the split stays even (a range would move
// by a large part of the work on one noisy timing).
TEST(BalancedSplit, FewBlocksKeepTheEvenSplit) {
  with_threads(2, [] {
    BalancedSplit split;
    std::vector<int> owner(10, -1);
    for (int call = 0; call < 20; ++call)
      split.for_blocks(10, true, [&](std::size_t b) {
        owner[b] = team().thread();
        spin_for(team().thread() == 1 ? 40.0 : 10.0);
      });
    for (std::size_t b = 0; b < 10; ++b) EXPECT_EQ(owner[b], b < 5 ? 0 : 1) << b;
  });
}

// newton's dissipation sum, say: the same bits with the split as without,
// whatever the threads' ranges came to.
TEST(BalancedSplit, AFixedOrderSumHasTheSameBits) {
  Random rng(3);
  std::vector<double> a(40 * kSumBlock + 77);
  for (double& v : a) v = rng.uniform(-1.0, 1.0) * std::pow(10.0, rng.uniform(-8.0, 8.0));
  auto block = [&](std::size_t lo, std::size_t hi) {
    if (lo % (3 * kSumBlock) == 0) spin_for(5.0);
    return lane_sum(a.data() + lo, hi - lo);
  };
  team().resize(1);
  const double expected = fixed_order_block_sum(a.size(), block);
  for (int t : {1, 2, 3, 4})
    with_threads(t, [&] {
      BalancedSplit split;
      for (int call = 0; call < 10; ++call) {
        const double got = fixed_order_block_sum(a.size(), block, &split);
        ASSERT_EQ(std::memcmp(&got, &expected, sizeof(double)), 0) << t << " threads, call " << call;
      }
    });
}

}  // namespace
