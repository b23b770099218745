// The machine's limits for docs/performance.md's roofline: streaming memory
// bandwidth (STREAM triad over arrays far larger than the caches), the
// arithmetic rate of independent multiply-adds on cache-resident data, and
// the throughput of the divisions and square roots a contact costs.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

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

}  // namespace
