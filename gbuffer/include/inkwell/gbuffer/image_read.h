// Reading a line drawing (a reference such as Blender Freestyle's freestyle.png,
// or an earlier inkwell output) as a 1-channel ink coverage plane.
//
// Any image OpenImageIO reads (PNG, TIFF, EXR, ...), first subimage, data window.
// The rule is shared/tools/ink_score.py's load_ink, so both see the same ink:
//  - no channel given: the alpha when the image has 4 channels (2-channel grey+alpha
//    too, which OpenCV opens as 4), else the mean of the first 3, else the single one;
//  - channel given (a name, or a comma list such as "R,G,B"): those channels, the
//    mean of the first 3 when there are 3 or more, else the first;
//  - 8/16-bit integer data is divided by 255 / 65535 in float, with no colour
//    decode (sRGB values are taken as they are stored); float/half data as is;
//  - NaN -> 0, +Inf -> 1, -Inf -> 0.
// Values are not clamped otherwise; a plain mask comes back in [0, 1].
#pragma once

#include <inkwell/gbuffer/plane.h>
#include <inkwell/gbuffer/status.h>

#include <string>

namespace inkwell::gbuffer {

/// Read `path` as ink coverage (see above). Errors (Input, or Usage for an unknown channel)
/// name the file. Cost: one decode of the image plus O(pixels).
Expected<PlaneF> read_line_image(const std::string& path, const std::string& channel = "");

}  // namespace inkwell::gbuffer
