#include "output_path.h"

#include <filesystem>
#include <variant>
#include <unistd.h>

namespace inkwell::compositor::detail {

namespace fs = std::filesystem;

Status check_output_folder(const std::string& path) {
  const fs::path out(path);
  const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return Status::input_error(path + ": folder " + dir.string() + " does not exist");
  if (::access(dir.c_str(), W_OK) != 0) return Status::input_error(path + ": folder " + dir.string() + " is not writable");
  if (fs::is_directory(out, ec)) return Status::input_error(path + ": is a folder");
  return {};
}

bool same_file(const std::string& output, const std::string& input) {
  std::error_code ec, ec_in;
  const fs::path a = fs::weakly_canonical(output, ec), b = fs::weakly_canonical(input, ec_in);
  if (!ec && !ec_in && a == b) return true;
  return fs::exists(output, ec) && fs::exists(input, ec) && fs::equivalent(output, input, ec);
}

std::vector<NamedInput> graph_inputs(const Graph& g) {
  std::vector<NamedInput> inputs;
  std::error_code ec;
  for (const auto& n : g.nodes)
    for (const auto& [key, value] : n.params) {
      const auto* text = std::get_if<std::string>(&value);
      if (text && !text->empty() && fs::is_regular_file(*text, ec))
        inputs.push_back({"node \"" + n.name + "\" " + key, *text});
    }
  return inputs;
}

Status check_output(const std::string& flag, const std::string& path, const std::vector<NamedInput>& inputs) {
  INKWELL_TRY(check_output_folder(path));
  for (const NamedInput& in : inputs) {
    if (!in.path.empty() && same_file(path, in.path)) {
      return Status::usage_error(flag + " " + path + ": is the " + in.kind + " input (" + in.path +
                                 "); refusing to overwrite it");
    }
  }
  return {};
}

}  // namespace inkwell::compositor::detail
