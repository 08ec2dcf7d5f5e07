// Where ink_lines computes its masks: the CPU (filters::detect_ink) or the GL twin
// (gl::detect_ink on an offscreen context per thread). Private to the compositor.
#pragma once

#include <inkwell/filters/ink.h>
#include <inkwell/gbuffer/gbuffer.h>
#include <inkwell/gbuffer/status.h>

#include <string>
#include <vector>

namespace inkwell::gl {
class Context;
}

namespace inkwell::compositor::detail {

/// This thread's offscreen GL context (3.3 core or later), made on the thread's first call and
/// kept for its later frames; an Input error naming OpenGL when there is none (built without
/// GL, INKWELL_GL_DISABLE=1, no driver). `what` names the caller in the message.
Expected<gl::Context*> thread_gl_context(const std::string& what);

/// detect_ink on `backend` ("cpu" | "gl"); appends "backend: ..." (with the GL renderer) to
/// `notes` for the trace. Without GL (built without it, INKWELL_GL_DISABLE=1, no driver) "gl"
/// is an Input error that says so; "cpu" never touches GL. The GL context is created on a
/// thread's first gl call and kept for the thread's later frames (programs and textures too).
/// `sink` as filters::detect_ink's; the GL backend, which styles every type at once, calls it
/// afterwards in the same order.
Status detect_ink_on(const std::string& backend, const gbuffer::GBuffer& gb, filters::InkMasks& out,
                     const filters::InkParams& p, std::vector<std::string>& notes,
                     const filters::StyledSink& sink = {});
/// The same with filters::detect_ink_in_bands' sink (its styled planes are never made on the
/// CPU); the GL backend hands each type's plane over as one block of rows, in the same order.
Status detect_ink_on(const std::string& backend, const gbuffer::GBuffer& gb, filters::InkMasks& out,
                     const filters::InkParams& p, std::vector<std::string>& notes,
                     const filters::StyledRowsSink& sink);

}  // namespace inkwell::compositor::detail
