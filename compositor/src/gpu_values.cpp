// gpu_values.h: downloads of the GL nodes' GPU values, and the pass targets as ink inputs.
#ifdef INKWELL_HAVE_GL
#include "gpu_values.h"

namespace inkwell::compositor::detail {

Status GpuImage::download(Value& cpu) const {
  PlaneF plane;
  if (toon) {
    gl::ToonResult pass;
    INKWELL_TRY(gl::read_back(texture->context(), *toon, pass));
    plane = std::move(pass.color);
  } else {
    INKWELL_TRY(gl::read_back(texture->context(), *texture, plane));
  }
  cpu.plane = std::make_shared<PlaneF>(std::move(plane));  // non-const: a last consumer may take it
  return {};
}

Status GpuGBuffer::download(Value& cpu) const {
  auto gb = std::make_shared<gbuffer::GBuffer>();
  INKWELL_TRY(gl::read_back(textures.surface->context(), textures, *gb));
  cpu.gbuffer = std::move(gb);
  return {};
}

const GpuImage* gpu_image(const Value& v) { return dynamic_cast<const GpuImage*>(v.gpu.get()); }
const GpuGBuffer* gpu_gbuffer(const Value& v) { return dynamic_cast<const GpuGBuffer*>(v.gpu.get()); }

gl::InkTextureInputs ink_texture_inputs(const gl::GBufferTextures& t) {
  gl::InkTextureInputs in;
  in.width = t.meta.width;
  in.height = t.meta.height;
  if (t.params.format == filters::GBufferFormat::Float32) {
    in.depth = in.normal = t.surface->name();
    in.depth_channel = 3;
  } else {
    in.packed = t.surface->name();
    in.packed_format = t.params.format;
    in.packed_range = t.range;
  }
  // Background texels are cleared to 0: zero depth (float32) or all-zero codes (packed) read as
  // background, as the decode's ids / coverage say; without ids the coverage is given as well.
  in.background_depth = t.params.background_depth;
  if (t.coverage) in.valid = t.coverage->name();
  if (t.object_id) in.object_id = t.object_id->name();
  if (t.material_id) in.material_id = t.material_id->name();
  in.normal_space = t.meta.normal_space;
  in.intrinsics = t.meta.intrinsics;
  in.top_row_first = true;  // the pass draws image row 0 into texel row 0
  return in;
}

}  // namespace inkwell::compositor::detail
#endif
