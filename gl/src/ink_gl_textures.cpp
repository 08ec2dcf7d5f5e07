// detect_ink_textures: the host's textures checked (names, sizes, component types), the shared
// passes run on them, the ink composed into the host's texture. No upload, readback or glFinish.
#include "ink_gl_internal.h"

#include <inkwell/gl/ink_gl.h>

#include <cmath>
#include <sstream>
#include <string>

namespace inkwell::gl {

namespace {

using detail::GlApi;

std::string size_text(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

Status check_request(const Context& ctx, const InkTextureInputs& in, const filters::InkParams& p, unsigned out_tex,
                     const InkTextureStyle& style) {
  if (in.width <= 0 || in.height <= 0) {
    return Status::input_error("ink (gl): the textures are " + size_text(in.width, in.height) +
                               ", expected at least 1x1");
  }
  const SizeLimit lim = ctx.max_size();
  if (in.width > lim.width || in.height > lim.height) {
    return Status::input_error("ink (gl): " + size_text(in.width, in.height) + " exceeds the GL limit " +
                               size_text(lim.width, lim.height) + " of " + ctx.renderer());
  }
  const bool packed = in.packed != 0;
  if (packed && (in.depth || in.normal)) {
    return Status::usage_error("ink (gl): give either the packed texture or depth / normal textures, not both");
  }
  if (packed) {
    if (in.packed_format != filters::GBufferFormat::Rgba8 && in.packed_format != filters::GBufferFormat::Rgba16) {
      return Status::usage_error(std::string("ink (gl): packed_format = ") + filters::to_string(in.packed_format) +
                                 " is not one of rgba8, rgba16");
    }
    if (in.packed_range.near_depth == 0 && in.packed_range.far_depth == 0) {
      return Status::usage_error("ink (gl): packed_range is missing (near = far = 0): the depth code needs its range");
    }
    INKWELL_TRY(filters::validate(in.packed_range).with_context("ink (gl): packed_range"));
  }
  if (in.depth_channel != 0 && in.depth_channel != 3) {
    return Status::usage_error("ink (gl): depth_channel = " + std::to_string(in.depth_channel) +
                               " must be 0 (.r) or 3 (.a)");
  }
  if (!(in.background_depth > 0)) {
    std::ostringstream s;
    s << "ink (gl): background_depth = " << in.background_depth << " must be > 0";
    return Status::usage_error(s.str());
  }
  if ((p.silhouette || p.border) && !in.depth && !packed) {
    return Status::input_error("ink (gl): needs a depth texture (silhouette or border is on)");
  }
  if (p.crease && !in.normal && !packed) return Status::input_error("ink (gl): needs a normal texture (crease is on)");
  if (out_tex == 0) return Status::usage_error("ink (gl): no output texture (ink_texture_out = 0)");
  for (int t = 0; t < filters::kEdgeTypeCount; ++t)
    for (float c : style.colors[t])
      if (!(c >= 0 && std::isfinite(c))) {
        return Status::usage_error(std::string("ink (gl): colour of ") +
                                   filters::to_string(static_cast<filters::EdgeType>(t)) + " must be finite and >= 0");
      }
  return {};
}

// What a texture must be: its role's component type, and the size of the inputs.
enum class Kind { Float, Unorm, FloatOrUnorm, Id, Any };

// GL_TEXTURE_RED_TYPE of level 0 (0 for a name that is no texture: check_texture reports it).
GLint red_type(const GlApi& gl, unsigned name) {
  if (name == 0 || gl.IsTexture(name) != GL_TRUE) return 0;
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, name);
  GLint type = 0;
  gl.GetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_TYPE, &type);
  return type;
}

Status check_texture(const GlApi& gl, const char* role, unsigned name, Kind kind, int w, int h,
                     filters::GBufferFormat packed = filters::GBufferFormat::Rgba8) {
  if (name == 0) return {};
  const std::string what = std::string("ink (gl): ") + role + " texture " + std::to_string(name);
  if (gl.IsTexture(name) != GL_TRUE) return Status::input_error(what + " is not a texture of the current context");
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, name);
  GLint tw = 0, th = 0, type = 0, bits = 0;
  gl.GetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &tw);
  gl.GetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &th);
  gl.GetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_TYPE, &type);
  gl.GetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE, &bits);
  if (tw != w || th != h) {
    return Status::input_error(what + " is " + size_text(tw, th) + " (a GL_TEXTURE_2D's level 0), expected " +
                               size_text(w, h));
  }
  const bool is_float = type == GL_FLOAT, is_unorm = type == GL_UNSIGNED_NORMALIZED;
  switch (kind) {
    case Kind::Float:
      if (!is_float) return Status::input_error(what + " must have a float format (R32F, RGBA16F, ...)");
      break;
    case Kind::Unorm: {
      const int want = packed == filters::GBufferFormat::Rgba16 ? 16 : 8;
      if (!is_unorm || bits != want) {
        return Status::input_error(what + " must be " + (want == 16 ? "RGBA16" : "RGBA8") + " unorm for " +
                                   filters::to_string(packed) + " (red: " + std::to_string(bits) + " bits)");
      }
      break;
    }
    case Kind::FloatOrUnorm:
      if (!is_float && !is_unorm) {
        return Status::input_error(what + " must be float or unorm (.r > 0 = surface; an integer format is not read)");
      }
      break;
    case Kind::Id:
      if (!is_float && type != GL_UNSIGNED_INT) {
        return Status::input_error(what + " must be a float (R32F) or unsigned integer (R32UI) format");
      }
      break;
    case Kind::Any: break;
  }
  return {};
}

}  // namespace

Status detect_ink_textures(Context& ctx, const InkTextureInputs& in, const filters::InkParams& p,
                           unsigned ink_texture_out, const InkTextureStyle& style, std::vector<std::string>* notes) {
  using namespace detail;
  INKWELL_TRY(filters::validate(p));
  INKWELL_TRY(check_request(ctx, in, p, ink_texture_out, style));
  INKWELL_TRY(ctx.make_current());
  const GlApi& gl = ctx.api();
  PassCache& cache = ctx.cache();
  GlStateGuard guard(gl);
  const int w = in.width, h = in.height;
  INKWELL_TRY(check_texture(gl, "depth", in.depth, Kind::Float, w, h));
  INKWELL_TRY(check_texture(gl, "normal", in.normal, Kind::Float, w, h));
  INKWELL_TRY(check_texture(gl, "packed", in.packed, Kind::Unorm, w, h, in.packed_format));
  INKWELL_TRY(check_texture(gl, "valid", in.valid, Kind::FloatOrUnorm, w, h));
  INKWELL_TRY(check_texture(gl, "object_id", in.object_id, Kind::Id, w, h));
  INKWELL_TRY(check_texture(gl, "material_id", in.material_id, Kind::Id, w, h));
  const bool integer_ids = red_type(gl, in.object_id) == GL_UNSIGNED_INT || red_type(gl, in.material_id) == GL_UNSIGNED_INT;
  if (in.object_id && in.material_id &&
      (red_type(gl, in.object_id) == GL_UNSIGNED_INT) != (red_type(gl, in.material_id) == GL_UNSIGNED_INT)) {
    return Status::input_error("ink (gl): object_id and material_id textures must both be float or both R32UI");
  }
  INKWELL_TRY(check_texture(gl, "output", ink_texture_out, Kind::Any, w, h));

  const bool packed = in.packed != 0;
  filters::InkInputs present;
  present.depth = in.depth || packed;
  present.normal = in.normal || packed;
  present.object = in.object_id != 0;
  present.material = in.material_id != 0;
  present.intrinsics = in.intrinsics.known();
  present.view_normals = in.normal_space == gbuffer::NormalSpace::View;
  present.min_depth = in.min_depth > 0 ? in.min_depth : packed ? in.packed_range.near_depth : 0;
  if (packed) present.depth_step_rel = static_cast<float>(filters::depth_step_rel(in.packed_format, in.packed_range));
  filters::InkPlan plan = filters::plan_ink(p, present);

  InkSources src;
  src.depth = in.depth;
  src.depth_channel = in.depth_channel;
  src.integer_ids = integer_ids;
  src.normal = in.normal;
  src.packed = in.packed;
  src.valid = in.valid;
  src.object = filters::reads_object_id(p) ? in.object_id : 0;
  src.material = filters::reads_material_id(p) ? in.material_id : 0;
  src.background_depth = in.background_depth;
  src.code_max = in.packed_format == filters::GBufferFormat::Rgba16 ? 65535.f : 255.f;
  src.range = in.packed_range;
  INKWELL_TRY(ensure_ink_targets(gl, cache, w, h));
  INKWELL_TRY(run_ink_passes(gl, cache, {src, p, plan, in.intrinsics, !in.top_row_first, w, h}));
  INKWELL_TRY(compose_ink(gl, cache, ink_texture_out, style.output == InkTextureOutput::Coverage ? 1 : 0,
                          style.colors, w, h));
  if (notes) *notes = std::move(plan.notes);
  return {};
}

}  // namespace inkwell::gl
