// MP4 and PNG output, checked with the independent ffprobe / ffmpeg tools.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "dynobs/render/png.hpp"
#include "dynobs/render/video_writer.hpp"
#include "temp_dir.hpp"

namespace dynobs::render {
namespace {

namespace fs = std::filesystem;

std::string run(const std::string& cmd) {
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (p == nullptr) return "";
  std::string out;
  char buf[4096];
  size_t n = 0;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  pclose(p);
  return out;
}

// key=value lines of `ffprobe -show_entries` for the first video stream.
std::map<std::string, std::string> probe(const std::string& file) {
  const std::string out =
      run("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
          "stream=codec_name,width,height,nb_read_frames,pix_fmt:format=duration "
          "-of default=noprint_wrappers=1 '" +
          file + "'");
  std::map<std::string, std::string> kv;
  size_t pos = 0;
  while (pos < out.size()) {
    const size_t end = out.find('\n', pos);
    const std::string line =
        out.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    const size_t eq = line.find('=');
    if (eq != std::string::npos) kv[line.substr(0, eq)] = line.substr(eq + 1);
    if (end == std::string::npos) break;
    pos = end + 1;
  }
  return kv;
}

class RenderOutput : public ::testing::Test {
 protected:
  dynobs::test::TempDir temp;
  const fs::path& dir = temp.path();
  void SetUp() override {
    if (!fs::exists("/usr/bin/ffprobe")) GTEST_SKIP() << "ffprobe not installed";
  }
  std::vector<std::string> files() const { return temp.entries(); }
};

std::vector<std::uint8_t> test_frame(int w, int h, int k) {
  std::vector<std::uint8_t> rgb(static_cast<size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &rgb[(static_cast<size_t>(y) * w + x) * 3];
      p[0] = static_cast<std::uint8_t>((x + 4 * k) & 255);
      p[1] = static_cast<std::uint8_t>((y * 2) & 255);
      p[2] = static_cast<std::uint8_t>((x ^ y) & 255);
    }
  }
  return rgb;
}

TEST_F(RenderOutput, Mp4DecodesWithTheExpectedFramesSizeAndCodec) {
  const std::string path = (dir / "clip.mp4").string();
  {
    VideoWriter video(path, 320, 240, 12);
    EXPECT_EQ(video.codec(), "h264");
    for (int k = 0; k < 24; ++k) video.write(test_frame(320, 240, k).data());
    EXPECT_FALSE(fs::exists(path)) << "final name must appear only on close()";
    video.close();
    EXPECT_EQ(video.frames(), 24);
  }
  EXPECT_EQ(files(), std::vector<std::string>{"clip.mp4"}) << "temporary file left behind";
  auto kv = probe(path);
  EXPECT_EQ(kv["codec_name"], "h264");
  EXPECT_EQ(kv["width"], "320");
  EXPECT_EQ(kv["height"], "240");
  EXPECT_EQ(kv["pix_fmt"], "yuv420p");
  EXPECT_EQ(kv["nb_read_frames"], "24");
  EXPECT_NEAR(std::stod(kv["duration"].empty() ? "0" : kv["duration"]), 2.0, 0.01);
}

TEST_F(RenderOutput, BackgroundEncodingWritesTheSameFileAsEncodingInLine) {
  // The frames are overwritten as soon as write() returns: the writer must have copied them.
  const auto encode = [&](const std::string& name, bool background) {
    const std::string path = (dir / name).string();
    VideoConfig cfg;
    cfg.background = background;
    VideoWriter video(path, 320, 240, 12, cfg);
    std::vector<std::uint8_t> rgb;
    for (int k = 0; k < 30; ++k) {
      rgb = test_frame(320, 240, k);
      video.write(rgb.data());
      std::fill(rgb.begin(), rgb.end(), std::uint8_t{0});
    }
    EXPECT_EQ(video.frames(), 30);
    video.close();
    return dynobs::test::read_text(path);
  };
  const std::string inline_bytes = encode("inline.mp4", false);
  ASSERT_GT(inline_bytes.size(), 1000u);
  EXPECT_TRUE(inline_bytes == encode("background.mp4", true));
  EXPECT_EQ(probe((dir / "background.mp4").string())["nb_read_frames"], "30");
}

TEST_F(RenderOutput, AbandonedBackgroundVideoStopsAndLeavesNoFile) {
  {
    VideoConfig cfg;
    cfg.background = true;
    VideoWriter video((dir / "gone.mp4").string(), 320, 240, 12, cfg);
    for (int k = 0; k < 10; ++k) video.write(test_frame(320, 240, k).data());
  }
  EXPECT_TRUE(files().empty());
}

TEST_F(RenderOutput, Mpeg4FallbackAlsoDecodes) {
  const std::string path = (dir / "fallback.mp4").string();
  VideoConfig cfg;
  cfg.prefer_h264 = false;
  VideoWriter video(path, 160, 120, 10, cfg);
  EXPECT_EQ(video.codec(), "mpeg4");
  for (int k = 0; k < 7; ++k) video.write(test_frame(160, 120, k).data());
  video.close();
  auto kv = probe(path);
  EXPECT_EQ(kv["codec_name"], "mpeg4");
  EXPECT_EQ(kv["nb_read_frames"], "7");
  EXPECT_EQ(kv["width"], "160");
}

TEST_F(RenderOutput, VideoWriterRejectsBadSizesAndPaths) {
  const std::string path = (dir / "bad.mp4").string();
  try {
    VideoWriter video(path, 641, 480, 30);
    FAIL() << "odd width accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("even"), std::string::npos) << e.what();
  }
  EXPECT_THROW(VideoWriter(path, 640, 0, 30), std::invalid_argument);
  EXPECT_THROW(VideoWriter(path, 640, 480, 0), std::invalid_argument);
  const std::string nowhere = (dir / "no_such_dir" / "x.mp4").string();
  try {
    VideoWriter video(nowhere, 640, 480, 30);
    FAIL() << "missing directory accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(nowhere), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
  EXPECT_THROW(VideoWriter(dir.string(), 640, 480, 30), std::runtime_error);  // a directory
  EXPECT_TRUE(files().empty());
}

TEST_F(RenderOutput, AbandonedVideoLeavesNoFile) {
  const std::string path = (dir / "abandoned.mp4").string();
  {
    VideoWriter video(path, 64, 64, 5);
    video.write(test_frame(64, 64, 0).data());
  }  // destroyed without close()
  EXPECT_TRUE(files().empty());
}

TEST_F(RenderOutput, PngRoundTripsLosslessly) {
  const int w = 37, h = 21;  // odd sizes are fine for PNG
  const std::vector<std::uint8_t> rgb = test_frame(w, h, 3);
  const std::string path = (dir / "still.png").string();
  write_png(path, w, h, rgb);
  EXPECT_EQ(files(), std::vector<std::string>{"still.png"});
  auto kv = probe(path);
  EXPECT_EQ(kv["codec_name"], "png");
  EXPECT_EQ(kv["width"], "37");
  EXPECT_EQ(kv["height"], "21");
  const std::string raw = run("ffmpeg -v error -i '" + path + "' -f rawvideo -pix_fmt rgb24 -");
  ASSERT_EQ(raw.size(), rgb.size());
  EXPECT_EQ(std::vector<std::uint8_t>(raw.begin(), raw.end()), rgb);
}

TEST_F(RenderOutput, PngRejectsBadInput) {
  const std::vector<std::uint8_t> rgb(10 * 10 * 3, 0);
  EXPECT_THROW(write_png((dir / "a.png").string(), 10, 11, rgb), std::invalid_argument);
  EXPECT_THROW(write_png((dir / "a.png").string(), 0, 10, rgb.data()), std::invalid_argument);
  const std::string nowhere = (dir / "missing" / "a.png").string();
  try {
    write_png(nowhere, 10, 10, rgb);
    FAIL() << "missing directory accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(nowhere), std::string::npos) << e.what();
  }
  EXPECT_TRUE(files().empty());
}

}  // namespace
}  // namespace dynobs::render
