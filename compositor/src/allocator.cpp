// keep_large_buffers_in_heap (allocator.h).
#include <inkwell/compositor/allocator.h>

#include <cstdint>
#include <cstdlib>  // defines __GLIBC__ (through features.h) on glibc

#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#endif

namespace inkwell::compositor {

namespace {

#if defined(__GLIBC__)
// Grows the heap by `bytes` once and marks that range MADV_HUGEPAGE, then frees it back to
// the heap (the trim threshold keeps it there). Later planes carved from it fault in 2 MiB
// pages: on the 2-core VM a 4 KiB first-touch fault costs ~14 us, so the ~400 MiB a 1080p
// composite touches cost ~1.4 s in faults with 4 KiB pages and ~0.1-0.7 s with 2 MiB ones.
// Nothing becomes resident here: the pages are only reserved. madvise() may fail (THP
// "never", or a malloc that is not glibc's, e.g. under ASan); that changes speed only.
bool reserve_heap_in_huge_pages(std::size_t bytes) {
  void* block = std::malloc(bytes);
  if (!block) return false;
  constexpr std::uintptr_t huge = std::uintptr_t{2} << 20;
  const auto begin = (reinterpret_cast<std::uintptr_t>(block) + huge - 1) & ~(huge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(block) + bytes) & ~(huge - 1);
  const bool ok = end > begin && madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE) == 0;
  std::free(block);
  return ok;
}
#endif

}  // namespace

bool keep_large_buffers_in_heap() {
#if defined(__GLIBC__)
  const int mmap_ok = mallopt(M_MMAP_THRESHOLD, 512 << 20);
  const int trim_ok = mallopt(M_TRIM_THRESHOLD, 1 << 30);
  // One arena for every thread: the frame threads then share the heap reserved below and
  // kept by the thresholds above. A thread's own arena grows by separate mmap'd heaps
  // (64 MiB each), so its planes would fault in 4 KiB pages on every frame. The arena
  // lock is taken per allocation; planes are few and large, so it is not contended.
  const int arena_ok = mallopt(M_ARENA_MAX, 1);
  // Just under the mmap threshold, so that the block comes from the heap (brk), not mmap.
  reserve_heap_in_huge_pages((512u << 20) - (4u << 20));
  return mmap_ok == 1 && trim_ok == 1 && arena_ok == 1;
#else
  return false;
#endif
}

}  // namespace inkwell::compositor
