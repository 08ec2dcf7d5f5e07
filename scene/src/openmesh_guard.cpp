// What we check before OpenMesh reads a PLY, OFF or STL file:
//  - the face count the file lists, so load_mesh can tell whether OpenMesh kept them all;
//  - inputs OpenMesh 9's readers do not survive, refused with a message instead (found by
//    truncating and mutating files): its PLY reader loops forever ("Unsupported entry
//    type") on a header cut before end_header or with an unknown type; PLY and OFF readers
//    take a list length as unsigned and loop over it, so a corrupt "-3" runs ~4e9 times;
//    its OFF reader, fed from a stream, loops on a file whose first word is not OFF;
//  - OFF '#' comments are cut out: OpenMesh takes them for data and silently reads nothing.
// Cost: one pass over the file's text (or bytes), about what OpenMesh's own read costs.
#include "detail.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace inkwell::scene::detail {
namespace {

bool is_count(const std::string& s) {
  return !s.empty() && s.size() < 19 && s.find_first_not_of("0123456789") == std::string::npos;
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream ls(line);
  std::vector<std::string> w;
  for (std::string t; ls >> t;) w.push_back(t);
  return w;
}

// The types OpenMesh 9's PLY reader knows (PLYReader.cc); anything else makes it spin.
bool is_ply_type(const std::string& t) {
  static const char* kTypes[] = {"char", "uchar", "short", "ushort", "int", "uint", "float", "double",
                                 "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};
  for (const char* k : kTypes) {
    if (t == k) return true;
  }
  return false;
}

// A count larger than the file's bytes cannot be real (every element takes at least one
// byte); OpenMesh would reserve for it and loop over it.
bool fits(const std::string& count, size_t file_size) { return std::stoull(count) <= file_size; }

size_t ply_type_size(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "double" || t == "float64") return 8;
  return 4;
}

struct PlyProperty {
  bool list = false;
  std::string count_type, type;
};
struct PlyElement {
  std::string name;
  size_t count = 0;
  std::vector<PlyProperty> properties;
};

// What `istream >> value` (OpenMesh's ASCII read) takes whole: a float for float types,
// an optionally signed integer otherwise. nan/inf are refused: >> cannot read them.
bool ply_token_ok(const std::string& tok, const std::string& type) {
  const char* b = tok.data() + (tok[0] == '+' ? 1 : 0);
  const char* e = tok.data() + tok.size();
  if (type == "float" || type == "float32" || type == "double" || type == "float64") {
    double v = 0;
    const auto r = std::from_chars(b, e, v);
    return r.ec == std::errc() && r.ptr == e && std::isfinite(v);
  }
  long long v = 0;
  const auto r = std::from_chars(b, e, v);
  return r.ec == std::errc() && r.ptr == e;
}

// OpenMesh reads a list's length into an unsigned int and then loops over it: a negative
// or oversized length ("-3", from a corrupt file) would run for billions of iterations.
// A malformed number ("1.5-3") is worse: >> splits it, every later value shifts, and some
// other number becomes a length. So the body is walked as OpenMesh reads it: every value
// must be a well-formed number and every list length a count the file still holds.
Status check_ascii_body(const std::string& body, size_t line, const std::vector<PlyElement>& elements,
                        const std::string& path) {
  const char* p = body.data();
  const char* end = p + body.size();
  auto next = [&](std::string& tok) {
    while (p < end && std::isspace(static_cast<unsigned char>(*p))) line += *p++ == '\n';
    const char* start = p;
    while (p < end && !std::isspace(static_cast<unsigned char>(*p))) ++p;
    tok.assign(start, p);
    return !tok.empty();
  };
  std::string tok;
  auto bad_value = [&](const PlyElement& e, size_t i, const std::string& type) {
    return Status::input_error(path + ": line " + std::to_string(line) + ": \"" + tok + "\" in " + e.name + " " +
                               std::to_string(i) + " is not a " + type);
  };
  for (const PlyElement& e : elements) {
    for (size_t i = 0; i < e.count; ++i) {
      for (const PlyProperty& prop : e.properties) {
        if (!next(tok)) return {};  // a short file: OpenMesh reports the early end
        if (!prop.list) {
          if (!ply_token_ok(tok, prop.type)) return bad_value(e, i, prop.type);
          continue;
        }
        if (!is_count(tok) || tok.size() > 6) return bad_value(e, i, "list length (a count)");
        for (size_t k = std::stoul(tok); k > 0; --k) {
          if (!next(tok)) return {};
          if (!ply_token_ok(tok, prop.type)) return bad_value(e, i, prop.type);
        }
      }
    }
  }
  return {};
}

Status check_binary_body(const std::string& body, bool big_endian, const std::vector<PlyElement>& elements,
                         const std::string& path) {
  size_t pos = 0;
  for (const PlyElement& e : elements) {
    for (size_t i = 0; i < e.count; ++i) {
      for (const PlyProperty& prop : e.properties) {
        if (!prop.list) {
          pos += ply_type_size(prop.type);
          continue;
        }
        const size_t cs = ply_type_size(prop.count_type);
        if (pos + cs > body.size()) return {};  // a short file: OpenMesh reports the early end
        unsigned char b[8] = {};
        for (size_t k = 0; k < cs; ++k) b[k] = static_cast<unsigned char>(body[pos + (big_endian ? cs - 1 - k : k)]);
        std::uint64_t n = 0;
        for (size_t k = cs; k-- > 0;) n = (n << 8) | b[k];
        const bool is_signed = prop.count_type == "char" || prop.count_type == "int8" || prop.count_type == "short" ||
                               prop.count_type == "int16" || prop.count_type == "int" || prop.count_type == "int32";
        const bool negative = is_signed && (b[cs - 1] & 0x80);
        pos += cs;
        if (negative || n * ply_type_size(prop.type) > body.size() - pos) {
          return Status::input_error(path + ": " + e.name + " " + std::to_string(i) + ": list length " +
                                     (negative ? "is negative" : std::to_string(n) + " runs past the end of the file"));
        }
        pos += n * ply_type_size(prop.type);
      }
    }
  }
  return {};
}

Expected<std::optional<size_t>> ply_header(const std::string& path, size_t file_size) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  auto bad = [&](size_t n, const std::string& what) {
    return Status::input_error(path + ": PLY header line " + std::to_string(n) + ": " + what);
  };
  if (!std::getline(in, line) || words(line) != std::vector<std::string>{"ply"}) {
    return Status::input_error(path + ": not a PLY file (the first line is not \"ply\")");
  }
  std::string format;
  std::vector<PlyElement> elements;
  size_t faces = 0;
  for (size_t n = 2; std::getline(in, line) && n < 10000; ++n) {
    const std::vector<std::string> w = words(line);
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") {
      if (format.empty()) return bad(n, "end_header before any format line");
      bool vertex = false;
      for (const PlyElement& e : elements) vertex = vertex || e.name == "vertex";
      if (!vertex) return bad(n, "no vertex element");
      std::ostringstream rest;
      rest << in.rdbuf();
      INKWELL_TRY(format == "ascii" ? check_ascii_body(rest.str(), n + 1, elements, path)
                                    : check_binary_body(rest.str(), format == "binary_big_endian", elements, path));
      return std::optional<size_t>(faces);
    }
    if (w[0] == "format") {
      if (w.size() != 3 || (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian")) {
        return bad(n, "unknown format \"" + line + "\"");
      }
      format = w[1];
    } else if (w[0] == "element") {
      if (w.size() != 3 || !is_count(w[2])) return bad(n, "expected \"element <name> <count>\", got \"" + line + "\"");
      if (!fits(w[2], file_size)) return bad(n, "element " + w[1] + " count " + w[2] + " exceeds the file's size");
      elements.push_back({w[1], std::stoull(w[2]), {}});
      if (w[1] == "face") faces = elements.back().count;
    } else if (w[0] == "property") {
      if (elements.empty()) return bad(n, "property before any element");
      const bool list = w.size() == 5 && w[1] == "list" && is_ply_type(w[2]) && is_ply_type(w[3]);
      if (!list && !(w.size() == 3 && is_ply_type(w[1]))) {
        return bad(n, "expected \"property <type> <name>\" or \"property list <type> <type> <name>\" with a known type, got \"" +
                          line + "\"");
      }
      elements.back().properties.push_back(list ? PlyProperty{true, w[2], w[3]} : PlyProperty{false, "", w[1]});
    } else {
      return bad(n, "unexpected \"" + w[0] + "\"");
    }
  }
  return Status::input_error(path + ": PLY header has no end_header (truncated file?)");
}

// "[ST][C][N][4][n]OFF" ["BINARY"] then (n: the dimension) the vertex, face, edge counts.
Expected<std::optional<size_t>> off_header(const std::string& text, const std::string& path, size_t file_size) {
  const std::vector<std::string> w = words(text.substr(0, 4096));
  std::string key = w.empty() ? "" : w[0];
  for (const char* prefix : {"ST", "C", "N", "4", "n"}) {
    if (key.compare(0, std::strlen(prefix), prefix) == 0) key.erase(0, std::strlen(prefix));
  }
  if (key != "OFF") return Status::input_error(path + ": not an OFF file (first word \"" + (w.empty() ? "" : w[0]) + "\")");
  size_t i = 1;
  if (w[0].find('n') != std::string::npos) ++i;  // nOFF: the dimension comes first
  if (w.size() > i && w[i] == "BINARY") return std::optional<size_t>();  // counts are binary
  if (w.size() < i + 3 || !is_count(w[i]) || !is_count(w[i + 1]) || !is_count(w[i + 2])) {
    return Status::input_error(path + ": OFF header needs vertex, face and edge counts after \"" + w[0] + "\"");
  }
  if (!fits(w[i], file_size) || !fits(w[i + 1], file_size)) {
    return Status::input_error(path + ": OFF header counts " + w[i] + " " + w[i + 1] + " exceed the file's size");
  }
  const size_t n_vertices = std::stoull(w[i]), n_faces = std::stoull(w[i + 1]);
  // Face lines, one a line after the vertex lines: the same unsigned-length loop as in PLY
  // (see check_ascii_body), so each length must be a count the line holds.
  std::istringstream in(text);
  std::string line;
  size_t line_no = 0, header_words = 0, seen = 0;
  while (header_words < i + 3 && std::getline(in, line)) header_words += words(line).size(), ++line_no;
  while (seen < n_vertices + n_faces && std::getline(in, line)) {
    ++line_no;
    const std::vector<std::string> f = words(line);
    if (f.empty()) continue;
    if (seen++ < n_vertices) continue;
    if (!is_count(f[0]) || std::stoull(f[0]) + 1 > f.size()) {
      return Status::input_error(path + ": line " + std::to_string(line_no) + ": face length \"" + f[0] +
                                 "\" is not the count of the indices after it");
    }
  }
  return std::optional<size_t>(n_faces);
}

// Binary STL: 80-byte header, uint32 count, 50 bytes a facet; else ASCII: one "endfacet"
// a facet. The size rule is the one OpenMesh's reader uses to tell the two apart.
Expected<std::optional<size_t>> stl_count(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!in || ec) return Status::input_error(path + ": cannot open the file");
  if (size >= 84) {
    char header[84];
    in.read(header, 84);
    std::uint32_t n = 0;
    std::memcpy(&n, header + 80, 4);  // little endian, as the format says (and x86 is)
    if (84 + 50ull * n == size) return std::optional<size_t>(n);
  }
  in.clear();
  in.seekg(0);
  std::string word;
  if (!(in >> word) || word != "solid") {
    return Status::input_error(path + ": not an STL file (neither \"solid ...\" nor 84 + 50 * count bytes)");
  }
  size_t n = 0;
  while (in >> word) n += word == "endfacet";
  return std::optional<size_t>(n);
}

}  // namespace

std::string off_without_comments(const std::string& text) {
  if (text.find('#') == std::string::npos) return text;
  std::string out;
  out.reserve(text.size());
  bool comment = false;
  for (char c : text) {
    if (c == '#') comment = true;
    if (c == '\n') comment = false;
    if (!comment) out.push_back(c);
  }
  return out;
}

Expected<std::optional<size_t>> listed_faces(const std::string& path, const std::string& ext, std::string* off_text) {
  std::error_code ec;
  const size_t size = std::filesystem::file_size(path, ec);
  if (ec) return Status::input_error(path + ": cannot read the file size");
  if (ext == ".ply") return ply_header(path, size);
  if (ext == ".stl") return stl_count(path);
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const std::string first_line = text.substr(0, text.find('\n'));
  const bool binary = first_line.find("BINARY") != std::string::npos;
  *off_text = binary ? std::string() : off_without_comments(text);
  return off_header(binary ? text : *off_text, path, size);
}

}  // namespace inkwell::scene::detail
