// camera.json (Blender's exporter, `inkwell render`) -> Camera.
#include "camera_math.h"

#include <inkwell/gbuffer/json_text.h>

#include <nlohmann/json.hpp>

#include <cmath>

namespace inkwell::gbuffer {

namespace {

using Json = nlohmann::json;

// Blender writes its matrices as float32 (about 1e-7 off); a scaled camera is far off.
constexpr double kOrthonormalTolerance = 1e-4;
constexpr long long kMaxResolution = 1 << 30;  // keeps width * height in range before validate()

Status key_error(const std::string& path, const std::string& key, const std::string& what) {
  return Status::input_error(path + ": key \"" + key + "\": " + what);
}

Expected<double> read_number(const std::string& path, const Json& j, const std::string& key) {
  if (!j.is_number()) return key_error(path, key, std::string("expected a number, got ") + j.type_name());
  const double v = j.get<double>();
  if (!std::isfinite(v)) return key_error(path, key, "not a finite number");
  return v;
}

// 4 rows of 4 numbers, or 16 numbers row-major.
Expected<Mat4> read_mat4(const std::string& path, const Json& j, const std::string& key) {
  const Status shape = key_error(path, key, "expected a 4x4 array of numbers (4 rows of 4, or 16 row-major)");
  const bool rows = j.is_array() && j.size() == 4;
  if (!rows && !(j.is_array() && j.size() == 16)) return shape;
  Mat4 m{};
  for (size_t r = 0; r < 4; ++r) {
    if (rows && !(j[r].is_array() && j[r].size() == 4)) return shape;
    for (size_t c = 0; c < 4; ++c) {
      const Json& v = rows ? j[r][c] : j[r * 4 + c];
      if (!v.is_number()) return shape;
      auto x = read_number(path, v, key);
      if (!x) return x.status();
      m[r][c] = *x;
    }
  }
  return m;
}

// view_matrix is what the passes need; camera_to_world (its inverse) is accepted alone.
Status read_view(const std::string& path, const Json& j, Camera& cam) {
  const char* key = j.contains("view_matrix") ? "view_matrix" : j.contains("camera_to_world") ? "camera_to_world" : nullptr;
  if (!key) return key_error(path, "view_matrix", "missing (and no camera_to_world either)");
  Expected<Mat4> m = read_mat4(path, j[key], key);
  if (!m) return m.status();
  const double worst = detail::orthonormal_error(*m);
  if (worst > kOrthonormalTolerance) {
    return key_error(path, key, "rotation part is not orthonormal (max |R*R^T - I| = " + std::to_string(worst) +
                                    ", tolerance 1e-4)");
  }
  if (detail::rotation_determinant(*m) < 0) return key_error(path, key, "rotation part is a reflection (determinant < 0)");
  cam.view = std::string(key) == "view_matrix" ? *m : detail::rigid_inverse(*m);
  return {};
}

Status read_resolution(const std::string& path, const Json& r, Camera& cam) {
  auto side = [&](size_t i) {
    return r[i].is_number_integer() && r[i].get<long long>() > 0 && r[i].get<long long>() <= kMaxResolution;
  };
  if (!r.is_array() || r.size() != 2 || !side(0) || !side(1)) {
    return key_error(path, "resolution", "expected [width, height], positive integers (got " + r.dump() + ")");
  }
  cam.width = r[0].get<int>();
  cam.height = r[1].get<int>();
  return {};
}

Status read_intrinsics(const std::string& path, const Json& k, Camera& cam) {
  if (!k.is_object()) return key_error(path, "intrinsics_px", "expected an object {fx, fy, cx, cy}");
  const std::pair<const char*, double*> fields[] = {{"fx", &cam.fx}, {"fy", &cam.fy}, {"cx", &cam.cx}, {"cy", &cam.cy}};
  for (const auto& [name, out] : fields) {
    const std::string key = std::string("intrinsics_px.") + name;
    if (!k.contains(name)) return key_error(path, key, "missing");
    auto v = read_number(path, k[name], key);
    if (!v) return v.status();
    *out = *v;
  }
  return {};
}

Status load_impl(const std::string& path, CameraUse use, Camera& cam) {
  auto text = read_json_file_text(path);
  if (!text) return text.status();
  INKWELL_TRY(check_json_text(*text, path, ErrorKind::Input));
  Json j;
  try {
    j = Json::parse(*text);
  } catch (const Json::exception& e) {  // checked above; kept for what check_json_text misses
    return Status::input_error(path + ": not valid JSON: " + e.what());
  }
  if (!j.is_object()) return Status::input_error(path + ": expected a JSON object");
  cam.source = path;
  const bool render = use == CameraUse::Render;
  // The intrinsics and the 1/z rules are perspective ones: an orthographic or panoramic camera
  // read as perspective would give wrong borders without a word.
  if (j.contains("camera_type")) {
    const Json& t = j["camera_type"];
    if (!t.is_string() || t.get<std::string>() != "PERSP")
      return key_error(path, "camera_type", t.dump() + ": inkwell reads perspective cameras only (\"PERSP\")");
  }
  // Keys in the order Blender's exporter writes them, so the first bad one is reported.
  if (j.contains("resolution")) {
    INKWELL_TRY(read_resolution(path, j["resolution"], cam));
  } else if (render) {
    return key_error(path, "resolution", "missing");
  }
  if (j.contains("intrinsics_px")) {
    INKWELL_TRY(read_intrinsics(path, j["intrinsics_px"], cam));
  } else if (render) {
    return key_error(path, "intrinsics_px", "missing");
  }
  INKWELL_TRY(read_view(path, j, cam));
  for (const auto& [key, out] : {std::pair<const char*, double*>{"clip_start", &cam.near_clip}, {"clip_end", &cam.far_clip}}) {
    if (j.contains(key)) {
      auto v = read_number(path, j[key], key);
      if (!v) return v.status();
      *out = *v;
    } else if (render) {
      return key_error(path, key, "missing");
    }
  }
  // Every use checks what the file holds with the same rules: a use that needs less (normals)
  // validates the keys present, the absent ones standing in with values that pass.
  Camera checked = cam;
  if (!render) {
    if (!j.contains("resolution")) checked.width = checked.height = 1;
    if (!j.contains("intrinsics_px")) checked.fx = checked.fy = 1, checked.cx = checked.cy = 0;
    if (!j.contains("clip_start")) checked.near_clip = j.contains("clip_end") ? checked.far_clip / 2 : 0.1;
    if (!j.contains("clip_end")) checked.far_clip = checked.near_clip * 2;
  }
  if (Status s = validate(checked); !s) return Status::input_error(path + ": " + s.message());
  return {};
}

}  // namespace

Expected<Camera> load_camera_json(const std::string& path, CameraUse use) {
  Camera cam;
  try {
    INKWELL_TRY(load_impl(path, use, cam));
  } catch (const std::exception& e) {  // nlohmann type errors, bad_alloc
    return Status::input_error(path + ": " + e.what());
  }
  return cam;
}

}  // namespace inkwell::gbuffer
