// Fuzz target: the scene loader (scene::load_scene): inkwell's scene JSON and Blender's export,
// and the OBJ mesh they name.
//
// Input: the scene JSON, optionally followed by a NUL byte and the text of "mesh.obj" (written
// beside it, so that a scene naming "mesh.obj" loads it; without the NUL, mesh.obj is a
// triangle).
// Properties beyond "no crash, no leak, no exception": a failure carries a message naming the
// scene or the mesh file; a loaded scene's meshes are well formed (3 indices per triangle, each
// below the vertex count; one object and material id per triangle, >= 1; corner normals empty
// or 9 per triangle), its material colours within [0, 1], its lights' energy finite and >= 0.
#include "fuzz_check.h"
#include "fuzz_temp_file.h"

#include <inkwell/scene/scene.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

namespace {

constexpr char kTriangle[] = "o tri\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

void check_mesh(const inkwell::scene::TriangleMesh& m) {
  const size_t t = m.triangle_count(), v = m.vertex_count();
  FUZZ_CHECK(m.indices.size() == 3 * t, "indices not 3 per triangle");
  FUZZ_CHECK(m.positions.size() == 3 * v, "positions not 3 per vertex");
  for (std::uint32_t i : m.indices) FUZZ_CHECK(i < v, "index " + std::to_string(i) + " >= " + std::to_string(v));
  FUZZ_CHECK(m.object_id.size() == t && m.material_id.size() == t, "ids not one per triangle");
  for (size_t k = 0; k < t; ++k) FUZZ_CHECK(m.object_id[k] >= 1 && m.material_id[k] >= 1, "an id below 1");
  FUZZ_CHECK(m.corner_normals.empty() || m.corner_normals.size() == 9 * t, "corner normals not 9 per triangle");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace inkwell;
  const auto* nul = static_cast<const std::uint8_t*>(std::memchr(data, 0, size));
  const size_t json_size = nul ? static_cast<size_t>(nul - data) : size;
  if (nul) {
    fuzz::write_scratch("mesh.obj", nul + 1, size - json_size - 1);
  } else {
    fuzz::write_scratch("mesh.obj", reinterpret_cast<const std::uint8_t*>(kTriangle), sizeof kTriangle - 1);
  }
  const std::string path = fuzz::write_scratch("scene.json", data, json_size);
  auto s = scene::load_scene(path);
  if (!s) {
    FUZZ_CHECK(!s.status().message().empty(), "an error without a message");
    const std::string& m = s.status().message();
    FUZZ_CHECK(m.find(path) != std::string::npos || m.find("mesh.obj") != std::string::npos, m);
    fuzz::note("error", m);
    return 0;
  }
  for (const auto& inst : s->meshes) check_mesh(inst.mesh);
  for (const auto& mat : s->materials)
    for (float c : mat.base_color) FUZZ_CHECK(c >= 0 && c <= 1, "a base colour outside [0, 1]");
  for (const auto& l : s->lights) FUZZ_CHECK(std::isfinite(l.energy) && l.energy >= 0, "a light energy");
  return 0;
}
