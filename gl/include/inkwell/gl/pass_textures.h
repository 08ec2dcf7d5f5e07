// What the mesh passes render, left on the GPU: their targets handed over as textures instead
// of being read back, so that a GL chain (G-buffer pass -> GLSL ink -> over) never leaves the
// GPU until an output is written. read_back() is the one read-back-and-decode step: the
// render_* functions are render_*_textures followed by read_back, so both give the same bytes.
#pragma once

#include <inkwell/filters/packed_format.h>
#include <inkwell/gbuffer/gbuffer.h>
#include <inkwell/gbuffer/status.h>
#include <inkwell/gl/context.h>
#include <inkwell/gl/gbuffer_pass.h>
#include <inkwell/gl/toon_pass.h>
#include <inkwell/scene/scene.h>

#include <array>
#include <cstddef>
#include <memory>

namespace inkwell::gl {

/// GL_RGBA32F, for callers without GL headers: the format of every image the graph keeps on the GPU.
inline constexpr unsigned kTextureRgba32F = 0x8814;

/// A GL_TEXTURE_2D made by inkwell on `context`, deleted with it current when the last holder
/// lets go (the context must outlive every texture made on it). Level 0 only, NEAREST.
class Texture {
 public:
  /// Takes ownership of `name` (a texture of `context`, internal format `internal_format`).
  Texture(Context& context, unsigned name, int width, int height, unsigned internal_format);
  ~Texture();
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;

  /// An undefined width x height texture of `internal_format` (a sized GL enum such as
  /// GL_RGBA32F), NEAREST and CLAMP_TO_EDGE; Input error on GL_OUT_OF_MEMORY naming `who`.
  static Expected<std::shared_ptr<Texture>> make(Context& context, int width, int height, unsigned internal_format,
                                                 const char* who);

  unsigned name() const { return m_name; }
  int width() const { return m_width; }
  int height() const { return m_height; }
  unsigned internal_format() const { return m_internal; }
  Context& context() const { return m_context; }
  /// Bytes of GPU memory of level 0 (width * height * bytes per texel).
  size_t bytes() const;

 private:
  Context& m_context;
  unsigned m_name = 0;
  int m_width = 0;
  int m_height = 0;
  unsigned m_internal = 0;
};

/// render_gbuffer's targets, not read back. Texel row 0 holds the image's top row (the pass's
/// projection puts row 0 on top, and glReadPixels starts at texel row 0).
struct GBufferTextures {
  std::shared_ptr<Texture> surface;      // float32: RGBA32F (normal xyz, depth); rgba16/rgba8: the packed codes
  std::shared_ptr<Texture> object_id;    // GL_R32UI, 0 on background (params.ids), else null
  std::shared_ptr<Texture> material_id;  // GL_R32UI (params.ids), else null
  std::shared_ptr<Texture> coverage;     // GL_R8, 1 on surface (!params.ids), else null
  GBufferPassParams params;              // what the pass was asked for (format, ids, normals ...)
  filters::DepthRange range;             // what a packed surface's alpha encodes (camera clip range, float)
  gbuffer::GBuffer meta;  // width, height, normal_space, intrinsics and the pass's notes; no planes
  size_t triangles = 0;   // triangles drawn (read_back notes when none of them covers a pixel)
  size_t bytes() const;   // GPU bytes of the textures above
};

/// The G-buffer pass as render_gbuffer, leaving its targets on the GPU (fresh textures each
/// call: the context's cached targets are handed over). Same errors as render_gbuffer; the
/// timings' readback_ms and decode_ms stay 0. The notes cannot count non-finite pixels nor say
/// that no triangle covers a pixel (both are found on read-back; the ink's texture path treats
/// non-finite depths as background).
Status render_gbuffer_textures(Context& ctx, const scene::Scene& scene, const gbuffer::Camera& camera,
                               const GBufferPassParams& p, GBufferTextures& out,
                               GBufferPassTimings* timings = nullptr);

/// Reads back and decodes (filters::unpack_gbuffer, ids, background and NaN guard, notes) into
/// `out` (replaced; untouched on error): exactly render_gbuffer's result. Usage error when a
/// texture params call for is null, of another size or format, or made on another context.
/// Fills only timings' readback_ms and decode_ms. Cost: 2-3 readbacks of width x height.
Status read_back(Context& ctx, const GBufferTextures& in, gbuffer::GBuffer& out, GBufferPassTimings* timings = nullptr);

/// render_toon's targets, not read back: the colour (GL_RGBA32F, premultiplied, texel row 0 =
/// image top) and the float32 G-buffer with ids and world normals.
struct ToonTextures {
  std::shared_ptr<Texture> color;
  GBufferTextures gbuffer;  // read back alone: its planes, but the guard ignores the colour
  std::array<double, 3> light_world{0, 0, 1};
  size_t bytes() const;
};

/// The toon pass as render_toon, leaving its targets on the GPU (fresh textures each call, as
/// render_gbuffer_textures). Same errors as render_toon; readback_ms and decode_ms stay 0.
Status render_toon_textures(Context& ctx, const scene::Scene& scene, const gbuffer::Camera& camera,
                            const ToonPassParams& p, ToonTextures& out, ToonPassTimings* timings = nullptr);
/// Exactly render_toon's result (a pixel the NaN guard makes background loses its colour too).
/// Usage error as the G-buffer's read_back, or when in.gbuffer is not float32 with ids. Fills
/// only timings' readback_ms and decode_ms. Cost: 4 readbacks of width x height.
Status read_back(Context& ctx, const ToonTextures& in, ToonResult& out, ToonPassTimings* timings = nullptr);

/// A 4-channel plane as a new RGBA32F texture of ctx (texel row 0 = plane row 0): a CPU image
/// joining a GL chain. `who` names the caller in errors (out of GPU memory: Input).
Expected<std::shared_ptr<Texture>> upload_rgba(Context& ctx, const PlaneF& rgba, const char* who);

/// A w x h RGBA32F texture's texels as a 4-channel plane, row 0 = texel row 0 (Internal error
/// on a GL failure). The graph's download of an image it kept on the GPU.
Status read_back(Context& ctx, const Texture& rgba, PlaneF& out);

}  // namespace inkwell::gl
