// Camera -> the camera keys of a camera.json (Blender's names and conventions).
#include "camera_json.h"
#include "camera_math.h"

#include <vector>

namespace inkwell::gbuffer::detail {

namespace {

nlohmann::ordered_json matrix_json(const Mat4& m) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const auto& row : m) rows.push_back(nlohmann::ordered_json(std::vector<double>(row.begin(), row.end())));
  return rows;
}

}  // namespace

nlohmann::ordered_json camera_json(const Camera& c) {
  nlohmann::ordered_json j;
  j["resolution"] = {c.width, c.height};
  j["intrinsics_px"] = {{"fx", c.fx}, {"fy", c.fy}, {"cx", c.cx}, {"cy", c.cy},
                        {"note", "pinhole, pixel centres at (col+0.5, row+0.5), row 0 = top row of the EXR"}};
  j["clip_start"] = c.near_clip;
  j["clip_end"] = c.far_clip;
  // Both directions, as Blender's exporter writes them; the reader prefers view_matrix.
  j["camera_to_world"] = matrix_json(rigid_inverse(c.view));
  j["view_matrix"] = matrix_json(c.view);
  j["matrix_layout"] = "row-major: element [i][j] is row i, column j; transforms column vectors";
  j["camera_space"] = "camera looks down its local -Z, +Y up, +X right; view_matrix = inverse(camera_to_world)";
  return j;
}

}  // namespace inkwell::gbuffer::detail
