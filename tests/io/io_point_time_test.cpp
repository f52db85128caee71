// Real recordings: per-point time by name and unit, relative or absolute; zero points; Livox tags.
#include <gtest/gtest.h>

#include <cmath>

#include "dynobs/io/pcd.hpp"
#include "dynobs/io/point_time.hpp"
#include "dynobs/io/recording.hpp"
#include "dynobs/io/tum.hpp"
#include "dynobs/util/atomic_file.hpp"
#include "temp_dir.hpp"

using dynobs::io::PcdCloud;
using dynobs::io::PcdField;
using dynobs::io::ReadOptions;
using dynobs::io::RecordingReader;
using dynobs::test::error_of;
using dynobs::test::TempDir;

namespace {

constexpr double kBase = 1700000000.0;  // an absolute clock (s), as ROS stamps are

// A recording of 3 frames 0.1 s apart stamped `stamp0 + 0.1 k`, 100 points each at times
// 0..0.099 s, whose time field is `name` of TYPE/SIZE holding time * per_second (+ the absolute
// stamp when `absolute`).
std::string make_recording(const TempDir& d, const std::string& name, char type, int size,
                           double per_second, bool absolute, double stamp0 = kBase) {
  const std::string dir = d.file(name + std::string(1, type) + std::to_string(size));
  std::filesystem::create_directories(dir + "/frames");
  std::string index = "frame,stamp,points\n";
  for (int k = 0; k < 3; ++k) {
    const double stamp = stamp0 + 0.1 * k;
    PcdCloud c;
    PcdField t{name, type, size, {}};
    for (int i = 0; i < 100; ++i) {
      c.points.emplace_back(1.f + static_cast<float>(i), 2.f, 0.5f);
      const double rel = 0.001 * i;
      t.values.push_back(std::round(((absolute ? stamp : 0.0) + rel) * per_second));
      if (type == 'F') t.values.back() = ((absolute ? stamp : 0.0) + rel) * per_second;
    }
    c.fields.push_back(t);
    dynobs::io::write_pcd_cloud(dynobs::io::frame_path(dir, k), c);
    char line[64];
    std::snprintf(line, sizeof line, "%d,%.9f,100\n", k, stamp);
    index += line;
  }
  dynobs::util::write_file_atomic(dir + "/frames.csv", index);
  std::vector<dynobs::Pose> poses(2);
  poses[0].t = stamp0 - 1;
  poses[1].t = stamp0 + 1;
  dynobs::io::write_tum(dir + "/poses.txt", poses);
  return dir;
}

// Times of frame 1 as read, compared with the written 0..0.099 s.
void expect_times(const RecordingReader& r, double tolerance) {
  const dynobs::Scan s = r.frame(1);
  ASSERT_EQ(s.time.size(), 100u);
  for (int i = 0; i < 100; ++i) EXPECT_NEAR(s.time[i], 0.001 * i, tolerance) << i;
}

}  // namespace

TEST(IoPointTime, CommonNamesAndUnitsAreRecognised) {
  TempDir d;
  struct Case {
    const char* name;
    char type;
    int size;
    double per_second;
    bool absolute;
    const char* unit;
  };
  const Case cases[] = {
      {"t", 'F', 4, 1.0, false, "in s"},             // dynobs
      {"time", 'F', 4, 1.0, false, "in s"},          // Velodyne: f32 s, relative
      {"t", 'U', 4, 1e9, false, "in ns"},            // Ouster: u32 ns, relative
      {"offset_time", 'U', 4, 1e9, false, "in ns"},  // Livox CustomMsg: u32 ns since timebase
      {"timestamp", 'F', 8, 1.0, true, "in s"},      // absolute f64 s
      {"timestamp", 'F', 8, 1e9, true, "in ns"},     // livox_ros_driver2: absolute f64 ns
      {"time", 'U', 4, 1e6, false, "in us"},         // microseconds
  };
  for (const Case& c : cases) {
    const std::string dir = make_recording(d, c.name, c.type, c.size, c.per_second, c.absolute);
    const RecordingReader r(dir);
    const auto& dec = r.time_decoding();
    EXPECT_EQ(dec.field, c.name);
    EXPECT_EQ(dec.absolute, c.absolute) << c.name;
    EXPECT_NE(dec.summary.find(c.unit), std::string::npos) << dec.summary;
    EXPECT_NE(dec.summary.find(c.absolute ? "absolute" : "relative"), std::string::npos)
        << dec.summary;
    expect_times(r, 2e-6);  // f64 seconds of 1.7e9 hold about 0.2 µs
  }
}

TEST(IoPointTime, ExplicitFieldAndUnitWin) {
  TempDir d;
  // A µs field whose span (99,000) would be inferred as µs anyway; asked as ns it is a 99 µs
  // frame; asked as ms it spans 99 s and is refused.
  const std::string dir = make_recording(d, "stamp_us", 'U', 4, 1e6, false);
  ReadOptions o;
  o.time_field = dynobs::io::parse_time_field("stamp_us:us");
  expect_times(RecordingReader(dir, o), 1e-8);
  o.time_field = dynobs::io::parse_time_field("stamp_us:ns");
  EXPECT_NEAR(RecordingReader(dir, o).frame(1).time[99], 99e-6, 1e-10);
  o.time_field = dynobs::io::parse_time_field("stamp_us:ms");
  EXPECT_NE(error_of([&] { RecordingReader(dir, o); }).find("holds 0 .. 99 s in a frame stamped"),
            std::string::npos);
  // Without --time-field an unknown name is no time field: a warning-level assumption.
  const RecordingReader plain(dir);
  EXPECT_TRUE(plain.time_decoding().field.empty());
  EXPECT_NE(plain.time_decoding().summary.find("every point is taken at its frame's stamp"),
            std::string::npos);
  EXPECT_EQ(plain.frame(1).time, std::vector<float>(100, 0.f));
  // Asking for a field the frames do not have, or a unit that does not exist.
  o.time_field = dynobs::io::parse_time_field("offset_time");
  EXPECT_NE(
      error_of([&] { RecordingReader(dir, o); }).find("the frames have no field 'offset_time'"),
      std::string::npos);
  EXPECT_THROW(dynobs::io::parse_time_field("t:hours"), std::invalid_argument);
  EXPECT_TRUE(dynobs::io::parse_time_field("t:µs").scale.has_value());
}

TEST(IoPointTime, NonsenseTimesAreClearErrors) {
  TempDir d;
  // Absolute times on another clock than the frame stamps: neither relative nor near the stamp.
  const std::string other = make_recording(d, "timestamp", 'F', 8, 1.0, true);
  {
    std::string index = "frame,stamp,points\n0,0.0,100\n1,0.1,100\n2,0.2,100\n";
    dynobs::util::write_file_atomic(other + "/frames.csv", index);
  }
  const std::string msg = error_of([&] { RecordingReader r(other); });
  EXPECT_NE(msg.find("neither relative to the frame nor absolute near its stamp"),
            std::string::npos)
      << msg;
  // A time field of f32 absolute seconds cannot hold them (a resolution of 2^-23 of 1.7e9 s).
  const std::string f32 = make_recording(d, "time", 'F', 4, 1.0, true);
  EXPECT_NE(error_of([&] { RecordingReader r(f32); }).find("which its type resolves only to 202"),
            std::string::npos);
  // NaN times.
  const std::string nan = make_recording(d, "t", 'F', 4, 1.0, false);
  PcdCloud c = dynobs::io::read_pcd_cloud(dynobs::io::frame_path(nan, 0));
  c.fields[0].values[3] = std::nan("");
  dynobs::io::write_pcd_cloud(dynobs::io::frame_path(nan, 0), c);
  EXPECT_NE(error_of([&] { RecordingReader r(nan); }).find("point 3 has a non-finite time"),
            std::string::npos);
}

TEST(IoPointTime, AFrameWhoseTimesAreAllNaNIsAnErrorNamingThatFrame) {
  // Issue 13: such a frame must never be dropped without a word. Whether the frame is one of the
  // first three (read to decide how times are decoded) or a later one, the error names its file.
  TempDir d;
  const std::string dir = make_recording(d, "t", 'F', 4, 1.0, false);
  PcdCloud c = dynobs::io::read_pcd_cloud(dynobs::io::frame_path(dir, 2));
  for (double& v : c.fields[0].values) v = std::nan("");
  dynobs::io::write_pcd_cloud(dynobs::io::frame_path(dir, 2), c);
  const std::string msg = error_of([&] { RecordingReader r(dir); });
  EXPECT_NE(msg.find(dynobs::io::frame_path(dir, 2) + ": time field 't': point 0 has a non-finite"),
            std::string::npos)
      << msg;
  // A later frame (5 frames; the decoding is decided on frames 0..2, which are fine).
  const std::string later = make_recording(d, "time", 'F', 4, 1.0, false);
  for (int k = 3; k < 5; ++k) {
    PcdCloud f = dynobs::io::read_pcd_cloud(dynobs::io::frame_path(later, 0));
    if (k == 4)
      for (double& v : f.fields[0].values) v = std::nan("");
    dynobs::io::write_pcd_cloud(dynobs::io::frame_path(later, k), f);
  }
  std::string index = "frame,stamp,points\n";
  for (int k = 0; k < 5; ++k) {
    char line[64];
    std::snprintf(line, sizeof line, "%d,%.9f,100\n", k, kBase + 0.1 * k);
    index += line;
  }
  dynobs::util::write_file_atomic(later + "/frames.csv", index);
  const RecordingReader r(later);
  ASSERT_EQ(r.size(), 5u);
  EXPECT_NO_THROW(r.frame(3));
  const std::string late = error_of([&] { r.frame(4); });
  EXPECT_NE(late.find(dynobs::io::frame_path(later, 4) + ": time field 'time'"), std::string::npos)
      << late;
}

TEST(IoPointTime, ZeroPointsAndLivoxNoiseTagsAreDropped) {
  TempDir d;
  const std::string dir = make_recording(d, "offset_time", 'U', 4, 1e9, false);
  // Frame 1: points 0..9 are no-return slots (0,0,0); point 10 spatial noise (tag 0b01), 11
  // intensity noise (0b0100), 12 low-confidence spatial (0b11, kept), 13 return 1 (0b010000, kept).
  PcdCloud c = dynobs::io::read_pcd_cloud(dynobs::io::frame_path(dir, 1));
  PcdField tag{"tag", 'U', 1, std::vector<double>(100, 0.0)};
  for (int i = 0; i < 10; ++i) c.points[i].setZero();
  tag.values[10] = 0x01;
  tag.values[11] = 0x04;
  tag.values[12] = 0x03;
  tag.values[13] = 0x10;
  c.fields.push_back(tag);
  dynobs::io::write_pcd_cloud(dynobs::io::frame_path(dir, 1), c);
  const RecordingReader r(dir);
  const dynobs::Scan s = r.frame(1);
  EXPECT_EQ(s.points.size(), 88u);
  EXPECT_EQ(r.dropped_zero_points(), 10u);
  EXPECT_EQ(r.dropped_noise_points(), 2u);
  EXPECT_NEAR(s.time.front(), 0.012, 1e-9);  // the first kept point is point 12
  ReadOptions keep;
  keep.keep_zero_points = keep.keep_noise = true;
  EXPECT_EQ(RecordingReader(dir, keep).frame(1).points.size(), 100u);
  EXPECT_TRUE(dynobs::io::livox_tag_is_noise(0x02));
  EXPECT_TRUE(dynobs::io::livox_tag_is_noise(0x08));
  EXPECT_FALSE(dynobs::io::livox_tag_is_noise(0x30));
}
