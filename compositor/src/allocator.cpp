// keep_large_buffers_in_heap (allocator.h).
#include <inkwell/compositor/allocator.h>

#include <cstdlib>  // defines __GLIBC__ (through features.h) on glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace inkwell::compositor {

bool keep_large_buffers_in_heap() {
#if defined(__GLIBC__)
  const int mmap_ok = mallopt(M_MMAP_THRESHOLD, 512 << 20);
  const int trim_ok = mallopt(M_TRIM_THRESHOLD, 1 << 30);
  return mmap_ok == 1 && trim_ok == 1;
#else
  return false;
#endif
}

}  // namespace inkwell::compositor
