// Small Scene helpers shared by every loader.
#include <inkwell/scene/scene.h>

namespace inkwell::scene {

Mat4 identity() {
  Mat4 m{};
  for (int i = 0; i < 4; ++i) m[i][i] = 1;
  return m;
}

size_t Scene::triangle_count() const {
  size_t n = 0;
  for (const MeshInstance& m : meshes) n += m.mesh.triangle_count();
  return n;
}

}  // namespace inkwell::scene
