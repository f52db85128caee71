// Small libav helpers shared by the PNG and video writers. Internal.
#pragma once

extern "C" {
#include <libavutil/error.h>
}

#include <string>

namespace dynobs::render::detail {

/// libav's message for an AVERROR code.
inline std::string av_error_text(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

}  // namespace dynobs::render::detail
