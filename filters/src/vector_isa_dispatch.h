// Private helpers for loops compiled once per instruction set (inkwell/filters/vector_isa.h):
// write the loop as an INKWELL_ALWAYS_INLINE function `body`, then INKWELL_VECTOR_DISPATCH
// defines `name`, which calls `body` inlined into a wrapper compiled for the instruction set in
// use (baseline x86-64 or AVX2), so that the loop is vectorised for it. (An AVX-512 build of
// the same loops measured no faster on the 2-core Zen 5 VM, so there is none.)
#pragma once

#include <atomic>

#if (defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__)
#define INKWELL_HAS_WIDE_PATHS 1
#define INKWELL_AVX2 __attribute__((target("avx2")))
#else
#define INKWELL_HAS_WIDE_PATHS 0
#define INKWELL_AVX2
#endif

#if defined(__GNUC__) || defined(__clang__)
#define INKWELL_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define INKWELL_ALWAYS_INLINE inline
#endif

namespace inkwell::filters::detail {

/// The instruction set in use, as VectorIsa's value (vector_isa.cpp sets it at load).
extern std::atomic<int> g_vector_isa;

/// 0 baseline, 1 AVX2. A relaxed load: cheap enough per row.
inline int vector_isa_level() { return INKWELL_HAS_WIDE_PATHS ? g_vector_isa.load(std::memory_order_relaxed) : 0; }

}  // namespace inkwell::filters::detail

// `ret name params` calling `body args` on the instruction set in use, e.g.
//   INKWELL_VECTOR_DISPATCH(void, scale_row, scale_row_body, (const float* v, int n, float* o), (v, n, o))
// (params and args in parentheses). `name` has the linkage the macro is expanded with
// (inside an anonymous namespace, internal).
#define INKWELL_VECTOR_DISPATCH(ret, name, body, params, args)                       \
  inline ret name##_baseline params { return body args; }                           \
  INKWELL_AVX2 inline ret name##_avx2 params { return body args; }                  \
  inline ret name params {                                                           \
    return ::inkwell::filters::detail::vector_isa_level() == 1 ? name##_avx2 args    \
                                                               : name##_baseline args; \
  }
