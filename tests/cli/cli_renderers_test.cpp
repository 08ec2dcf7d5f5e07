// Other renderers' files, made from the shipped sample the way a host would write them (channels
// renamed, depth and normals re-expressed in the renderer's convention, through OIIO): the CLI
// finds every plane by its renderer's name, converts the depth and normals back, says each
// convention it took from a name or guessed, and inks them as it inks the Blender file.
#include <inkwell/gbuffer/camera.h>
#include <inkwell/test/cli_run.h>
#include <inkwell/test/scratch_dir.h>

#include <OpenImageIO/imageio.h>

#include <gtest/gtest.h>


#include <cmath>
#include <cstdio>
#include <functional>
#include <map>

namespace fs = std::filesystem;
using inkwell::test::run_cli;

namespace {

using Plane = std::vector<float>;
using Channels = std::vector<std::pair<std::string, Plane>>;

struct Exr {
  int width = 0, height = 0;
  std::map<std::string, Plane> ch;
  size_t pixels() const { return size_t(width) * height; }
};

Exr read_exr(const fs::path& path) {
  Exr e;
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) return e;
  const OIIO::ImageSpec& s = in->spec();
  std::vector<float> px(size_t(s.width) * s.height * s.nchannels);
  if (!in->read_image(0, 0, 0, s.nchannels, OIIO::TypeDesc::FLOAT, px.data())) return e;
  e.width = s.width;
  e.height = s.height;
  for (int c = 0; c < s.nchannels; ++c) {
    Plane& p = e.ch[s.channel_name(c)];
    p.resize(e.pixels());
    for (size_t i = 0; i < e.pixels(); ++i) p[i] = px[i * s.nchannels + c];
  }
  return e;
}

bool write_exr(const fs::path& path, const Exr& like, const Channels& channels) {
  OIIO::ImageSpec spec(like.width, like.height, int(channels.size()), OIIO::TypeDesc::FLOAT);
  spec.channelnames.clear();
  for (const auto& [name, plane] : channels) spec.channelnames.push_back(name);
  spec.alpha_channel = -1;
  spec.attribute("compression", "zip");
  std::vector<float> px(like.pixels() * channels.size());
  for (size_t i = 0; i < like.pixels(); ++i)
    for (size_t c = 0; c < channels.size(); ++c) px[i * channels.size() + c] = channels[c].second[i];
  auto out = OIIO::ImageOutput::create("openexr");
  return out && out->open(path.string(), spec) && out->write_image(OIIO::TypeDesc::FLOAT, px.data()) && out->close();
}

// Fraction of pixels whose value differs by more than 1/255 in some channel between two images
// (printed: the closing notes quote it).
double differing_fraction(const fs::path& a, const fs::path& b);
double differing(const fs::path& a, const fs::path& b) {
  const double f = differing_fraction(a, b);
  std::printf("ink of %s vs %s: %.4f %% of pixels differ\n", b.filename().c_str(), a.filename().c_str(), 100 * f);
  return f;
}
double differing_fraction(const fs::path& a, const fs::path& b) {
  const Exr x = read_exr(a), y = read_exr(b);
  if (x.width == 0 || x.width != y.width || x.height != y.height || x.ch.size() != y.ch.size()) return 1.0;
  size_t n = 0;
  for (size_t i = 0; i < x.pixels(); ++i) {
    bool d = false;
    for (const auto& [name, plane] : x.ch) d = d || std::abs(plane[i] - y.ch.at(name)[i]) > 1.0f / 255;
    n += d;
  }
  return double(n) / x.pixels();
}

class CliRenderers : public ::testing::Test {
 protected:
  void SetUp() override {
    const fs::path samples = fs::path(inkwell::test::source_dir()) / "samples/gbuffers";
    m_sample = samples / "suzanne_trio_480x270.exr";
    m_camera = samples / "suzanne_trio_480x270.camera.json";
    m_exr = read_exr(m_sample);
    ASSERT_GT(m_exr.width, 0) << m_sample;
    auto cam = inkwell::gbuffer::load_camera_json(m_camera.string(), inkwell::gbuffer::CameraUse::Render);
    ASSERT_TRUE(cam.ok()) << cam.status().message();
    m_cam = *cam;
  }

  const Plane& ch(const std::string& pass) const { return m_exr.ch.at("ViewLayer." + pass); }
  bool background(size_t i) const { return ch("Depth.Z")[i] >= 1e9f; }
  /// The sample's planes, each pixel through f (Blender's depth and world normal in).
  Plane map(const std::function<float(size_t)>& f) const {
    Plane p(m_exr.pixels());
    for (size_t i = 0; i < p.size(); ++i) p[i] = f(i);
    return p;
  }
  /// Component k of the view-space normal at pixel i (+Z towards the viewer).
  float view_normal(size_t i, int k) const {
    const float n[3] = {ch("Normal.X")[i], ch("Normal.Y")[i], ch("Normal.Z")[i]};
    return float(m_cam.view[k][0] * n[0] + m_cam.view[k][1] * n[1] + m_cam.view[k][2] * n[2]);
  }
  double ray_length(size_t i) const {
    const double x = double(i % m_exr.width) + 0.5, y = double(i / m_exr.width) + 0.5;
    const double a = (x - m_cam.cx) / m_cam.fx, b = (y - m_cam.cy) / m_cam.fy;
    return std::sqrt(a * a + b * b + 1.0);
  }
  /// The sample without its id passes, in Blender's names: what a file without ids should ink as.
  fs::path blender_without_ids() const {
    Channels c;
    for (const auto& [name, plane] : m_exr.ch)
      if (name.find("Index") == std::string::npos) c.emplace_back(name, plane);
    const fs::path p = m_dir / "blender_no_ids.exr";
    EXPECT_TRUE(write_exr(p, m_exr, c));
    return p;
  }
  /// Ink of `file` (with the sample's camera and `args`) written to `out`; the CLI's stderr.
  std::string ink(const fs::path& file, const std::string& out, const std::string& args = "") const {
    auto r = run_cli("composite '" + file.string() + "' --camera '" + m_camera.string() + "' --output ink -o " + out +
                         " " + args,
                     m_dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.err;
  }

  inkwell::test::ScratchDir m_scratch;
  const fs::path m_dir = m_scratch.path();
  fs::path m_sample, m_camera;
  Exr m_exr;
  inkwell::gbuffer::Camera m_cam;
};

}  // namespace

// Nuke's names (rgba.*, depth.Z) beside the generic N.X/N.Y/N.Z: each plane is found on its
// own; depth.Z is ScanlineRender's 1/z (background 0), converted back and said.
TEST_F(CliRenderers, NukeInverseDepthBesideGenericNormals) {
  const fs::path ref = blender_without_ids();
  Channels c = {{"rgba.red", ch("Combined.R")},
                {"rgba.green", ch("Combined.G")},
                {"rgba.blue", ch("Combined.B")},
                {"rgba.alpha", ch("Combined.A")},
                {"N.X", ch("Normal.X")},
                {"N.Y", ch("Normal.Y")},
                {"N.Z", ch("Normal.Z")},
                {"depth.Z", map([&](size_t i) { return background(i) ? 0.0f : 1.0f / ch("Depth.Z")[i]; })}};
  ASSERT_TRUE(write_exr(m_dir / "nuke.exr", m_exr, c));
  auto r = run_cli("info nuke.exr", m_dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("depth <- depth.Z: nuke's depth; inverse depth"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("normal <- N.X, N.Y, N.Z: arnold's N (also redshift's, karma's, nuke's, generic's); space "
                       "not known from the name"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("depth (depth.Z) read as inverse depth"), std::string::npos) << r.out;

  ink(ref, "ref.exr");
  const std::string err = ink(m_dir / "nuke.exr", "nuke_ink.exr");
  EXPECT_NE(err.find("nuke.exr: depth (depth.Z) read as inverse depth, what nuke's depth holds"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("nuke.exr: the normal pass's name does not say its space; read as world space"),
            std::string::npos)
      << err;
  EXPECT_LE(differing(m_dir / "ref.exr", m_dir / "nuke_ink.exr"), 0.0005);
}

// The same 1/z under a name that documents planar depth: the values give it away (background 0,
// every value in [0, 1]), so it is read as inverse, and the guess is a warning.
TEST_F(CliRenderers, InverseDepthUnderAPlanarNameIsGuessedAndSaid) {
  const fs::path ref = blender_without_ids();
  Channels c;
  for (const auto& [name, plane] : m_exr.ch) {
    if (name.find("Index") != std::string::npos) continue;
    if (name == "ViewLayer.Depth.Z") {
      const Plane& z = plane;  // a structured binding cannot be captured in C++17
      c.emplace_back(name, map([&](size_t i) { return background(i) ? 0.0f : 1.0f / z[i]; }));
    } else {
      c.emplace_back(name, plane);
    }
  }
  ASSERT_TRUE(write_exr(m_dir / "inv.exr", m_exr, c));
  ink(ref, "ref.exr");
  const std::string err = ink(m_dir / "inv.exr", "inv_ink.exr");
  EXPECT_NE(err.find("inv.exr: depth holds values in [0, 1] with background 0, which planar depth cannot "
                     "be: read as inverse depth 1/z"),
            std::string::npos)
      << err;
  EXPECT_LE(differing(m_dir / "ref.exr", m_dir / "inv_ink.exr"), 0.0005);
  // Told it is planar, it is read as it is: the lines are not the same.
  ink(m_dir / "inv.exr", "as_is.exr", "--set read.depth=planar");
  EXPECT_GT(differing(m_dir / "ref.exr", m_dir / "as_is.exr"), 0.001);
}

// Arnold's names with Z as the ray distance (its AOV setting) and ids in ID/matID:
// read.depth=ray_distance converts it with the camera.
TEST_F(CliRenderers, ArnoldRayDistanceAndMaterialIds) {
  Channels c = {{"R", ch("Combined.R")},  {"G", ch("Combined.G")},  {"B", ch("Combined.B")},
                {"A", ch("Combined.A")},  {"N.X", ch("Normal.X")},  {"N.Y", ch("Normal.Y")},
                {"N.Z", ch("Normal.Z")},  {"ID", ch("IndexOB.X")}, {"matID", ch("IndexMA.X")},
                {"Z", map([&](size_t i) { return background(i) ? 1e30f : float(ch("Depth.Z")[i] * ray_length(i)); })}};
  ASSERT_TRUE(write_exr(m_dir / "arnold.exr", m_exr, c));
  ink(m_sample, "ref.exr");
  const std::string err = ink(m_dir / "arnold.exr", "arnold_ink.exr", "--preset arnold --set read.depth=ray_distance");
  EXPECT_EQ(err, "");  // nothing guessed: the preset and the convention were given
  EXPECT_LE(differing(m_dir / "ref.exr", m_dir / "arnold_ink.exr"), 0.0005);
  auto r = run_cli("composite arnold.exr --set read.depth=ray_distance -o x.png", m_dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("read.depth=ray_distance needs the camera's intrinsics"), std::string::npos) << r.err;
}

// V-Ray's render elements: view-space VRayNormals, VRayZDepth as a ramp from white at zdepth
// min to black at zdepth max (the background clamped to black), VRayRenderID and VRayMtlID.
TEST_F(CliRenderers, VRayViewNormalsAndNormalizedDepth) {
  float nearest = 1e30f, farthest = 0;
  for (size_t i = 0; i < m_exr.pixels(); ++i) {
    if (background(i)) continue;
    nearest = std::min(nearest, ch("Depth.Z")[i]);
    farthest = std::max(farthest, ch("Depth.Z")[i]);
  }
  const double zmin = 0.5 * nearest, zmax = 1.5 * farthest;
  Channels c = {{"R", ch("Combined.R")},
                {"G", ch("Combined.G")},
                {"B", ch("Combined.B")},
                {"A", ch("Combined.A")},
                {"VRayNormals.R", map([&](size_t i) { return view_normal(i, 0); })},
                {"VRayNormals.G", map([&](size_t i) { return view_normal(i, 1); })},
                {"VRayNormals.B", map([&](size_t i) { return view_normal(i, 2); })},
                {"VRayZDepth.R",
                 map([&](size_t i) { return background(i) ? 0.0f : float((ch("Depth.Z")[i] - zmax) / (zmin - zmax)); })},
                {"VRayRenderID", ch("IndexOB.X")},
                {"VRayMtlID", ch("IndexMA.X")}};
  ASSERT_TRUE(write_exr(m_dir / "vray.exr", m_exr, c));
  auto r = run_cli("composite vray.exr -o x.png", m_dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("depth (VRayZDepth.R) is vray's VRayZDepth, a 0-1 ramp between two depths the file does not "
                       "give"),
            std::string::npos)
      << r.err;
  ink(m_sample, "ref.exr");
  const std::string err = ink(m_dir / "vray.exr", "vray_ink.exr",
                              "--set read.depth=normalized --set read.depth_at_0=" + std::to_string(zmax) +
                                  " --set read.depth_at_1=" + std::to_string(zmin));
  EXPECT_EQ(err, "");
  EXPECT_LE(differing(m_dir / "ref.exr", m_dir / "vray_ink.exr"), 0.0005);
}

// RenderMan's Ci, Nn (camera space, +Z away from the viewer) and z (planar).
TEST_F(CliRenderers, RenderManLeftHandedCameraSpaceNormals) {
  const fs::path ref = blender_without_ids();
  Channels c = {{"Ci.r", ch("Combined.R")},
                {"Ci.g", ch("Combined.G")},
                {"Ci.b", ch("Combined.B")},
                {"Nn.x", map([&](size_t i) { return view_normal(i, 0); })},
                {"Nn.y", map([&](size_t i) { return view_normal(i, 1); })},
                {"Nn.z", map([&](size_t i) { return -view_normal(i, 2); })},
                {"z", ch("Depth.Z")}};
  ASSERT_TRUE(write_exr(m_dir / "prman.exr", m_exr, c));
  ink(ref, "ref.exr");
  const std::string err = ink(m_dir / "prman.exr", "prman_ink.exr");
  EXPECT_EQ(err, "");
  EXPECT_LE(differing(m_dir / "ref.exr", m_dir / "prman_ink.exr"), 0.0005);
}

// No depth pass, only the surface positions: Arnold's world-space P through the camera's view,
// a camera-space Pcam as it is; (0, 0, 0) where nothing was hit.
TEST_F(CliRenderers, DepthFromWorldAndCameraSpacePositions) {
  // Camera-space position of pixel i (camera.json's note: x = (col+0.5-cx)/fx*d, y = -(row+0.5-cy)/fy*d, z = -d).
  auto camera_space = [&](size_t i, int k) -> float {
    if (background(i)) return 0.0f;
    const double d = ch("Depth.Z")[i];
    const double col = double(i % m_exr.width) + 0.5, row = double(i / m_exr.width) + 0.5;
    const double p[3] = {(col - m_cam.cx) / m_cam.fx * d, -(row - m_cam.cy) / m_cam.fy * d, -d};
    return float(p[k]);
  };
  // World = R^T (p - t) for view = [R | t].
  auto world = [&](size_t i, int k) -> float {
    if (background(i)) return 0.0f;
    double w = 0;
    for (int r = 0; r < 3; ++r) w += m_cam.view[r][k] * (camera_space(i, r) - m_cam.view[r][3]);
    return float(w);
  };
  Channels base = {{"R", ch("Combined.R")}, {"G", ch("Combined.G")},  {"B", ch("Combined.B")},
                   {"A", ch("Combined.A")}, {"N.X", ch("Normal.X")},  {"N.Y", ch("Normal.Y")},
                   {"N.Z", ch("Normal.Z")}, {"ID", ch("IndexOB.X")}, {"matID", ch("IndexMA.X")}};
  Channels p = base, pcam = base;
  for (int k = 0; k < 3; ++k) {
    const std::string axis = std::string(1, "XYZ"[k]);
    p.emplace_back("P." + axis, map([&](size_t i) { return world(i, k); }));
    pcam.emplace_back("Pcam." + axis, map([&](size_t i) { return camera_space(i, k); }));
  }
  ASSERT_TRUE(write_exr(m_dir / "p.exr", m_exr, p));
  ASSERT_TRUE(write_exr(m_dir / "pcam.exr", m_exr, pcam));
  ink(m_sample, "ref.exr");
  ink(m_dir / "p.exr", "p_ink.exr", "--preset arnold --set read.depth=position");
  EXPECT_LE(differing(m_dir / "ref.exr", m_dir / "p_ink.exr"), 0.0005);
  ink(m_dir / "pcam.exr", "pcam_ink.exr", "--preset arnold --set read.depth=camera_position");
  EXPECT_LE(differing(m_dir / "ref.exr", m_dir / "pcam_ink.exr"), 0.0005);
  // Named with --ch; a file without any position pass says what was looked for.
  ink(m_dir / "pcam.exr", "named.exr", "--preset arnold --ch depth=Pcam --set read.depth=camera_position");
  EXPECT_LE(differing(m_dir / "ref.exr", m_dir / "named.exr"), 0.0005);
  auto r = run_cli("composite '" + m_sample.string() + "' --set read.depth=position -o x.png", m_dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("read.depth=position: no position pass (looked for Position, P, __Pworld, Pworld, Pcam"),
            std::string::npos)
      << r.err;
}
