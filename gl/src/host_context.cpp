// adopt_current_context: a Context over the host's own current GL context. It owns nothing but
// the GL objects inkwell's passes create in it, and deletes those when destroyed.
#include "context_base.h"
#include "mesh_pass.h"

#include <inkwell/gl/host_context.h>

#include <algorithm>
#include <string>

namespace inkwell::gl {

namespace {

class HostContext final : public detail::ContextBase {
 public:
  ~HostContext() override {
    // Deleting names in a context other than the one they were made in would delete that
    // context's objects: with a query, do nothing unless ours is current.
    if (!m_api.DeleteTextures || (m_query && m_query() != m_native) || (!m_query && !m_api.GetString(GL_VERSION))) {
      return;
    }
    release_objects();
  }

  Status init(ProcLoader load, CurrentContextQuery query) {
    if (!load) return Status::input_error("OpenGL: adopt_current_context needs the host's GetProcAddress");
    m_query = query;
    if (query) {
      m_native = query();
      if (!m_native) return Status::input_error("OpenGL: adopt_current_context: no context is current on this thread");
    }
    if (const std::string missing = detail::load_gl_api(m_api, load); !missing.empty()) {
      return Status::input_error("OpenGL: the host's context has no entry point " + missing + " (needs 3.3 core)");
    }
    const GLubyte* r = m_api.GetString(GL_RENDERER);
    const GLubyte* v = m_api.GetString(GL_VERSION);
    if (!r || !v) return Status::input_error("OpenGL: adopt_current_context: no context is current on this thread");
    m_renderer = reinterpret_cast<const char*>(r);
    m_version = reinterpret_cast<const char*>(v);
    GLint major = 0, minor = 0, tex = 0, dims[2] = {0, 0}, viewport[4] = {0, 0, 0, 0};
    m_api.GetIntegerv(GL_MAJOR_VERSION, &major);
    m_api.GetIntegerv(GL_MINOR_VERSION, &minor);
    if (major * 10 + minor < 33) {
      return Status::input_error("OpenGL: the host's context is " + m_version + " on " + m_renderer +
                                 "; inkwell needs 3.3 or later");
    }
    m_api.GetIntegerv(GL_MAX_TEXTURE_SIZE, &tex);
    m_api.GetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
    m_api.GetIntegerv(GL_VIEWPORT, viewport);
    m_limit = {std::min(tex, dims[0]), std::min(tex, dims[1])};
    m_width = viewport[2];
    m_height = viewport[3];
    return {};
  }

  Status make_current() override {
    if (m_query ? m_query() == m_native : m_api.GetString(GL_VERSION) != nullptr) return {};
    return Status::input_error("OpenGL: the adopted host context (" + m_renderer +
                               ") is not current on this thread: make it current before calling inkwell");
  }
  const char* backend() const override { return "host"; }

 private:
  // Every GL name a PassCache member holds (glDelete* skips 0). A pass that adds a member to
  // PassCache adds its names here.
  void release_objects() {
    detail::PassCache& c = m_cache;
    const detail::GlApi& gl = m_api;
    if (c.separable) gl.DeleteProgram(c.separable);
    for (const auto& [name, prog] : c.programs) gl.DeleteProgram(prog);
    gl.DeleteTextures(3, c.tex);
    gl.DeleteFramebuffers(2, c.fbo);
    gl.DeleteVertexArrays(1, &c.vao);
    gl.DeleteFramebuffers(1, &c.read_fbo);
    gl.DeleteVertexArrays(1, &c.gbuffer.vao);
    gl.DeleteBuffers(1, &c.gbuffer.vbo);
    detail::delete_targets(gl, c.gbuffer.targets);
    gl.DeleteTextures(detail::InkPassCache::kTextures, c.ink.tex);
    gl.DeleteFramebuffers(detail::InkPassCache::kFramebuffers, c.ink.fbo);
    gl.DeleteVertexArrays(1, &c.ink.vao);
    gl.DeleteSamplers(1, &c.ink.sampler);
    gl.DeleteTextures(1, &c.toon.ramp);
    gl.DeleteTextures(1, &c.toon.materials);
    gl.DeleteVertexArrays(1, &c.toon.vao);
    gl.DeleteBuffers(1, &c.toon.vbo);
    detail::delete_targets(gl, c.toon.targets);
    const GLuint sil_arrays[] = {c.silhouette.tri_vao, c.silhouette.edge_vao, c.silhouette.angle_vao};
    const GLuint sil_buffers[] = {c.silhouette.tri_vbo, c.silhouette.edge_vbo, c.silhouette.angle_vbo};
    gl.DeleteVertexArrays(3, sil_arrays);
    gl.DeleteBuffers(3, sil_buffers);
    detail::delete_targets(gl, c.silhouette.targets);
    const GLuint fur_arrays[] = {c.fur.base_vao, c.fur.fin_vao, c.fur.strand_vao};
    const GLuint fur_buffers[] = {c.fur.base_vbo, c.fur.fin_vbo, c.fur.strand_vbo};
    const GLuint fur_textures[] = {c.fur.shells, c.fur.fin_texture};
    gl.DeleteVertexArrays(3, fur_arrays);
    gl.DeleteBuffers(3, fur_buffers);
    gl.DeleteTextures(2, fur_textures);
    detail::delete_targets(gl, c.fur.color);
    detail::delete_targets(gl, c.fur.gbuffer);
    gl.DeleteVertexArrays(1, &c.blend.vao);
    gl.DeleteFramebuffers(1, &c.blend.fbo);
    c = detail::PassCache{};
  }

  CurrentContextQuery m_query = nullptr;
  void* m_native = nullptr;
};

}  // namespace

Expected<std::unique_ptr<Context>> adopt_current_context(ProcLoader get_proc_address,
                                                         CurrentContextQuery current_context) {
  auto ctx = std::make_unique<HostContext>();
  INKWELL_TRY(ctx->init(get_proc_address, current_context));
  return std::unique_ptr<Context>(std::move(ctx));
}

}  // namespace inkwell::gl
