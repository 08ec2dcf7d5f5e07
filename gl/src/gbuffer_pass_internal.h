// What the G-buffer pass's CPU side hands to its GL side (private to inkwell_gl): the
// scene flattened into one vertex array in view space, plus what was dropped on the way.
#pragma once

#include "gl_api.h"

#include <inkwell/gbuffer/gbuffer.h>
#include <inkwell/gbuffer/status.h>
#include <inkwell/scene/scene.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace inkwell::gl::detail {

/// One triangle corner as the vertex shader reads it (32 bytes, interleaved).
struct GBufferVertex {
  float position[3];        ///< view space
  float normal[3];          ///< output space (world or view), unit or zero
  std::uint32_t ids[2];     ///< object id, material id (>= 1 when ids are rendered)
};
static_assert(sizeof(GBufferVertex) == 32, "GBufferVertex is uploaded as a packed 32-byte record");

/// Largest |coordinate| in view space a corner may have. Beyond it the clipper's float
/// arithmetic is no longer safe from overflow (squares of 1e19 exceed FLT_MAX); such triangles
/// are dropped and counted. Scene units.
constexpr double kMaxViewCoordinate = 1e18;

struct SceneVertices {
  std::vector<GBufferVertex> vertices;  ///< 3 per triangle, no index buffer
  size_t input_triangles = 0;           ///< triangles in the scene
  size_t dropped_non_finite = 0;        ///< a corner non-finite after the transform (NaN input, overflow)
  size_t dropped_far_out = 0;           ///< a corner beyond kMaxViewCoordinate
  size_t dropped_bad_index = 0;         ///< an index >= vertex count
  size_t zero_normals = 0;              ///< corners whose normal was zero or non-finite (written as 0)
  std::vector<std::string> notes;       ///< assumptions (missing ids, ...)
};

/// Row-major 4x4 product, in double.
using Mat4 = scene::Mat4;
Mat4 multiply(const Mat4& a, const Mat4& b);

/// The GL clip matrix of c (row-major) with pixel row 0 (the top) on GL's first row.
Mat4 projection(const gbuffer::Camera& c);

/// Flattens every instance into view-space corners with output-space normals. Errors (Input):
/// a non-finite or non-affine model matrix, id arrays of the wrong size, ids < 1 when `ids`.
Status build_scene_vertices(const scene::Scene& s, const gbuffer::Camera& c, gbuffer::NormalSpace space,
                            bool ids, SceneVertices& out);

/// Creates `vao` and `vbo` once (0 = not yet) with GBufferVertex's layout: attribute 0 the
/// position, 1 the normal, 2 the ids (integer). Leaves the VAO bound. Shared by every pass
/// that draws the scene's vertices.
void make_scene_vertex_array(const GlApi& gl, GLuint& vao, GLuint& vbo);

}  // namespace inkwell::gl::detail
