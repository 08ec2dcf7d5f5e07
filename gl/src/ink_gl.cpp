// gl::detect_ink: filters::detect_ink's checks and preparation on the CPU (same messages), the
// planes uploaded sanitized, the shared passes (ink_gl_passes.cpp), the masks read back.
#include "gl_objects.h"
#include "ink_gl_internal.h"

#include <inkwell/gl/ink_gl.h>

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <new>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace inkwell::gl {

namespace {

using detail::GlApi;
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

std::string pixel_text(size_t p, int w) {
  return "(" + std::to_string(p % static_cast<size_t>(w)) + ", " + std::to_string(p / static_cast<size_t>(w)) + ")";
}

using Planes = filters::InkPlanes;  // found and checked by filters::find_ink_planes, as the CPU does

// The inputs detect_ink's filters reject (separable_filter's finite check), found before upload.
Status check_filter_inputs(const gbuffer::GBuffer& gb, const Planes& pl, const filters::InkParams& p,
                           const std::vector<float>& valid) {
  auto fail = [&](const char* what, float v, size_t pixel, int channel) {
    std::ostringstream s;
    s << "ink: " << what << ": separable_filter: input value " << v << " at pixel " << pixel_text(pixel, gb.width)
      << " channel " << channel;
    return Status::input_error(s.str());
  };
  if (p.silhouette || p.border) {
    for (size_t i = 0; i < valid.size(); ++i) {
      const float z = pl.depth->data[i];
      if (valid[i] > 0 && z > 0 && !std::isfinite(1.0f / z)) return fail("depth", 1.0f / z, i, 0);
    }
  }
  if (p.crease) {
    for (size_t i = 0; i < valid.size() * 3; ++i) {
      if (valid[i / 3] > 0 && !std::isfinite(pl.normal->data[i])) {
        return fail("normal", pl.normal->data[i], i / 3, static_cast<int>(i % 3));
      }
    }
  }
  return {};
}

// NaN -> 0, +-Inf -> +-FLT_MAX: what the shaders compare must be finite (and 1/z of a valid
// +-Inf is 0 there, as on the CPU).
float finite_or_zero(float v) { return std::isnan(v) ? 0.f : std::clamp(v, -FLT_MAX, FLT_MAX); }

// Staged uploads: depth, normal (zeroed off the surface and where not finite), valid, ids.
struct Staged {
  std::vector<float> depth, normal, valid, object, material;
  float depth_scale = 1;  // power of two the depths were multiplied by (see scale_depths)
  float min_depth = 0;    // nearest valid depth > 0 before scaling (0 = none)
};

// GPUs flush denormals to zero (llvmpipe too), the CPU does not: a valid depth of 1e-38, or
// 1/z of a depth above 8.5e37, would read 0 on the GPU only. Every decision detect_ink makes on
// depth is scale-free (1/z relative to itself, z_j > z_i kInkBehindMargin, z_i <= z_j, w ref / z), and
// multiplying by a power of two is exact, so depths far from 1 are moved to the middle of the
// float range first (s = 1 for every ordinary scene: [2^-60, 2^60] is left alone).
void scale_depths(Staged& s) {
  float zmin = 0, zmax = 0;
  for (size_t i = 0; i < s.depth.size(); ++i) {
    const float z = s.depth[i];
    if (s.valid[i] > 0 && z > 0) {
      zmin = zmin == 0 ? z : std::min(zmin, z);
      zmax = std::max(zmax, z);
    }
  }
  s.min_depth = zmin;
  if (zmin == 0 || (zmin >= 0x1p-60f && zmax <= 0x1p60f)) return;
  const int k = -static_cast<int>(std::lround((std::log2(double(zmin)) + std::log2(double(zmax))) / 2));
  s.depth_scale = std::ldexp(1.f, std::clamp(k, -126, 126));
  for (float& z : s.depth) z = finite_or_zero(z * s.depth_scale);
}

void stage(const gbuffer::GBuffer& gb, const Planes& pl, Staged& s) {
  const size_t n = static_cast<size_t>(gb.width) * gb.height;
  s.valid.assign(n, 1.f);
  if (!gb.valid.empty())
    for (size_t i = 0; i < n; ++i) s.valid[i] = gb.valid.data[i] ? 1.f : 0.f;
  if (pl.depth) {
    s.depth.resize(n);
    for (size_t i = 0; i < n; ++i) s.depth[i] = finite_or_zero(pl.depth->data[i]);
    scale_depths(s);
  }
  if (pl.normal) {
    s.normal.assign(n * 3, 0.f);
    for (size_t i = 0; i < n; ++i) {
      const float* v = &pl.normal->data[i * 3];
      if (s.valid[i] > 0 && std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]))
        std::copy(v, v + 3, &s.normal[i * 3]);
    }
  }
  auto ids = [&](const PlaneF* plane, std::vector<float>& out) {
    if (!plane) return;
    out.resize(n);
    for (size_t i = 0; i < n; ++i) out[i] = finite_or_zero(plane->data[i]);
  };
  ids(pl.object, s.object);
  ids(pl.material, s.material);
}

void upload(const GlApi& gl, detail::InkPassCache& c, const Staged& s, int w, int h) {
  using namespace detail;
  const bool fresh = c.upload_width != w || c.upload_height != h;
  auto put = [&](InkTex slot, const std::vector<float>& data, int channels) {
    if (data.empty()) return;
    if (fresh) {
      define_float_texture(gl, c.tex[slot], w, h, channels, data.data());
    } else {
      gl.BindTexture(GL_TEXTURE_2D, c.tex[slot]);
      gl.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, pixel_format(channels), GL_FLOAT, data.data());
    }
  };
  // A slot not uploaded this time must still be defined at the new size before it is reused.
  if (fresh) {
    for (InkTex t : {kInDepth, kInValid, kInObject, kInMaterial}) define_float_texture(gl, c.tex[t], w, h, 1, nullptr);
    define_float_texture(gl, c.tex[kInNormal], w, h, 3, nullptr);
  }
  put(kInDepth, s.depth, 1);
  put(kInNormal, s.normal, 3);
  put(kInValid, s.valid, 1);
  put(kInObject, s.object, 1);
  put(kInMaterial, s.material, 1);
  c.upload_width = w;
  c.upload_height = h;
}

// One channel (GL_RED / GL_GREEN / GL_BLUE) of a colour attachment, w x h floats.
void read(const GlApi& gl, GLuint fbo, int attachment, GLenum channel, int w, int h, float* out) {
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(attachment));
  gl.ReadPixels(0, 0, w, h, channel, GL_FLOAT, out);
}

// What detect_ink prepares on the CPU before any GL call. Not movable: `planes` points into *gb.
struct Prepared {
  gbuffer::GBuffer quantized;            // the packed formats' decoded planes (unused for float32)
  const gbuffer::GBuffer* gb = nullptr;  // the planes the passes see: the source or `quantized`
  Planes planes;
  Staged staged;
  filters::InkPlan plan;
  Prepared() = default;
  Prepared(const Prepared&) = delete;
  Prepared& operator=(const Prepared&) = delete;
};

// filters::detect_ink's checks, in its order and with its messages, then the GL size limit,
// the staged uploads and the plan.
Status prepare(Context& ctx, const gbuffer::GBuffer& source, const filters::InkParams& p, Prepared& out) {
  INKWELL_TRY(filters::validate(p));
  // The packed formats: the CPU's quantize_through, so both backends see the same decoded planes.
  if (p.format != filters::GBufferFormat::Float32) {
    INKWELL_TRY(filters::quantize_through(source, p.format, out.quantized)
                    .with_context("ink: format " + std::string(filters::to_string(p.format))));
  }
  out.gb = p.format == filters::GBufferFormat::Float32 ? &source : &out.quantized;
  const gbuffer::GBuffer& gb = *out.gb;
  const int w = gb.width, h = gb.height;
  if (w <= 0 || h <= 0) {
    return Status::input_error("ink: the G-buffer is empty (" + std::to_string(w) + "x" + std::to_string(h) + ")");
  }
  INKWELL_TRY(filters::find_ink_planes(gb, p, out.planes));
  INKWELL_TRY(filters::check_valid_mask(gb));
  const SizeLimit lim = ctx.max_size();
  if (w > lim.width || h > lim.height) {
    return Status::input_error("ink (gl): a " + std::to_string(w) + "x" + std::to_string(h) +
                               " G-buffer exceeds the GL limit " + std::to_string(lim.width) + "x" +
                               std::to_string(lim.height) + " of " + ctx.renderer());
  }
  try {
    stage(gb, out.planes, out.staged);
    INKWELL_TRY(check_filter_inputs(gb, out.planes, p, out.staged.valid));
    filters::InkInputs present = filters::ink_inputs_of(gb, out.planes);
    present.min_depth = out.staged.min_depth;
    out.plan = filters::plan_ink(p, present);
  } catch (const std::bad_alloc&) {
    return Status::input_error("ink: out of memory staging a " + std::to_string(w) + "x" + std::to_string(h) +
                               " G-buffer for OpenGL");
  }
  return {};
}

// Passes 1-6 over the uploaded planes.
Status run_passes(const GlApi& gl, detail::PassCache& cache, const Prepared& pre, const filters::InkParams& p) {
  using namespace detail;
  const Planes& pl = pre.planes;
  InkSources src;
  src.depth = pl.depth ? cache.ink.tex[kInDepth] : 0;
  src.normal = pl.normal ? cache.ink.tex[kInNormal] : 0;
  src.valid = cache.ink.tex[kInValid];
  src.object = pl.object ? cache.ink.tex[kInObject] : 0;
  src.material = pl.material ? cache.ink.tex[kInMaterial] : 0;
  filters::InkParams scaled = p;  // the reference depth moves with the depths (exact: a power of two)
  scaled.width_ref_depth = p.width_ref_depth * pre.staged.depth_scale;
  return run_ink_passes(gl, cache, {src, scaled, pre.plan, pre.gb->intrinsics, false, pre.gb->width, pre.gb->height});
}

// The type channel into `cls`, and each styled mask straight into its plane of m (R, G or B of
// the stroke targets: no repacking on the CPU).
Status read_back(const GlApi& gl, const detail::InkPassCache& c, const filters::InkPlan& plan,
                 const filters::InkParams& p, int w, int h, filters::InkMasks& m, std::vector<float>& cls) {
  using namespace detail;
  try {
    cls.resize(static_cast<size_t>(w) * h);
    if (p.keep_coverage) m.coverage = PlaneF(w, h, 1);
    for (int type = 0; type < filters::kEdgeTypeCount; ++type) {
      if (!plan.runs[type]) continue;
      if (p.keep_lines) m.lines[type] = PlaneF(w, h, 1);
      m.styled[type] = PlaneF(w, h, 1);
    }
  } catch (const std::bad_alloc&) {
    return Status::input_error("ink: out of memory for the masks of a " + std::to_string(w) + "x" +
                               std::to_string(h) + " G-buffer");
  }
  read(gl, c.fbo[kFboVote], 0, GL_RED, w, h, cls.data());  // the voted types (pass 4b)
  const GLenum channel[3] = {GL_RED, GL_GREEN, GL_BLUE};
  for (int type = 0; type < filters::kEdgeTypeCount; ++type) {
    if (plan.runs[type])
      read(gl, c.fbo[kFboStrokeH], type < 3 ? 0 : 1, channel[type % 3], w, h, m.styled[type].data.data());
  }
  if (p.keep_coverage) read(gl, c.fbo[kFboStrokeH], 1, GL_BLUE, w, h, m.coverage.data.data());
  if (const std::string e = ink_gl_error(gl, "glReadPixels"); !e.empty()) return Status::internal_error(e);
  return {};
}

// The filters' overflow flags of the type channel (bits 3 and 4), reported as detect_ink does
// (depth first).
Status filter_overflow(const std::vector<float>& cls, int w) {
  for (int bit = 1; bit <= 2; ++bit) {
    for (size_t i = 0; i < cls.size(); ++i) {
      if (((static_cast<int>(cls[i] + 0.5f) >> 3) & bit) == 0) continue;
      return Status::input_error(std::string("ink: ") + (bit == 1 ? "depth" : "normal") +
                                 ": separable_filter: output value not finite at pixel " + pixel_text(i, w) +
                                 " (the input is finite: the filter overflowed float)");
    }
  }
  return {};
}

// The centre lines of each type that ran (keep_lines): the pixels whose type code (bits 0-2) is
// type + 1.
void lines_of_types(const std::vector<float>& cls, const filters::InkPlan& plan, const filters::InkParams& p,
                    filters::InkMasks& m) {
  for (int type = 0; type < filters::kEdgeTypeCount; ++type) {
    if (!plan.runs[type] || !p.keep_lines) continue;
    const int code = type + 1;
    float* lines = m.lines[type].data.data();
    for (size_t i = 0; i < cls.size(); ++i) lines[i] = (static_cast<int>(cls[i] + 0.5f) & 7) == code ? 1.f : 0.f;
  }
}

}  // namespace

Status detect_ink(Context& ctx, const gbuffer::GBuffer& source, filters::InkMasks& out, const filters::InkParams& p,
                  InkGlTimings* timings) {
  using namespace detail;
  InkGlTimings t;
  auto t0 = Clock::now();
  Prepared pre;
  INKWELL_TRY(prepare(ctx, source, p, pre));
  const int w = pre.gb->width, h = pre.gb->height;
  t.prepare_ms = ms_since(t0);

  INKWELL_TRY(ctx.make_current());
  const GlApi& gl = ctx.api();
  PassCache& cache = ctx.cache();
  filters::InkMasks m;
  std::vector<float> cls;
  {
    GlStateGuard guard(gl);
    t0 = Clock::now();
    INKWELL_TRY(ensure_ink_targets(gl, cache, w, h));
    upload(gl, cache.ink, pre.staged, w, h);
    if (const std::string e = ink_gl_error(gl, "upload"); !e.empty()) return Status::input_error(e);
    if (timings) gl.Finish();
    t.upload_ms = ms_since(t0);

    t0 = Clock::now();
    INKWELL_TRY(run_passes(gl, cache, pre, p));
    if (timings) gl.Finish();
    t.passes_ms = ms_since(t0);

    t0 = Clock::now();
    INKWELL_TRY(read_back(gl, cache.ink, pre.plan, p, w, h, m, cls));
  }
  INKWELL_TRY(filter_overflow(cls, w));
  lines_of_types(cls, pre.plan, p, m);
  m.notes = std::move(pre.plan.notes);
  t.readback_ms = ms_since(t0);
  out = std::move(m);
  if (timings) *timings = t;
  return {};
}

}  // namespace inkwell::gl
