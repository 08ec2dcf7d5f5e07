// Kernel weights, written once for every backend (STYLE.md §2).
#include <inkwell/filters/kernels.h>
#include <inkwell/gbuffer/status.h>

#include <cstddef>
#include <string>

namespace inkwell::filters {

namespace {

// The largest response to a unit step between two pixels. Along the derivative
// axis the best placement puts every positive tap on the high side; across it
// the step is constant, so the smoothing taps contribute their sum.
float step_response_of(const SeparableKernel& k) {
  float positive = 0, smoothing = 0;
  for (float d : k.derivative) positive += d > 0 ? d : 0;
  for (float s : k.smoothing) smoothing += s;
  return positive * smoothing;
}

// Our own contract: antisymmetric derivative, symmetric smoothing, same odd length.
void check_shape(const SeparableKernel& k) {
  const size_t n = k.derivative.size();
  INKWELL_CHECK(n % 2 == 1 && k.smoothing.size() == n, "kernel taps must have the same odd length");
  for (size_t i = 0; i < n; ++i) {
    INKWELL_CHECK(k.derivative[i] == -k.derivative[n - 1 - i], "derivative taps must be antisymmetric");
    INKWELL_CHECK(k.smoothing[i] == k.smoothing[n - 1 - i], "smoothing taps must be symmetric");
  }
}

}  // namespace

const char* to_string(KernelKind kind) {
  switch (kind) {
    case KernelKind::Sobel3: return "sobel3";
    case KernelKind::Sobel5: return "sobel5";
    case KernelKind::Scharr3: return "scharr3";
    case KernelKind::Prewitt3: return "prewitt3";
  }
  return "unknown";
}

bool parse_kernel_kind(const std::string& name, KernelKind& out) {
  for (KernelKind k : {KernelKind::Sobel3, KernelKind::Sobel5, KernelKind::Scharr3, KernelKind::Prewitt3}) {
    if (name == to_string(k)) {
      out = k;
      return true;
    }
  }
  return false;
}

SeparableKernel kernel_weights(KernelKind kind) {
  SeparableKernel k;
  switch (kind) {
    case KernelKind::Sobel3:
      k.derivative = {-1, 0, 1};
      k.smoothing = {1, 2, 1};
      k.second = {1, -2, 1};
      break;
    case KernelKind::Sobel5:
      k.derivative = {-1, -2, 0, 2, 1};
      k.smoothing = {1, 4, 6, 4, 1};
      k.second = {1, 0, -2, 0, 1};  // OpenCV getDerivKernels(2, 0, 5)
      break;
    case KernelKind::Scharr3:
      k.derivative = {-1, 0, 1};
      k.smoothing = {3, 10, 3};
      k.second = {1, -2, 1};
      break;
    case KernelKind::Prewitt3:
      k.derivative = {-1, 0, 1};
      k.smoothing = {1, 1, 1};
      k.second = {1, -2, 1};
      break;
  }
  INKWELL_CHECK(!k.derivative.empty(), "unknown KernelKind " + std::to_string(static_cast<int>(kind)));
  check_shape(k);
  k.step_response = step_response_of(k);
  return k;
}

DerivativeHalves derivative_halves(const SeparableKernel& k, int stride) {
  INKWELL_CHECK(stride >= 1, "derivative_halves: stride must be >= 1");
  const int r = k.radius();
  DerivativeHalves h;
  h.plus.assign(static_cast<size_t>(2 * r * stride + 1), 0.f);
  h.minus.assign(h.plus.size(), 0.f);
  for (int i = -r; i <= r; ++i) {
    const float d = k.derivative[static_cast<size_t>(i + r)];
    const size_t at = static_cast<size_t>((i + r) * stride);
    if (d > 0) h.plus[at] = d;
    if (d < 0) h.minus[at] = -d;
  }
  return h;
}

std::vector<float> normalized_smoothing(const SeparableKernel& k) {
  std::vector<float> smooth = k.smoothing;
  float sum = 0;
  for (float s : smooth) sum += s;
  for (float& s : smooth) s /= sum;
  return smooth;
}

}  // namespace inkwell::filters
