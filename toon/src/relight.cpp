// relight_cel / relight_gooch: per pixel N.L (and N.H) from the normal pass, then the
// shared shading functions. Double precision for the dot products: the band decision at a
// threshold must not depend on the summation order of three floats.
#include <inkwell/toon/relight.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <functional>
#include <new>
#include <string>

namespace inkwell::toon {

namespace {

using Vec = std::array<double, 3>;

Vec unit(const Rgb& v) {
  const double l = std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2]);
  return {v[0] / l, v[1] / l, v[2] / l};
}

// Everything a pixel's shade needs: N.L, N.H (0 when there is no view vector), k_d.
using Shade = std::function<Rgb(double n_dot_l, double n_dot_h, const Rgb& kd)>;

Status relight(const char* who, const gbuffer::GBuffer& gb, const RelightParams& p, bool wants_view, PlaneF& rgba,
               std::vector<std::string>* notes, const Shade& shade) {
  INKWELL_TRY(validate(p));
  const PlaneF* normal = gb.find(gbuffer::kNormal);
  if (!normal) return Status::input_error(std::string(who) + ": needs the normal plane");
  if (!normal->same_size(gb.width, gb.height) || normal->channels != 3)
    return Status::input_error(std::string(who) + ": the normal plane is " + std::to_string(normal->width) + "x" +
                               std::to_string(normal->height) + "x" + std::to_string(normal->channels) + ", expected " +
                               std::to_string(gb.width) + "x" + std::to_string(gb.height) + "x3");
  const PlaneF* material = p.material_colors.empty() ? nullptr : gb.find(gbuffer::kMaterialId);
  if (material && (!material->same_size(gb.width, gb.height) || material->channels != 1)) material = nullptr;
  if (!p.material_colors.empty() && !material && notes)
    notes->push_back(std::string(who) + ": material colours unused (no material_id plane)");
  const bool view_ok = gb.normal_space == gbuffer::NormalSpace::View && gb.intrinsics.known();
  if (wants_view && !view_ok && notes)
    notes->push_back(std::string(who) + ": highlight off (needs view-space normals and camera intrinsics: pass a camera)");
  const bool use_view = wants_view && view_ok;
  const bool has_valid = !gb.valid.empty() && gb.valid.same_size(gb.width, gb.height);
  const Vec L = unit(p.to_light);
  try {
    PlaneF out(gb.width, gb.height, 4, 0.f);
    tbb::parallel_for(tbb::blocked_range<int>(0, gb.height), [&](const tbb::blocked_range<int>& rows) {
      for (int y = rows.begin(); y != rows.end(); ++y) {
        for (int x = 0; x < gb.width; ++x) {
          const size_t i = static_cast<size_t>(y) * gb.width + x;
          if (has_valid && !gb.valid.data[i]) continue;
          const float* n = &normal->data[i * 3];
          double len = std::sqrt(double(n[0]) * n[0] + double(n[1]) * n[1] + double(n[2]) * n[2]);
          if (!(len > 1e-12) || !std::isfinite(len)) len = 0;  // zero or broken normal: N.L = 0
          const Vec N = len > 0 ? Vec{n[0] / len, n[1] / len, n[2] / len} : Vec{0, 0, 0};
          const double nl = std::fmax(-1.0, std::fmin(1.0, N[0] * L[0] + N[1] * L[1] + N[2] * L[2]));
          double nh = 0;
          if (use_view) {
            // V points from the surface to the eye: minus the pixel's view ray.
            const auto& k = gb.intrinsics;
            const Vec ray{(x + 0.5 - k.cx) / k.fx, -(y + 0.5 - k.cy) / k.fy, -1.0};
            const double rl = std::sqrt(ray[0] * ray[0] + ray[1] * ray[1] + ray[2] * ray[2]);
            Vec H{L[0] - ray[0] / rl, L[1] - ray[1] / rl, L[2] - ray[2] / rl};
            const double hl = std::sqrt(H[0] * H[0] + H[1] * H[1] + H[2] * H[2]);
            if (hl > 1e-12) nh = (N[0] * H[0] + N[1] * H[1] + N[2] * H[2]) / hl;
          }
          Rgb kd = p.base_color;
          if (material) {
            auto it = p.material_colors.find(static_cast<int>(std::lround(material->data[i])));
            if (it != p.material_colors.end()) kd = it->second;
          }
          const Rgb c = shade(nl, nh, kd);
          float* o = &out.data[i * 4];
          o[0] = c[0], o[1] = c[1], o[2] = c[2], o[3] = 1.f;
        }
      }
    });
    rgba = std::move(out);
  } catch (const std::bad_alloc&) {
    return Status::input_error(std::string(who) + ": out of memory for a " + std::to_string(gb.width) + "x" +
                               std::to_string(gb.height) + " image");
  }
  return {};
}

}  // namespace

Status relight_cel(const gbuffer::GBuffer& gb, const CelParams& cel, const RelightParams& p, PlaneF& rgba,
                   std::vector<std::string>* notes) {
  INKWELL_TRY(validate(cel));
  return relight("cel", gb, p, false, rgba, notes, [&](double nl, double, const Rgb& kd) {
    return cel_shade(static_cast<float>(nl), kd, cel);
  });
}

Status relight_gooch(const gbuffer::GBuffer& gb, const GoochParams& gooch, const RelightParams& p, PlaneF& rgba,
                     std::vector<std::string>* notes) {
  INKWELL_TRY(validate(gooch));
  return relight("gooch", gb, p, gooch.highlight, rgba, notes, [&](double nl, double nh, const Rgb& kd) {
    return gooch_shade(static_cast<float>(nl), static_cast<float>(nh), kd, gooch);
  });
}

}  // namespace inkwell::toon
