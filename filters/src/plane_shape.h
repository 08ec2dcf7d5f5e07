// The shape check of a G-buffer plane or mask the filters read (ink.cpp, packed_format.cpp).
#pragma once

#include <inkwell/gbuffer/gbuffer.h>
#include <inkwell/gbuffer/plane.h>
#include <inkwell/gbuffer/status.h>

#include <sstream>
#include <string>

namespace inkwell::filters::detail {

/// Input error "the <what> is WxHxC, expected WxHxC" unless `plane` has gb's size, `channels`
/// channels and that many values. O(1).
template <class T>
Status check_shape(const gbuffer::GBuffer& gb, const Plane<T>& plane, const std::string& what, int channels) {
  if (plane.same_size(gb.width, gb.height) && plane.channels == channels &&
      plane.data.size() == plane.pixel_count() * static_cast<size_t>(channels)) {
    return {};
  }
  std::ostringstream s;
  s << "the " << what << " is " << plane.width << "x" << plane.height << "x" << plane.channels << ", expected "
    << gb.width << "x" << gb.height << "x" << channels;
  return Status::input_error(s.str());
}

}  // namespace inkwell::filters::detail
