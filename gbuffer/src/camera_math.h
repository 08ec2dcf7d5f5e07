// Rigid-transform arithmetic that validate(), the camera.json reader and its writer share.
// Private to inkwell_gbuffer.
#pragma once

#include <inkwell/gbuffer/camera.h>

namespace inkwell::gbuffer::detail {

/// Largest |R R^T - I| over the upper-left 3x3 R of m.
double orthonormal_error(const Mat4& m);

/// det of the upper-left 3x3 (< 0: a reflection, which would flip normals).
double rotation_determinant(const Mat4& m);

/// [R t]^-1 = [R^T  -R^T t] with last row (0, 0, 0, 1); m's last row is not read.
Mat4 rigid_inverse(const Mat4& m);

}  // namespace inkwell::gbuffer::detail
