// `inkwell sweep` end to end: files written, what it prints, exit codes.
#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include <inkwell/test/cli_run.h>

namespace fs = std::filesystem;
using inkwell::test::run_cli;

namespace {

fs::path temp_dir(const std::string& tag) {
  fs::path d = fs::temp_directory_path() / ("inkwell-sweepcli-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string sample() {
  return (fs::path(inkwell::test::source_dir()) / "samples/gbuffers/suzanne_trio_480x270.exr").string();
}

size_t line_count(const std::string& text) {
  size_t n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

}  // namespace

TEST(SweepCli, WritesSheetAndDefaultCsv) {
  const fs::path dir = temp_dir("ok");
  auto r = run_cli("sweep '" + sample() + "' --vary ink.crease_deg=30,45,60 -o sheet.png --output ink", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("sheet.png"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("sheet.csv"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("read 1 time"), std::string::npos) << r.out;
  ASSERT_TRUE(fs::exists(dir / "sheet.png"));
  EXPECT_EQ(line_count(inkwell::test::slurp(dir / "sheet.csv")), 4u);
  fs::remove_all(dir);
}

TEST(SweepCli, MisspelledKeyExitsWithUsageBeforeWriting) {
  const fs::path dir = temp_dir("bad");
  auto r = run_cli("sweep '" + sample() + "' --vary ink.crease_dg=30 -o sheet.png", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("did you mean \"crease_deg\""), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "sheet.png"));
  EXPECT_FALSE(fs::exists(dir / "sheet.csv"));
  r = run_cli("sweep '" + sample() + "' --vary ink.crease_deg=30:60:0 -o sheet.png", dir);
  EXPECT_EQ(r.exit_code, 2);
  r = run_cli("sweep missing.exr --vary ink.crease_deg=30 -o sheet.png", dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("missing.exr"), std::string::npos) << r.err;
  fs::remove_all(dir);
}
