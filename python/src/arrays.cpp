#include "arrays.h"

#include "errors.h"

#include <inkwell/gbuffer/camera.h>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstring>

namespace inkwell::python {
namespace py = pybind11;
namespace {

using Floats = py::array_t<float, py::array::c_style | py::array::forcecast>;

// A read-only view of `data` (rows of width * channels values), kept alive by `owner`.
template <class T>
py::array view(const T* data, int width, int height, int channels, std::shared_ptr<const void> owner) {
  auto* keep = new std::shared_ptr<const void>(std::move(owner));
  py::capsule base(keep, [](void* p) { delete static_cast<std::shared_ptr<const void>*>(p); });
  std::vector<py::ssize_t> shape{height, width}, strides{static_cast<py::ssize_t>(sizeof(T)) * width * channels,
                                                        static_cast<py::ssize_t>(sizeof(T)) * channels};
  if (channels > 1) {
    shape.push_back(channels);
    strides.push_back(sizeof(T));
  }
  py::array a(py::dtype::of<T>(), shape, strides, data, base);
  a.attr("setflags")(py::arg("write") = false);  // NumPy's own call: shared results stay unwritten
  return a;
}

const char* space_name(gbuffer::NormalSpace s) {
  switch (s) {
    case gbuffer::NormalSpace::World: return "world";
    case gbuffer::NormalSpace::View: return "view";
    default: return "unknown";
  }
}

// The array under `key` as a (height, width[, channels]) float32 plane; sets width and height
// from the first plane.
PlaneF to_plane(const py::handle& value, const std::string& key, int channels, int& width, int& height,
                const std::string& where) {
  Floats a;
  try {
    a = Floats::ensure(value);
  } catch (const py::error_already_set&) {
  }
  if (!a) check(Status::usage_error(where + ": \"" + key + "\" is not an array of numbers"));
  const bool shape_ok = channels == 1 ? (a.ndim() == 2 || (a.ndim() == 3 && a.shape(2) == 1))
                                      : (a.ndim() == 3 && a.shape(2) == channels);
  if (!shape_ok) {
    std::string got = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) got += (i ? ", " : "") + std::to_string(a.shape(i));
    got += a.ndim() == 1 ? ",)" : ")";
    check(Status::usage_error(where + ": \"" + key + "\" has shape " + got + ", expected (H, W" +
                              (channels == 1 ? std::string(")") : ", " + std::to_string(channels) + ")")));
  }
  const int h = static_cast<int>(a.shape(0)), w = static_cast<int>(a.shape(1));
  if (width == 0 && height == 0) {
    width = w, height = h;
  } else if (w != width || h != height) {
    check(Status::usage_error(where + ": \"" + key + "\" is " + std::to_string(w) + "x" + std::to_string(h) +
                              ", the other planes " + std::to_string(width) + "x" + std::to_string(height)));
  }
  // The copy without the GIL (`a` holds the array; another thread writing into it meanwhile
  // is the caller's race, as with any NumPy extension that releases the GIL).
  py::gil_scoped_release unlocked;
  PlaneF plane(w, h, channels);
  if (!plane.data.empty()) std::memcpy(plane.data.data(), a.data(), plane.bytes());
  return plane;
}

}  // namespace

py::dict gbuffer_to_dict(std::shared_ptr<const gbuffer::GBuffer> gb) {
  py::dict d;
  for (const auto& entry : gb->planes) {
    const PlaneF& p = entry.second;
    d[py::str(entry.first)] = view(p.data.data(), p.width, p.height, p.channels, gb);
  }
  if (!gb->valid.empty()) d["valid"] = view(gb->valid.data.data(), gb->valid.width, gb->valid.height, 1, gb);
  d["normal_space"] = space_name(gb->normal_space);
  const auto& k = gb->intrinsics;
  d["intrinsics"] = k.known() ? py::object(py::make_tuple(k.fx, k.fy, k.cx, k.cy)) : py::object(py::none());
  d["notes"] = py::cast(gb->notes);
  return d;
}

gbuffer::GBuffer gbuffer_from_dict(const py::dict& d, const std::string& where) {
  gbuffer::GBuffer gb;
  std::string camera;
  py::object valid;
  for (const auto& item : d) {
    const std::string key = py::str(item.first);
    if (key == "valid") {
      valid = py::reinterpret_borrow<py::object>(item.second);
    } else if (key == "normal_space") {
      const std::string s = py::str(item.second);
      if (s == "world") gb.normal_space = gbuffer::NormalSpace::World;
      else if (s == "view") gb.normal_space = gbuffer::NormalSpace::View;
      else if (s != "unknown") check(Status::usage_error(where + ": normal_space \"" + s + "\" is not world, view or unknown"));
    } else if (key == "intrinsics") {
      if (item.second.is_none()) continue;
      const auto k = item.second.cast<std::vector<double>>();
      if (k.size() != 4) check(Status::usage_error(where + ": intrinsics must be (fx, fy, cx, cy)"));
      gb.intrinsics = {k[0], k[1], k[2], k[3]};
    } else if (key == "notes") {
      gb.notes = item.second.cast<std::vector<std::string>>();
    } else if (key == "camera") {
      camera = py::str(item.second);
    } else {
      const auto& names = gbuffer::semantic_names();
      if (std::find(names.begin(), names.end(), key) == names.end()) {
        std::string known;
        for (const auto& n : names) known += n + ", ";
        check(Status::usage_error(where + ": unknown key \"" + key + "\" (planes: " + known +
                                  "and valid, normal_space, intrinsics, camera, notes)"));
      }
      gb.planes[key] = to_plane(item.second, key, gbuffer::semantic_channels(key), gb.width, gb.height, where);
    }
  }
  if (gb.planes.empty()) check(Status::usage_error(where + ": no planes (give at least normal or depth)"));
  {
    py::gil_scoped_release unlocked;  // one pass over every plane
    check(gbuffer::finalize_gbuffer(gb));
  }
  if (valid) {
    int w = gb.width, h = gb.height;
    const PlaneF v = to_plane(valid, "valid", 1, w, h, where);
    for (size_t i = 0; i < v.data.size(); ++i) gb.valid.data[i] = v.data[i] > 0.5f ? 1 : 0;
  }
  if (!camera.empty()) {
    const gbuffer::Camera cam = take(gbuffer::load_camera_json(camera, gbuffer::CameraUse::Normals));
    check(gbuffer::check_camera_fits(gb, cam));
    if (gb.has(gbuffer::kNormal) && gb.normal_space != gbuffer::NormalSpace::View) {
      check(gbuffer::normals_to_view(gb, cam));
    } else {
      gb.intrinsics = {cam.fx, cam.fy, cam.cx, cam.cy};
    }
  }
  return gb;
}

py::object value_to_python(const compositor::Value& v) {
  if (v.type == compositor::ValueType::GBuffer) return gbuffer_to_dict(v.gbuffer);
  const PlaneF& p = *v.plane;
  return view(p.data.data(), p.width, p.height, p.channels, v.plane);
}

}  // namespace inkwell::python
