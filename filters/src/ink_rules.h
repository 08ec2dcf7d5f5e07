// The CPU side of filters/shaders/ink_rules.glsl: the shared text compiled as C++ (scalar
// functions, always inlined so that the vectorised row loops keep vectorising), in
// inkwell::filters::rules. Private to inkwell_filters.
#pragma once

#include <algorithm>
#include <cmath>

namespace inkwell::filters::rules {

using std::abs;
using std::clamp;
using std::sqrt;

#define INK_FN inline __attribute__((always_inline))
#define INK_REAL double
#define INK_D(x) x
#include "ink_rules.glsl"
#undef INK_FN
#undef INK_REAL
#undef INK_D

}  // namespace inkwell::filters::rules
