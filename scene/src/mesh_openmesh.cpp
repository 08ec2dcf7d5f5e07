// PLY, OFF and STL through OpenMesh (ASCII and binary: OpenMesh's readers tell them apart).
//
// OpenMesh builds a halfedge mesh, which cannot hold every face a file may list:
//  - a face on a non-manifold edge (a third face on an edge) or on an edge another face
//    already runs in the same direction (inconsistent winding) is added with copies of its
//    vertices (ImporterT flags the copies fixed_nonmanifold). The face survives; we map
//    each copy back to the vertex it copies (same position), so the indices are the
//    file's again and sanitize_mesh's edge census sees the shared edge.
//  - a face with a repeated vertex index (zero area) or an index out of range is dropped.
//    We count the faces the file's header lists (openmesh_guard.cpp, which also keeps
//    headers OpenMesh would hang on away from it) and report the difference
//    (MeshReport::unread_faces and a note): a repeated vertex draws no pixel.
#include "detail.h"

// OpenMesh's VectorT default constructor leaves its elements uninitialized on purpose;
// GCC 12 flags that inside PropertyT::push_back, instantiated in this file (a false
// positive from a third-party header, but -Werror in CI would stop on it).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <array>
#include <cstring>
#include <mutex>
#include <optional>
#include <sstream>
#include <unordered_map>

namespace inkwell::scene::detail {
namespace {

using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<>;

struct PointHash {
  size_t operator()(const OpenMesh::Vec3f& p) const {
    std::uint32_t b[3];
    std::memcpy(b, p.data(), sizeof b);
    return (size_t{b[0]} * 73856093u) ^ (size_t{b[1]} * 19349663u) ^ (size_t{b[2]} * 83492791u);
  }
};

// For each OpenMesh vertex: the index it gets in our mesh. Copies the importer made
// (fixed_nonmanifold) go to the first original with the same position.
std::vector<std::uint32_t> vertex_map(const PolyMesh& m, std::vector<int>& kept) {
  const size_t n = m.n_vertices();
  std::vector<std::uint32_t> map(n);
  std::unordered_map<OpenMesh::Vec3f, std::uint32_t, PointHash> originals;
  bool any_copy = false;
  for (size_t i = 0; i < n; ++i) any_copy = any_copy || m.status(OpenMesh::VertexHandle(int(i))).fixed_nonmanifold();
  for (size_t i = 0; i < n; ++i) {
    const OpenMesh::VertexHandle vh(static_cast<int>(i));
    if (any_copy && m.status(vh).fixed_nonmanifold()) {
      const auto it = originals.find(m.point(vh));
      if (it != originals.end()) {
        map[i] = it->second;
        continue;
      }
    }
    map[i] = static_cast<std::uint32_t>(kept.size());
    kept.push_back(static_cast<int>(i));
    if (any_copy) originals.emplace(m.point(vh), map[i]);
  }
  return map;
}

// OpenMesh reports on its own streams (omerr, omlog, omout: std::cerr and std::clog by default),
// which put lines of its own before our one-line error. They are disabled while it reads (a
// disabled stream drops what it is given), not re-targeted: OpenMesh's disconnect() never frees
// the target connect() allocated. One read at a time: the streams are global.
class QuietOpenMesh {
 public:
  QuietOpenMesh() : m_lock(mutex()) {
    for (OpenMesh::mostream* s : streams()) s->disable();
  }
  ~QuietOpenMesh() {
    for (OpenMesh::mostream* s : streams()) {
      s->flush();  // drops what is buffered while still disabled
      s->enable();
    }
  }
  QuietOpenMesh(const QuietOpenMesh&) = delete;
  QuietOpenMesh& operator=(const QuietOpenMesh&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  static std::array<OpenMesh::mostream*, 3> streams() { return {&omerr(), &omlog(), &omout()}; }
  std::lock_guard<std::mutex> m_lock;
};

}  // namespace

Expected<TriangleMesh> read_with_openmesh(const std::string& path, size_t* unread_faces) {
  const std::string ext = lower_extension(path);
  std::string off_text;
  auto header = listed_faces(path, ext, &off_text);
  if (!header) return header.status();
  const std::optional<size_t> listed = *header;

  PolyMesh m;
  m.request_vertex_status();
  m.request_vertex_normals();
  OpenMesh::IO::Options opt = OpenMesh::IO::Options::VertexNormal;
  bool ok = false;
  {
    const QuietOpenMesh quiet;
    try {
      if (!off_text.empty()) {  // ASCII OFF, its comments cut (see openmesh_guard.cpp)
        std::istringstream in(off_text);
        ok = OpenMesh::IO::read_mesh(m, in, "off", opt);
      } else {
        ok = OpenMesh::IO::read_mesh(m, path, opt);
      }
    } catch (const std::exception& e) {
      return Status::input_error(path + ": OpenMesh failed reading it: " + e.what());
    }
  }
  if (!ok) return Status::input_error(path + ": OpenMesh could not read it as " + ext.substr(1) + " (malformed file?)");

  TriangleMesh out;
  std::vector<int> kept;
  const std::vector<std::uint32_t> map = vertex_map(m, kept);
  out.positions.reserve(kept.size() * 3);
  for (int i : kept) {
    const auto& p = m.point(OpenMesh::VertexHandle(i));
    out.positions.insert(out.positions.end(), {p[0], p[1], p[2]});
  }
  // STL has facet normals only: OpenMesh turns them into vertex normals where the last
  // facet written wins, which is no shading anyone meant. STL draws flat (face normals).
  const bool normals = opt.vertex_has_normal() && ext != ".stl";
  std::vector<OpenMesh::VertexHandle> corners;
  for (const auto fh : m.faces()) {
    // The face's halfedge ends at the file's first corner (PolyConnectivity::add_face):
    // walking next() gives the corners in file order, so the fan starts where the file's does.
    corners.clear();
    auto h = m.halfedge_handle(fh);
    for (size_t k = 0, n = m.valence(fh); k < n; ++k, h = m.next_halfedge_handle(h)) {
      corners.push_back(m.to_vertex_handle(h));
    }
    for (size_t k = 1; k + 1 < corners.size(); ++k) {
      for (const auto vh : {corners[0], corners[k], corners[k + 1]}) {
        const std::uint32_t v = map[static_cast<size_t>(vh.idx())];
        out.indices.push_back(v);
        if (normals) {
          // A copy has no normal of its own: take the original's.
          const auto& nv = m.normal(OpenMesh::VertexHandle(kept[v]));
          out.corner_normals.insert(out.corner_normals.end(), {nv[0], nv[1], nv[2]});
        }
      }
    }
  }
  out.object_id.assign(out.triangle_count(), 1);
  out.material_id.assign(out.triangle_count(), 1);
  out.object_names = {file_stem(path)};
  out.material_names = {"default"};

  *unread_faces = 0;
  if (listed && *listed > 0 && m.n_faces() == 0) {
    return Status::input_error(path + ": no triangles: the file lists " + std::to_string(*listed) +
                               " faces, OpenMesh read none (malformed or an unsupported variant?)");
  }
  if (listed && *listed > m.n_faces()) {
    *unread_faces = *listed - m.n_faces();
    out.notes.push_back(path + ": " + std::to_string(*unread_faces) + " of " + std::to_string(*listed) +
                        " faces not read (OpenMesh drops faces with a repeated or out-of-range vertex index; "
                        "a repeated vertex has zero area and draws nothing)");
  }
  return out;
}

}  // namespace inkwell::scene::detail
