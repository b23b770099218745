// The thread team (core/include/gouge/team.hpp): one parallel region whose
// threads share the loops of consecutive engines out. Its loops must cover
// every index once in the split a plain `omp parallel for schedule(static)`
// makes, its singles run once and hand their value to every thread, an
// exception on one thread must reach the caller of team::run (not
// terminate, not hang the other threads), and its sums must have the bits
// of the same sums outside a team, for 1 to 4 threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "gouge/error.hpp"
#include "gouge/random.hpp"
#include "gouge/reduce.hpp"
#include "gouge/team.hpp"

namespace {
using namespace gouge;

// Runs f with the process's OpenMP thread count set to t, then restores it.
template <class F>
void with_threads(int t, F&& f) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(t);
  f();
  omp_set_num_threads(before);
}

TEST(Team, HereOnlyInsideATeamAndNotInsideASingle) {
  EXPECT_FALSE(team::here());
  with_threads(2, [] {
    std::atomic<int> inside{0}, in_single{0};
    team::run([&] {
      if (team::here()) ++inside;
      team::single([&] {
        if (team::here()) ++in_single;
      });
    });
    EXPECT_EQ(inside.load(), 2);
    EXPECT_EQ(in_single.load(), 0);
  });
  EXPECT_FALSE(team::here());
}

TEST(Team, ForEachCoversEveryIndexOnceInTheStaticSplit) {
  for (int t : {1, 2, 3, 4}) {
    with_threads(t, [t] {
      for (std::size_t count : {0u, 1u, 2u, 7u, 1000u}) {
        std::vector<int> hits(count, 0), owner(count, -1), plain(count, -1);
        team::run([&] {
          team::for_each(count, true, [&](std::size_t b) {
            ++hits[b];
            owner[b] = omp_get_thread_num();
          });
        });
#pragma omp parallel for schedule(static)
        for (std::size_t b = 0; b < count; ++b) plain[b] = omp_get_thread_num();
        for (std::size_t b = 0; b < count; ++b) {
          EXPECT_EQ(hits[b], 1) << t << " threads, index " << b << " of " << count;
          EXPECT_EQ(owner[b], plain[b]) << t << " threads, index " << b << " of " << count;
        }
      }
    });
  }
}

TEST(Team, SingleRunsOnceAndHandsItsValueToEveryThread) {
  with_threads(3, [] {
    std::atomic<int> calls{0}, agreed{0};
    int next = 41;
    team::run([&] {
      const int v = team::single_value<int>([&] {
        ++calls;
        return ++next;
      });
      if (v == 42) ++agreed;
    });
    EXPECT_EQ(calls.load(), 1);
    EXPECT_EQ(agreed.load(), 3);
  });
}

// One block throws on whichever thread has it: team::run rethrows that
// exception, its message intact, once every thread has left; the work after
// the failing construct is not done; a next team runs normally.
TEST(Team, AnExceptionInALoopOrASingleReachesTheCaller) {
  with_threads(2, [] {
    std::atomic<int> after{0};
    try {
      team::run([&] {
        team::for_each(64, true, [](std::size_t b) {
          if (b == 40) throw Error("block 40 failed");
        });
        ++after;
      });
      ADD_FAILURE() << "no exception";
    } catch (const Error& e) {
      EXPECT_STREQ(e.what(), "block 40 failed");
    }
    EXPECT_EQ(after.load(), 0);
    try {
      team::run([&] {
        team::single([] { throw std::runtime_error("the single failed"); });
        ++after;
      });
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "the single failed");
    }
    EXPECT_EQ(after.load(), 0);
    std::atomic<int> ran{0};
    team::run([&] { team::for_each(10, true, [&](std::size_t) { ++ran; }); });
    EXPECT_EQ(ran.load(), 10);
  });
}

TEST(Team, TeamsDoNotNest) {
  with_threads(2, [] {
    bool refused = false;
    try {
      team::run([&] { team::single([&] { team::run([] {}); }); });
    } catch (const Error&) {
      refused = true;
    }
    EXPECT_TRUE(refused);
  });
}

// fixed_order_block_sum in a team, with its shared block sums, gives the
// bits of the same sum on one thread outside a team; the form with block
// sums of its own works in a team too (on one thread).
TEST(Team, FixedOrderSumsHaveTheSameBitsInATeam) {
  Random rng(7);
  std::vector<double> a(10 * kSumBlock + 123);
  for (double& v : a) v = rng.uniform(-1.0, 1.0) * std::pow(10.0, rng.uniform(-8.0, 8.0));
  auto block = [&](std::size_t lo, std::size_t hi) { return lane_sum(a.data() + lo, hi - lo); };
  const double expected = fixed_order_block_sum(a.size(), block);
  for (int t : {1, 2, 3, 4}) {
    with_threads(t, [&] {
      std::vector<double> partial;
      std::vector<double> got(static_cast<std::size_t>(t), 0.0), own(static_cast<std::size_t>(t), 0.0);
      team::run([&] {
        team::single([&] { partial.assign(sum_blocks(a.size()), 0.0); });
        const double s = fixed_order_block_sum(a.size(), partial.data(), block);
        const double o = fixed_order_block_sum(a.size(), block);
        got[static_cast<std::size_t>(omp_get_thread_num())] = s;
        own[static_cast<std::size_t>(omp_get_thread_num())] = o;
      });
      for (int k = 0; k < t; ++k) {
        EXPECT_EQ(std::memcmp(&got[static_cast<std::size_t>(k)], &expected, sizeof(double)), 0) << t << " threads";
        EXPECT_EQ(std::memcmp(&own[static_cast<std::size_t>(k)], &expected, sizeof(double)), 0) << t << " threads";
      }
    });
  }
}

}  // namespace
