#include "gl_api.hpp"

#include <stdexcept>
#include <string>

namespace dynobs::render::detail {

GlApi load_gl_api(GetProcAddress loader) {
  GlApi gl;
#define DYNOBS_GL_LOAD(name)                                                            \
  gl.name = reinterpret_cast<decltype(gl.name)>(loader(#name));                         \
  if (gl.name == nullptr) {                                                             \
    throw std::runtime_error(std::string("OpenGL: the current context has no " #name)); \
  }
  DYNOBS_GL_FUNCTIONS(DYNOBS_GL_LOAD)
#undef DYNOBS_GL_LOAD
  return gl;
}

}  // namespace dynobs::render::detail
