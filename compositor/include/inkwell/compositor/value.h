// Values that flow along graph edges. Results are shared and immutable once a
// node produced them; the evaluator drops its reference after the last consumer.
#pragma once

#include <inkwell/gbuffer/gbuffer.h>
#include <inkwell/gbuffer/plane.h>

#include <memory>

namespace inkwell::compositor {

enum class ValueType {
  GBuffer,  ///< a gbuffer::GBuffer
  Image,    ///< 4-channel RGBA, linear, premultiplied
  Mask,     ///< 1-channel coverage in [0, 1]
};
const char* to_string(ValueType type);

struct Value {
  ValueType type = ValueType::Image;
  std::shared_ptr<const gbuffer::GBuffer> gbuffer;  ///< set when type == GBuffer
  std::shared_ptr<const PlaneF> plane;              ///< set when type == Image or Mask

  static Value of_gbuffer(std::shared_ptr<const gbuffer::GBuffer> gb);
  static Value of_image(PlaneF image);
  static Value of_mask(PlaneF mask);
  /// Bytes this value owns (0 for a G-buffer borrowed from the caller).
  size_t bytes() const;
  bool owned = true;
};

}  // namespace inkwell::compositor
