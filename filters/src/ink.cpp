// detect_ink: validity, the five edge classifiers, priorities, styling.
#include <inkwell/filters/ink.h>
#include <inkwell/filters/ink_plan.h>

#include "band_filter.h"
#include "ink_internal.h"
#include "ink_rules.h"
#include "plane_shape.h"

#include <algorithm>
#include <cstdint>
#include <new>
#include <string>
#include <utility>
#include <vector>

namespace inkwell::filters {

namespace {

// A plane the params need: present, width x height, `channels` channels, sized consistently.
Status check_plane(const gbuffer::GBuffer& gb, const PlaneF* plane, const char* semantic, int channels) {
  return detail::check_shape(gb, *plane, std::string(semantic) + " plane", channels).with_context("ink");
}

Status require_plane(const gbuffer::GBuffer& gb, const char* semantic, int channels, const char* reason,
                     const PlaneF*& out) {
  out = gb.find(semantic);
  if (!out) return Status::input_error(std::string("ink: needs the ") + semantic + " plane (" + reason + ")");
  return check_plane(gb, out, semantic, channels);
}

// gb.valid (checked), or all-valid when the G-buffer carries no mask.
Status validity(const gbuffer::GBuffer& gb, Mask& out) {
  INKWELL_TRY(check_valid_mask(gb));
  if (gb.valid.empty()) {
    out = Mask(gb.width, gb.height, 1, 1);
    return {};
  }
  out = gb.valid;
  for (auto& v : out.data) v = v ? 1 : 0;  // any non-zero byte is a surface
  return {};
}

bool has(const std::vector<std::string>& list, const char* s) {
  return list.empty() || std::find(list.begin(), list.end(), s) != list.end();
}

constexpr size_t idx(EdgeType t) { return static_cast<size_t>(t); }

// One row of one type's line in priority order: zeroed where a higher type already took the
// pixel, and its own pixels then taken. Bytes {0, 1}, branch-free, so that it vectorises.
void keep_untaken(std::uint8_t* line, std::uint8_t* taken, int w) {
  for (int x = 0; x < w; ++x) {
    const std::uint8_t v = line[x], t = taken[x];
    line[x] = v & static_cast<std::uint8_t>(t ^ 1);
    taken[x] = v | t;
  }
}

// The float plane of a byte line mask (InkMasks::lines).
PlaneF to_plane(const Mask& m) {
  PlaneF out(m.width, m.height, 1);
  detail::for_each_row(m.height, [&](int y) {
    const std::uint8_t* s = m.row(y);
    float* o = out.row(y);
    for (int x = 0; x < m.width; ++x) o[x] = s[x];
  });
  return out;
}

}  // namespace

Status find_ink_planes(const gbuffer::GBuffer& gb, const InkParams& p, InkPlanes& pl) {
  pl = InkPlanes{};
  if (p.silhouette || p.border) INKWELL_TRY(require_plane(gb, gbuffer::kDepth, 1, "silhouette or border is on", pl.depth));
  if (p.crease) INKWELL_TRY(require_plane(gb, gbuffer::kNormal, 3, "crease is on", pl.normal));
  if (!pl.depth && (pl.depth = gb.find(gbuffer::kDepth))) INKWELL_TRY(check_plane(gb, pl.depth, gbuffer::kDepth, 1));
  if (!pl.normal && p.border && (pl.normal = gb.find(gbuffer::kNormal)))
    INKWELL_TRY(check_plane(gb, pl.normal, gbuffer::kNormal, 3));
  pl.material = reads_material_id(p) ? gb.find(gbuffer::kMaterialId) : nullptr;
  pl.object = reads_object_id(p) ? gb.find(gbuffer::kObjectId) : nullptr;
  if (pl.material) INKWELL_TRY(check_plane(gb, pl.material, gbuffer::kMaterialId, 1));
  if (pl.object) INKWELL_TRY(check_plane(gb, pl.object, gbuffer::kObjectId, 1));
  return {};
}

Status check_valid_mask(const gbuffer::GBuffer& gb) {
  if (gb.valid.empty()) return {};
  return detail::check_shape(gb, gb.valid, "valid mask", 1).with_context("ink");
}

const char* to_string(EdgeType type) {
  switch (type) {
    case EdgeType::Silhouette: return "silhouette";
    case EdgeType::Border: return "border";
    case EdgeType::Crease: return "crease";
    case EdgeType::Material: return "material";
    case EdgeType::Object: return "object";
  }
  return "?";
}

Status validate(const InkParams& p) { return gbuffer::validate_fields(p, ink_fields(), "ink: "); }

std::vector<std::string> ink_semantics(const InkParams& p, const std::vector<std::string>& available) {
  std::vector<std::string> out;
  auto add = [&](const char* s, bool required) {
    if ((required || has(available, s)) && std::find(out.begin(), out.end(), s) == out.end()) out.emplace_back(s);
  };
  const bool any = p.silhouette || p.border || p.crease || p.material || p.object;
  // Required planes first; then planes used when present: depth orders the pixels of an id
  // pair, scales widths and keeps creases off depth jumps, normals and object ids let borders
  // be told from silhouettes, and object ids keep creases and material lines off the places two objects meet.
  add(gbuffer::kDepth, p.silhouette || p.border);
  if (p.crease) add(gbuffer::kNormal, true);
  if (any) add(gbuffer::kDepth, false);
  if (p.border) add(gbuffer::kNormal, false);
  if (reads_material_id(p)) add(gbuffer::kMaterialId, false);
  if (reads_object_id(p)) add(gbuffer::kObjectId, false);
  return out;
}

namespace {

// Steps 1 and 2 of detect_ink, shared by both ways of styling: the byte centre line of each type,
// one type per pixel. Holds the G-buffer the filters saw (quantized for the packed formats).
struct CentreLines {
  gbuffer::GBuffer quantized;
  const PlaneF* depth = nullptr;  ///< in the G-buffer the filters saw; scales widths
  int width = 0, height = 0;
  Mask lines[kEdgeTypeCount];
  std::vector<std::string> notes;
};

Status find_centre_lines_of(const gbuffer::GBuffer& gb, const InkParams& p, CentreLines& c) {
  // Look up only what the params need: a plane they do not need is never read.
  InkPlanes planes;
  INKWELL_TRY(find_ink_planes(gb, p, planes));
  const PlaneF* depth = planes.depth;
  const PlaneF* normal = planes.normal;
  const PlaneF* material = planes.material;
  const PlaneF* object = planes.object;
  c.depth = depth;
  c.width = gb.width;
  c.height = gb.height;
  const int w = gb.width, h = gb.height;
  Mask valid;
  INKWELL_TRY(validity(gb, valid));
  const SeparableKernel k = kernel_weights(p.kernel);
  Mask* lines = c.lines;

  // 1. Centre lines per type, as planned (ink_plan.h).
  const InkPlan plan = plan_ink(p, ink_inputs_of(gb, planes));
  c.notes = plan.notes;
  // The 3x3 footprint serves the background boundary and every radius-1 kernel.
  const bool need_box1 = plan.depth_jumps || (p.crease && k.radius() * p.crease_span_px == 1);
  const Mask box1 = need_box1 ? detail::erode_box(valid, 1) : Mask();
  auto footprint_of = [&](int radius) { return radius == 1 ? box1 : detail::erode_box(valid, radius); };
  Mask jumps;  // every depth jump and outline, before borders are told apart: creases stay off them
  if (plan.depth_jumps) {
    Mask& sil = lines[idx(EdgeType::Silhouette)];
    sil = detail::background_boundary(valid, box1);
    INKWELL_TRY(detail::depth_jumps(*depth, valid, footprint_of(k.radius()), k, plan.depth_rel, sil).with_context("ink"));
    if (plan.run(EdgeType::Crease)) jumps = sil;
    if (plan.run(EdgeType::Border)) {
      lines[idx(EdgeType::Border)] = detail::split_borders(sil, *normal, *object, *depth, valid, gb.intrinsics,
                                                              p.border_facing);
      // Both drawn: the neighbours vote (ink_rules.glsl). Not with silhouettes off, as the GLSL
      // classify pass then never sees them.
      if (plan.run(EdgeType::Silhouette)) detail::vote_borders(sil, lines[idx(EdgeType::Border)]);
    }
    if (!plan.run(EdgeType::Silhouette)) sil = Mask();
  }
  if (plan.run(EdgeType::Crease)) {
    INKWELL_TRY(detail::normal_creases(*normal, valid, footprint_of(k.radius() * p.crease_span_px), k,
                                       p.crease_span_px, p.crease_deg, lines[idx(EdgeType::Crease)])
                    .with_context("ink"));
    detail::keep_creases_on_one_surface(lines[idx(EdgeType::Crease)], jumps.empty() ? nullptr : &jumps, object,
                                        valid, rules::ink_crease_clear_px(k.radius(), p.crease_span_px));
  }
  if (plan.run(EdgeType::Material)) {
    lines[idx(EdgeType::Material)] = detail::id_changes(*material, depth, valid);
    if (object) detail::keep_materials_within_objects(lines[idx(EdgeType::Material)], *object, valid);
  }
  if (plan.run(EdgeType::Object)) lines[idx(EdgeType::Object)] = detail::id_changes(*object, depth, valid);

  // 2. One type per pixel, in priority order (silhouette > border > crease > material > object).
  std::vector<std::uint8_t*> present;
  for (int t = 0; t < kEdgeTypeCount; ++t)
    if (!lines[t].empty()) present.push_back(lines[t].data.data());
  detail::for_each_band(h, detail::kBandRows, [&](int, int y0, int y1) {
    std::vector<std::uint8_t> taken(static_cast<size_t>(w));
    for (int y = y0; y < y1; ++y) {
      std::fill(taken.begin(), taken.end(), std::uint8_t{0});
      for (std::uint8_t* l : present) keep_untaken(l + static_cast<size_t>(y) * w, taken.data(), w);
    }
  });
  return {};
}

// find_centre_lines_of on the G-buffer the filters see; m gets the notes and, when kept, the
// zeroed union.
Status find_centre_lines(const gbuffer::GBuffer& source, const InkParams& p, CentreLines& c, InkMasks& m) {
  INKWELL_TRY(validate(p));
  // The packed formats: the filter sees normals and depth as a renderer's RGBA8/16 target holds them.
  if (p.format != GBufferFormat::Float32) {
    INKWELL_TRY(quantize_through(source, p.format, c.quantized).with_context("ink: format " +
                                                                             std::string(to_string(p.format))));
  }
  const gbuffer::GBuffer& gb = p.format == GBufferFormat::Float32 ? source : c.quantized;
  if (gb.width <= 0 || gb.height <= 0) {
    return Status::input_error("ink: the G-buffer is empty (" + std::to_string(gb.width) + "x" +
                               std::to_string(gb.height) + ")");
  }
  INKWELL_TRY(find_centre_lines_of(gb, p, c));
  m.notes = std::move(c.notes);
  if (p.keep_coverage) m.coverage = PlaneF(c.width, c.height, 1, 0.f);
  return {};
}

Status out_of_memory(const gbuffer::GBuffer& gb) {
  return Status::input_error("ink: out of memory for the masks of a " + std::to_string(gb.width) + "x" +
                             std::to_string(gb.height) + " G-buffer");
}

// coverage = max(coverage, styled) over rows [y0, y1), columns [x0, x1) of a styled band.
void add_to_coverage(const StyledRows& r, PlaneF& coverage) {
  for (int y = r.y0; y < r.y1; ++y) {
    const float* s = r.coverage + static_cast<size_t>(y - r.y0) * r.stride;
    float* c = coverage.row(y) + r.x0;
    for (int x = 0; x < r.x1 - r.x0; ++x) c[x] = std::max(c[x], s[x]);
  }
}

}  // namespace

Status detect_ink(const gbuffer::GBuffer& source, InkMasks& out, const InkParams& p, const StyledSink& sink) {
  try {
    CentreLines c;
    InkMasks m;
    INKWELL_TRY(find_centre_lines(source, p, c, m));
    const int w = c.width, h = c.height;
    // 3. Width and anti-aliasing; the union of the styled types. Lowest priority first, the
    // order the sink stacks them in (each type's styling is independent of the others').
    for (int t = kEdgeTypeCount - 1; t >= 0; --t) {
      Mask& lines = c.lines[t];
      if (lines.empty()) continue;
      INKWELL_TRY(detail::stroke(lines, c.depth, p.width_px, p.width_ref_depth, m.styled[t]));
      if (p.keep_lines) m.lines[t] = to_plane(lines);
      lines = Mask();
      if (p.keep_coverage) {
        detail::for_each_row(h, [&](int y) {
          float* cv = m.coverage.row(y);
          const float* s = m.styled[t].row(y);
          for (int x = 0; x < w; ++x) cv[x] = std::max(cv[x], s[x]);
        });
      }
      if (sink) INKWELL_TRY(sink(static_cast<EdgeType>(t), m.styled[t]));
    }
    out = std::move(m);
  } catch (const std::bad_alloc&) {
    return out_of_memory(source);
  }
  return {};
}

Status detect_ink_in_bands(const gbuffer::GBuffer& source, InkMasks& out, const InkParams& p,
                           const StyledRowsSink& sink) {
  try {
    CentreLines c;
    InkMasks m;
    INKWELL_TRY(find_centre_lines(source, p, c, m));
    const int w = c.width, h = c.height;
    // Sparse constant-width lines are stamped band by band (detail::RowStamper); the others get
    // stroke()'s whole plane, handed over band by band too.
    detail::StrokeMethod method[kEdgeTypeCount];
    std::vector<detail::RowStamper> stampers;
    stampers.reserve(kEdgeTypeCount);
    const detail::RowStamper* stamper[kEdgeTypeCount] = {};
    for (int t = 0; t < kEdgeTypeCount; ++t) {
      method[t] = c.lines[t].empty() ? detail::StrokeMethod::Nothing
                                     : detail::stroke_method(c.lines[t], c.depth, p.width_px, p.width_ref_depth);
      if (method[t] == detail::StrokeMethod::Transform)
        INKWELL_TRY(detail::stroke(c.lines[t], c.depth, p.width_px, p.width_ref_depth, m.styled[t]));
      if (method[t] == detail::StrokeMethod::Stamp) stamper[t] = &stampers.emplace_back(c.lines[t], p.width_px);
      if (p.keep_lines && !c.lines[t].empty()) m.lines[t] = to_plane(c.lines[t]);
    }
    std::vector<Status> failed(static_cast<size_t>(detail::band_count(h, detail::kBandRows)));
    detail::for_each_band(h, detail::kBandRows, [&](int band, int y0, int y1) {
      thread_local std::vector<float> rows;  // reused across bands (stamp() zeroes what it uses)
      for (int t = kEdgeTypeCount - 1; t >= 0; --t) {
        StyledRows r;
        r.type = static_cast<EdgeType>(t);
        r.y0 = y0;
        r.y1 = y1;
        if (method[t] == detail::StrokeMethod::Stamp) {
          stamper[t]->stamp(y0, y1, rows, r.x0, r.x1);
          r.coverage = rows.data();
          r.stride = static_cast<size_t>(r.x1 - r.x0);
        } else if (method[t] == detail::StrokeMethod::Transform) {
          r.x0 = 0;
          r.x1 = w;
          r.coverage = m.styled[t].row(y0);
          r.stride = static_cast<size_t>(w);
        }
        if (r.x1 <= r.x0) continue;  // no ink of this type in these rows
        if (p.keep_coverage) add_to_coverage(r, m.coverage);
        Status s = sink(r);
        if (!s.ok()) {
          failed[static_cast<size_t>(band)] = std::move(s);
          return;
        }
      }
    });
    for (Status& s : failed)
      if (!s.ok()) return std::move(s);
    for (PlaneF& styled : m.styled) styled = PlaneF();  // not an output here: see ink.h
    out = std::move(m);
  } catch (const std::bad_alloc&) {
    return out_of_memory(source);
  }
  return {};
}

}  // namespace inkwell::filters
