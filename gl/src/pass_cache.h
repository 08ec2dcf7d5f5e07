// Per-context cache of compiled programs (building one costs ~20 ms on llvmpipe). Holds only
// GL names: the context frees the objects when it is destroyed, so no GL call is needed here.
#pragma once

#include "gl_api.h"

#include <map>
#include <string>

namespace inkwell::gl::detail {

struct PassCache {
  GLuint separable = 0;  ///< fullscreen.vert + separable.frag, 0 until first use
  GLint u_src = -1, u_count = -1, u_taps = -1, u_dir = -1, u_divisor = -1;
  GLuint vao = 0;
  // The last call's textures (source, middle, destination) and framebuffers (middle,
  // destination), kept so that a call of the same size only re-uploads: allocating ~100 MB of
  // fresh texture memory per 1080p call costs more than the filter. Held until the context dies.
  GLuint tex[3] = {0, 0, 0};
  GLuint fbo[2] = {0, 0};
  int width = 0, height = 0, channels = 0;  ///< what tex[] holds (channels 1..4)

  /// Other passes' programs by name ("gbuffer", "ink.depth", ...), built on first use.
  std::map<std::string, GLuint> programs;
  // Passes that keep textures or framebuffers between calls add their own member below
  // (one struct per pass, GL names only), never reuse another pass's.
};

}  // namespace inkwell::gl::detail
