// A table column: a std::vector whose storage starts on a cache line.
//
// Why: std::allocator's storage is 16-byte aligned (glibc's malloc), so every
// other 32-byte load or store of the kernels' four-lane loops over a column
// (gouge/lanes.hpp) straddled two cache lines. On the AMD EPYC VM at 1e6
// disks, columns on 64-byte boundaries made the integrator 0.83x and the step
// 0.93x (docs/performance.md, "eighth session").
//
// A block of 2 MB or more starts on a 2 MB boundary and asks the kernel for
// transparent huge pages (madvise; the Debian default of
// /sys/kernel/mm/transparent_hugepage/enabled is `madvise`) over its whole
// 2 MB pages: a first touch then faults once per 2 MB, not once per 4 KB.
// The collider's rebuild hands the law's records back to the system and
// makes new tables, so a large run faults in its columns again at every
// rebuild; on the AMD EPYC Zen 5 VM a fault cost ~8 us, and at 1e6 disks
// page faults were 13 % of the step (docs/performance.md, eleventh
// session). The tail beyond the last whole 2 MB page keeps small pages, so
// the resident set grows by no more than the vector's spare capacity.
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <new>
#include <vector>

namespace gouge {

inline constexpr std::size_t kCacheLine = 64;
inline constexpr std::size_t kHugePage = std::size_t{2} << 20;

// The alignment of a block of `bytes`: a cache line, or a huge page for a
// block that holds one.
constexpr std::size_t block_alignment(std::size_t bytes) { return bytes < kHugePage ? kCacheLine : kHugePage; }

// Asks for huge pages over the whole 2 MB pages of a block that starts on
// one (a hint: without THP, or with it off, nothing changes).
inline void advise_huge_pages(void* p, std::size_t bytes) noexcept {
#if defined(MADV_HUGEPAGE)
  if (bytes >= kHugePage) (void)::madvise(p, bytes & ~(kHugePage - 1), MADV_HUGEPAGE);
#else
  (void)p, (void)bytes;
#endif
}

template <class T>
struct CacheAligned {
  using value_type = T;
  CacheAligned() = default;
  template <class U>
  CacheAligned(const CacheAligned<U>&) noexcept {}  // NOLINT: rebinding, as std::allocator
  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    void* p = ::operator new(bytes, std::align_val_t{block_alignment(bytes)});
    advise_huge_pages(p, bytes);
    return static_cast<T*>(p);
  }
  // The unsized form: clang offers the sized one only with -fsized-deallocation.
  void deallocate(T* p, std::size_t n) noexcept { ::operator delete(p, std::align_val_t{block_alignment(n * sizeof(T))}); }
  friend bool operator==(const CacheAligned&, const CacheAligned&) { return true; }
  friend bool operator!=(const CacheAligned&, const CacheAligned&) { return false; }
};

template <class T>
using Column = std::vector<T, CacheAligned<T>>;

}  // namespace gouge
