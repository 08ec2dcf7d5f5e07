// Values that flow along graph edges. Results are shared and immutable once a
// node produced them; the evaluator drops its reference after the last consumer.
#pragma once

#include <inkwell/gbuffer/gbuffer.h>
#include <inkwell/gbuffer/plane.h>
#include <inkwell/gbuffer/status.h>

#include <memory>

namespace inkwell::compositor {

enum class ValueType {
  GBuffer,  ///< a gbuffer::GBuffer
  Image,    ///< 4-channel RGBA, linear, premultiplied
  Mask,     ///< 1-channel coverage in [0, 1]
};
const char* to_string(ValueType type);

struct Value;

/// A result a GL node left on the GPU (textures of this thread's context), owned by the graph
/// like any result: freed after its last consumer. A node whose NodeType::takes_gpu_values says
/// so gets it as it is; every other consumer, and a requested output, gets it downloaded first
/// (once: the evaluator keeps the CPU copy for later consumers).
class GpuValue {
 public:
  virtual ~GpuValue() = default;
  virtual size_t bytes() const = 0;  ///< GPU memory held
  /// The CPU form: fills `cpu`'s plane (Image, Mask) or gbuffer (GBuffer).
  virtual Status download(Value& cpu) const = 0;
};

struct Value {
  ValueType type = ValueType::Image;
  std::shared_ptr<const gbuffer::GBuffer> gbuffer;  ///< set when type == GBuffer (on the CPU)
  std::shared_ptr<const PlaneF> plane;              ///< set when type == Image or Mask (on the CPU)
  std::shared_ptr<const GpuValue> gpu;              ///< set instead when the value is on the GPU

  static Value of_gbuffer(std::shared_ptr<const gbuffer::GBuffer> gb);
  static Value of_image(PlaneF image);
  static Value of_mask(PlaneF mask);
  static Value of_gpu(ValueType type, std::shared_ptr<const GpuValue> gpu);
  bool on_gpu() const { return gpu != nullptr; }
  /// CPU bytes this value owns (0 for a G-buffer borrowed from the caller or a GPU value).
  size_t bytes() const;
  bool owned = true;
};

}  // namespace inkwell::compositor
