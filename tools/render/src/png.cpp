#include "dynobs/render/png.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
}

#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <stdexcept>

#include "av_util.hpp"
#include "dynobs/util/atomic_file.hpp"

namespace dynobs::render {
namespace {

struct CodecDeleter {
  void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
};
struct FrameDeleter {
  void operator()(AVFrame* f) const { av_frame_free(&f); }
};
struct PacketDeleter {
  void operator()(AVPacket* p) const { av_packet_free(&p); }
};

}  // namespace

void write_png(const std::string& path, int width, int height, const std::uint8_t* rgb) {
  auto fail = [&](const std::string& what, int code) {
    throw std::runtime_error("write_png: " + path + ": " + what +
                             (code < 0 ? " (" + detail::av_error_text(code) + ")" : ""));
  };
  if (width < 1 || height < 1 || width > 16384 || height > 16384) {
    throw std::invalid_argument("write_png: " + path + ": size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is not in 1..16384");
  }
  if (rgb == nullptr) throw std::invalid_argument("write_png: " + path + ": null pixel buffer");
  std::optional<util::AtomicFile> file;
  try {
    file.emplace(path);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("write_png: ") + e.what());
  }

  const AVCodec* enc = avcodec_find_encoder(AV_CODEC_ID_PNG);
  if (enc == nullptr) fail("libavcodec has no PNG encoder", 0);
  std::unique_ptr<AVCodecContext, CodecDeleter> ctx(avcodec_alloc_context3(enc));
  std::unique_ptr<AVFrame, FrameDeleter> frame(av_frame_alloc());
  std::unique_ptr<AVPacket, PacketDeleter> packet(av_packet_alloc());
  if (!ctx || !frame || !packet) fail("out of memory", 0);
  ctx->width = width;
  ctx->height = height;
  ctx->pix_fmt = AV_PIX_FMT_RGB24;
  ctx->time_base = AVRational{1, 1};
  int rc = avcodec_open2(ctx.get(), enc, nullptr);
  if (rc < 0) fail("cannot open the PNG encoder", rc);
  frame->format = AV_PIX_FMT_RGB24;
  frame->width = width;
  frame->height = height;
  rc = av_frame_get_buffer(frame.get(), 0);
  if (rc < 0) fail("cannot allocate a frame", rc);
  for (int y = 0; y < height; ++y) {
    std::memcpy(frame->data[0] + static_cast<size_t>(y) * frame->linesize[0],
                rgb + static_cast<size_t>(y) * width * 3, static_cast<size_t>(width) * 3);
  }
  frame->pts = 0;
  rc = avcodec_send_frame(ctx.get(), frame.get());
  if (rc < 0) fail("encoding failed", rc);
  rc = avcodec_send_frame(ctx.get(), nullptr);
  if (rc < 0) fail("flushing the encoder failed", rc);
  rc = avcodec_receive_packet(ctx.get(), packet.get());
  if (rc < 0) fail("the PNG encoder produced no image", rc);

  const std::string& temp = file->temp_path();
  std::FILE* f = std::fopen(temp.c_str(), "wb");
  if (f == nullptr) fail("cannot open " + temp + " for writing", 0);
  const size_t n = static_cast<size_t>(packet->size);
  const bool ok = std::fwrite(packet->data, 1, n, f) == n;
  if (std::fclose(f) != 0 || !ok) fail("writing " + temp + " failed", 0);
  file->commit();
}

void write_png(const std::string& path, int width, int height,
               const std::vector<std::uint8_t>& rgb) {
  if (width < 1 || height < 1 ||
      rgb.size() != static_cast<size_t>(width) * static_cast<size_t>(height) * 3) {
    throw std::invalid_argument("write_png: " + path + ": buffer holds " +
                                std::to_string(rgb.size()) + " bytes, expected width*height*3 = " +
                                std::to_string(static_cast<long long>(width) * height * 3));
  }
  write_png(path, width, height, rgb.data());
}

}  // namespace dynobs::render
