// Depth conventions and their conversion to planar depth (depth_convention.h).
#include <inkwell/gbuffer/depth_convention.h>

#include <cmath>
#include <limits>

namespace inkwell::gbuffer {

const char* to_string(DepthConvention c) {
  switch (c) {
    case DepthConvention::Auto: return "auto";
    case DepthConvention::Planar: return "planar";
    case DepthConvention::Inverse: return "inverse";
    case DepthConvention::RayDistance: return "ray_distance";
    case DepthConvention::Normalized: return "normalized";
    case DepthConvention::Position: return "position";
    case DepthConvention::CameraPosition: return "camera_position";
  }
  return "auto";
}

const FieldTable<DepthParams>& depth_fields() {
  using P = DepthParams;
  static const FieldTable<P> table = {
      choice_field("depth", &P::convention,
                   choices_of({DepthConvention::Auto, DepthConvention::Planar, DepthConvention::Inverse,
                               DepthConvention::RayDistance, DepthConvention::Normalized, DepthConvention::Position,
                               DepthConvention::CameraPosition}),
                   "what the depth values are: auto (from the pass name, else planar unless the values "
                   "cannot be), planar camera z, inverse 1/z, ray_distance (needs --camera), normalized "
                   "(needs depth_at_0 and depth_at_1), or depth from a position pass: position (world "
                   "space, needs --camera), camera_position"),
      number_field("depth_at_0", &P::at_0, closed_open(0, std::numeric_limits<double>::infinity()), "scene units",
                   "normalized depth: the planar depth a value of 0 stands for (V-Ray: zdepth max)"),
      number_field("depth_at_1", &P::at_1, closed_open(0, std::numeric_limits<double>::infinity()), "scene units",
                   "normalized depth: the planar depth a value of 1 stands for (V-Ray: zdepth min)"),
  };
  return table;
}

Status validate(const DepthParams& p) { return validate_fields(p, depth_fields(), "DepthParams."); }

DepthConvention convention_named(const std::string& named) {
  if (named == "inverse") return DepthConvention::Inverse;
  if (named == "normalized") return DepthConvention::Normalized;
  if (named == "ray_distance") return DepthConvention::RayDistance;
  return DepthConvention::Planar;
}

DepthConvention resolve_depth_convention(const PlaneF& depth, DepthConvention named, double cutoff,
                                         std::string* guess) {
  if (named != DepthConvention::Planar) return named;
  size_t zeros = 0;
  bool background = false, above_one = false;
  for (float v : depth.data) {
    if (!std::isfinite(v) || v >= cutoff) {
      background = true;
      break;
    }
    zeros += v == 0.0f;
    above_one = above_one || v > 1.0f || v < 0.0f;
    if (above_one) break;
  }
  if (background || above_one || zeros == 0 || zeros == depth.data.size()) return DepthConvention::Planar;
  if (guess) {
    *guess = "depth holds values in [0, 1] with background 0, which planar depth cannot be: read as inverse "
             "depth 1/z (what Nuke's ScanlineRender writes); --set read.depth=normalized with read.depth_at_0 "
             "and read.depth_at_1 reads a 0-1 ramp, read.depth=planar reads the values as they are";
  }
  return DepthConvention::Inverse;
}

Status to_planar_depth(PlaneF& depth, DepthConvention c, const DepthParams& p, const Intrinsics& k) {
  const float inf = std::numeric_limits<float>::infinity();
  switch (c) {
    case DepthConvention::Auto:
    case DepthConvention::Planar:
    case DepthConvention::Position:
    case DepthConvention::CameraPosition: return {};
    case DepthConvention::Inverse:
      for (float& v : depth.data) v = (std::isfinite(v) && v > 0.0f) ? 1.0f / v : inf;
      return {};
    case DepthConvention::RayDistance: {
      if (!k.known()) {
        return Status::usage_error("read.depth=ray_distance needs the camera's intrinsics to find each pixel's "
                                   "ray: pass --camera camera.json (with intrinsics_px)");
      }
      for (int y = 0; y < depth.height; ++y) {
        const double b = (y + 0.5 - k.cy) / k.fy;
        for (int x = 0; x < depth.width; ++x) {
          const double a = (x + 0.5 - k.cx) / k.fx;
          float& v = depth.data[static_cast<size_t>(y) * depth.width + x];
          if (std::isfinite(v)) v = static_cast<float>(v / std::sqrt(a * a + b * b + 1.0));
        }
      }
      return {};
    }
    case DepthConvention::Normalized: {
      if (p.at_0 == p.at_1) {
        return Status::usage_error("read.depth=normalized needs read.depth_at_0 and read.depth_at_1, the planar "
                                   "depths that the values 0 and 1 stand for (they are " +
                                   field_number_text(p.at_0) + " and " + field_number_text(p.at_1) + ")");
      }
      // The far end of the ramp is background: V-Ray clamps everything beyond zdepth max, the
      // background among it, to it.
      const double span = p.at_1 - p.at_0;
      const float far_value = p.at_0 > p.at_1 ? 0.0f : 1.0f;
      for (float& v : depth.data) {
        if (std::isfinite(v)) v = v == far_value ? inf : static_cast<float>(p.at_0 + static_cast<double>(v) * span);
      }
      return {};
    }
  }
  return {};
}

bool is_position(DepthConvention c) {
  return c == DepthConvention::Position || c == DepthConvention::CameraPosition;
}

Expected<PlaneF> depth_from_position(const PlaneF& position, DepthConvention c, const Mat4* view) {
  if (position.channels != 3) return Status::usage_error("depth_from_position: the position plane has not 3 channels");
  if (c == DepthConvention::Position && !view) {
    return Status::usage_error("read.depth=position needs the camera to bring world-space positions into its "
                               "space: pass --camera camera.json (read.depth=camera_position reads camera-space ones)");
  }
  const float inf = std::numeric_limits<float>::infinity();
  PlaneF depth(position.width, position.height, 1, 0.0f);
  for (size_t i = 0; i < depth.data.size(); ++i) {
    const double x = position.data[i * 3], y = position.data[i * 3 + 1], z = position.data[i * 3 + 2];
    if (x == 0 && y == 0 && z == 0) {
      depth.data[i] = inf;
      continue;
    }
    // Camera space looks down -Z: the planar depth is minus the camera-space z.
    const double cz = c == DepthConvention::Position
                          ? (*view)[2][0] * x + (*view)[2][1] * y + (*view)[2][2] * z + (*view)[2][3]
                          : z;
    depth.data[i] = static_cast<float>(-cz);
  }
  return depth;
}

}  // namespace inkwell::gbuffer
