// The process's worker threads: every parallel loop of a step runs on them.
//
// Why not OpenMP's regions: on the 2-vCPU VMs gouge is measured on, a
// libgomp region costs 3.1 us and a barrier 1.35-1.6 us (gouge_microbench,
// BM_OpenMPRegion / BM_OpenMPBarrier), against a one-thread step of 23 us
// at 1e3 disks. Most of it is a futex system call: libgomp's barrier wakes
// the team's sleepers through the kernel at every release, whether anyone
// sleeps or not, and even a region skipped by its if() clause (a team of
// one) makes that call: 1.2 us on this VM, one per step of every one-thread
// run (strace). Here a fork is one store that the spinning workers see and
// a join one store per worker that the caller sees: a cache line each way,
// no system call while the workers are awake.
//
// Workers spin between calls for up to kSpinSeconds and then sleep on a
// condition variable; a call wakes them through the kernel only when one
// sleeps (after the output's writes, say, not between a step's loops).
//
// The team's size is the run's thread count (Simulation sets it from
// run.threads); the caller of run() is thread 0. A run() inside a run()
// (a loop inside a loop) runs serially on the calling thread. One thread
// at a time may call run() on a team (a process steps one simulation; a
// sweep runs its cases as processes). Bodies must
// split their work by the thread number they are given, so that what a
// thread computes never decides the bits (balance.hpp's fixed blocks).
#pragma once

#include <cstddef>
#include <memory>
#include <type_traits>

namespace gouge {

class ThreadTeam {
 public:
  // How long an idle worker spins before it sleeps: longer than the serial
  // parts of a step (the wall controller, a rebuild's merge: tens of us),
  // shorter than a snapshot's write.
  static constexpr double kSpinSeconds = 2e-3;

  explicit ThreadTeam(int threads = 1);
  ~ThreadTeam();
  ThreadTeam(const ThreadTeam&) = delete;
  ThreadTeam& operator=(const ThreadTeam&) = delete;

  // Threads in a run() (the caller and size() - 1 workers).
  int size() const { return size_; }
  // Stops the workers and starts threads - 1 new ones. Not from inside run().
  void resize(int threads);
  // Whether the calling thread is inside one of this team's run()s on
  // more than one thread (a worker, or the caller of a forked run()).
  bool inside() const;
  // The nt a run() called now, on this thread, would give its body.
  int width() const { return size_ <= 1 || inside() ? 1 : size_; }
  // The calling thread's number in this team: a worker's t, 0 for any
  // other thread (tests, reports).
  int thread() const;

  // body(t, nt) on every thread t in [0, nt) at once, the caller as t = 0;
  // returns when all have returned. nt = size(), or 1 (body(0, 1) on the
  // caller) when size() is 1 or the caller is inside a run() already. An
  // exception thrown by any thread's body is rethrown here, after every
  // thread has left the body (a thread waiting in barrier() leaves it).
  template <class Body>
  void run(Body&& body) {
    if (width() <= 1) {
      body(0, 1);
      return;
    }
    dispatch(&invoke<std::remove_reference_t<Body>>, &body);
  }

  // Inside run()'s body, on every thread of the call the same number of
  // times: returns when all nt have arrived (what one wrote before, all may
  // read after). Each thread passes the t and nt its body was given; with
  // nt = 1 (a serial run) it returns at once.
  void barrier(int t, int nt);

 private:
  template <class Body>
  static void invoke(void* body, int t, int nt) {
    (*static_cast<Body*>(body))(t, nt);
  }
  void dispatch(void (*fn)(void*, int, int), void* body);

  struct State;
  std::unique_ptr<State> state_;
  int size_ = 1;
};

// The team every engine's loops share (one per process, in gouge_core, so
// that the plugins' loops run on the same threads as the core's).
ThreadTeam& team();

// body(lo, hi) for an even contiguous split of [0, n) over the team's
// threads, as OpenMP's schedule(static) gives, when `worth` (reduce.hpp's
// worth_threads); body(0, n) on the caller otherwise. The split never
// decides a result: body's rows are independent.
template <class Body>
void parallel_ranges(std::size_t n, bool worth, Body&& body) {
  ThreadTeam& t = team();
  if (!worth || t.size() <= 1 || n < 2) {
    body(std::size_t{0}, n);
    return;
  }
  t.run([&](int k, int nt) {
    const std::size_t lo = n * static_cast<std::size_t>(k) / static_cast<std::size_t>(nt);
    const std::size_t hi = n * static_cast<std::size_t>(k + 1) / static_cast<std::size_t>(nt);
    if (lo < hi) body(lo, hi);
  });
}

}  // namespace gouge
