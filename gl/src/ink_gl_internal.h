// Private pieces of the GL ink detector (ink_gl.h), shared by its files (the plan, which types
// run and what is noted, is filters::plan_ink, the CPU's own):
//   ink_gl_passes.cpp   the passes themselves, into PassCache::ink
//   ink_gl_state.cpp    the guard that saves and restores the host's GL state
//   ink_gl.cpp          gl::detect_ink: CPU preparation, upload, passes, readback
//   ink_gl_textures.cpp detect_ink_textures: checks on the host's textures, passes, compose
#pragma once

#include "gl_api.h"
#include "pass_cache.h"

#include <inkwell/filters/ink.h>
#include <inkwell/filters/ink_plan.h>
#include <inkwell/gbuffer/gbuffer.h>
#include <inkwell/gbuffer/status.h>

#include <string>
#include <vector>

namespace inkwell::gl::detail {

/// Slots of InkPassCache::tex. The stroke passes reuse the filter-x textures once pass 3 has
/// read them: stroke v writes kX0 / kX1, stroke h writes kX2 (styled types 1-3) / kX3 (styled
/// types 4, 5, coverage).
enum InkTex {
  kInDepth, kInNormal, kInValid, kInObject, kInMaterial,  // gl::detect_ink's uploads (R32F / RGBA32F)
  kSurface, kDepthTex,                                    // pass 1: (normal, valid), (1/z, z, ids)
  kX0, kX1, kX2, kX3,                                     // pass 2
  kY,                                                     // pass 3: (dxx, dyy, bits); pass 4b: voted types
  kClass,                                                 // pass 4: type + 8 x overflow bits
};
/// kFboVote draws pass 4b's voted types into kY, which pass 4 was the last to read: the stroke
/// passes and the read-back take the types from there.
enum InkFbo { kFboPrepare, kFboFilterX, kFboFilterY, kFboClassify, kFboVote, kFboStrokeV, kFboStrokeH, kFboOut };
/// Texture units the passes bind (0 .. kInkUnits - 1); the state guard saves them.
constexpr int kInkUnits = 6;
/// Capabilities the state guard disables and restores (ink_gl_passes.cpp: kEnables).
constexpr int kGuardEnables = 15;

/// The textures pass 1 reads (names in the current context, 0 = absent) and how to read them.
struct InkSources {
  GLuint depth = 0, normal = 0, packed = 0, valid = 0, object = 0, material = 0;
  int depth_channel = 0;          // planar: the channel of `depth` that holds it
  bool integer_ids = false;       // object / material are R32UI (usampler2D variant of pass 1)
  float background_depth = 1e9f;  // planar without valid: depth >= this is background
  float code_max = 255;           // packed: N
  filters::DepthRange range;      // packed
};

/// Saves the GL state ink_gl.h lists on construction and restores it on destruction.
class GlStateGuard {
 public:
  explicit GlStateGuard(const GlApi& gl);
  ~GlStateGuard();
  GlStateGuard(const GlStateGuard&) = delete;
  GlStateGuard& operator=(const GlStateGuard&) = delete;

 private:
  const GlApi& m_gl;
  GLint m_draw_fbo = 0, m_read_fbo = 0, m_viewport[4] = {0, 0, 0, 0}, m_program = 0, m_vao = 0, m_active = 0;
  GLint m_tex[kInkUnits] = {}, m_sampler[kInkUnits] = {};
  GLint m_unpack_buffer = 0, m_pack_buffer = 0;
  GLint m_store[8] = {};
  GLboolean m_mask[4] = {1, 1, 1, 1};
  GLint m_polygon_mode = GL_FILL;
  bool m_enabled[kGuardEnables] = {};
};

/// Allocates (on a new size) the pass textures and framebuffers, builds the programs.
Status ensure_ink_targets(const GlApi& gl, PassCache& cache, int w, int h);

/// What the passes draw from and how: filters::detect_ink's parameters and plan, as the CPU runs them.
struct InkPassInputs {
  const InkSources& sources;
  const filters::InkParams& params;
  const filters::InkPlan& plan;
  const gbuffer::Intrinsics& camera;  // for the border type's view vectors
  bool flip_rows = false;             // texel row 0 is the image's bottom row (GL order)
  int width = 0, height = 0;          // of the sources and the pass targets, px
};

/// Passes 1-6 into cache.ink. The caller holds a GlStateGuard. Needs ensure_ink_targets.
Status run_ink_passes(const GlApi& gl, PassCache& cache, const InkPassInputs& in);

/// Pass 7: styled masks into `texture` (attached to kFboOut for the draw only).
Status compose_ink(const GlApi& gl, PassCache& cache, GLuint texture, int mode, const float colors[][3], int w,
                   int h);

/// "" or "<what>: GL error ..." (clears the flags).
std::string ink_gl_error(const GlApi& gl, const char* step);

}  // namespace inkwell::gl::detail
