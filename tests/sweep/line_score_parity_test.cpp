// score_lines + read_line_image against the reference scorer, shared/tools/ink_score.py
// (OpenCV's ximgproc.thinning and distanceTransform): both score the same PNG files and
// must agree to 1e-3 in f1/precision/recall and exactly in skeleton pixel counts.
// Inputs: synthetic strokes, Freestyle's line drawings against shifted/eroded copies of
// themselves, and inkwell's own ink output against Freestyle.
#include <inkwell/filters/line_score.h>
#include <inkwell/gbuffer/exr_io.h>
#include <inkwell/gbuffer/image_read.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <random>

#include <inkwell/test/shared_data.h>

namespace fs = std::filesystem;
using inkwell::PlaneF;
using inkwell::filters::LineScore;

namespace {

const char* kPython = "/usr/bin/python3";

std::string script_path() { return (fs::path(inkwell::test::shared_data_dir()) / ".." / "tools" / "ink_score.py").string(); }

/// Empty when the reference scorer can run here, else why not.
std::string scorer_missing() {
  if (!fs::exists(kPython)) return std::string(kPython) + " not found";
  if (!fs::exists(script_path())) return script_path() + " not found";
  const std::string probe = std::string(kPython) + " -c 'import cv2, numpy; cv2.ximgproc.thinning' >/dev/null 2>&1";
  if (std::system(probe.c_str()) != 0) return "python3-opencv with cv2.ximgproc is not installed (scripts/setup.sh)";
  return "";
}

#define REQUIRE_SCORER()                                                              \
  do {                                                                                \
    const std::string why = scorer_missing();                                         \
    if (!why.empty()) {                                                               \
      if (inkwell::test::running_under_ci()) FAIL() << "CI=true but " << why;        \
      GTEST_SKIP() << why;                                                            \
    }                                                                                 \
  } while (0)

struct Scores {
  LineScore script, ours;
};

fs::path temp_dir() {
  fs::path d = fs::temp_directory_path() / ("inkwell-score-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

LineScore run_script(const std::string& a, const std::string& b, double tol) {
  const std::string cmd = std::string(kPython) + " '" + script_path() + "' '" + a + "' '" + b + "' --tol " +
                          std::to_string(tol) + " --json";
  std::string out;
  if (FILE* f = ::popen(cmd.c_str(), "r")) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, f)) out += buf;
    EXPECT_EQ(::pclose(f), 0) << cmd;
  }
  LineScore s;
  const auto j = nlohmann::json::parse(out, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << cmd << " said: " << out;
  if (j.is_discarded()) return s;
  s.f1 = j.at("f1");
  s.precision = j.at("precision");
  s.recall = j.at("recall");
  s.ours_px = j.at("ours_px");
  s.ref_px = j.at("ref_px");
  return s;
}

/// Score files a (ours) and b (reference) both ways and expect agreement.
Scores compare(const std::string& a, const std::string& b, double tol = 2) {
  Scores s;
  s.script = run_script(a, b, tol);
  auto pa = inkwell::gbuffer::read_line_image(a);
  auto pb = inkwell::gbuffer::read_line_image(b);
  EXPECT_TRUE(pa.ok()) << pa.status().message();
  EXPECT_TRUE(pb.ok()) << pb.status().message();
  if (!pa || !pb) return s;
  inkwell::filters::LineScoreParams p;
  p.tolerance_px = static_cast<float>(tol);
  EXPECT_TRUE(inkwell::filters::score_lines(*pa, *pb, s.ours, p).ok());
  EXPECT_NEAR(s.ours.f1, s.script.f1, 1e-3) << a << " vs " << b;
  EXPECT_NEAR(s.ours.precision, s.script.precision, 1e-3) << a << " vs " << b;
  EXPECT_NEAR(s.ours.recall, s.script.recall, 1e-3) << a << " vs " << b;
  EXPECT_EQ(s.ours.ours_px, s.script.ours_px) << a << " vs " << b;
  EXPECT_EQ(s.ours.ref_px, s.script.ref_px) << a << " vs " << b;
  std::printf("[parity] %s vs %s tol %g: script f1 %.6f p %.6f r %.6f px %zu/%zu | ours f1 %.6f p %.6f r %.6f px %zu/%zu\n",
              fs::path(a).filename().c_str(), fs::path(b).filename().c_str(), tol, s.script.f1, s.script.precision,
              s.script.recall, s.script.ours_px, s.script.ref_px, s.ours.f1, s.ours.precision, s.ours.recall,
              s.ours.ours_px, s.ours.ref_px);
  return s;
}

/// `src` moved by (dx, dy) (vacated pixels 0) and, when `erode`, shrunk by a 3x3 minimum.
PlaneF shifted(const PlaneF& src, int dx, int dy, bool erode) {
  PlaneF out(src.width, src.height, 1, 0.0f);
  for (int y = 0; y < src.height; ++y)
    for (int x = 0; x < src.width; ++x) {
      const int sx = x - dx, sy = y - dy;
      if (sx < 0 || sy < 0 || sx >= src.width || sy >= src.height) continue;
      float v = src.at(sx, sy);
      if (erode)
        for (int j = -1; j <= 1; ++j)
          for (int i = -1; i <= 1; ++i) {
            const int u = std::clamp(sx + i, 0, src.width - 1), w = std::clamp(sy + j, 0, src.height - 1);
            v = std::min(v, src.at(u, w));
          }
      out.at(x, y) = v;
    }
  return out;
}

/// Random thick strokes and discs (anti-aliased edges, so the 0.5 level matters).
PlaneF strokes(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> ux(0, static_cast<float>(w)), uy(0, static_cast<float>(h)), ur(0.5f, 4.5f);
  PlaneF p(w, h, 1, 0.0f);
  for (int k = 0; k < 25; ++k) {
    const float x0 = ux(rng), y0 = uy(rng), x1 = ux(rng), y1 = uy(rng), r = ur(rng);
    const bool disc = k % 5 == 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        float d;
        if (disc) {
          d = std::hypot(x - x0, y - y0) - 3 * r;
        } else {
          const float vx = x1 - x0, vy = y1 - y0, t = std::clamp(((x - x0) * vx + (y - y0) * vy) / (vx * vx + vy * vy), 0.f, 1.f);
          d = std::hypot(x - (x0 + t * vx), y - (y0 + t * vy)) - r;
        }
        p.at(x, y) = std::max(p.at(x, y), std::clamp(0.5f - d, 0.f, 1.f));
      }
  }
  return p;
}

std::string write_grey(const fs::path& dir, const std::string& name, const PlaneF& p) {
  const std::string path = (dir / name).string();
  EXPECT_TRUE(inkwell::gbuffer::write_image(path, p).ok()) << path;
  return path;
}

}  // namespace

TEST(LineScoreParity, SyntheticStrokesAgreeWithInkScore) {
  REQUIRE_SCORER();
  const fs::path dir = temp_dir();
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const PlaneF a = strokes(320, 200, seed);
    const PlaneF b = seed % 2 ? shifted(a, 2, 1, false) : strokes(320, 200, seed + 100);
    const std::string pa = write_grey(dir, "a" + std::to_string(seed) + ".png", a);
    const std::string pb = write_grey(dir, "b" + std::to_string(seed) + ".png", b);
    compare(pa, pb);
    if (seed == 1) {
      compare(pa, pb, 1);
      compare(pa, pb, 3);
    }
  }
  fs::remove_all(dir);
}

TEST(LineScoreParity, FreestyleAgainstShiftedAndErodedCopies) {
  REQUIRE_SCORER();
  const fs::path dir = temp_dir();
  for (const char* scene : {"bunny", "mechanical", "suzanne_trio"}) {
    INKWELL_REQUIRE_SHARED(ref, std::string("scenes/") + scene + "/freestyle.png");
    auto lines = inkwell::gbuffer::read_line_image(ref);
    ASSERT_TRUE(lines.ok()) << lines.status().message();
    const std::string moved = write_grey(dir, std::string(scene) + "_moved.png", shifted(*lines, 2, 1, false));
    const std::string eroded = write_grey(dir, std::string(scene) + "_eroded.png", shifted(*lines, 1, 2, true));
    compare(moved, ref);
    compare(eroded, ref);
    compare(ref, eroded);
  }
  fs::remove_all(dir);
}

TEST(LineScoreParity, InkwellOutputAgainstFreestyle) {
  REQUIRE_SCORER();
  INKWELL_REQUIRE_SHARED(exr, "scenes/bunny/gbuffer.exr");
  INKWELL_REQUIRE_SHARED(camera, "scenes/bunny/camera.json");
  INKWELL_REQUIRE_SHARED(ref, "scenes/bunny/freestyle.png");
  const fs::path dir = temp_dir();
  const std::string out = (dir / "bunny_ink.png").string();
  const std::string cmd = "'" + inkwell::test::cli_path() + "' composite '" + exr + "' --camera '" + camera + "' -o '" +
                          out + "' --output ink >/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const Scores s = compare(out, ref);
  EXPECT_GT(s.ours.ours_px, 0u);
  fs::remove_all(dir);
}
