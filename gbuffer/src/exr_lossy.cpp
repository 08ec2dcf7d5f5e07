// Which stored channels a lossy EXR compression changed: the reader warns when a plane it
// decodes comes from one (issue: DWA quantises Blender's Normal.Y by up to 0.015, enough to
// move a crease line). The rules are OpenEXR's (3.1), by compression:
//  - DWAA / DWAB: the DCT is applied by channel name. The default rules every writer uses
//    (ImfDwaCompressor.cpp, initializeDefaultChannelRules) send half and float channels whose
//    name ends in R, G, B, Y, BY or RY (the part after the last '.', case-sensitive) through
//    the lossy DCT; A is run-length coded and every other channel is zlib-compressed
//    (lossless). A file carries the rules it was written with; files written with other rules
//    than the defaults are rare, and then this warning can be wrong (said in the message).
//  - B44 / B44A: half channels are lossy (4x4 blocks to 14 bytes); float and uint are stored
//    as they are.
//  - PXR24: float channels are rounded to 24 bits; half and uint are lossless.
//  - NONE, RLE, ZIPS, ZIP, PIZ: lossless.
#include "exr_common.h"

#include <algorithm>
#include <cctype>

namespace inkwell::gbuffer::detail {

namespace {

bool dwa_lossy_name(const std::string& channel) {
  const size_t dot = channel.rfind('.');
  const std::string suffix = dot == std::string::npos ? channel : channel.substr(dot + 1);
  for (const char* s : {"R", "G", "B", "Y", "BY", "RY"}) {
    if (suffix == s) return true;
  }
  return false;
}

}  // namespace

std::string lossy_storage(const std::string& compression_attribute, OIIO::TypeDesc type, const std::string& channel) {
  // OIIO reports "dwaa", "dwab:45" (with the level), "b44a", "pxr24", ...
  std::string c = compression_attribute.substr(0, compression_attribute.find(':'));
  std::transform(c.begin(), c.end(), c.begin(), [](unsigned char x) { return char(std::tolower(x)); });
  const bool half = type.basetype == OIIO::TypeDesc::HALF, flt = type.basetype == OIIO::TypeDesc::FLOAT;
  if ((c == "dwaa" || c == "dwab") && (half || flt) && dwa_lossy_name(channel)) {
    return c == "dwaa" ? "DWAA" : "DWAB";
  }
  if ((c == "b44" || c == "b44a") && half) return c == "b44" ? "B44" : "B44A";
  if (c == "pxr24" && flt) return "PXR24";
  return "";
}

}  // namespace inkwell::gbuffer::detail
