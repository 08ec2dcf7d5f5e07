// sobel_gl / separable_filter_gl: two 1D GLSL passes per kernel, 4 channels per group.
// Row y of a Plane is texel row y (GL's "bottom" row is Plane row 0), uploaded and read
// back the same way, so +y in the shader is +y down the Plane, exactly as on the CPU.
#include "gl_api.h"
#include "gl_objects.h"
#include "pass_cache.h"
#include "shaders.h"

#include <inkwell/gl/sobel_gl.h>

#include <algorithm>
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
constexpr int kMaxChannels = 512;  // the CPU path's limit (CV_CN_MAX)
constexpr int kGroup = 4;          // channels per pass (RGBA32F)

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

std::string size_text(const PlaneF& p) {
  std::ostringstream s;
  s << p.width << "x" << p.height << "x" << p.channels;
  return s.str();
}

// One output: src correlated with ax then ay, divided by divisor.
struct Job {
  const std::vector<float>* ax;
  const std::vector<float>* ay;
  float divisor;
  const char* what;  // "gx", "gy", "output" (for the overflow message)
  PlaneF out;
};

Status check_input(const char* name, const Context& ctx, const PlaneF& src, const std::vector<Job>& jobs) {
  if (src.width <= 0 || src.height <= 0) {
    return Status::input_error(std::string(name) + ": the input plane is empty (" + size_text(src) + ")");
  }
  if (src.channels < 1 || src.channels > kMaxChannels) {
    return Status::usage_error(std::string(name) + ": " + std::to_string(src.channels) + " channels is outside [1, " +
                               std::to_string(kMaxChannels) + "]");
  }
  if (src.data.size() != src.pixel_count() * static_cast<size_t>(src.channels)) {
    return Status::usage_error(std::string(name) + ": the plane is " + size_text(src) + " but holds " +
                               std::to_string(src.data.size()) + " values");
  }
  for (const Job& j : jobs) {
    for (const std::vector<float>* taps : {j.ax, j.ay}) {
      if (taps->size() % 2 == 0) return Status::usage_error(std::string(name) + ": taps must have odd length");
      if (taps->size() > static_cast<size_t>(detail::kMaxTaps)) {
        return Status::usage_error(std::string(name) + ": " + std::to_string(taps->size()) +
                                   " taps exceed the GLSL path's limit of " + std::to_string(detail::kMaxTaps));
      }
    }
  }
  const SizeLimit lim = ctx.max_size();
  if (src.width > lim.width || src.height > lim.height) {
    return Status::input_error(std::string(name) + ": a " + size_text(src) + " plane exceeds the GL limit " +
                               std::to_string(lim.width) + "x" + std::to_string(lim.height) + " of " + ctx.renderer());
  }
  return {};
}

// NaN/Inf check on the CPU (before upload; after readback for overflow), as filters::sobel words it.
Status check_finite(const char* name, const PlaneF& p, const char* what) {
  for (size_t i = 0; i < p.data.size(); ++i) {
    if (!std::isfinite(p.data[i])) {
      const size_t pixel = i / static_cast<size_t>(p.channels);
      std::ostringstream s;
      s << name << ": " << what << " value " << p.data[i] << " at pixel (" << pixel % static_cast<size_t>(p.width)
        << ", " << pixel / static_cast<size_t>(p.width) << ") channel " << i % static_cast<size_t>(p.channels);
      if (std::string(what) != "input") s << " (the input is finite: the filter overflowed float)";
      return Status::input_error(s.str());
    }
  }
  return {};
}

class Runner {
 public:
  Runner(const GlApi& gl, detail::PassCache& cache, const char* name)
      : m_gl(gl), m_cache(cache), m_name(name) {}

  // Builds the program on the context's first use; later calls only bind it.
  Status setup() {
    if (!m_cache.separable) {
      detail::Program prog(m_gl);
      INKWELL_TRY(prog.build("separable.frag", detail::shader_source("fullscreen.vert"), detail::shader_source("separable.frag")));
      m_cache.u_src = prog.uniform("u_src");
      m_cache.u_count = prog.uniform("u_count");
      m_cache.u_taps = prog.uniform("u_taps");
      m_cache.u_dir = prog.uniform("u_dir");
      m_cache.u_divisor = prog.uniform("u_divisor");
      m_gl.GenVertexArrays(1, &m_cache.vao);  // core profile: a draw needs a bound VAO, even empty
      m_gl.GenTextures(3, m_cache.tex);
      m_gl.GenFramebuffers(2, m_cache.fbo);
      m_cache.separable = prog.release();
    }
    m_gl.UseProgram(m_cache.separable);
    m_gl.Uniform1i(m_cache.u_src, 0);
    m_gl.BindVertexArray(m_cache.vao);
    m_gl.ActiveTexture(GL_TEXTURE0);
    m_gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    return gl_check(m_gl, m_name, "program setup");
  }

  // Channels [c0, c0 + n) of src through every job; timings accumulate into t.
  Status group(const PlaneF& src, int c0, int n, std::vector<Job>& jobs, GlTimings& t) {
    const int w = src.width, h = src.height;
    const size_t pixels = src.pixel_count();
    // Upload, repacking only a plane of more than 4 channels. Three channels go up as GL_RGB
    // into RGBA32F: Mesa's conversion measured faster than padding to RGBA here.
    auto t0 = Clock::now();
    const int wide = n;
    const bool repack = wide != src.channels;
    const float* data = src.data.data();
    if (repack) {
      m_pack.resize(pixels * static_cast<size_t>(wide));
      for (size_t p = 0; p < pixels; ++p)
        for (int c = 0; c < n; ++c) m_pack[p * wide + c] = src.data[p * src.channels + c0 + c];
      data = m_pack.data();
    }
    if (m_cache.width != w || m_cache.height != h || m_cache.channels != wide) {
      m_cache.width = m_cache.height = m_cache.channels = 0;  // until the three are defined and complete
      for (const GLuint tex : m_cache.tex) detail::define_float_texture(m_gl, tex, w, h, wide, nullptr);
      INKWELL_TRY(attach(m_cache.fbo[0], m_cache.tex[1]));
      INKWELL_TRY(attach(m_cache.fbo[1], m_cache.tex[2]));
      INKWELL_TRY(gl_check(m_gl, m_name, "texture allocation"));
      m_cache.width = w, m_cache.height = h, m_cache.channels = wide;
    }
    m_gl.BindTexture(GL_TEXTURE_2D, m_cache.tex[0]);
    m_gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    m_gl.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, detail::pixel_format(wide), GL_FLOAT, data);
    m_gl.Finish();
    INKWELL_TRY(gl_check(m_gl, m_name, "upload"));
    t.upload_ms += ms_since(t0);
    m_gl.Viewport(0, 0, w, h);
    for (Job& j : jobs) {
      // Filter: x pass into the middle texture, y pass into the destination.
      t0 = Clock::now();
      draw(m_cache.fbo[0], m_cache.tex[0], *j.ax, 1, 0, 1.0f);
      draw(m_cache.fbo[1], m_cache.tex[1], *j.ay, 0, 1, j.divisor);
      m_gl.Finish();
      INKWELL_TRY(gl_check(m_gl, m_name, "filter passes"));
      t.filter_ms += ms_since(t0);
      // Read back (same row order as the upload) and scatter into the job's channels.
      t0 = Clock::now();
      m_gl.BindFramebuffer(GL_READ_FRAMEBUFFER, m_cache.fbo[1]);
      m_gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
      float* out = repack ? m_pack.data() : j.out.data.data();
      m_gl.ReadPixels(0, 0, w, h, detail::pixel_format(wide), GL_FLOAT, out);
      INKWELL_TRY(gl_check(m_gl, m_name, "glReadPixels"));
      if (repack) {
        for (size_t p = 0; p < pixels; ++p)
          for (int c = 0; c < n; ++c) j.out.data[p * src.channels + c0 + c] = m_pack[p * wide + c];
      }
      t.readback_ms += ms_since(t0);
    }
    return {};
  }

 private:
  Status attach(GLuint fbo, GLuint tex) {
    detail::attach_colours(m_gl, fbo, &tex, 1);
    return detail::check_framebuffer_complete(m_gl, std::string(m_name) + ": float framebuffer incomplete");
  }

  void draw(GLuint fbo, GLuint tex, const std::vector<float>& taps, int dx, int dy, float divisor) {
    m_gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    m_gl.BindTexture(GL_TEXTURE_2D, tex);
    m_gl.Uniform1i(m_cache.u_count, static_cast<GLint>(taps.size()));
    m_gl.Uniform1fv(m_cache.u_taps, static_cast<GLsizei>(taps.size()), taps.data());
    m_gl.Uniform2i(m_cache.u_dir, dx, dy);
    m_gl.Uniform1f(m_cache.u_divisor, divisor);
    m_gl.DrawArrays(GL_TRIANGLES, 0, 3);
  }

  const GlApi& m_gl;
  detail::PassCache& m_cache;
  const char* m_name;
  std::vector<float> m_pack;
};

Status run(Context& ctx, const char* name, const PlaneF& src, std::vector<Job>& jobs, GlTimings* timings) {
  INKWELL_TRY(check_input(name, ctx, src, jobs));
  GlTimings t;
  auto t0 = Clock::now();
  INKWELL_TRY(check_finite(name, src, "input"));
  t.upload_ms += ms_since(t0);
  INKWELL_TRY(ctx.make_current());
  try {
    for (Job& j : jobs) j.out = PlaneF(src.width, src.height, src.channels);
    Runner r(ctx.api(), ctx.cache(), name);
    INKWELL_TRY(r.setup());
    for (int c0 = 0; c0 < src.channels; c0 += kGroup) {
      INKWELL_TRY(r.group(src, c0, std::min(kGroup, src.channels - c0), jobs, t));
    }
  } catch (const std::bad_alloc&) {
    return Status::input_error(std::string(name) + ": out of memory for " + std::to_string(jobs.size()) + " " +
                               size_text(src) + " float planes");
  }
  t0 = Clock::now();
  for (const Job& j : jobs) INKWELL_TRY(check_finite(name, j.out, j.what));
  t.readback_ms += ms_since(t0);
  if (timings) *timings = t;
  return {};
}

}  // namespace

Status sobel_gl(Context& ctx, const PlaneF& src, PlaneF& gx, PlaneF& gy, const filters::SobelParams& p,
                GlTimings* timings) {
  if (&gx == &gy) return Status::usage_error("sobel_gl: gx and gy must be different planes");
  const filters::SeparableKernel k = filters::kernel_weights(p.kind);
  const float divisor = p.normalize ? k.step_response : 1.0f;
  std::vector<Job> jobs = {{&k.derivative, &k.smoothing, divisor, "gx", {}},
                           {&k.smoothing, &k.derivative, divisor, "gy", {}}};
  INKWELL_TRY(run(ctx, "sobel_gl", src, jobs, timings));
  gx = std::move(jobs[0].out);
  gy = std::move(jobs[1].out);
  return {};
}

Status separable_filter_gl(Context& ctx, const PlaneF& src, const std::vector<float>& along_x,
                           const std::vector<float>& along_y, PlaneF& dst, GlTimings* timings) {
  std::vector<Job> jobs = {{&along_x, &along_y, 1.0f, "output", {}}};
  INKWELL_TRY(run(ctx, "separable_filter_gl", src, jobs, timings));
  dst = std::move(jobs[0].out);
  return {};
}

}  // namespace inkwell::gl
