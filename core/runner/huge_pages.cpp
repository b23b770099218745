// The runner's operator new: a block of 2 MB or more starts on a 2 MB
// boundary and asks for transparent huge pages over its whole 2 MB pages,
// as gouge::CacheAligned does for the table columns (column.hpp says why: on
// the AMD EPYC Zen 5 VM a page fault cost ~8 us, and the collider's rebuild
// faults its working arrays in anew each time). This covers the arrays that
// are plain std::vectors (the pair search's scratch, the collider's merge
// index, the force reduction's index): at 1e6 disks the step 0.96x on top of
// the columns' huge pages, the collider 0.70x (docs/performance.md, eleventh
// session). Smaller blocks are glibc's malloc as before. Every block is
// freed by free(), which in glibc takes aligned_alloc's blocks too.
#include <cstdlib>
#include <new>

#include "gouge/column.hpp"

namespace {

void* allocate(std::size_t n) {
  if (n >= gouge::kHugePage) {
    // aligned_alloc wants a multiple of the alignment; the rounded-up tail
    // is never touched, so it costs address space, not memory.
    const std::size_t rounded = (n + gouge::kHugePage - 1) & ~(gouge::kHugePage - 1);
    if (void* p = std::aligned_alloc(gouge::kHugePage, rounded)) {
      gouge::advise_huge_pages(p, n);
      return p;
    }
    throw std::bad_alloc();
  }
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}

}  // namespace

// Every unaligned form, the nothrow ones too: the deletes below free what
// any of them returns, and a form left out would keep the library's (or a
// sanitizer's) allocator, whose blocks free() must not see (AddressSanitizer
// refused std::stable_sort's temporary buffer, taken with nothrow new).
// The aligned forms (std::align_val_t, CacheAligned's) keep the library's,
// new and delete alike.
void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return allocate(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
