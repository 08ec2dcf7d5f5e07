// An offscreen OpenGL core context (4.5 by default), for the GLSL passes of inkwell.
//
// One interface, one backend today (OSMesa, on the CPU through Mesa's llvmpipe or
// softpipe: GALLIUM_DRIVER picks); an EGL surfaceless context can slot in behind the
// same interface later. No GL or OSMesa type appears here.
// Invariants:
//  - A Context is used from one thread at a time; every GL pass calls make_current()
//    first, so several contexts may coexist on one thread.
//  - width()/height() are the default framebuffer's size; passes render into their own
//    framebuffer objects and check a plane's size against max_size() themselves.
//  - Environment: INKWELL_GL_DISABLE=1 makes create_offscreen_context fail with an Input
//    error (tests use it to prove the CPU path does not depend on GL).
#pragma once

#include <inkwell/gbuffer/status.h>

#include <memory>
#include <string>

namespace inkwell::gl {

namespace detail {
struct GlApi;      // the loaded entry points, private to inkwell_gl (src/gl_api.h)
struct PassCache;  // compiled programs, private to inkwell_gl (src/pass_cache.h)
}

struct ContextParams {
  int width = 16;   // default framebuffer width in pixels, [1, max_size().width]
  int height = 16;  // default framebuffer height in pixels, [1, max_size().height]
  // Lowest acceptable core profile version, >= 3.3. Every pass of this module (filters, ink,
  // the mesh G-buffer pass) is written in GLSL 330 so that it also runs on Mesa's softpipe
  // (3.3 core in Mesa 22.3); 4.5 is the default because llvmpipe offers it.
  int major = 4;
  int minor = 5;
};

/// The largest width and height (pixels) a context can render or sample: the minimum of
/// the backend's surface limit, GL_MAX_TEXTURE_SIZE and GL_MAX_VIEWPORT_DIMS.
struct SizeLimit {
  int width = 0;
  int height = 0;
};

class Context {
 public:
  virtual ~Context() = default;
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  /// Binds this context to the calling thread. Cost: a pointer swap (OSMesa).
  virtual Status make_current() = 0;
  /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)" (for the trace).
  virtual const std::string& renderer() const = 0;
  /// GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6".
  virtual const std::string& version() const = 0;
  /// "osmesa" (later "egl").
  virtual const char* backend() const = 0;
  /// Default framebuffer size in pixels.
  virtual int width() const = 0;
  virtual int height() const = 0;
  /// Largest plane a pass may render, in pixels (see SizeLimit).
  virtual SizeLimit max_size() const = 0;
  /// The loaded GL entry points (inkwell_gl's own passes only).
  virtual const detail::GlApi& api() const = 0;
  /// This context's compiled programs (inkwell_gl's own passes only).
  virtual detail::PassCache& cache() = 0;

 protected:
  Context() = default;
};

/// A current OpenGL (major.minor or later) core context with a width x height default framebuffer, or an Input
/// error ("OpenGL: cannot create an OSMesa 4.5 core context (...)", "OpenGL: 70000x16 exceeds
/// ...", "OpenGL: disabled by INKWELL_GL_DISABLE=1"). Cost: milliseconds (driver start-up).
Expected<std::unique_ptr<Context>> create_offscreen_context(const ContextParams& p = {});

}  // namespace inkwell::gl
