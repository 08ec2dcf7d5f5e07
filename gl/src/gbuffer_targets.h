// The G-buffer targets a mesh pass draws (the G-buffer, toon and fur passes): a surface target
// (normal xyz + planar depth, or the packed codes), then object and material ids (R32UI) or a
// coverage target (R8); and their one read-back and decode into a gbuffer::GBuffer. Private to
// inkwell_gl.
#pragma once

#include "gl_api.h"
#include "mesh_pass.h"

#include <inkwell/gbuffer/gbuffer.h>
#include <inkwell/gbuffer/status.h>
#include <inkwell/gl/pass_textures.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace inkwell::gl::detail {

/// The formats of p's targets in draw-buffer order; returns how many (2 or 3).
int gbuffer_target_formats(const GBufferPassParams& p, TargetFormat out[3]);

/// A G-buffer's targets by GL name (0 = absent).
struct GBufferTargetNames {
  GLuint surface = 0, object = 0, material = 0, coverage = 0;
};

/// The names of the G-buffer targets that start at colour target `first` of t.
GBufferTargetNames gbuffer_target_names(const MeshTargets& t, bool ids, int first = 0);

/// The names of in's textures (null ones give 0).
GBufferTargetNames gbuffer_target_names(const GBufferTextures& in);

/// Hands the G-buffer targets that start at colour target `first` of t over into out's textures.
void hand_over_gbuffer(MeshPass& pass, MeshTargets& t, bool ids, int first, GBufferTextures& out);

/// check_texture for each texture in's params call for (size and formats from in.meta, params).
Status check_gbuffer_textures(Context& ctx, const GBufferTextures& in, const char* who);

/// What glReadPixels returned, per target.
struct GBufferTexels {
  std::vector<float> surface_f32;          // float32
  std::vector<std::uint16_t> surface_u16;  // rgba16
  std::vector<std::uint8_t> surface_u8;    // rgba8
  std::vector<std::uint32_t> object, material;
  std::vector<std::uint8_t> coverage;      // ids off
};

/// Reads the targets of `layout` (its params and meta's size) into `out`.
Status read_gbuffer_targets(const GlApi& gl, PassCache& cache, const GBufferTargetNames& names,
                            const GBufferTextures& layout, GBufferTexels& out, const char* who);

/// The planes of `layout` from its texels: filters::unpack_gbuffer for normal and depth (valid
/// from the ids or coverage), ids, then the guard that makes a valid pixel with a non-finite
/// normal or depth, or a depth <= 0, background (counted in non_finite). `color` (RGBA, the
/// toon pass's): also guarded (RGB) and cleared where a pixel is made background. out gets the
/// planes and meta's width, height, normal_space, intrinsics and notes.
Status decode_gbuffer_targets(GBufferTexels& texels, const GBufferTextures& layout, gbuffer::GBuffer& out,
                              size_t& non_finite, const char* who, PlaneF* color = nullptr);

}  // namespace inkwell::gl::detail
