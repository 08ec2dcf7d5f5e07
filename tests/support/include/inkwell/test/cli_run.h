// Running the inkwell executable from a test and capturing what it said.
#pragma once

#include <inkwell/test/shared_data.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace inkwell::test {

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Runs `$INKWELL_CLI args` through the shell, in `dir` (a temp folder), its stdout and stderr
/// kept in `logs` (default: `dir`; give another when `dir` is not yours, e.g. the source tree).
inline CliResult run_cli(const std::string& args, const std::filesystem::path& dir,
                         const std::filesystem::path& logs = {}) {
  const std::filesystem::path log_dir = logs.empty() ? dir : logs;
  const std::filesystem::path out = log_dir / "cli.stdout", err = log_dir / "cli.stderr";
  const std::string cmd = "cd '" + dir.string() + "' && '" + cli_path() + "' " + args +
                          " >'" + out.string() + "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

}  // namespace inkwell::test
