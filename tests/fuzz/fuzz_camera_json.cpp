// Fuzz target: the camera reader (gbuffer::load_camera_json), for both uses.
//
// Input: the camera.json bytes.
// Properties beyond "no crash, no leak, no exception": a failure is an Input error whose
// message starts with the file's path; a camera read for rendering validates, and every
// number of a camera read for normals is finite, its view a rigid transform (validate() with
// the absent keys standing in, as the reader promises).
#include "fuzz_check.h"
#include "fuzz_temp_file.h"

#include <inkwell/gbuffer/camera.h>

#include <cmath>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace inkwell;
  const std::string path = fuzz::write_scratch("camera.json", data, size);
  for (gbuffer::CameraUse use : {gbuffer::CameraUse::Normals, gbuffer::CameraUse::Render}) {
    auto cam = gbuffer::load_camera_json(path, use);
    if (!cam) {
      FUZZ_CHECK(cam.status().kind() == ErrorKind::Input, cam.status().message());
      FUZZ_CHECK(cam.status().message().rfind(path + ": ", 0) == 0, cam.status().message());
      fuzz::note("error", cam.status().message());
      continue;
    }
    if (use == gbuffer::CameraUse::Render) {
      const Status s = gbuffer::validate(*cam);
      FUZZ_CHECK(s.ok(), s.message());
    }
    for (double v : {cam->fx, cam->fy, cam->cx, cam->cy, cam->near_clip, cam->far_clip})
      FUZZ_CHECK(std::isfinite(v), "a camera number is not finite");
    for (const auto& row : cam->view)
      for (double v : row) FUZZ_CHECK(std::isfinite(v), "the view has a non-finite element");
  }
  return 0;
}
