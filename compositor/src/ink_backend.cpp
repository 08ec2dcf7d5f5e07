// ink_lines' backends. The GL one is compiled only when inkwell::gl is built (INKWELL_HAVE_GL).
#include "ink_backend.h"

#ifdef INKWELL_HAVE_GL
#include <inkwell/gl/context.h>
#include <inkwell/gl/ink_gl.h>

#include <memory>
#endif

namespace inkwell::compositor::detail {

Expected<gl::Context*> thread_gl_context(const std::string& what) {
#ifdef INKWELL_HAVE_GL
  // Frames run in parallel on TBB threads and a context is current on one thread: one per
  // thread, made on first use (driver start-up costs milliseconds, the ink programs ~100 ms).
  thread_local std::unique_ptr<gl::Context> context;
  if (!context) {
    gl::ContextParams cp;
    cp.major = 3;  // every pass is GLSL 330: softpipe's 3.3 will do
    cp.minor = 3;
    auto made = gl::create_offscreen_context(cp);
    if (!made) {
      return Status::input_error(what + ": OpenGL is not available (" + made.status().message() + ")");
    }
    context = std::move(*made);
  }
  if (Status s = context->make_current(); !s.ok()) return s.with_context(what);
  return context.get();
#else
  return Status::input_error(what + ": this inkwell was built without OpenGL (INKWELL_WITH_GL=OFF or no OSMesa)");
#endif
}

Status detect_ink_on(const std::string& backend, const gbuffer::GBuffer& gb, filters::InkMasks& out,
                     const filters::InkParams& p, std::vector<std::string>& notes, const filters::StyledSink& sink) {
  if (backend != "gl") {
    notes.push_back("backend: cpu");
    return filters::detect_ink(gb, out, p, sink);
  }
#ifdef INKWELL_HAVE_GL
  auto context = thread_gl_context("backend gl");
  if (!context) return Status::input_error(context.status().message() + "; backend cpu needs none");
  notes.push_back("backend: gl (" + (*context)->renderer() + ", " + (*context)->version() + ")");
  INKWELL_TRY(gl::detect_ink(**context, gb, out, p));
  if (sink)
    for (int t = filters::kEdgeTypeCount - 1; t >= 0; --t)
      if (!out.styled[t].empty()) INKWELL_TRY(sink(static_cast<filters::EdgeType>(t), out.styled[t]));
  return {};
#else
  (void)gb, (void)out, (void)p, (void)sink;
  return Status::input_error("backend gl: this inkwell was built without OpenGL (INKWELL_WITH_GL=OFF or no "
                             "OSMesa); backend cpu needs none");
#endif
}

Status detect_ink_on(const std::string& backend, const gbuffer::GBuffer& gb, filters::InkMasks& out,
                     const filters::InkParams& p, std::vector<std::string>& notes,
                     const filters::StyledRowsSink& sink) {
  if (backend != "gl") {
    notes.push_back("backend: cpu");
    return filters::detect_ink_in_bands(gb, out, p, sink);
  }
  const filters::StyledSink whole = [&](filters::EdgeType t, PlaneF& styled) {
    filters::StyledRows rows;
    rows.type = t;
    rows.y1 = styled.height;
    rows.x1 = styled.width;
    rows.stride = static_cast<size_t>(styled.width);
    rows.coverage = styled.data.data();
    INKWELL_TRY(sink(rows));
    styled = PlaneF();  // as detect_ink_in_bands: no styled planes are returned
    return Status{};
  };
  return detect_ink_on(backend, gb, out, p, notes, whole);
}

}  // namespace inkwell::compositor::detail
