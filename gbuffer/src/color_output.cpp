// OpenColorIO output transforms through OpenImageIO (color_output.h).
#include <inkwell/gbuffer/color_output.h>

#include <OpenImageIO/color.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace inkwell::gbuffer {

namespace {

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : ", ") + s;
  return out.empty() ? "none" : out;
}

bool has(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

// The config c names (or $OCIO), checked, and the names to use.
struct Resolved {
  std::string from, view;
};

Expected<Resolved> resolve(OIIO::ColorConfig& config, const ColorOutput& c, const std::string& where) {
  if (config.error()) return Status::usage_error(where + ": " + config.geterror());
  Resolved r;
  const std::vector<std::string> spaces = config.getColorSpaceNames();
  if (c.working.empty()) {
    const char* linear = config.getColorSpaceNameByRole("scene_linear");
    if (!linear || !*linear) {
      return Status::usage_error(where + " has no scene_linear role: name the planes' colour space (working)");
    }
    r.from = linear;
  } else {
    if (!has(spaces, c.working)) {
      return Status::usage_error(where + ": no colour space \"" + c.working + "\" (it has " + join(spaces) + ")");
    }
    r.from = c.working;
  }
  if (!c.colorspace.empty()) {
    if (!c.display.empty() || !c.view.empty()) {
      return Status::usage_error("--colorspace and --display/--view each choose the output transform: give one");
    }
    if (!has(spaces, c.colorspace)) {
      return Status::usage_error(where + ": no colour space \"" + c.colorspace + "\" (it has " + join(spaces) + ")");
    }
    return r;
  }
  const std::vector<std::string> displays = config.getDisplayNames();
  if (!has(displays, c.display)) {
    return Status::usage_error(where + ": no display \"" + c.display + "\" (it has " + join(displays) + ")");
  }
  const std::vector<std::string> views = config.getViewNames(c.display);
  r.view = c.view.empty() ? std::string(config.getDefaultViewName(c.display)) : c.view;
  if (!has(views, r.view)) {
    return Status::usage_error(where + ": display \"" + c.display + "\" has no view \"" + r.view + "\" (it has " +
                               join(views) + ")");
  }
  return r;
}

Expected<std::string> config_path(const ColorOutput& c) {
  if (!c.config.empty()) return c.config;
  const char* env = std::getenv("OCIO");
  if (env && *env) return std::string(env);
  return Status::usage_error("--display/--view/--colorspace need an OpenColorIO config: --ocio FILE or $OCIO");
}

}  // namespace

Status check_color_output(const ColorOutput& c) {
  if (!c.active()) {
    if (!c.view.empty()) return Status::usage_error("--view " + c.view + " needs --display");
    return {};
  }
  Expected<std::string> path = config_path(c);
  if (!path) return path.status();
  OIIO::ColorConfig config(*path);
  return resolve(config, c, "OCIO config " + *path).status();
}

Expected<std::vector<float>> apply_color_output(const PlaneF& rgba, const ColorOutput& c) {
  INKWELL_TRY(check_color_output(c));
  Expected<std::string> path = config_path(c);
  if (!path) return path.status();
  OIIO::ColorConfig config(*path);
  Expected<Resolved> r = resolve(config, c, "OCIO config " + *path);
  if (!r) return r.status();
  // Straight colour in, as OCIO's display transforms expect; alpha is carried through.
  OIIO::ImageSpec spec(rgba.width, rgba.height, 4, OIIO::TypeDesc::FLOAT);
  spec.alpha_channel = 3;
  OIIO::ImageBuf src(spec);
  std::vector<float> straight(rgba.data.size());
  for (size_t i = 0; i < rgba.pixel_count(); ++i) {
    const float a = rgba.data[i * 4 + 3];
    const bool covered = a > 0.0f && std::isfinite(a);
    for (int k = 0; k < 3; ++k) {
      const float v = covered ? rgba.data[i * 4 + k] / a : 0.0f;
      straight[i * 4 + k] = std::isfinite(v) ? v : 0.0f;
    }
    straight[i * 4 + 3] = a;
  }
  src.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, straight.data());
  OIIO::ImageBuf dst;
  const bool ok = c.colorspace.empty()
                      ? OIIO::ImageBufAlgo::ociodisplay(dst, src, c.display, r->view, r->from, "", false, "", "", &config)
                      : OIIO::ImageBufAlgo::colorconvert(dst, src, r->from, c.colorspace, false, "", "", &config);
  if (!ok) return Status::input_error("OCIO config " + *path + ": the output transform failed: " + dst.geterror());
  std::vector<float> out(rgba.data.size());
  dst.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, out.data());
  for (size_t i = 0; i < rgba.pixel_count(); ++i) {
    out[i * 4 + 3] = rgba.data[i * 4 + 3];
    if (!(out[i * 4 + 3] > 0.0f)) out[i * 4] = out[i * 4 + 1] = out[i * 4 + 2] = 0.0f;
  }
  return out;
}

}  // namespace inkwell::gbuffer
