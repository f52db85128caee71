#include <gtest/gtest.h>

#include <filesystem>

#include "dynobs/io/pcd.hpp"
#include "dynobs/io/recording.hpp"
#include "dynobs/util/atomic_file.hpp"
#include "dynobs/util/file.hpp"
#include "temp_dir.hpp"

using dynobs::Scan;
using dynobs::test::error_of;
using dynobs::test::TempDir;

namespace {

Scan frame_scan(int index, std::size_t n) {
  Scan s;
  s.index = index;
  s.stamp = 0.1 * index;
  for (std::size_t i = 0; i < n; ++i) {
    s.points.emplace_back(static_cast<float>(i), static_cast<float>(index), 1.f);
    s.time.push_back(0.001f * static_cast<float>(i));
    s.line.push_back(static_cast<std::uint8_t>(i % 6));
    s.label.push_back(static_cast<std::int32_t>(i % 3) - 1);
  }
  return s;
}

void write_recording(const std::string& dir) {
  dynobs::io::RecordingWriter w(dir);
  for (int k : {0, 1, 3}) w.write_frame(frame_scan(k, 5 + k));  // frame 2 dropped
  std::vector<dynobs::Pose> poses(4);
  for (int i = 0; i < 4; ++i) poses[i].t = 0.1 * i;
  w.write_poses(poses);
  dynobs::io::GtRow g;
  g.object.id = 1;
  g.object.cls = "pedestrian";
  g.object.moving = true;
  w.write_gt({g});
  w.write_meta({{"scenario", "table3_walk: 1.5 m/s"},
                {"seed", "42"},
                {"frame_period", "0.1"},
                {"empty", ""}});
  w.finish();
}

std::string slurp_dir(const std::string& dir) {
  std::string all;
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) all += f.substr(dir.size()) + "\n" + dynobs::util::read_file(f);
  return all;
}

}  // namespace

TEST(IoRecording, WriterReaderRoundTrip) {
  TempDir d;
  const std::string dir = d.file("rec");
  write_recording(dir);
  EXPECT_TRUE(std::filesystem::exists(dir + "/frames/000003.pcd"));
  EXPECT_EQ(dynobs::util::read_file(dir + "/frames.csv"),
            "frame,stamp,points\n0,0,5\n1,0.1,6\n3,0.30000000000000004,8\n");  // exact
  dynobs::io::RecordingReader r(dir);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r.dropped_frames(), std::vector<int>{2});
  const Scan s = r.frame(2);
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.stamp, 0.1 * 3);  // bit for bit, not 0.3
  const Scan ref = frame_scan(3, 8);
  EXPECT_EQ(s.points, ref.points);
  EXPECT_EQ(s.time, ref.time);
  EXPECT_EQ(s.line, ref.line);
  EXPECT_EQ(s.label, ref.label);
  EXPECT_EQ(r.poses().size(), 4u);
  ASSERT_TRUE(r.has_gt());
  EXPECT_EQ(r.gt().at(0).object.cls, "pedestrian");
  EXPECT_EQ(r.meta().at("scenario"), "table3_walk: 1.5 m/s");
  EXPECT_EQ(r.meta().at("seed"), "42");
  EXPECT_EQ(r.meta().at("empty"), "");
  EXPECT_THROW(r.frame(3), std::out_of_range);
  // A recording written before the stamps were exact, with 9 decimals, still reads.
  dynobs::test::write_text(dir + "/frames.csv",
                           "frame,stamp,points\n0,0.000000000,5\n1,0.100000000,6\n"
                           "3,0.300000000,8\n");
  const dynobs::io::RecordingReader old(dir);
  ASSERT_EQ(old.size(), 3u);
  EXPECT_EQ(old.frame(2).stamp, 0.3);
}

TEST(IoRecording, WriterIsDeterministic) {
  TempDir d;
  write_recording(d.file("a"));
  write_recording(d.file("b"));
  EXPECT_EQ(slurp_dir(d.file("a")), slurp_dir(d.file("b")));
}

TEST(IoRecording, WithoutIndexFramesComeFromDirectoryAndFramePeriod) {
  TempDir d;
  const std::string dir = d.file("rec");
  write_recording(dir);
  std::filesystem::remove(dir + "/frames.csv");
  dynobs::io::RecordingReader r(dir);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r.frames()[2].frame, 3);
  EXPECT_DOUBLE_EQ(r.frames()[2].stamp, 0.3);
  EXPECT_EQ(r.frame(1).points.size(), 6u);
  dynobs::io::write_meta(dir + "/meta.yaml", {{"seed", "1"}});
  EXPECT_NE(error_of([&] { dynobs::io::RecordingReader x(dir); }).find("no frame_period"),
            std::string::npos);
}

TEST(IoRecording, MissingOrInconsistentFilesAreNamed) {
  TempDir d;
  const std::string dir = d.file("rec");
  EXPECT_NE(error_of([&] { dynobs::io::RecordingReader x(dir); }).find("not a recording directory"),
            std::string::npos);
  write_recording(dir);
  // A frame listed in frames.csv but missing on disk.
  std::filesystem::remove(dir + "/frames/000001.pcd");
  EXPECT_NE(error_of([&] { dynobs::io::RecordingReader x(dir); }).find("lists frame 1 but"),
            std::string::npos);
  // A point count that disagrees with frames.csv.
  dynobs::io::write_pcd(dir + "/frames/000001.pcd", frame_scan(1, 2));
  dynobs::io::RecordingReader r(dir);
  EXPECT_NE(error_of([&] { r.frame(1); }).find("frames.csv says 6"), std::string::npos);
  std::filesystem::remove(dir + "/poses.txt");
  EXPECT_NE(error_of([&] { dynobs::io::RecordingReader x(dir); }).find("missing poses.txt"),
            std::string::npos);
}

TEST(IoRecording, FramesMustIncreaseAndDestructorWritesIndex) {
  TempDir d;
  const std::string dir = d.file("rec");
  {
    dynobs::io::RecordingWriter w(dir);
    w.write_frame(frame_scan(4, 1));
    EXPECT_THROW(w.write_frame(frame_scan(4, 1)), std::invalid_argument);
  }  // no finish(): the destructor writes frames.csv
  EXPECT_EQ(dynobs::io::read_frame_index(dir + "/frames.csv").size(), 1u);
}
