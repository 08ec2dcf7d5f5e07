// gl::render_gbuffer per format (float32, rgba16, rgba8) at 960x540 and 1920x1080: median of
// 10 runs (after one warm-up that builds the program and the targets), split into upload,
// draw, readback (glReadPixels) and decode (unpack_gbuffer, ids, NaN guard: CPU only).
// On this sandbox fresh pages cost ~2 ms per MB on first touch, and readback and decode write
// 24 + ~40 bytes per pixel into new buffers: min is printed beside the median. To see the
// cost without those faults (glibc keeping freed memory for reuse), run with
// GLIBC_TUNABLES=glibc.malloc.mmap_threshold=33554432:glibc.malloc.trim_threshold=4294967296
// Scene: ../shared/data/scenes/suzanne_trio (7022 triangles) when it is there (argv[1], or
// INKWELL_SHARED_DATA, or the path compiled in), else a procedural one of similar size.
// Then instances: one 1152-triangle sphere placed n times beside the same triangles merged into
// one mesh, upload (the CPU flatten and the buffer upload) in ns per triangle: instances must
// cost what their triangles cost (median of 3 runs after a warm-up, 960x540 float32).
// Prints figures only; nothing is asserted (STYLE.md §7).
#include <inkwell/gl/context.h>
#include <inkwell/gl/gbuffer_pass.h>
#include <inkwell/scene/scene.h>

#include "bench_util.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace gbuffer = inkwell::gbuffer;
namespace scene = inkwell::scene;

using inkwell::bench::median;

// A 24x24 UV sphere (1152 triangles) of `radius` around `centre`, with the given ids.
scene::TriangleMesh sphere(double radius, const std::array<double, 3>& centre, int object_id, int material_id) {
  const double pi = 3.14159265358979323846;
  const int n = 24;
  scene::TriangleMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double th = pi * j / n, ph = 2 * pi * i / n;
      const double d[3] = {std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph)};
      for (int c = 0; c < 3; ++c) m.positions.push_back(float(centre[size_t(c)] + radius * d[c]));
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 2, e = a + n + 1;
      m.indices.insert(m.indices.end(), {a, b, c, a, c, e});
    }
  m.object_id.assign(m.indices.size() / 3, object_id);
  m.material_id.assign(m.indices.size() / 3, material_id);
  return m;
}

// 12 UV spheres (~13k triangles) on a ground quad, seen by a look-at camera.
scene::Scene procedural(gbuffer::Camera& cam) {
  scene::Scene s;
  for (int k = 0; k < 12; ++k) {
    const double cx = (k % 4) * 2.5 - 3.75, cz = -(k / 4) * 2.5 - 4;
    s.meshes.push_back({"sphere" + std::to_string(k), sphere(1, {cx, 1, cz}, k + 2, 2), scene::identity()});
  }
  scene::TriangleMesh ground;
  ground.positions = {-50, 0, 50, 50, 0, 50, 50, 0, -50, -50, 0, -50};
  ground.indices = {0, 1, 2, 0, 2, 3};
  ground.object_id = {1, 1};
  ground.material_id = {1, 1};
  s.meshes.push_back({"ground", std::move(ground), scene::identity()});
  cam = *gbuffer::look_at_camera({0, 3, 4}, {0, 0.5, -6}, {0, 1, 0}, 40, 960, 540, 0.1, 200);
  return s;
}

// Median upload time (ms) of render_gbuffer on `s`; negative on an error (printed).
double upload_ms(inkwell::gl::Context& ctx, const scene::Scene& s, const gbuffer::Camera& cam) {
  std::vector<double> up;
  for (int r = 0; r <= 3; ++r) {
    inkwell::gbuffer::GBuffer gb;
    inkwell::gl::GBufferPassTimings t;
    const inkwell::Status st = inkwell::gl::render_gbuffer(ctx, s, cam, {}, gb, &t);
    if (!st) {
      std::fprintf(stderr, "%s\n", st.message().c_str());
      return -1;
    }
    if (r > 0) up.push_back(t.upload_ms);
  }
  return median(up);
}

// n spheres on a grid in the z = -6 plane, as n instances and as one merged mesh.
int instances(inkwell::gl::Context& ctx) {
  const gbuffer::Camera cam = *gbuffer::look_at_camera({0, 0, 40}, {0, 0, -6}, {0, 1, 0}, 60, 960, 540, 0.1, 200);
  const scene::TriangleMesh one = sphere(0.4, {0, 0, 0}, 1, 1);
  std::printf("\n%-10s %10s %12s %12s %12s %12s\n", "instances", "triangles", "inst_ms", "merged_ms", "inst_ns/tri",
              "merged_ns/tri");
  for (int n : {1, 10, 100, 1000, 4000}) {
    const int side = int(std::ceil(std::sqrt(double(n))));
    scene::Scene inst, merged;
    scene::TriangleMesh all;
    for (int k = 0; k < n; ++k) {
      scene::Mat4 m = scene::identity();
      m[0][3] = (k % side - side / 2.0) * 50.0 / side;
      m[1][3] = (k / side - side / 2.0) * 50.0 / side;
      m[2][3] = -6;
      inst.meshes.push_back({"sphere" + std::to_string(k), one, m});
      const std::uint32_t base = std::uint32_t(all.positions.size() / 3);
      for (size_t v = 0; v < one.positions.size(); v += 3)
        for (int c = 0; c < 3; ++c) all.positions.push_back(float(one.positions[v + size_t(c)] + m[size_t(c)][3]));
      for (std::uint32_t i : one.indices) all.indices.push_back(base + i);
    }
    all.object_id.assign(all.indices.size() / 3, 1);
    all.material_id.assign(all.indices.size() / 3, 1);
    merged.meshes.push_back({"merged", std::move(all), scene::identity()});
    const double a = upload_ms(ctx, inst, cam), b = upload_ms(ctx, merged, cam);
    if (a < 0 || b < 0) return 4;
    const double tri = double(inst.triangle_count());
    std::printf("%-10d %10.0f %12.2f %12.2f %12.1f %12.1f\n", n, tri, a, b, a * 1e6 / tri, b * 1e6 / tri);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string root = inkwell::bench::shared_data_root(argc > 1 ? argv[1] : nullptr);
  const std::filesystem::path dir = std::filesystem::path(root) / "scenes" / "suzanne_trio";
  scene::Scene sc;
  gbuffer::Camera cam;
  std::string what;
  if (!root.empty() && std::filesystem::exists(dir / "scene.json")) {
    auto s = scene::load_scene((dir / "scene.json").string());
    auto c = gbuffer::load_camera_json((dir / "camera.json").string(), gbuffer::CameraUse::Render);
    if (!s || !c) {
      std::fprintf(stderr, "%s\n", (!s ? s.status() : c.status()).message().c_str());
      return 3;
    }
    sc = std::move(*s);
    cam = *c;
    what = "suzanne_trio";
  } else {
    sc = procedural(cam);
    what = "procedural (no ../shared/data/scenes/suzanne_trio)";
  }
  inkwell::gl::ContextParams cp;
  cp.major = 3, cp.minor = 3;  // what render_file asks for
  auto ctx = inkwell::gl::create_offscreen_context(cp);
  if (!ctx) {
    std::fprintf(stderr, "%s\n", ctx.status().message().c_str());
    return 3;
  }
  std::printf("renderer: %s | %s\nscene: %s, %zu triangles\n", (*ctx)->renderer().c_str(), (*ctx)->version().c_str(),
              what.c_str(), sc.triangle_count());
  std::printf("%-10s %-8s %10s %10s %12s %10s %10s %10s\n", "size", "format", "upload_ms", "draw_ms", "readback_ms",
              "decode_ms", "total_ms", "(min)");
  constexpr int kRuns = 10;
  for (const auto& [w, h] : {std::pair{960, 540}, std::pair{1920, 1080}}) {
    const gbuffer::Camera c = gbuffer::resized(cam, w, h);
    for (auto f : {inkwell::filters::GBufferFormat::Float32, inkwell::filters::GBufferFormat::Rgba16,
                   inkwell::filters::GBufferFormat::Rgba8}) {
      inkwell::gl::GBufferPassParams p;
      p.format = f;
      std::vector<double> up, draw, read, decode, total;
      for (int r = 0; r <= kRuns; ++r) {
        inkwell::gbuffer::GBuffer gb;
        inkwell::gl::GBufferPassTimings t;
        const inkwell::Status s = inkwell::gl::render_gbuffer(**ctx, sc, c, p, gb, &t);
        if (!s) {
          std::fprintf(stderr, "%s\n", s.message().c_str());
          return 4;
        }
        if (r == 0) continue;  // warm-up: program build, target allocation
        up.push_back(t.upload_ms);
        draw.push_back(t.draw_ms);
        read.push_back(t.readback_ms);
        decode.push_back(t.decode_ms);
        total.push_back(t.upload_ms + t.draw_ms + t.readback_ms + t.decode_ms);
      }
      std::printf("%4dx%-5d %-8s %10.2f %10.2f %12.2f %10.2f %10.2f %10.2f\n", w, h, inkwell::filters::to_string(f),
                  median(up), median(draw), median(read), median(decode), median(total),
                  *std::min_element(total.begin(), total.end()));
    }
  }
  return instances(**ctx);
}
