// gl::detect_ink vs filters::detect_ink on every public scene (read with OpenImageIO, with the object and
// material ids: tests/filters/ink_scene_read.h), world normals (border off) and view normals
// through the scene's camera.json (border on): float32 with every kernel in both spaces,
// rgba16 and rgba8 with every kernel in view space, plus a wide stroke (9.5 px, radius 6) and
// depth-scaled widths (suzanne_trio_1080p: the default settings only). Tolerances: gl_ink_test_util.h / README.md. Skipped without ../shared
// (fails under CI=true).
#include <inkwell/filters/ink.h>
#include <inkwell/gbuffer/camera.h>
#include <inkwell/gl/ink_gl.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <inkwell/test/ink_scene_read.h>
#include "gl_ink_test_util.h"

namespace filters = inkwell::filters;
using inkwell::gbuffer::GBuffer;

namespace {

const filters::KernelKind kKinds[] = {filters::KernelKind::Sobel3, filters::KernelKind::Sobel5,
                                      filters::KernelKind::Scharr3, filters::KernelKind::Prewitt3};

int stroke_radius(float width) { return static_cast<int>(std::ceil(width / 2 + 0.5)); }

// CPU and GL on the same G-buffer and params; both must succeed. Prints and checks the figures.
void run_pair(inkwell::gl::Context& ctx, const GBuffer& gb, const filters::InkParams& p, const std::string& what,
              bool scaled = false) {
  filters::InkMasks cpu, gl;
  const inkwell::Status c = filters::detect_ink(gb, cpu, p);
  const inkwell::Status g = inkwell::gl::detect_ink(ctx, gb, gl, p);
  ASSERT_TRUE(c.ok()) << what << ": " << c.message();
  ASSERT_TRUE(g.ok()) << what << ": " << g.message();
  const int radius = scaled ? 33 : stroke_radius(p.width_px);
  const inkwell::test::InkParity r = inkwell::test::compare_ink(cpu, gl, gb.width, gb.height, radius);
  inkwell::test::print_parity(what, r);
  inkwell::test::expect_parity(r, what, scaled);
  if (!scaled) return;
  // Depth-scaled: GL must be exactly its own rule (exact Euclidean, nearest pixel's width), which
  // differs from the CPU's chamfer as far as the loose check above allows.
  double worst = 0;
  for (int t = 0; t < filters::kEdgeTypeCount; ++t) {
    if (gl.lines[t].empty()) continue;
    const inkwell::PlaneF want =
        inkwell::test::scaled_stroke(gl.lines[t], *gb.find("depth"), p.width_px, p.width_ref_depth, 33);
    for (size_t i = 0; i < want.data.size(); ++i)
      worst = std::max(worst, std::fabs(double(want.data[i]) - gl.styled[t].data[i]));
  }
  std::printf("  %-44s GL vs the exact Euclidean rule: max|d| %.3g\n", what.c_str(), worst);
  EXPECT_LE(worst, 1e-6);
}

// The scene with ids, and a copy with view-space normals and intrinsics from camera.json.
bool read_scene(const std::string& name, GBuffer& world, GBuffer& view, std::string& error) {
  const std::string exr = inkwell::test::shared_path("scenes/" + name + "/gbuffer.exr");
  error = inkwell::test::read_scene_with_ids(exr, world);
  if (!error.empty()) return false;
  auto cam = inkwell::gbuffer::load_camera_json(inkwell::test::shared_path("scenes/" + name + "/camera.json"), inkwell::gbuffer::CameraUse::Normals);
  if (!cam) {
    error = cam.status().message();
    return false;
  }
  view = world;
  const inkwell::Status s = inkwell::gbuffer::normals_to_view(view, *cam);
  error = s.message();
  return s.ok();
}

float median_depth(const GBuffer& gb) {
  std::vector<float> z;
  const inkwell::PlaneF* d = gb.find(inkwell::gbuffer::kDepth);
  for (size_t i = 0; i < d->data.size(); ++i)
    if (gb.valid.data[i]) z.push_back(d->data[i]);
  std::nth_element(z.begin(), z.begin() + z.size() / 2, z.end());
  return z[z.size() / 2];
}

}  // namespace

class GlInkScene : public ::testing::TestWithParam<std::string> {};

TEST_P(GlInkScene, EveryFormatAndKernelMatchesCpu) {
  INKWELL_REQUIRE_SHARED(path, "scenes/" + GetParam() + "/gbuffer.exr");
  inkwell::gl::Context* ctx = inkwell::test::ink_test_context();
  ASSERT_NE(ctx, nullptr);
  GBuffer world, view;
  std::string error;
  ASSERT_TRUE(read_scene(GetParam(), world, view, error)) << error;
  std::printf("[%s] %s %dx%d (lines diff/cpu per type: silhouette border crease material object)\n",
              ctx->renderer().c_str(), GetParam().c_str(), world.width, world.height);
  // suzanne_trio_1080p is suzanne_trio's scene at four times the pixels, and every format and
  // kernel runs on suzanne_trio: at full size one setting (the default's) shows that the tiles
  // and the larger targets agree too, for a quarter of the time.
  if (GetParam() == "suzanne_trio_1080p") {
    run_pair(*ctx, view, filters::InkParams{}, GetParam() + " view float32 sobel3");
    return;
  }
  for (const filters::GBufferFormat format :
       {filters::GBufferFormat::Float32, filters::GBufferFormat::Rgba16, filters::GBufferFormat::Rgba8})
    for (const bool in_view : {false, true}) {
      if (!in_view && format != filters::GBufferFormat::Float32) continue;
      for (const filters::KernelKind kind : kKinds) {
        filters::InkParams p;
        p.format = format;
        p.kernel = kind;
        run_pair(*ctx, in_view ? view : world, p,
                 GetParam() + " " + (in_view ? "view " : "world ") + filters::to_string(format) + " " +
                     filters::to_string(kind));
      }
    }
  filters::InkParams wide;
  wide.width_px = 9.5f;
  run_pair(*ctx, view, wide, GetParam() + " view float32 sobel3 width 9.5");
  filters::InkParams scaled;
  scaled.width_ref_depth = median_depth(view);  // the median surface gets 2 px, nearer ones wider
  run_pair(*ctx, view, scaled, GetParam() + " view float32 sobel3 depth-scaled", true);
}

INSTANTIATE_TEST_SUITE_P(Scenes, GlInkScene, ::testing::ValuesIn(inkwell::test::public_scenes()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

// Two settings on the smallest busy scene, for the slow drivers (softpipe; see CMakeLists.txt):
// view normals with borders in float32, and the packed rgba8 path with the widest kernel.
namespace {

// Two tests, so that the softpipe rerun can take the first alone (each is ~50 s there).
void run_bunny(const filters::InkParams& p, const char* label) {
  INKWELL_REQUIRE_SHARED(path, "scenes/bunny/gbuffer.exr");
  inkwell::gl::Context* ctx = inkwell::test::ink_test_context();
  ASSERT_NE(ctx, nullptr);
  GBuffer world, view;
  std::string error;
  ASSERT_TRUE(read_scene("bunny", world, view, error)) << error;
  std::printf("[%s] bunny\n", ctx->renderer().c_str());
  run_pair(*ctx, view, p, label);
}

}  // namespace

TEST(GlInkSmall, BunnyFloat32Sobel3) { run_bunny(filters::InkParams{}, "bunny view float32 sobel3"); }

TEST(GlInkSmall, BunnyRgba8Sobel5) {
  filters::InkParams p;
  p.format = filters::GBufferFormat::Rgba8;
  p.kernel = filters::KernelKind::Sobel5;
  run_bunny(p, "bunny view rgba8 sobel5");
}
