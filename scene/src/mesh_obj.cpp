// inkwell's OBJ reader. OpenMesh still reads PLY, OFF and STL (mesh_openmesh.cpp).
//
// Why not OpenMesh's OBJ reader (OpenMesh 9.0, checked on its OBJReader.cc and on files):
//  - `o` lines are skipped, and `usemtl` only becomes a face colour (the .mtl's Kd) or a
//    texture index: which object and which material a face belongs to, what the G-buffer's
//    IndexOB / IndexMA carry, is lost (a name missing from the .mtl is dropped, two
//    materials with the same Kd merge).
//  - per-corner `vn` survive only as halfedge normals, and only on faces the halfedge
//    structure accepts: a face on a non-manifold or inconsistently wound edge is added
//    with copied vertices and loses its normals; a face with a repeated vertex is dropped.
// Blender's scene.obj (split normals, o/usemtl per object) must come through exactly, so
// this reads the v/vt/vn/f/o/usemtl structure itself, in one pass, without halfedges: every
// face is kept and fan-triangulated from its first corner. Texture coordinates (vt) become
// corner_uvs only when every corner has one (the fur pass maps the whole mesh one way). Other
// keywords (s, g, mtllib, l, ...) are ignored: `g` names parts, not the objects Blender passes as `o`.
#include "detail.h"

#include <charconv>
#include <fstream>
#include <map>
#include <sstream>

namespace inkwell::scene::detail {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

const char* skip_space(const char* p, const char* end) {
  while (p < end && is_space(*p)) ++p;
  return p;
}

// One number, then whitespace or the end of the line. from_chars: locale-free, exact
// rounding (the file's vn must come through as the nearest float), accepts nan/inf.
template <class T>
bool parse_number(const char*& p, const char* end, T& out) {
  p = skip_space(p, end);
  if (p < end && *p == '+') ++p;
  const auto r = std::from_chars(p, end, out);
  if (r.ec != std::errc() || (r.ptr < end && !is_space(*r.ptr))) return false;
  p = r.ptr;
  return true;
}

std::string trimmed(const char* p, const char* end) {
  p = skip_space(p, end);
  while (end > p && is_space(end[-1])) --end;
  return std::string(p, end);
}

// Ids by first appearance, starting at 1.
struct IdTable {
  std::map<std::string, int> ids;
  std::vector<std::string> names;
  int get(const std::string& name) {
    auto [it, added] = ids.emplace(name, static_cast<int>(names.size()) + 1);
    if (added) names.push_back(name);
    return it->second;
  }
};

struct Corner {
  std::uint32_t v = 0;
  long vt = -1;  // -1: this corner has no texture coordinate
  long vn = -1;  // -1: this corner has no normal
};

class ObjParser {
 public:
  ObjParser(std::string path, std::string stem) : m_path(std::move(path)), m_stem(std::move(stem)) {}

  Status line(const char* p, const char* end) {
    ++m_line;
    p = skip_space(p, end);
    if (p == end || *p == '#') return {};
    const char* key_end = p;
    while (key_end < end && !is_space(*key_end)) ++key_end;
    const std::string_view key(p, static_cast<size_t>(key_end - p));
    p = key_end;
    if (key == "v") return vec3(p, end, m_positions, "vertex");
    if (key == "vn") return vec3(p, end, m_normals, "normal");
    if (key == "vt") return vec2(p, end, m_uvs);
    if (key == "f") return face(p, end);
    if (key == "o") {
      const std::string name = trimmed(p, end);
      m_object = m_objects.get(name.empty() ? m_stem : name);
    } else if (key == "usemtl") {
      const std::string name = trimmed(p, end);
      m_material = m_materials.get(name.empty() ? "default" : name);
    }
    return {};
  }

  TriangleMesh finish() {
    TriangleMesh m;
    m.positions = std::move(m_positions);
    m.indices = std::move(m_indices);
    m.object_id = std::move(m_object_id);
    m.material_id = std::move(m_material_id);
    m.object_names = std::move(m_objects.names);
    m.material_names = std::move(m_materials.names);
    if (m_any_uv && !m_corner_vt.empty()) {
      if (m_corners_without_vt == 0) {
        m.corner_uvs.resize(m_corner_vt.size() * 2);
        for (size_t c = 0; c < m_corner_vt.size(); ++c)
          for (int k = 0; k < 2; ++k) m.corner_uvs[c * 2 + k] = m_uvs[static_cast<size_t>(m_corner_vt[c]) * 2 + k];
      } else {
        m.notes.push_back(std::to_string(m_corners_without_vt) + " of " + std::to_string(m_corner_vt.size()) +
                          " triangle corners have no vt: texture coordinates not used");
      }
    }
    if (m_any_normal) {
      // Corners without a vn get (0,0,0): sanitize_mesh puts the face normal there.
      m.corner_normals.assign(m_corner_vn.size() * 3, 0.f);
      for (size_t c = 0; c < m_corner_vn.size(); ++c) {
        if (m_corner_vn[c] < 0) continue;
        for (int k = 0; k < 3; ++k) m.corner_normals[c * 3 + k] = m_normals[static_cast<size_t>(m_corner_vn[c]) * 3 + k];
      }
    }
    return m;
  }

 private:
  Status error(const std::string& what) const {
    return Status::input_error(m_path + ": line " + std::to_string(m_line) + ": " + what);
  }

  Status vec3(const char* p, const char* end, std::vector<float>& out, const char* what) {
    float x, y, z;
    const char* start = p;
    if (!parse_number(p, end, x) || !parse_number(p, end, y) || !parse_number(p, end, z)) {
      return error(std::string("bad ") + what + " (expected 3 numbers): \"" + trimmed(start, end) + "\"");
    }
    out.insert(out.end(), {x, y, z});  // a 4th number (w, or colours) is ignored
    return {};
  }

  // u, v (a third number, w, is ignored): the OBJ vt.
  Status vec2(const char* p, const char* end, std::vector<float>& out) {
    float u, v;
    const char* start = p;
    if (!parse_number(p, end, u) || !parse_number(p, end, v)) {
      return error("bad texture coordinate (expected 2 numbers): \"" + trimmed(start, end) + "\"");
    }
    out.insert(out.end(), {u, v});
    return {};
  }

  // OBJ index: 1-based, negative = relative to the end of what is defined so far.
  Status resolve(long raw, size_t count, const char* what, long& out) const {
    const long n = static_cast<long>(count);
    const std::string index = std::string("face ") + what + " index " + std::to_string(raw);
    const std::string plural = std::string(what) == "vertex" ? "vertices"
                               : std::string(what) == "normal" ? "normals"
                                                               : "texture coordinates";
    const std::string defined = std::to_string(n) + " " + (n == 1 ? what : plural);
    if (raw == 0) return error(index + " (OBJ indices start at 1)");
    if (raw > n) return error(index + " > " + defined);
    if (raw < -n) return error(index + ": only " + defined + " before this line");
    out = raw < 0 ? n + raw : raw - 1;
    return {};
  }

  Status face(const char* p, const char* end) {
    m_corners.clear();
    const size_t n_vertices = m_positions.size() / 3, n_normals = m_normals.size() / 3, n_uvs = m_uvs.size() / 2;
    for (p = skip_space(p, end); p < end; p = skip_space(p, end)) {
      const char* tok_end = p;
      while (tok_end < end && !is_space(*tok_end)) ++tok_end;
      // v, v/vt, v//vn or v/vt/vn.
      long fields[3] = {0, 0, 0};
      bool present[3] = {false, false, false};
      const char* q = p;
      for (int f = 0; f < 3 && q <= tok_end; ++f) {
        const char* field_end = q;
        while (field_end < tok_end && *field_end != '/') ++field_end;
        if (field_end > q) {
          const auto r = std::from_chars(q, field_end, fields[f]);
          if (r.ec != std::errc() || r.ptr != field_end) {
            return error("bad face corner \"" + std::string(p, tok_end) + "\"");
          }
          present[f] = true;
        }
        q = field_end + 1;
      }
      if (!present[0]) return error("face corner without a vertex index: \"" + std::string(p, tok_end) + "\"");
      Corner c;
      long v = 0;
      INKWELL_TRY(resolve(fields[0], n_vertices, "vertex", v));
      c.v = static_cast<std::uint32_t>(v);
      // A vt index past the file's vt lines leaves the corner without one (the mesh is drawn
      // all the same, as when vt was not read): noted, never an error.
      if (present[1] && !resolve(fields[1], n_uvs, "texture coordinate", c.vt).ok()) c.vt = -1;
      if (present[2]) INKWELL_TRY(resolve(fields[2], n_normals, "normal", c.vn));
      m_corners.push_back(c);
      p = tok_end;
    }
    if (m_corners.size() < 3) {
      return error("face with " + std::to_string(m_corners.size()) + " corners (needs at least 3)");
    }
    if (m_object == 0) m_object = m_objects.get(m_stem);
    if (m_material == 0) m_material = m_materials.get("default");
    for (size_t k = 1; k + 1 < m_corners.size(); ++k) {
      for (const Corner& c : {m_corners[0], m_corners[k], m_corners[k + 1]}) {
        m_indices.push_back(c.v);
        m_corner_vn.push_back(c.vn);
        m_any_normal = m_any_normal || c.vn >= 0;
        m_corner_vt.push_back(c.vt);
        m_any_uv = m_any_uv || c.vt >= 0;
        m_corners_without_vt += c.vt < 0 ? 1 : 0;
      }
      m_object_id.push_back(m_object);
      m_material_id.push_back(m_material);
    }
    return {};
  }

  std::string m_path, m_stem;
  size_t m_line = 0;
  std::vector<float> m_positions, m_normals, m_uvs;
  std::vector<std::uint32_t> m_indices;
  std::vector<long> m_corner_vn, m_corner_vt;
  size_t m_corners_without_vt = 0;
  bool m_any_uv = false;
  std::vector<std::int32_t> m_object_id, m_material_id;
  std::vector<Corner> m_corners;
  IdTable m_objects, m_materials;
  int m_object = 0, m_material = 0;  // 0: no `o` / `usemtl` seen yet
  bool m_any_normal = false;
};

}  // namespace

Expected<TriangleMesh> read_obj(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::input_error(path + ": cannot open the file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  ObjParser parser(path, file_stem(path));
  const char* p = text.data();
  const char* end = p + text.size();
  while (p < end) {
    const char* eol = p;
    while (eol < end && *eol != '\n') ++eol;
    INKWELL_TRY(parser.line(p, eol));
    p = eol + 1;
  }
  return parser.finish();
}

}  // namespace inkwell::scene::detail
