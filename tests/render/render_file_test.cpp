// compositor::render_file and `inkwell render`: the Blender channel layout, the camera
// sidecar, the EXR round trip through gbuffer::read_gbuffer, the default camera, size
// parsing, and the no-OpenGL path (Input error naming OpenGL; CLI exit code 3).
#include <inkwell/compositor/render.h>
#include <inkwell/gbuffer/camera.h>
#include <inkwell/gbuffer/exr_io.h>
#include <inkwell/gl/gbuffer_pass.h>
#include <inkwell/scene/scene.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

#include <inkwell/test/gl_test_context.h>
#include <inkwell/test/render_test_util.h>
#include <inkwell/test/shared_data.h>

namespace fs = std::filesystem;
namespace compositor = inkwell::compositor;
namespace gbuffer = inkwell::gbuffer;
namespace scene = inkwell::scene;
using inkwell::ErrorKind;

namespace {

struct ScopedEnv {
  ScopedEnv(const char* name, const char* value) : m_name(name) { setenv(name, value, 1); }
  ~ScopedEnv() { unsetenv(m_name); }
  const char* m_name;
};

// A fresh folder per test, removed afterwards.
struct TempDir {
  TempDir() {
    path = fs::temp_directory_path() / ("inkwell_render_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string file(const std::string& name) const { return (path / name).string(); }
  fs::path path;
};

// Two quads in an OBJ (objects a=1, b=2, materials red=1, blue=2), and a camera.json for them
// (the simple_camera of render_test_util.h: at the origin looking down -Z).
void write_scene(const TempDir& d) {
  std::ofstream obj(d.file("two.obj"));
  obj << "mtllib two.mtl\n"
         "o a\nv -1 -1 -5\nv 1 -1 -5\nv 1 1 -5\nv -1 1 -5\nusemtl red\nf 1 2 3\nf 1 3 4\n"
         "o b\nv 0 0 -3\nv 2 0 -3\nv 2 2 -3\nv 0 2 -3\nusemtl blue\nf 5 6 7\nf 5 7 8\n";
  std::ofstream mtl(d.file("two.mtl"));
  mtl << "newmtl red\nKd 0.8 0.1 0.1\nnewmtl blue\nKd 0.1 0.2 0.9\n";
  std::ofstream cam(d.file("camera.json"));
  cam << R"({"resolution": [64, 48], "intrinsics_px": {"fx": 50, "fy": 50, "cx": 32, "cy": 24},
             "view_matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]], "clip_start": 0.1, "clip_end": 100})";
}

int run_cli(const std::string& args, const std::string& env = "") {
  const std::string cmd = env + " " + inkwell::test::cli_path() + " " + args + " >/dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace

TEST(RenderFile, WithoutOpenGlIsAnInputErrorNamingOpenGl) {
  TempDir d;
  write_scene(d);
  ScopedEnv off("INKWELL_GL_DISABLE", "1");
  compositor::RenderRequest r;
  r.scene = d.file("two.obj");
  r.output = d.file("out.exr");
  const inkwell::Status s = compositor::render_file(r);
  EXPECT_EQ(s.kind(), ErrorKind::Input);
  EXPECT_NE(s.message().find("OpenGL"), std::string::npos) << s.message();
  EXPECT_FALSE(fs::exists(r.output));
}

TEST(RenderFile, CliExitsWithTheInputCodeWithoutOpenGl) {
  TempDir d;
  write_scene(d);
  EXPECT_EQ(run_cli("render " + d.file("two.obj") + " -o " + d.file("out.exr"), "INKWELL_GL_DISABLE=1"), 3);
  EXPECT_EQ(run_cli("render " + d.file("two.obj") + " -o " + d.file("out.png")), 2);  // not an EXR: usage
  EXPECT_EQ(run_cli("render " + d.file("two.obj") + " -o " + d.file("out.exr") + " --size 64"), 2);
  EXPECT_EQ(run_cli("render " + d.file("two.obj") + " -o " + d.file("out.exr") + " --format rgba12"), 2);
  EXPECT_EQ(run_cli("render " + d.file("missing.obj") + " -o " + d.file("out.exr")), 3);
}

TEST(RenderFile, ParseSize) {
  auto ok = compositor::parse_size("960x540");
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(ok->first, 960);
  EXPECT_EQ(ok->second, 540);
  for (const char* bad : {"960", "x540", "960x", "0x10", "10x-1", "20000x10", "axb", "96 0x540"}) {
    auto s = compositor::parse_size(bad);
    EXPECT_FALSE(s.ok()) << bad;
    if (!s.ok()) {
      EXPECT_EQ(s.status().kind(), ErrorKind::Usage);
    }
  }
}

// The EXR has Blender's channels; read back with the blender preset it gives the planes that
// render_gbuffer gives in memory, and the sidecar loads as the same camera.
TEST(RenderFile, WritesBlenderLayoutThatReadsBackAsTheSamePlanes) {
  TempDir d;
  write_scene(d);
  compositor::RenderRequest r;
  r.scene = d.file("two.obj");
  r.camera = d.file("camera.json");
  r.output = d.file("out.exr");
  compositor::RenderReport rep;
  const inkwell::Status s = compositor::render_file(r, &rep);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(rep.camera_output, d.file("out.camera.json"));

  auto info = gbuffer::probe_exr(r.output);
  ASSERT_TRUE(info.ok()) << info.status().message();
  std::vector<std::string> names = info->channel_names();
  std::sort(names.begin(), names.end());
  const std::vector<std::string> expect = {"ViewLayer.Combined.A", "ViewLayer.Combined.B", "ViewLayer.Combined.G",
                                           "ViewLayer.Combined.R", "ViewLayer.Depth.Z",    "ViewLayer.IndexMA.X",
                                           "ViewLayer.IndexOB.X",  "ViewLayer.Normal.X",   "ViewLayer.Normal.Y",
                                           "ViewLayer.Normal.Z"};
  EXPECT_EQ(names, expect);

  gbuffer::ReadParams rp;
  rp.preset = "blender";
  auto back = gbuffer::read_gbuffer(r.output, rp);
  ASSERT_TRUE(back.ok()) << back.status().message();

  auto sc = scene::load_scene(r.scene);
  ASSERT_TRUE(sc.ok()) << sc.status().message();
  auto cam = gbuffer::load_camera_json(r.camera, gbuffer::CameraUse::Render);
  ASSERT_TRUE(cam.ok()) << cam.status().message();
  gbuffer::GBuffer direct;
  ASSERT_TRUE(inkwell::gl::render_gbuffer(*inkwell::test::test_context(), *sc, *cam, {}, direct).ok());
  EXPECT_EQ(back->valid.data, direct.valid.data);
  for (const char* plane : {gbuffer::kNormal, gbuffer::kDepth, gbuffer::kObjectId, gbuffer::kMaterialId}) {
    ASSERT_TRUE(back->has(plane)) << plane;
    EXPECT_EQ(back->planes.at(plane).data, direct.planes.at(plane).data) << plane;
  }
  // Pixel (40, 16): ray (0.17, 0.15, -1) meets quad b (x, y in [0, 2] at z = -3) at (0.51, 0.45):
  // object 2. Pixel (24, 30): ray (-0.15, -0.11, -1) misses b, meets a at z = -5: object 1.
  // Combined carries each pixel's material base colour as the scene loader gave it.
  EXPECT_EQ(back->planes.at(gbuffer::kObjectId).at(40, 16), 2.0f);
  EXPECT_EQ(back->planes.at(gbuffer::kObjectId).at(24, 30), 1.0f);
  const auto& color = back->planes.at(gbuffer::kColor);
  for (auto [x, y] : {std::pair{40, 16}, std::pair{24, 30}}) {
    const int id = static_cast<int>(back->planes.at(gbuffer::kMaterialId).at(x, y));
    const auto m = std::find_if(sc->materials.begin(), sc->materials.end(), [&](const auto& mm) { return mm.id == id; });
    ASSERT_NE(m, sc->materials.end()) << id;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(color.at(x, y, k), m->base_color[k]);
    EXPECT_EQ(color.at(x, y, 3), 1.0f);
  }
  EXPECT_EQ(color.at(0, 0, 3), 0.0f);

  auto side = gbuffer::load_camera_json(rep.camera_output, gbuffer::CameraUse::Render);
  ASSERT_TRUE(side.ok()) << side.status().message();
  EXPECT_EQ(side->width, 64);
  EXPECT_EQ(side->fx, 50);
  EXPECT_EQ(side->near_clip, cam->near_clip);
  EXPECT_EQ(side->view, cam->view);
  auto gcam = gbuffer::load_camera_json(rep.camera_output, gbuffer::CameraUse::Normals);
  ASSERT_TRUE(gcam.ok()) << gcam.status().message();
  EXPECT_EQ(gcam->width, 64);
}

// A mesh with no camera gets a default look-at that sees all of it; --size resizes.
TEST(RenderFile, DefaultCameraFramesTheMesh) {
  TempDir d;
  write_scene(d);
  compositor::RenderRequest r;
  r.scene = d.file("two.obj");
  r.output = d.file("framed.exr");
  r.width = 160;
  r.height = 90;
  compositor::RenderReport rep;
  const inkwell::Status s = compositor::render_file(r, &rep);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(rep.camera_source, "default look-at");
  bool noted = false;
  for (const auto& n : rep.notes) noted = noted || n.find("default look-at frames the bounding box") != std::string::npos;
  EXPECT_TRUE(noted);
  gbuffer::ReadParams rp;
  rp.preset = "blender";
  auto back = gbuffer::read_gbuffer(r.output, rp);
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->width, 160);
  // Both objects are visible and nothing touches the border (the whole box is in view).
  bool seen[3] = {false, false, false};
  const auto& ob = back->planes.at(gbuffer::kObjectId);
  for (int y = 0; y < 90; ++y)
    for (int x = 0; x < 160; ++x) {
      seen[std::clamp(static_cast<int>(ob.at(x, y)), 0, 2)] = true;
      if (x == 0 || y == 0 || x == 159 || y == 89) {
        EXPECT_EQ(ob.at(x, y), 0.0f);
      }
    }
  EXPECT_TRUE(seen[1] && seen[2] && seen[0]);
}

// The CLI end to end: render, then composite with the sidecar camera.
TEST(RenderFile, CliRenderThenComposite) {
  TempDir d;
  write_scene(d);
  ASSERT_EQ(run_cli("render " + d.file("two.obj") + " --camera " + d.file("camera.json") + " -o " +
                    d.file("g.exr") + " --format rgba8"),
            0);
  EXPECT_TRUE(fs::exists(d.file("g.camera.json")));
  EXPECT_EQ(run_cli("composite " + d.file("g.exr") + " --camera " + d.file("g.camera.json") + " -o " +
                    d.file("inked.png")),
            0);
  EXPECT_TRUE(fs::exists(d.file("inked.png")));
}

// Both files a render writes are checked against its inputs before any work: `-o shot.exr
// --camera shot.camera.json` would replace its own camera with the sidecar.
TEST(RenderFile, OutputsThatAreInputsAreRefusedBeforeAnyWrite) {
  TempDir d;
  write_scene(d);
  fs::copy_file(d.file("camera.json"), d.file("shot.camera.json"));
  const auto slurp = [](const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  const std::string camera_before = slurp(d.file("shot.camera.json"));
  compositor::RenderRequest r;
  r.scene = d.file("two.obj");
  r.camera = d.file("shot.camera.json");
  r.output = d.file("shot.exr");
  const inkwell::Status s = compositor::render_file(r);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.kind(), ErrorKind::Usage);
  EXPECT_EQ(s.message(), "camera sidecar " + d.file("shot.camera.json") + ": is the --camera input (" +
                             d.file("shot.camera.json") + "); refusing to overwrite it");
  EXPECT_EQ(slurp(d.file("shot.camera.json")), camera_before);
  EXPECT_FALSE(fs::exists(d.file("shot.exr")));

  // Through another spelling of the same path, and the CLI's exit code.
  r.camera = (d.path / "." / "shot.camera.json").string();
  EXPECT_EQ(compositor::render_file(r).kind(), ErrorKind::Usage);
  EXPECT_EQ(run_cli("render " + d.file("two.obj") + " --camera " + d.file("shot.camera.json") + " -o " +
                    d.file("shot.exr")),
            2);
  EXPECT_EQ(slurp(d.file("shot.camera.json")), camera_before);

  // A folder where the sidecar would go: refused before the EXR is written.
  fs::create_directory(d.file("p.camera.json"));
  r.camera = d.file("camera.json");
  r.output = d.file("p.exr");
  const inkwell::Status folder = compositor::render_file(r);
  ASSERT_FALSE(folder.ok());
  EXPECT_EQ(folder.message(), d.file("p.camera.json") + ": is a folder");
  EXPECT_FALSE(fs::exists(d.file("p.exr")));
}

TEST(RenderFile, SetWithoutAGraphIsAUsageError) {
  TempDir d;
  write_scene(d);
  EXPECT_EQ(run_cli("render " + d.file("two.obj") + " --camera " + d.file("camera.json") + " -o " + d.file("g.exr") +
                    " --set nonode.x=1"),
            2);
  EXPECT_FALSE(fs::exists(d.file("g.exr")));
}
