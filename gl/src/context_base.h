// What both Context implementations (osmesa_context.cpp, host_context.cpp) keep and report the
// same way: the entry points, the pass cache, the driver's strings, the size limit and the
// default framebuffer's size. Each fills them in its own init and adds make_current and backend.
#pragma once

#include "gl_api.h"
#include "pass_cache.h"

#include <inkwell/gl/context.h>

#include <string>

namespace inkwell::gl::detail {

class ContextBase : public Context {
 public:
  const std::string& renderer() const override { return m_renderer; }
  const std::string& version() const override { return m_version; }
  int width() const override { return m_width; }
  int height() const override { return m_height; }
  SizeLimit max_size() const override { return m_limit; }
  const GlApi& api() const override { return m_api; }
  PassCache& cache() override { return m_cache; }

 protected:
  GlApi m_api;
  PassCache m_cache;
  std::string m_renderer, m_version;
  SizeLimit m_limit;
  int m_width = 0, m_height = 0;
};

}  // namespace inkwell::gl::detail
