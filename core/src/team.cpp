#include "gouge/team.hpp"

#include <omp.h>

#include <atomic>
#include <mutex>

#include "gouge/error.hpp"

namespace gouge::team {

namespace {
thread_local bool t_here = false;
std::atomic<bool> g_failed{false};
std::mutex g_mutex;
std::exception_ptr g_first;
}  // namespace

bool here() noexcept { return t_here; }

namespace detail {
void set_here(bool on) noexcept { t_here = on; }
void fail(std::exception_ptr e) noexcept {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (!g_first) g_first = std::move(e);
  g_failed.store(true, std::memory_order_relaxed);  // the construct's barrier publishes it
}
bool failed() noexcept { return g_failed.load(std::memory_order_relaxed); }
}  // namespace detail

void run(const std::function<void()>& body) {
  if (t_here || omp_in_parallel()) throw Error("team::run inside a parallel region: teams do not nest");
  g_failed.store(false, std::memory_order_relaxed);
  g_first = nullptr;
#pragma omp parallel
  {
    t_here = true;
    try {
      body();
    } catch (const detail::Abort&) {
      // Every thread left at the same construct's end; the cause is kept.
    } catch (...) {
      // Thrown outside a construct (replicated code): every thread must
      // have thrown here too, or the others wait at their next barrier
      // (team.hpp's rules).
      detail::fail(std::current_exception());
    }
    t_here = false;
  }
  if (g_failed.load(std::memory_order_relaxed)) {
    std::exception_ptr e = g_first;
    g_first = nullptr;
    g_failed.store(false, std::memory_order_relaxed);
    std::rethrow_exception(e);
  }
}

}  // namespace gouge::team
