// Working memory shared by whoever is running: an engine inside its step()
// (cundall_strack's force records), the core between steps (the critical
// timestep's per-particle sums). Its contents are undefined as soon as its
// user returns. One buffer for the scene, so that these uses take the same
// memory instead of adding up at the run's peak; the collider releases it
// before a pair-list rebuild, whose own working arrays then take its place
// (at 1e6 disks the force records are 77 B per disk, the rebuild's arrays
// about as much).
#pragma once

#include <cstddef>
#include <vector>

#include "gouge/column.hpp"

namespace gouge {

// Gives a vector's memory back to the system (clear() keeps the capacity).
template <class V>
void free_vector(V& v) {
  V().swap(v);
}

class Workspace {
 public:
  Workspace() = default;
  // Not part of a scene's value: a copy starts empty.
  Workspace(const Workspace&) {}
  Workspace& operator=(const Workspace&) { return *this; }
  Workspace(Workspace&&) noexcept = default;
  Workspace& operator=(Workspace&&) noexcept = default;

  // At least `count` doubles, uninitialised (null for 0 on a fresh
  // workspace). Grows to the exact size and a little room, never by
  // doubling: at a million disks one doubling is 77 B per disk.
  double* doubles(std::size_t count) {
    if (count > v_.capacity()) {
      free_vector(v_);  // the old contents are dead: no copy
      v_.reserve(count + count / 256 + 64);
    }
    if (count > v_.size()) v_.resize(count);
    return v_.data();
  }
  // Returns the memory to the system.
  void release() { free_vector(v_); }
  std::size_t bytes() const { return v_.capacity() * sizeof(double); }

 private:
  Column<double> v_;  // on cache lines: the law stores its records four doubles at a time
};

}  // namespace gouge
