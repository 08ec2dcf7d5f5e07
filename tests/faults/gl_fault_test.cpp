// A GL context that cannot be created, made real through Mesa's own environment:
//  - MESA_GL_VERSION_OVERRIDE=3.0 caps every context at 3.0, below the 3.3 core profile that
//    is the least any inkwell pass asks for (gl/context.h), so OSMesa refuses the context;
//  - GALLIUM_DRIVER=<no such driver> (Mesa 22.3 is left without a screen) and
//    MESA_GLSL_VERSION_OVERRIDE=120 (below the GLSL 330 of every inkwell shader) both made
//    OSMesaCreateContextAttribs crash (SIGSEGV); they must be refused before Mesa sees them.
// `composite --backend gl` and `render` must exit 3 with a message naming OpenGL and OSMesa
// (and for the override: the version asked and the 3.0 that is offered; for composite: the
// CPU backend); the default CPU composite in the same environment must succeed with the same
// bytes as without it. A huge `render` under RLIMIT_AS is here too: it needs GL.
#include "fault_run.h"
#include <inkwell/test/scratch_dir.h>

#include <gtest/gtest.h>

#include <cctype>
#include <regex>

namespace fs = std::filesystem;
using namespace inkwell::test;

namespace {

class GlFault : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(sample_gbuffer())) << sample_gbuffer();
    fs::create_directories(m_out);
    fs::create_directories(m_logs);
    // The CPU output with an untouched environment: what the CPU path must still give.
    const ChildResult r = run_child(composite({}, "cpu_ref.png", false));
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    m_cpu_ref = read_bytes(m_out / "cpu_ref.png");
    fs::remove(m_out / "cpu_ref.png");
  }
  ChildSpec base(std::vector<std::pair<std::string, std::string>> env) const {
    ChildSpec s;
    s.cwd = m_dir.path();
    s.logs = m_logs;
    s.env = std::move(env);
    return s;
  }
  ChildSpec composite(std::vector<std::pair<std::string, std::string>> env, const std::string& name, bool gl) const {
    ChildSpec s = base(std::move(env));
    s.args = {"composite", sample_gbuffer().string(), "-o", (m_out / name).string()};
    if (gl) s.args.insert(s.args.end(), {"--backend", "gl"});
    return s;
  }
  ChildSpec render(std::vector<std::pair<std::string, std::string>> env) const {
    ChildSpec s = base(std::move(env));
    s.args = {"render", (fs::path(source_dir()) / "samples/scenes/trio.json").string(), "-o",
              (m_out / "render.exr").string()};
    return s;
  }
  static void expect_refused(const ChildResult& r) {
    EXPECT_EQ(r.signal, 0) << describe(r);
    EXPECT_EQ(r.exit_code, 3) << describe(r);
    EXPECT_NE(r.err.find("OpenGL"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("OSMesa"), std::string::npos) << r.err;
  }
  void expect_cpu_still_works(std::vector<std::pair<std::string, std::string>> env) {
    const ChildResult r = run_child(composite(std::move(env), "cpu.png", false));
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_TRUE(read_bytes(m_out / "cpu.png") == m_cpu_ref) << "the CPU output depends on the GL environment";
    fs::remove(m_out / "cpu.png");
  }

  ScratchDir m_dir;
  fs::path m_out = m_dir.path() / "out", m_logs = m_dir.path() / "logs";
  std::string m_cpu_ref;
};

}  // namespace

TEST_F(GlFault, VersionBelowTheRequestIsAClearErrorAndTheCpuPathWorks) {
  const std::vector<std::pair<std::string, std::string>> env = {{"MESA_GL_VERSION_OVERRIDE", "3.0"}};
  // The version asked is whatever the pass asks, never below 3.3; the message must say it.
  const std::regex asked("OSMesa (3\\.[3-9]|4\\.[0-9]) core context");

  const ChildResult gl = run_child(composite(env, "gl.png", true));
  expect_refused(gl);
  EXPECT_TRUE(std::regex_search(gl.err, asked)) << "no version asked in: " << gl.err;
  EXPECT_NE(gl.err.find("OpenGL 3.0"), std::string::npos) << "does not say what is offered: " << gl.err;
  EXPECT_NE(gl.err.find("MESA_GL_VERSION_OVERRIDE=3.0"), std::string::npos) << gl.err;
  EXPECT_NE(gl.err.find("backend cpu"), std::string::npos) << "does not point to the CPU backend: " << gl.err;

  const ChildResult rd = run_child(render(env));
  expect_refused(rd);
  EXPECT_TRUE(std::regex_search(rd.err, asked)) << "no version asked in: " << rd.err;
  EXPECT_NE(rd.err.find("OpenGL 3.0"), std::string::npos) << rd.err;

  EXPECT_EQ(names_in(m_out), std::vector<std::string>{}) << "a failed GL run left files";
  expect_cpu_still_works(env);
}

TEST_F(GlFault, EnvironmentsMesaCrashesUnderAreRefusedNotACrash) {
  for (const auto& [var, value] :
       std::vector<std::pair<std::string, std::string>>{{"GALLIUM_DRIVER", "no_such_driver"},
                                                        {"MESA_GLSL_VERSION_OVERRIDE", "120"}}) {
    SCOPED_TRACE(var + "=" + value);
    const std::vector<std::pair<std::string, std::string>> env = {{var, value}};
    const ChildResult gl = run_child(composite(env, "gl.png", true));
    expect_refused(gl);
    EXPECT_NE(gl.err.find(var + "=" + value), std::string::npos) << gl.err;
    EXPECT_NE(gl.err.find("backend cpu"), std::string::npos) << gl.err;

    const ChildResult rd = run_child(render(env));
    expect_refused(rd);
    EXPECT_NE(rd.err.find(var + "=" + value), std::string::npos) << rd.err;

    EXPECT_EQ(names_in(m_out), std::vector<std::string>{});
    expect_cpu_still_works(env);
  }
}

// `render --size 12000x12000` under RLIMIT_AS = 1.5 GiB: a single float RGBA render target of
// that size needs 12000 * 12000 * 16 B = 2.3 GB. A 480x270 render under the same limit is the
// control.
TEST_F(GlFault, HugeRenderOutOfMemoryIsAnErrorNotACrash) {
  if (const std::string why = address_space_limit_unusable(); !why.empty()) GTEST_SKIP() << why;
  auto sized = [&](const std::string& size) {
    ChildSpec s = render({});
    s.args.insert(s.args.end(), {"--size", size});
    s.as_limit = 1536ull << 20;
    return run_child(s);
  };
  const ChildResult small = sized("480x270");
  ASSERT_EQ(small.exit_code, 0) << "a 480x270 render fails under the same limit: " << describe(small);
  for (const auto& f : names_in(m_out)) fs::remove(m_out / f);

  const ChildResult r = sized("12000x12000");
  EXPECT_EQ(r.signal, 0) << describe(r);
  EXPECT_FALSE(r.core);
  EXPECT_TRUE(r.exit_code == 3 || r.exit_code == 4) << describe(r);
  std::string low = r.err;
  for (char& c : low) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  EXPECT_NE(low.find("memory"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("12000x12000"), std::string::npos) << "does not name the size: " << r.err;
  EXPECT_EQ(names_in(m_out), std::vector<std::string>{});
}
