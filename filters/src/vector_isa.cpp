// vector_isa / set_vector_isa (inkwell/filters/vector_isa.h).
#include <inkwell/filters/vector_isa.h>

#include "vector_isa_dispatch.h"

namespace inkwell::filters {

namespace {

// The widest instruction set the CPU supports among those compiled in.
VectorIsa widest_supported() {
#if INKWELL_HAS_WIDE_PATHS
  __builtin_cpu_init();  // this runs from a static initializer, possibly before libgcc's own
  if (__builtin_cpu_supports("avx2")) return VectorIsa::Avx2;
#endif
  return VectorIsa::Baseline;
}

}  // namespace

namespace detail {
// Decided once, at load: the widest the CPU supports.
std::atomic<int> g_vector_isa{static_cast<int>(widest_supported())};
}  // namespace detail

const char* to_string(VectorIsa isa) {
  switch (isa) {
    case VectorIsa::Avx2: return "avx2";
    case VectorIsa::Baseline: break;
  }
  return "baseline";
}

VectorIsa vector_isa() { return static_cast<VectorIsa>(detail::vector_isa_level()); }

VectorIsa set_vector_isa(VectorIsa isa) {
  const VectorIsa widest = widest_supported();
  detail::g_vector_isa.store(static_cast<int>(static_cast<int>(isa) <= static_cast<int>(widest) ? isa : VectorIsa::Baseline),
                             std::memory_order_relaxed);
  return vector_isa();
}

}  // namespace inkwell::filters
