// The parameters of the silhouette methods (gl::render_silhouettes, gl/silhouette_pass.h, which
// describes each method). They live here, beside the mesh edge census, so that a build without
// OpenGL still knows them: the render_silhouettes node lists and checks them either way.
#pragma once

#include <inkwell/filters/ink.h>
#include <inkwell/gbuffer/fields.h>
#include <inkwell/gbuffer/status.h>

#include <string>

namespace inkwell::toon {

enum class SilhouetteMethod { SurfaceAngle, BackfaceBias, Shell, EdgeExpansion, ImageSpace, ExplicitEdges };
/// "surface_angle", "backface_bias", "shell", "edge_expansion", "image_space", "explicit_edges"
const char* to_string(SilhouetteMethod m);
/// The inverse of to_string; a Usage error listing the names otherwise.
Status parse_silhouette_method(const std::string& name, SilhouetteMethod& out);

// Each scalar parameter's key, range, unit and doc is its line in silhouette_fields()
// (toon/src/silhouette_params.cpp); the defaults are these initializers.
struct SilhouetteParams {
  SilhouetteMethod method = SilhouetteMethod::ExplicitEdges;
  // ExplicitEdges: quad width; Shell/EdgeExpansion: push distance; ImageSpace: ink.width_px (so
  // also within the ink's range). SurfaceAngle has no width (set by curvature).
  float width_px = 2;
  // Between face (ExplicitEdges) or pixel (ImageSpace: ink.crease_deg) normals.
  float crease_deg = 60;
  bool creases = true;
  // ExplicitEdges: edges between two faces of one mesh with different material ids
  // (toon::kEdgeMaterial), drawn like borders (always, depth-tested); ImageSpace: ink.material.
  bool materials = true;
  // ExplicitEdges: the curves where two faces pass through each other (toon::find_intersections,
  // between objects and within one), drawn depth-tested in their own class. Other methods: none
  // (an image cannot tell an interpenetration from a resting contact).
  bool intersections = true;
  float surface_angle = 0.25f;
  // ImageSpace: the ink settings; width_px, crease_deg, creases and materials above override
  // its width_px, crease_deg, crease and material (ink.format is the node's `format`).
  filters::InkParams ink;
  // ExplicitEdges: lines are drawn at window depth * (1 + line_depth_bias), i.e. toward the
  // camera by about that fraction of their distance. The depth pre-pass triangles also get
  // glPolygonOffset(-(width_px / 2 + 1), 0) (slope only, away from the camera), so a wide quad
  // is not eaten by the sloped face it lies on; the relative bias covers faces seen head-on
  // (slope 0, where line and face depths tie). Larger biases let edges just behind a surface show
  // (F1 against Freestyle per bias: bench/silhouette_bench.cpp).
  float line_depth_bias = 1e-4f;
  // BackfaceBias: glPolygonOffset(offset_factor, offset_units) of the back faces toward the
  // camera. The line is about factor pixels wide on grazing faces only. On a float depth buffer
  // one unit is 2^-23 of the face's largest window depth, so 1e4 ~ 1.2e-3 of the distance.
  float offset_factor = 2;
  float offset_units = 1e4f;
  // BackfaceBias: the front faces' depth pre-pass gets glPolygonOffset(-front_offset_factor, 0),
  // away from the camera by their own slope, so that the line's width follows the slopes of both
  // faces at the silhouette (the lecture's method), not only the back face's; 0 = the back face's
  // slope only. Mean F1 over the public scenes on llvmpipe: 0.746 at 0, 0.784 at 2, 0.773 at 4
  // (tests/silhouette_gl/silhouette_golden_test.cpp, BackfaceFrontSlopeSweep).
  float front_offset_factor = 2;
};
const gbuffer::FieldTable<SilhouetteParams>& silhouette_fields();
/// Every field in its range, and for ImageSpace the ink it runs (image_space_ink); the Usage
/// error names the field: "SilhouetteParams.width_px = 0 is outside (0, 64]". O(fields).
Status validate(const SilhouetteParams& p);

/// The InkParams the ImageSpace method runs: p.ink with width_px, crease_deg and creases applied.
filters::InkParams image_space_ink(const SilhouetteParams& p);

}  // namespace inkwell::toon
