// A table column: a std::vector whose storage starts on a cache line.
//
// Why: std::allocator's storage is 16-byte aligned (glibc's malloc), so every
// other 32-byte load or store of the kernels' four-lane loops over a column
// (gouge/lanes.hpp) straddled two cache lines. On the AMD EPYC VM at 1e6
// disks, columns on 64-byte boundaries made the integrator 0.83x and the step
// 0.93x (docs/performance.md, "eighth session").
#pragma once

#include <cstddef>
#include <new>
#include <vector>

namespace gouge {

inline constexpr std::size_t kCacheLine = 64;

template <class T>
struct CacheAligned {
  using value_type = T;
  CacheAligned() = default;
  template <class U>
  CacheAligned(const CacheAligned<U>&) noexcept {}  // NOLINT: rebinding, as std::allocator
  T* allocate(std::size_t n) {
    return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t{kCacheLine}));
  }
  // The unsized form: clang offers the sized one only with -fsized-deallocation.
  void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, std::align_val_t{kCacheLine}); }
  friend bool operator==(const CacheAligned&, const CacheAligned&) { return true; }
  friend bool operator!=(const CacheAligned&, const CacheAligned&) { return false; }
};

template <class T>
using Column = std::vector<T, CacheAligned<T>>;

}  // namespace gouge
