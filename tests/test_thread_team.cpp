// ThreadTeam (core/include/gouge/thread_team.hpp): every thread runs the
// body once with its own number, a barrier orders what threads wrote before
// it against what they read after, an exception on any thread comes back
// to the caller (and frees the threads waiting in a barrier), a run inside
// a run is serial, and workers asleep after an idle spell wake for the next
// call.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "gouge/thread_team.hpp"

namespace {
using gouge::ThreadTeam;

TEST(ThreadTeam, EveryThreadRunsTheBodyOnceWithItsNumber) {
  for (int n : {1, 2, 3, 4}) {
    ThreadTeam team(n);
    EXPECT_EQ(team.size(), n);
    for (int call = 0; call < 200; ++call) {
      std::vector<int> seen(4, 0);
      std::vector<int> sizes(4, 0);
      team.run([&](int t, int nt) {
        ++seen[static_cast<std::size_t>(t)];
        sizes[static_cast<std::size_t>(t)] = nt;
        EXPECT_EQ(team.thread(), t);
        EXPECT_EQ(team.inside(), n > 1);
      });
      for (int t = 0; t < 4; ++t) {
        EXPECT_EQ(seen[static_cast<std::size_t>(t)], t < n ? 1 : 0) << n << " threads, thread " << t;
        if (t < n) {
          EXPECT_EQ(sizes[static_cast<std::size_t>(t)], n);
        }
      }
    }
    EXPECT_FALSE(team.inside());
  }
}

// Each thread writes its slot, waits, and reads every other slot: without
// the barrier's ordering a read would find last round's value.
TEST(ThreadTeam, ABarrierOrdersWritesBeforeReads) {
  for (int n : {2, 3, 4}) {
    ThreadTeam team(n);
    std::vector<std::atomic<long>> slot(static_cast<std::size_t>(n));
    std::atomic<int> wrong{0};
    team.run([&](int t, int nt) {
      for (long round = 1; round <= 2000; ++round) {
        slot[static_cast<std::size_t>(t)].store(round, std::memory_order_relaxed);
        team.barrier(t, nt);
        for (int u = 0; u < nt; ++u)
          if (slot[static_cast<std::size_t>(u)].load(std::memory_order_relaxed) != round) ++wrong;
        team.barrier(t, nt);
      }
    });
    EXPECT_EQ(wrong.load(), 0) << n << " threads";
  }
}

// Thrown on a worker while thread 0 waits in a barrier, and thrown on the
// caller while a worker waits: the caller gets the exception, and the team
// runs a correct call after it (the barrier's counts started again).
TEST(ThreadTeam, AnExceptionOnAnyThreadReachesTheCaller) {
  ThreadTeam team(3);
  for (int thrower : {0, 1, 2}) {
    EXPECT_THROW(team.run([&](int t, int nt) {
      if (t == thrower) throw std::runtime_error("thread " + std::to_string(t));
      team.barrier(t, nt);
      team.barrier(t, nt);
    }),
                 std::runtime_error)
        << "thrower " << thrower;
    std::atomic<int> after{0};
    team.run([&](int t, int nt) {
      team.barrier(t, nt);
      ++after;
      team.barrier(t, nt);
    });
    EXPECT_EQ(after.load(), 3);
  }
}

TEST(ThreadTeam, ARunInsideARunIsSerial) {
  ThreadTeam team(2);
  std::atomic<int> inner_calls{0};
  team.run([&](int, int) {
    team.run([&](int t, int nt) {
      EXPECT_EQ(t, 0);
      EXPECT_EQ(nt, 1);
      team.barrier(t, nt);  // returns at once on one thread
      ++inner_calls;
    });
  });
  EXPECT_EQ(inner_calls.load(), 2);
}

// Idle longer than kSpinSeconds, the workers sleep; the next call must
// wake them (a lost wake-up would hang here, and ctest's timeout fail it).
TEST(ThreadTeam, SleepingWorkersWakeForTheNextCall) {
  ThreadTeam team(2);
  for (int call = 0; call < 5; ++call) {
    std::this_thread::sleep_for(std::chrono::duration<double>(3 * ThreadTeam::kSpinSeconds));
    std::atomic<int> ran{0};
    team.run([&](int, int) { ++ran; });
    EXPECT_EQ(ran.load(), 2);
  }
  // Asleep again when the team is destroyed: the stop must wake them too
  // (a lost wake-up hangs the destructor's join).
  std::this_thread::sleep_for(std::chrono::duration<double>(3 * ThreadTeam::kSpinSeconds));
}

TEST(ThreadTeam, ResizeReplacesTheWorkers) {
  ThreadTeam team(4);
  team.resize(2);
  std::atomic<int> ran{0};
  team.run([&](int, int nt) {
    EXPECT_EQ(nt, 2);
    ++ran;
  });
  EXPECT_EQ(ran.load(), 2);
  team.resize(0);  // taken as one: the caller alone
  EXPECT_EQ(team.size(), 1);
  team.run([&](int t, int nt) {
    EXPECT_EQ(t, 0);
    EXPECT_EQ(nt, 1);
  });
}

}  // namespace
