// GBuffer: the named float planes a renderer wrote, plus a validity mask.
//
// Semantic planes (names in kColor ...): color = RGBA, scene-linear,
// premultiplied alpha; normal = xyz unit vectors (space in `normal_space`);
// depth = planar camera depth in scene units (background already resolved into
// `valid`); object_id / material_id = integer-valued floats, 0 = background.
// Any other channel is kept under its file name ("other:<name>") when asked for.
// Invariants after read_gbuffer / finalize_gbuffer: every plane is width x height,
// no plane holds NaN or Inf (they are counted in `notes` and replaced), and
// `valid` is 1 where a surface was hit, 0 on background.
#pragma once

#include <inkwell/gbuffer/fields.h>
#include <inkwell/gbuffer/plane.h>
#include <inkwell/gbuffer/status.h>

#include <map>
#include <string>
#include <vector>

namespace inkwell::gbuffer {

inline constexpr const char* kColor = "color";          ///< 4 channels RGBA
inline constexpr const char* kNormal = "normal";        ///< 3 channels XYZ
inline constexpr const char* kDepth = "depth";          ///< 1 channel
inline constexpr const char* kObjectId = "object_id";   ///< 1 channel
inline constexpr const char* kMaterialId = "material_id";  ///< 1 channel

/// Number of channels a semantic plane has (1 for unknown / "other:" planes).
int semantic_channels(const std::string& semantic);
/// All semantic names in a fixed order: color, normal, depth, object_id, material_id.
const std::vector<std::string>& semantic_names();

enum class NormalSpace { Unknown, World, View };
const char* to_string(NormalSpace space);

/// Pinhole intrinsics in pixels (pixel centres at col + 0.5, row + 0.5; camera looks down -Z,
/// +Y up): the view ray of pixel (x, y) is ((x + 0.5 - cx) / fx, -(y + 0.5 - cy) / fy, -1).
struct Intrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;  ///< 0 = unknown
  bool known() const { return fx > 0 && fy > 0; }
};

struct GBuffer {
  int width = 0;
  int height = 0;
  std::map<std::string, PlaneF> planes;  ///< by semantic name
  Mask valid;                            ///< 1 = surface, 0 = background
  NormalSpace normal_space = NormalSpace::Unknown;
  Intrinsics intrinsics;  ///< set with a camera (view-dependent ops need it)
  /// Relative step of the depth plane's quantization (a packed target decoded: ln(far/near) / N
  /// of its logarithmic code); 0 = float depth. Depth-jump thresholds stay above it.
  float depth_step_rel = 0;
  /// Facts a user should see in the trace: assumptions made, NaN/Inf counts.
  std::vector<std::string> notes;

  bool has(const std::string& semantic) const { return planes.count(semantic) != 0; }
  const PlaneF* find(const std::string& semantic) const {
    auto it = planes.find(semantic);
    return it == planes.end() ? nullptr : &it->second;
  }
  size_t bytes() const;
};

/// The nearest depth a surface may have (scene units): nearer (0, negative, denormal) is
/// background, noted. 1/z up to 1e30 keeps every Sobel sum of it inside a float.
constexpr float kMinSurfaceDepth = 1e-30f;

/// How background pixels are recognised (described in background_fields()).
struct BackgroundParams {
  double depth_cutoff = 1e9;
};
const FieldTable<BackgroundParams>& background_fields();
/// "BackgroundParams.depth_cutoff = 0 is outside (0, inf)". O(1).
Status validate(const BackgroundParams& p);

/// Make a GBuffer that a renderer filled by hand obey the invariants above:
/// checks plane sizes and channel counts, replaces NaN/Inf (counted in notes),
/// and derives `valid` (from depth if present, else from normal length > 0,
/// else from alpha > 0, else all valid). Cost: one pass over every plane.
Status finalize_gbuffer(GBuffer& gb, const BackgroundParams& p = {});

}  // namespace inkwell::gbuffer
