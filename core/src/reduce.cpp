#include "gouge/reduce.hpp"

#include <atomic>

namespace gouge {

namespace {
std::atomic<std::size_t> g_parallel_min_items{1024};
}  // namespace

std::size_t parallel_min_items() { return g_parallel_min_items.load(std::memory_order_relaxed); }
void set_parallel_min_items(std::size_t items) { g_parallel_min_items.store(items, std::memory_order_relaxed); }

}  // namespace gouge
