// The machine's limits for docs/performance.md's roofline: streaming memory
// bandwidth (STREAM triad over arrays far larger than the caches), the
// arithmetic rate of independent multiply-adds on cache-resident data, and
// the throughput of the divisions and square roots a contact costs, and the
// time for one cache line to go from one core to another and back, and what
// a fork-join and a barrier cost, in OpenMP and on gouge's thread team.
#include <benchmark/benchmark.h>
#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>
#include <vector>

#include "gouge/thread_team.hpp"

namespace {

// a = b + s c: 24 bytes moved per element (STREAM's count; write-allocate
// traffic not counted).
void BM_StreamTriad(benchmark::State& st) {
  const std::size_t n = static_cast<std::size_t>(st.range(0));
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  const double s = 3.0;
  for (auto _ : st) {
    for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
    benchmark::DoNotOptimize(a.data());
    benchmark::ClobberMemory();
  }
  st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations()) * static_cast<std::int64_t>(n) * 24);
}
BENCHMARK(BM_StreamTriad)->Arg(1 << 24)->Unit(benchmark::kMillisecond);

// Multiply-adds on an L1-resident array: 2 flops per element, vectorised by
// the compiler at the build's ISA (SSE2 for a portable build).
void BM_MulAddRate(benchmark::State& st) {
  const std::size_t n = 2048;
  std::vector<double> a(n, 1.0);
  const double x = 0.999999, y = 1e-6;
  for (auto _ : st) {
    for (int rep = 0; rep < 16; ++rep)
      for (std::size_t i = 0; i < n; ++i) a[i] = a[i] * x + y;
    benchmark::DoNotOptimize(a.data());
    benchmark::ClobberMemory();
  }
  st.counters["flops"] =
      benchmark::Counter(static_cast<double>(st.iterations()) * 16.0 * static_cast<double>(n) * 2.0, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MulAddRate);

// Independent elements through an expression f(a) of a cache-resident
// array, as a rate of elements per second under `counter`.
template <class F>
void element_rate(benchmark::State& st, const char* counter, F f) {
  const std::size_t n = 2048;
  std::vector<double> a(n), b(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) a[i] = 1.0 + static_cast<double>(i) * 1e-3;
  for (auto _ : st) {
    for (std::size_t i = 0; i < n; ++i) b[i] = f(a[i]);
    benchmark::DoNotOptimize(b.data());
    benchmark::ClobberMemory();
  }
  st.counters[counter] = benchmark::Counter(static_cast<double>(st.iterations()) * static_cast<double>(n),
                                            benchmark::Counter::kIsRate);
}

// One division and one square root per element; then the two apart (a
// contact law's budget is mostly these: two square roots and three
// divisions per pair in cundall_strack's batched form).
void BM_DivSqrtRate(benchmark::State& st) {
  element_rate(st, "div+sqrt", [](double x) { return std::sqrt(x) / (x + 1.0); });
}
BENCHMARK(BM_DivSqrtRate);
void BM_DivRate(benchmark::State& st) {
  element_rate(st, "div", [](double x) { return x / (x + 1.0); });
}
BENCHMARK(BM_DivRate);
void BM_SqrtRate(benchmark::State& st) {
  element_rate(st, "sqrt", [](double x) { return std::sqrt(x) + x; });
}
BENCHMARK(BM_SqrtRate);

void pin_to(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  pthread_setaffinity_np(pthread_self(), sizeof set, &set);
}

// One cache line bounced between CPU 0 and CPU 1: each round trip is two
// transfers between the cores' caches, what a barrier or a line written by
// one thread and read by the other costs. On a VM it depends on where the
// host put the two vCPUs at that moment (docs/performance.md: 78-177 ns or
// 429-578 ns on the AMD EPYC VM, minutes apart), which is what decides how
// much two threads on one run gain; run it beside a two-thread timing.
void BM_CoreToCoreRoundTrip(benchmark::State& st) {
  if (std::thread::hardware_concurrency() < 2) {  // one CPU: the spinning pair would only take turns
    st.SkipWithError("needs two CPUs");
    return;
  }
  constexpr int kTrips = 100000;
  alignas(64) std::atomic<int> turn{0};
  cpu_set_t was;  // the benchmarks after this one run where they ran before
  pthread_getaffinity_np(pthread_self(), sizeof was, &was);
  for (auto _ : st) {
    turn.store(0);
    std::thread other([&] {
      pin_to(1);
      for (int i = 0; i < kTrips; ++i) {
        while (turn.load(std::memory_order_acquire) != 2 * i + 1) {
        }
        turn.store(2 * i + 2, std::memory_order_release);
      }
    });
    pin_to(0);
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < kTrips; ++i) {
      turn.store(2 * i + 1, std::memory_order_release);
      while (turn.load(std::memory_order_acquire) != 2 * i + 2) {
      }
    }
    const auto t1 = std::chrono::steady_clock::now();
    other.join();
    st.SetIterationTime(std::chrono::duration<double>(t1 - t0).count() / kTrips);
  }
  pthread_setaffinity_np(pthread_self(), sizeof was, &was);
}
BENCHMARK(BM_CoreToCoreRoundTrip)->UseManualTime()->Unit(benchmark::kNanosecond)->Iterations(5);

// What a synchronisation of two threads costs: an OpenMP region opened and
// joined (what a parallel loop of an engine pays) against a barrier inside
// one region (what a loop of an engine run inside a region shared by the
// step's engines would pay). On the AMD EPYC VM, at a 155 ns round trip:
// 1.56 µs and 0.73 µs; a step of five engines needs four or five such
// synchronisations either way (docs/performance.md, "A region per step").
void BM_OpenMPRegion(benchmark::State& st) {
  volatile int sink = 0;
  for (auto _ : st) {
#pragma omp parallel num_threads(2)
    { sink = 1; }
  }
  benchmark::DoNotOptimize(sink);
}
BENCHMARK(BM_OpenMPRegion)->Unit(benchmark::kNanosecond);

// A region its if() clause turns down (a team of one): libgomp still ends
// it with a futex wake, a system call, which gouge's loops below their
// size threshold paid once per step before the thread team.
void BM_OpenMPRegionIfFalse(benchmark::State& st) {
  volatile int sink = 0;
  volatile bool worth = false;
  for (auto _ : st) {
#pragma omp parallel if (worth)
    { sink = 1; }
  }
  benchmark::DoNotOptimize(sink);
}
BENCHMARK(BM_OpenMPRegionIfFalse)->Unit(benchmark::kNanosecond);

void BM_OpenMPBarrier(benchmark::State& st) {  // time per barrier
  constexpr int kBarriers = 10000;
  for (auto _ : st) {
    double seconds = 0.0;
#pragma omp parallel num_threads(2)
    {
#pragma omp barrier
      const auto t0 = std::chrono::steady_clock::now();
      for (int i = 0; i < kBarriers; ++i) {
#pragma omp barrier
      }
#pragma omp master
      seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    st.SetIterationTime(seconds / kBarriers);
  }
}
// Fixed iterations: each reports a barrier's time but takes 10000 of them.
BENCHMARK(BM_OpenMPBarrier)->UseManualTime()->Unit(benchmark::kNanosecond)->Iterations(50);

// The same two synchronisations on gouge's thread team (the engines' loops
// run on it, core/include/gouge/thread_team.hpp): a run() forked and
// joined, and a barrier inside one run().
void BM_TeamRun(benchmark::State& st) {
  gouge::ThreadTeam team(2);
  volatile int sink = 0;
  for (auto _ : st) team.run([&](int, int) { sink = 1; });
  benchmark::DoNotOptimize(sink);
}
BENCHMARK(BM_TeamRun)->Unit(benchmark::kNanosecond);

void BM_TeamBarrier(benchmark::State& st) {  // time per barrier
  constexpr int kBarriers = 10000;
  gouge::ThreadTeam team(2);
  for (auto _ : st) {
    double seconds = 0.0;
    team.run([&](int t, int nt) {
      team.barrier(t, nt);
      const auto t0 = std::chrono::steady_clock::now();
      for (int i = 0; i < kBarriers; ++i) team.barrier(t, nt);
      if (t == 0) seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    });
    st.SetIterationTime(seconds / kBarriers);
  }
}
BENCHMARK(BM_TeamBarrier)->UseManualTime()->Unit(benchmark::kNanosecond)->Iterations(50);

}  // namespace
