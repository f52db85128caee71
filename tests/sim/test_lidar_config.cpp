// LiDAR presets and field-by-field overrides with clear errors.
#include <gtest/gtest.h>

#include <string>

#include "dynobs/sim/lidar_config.hpp"

namespace {

using dynobs::sim::lidar_preset;
using dynobs::sim::LidarConfig;
using dynobs::sim::set_lidar_param;

std::string error_of(LidarConfig& c, const std::string& key, const std::string& value) {
  try {
    set_lidar_param(c, key, value);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(LidarConfig, PresetsFollowTable1AndTheSpecSheet) {
  const LidarConfig paper = lidar_preset("paper");
  EXPECT_EQ(paper.points_per_frame, 12000);  // 300 x 40 samples
  EXPECT_DOUBLE_EQ(paper.frame_period, 0.1);
  EXPECT_DOUBLE_EQ(paper.min_range, 0.2);
  EXPECT_DOUBLE_EQ(paper.max_range, 12.0);
  EXPECT_DOUBLE_EQ(paper.range_resolution, 0.002);
  const LidarConfig avia = lidar_preset("avia");
  EXPECT_EQ(avia.points_per_frame, 24000);
  EXPECT_DOUBLE_EQ(avia.rate(), 240000.0);
  EXPECT_DOUBLE_EQ(avia.fov_h_deg, 70.4);
  EXPECT_DOUBLE_EQ(avia.fov_v_deg, 77.2);
  EXPECT_EQ(avia.lines, 6);
  EXPECT_DOUBLE_EQ(avia.range_noise_sigma, 0.02);
  EXPECT_LT(avia.angle_noise_sigma_deg, 0.05);
  EXPECT_EQ(avia.preset, "avia");
}

TEST(LidarConfig, UnknownPresetListsValidNames) {
  try {
    lidar_preset("velodyne");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("velodyne"), std::string::npos);
    EXPECT_NE(msg.find("paper"), std::string::npos);
    EXPECT_NE(msg.find("avia"), std::string::npos);
  }
}

TEST(LidarConfig, OverridesSetFields) {
  LidarConfig c = lidar_preset("avia");
  set_lidar_param(c, "max_range", "20");
  set_lidar_param(c, "min_range", "0.5");
  set_lidar_param(c, "points_per_frame", "1000");
  set_lidar_param(c, "threads", "2");
  set_lidar_param(c, "range_noise_sigma", "0");
  EXPECT_DOUBLE_EQ(c.max_range, 20.0);
  EXPECT_DOUBLE_EQ(c.min_range, 0.5);
  EXPECT_EQ(c.points_per_frame, 1000);
  EXPECT_EQ(c.threads, 2);
  EXPECT_DOUBLE_EQ(c.range_noise_sigma, 0.0);
}

TEST(LidarConfig, BadOverridesNameKeyAndExpectation) {
  LidarConfig c = lidar_preset("avia");
  std::string e = error_of(c, "max_rnage", "20");
  EXPECT_NE(e.find("max_rnage"), std::string::npos) << e;
  EXPECT_NE(e.find("max_range"), std::string::npos) << e;  // lists the valid keys
  e = error_of(c, "max_range", "abc");
  EXPECT_NE(e.find("max_range"), std::string::npos) << e;
  EXPECT_NE(e.find("number"), std::string::npos) << e;
  EXPECT_NE(error_of(c, "max_range", "12m").find("number"), std::string::npos);
  EXPECT_NE(error_of(c, "min_range", "-1").find("min_range"), std::string::npos);
  EXPECT_NE(error_of(c, "max_range", "-3").find("max_range"), std::string::npos);
  e = error_of(c, "min_range", "12");  // min >= max
  EXPECT_NE(e.find("max_range"), std::string::npos) << e;
  e = error_of(c, "max_range", "0.1");  // max <= min
  EXPECT_NE(e.find("min_range"), std::string::npos) << e;
  EXPECT_NE(error_of(c, "points_per_frame", "0").find("points_per_frame"), std::string::npos);
  EXPECT_NE(error_of(c, "points_per_frame", "2.5").find("integer"), std::string::npos);
  EXPECT_NE(error_of(c, "threads", "-1").find("threads"), std::string::npos);
  {
    LidarConfig d;  // 0, the default: every hardware thread
    EXPECT_EQ(d.threads, 0);
    EXPECT_GE(d.resolved_threads(), 1);
    d.threads = 3;
    EXPECT_EQ(d.resolved_threads(), 3);
  }
  EXPECT_NE(error_of(c, "threads", "257").find("threads"), std::string::npos);
  EXPECT_NE(error_of(c, "frame_period", "0").find("frame_period"), std::string::npos);
  EXPECT_NE(error_of(c, "lines", "0").find("lines"), std::string::npos);
  EXPECT_NE(error_of(c, "range_noise_sigma", "nan").find("range_noise_sigma"), std::string::npos);
  // failed overrides leave the config unchanged
  EXPECT_DOUBLE_EQ(c.max_range, 12.0);
  EXPECT_DOUBLE_EQ(c.min_range, 0.2);
  EXPECT_EQ(c.points_per_frame, 24000);
}

}  // namespace
