// MP4 video from RGB frames, encoded in-process with libavcodec / libavformat.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

namespace dynobs::render {

/// Encoder settings.
struct VideoConfig {
  bool prefer_h264 = true;          ///< libx264 if present, else MPEG-4 part 2
  int crf = 23;                     ///< x264 constant rate factor (lower = better)
  std::string preset = "veryfast";  ///< x264 preset
  int mpeg4_qscale = 4;             ///< fallback encoder's fixed quantiser (2..31)
  int threads = 0;                  ///< encoder threads, 0 = libavcodec's choice
  bool faststart = true;            ///< moov atom first, so players start before the end
  bool quiet = true;                ///< set libav's (process-wide) log level to errors only
  /// Encode on a thread of the writer's own while the caller renders the next frame: write()
  /// copies the frame and returns, at most `queue` frames wait. The file is the same either way.
  /// On by default: on an idle 2-core machine it measured faster (bench_render
  /// BM_RenderAndEncode: 27.3 vs 23.3 frames/s; `dynobs render` of 5 s at avia 6.1 vs 6.6 s wall).
  /// Under load from other work it was slower (12 vs 19 frames/s): libx264 runs frame threads of
  /// its own, and a third thread then competes with llvmpipe's.
  bool background = true;
  int queue = 2;
};

/// Writes an MP4 (H.264 yuv420p, or MPEG-4 when libx264 is absent). Frames go to a temporary
/// file next to `path` that close() renames to `path`; a writer destroyed without close(), or
/// one whose close() failed, removes its temporary file and leaves `path` untouched.
class VideoWriter {
 public:
  /// Opens the encoder and the temporary output. Throws std::invalid_argument (odd or bad size,
  /// bad fps) or std::runtime_error (unwritable path, encoder failure), naming `path`.
  VideoWriter(const std::string& path, int width, int height, int fps, VideoConfig config = {});
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Encodes one frame of width*height*3 bytes, RGB, top row first (in the background: copies
  /// it, waiting while `queue` frames are pending). An encoder error is thrown here or by close().
  void write(const std::uint8_t* rgb);
  /// Flushes the encoder, finishes the MP4 and renames it to its final path (idempotent).
  void close();
  /// Codec name as ffprobe reports it: "h264" or "mpeg4".
  std::string codec() const;
  /// Frames written so far.
  int frames() const;
  /// The final output path.
  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dynobs::render
