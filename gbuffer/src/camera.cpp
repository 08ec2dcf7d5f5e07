// Camera: validation, look-at, resizing, world -> view normals.
#include "camera_math.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace inkwell::gbuffer {

namespace detail {

double orthonormal_error(const Mat4& m) {
  double worst = 0;
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) {
      double dot = 0;
      for (int c = 0; c < 3; ++c) dot += m[i][c] * m[k][c];
      worst = std::max(worst, std::abs(dot - (i == k ? 1.0 : 0.0)));
    }
  }
  return worst;
}

double rotation_determinant(const Mat4& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

Mat4 rigid_inverse(const Mat4& m) {
  Mat4 inv = identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) inv[i][j] = m[j][i];
  }
  for (int i = 0; i < 3; ++i) inv[i][3] = -(inv[i][0] * m[0][3] + inv[i][1] * m[1][3] + inv[i][2] * m[2][3]);
  return inv;
}

}  // namespace detail

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxSide = 16384;

std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

using Vec3 = std::array<double, 3>;
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

}  // namespace

Mat4 identity() {
  Mat4 m{};
  for (int i = 0; i < 4; ++i) m[i][i] = 1;
  return m;
}

Status validate(const Camera& c) {
  auto bad = [](const std::string& m) { return Status::usage_error("Camera: " + m); };
  const std::string sides = " is outside [1, " + std::to_string(kMaxSide) + "]";
  if (c.width < 1 || c.width > kMaxSide) return bad("width = " + std::to_string(c.width) + sides);
  if (c.height < 1 || c.height > kMaxSide) return bad("height = " + std::to_string(c.height) + sides);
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
  const double err = detail::orthonormal_error(c.view), det = detail::rotation_determinant(c.view);
  // 1e-4: Blender writes its matrices as float32 (about 1e-7); a scaled camera is far off.
  if (err > 1e-4 || det < 0) {
    return bad("view is not a rigid transform (rotation off orthonormal by " + num(err) + ", det " + num(det) + ")");
  }
  return {};
}

Expected<Camera> look_at_camera(const std::array<double, 3>& eye, const std::array<double, 3>& target,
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
  Camera c;
  c.width = width;
  c.height = height;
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

Camera resized(const Camera& c, int width, int height) {
  INKWELL_CHECK(width >= 1 && height >= 1 && c.width >= 1 && c.height >= 1,
                "resized: " + std::to_string(c.width) + "x" + std::to_string(c.height) + " -> " +
                    std::to_string(width) + "x" + std::to_string(height));
  Camera r = c;
  const double sx = double(width) / c.width, sy = double(height) / c.height;
  r.width = width;
  r.height = height;
  r.fx *= sx;
  r.cx *= sx;
  r.fy *= sy;
  r.cy *= sy;
  return r;
}

Status check_camera_fits(const GBuffer& gb, const Camera& camera) {
  if (camera.width == 0 || (camera.width == gb.width && camera.height == gb.height)) return {};
  const std::string where = camera.source.empty() ? std::string("camera") : camera.source;
  return Status::input_error(where + ": camera resolution " + std::to_string(camera.width) + "x" +
                             std::to_string(camera.height) + " differs from the G-buffer's " +
                             std::to_string(gb.width) + "x" + std::to_string(gb.height));
}

Status normals_to_view(GBuffer& gb, const Camera& camera) {
  const std::string where = camera.source.empty() ? std::string("camera") : camera.source;
  PlaneF* normal = gb.has(kNormal) ? &gb.planes[kNormal] : nullptr;
  if (!normal) return Status::input_error(where + ": the G-buffer has no normal plane to convert");
  if (gb.normal_space == NormalSpace::View) {
    return Status::input_error(where + ": normals are already in view space; converting twice would be wrong");
  }
  INKWELL_TRY(check_camera_fits(gb, camera));
  if (normal->channels != 3 || !normal->same_size(gb.width, gb.height)) {
    return Status::usage_error(where + ": normal plane is not " + std::to_string(gb.width) + "x" +
                               std::to_string(gb.height) + "x3");
  }
  const Mat4& r = camera.view;  // only the rotation: normals are directions
  float* n = normal->data.data();
  for (size_t i = 0; i < normal->pixel_count(); ++i, n += 3) {
    const double x = n[0], y = n[1], z = n[2];
    const double vx = r[0][0] * x + r[0][1] * y + r[0][2] * z;
    const double vy = r[1][0] * x + r[1][1] * y + r[1][2] * z;
    const double vz = r[2][0] * x + r[2][1] * y + r[2][2] * z;
    const double len = std::sqrt(vx * vx + vy * vy + vz * vz);
    if (len > 0 && std::isfinite(len)) {
      n[0] = static_cast<float>(vx / len);
      n[1] = static_cast<float>(vy / len);
      n[2] = static_cast<float>(vz / len);
    } else {
      n[0] = n[1] = n[2] = 0.0f;
    }
  }
  gb.normal_space = NormalSpace::View;
  if (camera.fx > 0 && camera.fy > 0) gb.intrinsics = Intrinsics{camera.fx, camera.fy, camera.cx, camera.cy};
  return {};
}

}  // namespace inkwell::gbuffer
