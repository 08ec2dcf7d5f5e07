// ink_lines' backend param and `inkwell composite --backend`: the GL backend gives the CPU's
// ink through the whole graph, the trace names the backend and the GL renderer, and without
// OpenGL (INKWELL_GL_DISABLE=1) backend gl is an Input error naming the node (exit code 3)
// while backend cpu runs as before.
#include <inkwell/compositor/composite.h>
#include <inkwell/compositor/evaluate.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include <inkwell/test/cli_run.h>
#include <inkwell/test/scratch_dir.h>
#include <inkwell/test/shared_data.h>

namespace compositor = inkwell::compositor;

namespace {

// The default graph's "ink" output for bunny (view normals through its camera) on `backend`.
inkwell::Expected<compositor::Results> ink_of(const std::string& backend, compositor::Trace& trace) {
  compositor::CompositeRequest r;
  r.input = inkwell::test::shared_path("scenes/bunny/gbuffer.exr");
  r.camera = inkwell::test::shared_path("scenes/bunny/camera.json");
  r.backend = backend;
  auto g = compositor::request_graph(r);
  if (!g) return g.status();
  auto plan = compositor::compile(*g, {"ink"});
  if (!plan) return plan.status();
  return compositor::run(*plan, {}, &trace);
}

}  // namespace

TEST(GlInkBackend, GraphInkOnGlMatchesCpu) {
  INKWELL_REQUIRE_SHARED(path, "scenes/bunny/gbuffer.exr");
  compositor::Trace tc, tg;
  auto cpu = ink_of("cpu", tc);
  auto gl = ink_of("gl", tg);
  ASSERT_TRUE(cpu.ok()) << cpu.status().message();
  ASSERT_TRUE(gl.ok()) << gl.status().message();
  const inkwell::PlaneF& a = *cpu->outputs.at("ink").plane;
  const inkwell::PlaneF& b = *gl->outputs.at("ink").plane;
  ASSERT_EQ(a.data.size(), b.data.size());
  double d = 0;
  for (size_t i = 0; i < a.data.size(); ++i) d = std::max(d, std::fabs(double(a.data[i]) - b.data[i]));
  EXPECT_LE(d, 1e-6);
  auto notes_of = [](const compositor::Trace& t) {
    for (const auto& e : t.entries)
      if (e.type == "ink_lines") return e.notes;
    return std::vector<std::string>{};
  };
  const auto gl_notes = notes_of(tg);
  ASSERT_FALSE(gl_notes.empty());
  EXPECT_EQ(gl_notes[0].rfind("backend: gl (", 0), 0u) << gl_notes[0];
  EXPECT_EQ(notes_of(tc).at(0), "backend: cpu");
}

TEST(GlInkBackend, CliWithoutOpenGlIsAnInputErrorNamingTheNode) {
  INKWELL_REQUIRE_SHARED(path, "scenes/bunny/gbuffer.exr");
  const inkwell::test::ScratchDir scratch;  // per process: parallel runs of the suite do not share it
  const auto dir = scratch.path();
  auto r = inkwell::test::run_cli("composite '" + path + "' -o gl.png --backend gl", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = inkwell::test::run_cli("composite '" + path + "' -o t.png --backend gl --trace", dir);
  EXPECT_NE(r.err.find("trace:   backend: gl ("), std::string::npos) << r.err;
  // INKWELL_GL_DISABLE=1 in the child's environment only (through the shell command).
  const std::string disabled = "INKWELL_GL_DISABLE=1 '" + inkwell::test::cli_path() + "'";
  const std::string cmd = "cd '" + dir.string() + "' && " + disabled + " composite '" + path +
                          "' -o off.png --backend gl >/dev/null 2>err.txt";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 3);
  const std::string err = inkwell::test::slurp(dir / "err.txt");
  EXPECT_NE(err.find("node \"ink\""), std::string::npos) << err;
  EXPECT_NE(err.find("OpenGL"), std::string::npos) << err;
  const std::string cpu_cmd = "cd '" + dir.string() + "' && INKWELL_GL_DISABLE=1 '" + inkwell::test::cli_path() +
                              "' composite '" + path + "' -o cpu.png --backend cpu >/dev/null 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(cpu_cmd.c_str())), 0);
  r = inkwell::test::run_cli("composite '" + path + "' -o x.png --backend vulkan", dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(inkwell::test::slurp(dir / "gl.png").empty(), false);
  std::filesystem::remove_all(dir);
}
