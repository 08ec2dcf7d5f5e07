// RenderCamera: validation, look-at, Blender's camera.json, resizing.
#include "json_util.h"

#include <cmath>
#include <sstream>

namespace inkwell::scene {
namespace {

using detail::Where;

std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

constexpr double kPi = 3.14159265358979323846;
using Vec3 = std::array<double, 3>;
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// Largest deviation of the view's rotation from orthonormal (R R^T - I), and its det.
double rigidity_error(const Mat4& v, double* det) {
  double worst = 0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double s = 0;
      for (int k = 0; k < 3; ++k) s += v[i][k] * v[j][k];
      worst = std::max(worst, std::abs(s - (i == j ? 1 : 0)));
    }
  }
  const Vec3 r0{v[0][0], v[0][1], v[0][2]}, r1{v[1][0], v[1][1], v[1][2]}, r2{v[2][0], v[2][1], v[2][2]};
  *det = dot(cross(r0, r1), r2);
  return worst;
}

// Rigid inverse: [R t]^-1 = [R^T  -R^T t].
Mat4 rigid_inverse(const Mat4& m) {
  Mat4 inv = identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) inv[i][j] = m[j][i];
  }
  for (int i = 0; i < 3; ++i) inv[i][3] = -(inv[i][0] * m[0][3] + inv[i][1] * m[1][3] + inv[i][2] * m[2][3]);
  return inv;
}

}  // namespace

Status validate(const RenderCamera& c) {
  auto bad = [](const std::string& m) { return Status::usage_error("RenderCamera: " + m); };
  if (c.width < 1 || c.width > 16384) return bad("width = " + std::to_string(c.width) + " is outside [1, 16384]");
  if (c.height < 1 || c.height > 16384) return bad("height = " + std::to_string(c.height) + " is outside [1, 16384]");
  if (!(c.fx > 0) || !std::isfinite(c.fx)) return bad("fx = " + num(c.fx) + " px must be finite and > 0");
  if (!(c.fy > 0) || !std::isfinite(c.fy)) return bad("fy = " + num(c.fy) + " px must be finite and > 0");
  if (!std::isfinite(c.cx)) return bad("cx = " + num(c.cx) + " px must be finite");
  if (!std::isfinite(c.cy)) return bad("cy = " + num(c.cy) + " px must be finite");
  if (!(c.near_clip > 0) || !std::isfinite(c.near_clip)) return bad("near_clip = " + num(c.near_clip) + " must be > 0");
  if (!(c.far_clip > c.near_clip) || !std::isfinite(c.far_clip)) {
    return bad("far_clip = " + num(c.far_clip) + " must be finite and > near_clip = " + num(c.near_clip));
  }
  for (const auto& row : c.view) {
    for (double v : row) {
      if (!std::isfinite(v)) return bad("view has a non-finite element");
    }
  }
  if (c.view[3][0] != 0 || c.view[3][1] != 0 || c.view[3][2] != 0 || c.view[3][3] != 1) {
    return bad("view's last row is (" + num(c.view[3][0]) + ", " + num(c.view[3][1]) + ", " + num(c.view[3][2]) +
               ", " + num(c.view[3][3]) + "), expected (0, 0, 0, 1)");
  }
  double det = 0;
  const double err = rigidity_error(c.view, &det);
  // 1e-4: Blender writes its matrices as float32 (about 1e-7); a scaled camera is far off.
  if (err > 1e-4 || det < 0) {
    return bad("view is not a rigid transform (rotation off orthonormal by " + num(err) + ", det " + num(det) + ")");
  }
  return {};
}

Expected<RenderCamera> look_at_camera(const std::array<double, 3>& eye, const std::array<double, 3>& target,
                                      const std::array<double, 3>& up, double fov_y_deg, int width, int height,
                                      double near_clip, double far_clip) {
  if (!(fov_y_deg > 0 && fov_y_deg < 180)) {
    return Status::usage_error("look_at_camera: fov_y_deg = " + num(fov_y_deg) + " is outside (0, 180)");
  }
  Vec3 f = sub(target, eye);
  const double fl = std::sqrt(dot(f, f));
  if (!(fl > 0) || !std::isfinite(fl)) return Status::usage_error("look_at_camera: eye and target coincide (or are not finite)");
  for (double& x : f) x /= fl;
  Vec3 r = cross(f, up);
  const double rl = std::sqrt(dot(r, r));
  if (!(rl > 1e-9 * std::sqrt(dot(up, up))) || !std::isfinite(rl)) {
    return Status::usage_error("look_at_camera: up is zero or parallel to the viewing direction");
  }
  for (double& x : r) x /= rl;
  const Vec3 u = cross(r, f);
  // Camera axes as rows: +X right, +Y up, +Z backwards (the camera looks down -Z).
  RenderCamera c;
  c.width = width;
  c.height = height;
  c.view = identity();
  const Vec3 axes[3] = {r, u, {-f[0], -f[1], -f[2]}};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) c.view[i][j] = axes[i][j];
    c.view[i][3] = -dot(axes[i], eye);
  }
  c.fy = height / 2.0 / std::tan(fov_y_deg * kPi / 360.0);
  c.fx = c.fy;
  c.cx = width / 2.0;
  c.cy = height / 2.0;
  c.near_clip = near_clip;
  c.far_clip = far_clip;
  c.source = "look-at";
  INKWELL_TRY(validate(c));
  return c;
}

Expected<RenderCamera> load_render_camera(const std::string& camera_json) {
  auto parsed = detail::read_json(camera_json);
  if (!parsed) return parsed.status();
  const detail::json& j = *parsed;
  const Where w{camera_json, "", false};
  if (!j.is_object()) return w.error("expected a JSON object");
  RenderCamera c;
  auto res = detail::get_numbers(detail::member(j, "resolution"), w.key("resolution"), 2);
  if (!res) return res.status();
  c.width = static_cast<int>((*res)[0]);
  c.height = static_cast<int>((*res)[1]);
  const detail::json* in = detail::member(j, "intrinsics_px");
  if (!in) return w.key("intrinsics_px").error("missing");
  double* fields[4] = {&c.fx, &c.fy, &c.cx, &c.cy};
  const char* names[4] = {"fx", "fy", "cx", "cy"};
  for (int k = 0; k < 4; ++k) {
    auto v = detail::get_number(detail::member(*in, names[k]), w.key("intrinsics_px").key(names[k]));
    if (!v) return v.status();
    *fields[k] = *v;
  }
  // view_matrix is what the pass needs; camera_to_world (its inverse) is accepted alone.
  if (const detail::json* v = detail::member(j, "view_matrix")) {
    auto m = detail::get_mat4(v, w.key("view_matrix"));
    if (!m) return m.status();
    c.view = *m;
  } else if (const detail::json* cw = detail::member(j, "camera_to_world")) {
    auto m = detail::get_mat4(cw, w.key("camera_to_world"));
    if (!m) return m.status();
    c.view = rigid_inverse(*m);
  } else {
    return w.key("view_matrix").error("missing (and no camera_to_world)");
  }
  auto near_clip = detail::get_number(detail::member(j, "clip_start"), w.key("clip_start"));
  if (!near_clip) return near_clip.status();
  auto far_clip = detail::get_number(detail::member(j, "clip_end"), w.key("clip_end"));
  if (!far_clip) return far_clip.status();
  c.near_clip = *near_clip;
  c.far_clip = *far_clip;
  c.source = camera_json;
  if (Status s = validate(c); !s) return Status::input_error(camera_json + ": " + s.message());
  return c;
}

RenderCamera resized(const RenderCamera& c, int width, int height) {
  INKWELL_CHECK(width >= 1 && height >= 1 && c.width >= 1 && c.height >= 1,
                "resized: " + std::to_string(c.width) + "x" + std::to_string(c.height) + " -> " +
                    std::to_string(width) + "x" + std::to_string(height));
  RenderCamera r = c;
  const double sx = double(width) / c.width, sy = double(height) / c.height;
  r.width = width;
  r.height = height;
  r.fx *= sx;
  r.cx *= sx;
  r.fy *= sy;
  r.cy *= sy;
  return r;
}

}  // namespace inkwell::scene
