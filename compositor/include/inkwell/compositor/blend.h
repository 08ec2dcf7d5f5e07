// Blending of premultiplied RGBA planes in linear light.
//
// Inputs are 4-channel planes (RGBA, scene-linear, premultiplied alpha) of the
// same size; the result takes their size. Porter-Duff `over` is exact on
// premultiplied data; multiply and mix work on premultiplied values too, so a
// transparent pixel stays transparent. Cost: one pass, O(pixels).
#pragma once

#include <vector>

#include <inkwell/gbuffer/fields.h>
#include <inkwell/gbuffer/plane.h>
#include <inkwell/gbuffer/status.h>

namespace inkwell::compositor {

/// out = fg + bg * (1 - fg.a)
Status over(const PlaneF& fg, const PlaneF& bg, PlaneF& out);
/// fg = fg over bg, in place: over's arithmetic, bit for bit, without a third image.
Status over_in_place(PlaneF& fg, const PlaneF& bg);

/// Multiply blend: out.rgb = a.rgb * b.rgb + a.rgb * (1 - b.a) + b.rgb * (1 - a.a);
/// out.a = a.a + b.a - a.a * b.a (the W3C/PDF separable multiply on premultiplied data).
Status multiply(const PlaneF& a, const PlaneF& b, PlaneF& out);

/// Linear mix: out = a * (1 - factor) + b * factor, factor within mix_fields()'s range.
Status mix(const PlaneF& a, const PlaneF& b, float factor, PlaneF& out);
/// mix's parameter, as the mix node declares it.
struct MixParams {
  float factor = 0.5f;
};
const gbuffer::FieldTable<MixParams>& mix_fields();

/// A premultiplied RGBA image of colour `rgb` (linear) with alpha = coverage (1 channel, [0,1]).
Status colorize(const PlaneF& coverage, const float rgb[3], PlaneF& out);

/// image = colorize(coverage, rgb) over image, in place: the same arithmetic (bit for bit)
/// without the two temporary RGBA planes (2 x 33 MB at 1080p), for stacking many layers.
Status colorize_over(const PlaneF& coverage, const float rgb[3], PlaneF& image);

/// One coloured layer of colorize_stack: a coverage mask (1 channel, the image's size) and its colour.
struct ColorLayer {
  const PlaneF* coverage = nullptr;
  float rgb[3] = {0, 0, 0};
};
/// colorize_over of each layer in turn (the first is the lowest), bit for bit, in one pass over
/// the image: chunks of it stay in cache while every layer is applied, instead of a pass per layer.
Status colorize_stack(const std::vector<ColorLayer>& layers, PlaneF& image);

/// A rectangle of coverage: columns [x0, x0 + width) of rows [y0, y0 + height), pixel (x, y) at
/// coverage[(y - y0) * stride + (x - x0)] (filters::StyledRows).
struct CoverageRect {
  const float* coverage = nullptr;
  size_t stride = 0;
  int x0 = 0, y0 = 0, width = 0, height = 0;
};
/// colorize_over of a coverage that is zero outside `rect`, bit for bit, touching only the
/// rectangle. Serial: for sinks that run per band of rows, in parallel with other bands.
Status colorize_rect(const CoverageRect& rect, const float rgb[3], PlaneF& image);

}  // namespace inkwell::compositor
