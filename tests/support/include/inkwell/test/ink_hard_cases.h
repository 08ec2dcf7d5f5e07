// The ink detector's hard inputs, one table for every backend: tests/filters runs it through
// detect_ink (clean masks or a clean Input error), tests/gl_ink through gl::detect_ink against
// detect_ink (0 differing line pixels), tests/stability with its analytic expectations on top.
// Each G-buffer is prepared as the reader leaves it: finalize_gbuffer marks non-finite and >= 1e9
// depth as background and replaces NaN / Inf by 0 (a normal with a bad component becomes the
// zero vector).
#pragma once

#include <inkwell/filters/ink.h>
#include <inkwell/gbuffer/gbuffer.h>
#include <inkwell/test/filters_test_util.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace inkwell::test {

/// One row: a name for traces, the G-buffer, and the parameters it runs with (runners vary the
/// kernel and the format over every value, for_each_kernel_and_format).
struct InkHardCase {
  std::string name;
  gbuffer::GBuffer gb;
  filters::InkParams params;
  /// A clean Input error starting "ink: " is a right answer too (1/z or its second difference
  /// overflows float). Both backends must then fail alike.
  bool input_error_ok = false;
};

/// The table's groups; each backend has one test per group, named after it.
enum class InkHard {
  BackgroundDepthLargeInfiniteOrNaN,
  AllBackgroundAndAllSurface,
  HalfFloatNormalsLongerThanOne,
  ZeroNaNAndUnnormalizedNormals,
  DegenerateSizes,
  ExtremeFiniteDepths,
  GrazingPlanes,
  BorderAndIds,
};

inline const std::vector<filters::GBufferFormat>& all_formats() {
  static const std::vector<filters::GBufferFormat> formats = {
      filters::GBufferFormat::Float32, filters::GBufferFormat::Rgba16, filters::GBufferFormat::Rgba8};
  return formats;
}

/// `run(p)` for `base` at every kernel x format.
template <class Run>
void for_each_kernel_and_format(const filters::InkParams& base, Run&& run) {
  for (filters::KernelKind kind : all_kinds())
    for (filters::GBufferFormat format : all_formats()) {
      filters::InkParams p = base;
      p.kernel = kind;
      p.format = format;
      run(p);
    }
}

/// "<what> <kernel> <format>", the trace of one setting.
inline std::string setting_label(const std::string& what, const filters::InkParams& p) {
  return what + " " + filters::to_string(p.kernel) + " " + filters::to_string(p.format);
}

/// As the reader leaves it: sizes checked, valid from depth, NaN / Inf replaced.
inline gbuffer::GBuffer finalized(int w, int h, PlaneF depth, PlaneF normal) {
  gbuffer::GBuffer gb;
  gb.width = w;
  gb.height = h;
  if (!depth.empty()) gb.planes[gbuffer::kDepth] = std::move(depth);
  if (!normal.empty()) gb.planes[gbuffer::kNormal] = std::move(normal);
  const Status s = gbuffer::finalize_gbuffer(gb);
  EXPECT_TRUE(s.ok()) << s.message();
  return gb;
}

/// Normals (0,0,1) left of column w/2, (1,0,0) from it on: a 90 deg crease.
inline PlaneF quarter_turn_normals(int w, int h) {
  PlaneF n = constant_normals(w, h, 0, 0, 1);
  for (int y = 0; y < h; ++y)
    for (int x = w / 2; x < w; ++x) n.at(x, y, 0) = 1.f, n.at(x, y, 2) = 0.f;
  return n;
}

/// A 20x16 surface, depth 2 on the left half, 2.4 on the right, quarter_turn_normals, with a
/// 6x6 hole of background `bg` in the middle (normals 0 there, NaN where bg is NaN).
inline gbuffer::GBuffer background_hole(float bg) {
  const int w = 20, h = 16;
  PlaneF depth(w, h, 1, 2.f), normal = quarter_turn_normals(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = w / 2; x < w; ++x) depth.at(x, y) = 2.4f;
  for (int y = 5; y < 11; ++y)
    for (int x = 7; x < 13; ++x) {
      depth.at(x, y) = bg;
      for (int c = 0; c < 3; ++c) normal.at(x, y, c) = std::isnan(bg) ? std::numeric_limits<float>::quiet_NaN() : 0.f;
    }
  return finalized(w, h, depth, normal);
}

/// 16x8 at depth 3: (0,0,1) on the left half, every component 0.5774 rounded to half
/// (0.57763671875, so N.N = 1.00098 > 1) on the right. The angle is 54.74 deg whatever the length.
inline gbuffer::GBuffer half_float_normals() {
  const int w = 16, h = 8;
  const float c = round_to_half(0.5774f);
  PlaneF normal = constant_normals(w, h, 0, 0, 1);
  for (int y = 0; y < h; ++y)
    for (int x = w / 2; x < w; ++x)
      for (int k = 0; k < 3; ++k) normal.at(x, y, k) = c;
  return finalized(w, h, PlaneF(w, h, 1, 3.f), normal);
}

/// 16x8 at depth 3 with quarter_turn_normals scaled by `scale`; `broken`: column 3 zero and
/// column 11 with a NaN component (the reader zeroes the whole vector).
inline gbuffer::GBuffer turn_normals(float scale, bool broken) {
  const int w = 16, h = 8;
  PlaneF normal = quarter_turn_normals(w, h);
  for (float& v : normal.data) v *= scale;
  if (broken)
    for (int y = 0; y < h; ++y) {
      for (int k = 0; k < 3; ++k) normal.at(3, y, k) = 0.f;
      normal.at(11, y, 1) = std::numeric_limits<float>::quiet_NaN();
    }
  return finalized(w, h, PlaneF(w, h, 1, 3.f), normal);
}

/// An OpenEXR test image as both the depth (first channel) and the normal plane (first three
/// channels, a single one repeated): with the default parameters and with the crease off (normals
/// that overflow the filter must not hide the depth path's behaviour).
inline std::vector<InkHardCase> image_as_planes(const std::string& name, const PlaneF& src) {
  const int w = src.width, h = src.height, c = src.channels;
  PlaneF depth(w, h, 1), normal(w, h, 3);
  for (size_t p = 0; p < src.pixel_count(); ++p) {
    depth.data[p] = src.data[p * c];
    for (int k = 0; k < 3; ++k) normal.data[p * 3 + k] = src.data[p * c + (c >= 3 ? k : 0)];
  }
  filters::InkParams no_crease;
  no_crease.crease = false;
  const gbuffer::GBuffer gb = finalized(w, h, depth, normal);
  return {{name, gb, {}, true}, {name + " (no crease)", gb, no_crease, true}};
}

/// The rows of one group.
inline std::vector<InkHardCase> ink_hard_cases(InkHard group) {
  std::vector<InkHardCase> rows;
  switch (group) {
    case InkHard::BackgroundDepthLargeInfiniteOrNaN:
      for (float bg : {1e10f, 1e30f, std::numeric_limits<float>::max(), std::numeric_limits<float>::infinity(),
                       -std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN()})
        rows.push_back({"background " + std::to_string(bg), background_hole(bg), {}, false});
      break;
    case InkHard::AllBackgroundAndAllSurface:
      rows.push_back({"all background", finalized(12, 9, PlaneF(12, 9, 1, 1e10f), PlaneF(12, 9, 3, 0.f)), {}, false});
      rows.push_back({"flat", finalized(12, 9, PlaneF(12, 9, 1, 3.f), constant_normals(12, 9, 0, 0, 1)), {}, false});
      break;
    case InkHard::HalfFloatNormalsLongerThanOne:
      rows.push_back({"half normals", half_float_normals(), {}, false});
      for (float deg : {50.f, 60.f}) {  // a crease at 50, none at 60
        filters::InkParams p;
        p.crease_deg = deg;
        p.crease_span_px = 1;
        rows.push_back({"half normals " + std::to_string(deg), half_float_normals(), p, false});
      }
      break;
    case InkHard::ZeroNaNAndUnnormalizedNormals:
      rows.push_back({"zero / NaN normals", turn_normals(1.f, true), {}, false});
      rows.push_back({"length-3 normals", turn_normals(3.f, false), {}, false});
      break;
    case InkHard::DegenerateSizes:
      // A depth step (1 | 1.5 | 3) and a 90 deg normal step along the long axis, background at
      // the far end. The derivative needs no neighbour beyond the image.
      for (auto [w, h] : {std::pair{1, 1}, std::pair{1, 9}, std::pair{9, 1}, std::pair{2, 1}, std::pair{1, 2},
                          std::pair{1, 40}, std::pair{40, 1}}) {
        const int len = std::max(w, h);
        PlaneF depth(w, h, 1, 1.f), normal = constant_normals(w, h, 0, 0, 1);
        for (int i = len / 2; i < len && len > 1; ++i) {
          const int x = w > 1 ? i : 0, y = w > 1 ? 0 : i;
          depth.at(x, y) = i > 3 * len / 4 ? 3.f : 1.5f;
          normal.at(x, y, 0) = 1.f;
          normal.at(x, y, 2) = 0.f;
        }
        if (len > 3) depth.at(w - 1, h - 1) = 1e10f;
        rows.push_back({std::to_string(w) + "x" + std::to_string(h), finalized(w, h, depth, normal), {}, false});
      }
      break;
    case InkHard::ExtremeFiniteDepths:
      // Every valid depth tiny (1e-30) or huge (1e8 .. 9e8), 8x8, a step at column 4.
      for (auto [a, b] : {std::pair{1e-30f, 2e-30f}, std::pair{1e-38f, 1.f}, std::pair{1e8f, 9e8f}}) {
        PlaneF depth(8, 8, 1, a);
        for (int y = 0; y < 8; ++y)
          for (int x = 4; x < 8; ++x) depth.at(x, y) = b;
        rows.push_back({"depth " + std::to_string(a) + " | " + std::to_string(b),
                        finalized(8, 8, depth, constant_normals(8, 8, 0, 0, 1)), {}, true});
      }
      break;
    case InkHard::GrazingPlanes: {
      // A ground plane seen at a grazing angle (exact perspective depth, 64x48, f = 40): D2(1/z)
      // is 0 up to rounding on the plane. At tilt 0.02 the top rows see it behind the camera
      // (negative depth): the packed formats refuse that with a clean Input error.
      const int w = 64, h = 48;
      const gbuffer::Intrinsics k{40.0, 40.0, w / 2.0, h / 2.0};
      for (const double tilt : {0.02, 0.2, 0.9}) {
        const double ny = std::cos(tilt), nz = std::sin(tilt);
        gbuffer::GBuffer gb =
            finalized(w, h, perspective_plane_depth(w, h, k, 0, ny, nz, -1.5), constant_normals(w, h, 0, ny, nz));
        gb.intrinsics = k;
        gb.normal_space = gbuffer::NormalSpace::View;
        rows.push_back({"grazing plane tilt " + std::to_string(tilt), std::move(gb), {}, true});
      }
      break;
    }
    case InkHard::BorderAndIds: {
      // The lip of an open tube (border: depth 1 | 2) and id steps (material, object) with depth
      // ordering; then the ids alone, without a depth plane; then a plane's rim (border or not).
      const int w = 16, h = 12;
      PlaneF depth(w, h, 1, 1.f), object(w, h, 1, 5.f), material(w, h, 1, 1.f);
      for (int y = 0; y < h; ++y)
        for (int x = 8; x < w; ++x) depth.at(x, y) = 2.f;
      for (int y = 6; y < h; ++y)
        for (int x = 0; x < w; ++x) material.at(x, y) = 2.f, object.at(x, y) = x < 4 ? 6.f : 5.f;
      gbuffer::GBuffer gb = finalized(w, h, depth, constant_normals(w, h, 0, 0, 1));
      gb.planes[gbuffer::kObjectId] = object;
      gb.planes[gbuffer::kMaterialId] = material;
      gb.intrinsics = {16.0, 16.0, w / 2.0, h / 2.0};
      gb.normal_space = gbuffer::NormalSpace::View;
      rows.push_back({"tube lip with ids", gb, {}, false});
      gb.planes.erase(gbuffer::kDepth);
      const filters::InkParams ids = ink_only({filters::EdgeType::Material, filters::EdgeType::Object});
      rows.push_back({"ids without depth", gb, ids, false});
      // Planes ending against the background (right of column 40), one object: at tilt 0.2 the
      // plane is seen at a grazing angle and its rim is a border, at 0.9 it is not.
      const int pw = 64, ph = 48;
      const gbuffer::Intrinsics pk{40.0, 40.0, pw / 2.0, ph / 2.0};
      for (const double tilt : {0.2, 0.9}) {
        const double ny = std::cos(tilt), nz = std::sin(tilt);
        PlaneF plane = perspective_plane_depth(pw, ph, pk, 0, ny, nz, -1.5);
        for (int y = 0; y < ph; ++y)
          for (int x = 40; x < pw; ++x) plane.at(x, y) = 1e10f;
        gbuffer::GBuffer rim = finalized(pw, ph, plane, constant_normals(pw, ph, 0, ny, nz));
        rim.planes[gbuffer::kObjectId] = PlaneF(pw, ph, 1, 3.f);
        rim.intrinsics = pk;
        rim.normal_space = gbuffer::NormalSpace::View;
        rows.push_back({"plane rim against the background, tilt " + std::to_string(tilt), std::move(rim), {}, true});
      }
      break;
    }
  }
  return rows;
}

}  // namespace inkwell::test
