// host_ink: a tiny "host renderer" that already has an OpenGL context and runs inkwell's ink
// pass inside it, on its own textures, without any readback in between:
//  1. creates its own OSMesa 3.3 core context (standing in for the renderer's EGL/GLX one),
//  2. "renders" a G-buffer (a ray-traced sphere and a tilted box, depth + view normals +
//     object ids) and uploads it with plain GL calls, rows in GL order (bottom row first),
//  3. wraps its context with gl::adopt_current_context and calls gl::detect_ink_textures into
//     an RGBA8 texture of its own (black ink, alpha = coverage),
//  4. reads that texture back itself and checks the ink: a ring on the sphere's silhouette,
//     the box's outline and its creases, nothing inside the sphere or on the background.
// Uses only inkwell's public headers (no OpenCV, OIIO or GL type crosses them).
// Prints "host_ink: ok: ..." and exits 0, or names what failed and exits 1.
#include <GL/glcorearb.h>
// glcorearb.h before osmesa.h: the core prototypes, not the compatibility gl.h.
#include <GL/osmesa.h>

#include <inkwell/gl/host_context.h>
#include <inkwell/gl/ink_gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace {

constexpr int kW = 480, kH = 320;
constexpr double kF = 0.9 * kW;  // focal length, pixels
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

struct Vec {
  double x, y, z;
};
Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec operator*(double s, Vec a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// What the host's G-buffer pass writes per pixel (row 0 = the top of the image here).
struct GBuffer {
  std::vector<float> depth, normal, object;
  std::vector<int> face;  // box face index (for the expected creases), -1 elsewhere
};

// The box: centre, orthonormal axes (rows), half size.
struct Box {
  Vec c;
  Vec axis[3];
  double half;
};

Box tilted_box() {
  const double a = 35 * kPi / 180, b = 25 * kPi / 180;  // about y, then about x
  const Vec ux{std::cos(a), 0, -std::sin(a)}, uy{0, 1, 0}, uz{std::sin(a), 0, std::cos(a)};
  auto rot_x = [&](Vec v) {
    return Vec{v.x, std::cos(b) * v.y - std::sin(b) * v.z, std::sin(b) * v.y + std::cos(b) * v.z};
  };
  return {{0.9, -0.1, -5.2}, {rot_x(ux), rot_x(uy), rot_x(uz)}, 0.6};
}

// Camera at the origin looking down -z (+y up): the view space of gbuffer.h.
GBuffer render() {
  GBuffer g;
  const size_t n = static_cast<size_t>(kW) * kH;
  g.depth.assign(n, 1e10f);  // a Blender-style background depth
  g.normal.assign(n * 3, 0.f);
  g.object.assign(n, 0.f);
  g.face.assign(n, -1);
  const Vec sphere{-0.7, 0.05, -4.0};
  const double radius = 0.8;
  const Box box = tilted_box();
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      Vec d{(x + 0.5 - kW / 2.0) / kF, -(y + 0.5 - kH / 2.0) / kF, -1};
      d = (1 / std::sqrt(dot(d, d))) * d;
      double best = kInf;
      Vec normal{0, 0, 0};
      float id = 0;
      int face = -1;
      // Sphere: |t d - c|^2 = r^2.
      const double b = dot(d, sphere), disc = b * b - (dot(sphere, sphere) - radius * radius);
      if (disc >= 0) {
        const double t = b - std::sqrt(disc);
        if (t > 0 && t < best) best = t, normal = (1 / radius) * (t * d - sphere), id = 1, face = -1;
      }
      // Box: slabs along its three axes.
      double t0 = -kInf, t1 = kInf;
      int entry = -1;
      double sign = 1;
      for (int k = 0; k < 3; ++k) {
        const double o = dot(Vec{0, 0, 0} - box.c, box.axis[k]), v = dot(d, box.axis[k]);
        double a = (-box.half - o) / v, c = (box.half - o) / v;
        const double s = a < c ? -1 : 1;  // the face the ray enters through
        if (a > c) std::swap(a, c);
        if (a > t0) t0 = a, entry = k, sign = s;
        t1 = std::min(t1, c);
      }
      if (t0 <= t1 && t0 > 0 && t0 < best) {
        best = t0, normal = sign * box.axis[entry], id = 2, face = entry * 2 + (sign > 0);
      }
      if (best == kInf) continue;
      const size_t i = static_cast<size_t>(y) * kW + x;
      g.depth[i] = static_cast<float>(best * -d.z);  // planar depth
      g.normal[i * 3] = static_cast<float>(normal.x);
      g.normal[i * 3 + 1] = static_cast<float>(normal.y);
      g.normal[i * 3 + 2] = static_cast<float>(normal.z);
      g.object[i] = id;
      g.face[i] = face;
    }
  return g;
}

// The host's own GL: the few entry points it uses, through OSMesa's loader.
struct Gl {
  PFNGLGENTEXTURESPROC GenTextures;
  PFNGLBINDTEXTUREPROC BindTexture;
  PFNGLTEXIMAGE2DPROC TexImage2D;
  PFNGLPIXELSTOREIPROC PixelStorei;
  PFNGLGENFRAMEBUFFERSPROC GenFramebuffers;
  PFNGLBINDFRAMEBUFFERPROC BindFramebuffer;
  PFNGLFRAMEBUFFERTEXTURE2DPROC FramebufferTexture2D;
  PFNGLREADPIXELSPROC ReadPixels;
  PFNGLGETSTRINGPROC GetString;
};

template <class T>
bool load(T& fn, const char* name) {
  fn = reinterpret_cast<T>(OSMesaGetProcAddress(name));
  return fn != nullptr;
}

// `data` rows top first, uploaded bottom row first (GL's convention, as a rendered target is).
GLuint upload(const Gl& gl, GLint internal, GLenum format, int channels, const std::vector<float>& data) {
  std::vector<float> rows(data.size());
  const size_t row = static_cast<size_t>(kW) * channels;
  for (int y = 0; y < kH; ++y)
    std::copy_n(&data[static_cast<size_t>(y) * row], row, &rows[static_cast<size_t>(kH - 1 - y) * row]);
  GLuint t = 0;
  gl.GenTextures(1, &t);
  gl.BindTexture(GL_TEXTURE_2D, t);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, internal, kW, kH, 0, format, GL_FLOAT, rows.data());
  return t;
}

void* current_context() { return static_cast<void*>(OSMesaGetCurrentContext()); }

int fail(const char* what) {
  std::fprintf(stderr, "host_ink: %s\n", what);
  return 1;
}

}  // namespace

int main() {
  // 1. The host's context (a renderer would already have one).
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext host = OSMesaCreateContextAttribs(attribs, nullptr);
  std::vector<unsigned char> window(static_cast<size_t>(kW) * kH * 4);
  if (!host || !OSMesaMakeCurrent(host, window.data(), GL_UNSIGNED_BYTE, kW, kH)) {
    return fail("cannot create an OSMesa 3.3 core context");
  }
  Gl gl{};
  if (!load(gl.GenTextures, "glGenTextures") || !load(gl.BindTexture, "glBindTexture") ||
      !load(gl.TexImage2D, "glTexImage2D") || !load(gl.PixelStorei, "glPixelStorei") ||
      !load(gl.GenFramebuffers, "glGenFramebuffers") || !load(gl.BindFramebuffer, "glBindFramebuffer") ||
      !load(gl.FramebufferTexture2D, "glFramebufferTexture2D") || !load(gl.ReadPixels, "glReadPixels") ||
      !load(gl.GetString, "glGetString")) {
    return fail("missing GL entry points");
  }

  // 2. Its G-buffer pass, as textures: planar depth R32F, view normals RGB16F, object id R32F.
  const GBuffer g = render();
  inkwell::gl::InkTextureInputs in;
  in.width = kW;
  in.height = kH;
  in.depth = upload(gl, GL_R32F, GL_RED, 1, g.depth);
  in.normal = upload(gl, GL_RGB16F, GL_RGB, 3, g.normal);
  in.object_id = upload(gl, GL_R32F, GL_RED, 1, g.object);
  in.normal_space = inkwell::gbuffer::NormalSpace::View;
  in.intrinsics = {kF, kF, kW / 2.0, kH / 2.0};
  in.top_row_first = false;  // texel row 0 is the bottom of the image
  GLuint ink = 0;
  gl.GenTextures(1, &ink);
  gl.BindTexture(GL_TEXTURE_2D, ink);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kW, kH, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);

  // 3. inkwell inside the host's context: black ink, premultiplied, alpha = coverage.
  {
    auto ctx = inkwell::gl::adopt_current_context(&OSMesaGetProcAddress, &current_context);
    if (!ctx) return fail(ctx.status().message().c_str());
    inkwell::filters::InkParams p;
    p.width_px = 2.5f;
    std::vector<std::string> notes;
    const inkwell::Status s = inkwell::gl::detect_ink_textures(**ctx, in, p, ink, {}, &notes);
    if (!s.ok()) return fail(s.message().c_str());
    for (const auto& note : notes) std::printf("host_ink: note: %s\n", note.c_str());
  }  // the Context deletes inkwell's GL objects here, with the host's context current

  // 4. The host reads its ink texture through its own framebuffer and checks it.
  GLuint fbo = 0;
  gl.GenFramebuffers(1, &fbo);
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, ink, 0);
  std::vector<unsigned char> rgba(static_cast<size_t>(kW) * kH * 4);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  auto alpha = [&](int x, int y) { return rgba[(static_cast<size_t>(kH - 1 - y) * kW + x) * 4 + 3] / 255.0; };
  auto id = [&](int x, int y) { return g.object[static_cast<size_t>(y) * kW + x]; };
  auto near_other = [&](int x, int y, int r) {  // another id (or the image edge) within r px
    for (int j = y - r; j <= y + r; ++j)
      for (int i = x - r; i <= x + r; ++i)
        if (i < 0 || j < 0 || i >= kW || j >= kH || id(i, j) != id(x, y)) return true;
    return false;
  };
  int ring = 0, ring_inked = 0, outline = 0, outline_inked = 0, crease = 0, crease_inked = 0;
  int interior = 0, interior_inked = 0, background = 0, background_inked = 0;
  for (int y = 1; y + 1 < kH; ++y)
    for (int x = 1; x + 1 < kW; ++x) {
      const float o = id(x, y);
      const double a = alpha(x, y);
      if (o != 0 && near_other(x, y, 1)) {
        (o == 1 ? ring : outline) += 1;
        (o == 1 ? ring_inked : outline_inked) += a >= 0.5;
      } else if (o == 2 && (g.face[static_cast<size_t>(y) * kW + x] != g.face[static_cast<size_t>(y) * kW + x + 1] ||
                            g.face[static_cast<size_t>(y) * kW + x] != g.face[static_cast<size_t>(y + 1) * kW + x])) {
        crease += 1;
        crease_inked += a >= 0.5;
      } else if (o == 1 && !near_other(x, y, 6)) {
        interior += 1;
        interior_inked += a > 0.01;
      } else if (o == 0 && !near_other(x, y, 6)) {
        background += 1;
        background_inked += a > 0;
      }
    }
  const bool ok = ring > 0 && ring_inked >= 0.95 * ring && outline > 0 && outline_inked >= 0.95 * outline &&
                  crease > 0 && crease_inked >= 0.9 * crease && interior_inked <= 0.01 * interior &&
                  background_inked == 0;
  std::printf("host_ink: %s: %dx%d on %s; sphere silhouette %d/%d px inked, box outline %d/%d, box creases %d/%d, "
              "sphere interior %d/%d, background %d/%d\n",
              ok ? "ok" : "FAILED", kW, kH, reinterpret_cast<const char*>(gl.GetString(GL_RENDERER)), ring_inked, ring,
              outline_inked, outline, crease_inked, crease, interior_inked, interior, background_inked, background);
  OSMesaDestroyContext(host);
  return ok ? 0 : 1;
}
