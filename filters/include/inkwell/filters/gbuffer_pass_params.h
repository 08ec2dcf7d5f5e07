// The parameters of the G-buffer pass (gl::render_gbuffer, gl/gbuffer_pass.h), beside the packed
// formats it writes (packed_format.h). Here, in a CPU module, so that a build without OpenGL
// still knows them: the render_gbuffer node lists and checks them either way.
#pragma once

#include <inkwell/filters/packed_format.h>
#include <inkwell/gbuffer/fields.h>
#include <inkwell/gbuffer/gbuffer.h>
#include <inkwell/gbuffer/status.h>

namespace inkwell::filters {

// Each parameter's key, range, unit and doc is its line in gbuffer_pass_fields()
// (filters/src/gbuffer_pass_params.cpp); the defaults are these initializers.
struct GBufferPassParams {
  GBufferFormat format = GBufferFormat::Float32;
  bool ids = true;  // off: an R8 coverage target only
  gbuffer::NormalSpace normals = gbuffer::NormalSpace::World;
  bool renormalize = true;
  float background_depth = 1e10f;
};
const gbuffer::FieldTable<GBufferPassParams>& gbuffer_pass_fields();
/// Every field in its range; the Usage error names it: "GBufferPassParams.normals = 0 is not
/// one of world, view". O(fields).
Status validate(const GBufferPassParams& p);

}  // namespace inkwell::filters
