// The CPU side of the G-buffer pass: camera checks, the projection, and the scene flattened
// into view-space corners. Why on the CPU: the model-view product runs in double (a float
// mat4 on the GPU loses ~1e-7 relative per product, and the `far` scene sits 6e4 units out),
// and the same loop is the one place where non-finite or absurd corners are dropped before
// the rasteriser could turn them into NaN.
#include "gbuffer_pass_internal.h"
#include "mesh_pass.h"

#include <cmath>
#include <cstddef>
#include <string>

namespace inkwell::gl::detail {

namespace {

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<std::array<double, 3>, 3>;

bool finite(const Mat4& m) {
  for (const auto& row : m)
    for (double v : row)
      if (!std::isfinite(v)) return false;
  return true;
}

// Affine: the bottom row is (0, 0, 0, 1) (a projective model matrix has no planar depth).
bool affine(const Mat4& m) { return m[3][0] == 0 && m[3][1] == 0 && m[3][2] == 0 && m[3][3] == 1; }

Vec3 transform_point(const Mat4& m, const float* p) {
  Vec3 r{};
  for (int i = 0; i < 3; ++i) r[i] = m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3];
  return r;
}

Mat3 upper3(const Mat4& m) {
  Mat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = m[i][j];
  return r;
}

// Cofactor matrix = det(A) * A^-T: transforms normals like the inverse transpose, without a
// division (a singular scale gives zero normals instead of Inf). A mirror's sign flip does not
// matter: the shader turns every normal toward the viewer.
Mat3 cofactor(const Mat3& a) {
  Mat3 c{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      c[i][j] = a[i1][j1] * a[i2][j2] - a[i1][j2] * a[i2][j1];
    }
  }
  return c;
}

Vec3 apply(const Mat3& m, const float* n) {
  Vec3 r{};
  for (int i = 0; i < 3; ++i) r[i] = m[i][0] * n[0] + m[i][1] * n[1] + m[i][2] * n[2];
  return r;
}

// Unit vector, or zero when the length is zero or not finite; false in the second case.
bool normalize(Vec3& v) {
  const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (len > 0 && std::isfinite(len)) {
    for (double& c : v) c /= len;
    return true;
  }
  v = {0, 0, 0};
  return false;
}

bool usable(const Vec3& p, size_t& non_finite, size_t& far_out) {
  for (double c : p) {
    if (!std::isfinite(c)) return ++non_finite, false;
  }
  for (double c : p) {
    if (std::abs(c) > kMaxViewCoordinate) return ++far_out, false;
  }
  return true;
}

// Per-triangle ids of `mesh`: its own, or 1 when it has none (noted).
Status check_ids(const std::string& where, const std::vector<std::int32_t>& ids, const char* what, size_t triangles,
                 bool need, std::vector<std::string>& notes) {
  if (ids.empty()) {
    if (need && triangles > 0) notes.push_back(where + ": no " + what + " per triangle; drawn as 1");
    return {};
  }
  if (ids.size() != triangles) {
    return Status::input_error(where + ": " + what + " holds " + std::to_string(ids.size()) + " values for " +
                               std::to_string(triangles) + " triangles");
  }
  if (!need) return {};
  for (size_t t = 0; t < ids.size(); ++t) {
    if (ids[t] < 1) {
      return Status::input_error(where + ": triangle " + std::to_string(t) + " has " + what + " " +
                                 std::to_string(ids[t]) + "; ids must be >= 1 (0 is background; see "
                                 "scene::sanitize_mesh)");
    }
  }
  return {};
}

Status flatten(const scene::MeshInstance& inst, size_t index, const gbuffer::Camera& cam,
               gbuffer::NormalSpace space, bool ids, SceneVertices& out) {
  const scene::TriangleMesh& mesh = inst.mesh;
  const std::string where = "mesh " + std::to_string(index) + (inst.name.empty() ? "" : " \"" + inst.name + "\"");
  if (!finite(inst.model) || !affine(inst.model)) {
    return Status::input_error(where + ": model matrix must be finite and affine (bottom row 0 0 0 1)");
  }
  if (mesh.positions.size() % 3 != 0 || mesh.indices.size() % 3 != 0) {
    return Status::input_error(where + ": " + std::to_string(mesh.positions.size()) + " position values and " +
                               std::to_string(mesh.indices.size()) + " indices; both must be multiples of 3");
  }
  const size_t triangles = mesh.triangle_count(), vertex_count = mesh.vertex_count();
  const bool smooth = !mesh.corner_normals.empty();
  if (smooth && mesh.corner_normals.size() != triangles * 9) {
    return Status::input_error(where + ": corner_normals holds " + std::to_string(mesh.corner_normals.size()) +
                               " values; expected 9 per triangle (" + std::to_string(triangles * 9) + ") or none");
  }
  INKWELL_TRY(check_ids(where, mesh.object_id, "object_id", triangles, ids, out.notes));
  INKWELL_TRY(check_ids(where, mesh.material_id, "material_id", triangles, ids, out.notes));
  out.input_triangles += triangles;

  const Mat4 model_view = multiply(cam.view, inst.model);
  const bool world = space == gbuffer::NormalSpace::World;
  const Mat4& to_out = world ? inst.model : model_view;  // positions in the output normal space
  const Mat3 normal_matrix = cofactor(upper3(to_out));
  std::vector<Vec3> view(vertex_count), out_space(smooth ? 0 : vertex_count);
  for (size_t v = 0; v < vertex_count; ++v) {
    view[v] = transform_point(model_view, &mesh.positions[v * 3]);
    if (!smooth) out_space[v] = world ? transform_point(inst.model, &mesh.positions[v * 3]) : view[v];
  }

  for (size_t t = 0; t < triangles; ++t) {
    const std::uint32_t* tri = &mesh.indices[t * 3];
    if (tri[0] >= vertex_count || tri[1] >= vertex_count || tri[2] >= vertex_count) {
      ++out.dropped_bad_index;
      continue;
    }
    bool ok = true;
    for (int k = 0; k < 3 && ok; ++k) ok = usable(view[tri[k]], out.dropped_non_finite, out.dropped_far_out);
    if (!ok) continue;
    Vec3 face{};
    if (!smooth) {  // flat: every corner carries the face normal (zero for a degenerate triangle)
      const Vec3 &a = out_space[tri[0]], &b = out_space[tri[1]], &c = out_space[tri[2]];
      const Vec3 e1{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, e2{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      face = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
      normalize(face);
    }
    const std::uint32_t object = mesh.object_id.empty() ? 1u : static_cast<std::uint32_t>(mesh.object_id[t]);
    const std::uint32_t material = mesh.material_id.empty() ? 1u : static_cast<std::uint32_t>(mesh.material_id[t]);
    for (int k = 0; k < 3; ++k) {
      Vec3 n = face;
      if (smooth) {
        n = apply(normal_matrix, &mesh.corner_normals[t * 9 + k * 3]);
        if (!normalize(n)) ++out.zero_normals;
      }
      const Vec3& p = view[tri[k]];
      GBufferVertex gv{};
      for (int c = 0; c < 3; ++c) {
        gv.position[c] = static_cast<float>(p[c]);
        gv.normal[c] = static_cast<float>(n[c]);
      }
      gv.ids[0] = object;
      gv.ids[1] = material;
      out.vertices.push_back(gv);
    }
  }
  return {};
}

}  // namespace

Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) r[i][j] += a[i][k] * b[k][j];
  return r;
}

Mat4 projection(const gbuffer::Camera& c) {
  const double w = c.width, h = c.height, n = c.near_clip, f = c.far_clip;
  Mat4 p{};
  // x_pix = cx + fx x / d and y_pix = cy - fy y / d (d = -z, row 0 on top), mapped to NDC so
  // that GL's window y equals y_pix: GL row r holds image row r.
  p[0][0] = 2 * c.fx / w;
  p[0][2] = 1 - 2 * c.cx / w;
  p[1][1] = -2 * c.fy / h;
  p[1][2] = 1 - 2 * c.cy / h;
  p[2][2] = -(f + n) / (f - n);  // clipping only: visibility uses near / z (gbuffer.frag)
  p[2][3] = -2 * f * n / (f - n);
  p[3][2] = -1;
  return p;
}

Status build_scene_vertices(const scene::Scene& s, const gbuffer::Camera& c, gbuffer::NormalSpace space,
                            bool ids, SceneVertices& out) {
  out = SceneVertices{};
  // One reservation for the whole scene: an exact reserve per instance reallocates and copies
  // the array every time, quadratic in the instances.
  INKWELL_TRY(scene::check_scene_size(s, "scene"));
  out.vertices.reserve(s.triangle_count() * 3);
  for (size_t i = 0; i < s.meshes.size(); ++i) INKWELL_TRY(flatten(s.meshes[i], i, c, space, ids, out));
  return {};
}

void make_scene_vertex_array(const GlApi& gl, GLuint& vao, GLuint& vbo) {
  make_vertex_array(gl, vao, vbo, sizeof(GBufferVertex),
                    {{3, GL_FLOAT, offsetof(GBufferVertex, position)},
                     {3, GL_FLOAT, offsetof(GBufferVertex, normal)},
                     {2, GL_UNSIGNED_INT, offsetof(GBufferVertex, ids)}});
}

}  // namespace inkwell::gl::detail
