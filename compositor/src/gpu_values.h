// The graph's values that live on the GPU (value.h's GpuValue) for the GL nodes: an RGBA32F
// image texture, and the G-buffer pass's targets. Private; built with inkwell::gl only.
#pragma once

#ifdef INKWELL_HAVE_GL
#include <inkwell/compositor/value.h>
#include <inkwell/filters/ink.h>
#include <inkwell/gl/ink_gl.h>
#include <inkwell/gl/pass_textures.h>

#include <memory>

namespace inkwell::compositor::detail {

/// A premultiplied RGBA32F image, texel row 0 = image row 0; download = gl::read_back. The toon
/// pass's colour downloads through the pass's own read-back (render_toon's bytes exactly: its
/// decode clears non-finite fragments).
class GpuImage final : public GpuValue {
 public:
  explicit GpuImage(std::shared_ptr<gl::Texture> t) : texture(std::move(t)) {}
  explicit GpuImage(std::shared_ptr<const gl::ToonTextures> pass) : texture(pass->color), toon(std::move(pass)) {}
  size_t bytes() const override { return toon ? toon->bytes() : texture->bytes(); }
  Status download(Value& cpu) const override;
  std::shared_ptr<gl::Texture> texture;
  std::shared_ptr<const gl::ToonTextures> toon;  ///< set for render_toon's image
};

/// render_gbuffer's targets; download = gl::read_back, render_gbuffer's bytes exactly.
class GpuGBuffer final : public GpuValue {
 public:
  explicit GpuGBuffer(gl::GBufferTextures t) : textures(std::move(t)) {}
  size_t bytes() const override { return textures.bytes(); }
  Status download(Value& cpu) const override;
  gl::GBufferTextures textures;
};

/// The GPU form of `v` when it is that kind of GPU value, else nullptr.
const GpuImage* gpu_image(const Value& v);
const GpuGBuffer* gpu_gbuffer(const Value& v);

/// What detect_ink_textures reads of the pass's targets (their own layout: depth in the float32
/// surface's alpha or the packed codes, R32UI ids, the R8 coverage as valid without ids).
gl::InkTextureInputs ink_texture_inputs(const gl::GBufferTextures& t);

}  // namespace inkwell::compositor::detail
#endif
