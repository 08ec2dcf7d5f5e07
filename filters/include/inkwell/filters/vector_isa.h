// Which instruction set the ink filters' hot loops run on. The loops are written once; each is
// compiled for baseline x86-64 (SSE2, 4 float lanes) and, with GCC or Clang on x86-64, for AVX2
// (8 lanes); the widest the CPU supports is used. Both give the same values bit for bit: the
// same IEEE operations in the same order per lane, no reassociation, and no FMA contraction
// (-ffp-contract=off, cmake/InkwellOptions.cmake; AVX2 alone has no FMA either). The switch exists so
// that tests can check that claim and benchmarks can time one against another.
#pragma once

namespace inkwell::filters {

enum class VectorIsa { Baseline, Avx2 };  // narrowest to widest

const char* to_string(VectorIsa isa);  ///< "baseline", "avx2"

/// The instruction set in use: the widest the CPU has and the build compiled in, unless
/// set_vector_isa chose otherwise.
VectorIsa vector_isa();

/// Use `isa` from now on, process-wide (not meant to change while filters run). A request the
/// CPU or the build cannot honour falls back to Baseline. Returns the instruction set in use.
VectorIsa set_vector_isa(VectorIsa isa);

}  // namespace inkwell::filters
