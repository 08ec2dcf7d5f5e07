// camera.json (Blender sidecar) -> Camera, and world -> view normals.
#include <inkwell/gbuffer/camera.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

namespace inkwell::gbuffer {

namespace {

using Json = nlohmann::json;
using Mat3 = std::array<std::array<double, 3>, 3>;

constexpr double kOrthonormalTolerance = 1e-4;

Status key_error(const std::string& path, const std::string& key, const std::string& what) {
  return Status::input_error(path + ": key \"" + key + "\": " + what);
}

// Upper-left 3x3 of a 4x4 row-major matrix given as an array of 4 rows.
Expected<Mat3> read_rotation(const std::string& path, const Json& j, const std::string& key) {
  if (!j.is_array() || j.size() != 4) return key_error(path, key, "expected a 4x4 array of numbers");
  Mat3 m{};
  for (size_t r = 0; r < 4; ++r) {
    if (!j[r].is_array() || j[r].size() != 4) return key_error(path, key, "expected a 4x4 array of numbers");
    for (size_t c = 0; c < 4; ++c) {
      if (!j[r][c].is_number()) return key_error(path, key, "expected a 4x4 array of numbers");
      const double v = j[r][c].get<double>();
      if (!std::isfinite(v)) return key_error(path, key, "holds a non-finite value");
      if (r < 3 && c < 3) m[r][c] = v;
    }
  }
  return m;
}

// R * R^T == I within tolerance, and det(R) == +1 (a mirror would flip normals).
Status check_rotation(const std::string& path, const std::string& key, const Mat3& m) {
  double worst = 0;
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) {
      double dot = 0;
      for (int c = 0; c < 3; ++c) dot += m[i][c] * m[k][c];
      worst = std::max(worst, std::abs(dot - (i == k ? 1.0 : 0.0)));
    }
  }
  if (worst > kOrthonormalTolerance) {
    return key_error(path, key, "rotation part is not orthonormal (max |R*R^T - I| = " + std::to_string(worst) +
                                    ", tolerance 1e-4)");
  }
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  if (det < 0) return key_error(path, key, "rotation part is a reflection (determinant < 0)");
  return {};
}

Status read_number(const std::string& path, const Json& obj, const std::string& parent, const char* key,
                   double& out) {
  if (!obj.contains(key)) return key_error(path, parent + "." + key, "missing");
  if (!obj[key].is_number()) return key_error(path, parent + "." + key, "expected a number");
  out = obj[key].get<double>();
  return {};
}

Status load_impl(const std::string& path, Camera& cam) {
  std::ifstream in(path);
  if (!in) return Status::input_error(path + ": cannot open camera file");
  Json j = Json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return Status::input_error(path + ": not valid JSON");
  if (!j.is_object()) return Status::input_error(path + ": expected a JSON object");
  cam.source = path;

  // Prefer view_matrix (world -> camera); else invert camera_to_world's rotation (transpose).
  if (j.contains("view_matrix")) {
    Expected<Mat3> m = read_rotation(path, j["view_matrix"], "view_matrix");
    if (!m) return m.status();
    INKWELL_TRY(check_rotation(path, "view_matrix", *m));
    cam.view_rotation = *m;
  } else if (j.contains("camera_to_world")) {
    Expected<Mat3> m = read_rotation(path, j["camera_to_world"], "camera_to_world");
    if (!m) return m.status();
    INKWELL_TRY(check_rotation(path, "camera_to_world", *m));
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) cam.view_rotation[r][c] = (*m)[c][r];
    }
  } else {
    return key_error(path, "view_matrix", "missing (and no camera_to_world either)");
  }

  if (j.contains("resolution")) {
    const Json& r = j["resolution"];
    if (!r.is_array() || r.size() != 2 || !r[0].is_number_integer() || !r[1].is_number_integer() ||
        r[0].get<long long>() <= 0 || r[1].get<long long>() <= 0 || r[0].get<long long>() > (1 << 30) ||
        r[1].get<long long>() > (1 << 30)) {
      return key_error(path, "resolution", "expected [width, height], positive integers");
    }
    cam.width = r[0].get<int>();
    cam.height = r[1].get<int>();
  }
  if (j.contains("intrinsics_px")) {
    const Json& k = j["intrinsics_px"];
    if (!k.is_object()) return key_error(path, "intrinsics_px", "expected an object {fx, fy, cx, cy}");
    INKWELL_TRY(read_number(path, k, "intrinsics_px", "fx", cam.fx));
    INKWELL_TRY(read_number(path, k, "intrinsics_px", "fy", cam.fy));
    INKWELL_TRY(read_number(path, k, "intrinsics_px", "cx", cam.cx));
    INKWELL_TRY(read_number(path, k, "intrinsics_px", "cy", cam.cy));
  }
  return {};
}

}  // namespace

Expected<Camera> load_camera_json(const std::string& path) {
  Camera cam;
  try {
    INKWELL_TRY(load_impl(path, cam));
  } catch (const std::exception& e) {  // nlohmann type errors, bad_alloc
    return Status::input_error(path + ": " + e.what());
  }
  return cam;
}

Status normals_to_view(GBuffer& gb, const Camera& camera) {
  const std::string where = camera.source.empty() ? std::string("camera") : camera.source;
  PlaneF* normal = gb.has(kNormal) ? &gb.planes[kNormal] : nullptr;
  if (!normal) return Status::input_error(where + ": the G-buffer has no normal plane to convert");
  if (gb.normal_space == NormalSpace::View) {
    return Status::input_error(where + ": normals are already in view space; converting twice would be wrong");
  }
  if (camera.width > 0 && (camera.width != gb.width || camera.height != gb.height)) {
    return Status::input_error(where + ": camera resolution " + std::to_string(camera.width) + "x" +
                               std::to_string(camera.height) + " differs from the G-buffer's " +
                               std::to_string(gb.width) + "x" + std::to_string(gb.height));
  }
  if (normal->channels != 3 || !normal->same_size(gb.width, gb.height)) {
    return Status::usage_error(where + ": normal plane is not " + std::to_string(gb.width) + "x" +
                               std::to_string(gb.height) + "x3");
  }
  const Mat3& r = camera.view_rotation;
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
