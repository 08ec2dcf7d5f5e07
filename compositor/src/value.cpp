#include <inkwell/compositor/value.h>

namespace inkwell::compositor {

const char* to_string(ValueType type) {
  switch (type) {
    case ValueType::GBuffer: return "gbuffer";
    case ValueType::Image: return "image";
    case ValueType::Mask: return "mask";
  }
  return "?";
}

Value Value::of_gbuffer(std::shared_ptr<const gbuffer::GBuffer> gb) {
  Value v;
  v.type = ValueType::GBuffer;
  v.gbuffer = std::move(gb);
  return v;
}

Value Value::of_image(PlaneF image) {
  Value v;
  v.type = ValueType::Image;
  // A non-const object behind the const pointer: its last consumer may take it (run.cpp).
  v.plane = std::make_shared<PlaneF>(std::move(image));
  return v;
}

Value Value::of_mask(PlaneF mask) {
  Value v;
  v.type = ValueType::Mask;
  v.plane = std::make_shared<PlaneF>(std::move(mask));
  return v;
}

Value Value::of_gpu(ValueType type, std::shared_ptr<const GpuValue> gpu) {
  Value v;
  v.type = type;
  v.gpu = std::move(gpu);
  return v;
}

size_t Value::bytes() const {
  if (!owned) return 0;
  if (gbuffer) return gbuffer->bytes();
  if (plane) return plane->bytes();
  return 0;
}

}  // namespace inkwell::compositor
