#include "dynobs/render/video_writer.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/log.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "av_util.hpp"
#include "dynobs/util/atomic_file.hpp"

namespace dynobs::render {

struct VideoWriter::Impl {
  std::string path, codec_name;
  std::unique_ptr<util::AtomicFile> file;  // the MP4 is written to file->temp_path()
  int width = 0, height = 0, fps = 0, frames = 0;
  bool closed = false;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;

  // The background encoder: frames wait in `pending`, their buffers are reused from `spare`.
  bool background = false;
  std::size_t queue = 2;
  std::thread worker;
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<std::vector<std::uint8_t>> pending;
  std::vector<std::vector<std::uint8_t>> spare;
  bool stopping = false;
  std::exception_ptr error;  // the worker's first failure

  [[noreturn]] void fail(const std::string& what, int code) const {
    throw std::runtime_error("VideoWriter: " + path + ": " + what +
                             (code < 0 ? " (" + detail::av_error_text(code) + ")" : ""));
  }

  void release() {
    sws_freeContext(sws);
    sws = nullptr;
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (format != nullptr) {
      if (format->pb != nullptr) avio_closep(&format->pb);
      avformat_free_context(format);
      format = nullptr;
    }
  }

  // Converts one RGB frame to YUV and encodes it as frame number `index`.
  void encode_rgb(const std::uint8_t* rgb, int index) {
    int rc = av_frame_make_writable(frame);
    if (rc < 0) fail("frame not writable", rc);
    const std::uint8_t* src[1] = {rgb};
    const int src_stride[1] = {3 * width};
    sws_scale(sws, src, src_stride, 0, height, frame->data, frame->linesize);
    frame->pts = index;
    encode(frame);
  }

  // The worker: encodes pending frames in order until stopped; on a failure it keeps the
  // exception and drops what is left.
  void run_worker() {
    int index = 0;
    std::unique_lock<std::mutex> lock(mutex);
    while (true) {
      changed.wait(lock, [&] { return stopping || !pending.empty(); });
      if (pending.empty()) return;  // stopping, and everything encoded
      std::vector<std::uint8_t> rgb = std::move(pending.front());
      pending.pop_front();
      lock.unlock();
      std::exception_ptr failed;
      if (!error) {
        try {
          encode_rgb(rgb.data(), index++);
        } catch (...) {
          failed = std::current_exception();
        }
      }
      lock.lock();
      if (failed && !error) error = failed;
      spare.push_back(std::move(rgb));
      changed.notify_all();
    }
  }

  // Ends the worker once every pending frame is encoded (`drop`: once the current one is).
  void stop_worker(bool drop = false) {
    if (!worker.joinable()) return;
    {
      std::lock_guard<std::mutex> lock(mutex);
      stopping = true;
      if (drop) pending.clear();
    }
    changed.notify_all();
    worker.join();
  }

  // Sends `f` (null: flush) and writes every packet the encoder has ready.
  void encode(const AVFrame* f) {
    int rc = avcodec_send_frame(codec, f);
    if (rc < 0) fail("encoding a frame failed", rc);
    while (true) {
      rc = avcodec_receive_packet(codec, packet);
      if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
      if (rc < 0) fail("receiving a packet failed", rc);
      if (packet->duration <= 0) packet->duration = 1;  // one frame: keeps the last frame's time
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      rc = av_interleaved_write_frame(format, packet);  // takes ownership of the packet's data
      if (rc < 0) fail("writing a packet failed", rc);
    }
  }
};

VideoWriter::VideoWriter(const std::string& path, int width, int height, int fps,
                         VideoConfig config)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.path = path;
  s.width = width;
  s.height = height;
  s.fps = fps;
  s.background = config.background;
  s.queue = static_cast<std::size_t>(std::max(1, config.queue));
  if (width < 16 || height < 16 || width > 8192 || height > 8192) {
    throw std::invalid_argument("VideoWriter: " + path + ": size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is not in 16..8192");
  }
  if (width % 2 != 0 || height % 2 != 0) {
    throw std::invalid_argument("VideoWriter: " + path + ": width and height must be even for " +
                                "yuv420p video (got " + std::to_string(width) + "x" +
                                std::to_string(height) + ")");
  }
  if (fps < 1 || fps > 240) {
    throw std::invalid_argument("VideoWriter: " + path + ": fps " + std::to_string(fps) +
                                " is not in 1..240");
  }
  try {
    s.file = std::make_unique<util::AtomicFile>(path);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("VideoWriter: ") + e.what());
  }
  if (config.quiet) av_log_set_level(AV_LOG_ERROR);
  const std::string& temp = s.file->temp_path();

  try {
    const AVCodec* enc = config.prefer_h264 ? avcodec_find_encoder_by_name("libx264") : nullptr;
    if (enc == nullptr) enc = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
    if (enc == nullptr) s.fail("neither libx264 nor the MPEG-4 encoder is available", 0);
    s.codec_name = avcodec_get_name(enc->id);

    int rc = avformat_alloc_output_context2(&s.format, nullptr, "mp4", temp.c_str());
    if (rc < 0 || s.format == nullptr) s.fail("cannot create an MP4 muxer", rc);
    s.stream = avformat_new_stream(s.format, nullptr);
    s.codec = avcodec_alloc_context3(enc);
    s.frame = av_frame_alloc();
    s.packet = av_packet_alloc();
    if (s.stream == nullptr || s.codec == nullptr || s.frame == nullptr || s.packet == nullptr) {
      s.fail("out of memory", 0);
    }
    s.codec->width = width;
    s.codec->height = height;
    s.codec->time_base = AVRational{1, fps};
    s.codec->framerate = AVRational{fps, 1};
    s.codec->pix_fmt = AV_PIX_FMT_YUV420P;
    s.codec->gop_size = 2 * fps;
    s.codec->thread_count = config.threads;
    if (s.format->oformat->flags & AVFMT_GLOBALHEADER) {
      s.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    }
    AVDictionary* codec_opts = nullptr;
    if (enc->id == AV_CODEC_ID_H264) {
      av_dict_set(&codec_opts, "preset", config.preset.c_str(), 0);
      av_dict_set(&codec_opts, "crf", std::to_string(config.crf).c_str(), 0);
    } else {
      s.codec->flags |= AV_CODEC_FLAG_QSCALE;
      s.codec->global_quality = FF_QP2LAMBDA * config.mpeg4_qscale;
    }
    rc = avcodec_open2(s.codec, enc, &codec_opts);
    av_dict_free(&codec_opts);
    if (rc < 0) s.fail(std::string("cannot open encoder ") + enc->name, rc);
    rc = avcodec_parameters_from_context(s.stream->codecpar, s.codec);
    if (rc < 0) s.fail("cannot set stream parameters", rc);
    s.stream->time_base = s.codec->time_base;

    rc = avio_open(&s.format->pb, temp.c_str(), AVIO_FLAG_WRITE);
    if (rc < 0) s.fail("cannot open " + temp + " for writing", rc);
    AVDictionary* mux_opts = nullptr;
    if (config.faststart) av_dict_set(&mux_opts, "movflags", "+faststart", 0);
    rc = avformat_write_header(s.format, &mux_opts);
    av_dict_free(&mux_opts);
    if (rc < 0) s.fail("cannot write the MP4 header", rc);

    s.frame->format = AV_PIX_FMT_YUV420P;
    s.frame->width = width;
    s.frame->height = height;
    rc = av_frame_get_buffer(s.frame, 0);
    if (rc < 0) s.fail("cannot allocate a frame", rc);
    s.sws = sws_getContext(width, height, AV_PIX_FMT_RGB24, width, height, AV_PIX_FMT_YUV420P,
                           SWS_BILINEAR, nullptr, nullptr, nullptr);
    if (s.sws == nullptr) s.fail("cannot create the RGB to YUV converter", 0);
  } catch (...) {
    s.release();
    s.file->discard();
    throw;
  }
  if (s.background) s.worker = std::thread([&s] { s.run_worker(); });
}

VideoWriter::~VideoWriter() {
  if (!impl_) return;
  impl_->stop_worker(/*drop=*/true);  // not closed: the file is discarded anyway
  impl_->release();  // then the AtomicFile removes the temporary unless it was committed
}

void VideoWriter::write(const std::uint8_t* rgb) {
  Impl& s = *impl_;
  if (s.closed) s.fail("write() after close()", 0);
  if (rgb == nullptr) throw std::invalid_argument("VideoWriter: " + s.path + ": null frame");
  if (!s.background) {
    s.encode_rgb(rgb, s.frames);
    ++s.frames;
    return;
  }
  const std::size_t bytes = static_cast<std::size_t>(s.width) * s.height * 3;
  std::unique_lock<std::mutex> lock(s.mutex);
  s.changed.wait(lock, [&] { return s.error || s.pending.size() < s.queue; });
  if (s.error) std::rethrow_exception(s.error);
  std::vector<std::uint8_t> copy;
  if (!s.spare.empty()) {
    copy = std::move(s.spare.back());
    s.spare.pop_back();
  }
  lock.unlock();
  copy.resize(bytes);
  std::memcpy(copy.data(), rgb, bytes);
  lock.lock();
  s.pending.push_back(std::move(copy));
  lock.unlock();
  s.changed.notify_all();
  ++s.frames;
}

void VideoWriter::close() {
  Impl& s = *impl_;
  if (s.closed) return;
  try {
    s.stop_worker();
    if (s.error) std::rethrow_exception(s.error);
    s.encode(nullptr);
    const int rc = av_write_trailer(s.format);
    if (rc < 0) s.fail("cannot finish the MP4", rc);
    avio_closep(&s.format->pb);
    s.release();
    s.file->commit();
  } catch (...) {
    s.release();
    s.file->discard();
    s.closed = true;  // nothing left to write; the destructor must not retry
    throw;
  }
  s.closed = true;
}

std::string VideoWriter::codec() const {
  return impl_->codec_name;
}

int VideoWriter::frames() const {
  return impl_->frames;
}
const std::string& VideoWriter::path() const {
  return impl_->path;
}

}  // namespace dynobs::render
