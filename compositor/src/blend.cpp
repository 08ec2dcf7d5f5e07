#include <inkwell/compositor/blend.h>

#include <algorithm>
#include <cfloat>
#include <cstdint>
#include <cstring>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace inkwell::compositor {
namespace {

Status check_rgba_pair(const char* op, const PlaneF& a, const PlaneF& b) {
  if (a.channels != 4 || b.channels != 4) {
    return Status::internal_error(std::string(op) + ": expects RGBA planes, got " +
                                  std::to_string(a.channels) + " and " + std::to_string(b.channels) +
                                  " channels");
  }
  if (a.width != b.width || a.height != b.height) {
    return Status::input_error(std::string(op) + ": image sizes differ (" + std::to_string(a.width) + "x" +
                               std::to_string(a.height) + " vs " + std::to_string(b.width) + "x" +
                               std::to_string(b.height) + ")");
  }
  return {};
}

// Finite inputs can still overflow (a chain of multiplies, over of two huge values); a result
// saturates at +-FLT_MAX instead of becoming Inf, and so never NaN further down the graph.
// std::clamp's result, by value: its reference form keeps GCC from vectorising the loops.
float clamp_value(float v, float lo, float hi) {
  const float t = v < lo ? lo : v;
  return hi < t ? hi : t;
}
float saturate(float v) { return clamp_value(v, -FLT_MAX, FLT_MAX); }

// body(i) for i in [0, n), in parallel chunks (TBB): every op here is per pixel, independent.
template <class Body>
void for_each_index(size_t n, const Body& body) {
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 16384), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i != r.end(); ++i) body(i);
  });
}

// o = f + b (1 - f.a) per channel for `count` RGBA pixels; o may be f (each pixel reads its own
// values before writing them).
void over_span(const float* f, const float* b, size_t count, float* o) {
  for (size_t i = 0; i < count * 4; i += 4) {
    const float k = 1.0f - f[i + 3];
    const float r = saturate(f[i] + b[i] * k), g = saturate(f[i + 1] + b[i + 1] * k),
                bl = saturate(f[i + 2] + b[i + 2] * k), a = saturate(f[i + 3] + b[i + 3] * k);
    o[i] = r;
    o[i + 1] = g;
    o[i + 2] = bl;
    o[i + 3] = a;
  }
}

void over_all(const PlaneF& fg, const PlaneF& bg, float* out) {
  tbb::parallel_for(tbb::blocked_range<size_t>(0, fg.pixel_count(), 16384), [&](const tbb::blocked_range<size_t>& r) {
    over_span(fg.data.data() + r.begin() * 4, bg.data.data() + r.begin() * 4, r.size(), out + r.begin() * 4);
  });
}

// colorize_over's arithmetic on `count` pixels: o = saturate(rgb a + o (1 - a)), alpha likewise.
// Branch-free and a plain function, so that the pixel loop vectorises.
void colorize_span(const float* coverage, const float rgb[3], size_t count, float* o) {
  const float r = rgb[0], g = rgb[1], b = rgb[2];
  for (size_t i = 0; i < count; ++i) {
    const float a = clamp_value(coverage[i], 0.0f, 1.0f);
    const float k = 1.0f - a;
    float* p = o + i * 4;
    p[0] = saturate(r * a + p[0] * k);
    p[1] = saturate(g * a + p[1] * k);
    p[2] = saturate(b * a + p[2] * k);
    p[3] = saturate(a + p[3] * k);
  }
}

// True when some coverage[0..count) is not +0 (NaN included): an OR of the bits, vectorised.
bool any_coverage(const float* coverage, size_t count) {
  std::uint32_t acc = 0;
  for (size_t i = 0; i < count; ++i) {
    std::uint32_t bits;
    std::memcpy(&bits, coverage + i, sizeof bits);
    acc |= bits;
  }
  return acc != 0;
}

}  // namespace

Status over(const PlaneF& fg, const PlaneF& bg, PlaneF& out) {
  INKWELL_TRY(check_rgba_pair("over", fg, bg));
  PlaneF result(fg.width, fg.height, 4);
  over_all(fg, bg, result.data.data());
  out = std::move(result);
  return {};
}

Status over_in_place(PlaneF& fg, const PlaneF& bg) {
  INKWELL_TRY(check_rgba_pair("over", fg, bg));
  over_all(fg, bg, fg.data.data());
  return {};
}

Status multiply(const PlaneF& a, const PlaneF& b, PlaneF& out) {
  INKWELL_TRY(check_rgba_pair("multiply", a, b));
  out = PlaneF(a.width, a.height, 4);
  const size_t n = a.pixel_count();
  for_each_index(n, [&](size_t i) {
    const float* p = &a.data[i * 4];
    const float* q = &b.data[i * 4];
    float* o = &out.data[i * 4];
    for (int c = 0; c < 3; ++c) o[c] = saturate(p[c] * q[c] + p[c] * (1.0f - q[3]) + q[c] * (1.0f - p[3]));
    o[3] = saturate(p[3] + q[3] - p[3] * q[3]);
  });
  return {};
}

const gbuffer::FieldTable<MixParams>& mix_fields() {
  static const gbuffer::FieldTable<MixParams> table = {
      gbuffer::number_field("factor", &MixParams::factor, gbuffer::closed(0, 1), "", "weight of b"),
  };
  return table;
}

Status mix(const PlaneF& a, const PlaneF& b, float factor, PlaneF& out) {
  INKWELL_TRY(check_rgba_pair("mix", a, b));
  INKWELL_TRY(gbuffer::validate_fields(MixParams{factor}, mix_fields(), "mix: "));
  out = PlaneF(a.width, a.height, 4);
  for_each_index(a.data.size(), [&](size_t i) { out.data[i] = saturate(a.data[i] * (1.0f - factor) + b.data[i] * factor); });
  return {};
}

Status colorize(const PlaneF& coverage, const float rgb[3], PlaneF& out) {
  if (coverage.channels != 1) return Status::internal_error("colorize: coverage must have 1 channel");
  out = PlaneF(coverage.width, coverage.height, 4);
  const size_t n = coverage.pixel_count();
  for_each_index(n, [&](size_t i) {
    const float a = std::clamp(coverage.data[i], 0.0f, 1.0f);
    float* o = &out.data[i * 4];
    o[0] = rgb[0] * a;
    o[1] = rgb[1] * a;
    o[2] = rgb[2] * a;
    o[3] = a;
  });
  return {};
}

Status colorize_over(const PlaneF& coverage, const float rgb[3], PlaneF& image) {
  if (coverage.channels != 1) return Status::internal_error("colorize_over: coverage must have 1 channel");
  if (image.channels != 4 || image.width != coverage.width || image.height != coverage.height) {
    return Status::internal_error("colorize_over: image must be RGBA of the coverage's size");
  }
  const size_t n = coverage.pixel_count();
  for_each_index(n, [&](size_t i) {
    const float a = std::clamp(coverage.data[i], 0.0f, 1.0f);
    const float f[4] = {rgb[0] * a, rgb[1] * a, rgb[2] * a, a};
    const float k = 1.0f - f[3];
    float* o = &image.data[i * 4];
    for (int c = 0; c < 4; ++c) o[c] = saturate(f[c] + o[c] * k);
  });
  return {};
}

Status colorize_stack(const std::vector<ColorLayer>& layers, PlaneF& image) {
  if (image.channels != 4) return Status::internal_error("colorize_stack: image must be RGBA");
  for (const ColorLayer& l : layers) {
    if (!l.coverage || l.coverage->channels != 1 || l.coverage->width != image.width ||
        l.coverage->height != image.height) {
      return Status::internal_error("colorize_stack: each coverage must be 1 channel of the image's size");
    }
  }
  // Spans of pixels in parallel; within a span (4 KiB of image, in L1), layer after layer, so
  // each pixel still sees the layers in order. Most of an image carries no ink: a layer whose
  // coverage is +0 over the whole span leaves it as it is (o = saturate(0 + o * 1) = o for the
  // finite o here) and is skipped.
  constexpr size_t kSpan = 256;
  const size_t n = image.pixel_count();
  tbb::parallel_for(tbb::blocked_range<size_t>(0, (n + kSpan - 1) / kSpan, 64), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t s = r.begin(); s != r.end(); ++s) {
      const size_t begin = s * kSpan, count = std::min(kSpan, n - begin);
      for (const ColorLayer& l : layers) {
        const float* c = l.coverage->data.data() + begin;
        if (any_coverage(c, count)) colorize_span(c, l.rgb, count, image.data.data() + begin * 4);
      }
    }
  });
  return {};
}

Status colorize_rect(const CoverageRect& rect, const float rgb[3], PlaneF& image) {
  if (image.channels != 4) return Status::internal_error("colorize_rect: image must be RGBA");
  if (rect.x0 < 0 || rect.y0 < 0 || rect.width < 0 || rect.height < 0 || rect.x0 + rect.width > image.width ||
      rect.y0 + rect.height > image.height || rect.stride < static_cast<size_t>(rect.width) ||
      (!rect.coverage && rect.width * rect.height > 0)) {
    return Status::internal_error("colorize_rect: the rectangle " + std::to_string(rect.width) + "x" +
                                  std::to_string(rect.height) + " at (" + std::to_string(rect.x0) + ", " +
                                  std::to_string(rect.y0) + ") is not inside the " + std::to_string(image.width) +
                                  "x" + std::to_string(image.height) + " image");
  }
  // As colorize_stack: spans whose coverage is +0 throughout are left as they are.
  constexpr int kSpan = 256;
  for (int y = 0; y < rect.height; ++y) {
    const float* c = rect.coverage + static_cast<size_t>(y) * rect.stride;
    float* o = image.row(rect.y0 + y) + static_cast<size_t>(rect.x0) * 4;
    for (int x = 0; x < rect.width; x += kSpan) {
      const size_t count = static_cast<size_t>(std::min(kSpan, rect.width - x));
      if (any_coverage(c + x, count)) colorize_span(c + x, rgb, count, o + static_cast<size_t>(x) * 4);
    }
  }
  return {};
}

}  // namespace inkwell::compositor
