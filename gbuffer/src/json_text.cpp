#include <inkwell/gbuffer/json_text.h>

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <vector>

namespace inkwell::gbuffer {

namespace {

using json = nlohmann::json;

// SAX events of one parse: the keys seen in each open object, and the first key given twice.
class DuplicateKeys final : public json::json_sax_t {
 public:
  std::string duplicate, path, error;

  bool key(std::string& k) override {
    if (!m_objects.back().insert(k).second && duplicate.empty()) {
      duplicate = k;
      path = where();
    }
    m_last_key.back() = k;
    return true;
  }
  bool start_object(std::size_t) override {
    m_objects.emplace_back();
    m_last_key.emplace_back();
    return true;
  }
  bool end_object() override {
    m_objects.pop_back();
    m_last_key.pop_back();
    return true;
  }
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(json::number_integer_t) override { return true; }
  bool number_unsigned(json::number_unsigned_t) override { return true; }
  bool number_float(json::number_float_t, const std::string&) override { return true; }
  bool string(std::string&) override { return true; }
  bool binary(json::binary_t&) override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t, const std::string&, const json::exception& e) override {
    error = e.what();
    return false;
  }

 private:
  // "nodes.ink" for the object the duplicate is in ("" at the top).
  std::string where() const {
    std::string p;
    for (size_t i = 0; i + 1 < m_last_key.size(); ++i) p += (p.empty() ? "" : ".") + m_last_key[i];
    return p;
  }
  std::vector<std::set<std::string>> m_objects;
  std::vector<std::string> m_last_key;
};

}  // namespace

Expected<std::string> read_json_file_text(const std::string& path, std::uintmax_t max_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return Status::input_error(path + ": is a folder, not a JSON file");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return Status::input_error(path + (std::filesystem::exists(path, ec) ? ": cannot open the file: " +
                                                                              std::string(std::strerror(errno))
                                                                        : ": file not found"));
  }
  std::string text;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<size_t>(in.gcount()));
    if (text.size() > max_bytes) {
      return Status::input_error(path + ": larger than " + std::to_string(max_bytes >> 20) +
                                 " MiB, the most a JSON file may hold");
    }
  }
  if (in.bad()) return Status::input_error(path + ": read failed: " + std::strerror(errno));
  return text;
}

Status check_json_text(const std::string& text, const std::string& name, ErrorKind kind) {
  DuplicateKeys sax;
  json::sax_parse(text, &sax);
  const auto fail = [&](const std::string& what) {
    const std::string m = name + ": " + what;
    return kind == ErrorKind::Usage ? Status::usage_error(m) : Status::input_error(m);
  };
  if (!sax.error.empty()) return fail("not valid JSON: " + sax.error);
  if (!sax.duplicate.empty()) {
    return fail("key \"" + sax.duplicate + "\" is given twice in " +
                (sax.path.empty() ? std::string("the top object") : "\"" + sax.path + "\"") +
                " (the last would win silently)");
  }
  return {};
}

}  // namespace inkwell::gbuffer
