// The graph's blend ops on textures that stay on the GPU (compositor/blend.h's arithmetic).
#pragma once

#include <inkwell/gbuffer/status.h>
#include <inkwell/gl/context.h>
#include <inkwell/gl/pass_textures.h>

namespace inkwell::gl {

/// out = fg over bg (premultiplied RGBA32F textures of one size, all made on ctx; out is
/// neither input). compositor::over's arithmetic, within an ulp (a fused multiply-add).
/// Errors: sizes or formats differ (Input, as the CPU's "image sizes differ"), GL failures
/// (Internal). Cost: one fullscreen pass, no read-back.
Status over_textures(Context& ctx, const Texture& fg, const Texture& bg, const Texture& out);

}  // namespace inkwell::gl
