// Stand-in for libFuzzer's main in builds without it (gcc, release): replays
// files through LLVMFuzzerTestOneInput so that the seeds and every saved crash
// (regressions/<target>/) run as ordinary CTest tests with any compiler.
//
// Usage: fuzz_<target> [-flag=value ...] FILE_OR_DIR...
// Directories are walked recursively, files replayed in sorted order. Flags
// (libFuzzer's, e.g. -runs=0 -max_len=N) are accepted so that one CTest command
// line serves both kinds of build; only -max_len is honoured (inputs are cut to
// it, as libFuzzer does). A crash is a crash: the target aborts, the test fails.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;

void collect(const fs::path& p, std::vector<fs::path>& files) {
  std::error_code ec;
  if (fs::is_directory(p, ec)) {
    for (const auto& e : fs::recursive_directory_iterator(p, fs::directory_options::skip_permission_denied, ec)) {
      if (e.is_regular_file(ec)) files.push_back(e.path());
    }
  } else if (fs::is_regular_file(p, ec)) {
    files.push_back(p);
  } else {
    std::fprintf(stderr, "replay: %s: no such file or directory\n", p.string().c_str());
    std::exit(2);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t max_len = 0;  // 0 = whole file
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("-max_len=", 0) == 0) {
      max_len = std::strtoull(arg.c_str() + 9, nullptr, 10);
    } else if (arg.empty() || arg[0] != '-') {
      std::vector<fs::path> found;
      collect(arg, found);
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    }
  }
  for (const fs::path& f : files) {
    std::ifstream in(f, std::ios::binary);
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (max_len && bytes.size() > max_len) bytes.resize(max_len);
    std::fprintf(stderr, "replay: %s (%zu bytes)\n", f.string().c_str(), bytes.size());
    LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
  }
  std::printf("replay: %zu inputs, no crash\n", files.size());
  return 0;
}
