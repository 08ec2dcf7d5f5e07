// Per-context cache of compiled programs (building one costs ~20 ms on llvmpipe). Holds only
// GL names: the context frees the objects when it is destroyed, so no GL call is needed here.
#pragma once

#include "gl_api.h"

#include <map>
#include <string>
#include <vector>

namespace inkwell::gl::detail {

/// One mesh pass's framebuffer (mesh_pass.h): up to kMaxColours colour targets in draw-buffer
/// order and a GL_DEPTH_COMPONENT32F depth buffer, kept while the size and formats stay the
/// same (allocation costs more than a small draw). A colour name handed over as a Texture is
/// 0 here until the next call defines a fresh one.
struct MeshTargets {
  static constexpr int kMaxColours = 4;
  GLuint fbo = 0, depth = 0;
  GLuint colour[kMaxColours] = {};
  GLint internal[kMaxColours] = {};  ///< sized format of each colour[i] (0 = none)
  int count = 0;                     ///< colour targets attached
  int width = 0, height = 0;         ///< what the names hold (0 = nothing yet)
};

/// gbuffer_pass.cpp: the vertex buffer and the targets (surface, then object and material ids
/// or coverage).
struct GBufferPassCache {
  GLuint vao = 0, vbo = 0;
  MeshTargets targets;
};

/// ink_gl_passes.cpp: the ink passes' textures (InkTex slots there), one framebuffer per pass,
/// the NEAREST sampler bound over host textures, and a VAO; kept for calls of the same size.
struct InkPassCache {
  static constexpr int kTextures = 13, kFramebuffers = 8;  // InkTex, InkFbo (ink_gl_internal.h)
  GLuint tex[kTextures] = {};
  GLuint fbo[kFramebuffers] = {};
  GLuint sampler = 0, vao = 0;
  int width = 0, height = 0;  ///< what tex[] holds (0 = nothing yet)
  int upload_width = 0, upload_height = 0;  ///< what the upload slots hold (gl::detect_ink only)
};

/// toon_pass.cpp: vertex buffer, the targets (colour, normal+depth, object id, material id)
/// and the two 1D lookup textures (Gooch ramp, material colours).
struct ToonPassCache {
  GLuint vao = 0, vbo = 0;
  MeshTargets targets;
  GLuint ramp = 0, materials = 0;
};

/// silhouette_pass.cpp: triangle and edge vertex buffers, the target (RGBA8 coverage:
/// r = silhouettes + borders, g = creases).
struct SilhouettePassCache {
  GLuint tri_vao = 0, tri_vbo = 0, edge_vao = 0, edge_vbo = 0;
  GLuint angle_vao = 0, angle_vbo = 0;  // surface_angle: GBufferVertex corners
  MeshTargets targets;
};

/// fur_pass.cpp: base and fin vertex buffers, the shell array and fin textures, the colour
/// target (RGBA32F) and the G-buffer targets (normal+depth, 2 ids).
struct FurPassCache {
  GLuint base_vao = 0, base_vbo = 0, fin_vao = 0, fin_vbo = 0;
  GLuint strand_vao = 0, strand_vbo = 0;  // fur_reference.cpp
  GLuint shells = 0, fin_texture = 0;
  /// What `shells` and `fin_texture` hold (fur_pass.cpp: texture_key), "" for nothing yet: a
  /// call with the same key (a frame sequence, a sweep of other knobs) reuses them instead of
  /// making and uploading the textures again. With them, their level count and notes.
  std::string texture_key;
  int texture_levels = 0;
  std::vector<std::string> texture_notes;
  MeshTargets color, gbuffer;
};

/// blend_gl.cpp: one framebuffer (the output texture attached for the draw only) and a VAO.
struct BlendPassCache {
  GLuint vao = 0, fbo = 0;
};

struct PassCache {
  GLuint separable = 0;  ///< fullscreen.vert + separable.frag, 0 until first use
  GLint u_src = -1, u_count = -1, u_taps = -1, u_dir = -1, u_divisor = -1;
  GLuint vao = 0;
  // The last call's textures (source, middle, destination) and framebuffers (middle,
  // destination), kept so that a call of the same size only re-uploads: allocating ~100 MB of
  // fresh texture memory per 1080p call costs more than the filter. Held until the context dies.
  GLuint tex[3] = {0, 0, 0};
  GLuint fbo[2] = {0, 0};
  int width = 0, height = 0, channels = 0;  ///< what tex[] holds (channels 1..4)

  /// Other passes' programs by name ("gbuffer", "ink.depth", ...), built on first use.
  std::map<std::string, GLuint> programs;
  /// mesh_pass.cpp's read_texels: the one texture being read is attached to it, then detached.
  GLuint read_fbo = 0;
  // Passes that keep textures or framebuffers between calls add their own member below
  // (one struct per pass, GL names only), never reuse another pass's.
  GBufferPassCache gbuffer;  ///< gbuffer_pass.cpp (programs["gbuffer"], ["gbuffer.coverage"])
  InkPassCache ink;          ///< ink_gl_passes.cpp (programs["ink.<pass>"])
  ToonPassCache toon;        ///< toon_pass.cpp (programs["toon.cel"], ["toon.gooch"])
  SilhouettePassCache silhouette;  ///< silhouette_pass.cpp (programs["sil.*"])
  FurPassCache fur;                ///< fur_pass.cpp (programs["fur.*"])
  BlendPassCache blend;            ///< blend_gl.cpp (programs["over"])
};

}  // namespace inkwell::gl::detail
