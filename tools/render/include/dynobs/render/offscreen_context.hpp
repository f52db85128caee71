// A headless OpenGL context: OSMesa (software, llvmpipe) rendering into a client RGBA buffer.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

namespace dynobs::render {

/// OSMesa context with an RGBA colour buffer, 24-bit depth and 8-bit stencil. Rows of `pixels()`
/// are stored top-down (OSMESA_Y_UP = 0). Not copyable; one per thread at a time.
class OffscreenContext {
 public:
  /// Creates the context and its width x height buffer. Throws std::runtime_error on failure.
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  /// Makes this context current on the calling thread. Throws std::runtime_error on failure.
  void make_current();
  /// Buffer width in pixels.
  int width() const { return width_; }
  /// Buffer height in pixels.
  int height() const { return height_; }
  /// The RGBA buffer GL renders into (valid after glFinish), top row first.
  const std::uint8_t* pixels() const { return buffer_.data(); }
  /// GL_RENDERER of the context (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)").
  const char* renderer() const;
  /// OSMesaGetProcAddress, for loading GL entry points of this context.
  static void* get_proc_address(const char* name);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace dynobs::render
