// Livox-layout CSV scan patterns: write/read round trip, the zenith convention, cyclic repetition,
// and errors that name the file, line and column.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "dynobs/io/scan_pattern_csv.hpp"
#include "dynobs/util/atomic_file.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using dynobs::io::read_scan_pattern_csv;
using dynobs::io::write_scan_pattern_csv;
using dynobs::sim::lidar_preset;
using dynobs::sim::ScanPattern;
using dynobs::sim::ScanSample;
using dynobs::test::TempDir;

constexpr double kDeg = M_PI / 180.0;

class ScanPatternCsv : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    const std::string p = dir_.file(name);
    dynobs::test::write_text(p, text);
    return p;
  }
  std::string error_of(const std::string& text) {
    const std::string p = write("bad.csv", text);
    return dynobs::test::error_of([&] { read_scan_pattern_csv(p); });
  }
  TempDir dir_;
};

TEST_F(ScanPatternCsv, WriteThenLoadRoundTrip) {
  const auto cfg = lidar_preset("paper");
  const std::string path = dir_.file("paper.csv");
  const ScanPattern model = ScanPattern::rosette(cfg);
  write_scan_pattern_csv(path, model, model.first_at_or_after(2 * cfg.frame_period));
  {
    std::ifstream in(path);
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header, "Time/s,Azimuth/deg,Zenith/deg,line");
  }
  EXPECT_EQ(dir_.entries(), std::vector<std::string>{"paper.csv"});  // the temporary was renamed
  const ScanPattern loaded = read_scan_pattern_csv(path);
  ASSERT_EQ(loaded.table_size(), 24000u);
  EXPECT_NEAR(loaded.table_period(), 0.2, 1e-8);
  for (std::int64_t k = 0; k < 24000; k += 7) {
    const ScanSample a = model.sample(k), b = loaded.sample(k);
    ASSERT_NEAR(a.t, b.t, 1e-8) << k;
    ASSERT_NEAR(a.az / kDeg, b.az / kDeg, 2e-6) << k;
    ASSERT_NEAR(a.el / kDeg, b.el / kDeg, 2e-6) << k;
    ASSERT_EQ(a.line, b.line) << k;
  }
  // the file repeats cyclically: sample k + N is sample k one period later
  for (std::int64_t k : {0, 5, 23999}) {
    const ScanSample a = loaded.sample(k), b = loaded.sample(k + 24000);
    EXPECT_NEAR(b.t - a.t, loaded.table_period(), 1e-9);
    EXPECT_EQ(a.az, b.az);
    EXPECT_EQ(a.el, b.el);
  }
  EXPECT_EQ(loaded.first_at_or_after(0.2), 24000);
  EXPECT_EQ(loaded.first_at_or_after(0.1) - loaded.first_at_or_after(0.0), 12000);
}

TEST_F(ScanPatternCsv, ZenithConventionOfTheLivoxPlugin) {
  // The plugin's ray is Euler(0, pitch = zenith − 90°, yaw = azimuth)·x̂
  // = (cos p cos y, cos p sin y, −sin p): zenith 80° looks 10° up.
  const ScanPattern p = read_scan_pattern_csv(
      write("z.csv", "Time/s,Azimuth/deg,Zenith/deg\n0,10,80\n0.001,-20,100\n0.002,0,90\n"));
  for (int k = 0; k < 3; ++k) {
    const double y[3] = {10, -20, 0}, z[3] = {80, 100, 90};
    const double pitch = (z[k] - 90) * kDeg, yaw = y[k] * kDeg;
    const Eigen::Vector3d ref(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                              -std::sin(pitch));
    const ScanSample s = p.sample(k);
    EXPECT_LT((dynobs::sim::direction_from_az_el(s.az, s.el) - ref).norm(), 1e-12) << k;
    EXPECT_EQ(s.line, k % 6);  // no line column: row index mod lines
  }
  EXPECT_NEAR(p.sample(0).el / kDeg, 10.0, 1e-12);
  EXPECT_NEAR(p.table_period(), 0.003, 1e-12);
  EXPECT_NEAR(p.time(3), 0.003, 1e-12);
  EXPECT_NEAR(p.time(-1), -0.001, 1e-12);
}

TEST_F(ScanPatternCsv, BadFilesNameFileLineAndColumn) {
  EXPECT_NE(error_of("").find("bad.csv:1"), std::string::npos);
  EXPECT_NE(error_of("x,y,z\n0,1,2\n").find("column 1"), std::string::npos);
  std::string e = error_of("Time/s,Azimuth/deg,Zenith/deg\n0,1,90\n0.1,abc,90\n");
  EXPECT_NE(e.find("bad.csv:3"), std::string::npos) << e;
  EXPECT_NE(e.find("column 2"), std::string::npos) << e;
  EXPECT_NE(e.find("abc"), std::string::npos) << e;
  e = error_of("Time/s,Azimuth/deg,Zenith/deg\n0,1,90\n0.1,1\n");
  EXPECT_NE(e.find("bad.csv:3"), std::string::npos) << e;
  EXPECT_NE(e.find("columns"), std::string::npos) << e;
  e = error_of("Time/s,Azimuth/deg,Zenith/deg\n0.2,1,90\n0.1,1,90\n");
  EXPECT_NE(e.find("time decreases"), std::string::npos) << e;
  e = error_of("Time/s,Azimuth/deg,Zenith/deg\n0,1,90\n0.1,1,190\n");
  EXPECT_NE(e.find("column 3"), std::string::npos) << e;
  e = error_of("Time/s,Azimuth/deg,Zenith/deg,line\n0,1,90,0\n0.1,1,90,6\n");
  EXPECT_NE(e.find("column 4"), std::string::npos) << e;
  e = error_of("Time/s,Azimuth/deg,Zenith/deg\n0,1,90\n");
  EXPECT_NE(e.find("at least 2"), std::string::npos) << e;
  e = error_of("Time/s,Azimuth/deg,Zenith/deg\n0,1,90\n0,2,90\n");
  EXPECT_NE(e.find("same time"), std::string::npos) << e;
  e = dynobs::test::error_of([&] { read_scan_pattern_csv(dir_.file("missing.csv")); });
  EXPECT_NE(e.find("missing.csv"), std::string::npos) << e;
}

TEST_F(ScanPatternCsv, WriteFailureLeavesNoFile) {
  const ScanPattern p = ScanPattern::rosette(lidar_preset("paper"));
  const std::string path = dir_.file("no_such_dir/x.csv");
  EXPECT_THROW(write_scan_pattern_csv(path, p, 10), std::runtime_error);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_THROW(write_scan_pattern_csv(dir_.file("y.csv"), p, 0), std::invalid_argument);
  EXPECT_TRUE(dir_.entries().empty());
}

}  // namespace
