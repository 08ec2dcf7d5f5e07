// Running inkwell's GL passes inside a renderer's own OpenGL context.
//
// A renderer that already has a current OpenGL 3.3+ core context wraps it in a Context that
// does not own it: inkwell loads its entry points through the host's loader
// (OSMesaGetProcAddress, eglGetProcAddress, or glXGetProcAddress behind a small lambda that
// casts the name to const GLubyte*), creates its programs, textures and framebuffers in the
// host's context on first use, and deletes them when the Context is destroyed.
// Invariants:
//  - The host's context must be current on the calling thread whenever a pass runs and when the
//    Context is destroyed (the destructor deletes inkwell's GL objects, which needs it current).
//    Given a `current_context` query, make_current() checks that the adopted context is the
//    current one (an Input error otherwise) and the destructor deletes nothing when it is not
//    (leaking beats deleting another context's objects that happen to have the same names).
//    Without a query make_current() only checks that some context answers glGetString.
//  - Use from one thread at a time, like every Context.
//  - No GL or windowing type appears here: texture names are plain unsigned ints.
#pragma once

#include <inkwell/gbuffer/status.h>
#include <inkwell/gl/context.h>

#include <memory>

namespace inkwell::gl {

/// A GetProcAddress: returns the entry point named e.g. "glDrawArrays", or null.
using ProcLoader = void (*(*)(const char*))();
/// Returns the native handle of the calling thread's current context (eglGetCurrentContext,
/// OSMesaGetCurrentContext, glXGetCurrentContext cast to void*), or null when none is current.
using CurrentContextQuery = void* (*)();

/// Wraps the calling thread's current context (3.3 core or later). Errors (Input): no loader,
/// a missing entry point (named), no current context, or a version below 3.3.
/// Cost: ~60 GetProcAddress calls and a few glGet queries.
Expected<std::unique_ptr<Context>> adopt_current_context(ProcLoader get_proc_address,
                                                         CurrentContextQuery current_context = nullptr);

}  // namespace inkwell::gl
