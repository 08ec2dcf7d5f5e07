// gl::render_fur accuracy against time: the sample bunny (samples/scenes/bunny.json, in the
// repository) at 960x540 and 1920x1080, shells 4..64 with fins off and on, against the strands
// the shell and fin textures are slices of, drawn as geometry (gl::render_fur_reference, 4x4
// samples per pixel). Per row: image error of the colour composited over white (RMSE and SSIM
// of luminance, 11x11 Gaussian window, sigma 1.5, over the reference's bounding box), coverage
// error (mean |alpha - alpha_ref| over pixels either covers), RMSE in the silhouette band (pixels
// within 2 px of one whose reference coverage is partial, 0.02..0.98: where the fur meets the
// background), and time (median of 3 after a warm-up; draws only, then the whole call, whose
// textures the warm-up made: reused, as in every frame of a sequence after the first; the
// texture time of the warm-up is its own column). RMSE_128: against 128 shells with fins (how
// far the shell count alone is from converged). In the same run: the fill-rate floor
// (blend_fill_floor: shells full-screen blended layers of a constant colour) and the ratio of the
// shell loop's draw time to it, and the reference's own time; where the ink of the fur's G-buffer
// goes: the distance of its outline to the strand tips' (and the bare skin's, for scale). --csv FILE also writes the rows for
// the plot (bench/plot_fur.py); --picture FILE.png the default pass (16 shells + fins) beside the
// strand reference at 960x540, over white, sRGB. Prints figures only; nothing is asserted (STYLE.md §7).
#include <inkwell/gl/fur_pass.h>
#include <inkwell/gl/fur_reference.h>
#include <inkwell/gbuffer/exr_io.h>

#include "bench_sample.h"
#include "bench_util.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <utility>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

namespace gl = inkwell::gl;
namespace gbuffer = inkwell::gbuffer;
namespace scene = inkwell::scene;

using inkwell::bench::median;

// Luminance of the colour composited over white, and alpha.
void composite(const inkwell::PlaneF& c, cv::Mat& lum, cv::Mat& alpha) {
  lum.create(c.height, c.width, CV_64F);
  alpha.create(c.height, c.width, CV_64F);
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) {
      const float* p = &c.data[(static_cast<size_t>(y) * c.width + x) * 4];
      const double a = p[3], r = p[0] + (1 - a), g = p[1] + (1 - a), b = p[2] + (1 - a);
      lum.at<double>(y, x) = 0.2126 * r + 0.7152 * g + 0.0722 * b;
      alpha.at<double>(y, x) = a;
    }
}

double ssim(const cv::Mat& a, const cv::Mat& b, const cv::Rect& roi) {
  const double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
  cv::Mat mu_a, mu_b, aa, bb, ab;
  const cv::Size k(11, 11);
  cv::GaussianBlur(a, mu_a, k, 1.5);
  cv::GaussianBlur(b, mu_b, k, 1.5);
  cv::GaussianBlur(a.mul(a), aa, k, 1.5);
  cv::GaussianBlur(b.mul(b), bb, k, 1.5);
  cv::GaussianBlur(a.mul(b), ab, k, 1.5);
  cv::Mat va = aa - mu_a.mul(mu_a), vb = bb - mu_b.mul(mu_b), cov = ab - mu_a.mul(mu_b);
  cv::Mat num = (2 * mu_a.mul(mu_b) + c1).mul(2 * cov + c2);
  cv::Mat den = (mu_a.mul(mu_a) + mu_b.mul(mu_b) + c1).mul(va + vb + c2);
  cv::Mat map = num / den;
  return cv::mean(map(roi))[0];
}

struct Errors {
  double rmse = 0, ssim = 0, coverage = 0, silhouette_rmse = 0;
};

// Pixels within 2 px of one whose reference coverage is partial (the fuzzy outline).
cv::Mat silhouette_band(const cv::Mat& alpha_ref) {
  cv::Mat partial = (alpha_ref > 0.02) & (alpha_ref < 0.98), band;
  cv::dilate(partial, band, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
  return band;
}

Errors compare(const inkwell::PlaneF& test, const inkwell::PlaneF& ref) {
  cv::Mat lt, at, lr, ar;
  composite(test, lt, at);
  composite(ref, lr, ar);
  int x0 = ref.width, y0 = ref.height, x1 = -1, y1 = -1;
  const cv::Mat band = silhouette_band(ar);
  double se = 0, ce = 0, se_band = 0;
  size_t n = 0, n_band = 0;
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x) {
      const double a = ar.at<double>(y, x), b = at.at<double>(y, x);
      if (a > 0) x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
      if (a <= 0 && b <= 0) continue;
      const double d = lt.at<double>(y, x) - lr.at<double>(y, x);
      se += d * d;
      ce += std::abs(a - b);
      ++n;
      if (band.at<unsigned char>(y, x)) {
        se_band += d * d;
        ++n_band;
      }
    }
  Errors e;
  if (n == 0 || x1 < 0) return e;
  e.rmse = std::sqrt(se / n);
  e.coverage = ce / n;
  e.silhouette_rmse = n_band ? std::sqrt(se_band / n_band) : 0;
  e.ssim = ssim(lt, lr, cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1));
  return e;
}

// Outline pixels of a mask: set, with a 4-neighbour unset or off the image.
cv::Mat outline(const cv::Mat& mask) {
  cv::Mat inner;
  cv::erode(mask, inner, cv::getStructuringElement(cv::MORPH_CROSS, cv::Size(3, 3)), cv::Point(-1, -1), 1,
            cv::BORDER_CONSTANT, 0);
  return mask & ~inner;
}

// Mean and 95th percentile distance (px) from each outline pixel of `mask` to the nearest one of
// `ref`'s outline.
std::pair<double, double> outline_distance(const cv::Mat& mask, const cv::Mat& ref) {
  cv::Mat not_ref = ~outline(ref), dist;
  cv::distanceTransform(not_ref, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  std::vector<double> d;
  const cv::Mat o = outline(mask);
  for (int y = 0; y < o.rows; ++y)
    for (int x = 0; x < o.cols; ++x)
      if (o.at<unsigned char>(y, x)) d.push_back(dist.at<float>(y, x));
  if (d.empty()) return {0, 0};
  std::sort(d.begin(), d.end());
  double sum = 0;
  for (double v : d) sum += v;
  return {sum / d.size(), d[d.size() * 95 / 100]};
}

cv::Mat mask_of(const inkwell::Mask& m) {
  cv::Mat out(m.height, m.width, CV_8U);
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) out.at<unsigned char>(y, x) = m.at(x, y) ? 255 : 0;
  return out;
}

// a and b (premultiplied linear RGBA, same height) over white, side by side, opaque: what
// gbuffer::write_image then encodes to sRGB.
inkwell::PlaneF side_by_side_over_white(const inkwell::PlaneF& a, const inkwell::PlaneF& b) {
  inkwell::PlaneF out(a.width + b.width, a.height, 4);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const inkwell::PlaneF& src = x < a.width ? a : b;
      const float* p = &src.data[(static_cast<size_t>(y) * src.width + (x < a.width ? x : x - a.width)) * 4];
      float* o = &out.data[(static_cast<size_t>(y) * out.width + x) * 4];
      for (int k = 0; k < 3; ++k) o[k] = p[k] + (1.f - p[3]);
      o[3] = 1.f;
    }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const char* csv_path = nullptr;
  const char* picture = nullptr;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--csv") == 0) csv_path = argv[i + 1];
    if (std::strcmp(argv[i], "--picture") == 0) picture = argv[i + 1];
  }
  inkwell::bench::Sample sample;
  if (!inkwell::bench::load_sample("bunny.json", sample)) return 1;
  const scene::Scene& s = sample.scene;
  gl::Context& ctx = *sample.ctx;
  FILE* csv = csv_path ? std::fopen(csv_path, "w") : nullptr;
  if (csv) {
    std::fprintf(csv, "width,height,shells,fins,rmse,ssim,coverage_error,rmse_silhouette,rmse_128,draw_ms,total_ms,"
                      "floor_ms,textures_ms\n");
  }
  std::printf("renderer: %s | %s; scene %s (%zu triangles); reference: the strands as geometry, 4x4 samples\n",
              ctx.renderer().c_str(), ctx.version().c_str(), sample.file.c_str(), s.triangle_count());
  std::printf("%-10s %6s %4s %8s %7s %9s %9s %9s %9s %9s %9s %8s %8s\n", "size", "shells", "fins", "RMSE", "SSIM",
              "cov_err", "sil_RMSE", "RMSE_128", "draw_ms", "total_ms", "floor_ms", "draw/fl", "tex_ms");
  const int sizes[2][2] = {{960, 540}, {1920, 1080}};
  for (const auto& wh : sizes) {
    const gbuffer::Camera cam = gbuffer::resized(*s.camera, wh[0], wh[1]);
    gl::FurPassParams base;
    base.gbuffer = false;
    gl::FurPassParams refp = base;
    refp.shells = 128;
    refp.fins = true;
    gl::FurResult ref128;
    if (!gl::render_fur(ctx, s, cam, refp, ref128).ok()) return 1;
    gl::FurReference strands;
    gl::FurReferenceTimings rt;
    const inkwell::Status st = gl::render_fur_reference(ctx, s, cam, base, {}, strands, &rt);
    if (!st.ok()) {
      std::fprintf(stderr, "%s\n", st.message().c_str());
      return 1;
    }
    std::printf("reference %dx%d: %zu strands, %zu triangles, prepare %.0f ms, draw %.0f ms, readback %.0f ms\n", wh[0],
                wh[1], strands.strands, rt.triangles, rt.prepare_ms, rt.draw_ms, rt.readback_ms);
    if (picture && wh[0] == 960) {
      gl::FurResult defaults;
      if (!gl::render_fur(ctx, s, cam, base, defaults).ok()) return 1;
      const inkwell::Status w = gbuffer::write_image(picture, side_by_side_over_white(defaults.color, strands.color));
      if (!w.ok()) {
        std::fprintf(stderr, "%s\n", w.message().c_str());
        return 1;
      }
    }
    {
      // Where the ink of the fur's G-buffer goes: the outline of its surface against the strand
      // tips' (reference coverage >= 0.5), and the bare skin's outline (fur length ~0) for scale.
      gl::FurPassParams g = base;
      g.gbuffer = true;
      gl::FurResult fur_gb, skin_gb;
      if (!gl::render_fur(ctx, s, cam, g, fur_gb).ok()) return 1;
      g.length = 1e-6f;
      if (!gl::render_fur(ctx, s, cam, g, skin_gb).ok()) return 1;
      cv::Mat tips(cam.height, cam.width, CV_8U);
      for (int y = 0; y < cam.height; ++y)
        for (int x = 0; x < cam.width; ++x)
          tips.at<unsigned char>(y, x) = strands.coverage.at(x, y) >= 0.5f ? 255 : 0;
      const auto fur_d = outline_distance(mask_of(fur_gb.gbuffer.valid), tips);
      const auto skin_d = outline_distance(mask_of(skin_gb.gbuffer.valid), tips);
      std::printf("gbuffer_outline %dx%d fur_mean_px=%.2f fur_p95_px=%.2f skin_mean_px=%.2f skin_p95_px=%.2f\n", wh[0],
                  wh[1], fur_d.first, fur_d.second, skin_d.first, skin_d.second);
    }
    const Errors e128 = compare(ref128.color, strands.color);
    std::printf("%4dx%-5d %6d %4s %8.4f %7.4f %9.4f %9.4f %9s (128 shells + fins against the strands)\n", wh[0], wh[1],
                128, "on", e128.rmse, e128.ssim, e128.coverage, e128.silhouette_rmse, "-");
    for (int shells : {4, 8, 16, 32, 64}) {
      double floor_ms = 0;
      std::vector<double> floors;
      for (int k = 0; k < 3; ++k) {
        if (!gl::blend_fill_floor(ctx, wh[0], wh[1], shells, floor_ms).ok()) return 1;
        floors.push_back(floor_ms);
      }
      floor_ms = median(floors);
      for (bool fins : {false, true}) {
        gl::FurPassParams p = base;
        p.shells = shells;
        p.fins = fins;
        gl::FurResult r;
        std::vector<double> draw, total;
        double textures_ms = 0;  // the warm-up's: the row before had other shells or fins
        for (int k = 0; k < 4; ++k) {
          gl::FurTimings t;
          const auto t0 = inkwell::bench::Clock::now();
          if (!gl::render_fur(ctx, s, cam, p, r, &t).ok()) return 1;
          const double all = inkwell::bench::ms_since(t0);
          if (k == 0) {
            textures_ms = t.textures_ms;
            continue;
          }
          draw.push_back(t.draw_ms);
          total.push_back(all);
        }
        const Errors e = compare(r.color, strands.color);
        const Errors conv = compare(r.color, ref128.color);
        std::printf("%4dx%-5d %6d %4s %8.4f %7.4f %9.4f %9.4f %9.4f %9.1f %9.1f %9.1f %8.1f %8.1f\n", wh[0], wh[1],
                    shells, fins ? "on" : "off", e.rmse, e.ssim, e.coverage, e.silhouette_rmse, conv.rmse,
                    median(draw), median(total), floor_ms, median(draw) / floor_ms, textures_ms);
        if (csv) {
          std::fprintf(csv, "%d,%d,%d,%d,%.6f,%.6f,%.6f,%.6f,%.6f,%.3f,%.3f,%.3f,%.3f\n", wh[0], wh[1], shells,
                       fins ? 1 : 0, e.rmse, e.ssim, e.coverage, e.silhouette_rmse, conv.rmse, median(draw),
                       median(total), floor_ms, textures_ms);
        }
      }
    }
  }
  if (csv) std::fclose(csv);
  return 0;
}
