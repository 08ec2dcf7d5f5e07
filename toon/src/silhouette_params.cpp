// silhouette_fields() and validate(SilhouetteParams) (silhouette_params.h).
#include <inkwell/toon/silhouette_params.h>

#include <string>
#include <vector>

namespace inkwell::toon {

namespace {

const std::vector<gbuffer::FieldChoice>& method_choices() {
  using M = SilhouetteMethod;
  static const auto choices = gbuffer::choices_of(
      {M::SurfaceAngle, M::BackfaceBias, M::Shell, M::EdgeExpansion, M::ImageSpace, M::ExplicitEdges});
  return choices;
}

// The ink's own format field (its key, choices and default), said to be image_space's.
gbuffer::Field<SilhouetteParams> image_space_format() {
  auto f = gbuffer::nested_field(&SilhouetteParams::ink, gbuffer::pick_field(filters::ink_fields(), "format"));
  f.doc = "image_space: the G-buffer format detect_ink sees (float32, or the packed rgba16 / rgba8)";
  return f;
}

}  // namespace

const char* to_string(SilhouetteMethod m) {
  switch (m) {
    case SilhouetteMethod::SurfaceAngle: return "surface_angle";
    case SilhouetteMethod::BackfaceBias: return "backface_bias";
    case SilhouetteMethod::Shell: return "shell";
    case SilhouetteMethod::EdgeExpansion: return "edge_expansion";
    case SilhouetteMethod::ImageSpace: return "image_space";
    case SilhouetteMethod::ExplicitEdges: return "explicit_edges";
  }
  return "unknown";
}

Status parse_silhouette_method(const std::string& name, SilhouetteMethod& out) {
  for (const auto& c : method_choices()) {
    if (name == c.name) {
      out = static_cast<SilhouetteMethod>(c.value);
      return {};
    }
  }
  return Status::usage_error("silhouette method \"" + name + "\" is not one of " +
                             gbuffer::choice_names(gbuffer::pick_field(silhouette_fields(), "method")));
}

const gbuffer::FieldTable<SilhouetteParams>& silhouette_fields() {
  using namespace gbuffer;
  using P = SilhouetteParams;
  static const FieldTable<P> table = {
      choice_field("method", &P::method, method_choices(), "which silhouette method draws the lines"),
      number_field("width_px", &P::width_px, open_closed(0, 64), "",
                   "line width in pixels (image_space: >= 0.5; surface_angle: unused)"),
      number_field("crease_deg", &P::crease_deg, open(0, 180), "degrees",
                   "angle between normals that counts as a crease"),
      bool_field("creases", &P::creases, "draw creases (explicit_edges, image_space)"),
      bool_field("materials", &P::materials, "draw material boundaries (explicit_edges, image_space)"),
      bool_field("intersections", &P::intersections,
                 "draw the curves where two surfaces pass through each other (explicit_edges)"),
      number_field("surface_angle", &P::surface_angle, open(0, 1), "", "surface_angle: |V.N| below this is silhouette"),
      number_field("line_depth_bias", &P::line_depth_bias, closed(0, 0.1), "",
                   "explicit_edges: lines move toward the camera by this fraction of their depth"),
      number_field("offset_factor", &P::offset_factor, closed(0, 1000), "",
                   "backface_bias: glPolygonOffset factor, multiples of the depth slope per pixel"),
      number_field("offset_units", &P::offset_units, closed(0, 1e6), "", "backface_bias: glPolygonOffset units"),
      number_field("front_offset_factor", &P::front_offset_factor, closed(0, 1000), "",
                   "backface_bias: front faces pushed away by this many depth slopes per pixel"),
      image_space_format(),
  };
  return table;
}

filters::InkParams image_space_ink(const SilhouetteParams& p) {
  filters::InkParams ink = p.ink;
  ink.width_px = p.width_px;
  ink.crease_deg = p.crease_deg;
  ink.crease = ink.crease && p.creases;
  ink.material = ink.material && p.materials;
  return ink;
}

Status validate(const SilhouetteParams& p) {
  INKWELL_TRY(gbuffer::validate_fields(p, silhouette_fields(), "SilhouetteParams."));
  if (p.method == SilhouetteMethod::ImageSpace)
    INKWELL_TRY(filters::validate(image_space_ink(p)).with_context("SilhouetteParams (image_space)"));
  return {};
}

}  // namespace inkwell::toon
