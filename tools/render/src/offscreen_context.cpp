#include "dynobs/render/offscreen_context.hpp"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

namespace dynobs::render {

struct OffscreenContext::Impl {
  OSMesaContext ctx = nullptr;
};

OffscreenContext::OffscreenContext(int width, int height)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384) {
    throw std::invalid_argument("OffscreenContext: size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is not in 1..16384");
  }
  buffer_.assign(static_cast<size_t>(width) * height * 4, 0);
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         8,
                         OSMESA_PROFILE,
                         OSMESA_COMPAT_PROFILE,
                         0};
  impl_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (impl_->ctx == nullptr) {
    throw std::runtime_error(
        "OffscreenContext: OSMesaCreateContextAttribs failed (RGBA, depth 24)");
  }
  make_current();
  OSMesaPixelStore(OSMESA_Y_UP, 0);
}

OffscreenContext::~OffscreenContext() {
  if (impl_ && impl_->ctx != nullptr) OSMesaDestroyContext(impl_->ctx);
}

void OffscreenContext::make_current() {
  if (!OSMesaMakeCurrent(impl_->ctx, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw std::runtime_error("OffscreenContext: OSMesaMakeCurrent failed");
  }
}

const char* OffscreenContext::renderer() const {
  auto get_string =
      reinterpret_cast<const GLubyte* (*)(GLenum)>(OSMesaGetProcAddress("glGetString"));
  const GLubyte* s = get_string != nullptr ? get_string(GL_RENDERER) : nullptr;
  return s != nullptr ? reinterpret_cast<const char*>(s) : "unknown";
}

void* OffscreenContext::get_proc_address(const char* name) {
  return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
}

}  // namespace dynobs::render
