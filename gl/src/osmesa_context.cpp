// The OSMesa backend of Context: a 4.5 core context drawing into a client RGBA8 buffer.
#include "gl_api.h"  // before GL/osmesa.h (glcorearb.h first)
#include "pass_cache.h"

#include <inkwell/gl/context.h>

#include <GL/osmesa.h>

#include <algorithm>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

namespace inkwell::gl {

namespace {

std::string size_text(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

const char* driver_hint() {
  const char* d = std::getenv("GALLIUM_DRIVER");
  return d && *d ? d : "default gallium driver";
}

class OsmesaContext final : public Context {
 public:
  ~OsmesaContext() override {
    if (m_ctx) OSMesaDestroyContext(m_ctx);
  }

  Status init(const ContextParams& p) {
    const std::string want = std::to_string(p.major) + "." + std::to_string(p.minor);
    if (p.major * 10 + p.minor < 33 || p.minor < 0 || p.minor > 9) {
      return Status::usage_error("OpenGL: core profile " + want + " requested; inkwell needs 3.3 or later");
    }
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, p.major,
                           OSMESA_CONTEXT_MINOR_VERSION, p.minor, 0};
    m_ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!m_ctx) {
      return Status::input_error("OpenGL: cannot create an OSMesa " + want +
                                 " core context (OSMesaCreateContextAttribs failed; " + driver_hint() + ")");
    }
    // Bind a 1x1 buffer first: the limits can only be queried with a current context, and the
    // requested buffer must not be allocated before its size has been checked.
    INKWELL_TRY(bind(1, 1));
    if (const std::string missing = detail::load_gl_api(m_api, &OSMesaGetProcAddress); !missing.empty()) {
      return Status::input_error("OpenGL: cannot create an OSMesa " + want + " core context (no entry point " + missing +
                                 ")");
    }
    const GLubyte* r = m_api.GetString(GL_RENDERER);
    const GLubyte* v = m_api.GetString(GL_VERSION);
    m_renderer = r ? reinterpret_cast<const char*>(r) : "?";
    m_version = v ? reinterpret_cast<const char*>(v) : "?";
    GLint major = 0, minor = 0;
    m_api.GetIntegerv(GL_MAJOR_VERSION, &major);
    m_api.GetIntegerv(GL_MINOR_VERSION, &minor);
    if (major * 10 + minor < p.major * 10 + p.minor) {
      return Status::input_error("OpenGL: cannot create an OSMesa " + want + " core context (got " + m_version +
                                 " on " + m_renderer + ")");
    }
    GLint os_w = 0, os_h = 0, tex = 0, vp[2] = {0, 0};
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &os_w);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &os_h);
    m_api.GetIntegerv(GL_MAX_TEXTURE_SIZE, &tex);
    m_api.GetIntegerv(GL_MAX_VIEWPORT_DIMS, vp);
    m_limit.width = std::min({os_w, tex, vp[0]});
    m_limit.height = std::min({os_h, tex, vp[1]});
    if (p.width < 1 || p.height < 1 || p.width > m_limit.width || p.height > m_limit.height) {
      return Status::input_error("OpenGL: a " + size_text(p.width, p.height) + " context is outside [1x1, " +
                                 size_text(m_limit.width, m_limit.height) + "] (OSMESA_MAX " + size_text(os_w, os_h) +
                                 ", GL_MAX_TEXTURE_SIZE " + std::to_string(tex) + ", GL_MAX_VIEWPORT_DIMS " +
                                 size_text(vp[0], vp[1]) + ")");
    }
    return bind(p.width, p.height);
  }

  Status make_current() override { return bind(m_width, m_height); }
  const std::string& renderer() const override { return m_renderer; }
  const std::string& version() const override { return m_version; }
  const char* backend() const override { return "osmesa"; }
  int width() const override { return m_width; }
  int height() const override { return m_height; }
  SizeLimit max_size() const override { return m_limit; }
  const detail::GlApi& api() const override { return m_api; }
  detail::PassCache& cache() override { return m_cache; }

 private:
  Status bind(int w, int h) {
    try {
      m_buffer.resize(static_cast<size_t>(w) * static_cast<size_t>(h) * 4);
    } catch (const std::bad_alloc&) {
      return Status::input_error("OpenGL: out of memory for a " + size_text(w, h) + " RGBA8 default framebuffer");
    }
    if (!OSMesaMakeCurrent(m_ctx, m_buffer.data(), GL_UNSIGNED_BYTE, w, h)) {
      return Status::input_error("OpenGL: OSMesaMakeCurrent failed for a " + size_text(w, h) + " buffer (" +
                                 driver_hint() + ")");
    }
    m_width = w;
    m_height = h;
    return {};
  }

  OSMesaContext m_ctx = nullptr;
  std::vector<unsigned char> m_buffer;
  int m_width = 0, m_height = 0;
  SizeLimit m_limit;
  detail::GlApi m_api;
  detail::PassCache m_cache;
  std::string m_renderer, m_version;
};

}  // namespace

Expected<std::unique_ptr<Context>> create_offscreen_context(const ContextParams& p) {
  if (const char* off = std::getenv("INKWELL_GL_DISABLE"); off && *off && std::string(off) != "0") {
    return Status::input_error(std::string("OpenGL: disabled by INKWELL_GL_DISABLE=") + off);
  }
  auto ctx = std::make_unique<OsmesaContext>();
  INKWELL_TRY(ctx->init(p));
  return std::unique_ptr<Context>(std::move(ctx));
}

}  // namespace inkwell::gl
