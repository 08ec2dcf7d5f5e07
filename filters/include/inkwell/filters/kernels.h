// Edge kernels, defined once: sobel() and separable_filter() pass these weights to OpenCV's
// sepFilter2D, detect_ink's fused band filters (filters/src/band_filter.h) and the GLSL path
// (uniforms) use the same numbers.
//
// Every kernel is separable: derivative taps along the filtered axis, smoothing
// taps across it. `step_response` is the largest response of the kernel to a unit
// step between two pixels; dividing by it makes a step of height h read h,
// whatever the kernel, so thresholds mean the same for every kind.
// step_response = sum(smoothing) * (sum of the positive derivative taps):
// sobel3 4, sobel5 48, scharr3 16, prewitt3 3.
// Note: step-normalised, a linear ramp of slope s (per pixel) reads
// s * sum(i * derivative[i]) / (sum of positive taps): 2s for the 3-tap kernels
// (a central difference spans two pixels), 8s/3 for sobel5.
// Taps are correlation weights: tap i multiplies the pixel at offset i - radius,
// so the derivative is positive where values increase along the axis.
#pragma once

#include <string>
#include <vector>

namespace inkwell::filters {

enum class KernelKind { Sobel3, Sobel5, Scharr3, Prewitt3 };

/// "sobel3", "sobel5", "scharr3", "prewitt3" ("unknown" for a value outside the enum).
const char* to_string(KernelKind kind);
/// Inverse of to_string; false if the name is unknown.
bool parse_kernel_kind(const std::string& name, KernelKind& out);

struct SeparableKernel {
  std::vector<float> derivative;  ///< first-derivative taps, odd length, antisymmetric
  std::vector<float> smoothing;   ///< smoothing taps, same length, symmetric
  float step_response = 1;        ///< response to a unit step (see above), > 0
  /// Second-derivative taps, same length, symmetric, summing to 0 ([1,-2,1], Sobel5 [1,0,-2,0,1]).
  /// Normalised so that a step from a to b reads b - a on the pixel next to it (on the a side).
  std::vector<float> second;
  int radius() const { return static_cast<int>(derivative.size() / 2); }
};

/// The derivative split into its two sides, as non-negative taps: plus = the taps on the +x side,
/// minus = the mirrored taps on the -x side, so derivative = plus - minus. `stride` spreads the
/// taps `stride` pixels apart (a dilated kernel, length 2 * radius * stride + 1), measuring a
/// change across a wider baseline with the same weights.
struct DerivativeHalves {
  std::vector<float> plus;
  std::vector<float> minus;
};
DerivativeHalves derivative_halves(const SeparableKernel& k, int stride = 1);

/// k.smoothing scaled to sum 1 (summed, then divided, in float and tap order), the smoothing
/// across the depth second difference on every backend: a step from a to b then reads b - a.
/// Cost: O(taps).
std::vector<float> normalized_smoothing(const SeparableKernel& k);

/// The weights of `kind` (integer-valued, as published; not normalised). Cost: O(taps).
SeparableKernel kernel_weights(KernelKind kind);

}  // namespace inkwell::filters
