// ThreadTeam (thread_team.hpp): a fork is the generation's store, a join
// each worker's `done` store, a barrier each thread's `arrived` store; every
// one of them on a cache line of its own, so that a thread spinning on one
// line never shares it with a thread writing another.
#include "gouge/thread_team.hpp"

#ifdef __linux__
#include <sched.h>
#endif

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace gouge {

namespace {

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

// A waiting thread pauses `pauses` times (tens of microseconds), then
// yields its CPU at every check: with more threads than CPUs (3 threads on
// 2 vCPUs, or a run pinned to one), a thread spinning for one that is not
// running would otherwise hold the CPU that one needs for a whole time
// slice at every barrier.
class Backoff {
 public:
  explicit Backoff(unsigned pauses) : pauses_(pauses) {}
  void operator()() {
    if (count_ < pauses_) {
      ++count_;
      cpu_relax();
    } else {
      std::this_thread::yield();
    }
  }

 private:
  unsigned count_ = 0, pauses_;
};

// The CPUs this process may run on (its affinity mask: taskset, a batch
// system's cgroup), at least one.
int usable_cpus() {
#ifdef __linux__
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
#endif
  return std::max(1u, std::thread::hardware_concurrency());
}

struct alignas(64) Flag {
  std::atomic<std::uint64_t> value{0};
};

// Thrown out of barrier() on the threads still waiting when another
// thread's body threw: they leave the body too, and run() rethrows the
// first exception.
struct Abandoned {};

// The team whose run() the calling thread is inside (a worker: its own
// team, always).
thread_local const ThreadTeam* t_inside = nullptr;
thread_local int t_number = 0;

}  // namespace

struct ThreadTeam::State {
  // What the caller of run() writes before the generation's release store
  // and the workers read after its acquire load: one line.
  struct alignas(64) Job {
    std::atomic<std::uint64_t> generation{0};
    void (*fn)(void*, int, int) = nullptr;
    void* body = nullptr;
    int nt = 1;
    bool stop = false;
  } job;
  std::vector<Flag> done, arrived;
  std::atomic<bool> failed{false};
  std::mutex error_mutex;
  std::exception_ptr error;
  // Sleeping workers (after kSpinSeconds idle): the caller of run() takes
  // the mutex and notifies only when `sleepers` is not zero.
  alignas(64) std::atomic<int> sleepers{0};
  std::mutex sleep_mutex;
  std::condition_variable wake;
  std::vector<std::thread> workers;
  // Pauses before a waiting thread yields: ~2000 (a few tens of us) when
  // every thread has a CPU of its own, a few when they share.
  unsigned pauses = 2000;

  void record_error() {
    {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
    }
    failed.store(true, std::memory_order_release);
  }

  void call(int t, int nt) {
    try {
      job.fn(job.body, t, nt);
    } catch (const Abandoned&) {
    } catch (...) {
      record_error();
    }
  }

  // The next generation after `seen`: spinning, then asleep.
  std::uint64_t next_job(std::uint64_t seen) {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    Backoff backoff(pauses);
    for (unsigned k = 1;; ++k) {
      const std::uint64_t g = job.generation.load(std::memory_order_acquire);
      if (g != seen) return g;
      backoff();
      if (k % 64 == 0 && std::chrono::duration<double>(clock::now() - start).count() > kSpinSeconds) break;
    }
    // The seq_cst increment before the seq_cst load, against dispatch()'s
    // seq_cst store before its seq_cst load of `sleepers`: either this
    // thread sees the new generation, or dispatch() sees it asleep.
    std::unique_lock<std::mutex> lock(sleep_mutex);
    sleepers.fetch_add(1, std::memory_order_seq_cst);
    std::uint64_t g;
    wake.wait(lock, [&] { return (g = job.generation.load(std::memory_order_seq_cst)) != seen; });
    sleepers.fetch_sub(1, std::memory_order_relaxed);
    return g;
  }

  void work(const ThreadTeam* team, int t, std::uint64_t seen) {
    t_inside = team;
    t_number = t;
    for (;;) {
      seen = next_job(seen);
      if (job.stop) return;
      call(t, job.nt);
      done[static_cast<std::size_t>(t)].value.store(seen, std::memory_order_release);
    }
  }

  void publish() {
    job.generation.store(job.generation.load(std::memory_order_relaxed) + 1, std::memory_order_seq_cst);
    if (sleepers.load(std::memory_order_seq_cst) > 0) {
      { std::lock_guard<std::mutex> lock(sleep_mutex); }
      wake.notify_all();
    }
  }
};

ThreadTeam::ThreadTeam(int threads) : state_(std::make_unique<State>()) { resize(threads); }

ThreadTeam::~ThreadTeam() { resize(1); }

bool ThreadTeam::inside() const { return t_inside == this; }

int ThreadTeam::thread() const { return t_inside == this ? t_number : 0; }

void ThreadTeam::resize(int threads) {
  if (threads < 1) threads = 1;
  State& s = *state_;
  if (threads == size_ && static_cast<int>(s.workers.size()) == threads - 1) return;
  if (!s.workers.empty()) {
    s.job.stop = true;
    s.publish();  // wakes the sleepers too
    for (auto& w : s.workers) w.join();
    s.workers.clear();
    s.job.stop = false;
  }
  size_ = threads;
  s.pauses = threads <= usable_cpus() ? 2000 : 4;
  s.done = std::vector<Flag>(static_cast<std::size_t>(threads));
  s.arrived = std::vector<Flag>(static_cast<std::size_t>(threads));
  const std::uint64_t now = s.job.generation.load(std::memory_order_relaxed);
  for (int t = 1; t < threads; ++t) s.workers.emplace_back([&s, this, t, now] { s.work(this, t, now); });
}

void ThreadTeam::dispatch(void (*fn)(void*, int, int), void* body) {
  State& s = *state_;
  s.job.fn = fn;
  s.job.body = body;
  s.job.nt = size_;
  s.publish();
  const std::uint64_t g = s.job.generation.load(std::memory_order_relaxed);
  const ThreadTeam* outer = t_inside;
  t_inside = this;
  s.call(0, size_);
  t_inside = outer;
  Backoff backoff(s.pauses);
  for (int t = 1; t < size_; ++t)
    while (s.done[static_cast<std::size_t>(t)].value.load(std::memory_order_acquire) != g) backoff();
  if (s.failed.load(std::memory_order_acquire)) {
    // Every thread has left the body: the barrier's counts start again.
    for (auto& a : s.arrived) a.value.store(0, std::memory_order_relaxed);
    s.failed.store(false, std::memory_order_relaxed);
    std::exception_ptr e;
    std::swap(e, s.error);
    std::rethrow_exception(e);
  }
}

void ThreadTeam::barrier(int t, int nt) {
  if (nt <= 1) return;
  State& s = *state_;
  Flag& mine = s.arrived[static_cast<std::size_t>(t)];
  const std::uint64_t epoch = mine.value.load(std::memory_order_relaxed) + 1;
  mine.value.store(epoch, std::memory_order_release);
  Backoff backoff(s.pauses);
  for (int u = 0; u < nt; ++u) {
    if (u == t) continue;
    const Flag& other = s.arrived[static_cast<std::size_t>(u)];
    while (other.value.load(std::memory_order_acquire) < epoch) {
      if (s.failed.load(std::memory_order_relaxed)) throw Abandoned{};
      backoff();
    }
  }
}

ThreadTeam& team() {
  static ThreadTeam process_team;
  return process_team;
}

}  // namespace gouge
