// gbuffer_pass_fields() and validate(GBufferPassParams) (gbuffer_pass_params.h).
#include <inkwell/filters/gbuffer_pass_params.h>

#include <cfloat>

namespace inkwell::filters {

const gbuffer::FieldTable<GBufferPassParams>& gbuffer_pass_fields() {
  using namespace gbuffer;
  using P = GBufferPassParams;
  static const FieldTable<P> table = {
      choice_field("format", &P::format,
                   choices_of({GBufferFormat::Float32, GBufferFormat::Rgba16, GBufferFormat::Rgba8}),
                   "render target: float32, or the packed rgba16 / rgba8 (filters/packed_format.h)"),
      bool_field("ids", &P::ids, "render object_id and material_id (two R32UI targets)"),
      choice_field("normals", &P::normals, choices_of({NormalSpace::World, NormalSpace::View}),
                   "space of the normal plane: world (Blender's Normal pass) or view"),
      bool_field("renormalize", &P::renormalize,
                 "rgba16/rgba8: decoded normals rescaled to unit length (filters::UnpackParams)"),
      number_field("background_depth", &P::background_depth, open_closed(0, FLT_MAX), "scene units",
                   "depth plane value where nothing was hit"),
  };
  return table;
}

Status validate(const GBufferPassParams& p) {
  return gbuffer::validate_fields(p, gbuffer_pass_fields(), "GBufferPassParams.");
}

}  // namespace inkwell::filters
