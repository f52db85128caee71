// PNG stills (libavcodec's PNG encoder), written atomically.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace dynobs::render {

/// Writes width*height*3 RGB bytes (top row first) as an 8-bit RGB PNG: to a temporary name,
/// then renamed to `path`. Throws std::invalid_argument (size, buffer) or std::runtime_error
/// (unwritable path), naming `path`.
void write_png(const std::string& path, int width, int height, const std::uint8_t* rgb);

/// Same, from a vector that must hold exactly width*height*3 bytes.
void write_png(const std::string& path, int width, int height,
               const std::vector<std::uint8_t>& rgb);

}  // namespace dynobs::render
