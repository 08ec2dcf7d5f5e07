// NumPy <-> inkwell planes. Out of inkwell: views of the planes' own memory (no copy), kept
// alive by the array and read-only (results are shared and immutable). Into inkwell: one copy
// into the planes a GBuffer owns (its planes are std::vectors), converted to float32.
#pragma once

#include <inkwell/compositor/value.h>
#include <inkwell/gbuffer/gbuffer.h>

#include <pybind11/pybind11.h>

#include <memory>
#include <string>

namespace inkwell::python {

/// {"color": (H, W, 4), "normal": (H, W, 3), "depth": (H, W), "object_id", "material_id",
/// "valid": (H, W) uint8, "normal_space": "world" | "view" | "unknown",
/// "intrinsics": (fx, fy, cx, cy) or None, "notes": [str]}: the planes it has, as views.
pybind11::dict gbuffer_to_dict(std::shared_ptr<const gbuffer::GBuffer> gb);

/// The same dict back into a finalized GBuffer (planes copied as float32; "valid", when given,
/// replaces the mask derived from depth; "camera": a camera.json path rotates world normals to
/// view space and gives the intrinsics, as read_exr's camera does). Usage errors name `where`
/// and the key: an unknown key, a wrong shape or size, a plane with the wrong channel count.
gbuffer::GBuffer gbuffer_from_dict(const pybind11::dict& d, const std::string& where);

/// A graph output: Image (H, W, 4) float32, Mask (H, W) float32, GBuffer a dict as above.
pybind11::object value_to_python(const compositor::Value& v);

}  // namespace inkwell::python
