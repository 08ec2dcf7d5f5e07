// Private helpers for loops compiled twice (inkwell/filters/vector_isa.h): write the loop once as
// an INKWELL_ALWAYS_INLINE function, call it from a plain wrapper and from an INKWELL_AVX2
// wrapper, and pick the wrapper with avx2_on(). Inlined into the AVX2 wrapper, the loop is
// vectorised for AVX2; inlined into the plain one, for the baseline.
#pragma once

#include <atomic>

#if (defined(__GNUC__) || defined(__clang__)) && (defined(__x86_64__) || defined(__i386__))
#define INKWELL_HAS_AVX2_PATH 1
#define INKWELL_AVX2 __attribute__((target("avx2")))
#else
#define INKWELL_HAS_AVX2_PATH 0
#define INKWELL_AVX2
#endif

#if defined(__GNUC__) || defined(__clang__)
#define INKWELL_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define INKWELL_ALWAYS_INLINE inline
#endif

namespace inkwell::filters::detail {

/// 1 while the AVX2 wrappers are to be used (vector_isa.cpp sets it on first use).
extern std::atomic<int> g_avx2_on;

/// True when the AVX2 wrappers are to be called. A relaxed load: cheap enough per row.
inline bool avx2_on() { return INKWELL_HAS_AVX2_PATH && g_avx2_on.load(std::memory_order_relaxed) == 1; }

}  // namespace inkwell::filters::detail
