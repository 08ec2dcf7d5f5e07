// vector_isa / set_vector_isa (inkwell/filters/vector_isa.h).
#include <inkwell/filters/vector_isa.h>

#include "vector_isa_dispatch.h"

namespace inkwell::filters {

namespace {

bool cpu_has_avx2() {
#if INKWELL_HAS_AVX2_PATH
  __builtin_cpu_init();  // this runs from a static initializer, possibly before libgcc's own
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

}  // namespace

namespace detail {
// Decided once, at load: the widest the CPU supports.
std::atomic<int> g_avx2_on{cpu_has_avx2() ? 1 : 0};
}  // namespace detail

const char* to_string(VectorIsa isa) { return isa == VectorIsa::Avx2 ? "avx2" : "baseline"; }

VectorIsa vector_isa() { return detail::avx2_on() ? VectorIsa::Avx2 : VectorIsa::Baseline; }

VectorIsa set_vector_isa(VectorIsa isa) {
  detail::g_avx2_on.store(isa == VectorIsa::Avx2 && cpu_has_avx2() ? 1 : 0, std::memory_order_relaxed);
  return vector_isa();
}

}  // namespace inkwell::filters
