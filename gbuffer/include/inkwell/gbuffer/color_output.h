// The output transform of 8- and 16-bit PNG/TIFF images: OpenColorIO's, through OpenImageIO's
// colour config. The planes are scene-linear in the config's working space (its scene_linear
// role unless `working` names another); an output either takes a display and view of the config
// (--display/--view) or one of its colour spaces (--colorspace). Without either, images get the
// exact sRGB encoding (image_write.cpp), config or not. EXR outputs stay scene-linear.
#pragma once

#include <inkwell/gbuffer/plane.h>
#include <inkwell/gbuffer/status.h>

#include <string>
#include <vector>

namespace inkwell::gbuffer {

struct ColorOutput {
  std::string config;      ///< OCIO config file; "" = $OCIO
  std::string working;     ///< colour space the planes are in; "" = the config's scene_linear role
  std::string colorspace;  ///< encode into this colour space of the config, or
  std::string display;     ///< through this display
  std::string view;        ///< and view ("" = the display's default view)
  bool active() const { return !colorspace.empty() || !display.empty(); }
};

/// Usage error unless an active `c` can be applied: a config (c.config or $OCIO) that loads,
/// and display, view, colour spaces it has (the message lists the ones it has); not both a
/// colour space and a display. O(config size); nothing for an inactive `c`.
Status check_color_output(const ColorOutput& c);

/// `rgba` (premultiplied, linear) through c's transform: straight RGBA floats, colour
/// display-encoded, alpha as it was (alpha 0: colour 0). Errors as check_color_output.
Expected<std::vector<float>> apply_color_output(const PlaneF& rgba, const ColorOutput& c);

}  // namespace inkwell::gbuffer
