// One parallel region for the engines of a step instead of one per loop.
//
// Without a team every parallel loop of every engine opens and joins its
// own OpenMP region: about 1 µs each on the AMD EPYC VM, six a step, a
// tenth of a two-thread step at 2000 disks (docs/performance.md, "Two
// threads"). With one, Simulation::step opens a single region for the
// consecutive engines that declare Engine::runs_in_team(), and calls their
// step() on every thread of it at once; their loops share the work out
// (team::for_each, an orphaned `omp for`: a barrier of ~0.3 µs, no fork),
// their serial parts run on one thread (team::single), and the same fixed
// static split of particles and contacts keeps each core on its own rows
// from one engine to the next.
//
// The rules for a team engine's step(), which every thread runs:
//  - Shared state (the scene, the engine's members) is written only inside
//    for_each (each block its own rows) or single. Outside them the code is
//    replicated: every thread computes the same locals from the same data.
//  - Every thread reaches the same constructs in the same order: a
//    condition in front of a construct reads nothing that a construct
//    since the last barrier wrote (a `single` that grows a vector must not
//    sit behind `if (v.size() < n)`: put the test inside it).
//  - The step ends with a construct (its barrier): the next engine reads
//    what this one wrote.
//  - Throw only inside for_each and single bodies: the team catches it,
//    every thread leaves the step at the construct's end, and run()
//    rethrows the first exception after the region. (Replicated code that
//    throws on one thread and not on the other would leave the other
//    waiting at the next barrier.)
// Outside a team (one thread, a small scene, a test) the same calls run as
// before: for_each opens its own region when `worth`, single just calls.
// The blocks are the same either way, so are the bits.
#pragma once

#include <cstddef>
#include <exception>
#include <functional>

namespace gouge::team {

// True on every thread of a team while it runs team engines, false outside
// a team and on the thread inside a team::single.
bool here() noexcept;

namespace detail {
void set_here(bool on) noexcept;
void fail(std::exception_ptr e) noexcept;  // keeps the first
bool failed() noexcept;
// Thrown on every thread at once at the end of a construct in which one
// failed: the threads leave the step together.
struct Abort {};
inline void check() {
  if (failed()) throw Abort{};
}
}  // namespace detail

// Runs body() on every thread of one parallel region (the scene's thread
// count) as a team, here() true inside; rethrows the first exception a
// construct caught once every thread has left. Not nested.
void run(const std::function<void()>& body);

// body(b) for b in [0, count) in a static split over the threads (the split
// `omp parallel for schedule(static)` makes), a barrier at the end. Outside
// a team: a region of its own when `worth`, else one thread.
template <class Body>
void for_each(std::size_t count, bool worth, Body&& body) {
  if (!here()) {
#pragma omp parallel for schedule(static) if (worth)
    for (std::size_t b = 0; b < count; ++b) body(b);
    return;
  }
  bool stop = false;
#pragma omp for schedule(static)
  for (std::size_t b = 0; b < count; ++b) {
    if (stop) continue;
    try {
      body(b);
    } catch (...) {
      detail::fail(std::current_exception());
      stop = true;
    }
  }
  detail::check();
}

// body() on one thread, the others waiting at its end (its writes are then
// seen by all). Inside it here() is false: what it calls runs as outside a
// team (an `omp parallel` there is nested, so one thread).
template <class Body>
void single(Body&& body) {
  if (!here()) {
    body();
    return;
  }
#pragma omp single
  {
    detail::set_here(false);
    try {
      body();
    } catch (...) {
      detail::fail(std::current_exception());
    }
    detail::set_here(true);
  }
  detail::check();
}

// single() that hands f()'s value to every thread.
template <class T, class F>
T single_value(F&& f) {
  if (!here()) return f();
  T v{};
#pragma omp single copyprivate(v)
  {
    detail::set_here(false);
    try {
      v = f();
    } catch (...) {
      detail::fail(std::current_exception());
    }
    detail::set_here(true);
  }
  detail::check();
  return v;
}

}  // namespace gouge::team
