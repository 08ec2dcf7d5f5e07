// The G-buffer targets' one read-back and decode (gbuffer_targets.h), and GBufferTextures::bytes.
#include "gbuffer_targets.h"

#include <inkwell/filters/packed_format.h>

#include <cmath>
#include <utility>

namespace inkwell::gl {

size_t GBufferTextures::bytes() const {
  size_t b = 0;
  for (const auto* t : {&surface, &object_id, &material_id, &coverage})
    if (*t) b += (*t)->bytes();
  return b;
}

}  // namespace inkwell::gl

namespace inkwell::gl::detail {

using filters::GBufferFormat;

int gbuffer_target_formats(const GBufferPassParams& p, TargetFormat out[3]) {
  out[0] = p.format == GBufferFormat::Rgba16 ? kRgba16 : p.format == GBufferFormat::Rgba8 ? kRgba8 : kRgba32f;
  if (!p.ids) {
    out[1] = kR8;
    return 2;
  }
  out[1] = out[2] = kR32ui;
  return 3;
}

GBufferTargetNames gbuffer_target_names(const MeshTargets& t, bool ids, int first) {
  GBufferTargetNames n;
  n.surface = t.colour[first];
  if (ids) n.object = t.colour[first + 1], n.material = t.colour[first + 2];
  else n.coverage = t.colour[first + 1];
  return n;
}

GBufferTargetNames gbuffer_target_names(const GBufferTextures& in) {
  auto name = [](const std::shared_ptr<Texture>& t) { return t ? static_cast<GLuint>(t->name()) : 0u; };
  GBufferTargetNames n;
  n.surface = name(in.surface);
  n.object = name(in.object_id);
  n.material = name(in.material_id);
  n.coverage = name(in.coverage);
  return n;
}

void hand_over_gbuffer(MeshPass& pass, MeshTargets& t, bool ids, int first, GBufferTextures& out) {
  out.surface = pass.hand_over(t, first);
  if (ids) {
    out.object_id = pass.hand_over(t, first + 1);
    out.material_id = pass.hand_over(t, first + 2);
  } else {
    out.coverage = pass.hand_over(t, first + 1);
  }
}

Status check_gbuffer_textures(Context& ctx, const GBufferTextures& in, const char* who) {
  const int w = in.meta.width, h = in.meta.height;
  TargetFormat f[3];
  gbuffer_target_formats(in.params, f);
  INKWELL_TRY(check_texture(ctx, in.surface.get(), w, h, f[0].internal, "surface", who));
  if (in.params.ids) {
    INKWELL_TRY(check_texture(ctx, in.object_id.get(), w, h, f[1].internal, "object_id", who));
    return check_texture(ctx, in.material_id.get(), w, h, f[2].internal, "material_id", who);
  }
  return check_texture(ctx, in.coverage.get(), w, h, f[1].internal, "coverage", who);
}

Status read_gbuffer_targets(const GlApi& gl, PassCache& cache, const GBufferTargetNames& names,
                            const GBufferTextures& layout, GBufferTexels& out, const char* who) {
  const int w = layout.meta.width, h = layout.meta.height;
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  TargetFormat f[3];
  gbuffer_target_formats(layout.params, f);
  void* surface = nullptr;
  switch (layout.params.format) {
    case GBufferFormat::Float32: out.surface_f32.resize(n * 4), surface = out.surface_f32.data(); break;
    case GBufferFormat::Rgba16: out.surface_u16.resize(n * 4), surface = out.surface_u16.data(); break;
    case GBufferFormat::Rgba8: out.surface_u8.resize(n * 4), surface = out.surface_u8.data(); break;
  }
  INKWELL_TRY(read_texels(gl, cache, names.surface, w, h, f[0], surface, who));
  if (layout.params.ids) {
    out.object.resize(n);
    out.material.resize(n);
    INKWELL_TRY(read_texels(gl, cache, names.object, w, h, f[1], out.object.data(), who));
    return read_texels(gl, cache, names.material, w, h, f[2], out.material.data(), who);
  }
  out.coverage.resize(n);
  return read_texels(gl, cache, names.coverage, w, h, f[1], out.coverage.data(), who);
}

Status decode_gbuffer_targets(GBufferTexels& r, const GBufferTextures& layout, gbuffer::GBuffer& out,
                              size_t& non_finite, const char* who, PlaneF* color) {
  const GBufferPassParams& p = layout.params;
  const int w = layout.meta.width, h = layout.meta.height;
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  filters::PackedGBuffer pk;
  pk.format = p.format;
  pk.width = w;
  pk.height = h;
  pk.has_normal = pk.has_depth = true;
  pk.normal_space = layout.meta.normal_space;
  pk.range = layout.range;
  pk.valid = Mask(w, h, 1);
  for (size_t i = 0; i < n; ++i) pk.valid.data[i] = (p.ids ? r.object[i] != 0 : r.coverage[i] != 0) ? 1 : 0;
  if (p.format == GBufferFormat::Float32) pk.texels_f32 = std::move(r.surface_f32);
  else if (p.format == GBufferFormat::Rgba16) pk.texels = std::move(r.surface_u16);
  else pk.texels.assign(r.surface_u8.begin(), r.surface_u8.end());
  filters::UnpackParams u;
  u.renormalize = p.renormalize;
  gbuffer::GBuffer gb;
  INKWELL_TRY(filters::unpack_gbuffer(pk, gb, u).with_context(who));

  PlaneF& normal = gb.planes[gbuffer::kNormal];
  PlaneF& depth = gb.planes[gbuffer::kDepth];
  PlaneF object, material;
  if (p.ids) object = PlaneF(w, h, 1), material = PlaneF(w, h, 1);
  non_finite = 0;
  for (size_t i = 0; i < n; ++i) {
    float* c = color ? &color->data[i * 4] : nullptr;
    if (gb.valid.data[i]) {
      const float* nv = &normal.data[i * 3];
      const bool ok = std::isfinite(nv[0]) && std::isfinite(nv[1]) && std::isfinite(nv[2]) &&
                      std::isfinite(depth.data[i]) && depth.data[i] > 0 &&
                      (!c || (std::isfinite(c[0]) && std::isfinite(c[1]) && std::isfinite(c[2])));
      if (ok) {
        if (p.ids) object.data[i] = static_cast<float>(r.object[i]), material.data[i] = static_cast<float>(r.material[i]);
        continue;
      }
      ++non_finite;
      gb.valid.data[i] = 0;
    }
    normal.data[i * 3] = normal.data[i * 3 + 1] = normal.data[i * 3 + 2] = 0;
    depth.data[i] = p.background_depth;
    if (c) c[0] = c[1] = c[2] = c[3] = 0;
  }
  if (p.ids) {
    gb.planes[gbuffer::kObjectId] = std::move(object);
    gb.planes[gbuffer::kMaterialId] = std::move(material);
  }
  gb.normal_space = layout.meta.normal_space;
  gb.intrinsics = layout.meta.intrinsics;
  gb.notes = layout.meta.notes;
  out = std::move(gb);
  return {};
}

}  // namespace inkwell::gl::detail
