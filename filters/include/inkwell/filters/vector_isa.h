// Which instruction set the ink filters' hot loops run on. The loops are written once; each is
// compiled for baseline x86-64 (SSE2, 4 float lanes) and, where the compiler can, for AVX2
// (8 lanes), and the widest the CPU supports is used. Both give the same values bit for bit:
// the same IEEE operations in the same order per lane, no FMA contraction (AVX2 does not
// include FMA) and no reassociation. The switch exists so that tests can check that claim and
// benchmarks can time one against the other.
#pragma once

namespace inkwell::filters {

enum class VectorIsa { Baseline, Avx2 };

const char* to_string(VectorIsa isa);  ///< "baseline", "avx2"

/// The instruction set in use: AVX2 when the CPU has it and it was compiled in, unless
/// set_vector_isa chose otherwise.
VectorIsa vector_isa();

/// Use `isa` from now on, process-wide (not meant to change while filters run). A request the
/// CPU or the build cannot honour falls back to Baseline. Returns the instruction set in use.
VectorIsa set_vector_isa(VectorIsa isa);

}  // namespace inkwell::filters
