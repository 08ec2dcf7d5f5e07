// The OSMesa backend of Context: a 4.5 core context drawing into a client RGBA8 buffer.
//
// libOSMesa is opened with dlopen on the first context, not linked: it brings LLVM (libLLVM-15,
// 42 MiB resident once relocated) and a dozen other libraries into every process that links
// inkwell::gl, and most runs (a CPU composite) never draw. Linked, every `inkwell` process paid
// for it at start-up; now only the ones that create a context do.
#include "context_base.h"  // gl_api.h before GL/osmesa.h (glcorearb.h first)

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

namespace inkwell::gl {

namespace {

// The six OSMesa entry points inkwell calls, from the library opened at first use.
struct OsmesaLibrary {
  decltype(&::OSMesaCreateContextAttribs) create_context_attribs = nullptr;
  decltype(&::OSMesaCreateContextExt) create_context_ext = nullptr;
  decltype(&::OSMesaDestroyContext) destroy_context = nullptr;
  decltype(&::OSMesaMakeCurrent) make_current = nullptr;
  decltype(&::OSMesaGetIntegerv) get_integerv = nullptr;
  decltype(&::OSMesaGetProcAddress) get_proc_address = nullptr;
  std::string error;  ///< "" when every entry point was found
};

template <typename F>
bool find_symbol(void* handle, const char* name, F& out, std::string& error) {
  out = reinterpret_cast<F>(dlsym(handle, name));
  if (!out && error.empty()) error = std::string("no symbol ") + name;
  return out != nullptr;
}

OsmesaLibrary open_osmesa() {
  OsmesaLibrary lib;
  // The soname found at configure time first (INKWELL_OSMESA_SONAME), then the usual names.
  // Never closed: Mesa does not support being unloaded, and it stays for the process anyway.
  void* handle = nullptr;
  std::string tried;
  for (const char* name : {INKWELL_OSMESA_SONAME, "libOSMesa.so.8", "libOSMesa.so"}) {
    handle = dlopen(name, RTLD_NOW | RTLD_LOCAL);
    if (handle) break;
    const char* why = dlerror();
    tried += std::string(tried.empty() ? "" : "; ") + (why ? why : name);
  }
  if (!handle) {
    lib.error = "cannot load libOSMesa (" + tried + "); on Debian: apt-get install libosmesa6";
    return lib;
  }
  std::string missing;
  find_symbol(handle, "OSMesaCreateContextAttribs", lib.create_context_attribs, missing);
  find_symbol(handle, "OSMesaCreateContextExt", lib.create_context_ext, missing);
  find_symbol(handle, "OSMesaDestroyContext", lib.destroy_context, missing);
  find_symbol(handle, "OSMesaMakeCurrent", lib.make_current, missing);
  find_symbol(handle, "OSMesaGetIntegerv", lib.get_integerv, missing);
  find_symbol(handle, "OSMesaGetProcAddress", lib.get_proc_address, missing);
  if (!missing.empty()) lib.error = "libOSMesa has " + missing;
  return lib;
}

const OsmesaLibrary& osmesa() {
  static const OsmesaLibrary lib = open_osmesa();  // thread-safe, once
  return lib;
}

std::string size_text(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

const char* driver_hint() {
  const char* d = std::getenv("GALLIUM_DRIVER");
  return d && *d ? d : "default gallium driver";
}

// OSMesa draws through Mesa's software winsys, which has llvmpipe and softpipe. Any other
// GALLIUM_DRIVER (zink, d3d12, swr, "LLVMPIPE": names are case-sensitive) leaves Mesa 22.3
// without a screen, and OSMesaCreateContextAttribs then crashes (SIGSEGV) instead of
// failing; so such a name is refused before Mesa sees it.
Status check_gallium_driver() {
  const char* d = std::getenv("GALLIUM_DRIVER");
  if (!d || !*d) return {};
  const std::string name = d;
  if (name == "llvmpipe" || name == "softpipe") return {};
  return Status::input_error("OpenGL: cannot create an OSMesa context with GALLIUM_DRIVER=" + name +
                             ": OSMesa renders with llvmpipe or softpipe only (unset GALLIUM_DRIVER for the "
                             "default)");
}

// Every inkwell shader is GLSL 330. Mesa caps GLSL at MESA_GLSL_VERSION_OVERRIDE (read with
// sscanf "%u", as here), and under a value below 140 Mesa 22.3 crashes (SIGSEGV) inside
// OSMesaCreateContextAttribs; a value below 330 could only fail later anyway.
Status check_glsl_override() {
  const char* v = std::getenv("MESA_GLSL_VERSION_OVERRIDE");
  unsigned glsl = 0;
  if (!v || std::sscanf(v, "%u", &glsl) != 1 || glsl >= 330) return {};
  return Status::input_error(std::string("OpenGL: cannot create an OSMesa context with MESA_GLSL_VERSION_OVERRIDE=") +
                             v + ": it caps GLSL below 330, the version inkwell's shaders are written in (unset it)");
}

// Why a context could not be made, in the user's terms: what a default (compatibility)
// context on this driver reports, and the Mesa overrides that cap the version. Runs only on
// the failure path; it leaves no context current (every pass calls make_current() first).
std::string creation_failure_detail() {
  std::string detail = driver_hint();
  if (OSMesaContext probe = osmesa().create_context_ext(OSMESA_RGBA, 0, 0, 0, nullptr)) {
    unsigned char pixel[4] = {0, 0, 0, 0};
    using GetString = const GLubyte* (*)(GLenum);
    const auto get = reinterpret_cast<GetString>(osmesa().get_proc_address("glGetString"));
    if (get && osmesa().make_current(probe, pixel, GL_UNSIGNED_BYTE, 1, 1)) {
      const GLubyte* v = get(GL_VERSION);
      const GLubyte* r = get(GL_RENDERER);
      if (v && r) {
        detail = std::string("the driver offers OpenGL ") + reinterpret_cast<const char*>(v) + " on " +
                 reinterpret_cast<const char*>(r);
      }
    }
    osmesa().destroy_context(probe);
  }
  for (const char* var : {"MESA_GL_VERSION_OVERRIDE", "MESA_GLSL_VERSION_OVERRIDE"}) {
    if (const char* v = std::getenv(var); v && *v) detail += std::string("; ") + var + "=" + v + " is set";
  }
  return detail;
}

class OsmesaContext final : public detail::ContextBase {
 public:
  ~OsmesaContext() override {
    if (m_ctx) osmesa().destroy_context(m_ctx);
  }

  Status init(const ContextParams& p) {
    const std::string want = std::to_string(p.major) + "." + std::to_string(p.minor);
    if (p.major * 10 + p.minor < 33 || p.minor < 0 || p.minor > 9) {
      return Status::usage_error("OpenGL: core profile " + want + " requested; inkwell needs 3.3 or later");
    }
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, p.major,
                           OSMESA_CONTEXT_MINOR_VERSION, p.minor, 0};
    INKWELL_TRY(check_gallium_driver());
    INKWELL_TRY(check_glsl_override());
    if (!osmesa().error.empty()) {
      return Status::input_error("OpenGL: cannot create an OSMesa " + want + " core context: " + osmesa().error);
    }
    m_ctx = osmesa().create_context_attribs(attribs, nullptr);
    if (!m_ctx) {
      return Status::input_error("OpenGL: cannot create an OSMesa " + want +
                                 " core context (OSMesaCreateContextAttribs failed; " + creation_failure_detail() +
                                 ")");
    }
    // Bind a 1x1 buffer first: the limits can only be queried with a current context, and the
    // requested buffer must not be allocated before its size has been checked.
    INKWELL_TRY(bind(1, 1));
    if (const std::string missing = detail::load_gl_api(m_api, osmesa().get_proc_address); !missing.empty()) {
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
    osmesa().get_integerv(OSMESA_MAX_WIDTH, &os_w);
    osmesa().get_integerv(OSMESA_MAX_HEIGHT, &os_h);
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
  const char* backend() const override { return "osmesa"; }

 private:
  Status bind(int w, int h) {
    try {
      m_buffer.resize(static_cast<size_t>(w) * static_cast<size_t>(h) * 4);
    } catch (const std::bad_alloc&) {
      return Status::input_error("OpenGL: out of memory for a " + size_text(w, h) + " RGBA8 default framebuffer");
    }
    if (!osmesa().make_current(m_ctx, m_buffer.data(), GL_UNSIGNED_BYTE, w, h)) {
      return Status::input_error("OpenGL: OSMesaMakeCurrent failed for a " + size_text(w, h) + " buffer (" +
                                 driver_hint() + ")");
    }
    m_width = w;
    m_height = h;
    return {};
  }

  OSMesaContext m_ctx = nullptr;
  std::vector<unsigned char> m_buffer;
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
