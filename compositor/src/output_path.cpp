#include "output_path.h"

#include <filesystem>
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

bool same_existing_file(const std::string& output, const std::string& input) {
  std::error_code ec;
  return fs::exists(output, ec) && fs::exists(input, ec) && fs::equivalent(output, input, ec);
}

}  // namespace inkwell::compositor::detail
