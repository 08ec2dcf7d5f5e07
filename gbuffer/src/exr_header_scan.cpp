// A walk over an EXR file's header attributes before OpenEXR parses them.
//
// Why: OpenEXR 3.1's Header::readFrom allocates whatever size an attribute declares
// before it reads the value, inside OIIO's open and so before any ReadLimits apply.
// A 26-byte file declaring a 1.5 GiB string attribute costs 5 s and 1.7 GB per open;
// a box2i declaring 284 bytes (OpenEXR reads 16) puts the parser out of step with the
// file. The fuzzer found both (tests/fuzz/regressions/exr_loader/). The walk reads only
// names, types and sizes (fseek over values), so it costs a few syscalls per attribute.
//
// It refuses only what no valid file can contain: a size that is negative, larger than
// the bytes left in the file, or not the fixed size of a fixed-size type. Anything it
// cannot follow (a name without its terminator within the longest legal name, say) is
// left to OpenEXR's own checks: this is a guard in front of the parser, not a second one.
#include "exr_common.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string_view>

namespace inkwell::gbuffer::detail {

namespace {

// Version field flags (OpenEXR file layout, "Version Field").
constexpr std::uint32_t kMultiPart = 0x1000;
// Longest attribute or type name (255 with the long-names flag, 31 without). The walk
// follows up to 255 either way: it leaves the 31-character rule to OpenEXR.
constexpr int kMaxLongName = 255;

/// Bytes of a value of a fixed-size attribute type, 0 for types of any size (string,
/// chlist, preview, opaque user types, ...). From the OpenEXR file layout document.
int fixed_size(std::string_view type) {
  struct Fixed {
    const char* type;
    int bytes;
  };
  static constexpr Fixed kFixed[] = {
      {"box2i", 16},         {"box2f", 16},          {"v2i", 8},        {"v2f", 8},       {"v2d", 16},
      {"v3i", 12},           {"v3f", 12},            {"v3d", 24},       {"int", 4},       {"float", 4},
      {"double", 8},         {"compression", 1},     {"lineOrder", 1},  {"envmap", 1},    {"deepImageState", 1},
      {"rational", 8},       {"timecode", 8},        {"keycode", 28},   {"tiledesc", 9},  {"chromaticities", 32},
      {"m33f", 36},          {"m44f", 64},           {"m33d", 72},      {"m44d", 128},
  };
  for (const Fixed& f : kFixed) {
    if (type == f.type) return f.bytes;
  }
  return 0;
}

enum class Token { kText, kEmpty, kUnfollowable };

/// Reads a NUL-terminated name of at most `max_len` characters. kEmpty: the NUL came first
/// (end of a header). kUnfollowable: end of file or no NUL in time.
Token read_name(std::FILE* f, int max_len, std::string& out) {
  out.clear();
  for (int i = 0; i <= max_len; ++i) {
    const int c = std::fgetc(f);
    if (c == EOF) return Token::kUnfollowable;
    if (c == 0) return out.empty() ? Token::kEmpty : Token::kText;
    out += static_cast<char>(c);
  }
  return Token::kUnfollowable;
}

}  // namespace

Status check_exr_header_sizes(const std::string& path, std::FILE* f, std::uint64_t file_size) {
  if (std::fseek(f, 4, SEEK_SET) != 0) return {};
  unsigned char v[4];
  if (std::fread(v, 1, 4, f) != 4) return Status::input_error(path + ": damaged header: no version field");
  const std::uint32_t version = v[0] | (v[1] << 8) | (v[2] << 16) | (static_cast<std::uint32_t>(v[3]) << 24);
  const bool multipart = (version & kMultiPart) != 0;

  std::string name, type;
  for (;;) {
    int attributes = 0;
    for (;;) {
      const Token t = read_name(f, kMaxLongName, name);
      if (t == Token::kUnfollowable) return {};
      if (t == Token::kEmpty) break;  // end of this header
      if (read_name(f, kMaxLongName, type) != Token::kText) return {};
      unsigned char s[4];
      if (std::fread(s, 1, 4, f) != 4) return {};
      const std::int32_t size =
          static_cast<std::int32_t>(s[0] | (s[1] << 8) | (s[2] << 16) | (static_cast<std::uint32_t>(s[3]) << 24));
      const long here = std::ftell(f);
      if (here < 0) return {};
      const std::uint64_t left = file_size > static_cast<std::uint64_t>(here) ? file_size - here : 0;
      const std::string what = "damaged header: attribute \"" + one_line(name) + "\" (" + one_line(type) + ")";
      if (size < 0) return Status::input_error(path + ": " + what + " declares a negative size " + std::to_string(size));
      if (static_cast<std::uint64_t>(size) > left) {
        return Status::input_error(path + ": " + what + " declares " + std::to_string(size) + " bytes, " +
                                   "only " + std::to_string(left) + " follow in the file");
      }
      const int fixed = fixed_size(type);
      if (fixed != 0 && size != fixed) {
        return Status::input_error(path + ": " + what + " declares " + std::to_string(size) + " bytes; a " +
                                   one_line(type) + " is " + std::to_string(fixed));
      }
      if (std::fseek(f, size, SEEK_CUR) != 0) return {};
      ++attributes;
    }
    // A single-part file has one header. A multi-part file ends its list of headers
    // with an empty header (a lone NUL right after the previous header's NUL).
    if (!multipart || attributes == 0) return {};
  }
}

}  // namespace inkwell::gbuffer::detail
