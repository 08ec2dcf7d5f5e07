// Shells-and-fins fur (Lengyel, Praun, Finkelstein, Hoppe 2001) as a forward pass, drawn as the
// lecture gives it, writing colour, coverage and G-buffer planes for the compositing graph.
//
// The drawing loop (each draw's GL state is recorded in FurResult::draws, read back from GL):
//  1. the base mesh with the innermost (level 0, skin) texture: blending off, z-test on,
//     z-write on;
//  2. shell i = 1..shells: the base geometry moved out along its normals by length * i/shells,
//     textured with the shell at height h = i / shells: blending on, z-test on, z-write off;
//  3. the fins, after all shells: every mesh edge's two vertices sent twice, with w = 0 and
//     w = 1; the vertex shader moves a w = 1 vertex out along its normal by `length`; two
//     triangles per fin with w = (0, 1, 1) and (1, 0, 0). Blending on, z-test on, z-write off;
//     the fin texture is a slice of the strands seen from the side (those within
//     fin_slab_texels, by default the strand diameter); alpha_fin = max(0, 2|sin(V, N)| - 1)
//     fades them in toward the silhouette (fur_shading.glsl, V renormalised per fragment).
// Normals: the welded, area-weighted mean of the face normals at each position (view_mesh), so
// shells do not split at creases or UV seams. Texture coordinates: the mesh's own (OBJ vt,
// TriangleMesh::corner_uvs, at the planar mapping's mean density) when it has them; else a
// face is mapped by the planar projection of its OBJECT-space position along its dominant
// object axis, times texture_scale (tiles per scene unit at the object's size: the model's scale
// factor, the cube root of its determinant, is applied): the fur is fixed to the surface and
// moves with the object (tested: moving object, camera and light together changes no pixel
// beyond rounding). Seams where the axis changes are hidden by the strands' randomness.
// Lighting (fur_shading.glsl): K = Kd sin(N,L)^Pd + Ks sin(N,H)^Ps with N the surface normal as
// the hair direction (the corrected form; see fur_shading.h); colour = fur_color * tint * K * S
// with the shell shadow S = D (1 - S_min) / D_max + S_min, D = the shell's offset (0 at skin).
// Out: premultiplied RGBA32F colour (alpha 1 on the skin), coverage = alpha, and, when
// `gbuffer` is set, a G-buffer: the base mesh plus every shell/fin texel with alpha >=
// gbuffer_alpha, drawn once more with z-write on (normal = the fur's normal, world space;
// planar depth; ids; valid), so image-space inks outline the furry silhouette.
#pragma once

#include <inkwell/fur/fur_pass_params.h>
#include <inkwell/gbuffer/gbuffer.h>
#include <inkwell/gbuffer/status.h>
#include <inkwell/gl/context.h>
#include <inkwell/scene/scene.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace inkwell::gl {

// The parameters are fur's (fur/fur_pass_params.h: a build without GL knows them too).
using fur::FurPassParams;
using fur::validate;

/// The GL state of one draw as glGet* reported it just before the draw call.
struct FurDrawRecord {
  std::string what;   ///< "skin", "shell", "fin", "gbuffer"
  int level = 0;      ///< texture level (skin 0, shell i), 0 for fins
  bool blend = false, depth_test = false, depth_write = false;
  int vertices = 0;
};

struct FurResult {
  PlaneF color;                      ///< RGBA, premultiplied, row 0 = top
  PlaneF coverage;                   ///< 1 channel: colour's alpha
  gbuffer::GBuffer gbuffer;          ///< when FurPassParams::gbuffer (else empty planes)
  std::vector<FurDrawRecord> draws;  ///< in order
  size_t fin_edges = 0;              ///< edges that got a fin (cull_fins: those near the silhouette)
  std::vector<std::string> notes;
};

struct FurTimings {
  double textures_ms = 0;  // shell stack + fin texture (CPU) and their upload
  double prepare_ms = 0;   // geometry (CPU: view space, welded normals, edges) and upload
  double draw_ms = 0;      // skin + shells + fins, up to glFinish
  double gbuffer_ms = 0;   // the G-buffer draws, readback and decode
  double readback_ms = 0;  // colour readback
  size_t triangles = 0;    // base triangles
};

/// Draw the fur of every mesh of `scene` seen by `camera` into `out` (replaced; untouched on
/// error). Errors: bad params or camera (Usage), unreadable shell images (Input), a size above
/// ctx.max_size(), GL failures (Internal). Cost: (shells + 1) draws of the mesh, one of the
/// fins, the same again for the G-buffer; fill ~ shells x covered pixels.
Status render_fur(Context& ctx, const scene::Scene& scene, const gbuffer::Camera& camera, const FurPassParams& p,
                  FurResult& out, FurTimings* timings = nullptr);

/// The fur formulas evaluated by GLSL on this context, one fragment per case, for parity
/// tests against the CPU: out[i] = {fur_lighting(n, l, v, lighting), fin_alpha(v, n),
/// sin_power(cos_angle, p), shell_shadow(d, d_max, s_min)} for case i.
struct FurFormulaCase {
  fur::Vec3f n{0, 0, 1}, l{0, 0, 1}, v{0, 0, 1};
  fur::FurLighting lighting;
  float cos_angle = 0, p = 1;
  float d = 0, d_max = 1, s_min = 0;
};
Status evaluate_fur_formulas(Context& ctx, const std::vector<FurFormulaCase>& cases,
                             std::vector<std::array<float, 4>>& out);

}  // namespace inkwell::gl

namespace inkwell::gl {

/// The fill-rate floor of the shell loop, for the bench: `layers` full-screen triangles of a
/// constant colour blended "over" into a width x height RGBA32F target (the pass's target
/// format), with glFinish; milliseconds of the draws alone. Errors: size above the context's
/// limit (Input), layers outside [1, 4096] (Usage), GL failures (Internal).
Status blend_fill_floor(Context& ctx, int width, int height, int layers, double& ms);

}  // namespace inkwell::gl
