// The simulated LiDAR end to end: range gate, quantisation, noise statistics, labels against
// mj_ray, determinism across thread counts and frame splits, and motion distortion.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <vector>

#include "dynobs/sim/lidar.hpp"
#include "test_raycast_scene.hpp"

namespace {

using dynobs::Pose;
using dynobs::Scan;
using dynobs::sim::Lidar;
using dynobs::sim::lidar_preset;
using dynobs::sim::LidarConfig;
using dynobs::sim::RayCaster;

// A wall whose face x = 5 fills the whole FOV of a sensor at the origin looking along +x.
const char* kWall =
    "<mujoco><worldbody><geom name='wall' type='box' size='0.1 10 10' pos='5.1 0 0'/>"
    "</worldbody></mujoco>";

LidarConfig quiet(const char* preset = "avia") {
  LidarConfig c = lidar_preset(preset);
  c.range_noise_sigma = 0.0;
  c.angle_noise_sigma_deg = 0.0;
  return c;
}

Scan scan_once(const Lidar& lidar, const RayCaster& rc, const Pose& a, const Pose& b,
               const std::vector<std::int32_t>& labels = {}, double t0 = 0.0, double t1 = 0.1) {
  Scan s;
  s.stamp = t0;
  lidar.scan(t0, t1, a, b, rc, labels, s);
  return s;
}

Pose at(double t, Eigen::Vector3d p = Eigen::Vector3d::Zero(),
        Eigen::Quaterniond q = Eigen::Quaterniond::Identity()) {
  Pose pose;
  pose.t = t;
  pose.p = p;
  pose.q = q;
  return pose;
}

TEST(Lidar, WallFullFrameQuantisedRanges) {
  auto m = lidar_test::load_mjcf(kWall);
  RayCaster rc(m.get());
  const Lidar lidar(quiet(), 1);
  const Scan s = scan_once(lidar, rc, at(0), at(0.1));
  ASSERT_EQ(s.points.size(), 24000u);  // every sample of the frame hits the wall
  ASSERT_EQ(s.time.size(), s.points.size());
  ASSERT_EQ(s.line.size(), s.points.size());
  ASSERT_EQ(s.label.size(), s.points.size());
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const Eigen::Vector3d p = s.points[i].cast<double>();
    const double r = p.norm();
    // the true range 5 / d.x is rounded to the nearest 2 mm
    EXPECT_NEAR(r, 5.0 / (p.x() / r), 0.001 + 1e-5) << i;
    EXPECT_NEAR(r / 0.002, std::round(r / 0.002), 0.01) << i;
    EXPECT_GE(s.time[i], 0.0f);
    EXPECT_LT(s.time[i], 0.1f);
    EXPECT_EQ(s.line[i], i % 6);
    EXPECT_EQ(s.label[i], dynobs::kGtStatic);
  }
}

TEST(Lidar, RangeNoiseStatistics) {
  auto m = lidar_test::load_mjcf(kWall);
  RayCaster rc(m.get());
  LidarConfig c = quiet();
  c.range_noise_sigma = 0.02;
  c.range_resolution = 0.0;
  const Scan s = scan_once(Lidar(c, 42), rc, at(0), at(0.1));
  ASSERT_EQ(s.points.size(), 24000u);
  double sum = 0, sum2 = 0;
  for (const auto& pf : s.points) {
    const Eigen::Vector3d p = pf.cast<double>();
    const double e = p.norm() - 5.0 / p.normalized().x();
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / s.points.size(), sd = std::sqrt(sum2 / s.points.size() - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.0008);
  EXPECT_NEAR(sd, 0.02, 0.0006);
}

TEST(Lidar, AngleNoiseStatistics) {
  auto m = lidar_test::load_mjcf(kWall);
  RayCaster rc(m.get());
  LidarConfig c = quiet();
  c.angle_noise_sigma_deg = 0.05;
  const Lidar lidar(c, 9);
  const Scan s = scan_once(lidar, rc, at(0), at(0.1));
  ASSERT_EQ(s.points.size(), 24000u);
  double sum2 = 0;
  for (std::size_t k = 0; k < s.points.size(); ++k) {
    const auto smp = lidar.pattern().sample(static_cast<std::int64_t>(k));
    const Eigen::Vector3d p = s.points[k].cast<double>();
    const double el = std::atan2(p.z(), std::hypot(p.x(), p.y()));
    sum2 += std::pow((el - smp.el) * 180.0 / M_PI, 2);
  }
  EXPECT_NEAR(std::sqrt(sum2 / s.points.size()), 0.05, 0.002);
}

TEST(Lidar, RangeGateDropsFarAndBlindZoneHits) {
  auto far = lidar_test::load_mjcf(
      "<mujoco><worldbody><geom type='box' size='0.1 20 20' pos='15.1 0 0'/></worldbody></mujoco>");
  RayCaster rc_far(far.get());
  EXPECT_EQ(scan_once(Lidar(quiet(), 1), rc_far, at(0), at(0.1)).points.size(), 0u);
  LidarConfig c = quiet();
  c.max_range = 30.0;
  EXPECT_EQ(scan_once(Lidar(c, 1), rc_far, at(0), at(0.1)).points.size(), 24000u);
  // a shell 0.1 m around the sensor hides the wall: hits below min_range are dropped, not skipped
  auto blind = lidar_test::load_mjcf(
      "<mujoco><worldbody><geom type='sphere' size='0.1'/><geom type='box' size='0.1 10 10' "
      "pos='5.1 0 0'/></worldbody></mujoco>");
  RayCaster rc_blind(blind.get());
  EXPECT_EQ(scan_once(Lidar(quiet(), 1), rc_blind, at(0), at(0.1)).points.size(), 0u);
}

const char* kLabelScene = R"(
<mujoco><worldbody>
  <geom name="ground" type="plane" size="0 0 1"/>
  <geom name="pillar" type="cylinder" size="0.3 1.5" pos="4 -1.5 1.5"/>
  <geom name="crate" type="box" size="0.5 0.5 0.5" pos="6 2 0.5"/>
  <body name="walker" mocap="true" pos="3 0.8 0.9">
    <geom name="torso" type="capsule" size="0.2 0.6"/>
    <body name="head" pos="0 0 0.85"><geom name="headg" type="sphere" size="0.12"/></body>
  </body>
</worldbody></mujoco>)";

TEST(Lidar, LabelsMatchTheGeomHitByMjRay) {
  auto m = lidar_test::load_mjcf(kLabelScene);
  RayCaster rc(m.get());
  auto d = lidar_test::make_data(m.get());
  std::vector<std::int32_t> labels(static_cast<std::size_t>(m->ngeom), dynobs::kGtStatic);
  labels[lidar_test::geom_id(m.get(), "ground")] = dynobs::kGtGround;
  labels[lidar_test::geom_id(m.get(), "torso")] = 3;
  labels[lidar_test::geom_id(m.get(), "headg")] = 3;
  const Eigen::Vector3d origin(0, 0, 1.2);
  const Scan s = scan_once(Lidar(quiet(), 5), rc, at(0, origin), at(0.1, origin), labels);
  ASSERT_GT(s.points.size(), 5000u);
  std::map<int, int> count;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const Eigen::Vector3d dir = s.points[i].cast<double>().normalized();
    const mjtNum pnt[3] = {origin.x(), origin.y(), origin.z()};
    const mjtNum vec[3] = {dir.x(), dir.y(), dir.z()};
    int g = -1;
    mj_ray(m.get(), d.get(), pnt, vec, nullptr, 1, -1, &g);
    ASSERT_GE(g, 0) << i;
    EXPECT_EQ(s.label[i], labels[static_cast<std::size_t>(g)]) << i;
    ++count[s.label[i]];
  }
  EXPECT_GT(count[dynobs::kGtGround], 1000);
  EXPECT_GT(count[dynobs::kGtStatic], 200);
  EXPECT_GT(count[3], 200);
  std::vector<std::int32_t> short_labels(2, 0);
  Scan out;
  EXPECT_THROW(Lidar(quiet(), 5).scan(0, 0.1, at(0), at(0.1), rc, short_labels, out),
               std::invalid_argument);
}

TEST(Lidar, DeterministicAcrossThreadsAndFrameSplits) {
  auto m = lidar_test::load_mjcf(kLabelScene);
  RayCaster rc(m.get());
  std::vector<std::int32_t> labels(static_cast<std::size_t>(m->ngeom), 0);
  LidarConfig c1 = lidar_preset("avia"), c2 = c1;  // noise on
  c2.threads = 2;
  const Pose a = at(0.3, {0, 0, 1.2}), b = at(0.4, {0.3, 0.1, 1.25});
  const Scan s1 = scan_once(Lidar(c1, 77), rc, a, b, labels, 0.3, 0.4);
  const Scan s2 = scan_once(Lidar(c2, 77), rc, a, b, labels, 0.3, 0.4);
  ASSERT_GT(s1.points.size(), 10000u);
  ASSERT_EQ(s1.points.size(), s2.points.size());
  EXPECT_EQ(0, std::memcmp(s1.points.data(), s2.points.data(), s1.points.size() * 12));
  EXPECT_EQ(s1.time, s2.time);
  EXPECT_EQ(s1.line, s2.line);
  EXPECT_EQ(s1.label, s2.label);
  // the same frame cast in two calls, with the pose interpolated at the split time
  const double ts = 0.337;
  Pose mid = at(ts, a.p + (ts - 0.3) / 0.1 * (b.p - a.p));
  Scan s3;
  s3.stamp = 0.3;
  Lidar(c1, 77).scan(0.3, ts, a, mid, rc, labels, s3);
  Lidar(c1, 77).scan(ts, 0.4, mid, b, rc, labels, s3);
  ASSERT_EQ(s3.points.size(), s1.points.size());
  for (std::size_t i = 0; i < s1.points.size(); ++i)
    ASSERT_LT((s3.points[i] - s1.points[i]).norm(), 1e-4f) << i;
  EXPECT_EQ(s3.time, s1.time);
  // another seed gives other noise
  const Scan s4 = scan_once(Lidar(c1, 78), rc, a, b, labels, 0.3, 0.4);
  EXPECT_NE(0, std::memcmp(s1.points.data(), s4.points.data(),
                           std::min(s1.points.size(), s4.points.size()) * 12));
}

TEST(Lidar, LongIntervalEqualsConsecutiveFrames) {
  // 0.5 s = 120,000 samples is cast in bounded chunks; the result equals five 0.1 s frames.
  auto m = lidar_test::load_mjcf(kLabelScene);
  RayCaster rc(m.get());
  const Lidar lidar(lidar_preset("avia"), 3);
  const Pose p = at(0, {0, 0, 1.2});
  Scan whole, parts;
  lidar.scan(0.0, 0.5, p, p, rc, {}, whole);
  for (int f = 0; f < 5; ++f) lidar.scan(f * 0.1, (f + 1) * 0.1, p, p, rc, {}, parts);
  ASSERT_GT(whole.points.size(), 50000u);
  ASSERT_EQ(whole.points.size(), parts.points.size());
  EXPECT_EQ(0, std::memcmp(whole.points.data(), parts.points.data(), whole.points.size() * 12));
  EXPECT_EQ(whole.time, parts.time);
  Pose bad = p;
  bad.q.coeffs() << 0, 0, 0, 2;
  EXPECT_THROW(lidar.scan(0.0, 0.1, bad, p, rc, {}, whole), std::invalid_argument);
  bad = p;
  bad.p.x() = NAN;
  EXPECT_THROW(lidar.scan(0.0, 0.1, p, bad, rc, {}, whole), std::invalid_argument);
}

TEST(Lidar, MotionDistortionMovingTowardsAWall) {
  // 20 m/s along +x towards the wall face at x = 5: a point fired at t is 5 − 20 t ahead.
  auto m = lidar_test::load_mjcf(kWall);
  RayCaster rc(m.get());
  const Scan s = scan_once(Lidar(quiet(), 1), rc, at(0), at(0.1, {2, 0, 0}));
  ASSERT_EQ(s.points.size(), 24000u);
  double first = 0, last = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const double expected = 5.0 - 20.0 * s.time[i];
    ASSERT_NEAR(s.points[i].x(), expected, 0.0012 + 1e-5) << i;
    if (i < 100) first += s.points[i].x() / 100.0;
    if (i >= s.points.size() - 100) last += s.points[i].x() / 100.0;
  }
  EXPECT_NEAR(first, 5.0, 0.01);
  EXPECT_NEAR(last, 3.0, 0.01);
}

TEST(Lidar, MotionDistortionYawingSensor) {
  // Yawing 0 → 10° during the frame: each point, rotated by the yaw at its own time, lies on the
  // wall (x = 5); rotated by the frame-start pose it would not.
  auto m = lidar_test::load_mjcf(kWall);
  RayCaster rc(m.get());
  const double yaw1 = 10.0 * M_PI / 180.0;
  const Eigen::Quaterniond q1(Eigen::AngleAxisd(yaw1, Eigen::Vector3d::UnitZ()));
  const Scan s = scan_once(Lidar(quiet(), 1), rc, at(0), at(0.1, Eigen::Vector3d::Zero(), q1));
  ASSERT_GT(s.points.size(), 20000u);
  int off_wall_if_undistorted = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const double yaw = yaw1 * s.time[i] / 0.1;
    const Eigen::Vector3d w =
        Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * s.points[i].cast<double>();
    ASSERT_NEAR(w.x(), 5.0, 0.0012) << i;
    off_wall_if_undistorted += std::abs(s.points[i].x() - 5.0f) > 0.05f;
  }
  EXPECT_GT(off_wall_if_undistorted, static_cast<int>(s.points.size()) / 2);
}

// A point's float32 time offset never rounds past the end of its interval: a sample 1.5 ns before
// t1 = 0.1 s rounds to 0.100000001490116 s as a float, past the last pose of the frame.
TEST(Lidar, PointTimesNeverRoundPastTheInterval) {
  auto m = lidar_test::load_mjcf(kWall);
  RayCaster rc(m.get());
  const auto pattern =
      dynobs::sim::ScanPattern::from_table({{0.0, 0.0, 0.0, 0}, {0.1 - 1.5e-9, 0.0, 0.0, 0}}, 1);
  ASSERT_GT(static_cast<double>(static_cast<float>(0.1 - 1.5e-9)), 0.1);
  const Lidar lidar(quiet(), 1, pattern);
  const Scan s = scan_once(lidar, rc, at(0), at(0.1));
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_EQ(s.time[0], 0.0f);
  EXPECT_LE(s.stamp + static_cast<double>(s.time[1]), 0.1);
  EXPECT_GT(s.time[1], 0.0999999f);  // the largest float that does not pass it
  EXPECT_GT(static_cast<double>(std::nextafter(s.time[1], 1.0f)), 0.1);
}

TEST(Lidar, RejectsImpossibleConfigs) {
  LidarConfig c = lidar_preset("avia");
  c.min_range = 20.0;
  EXPECT_THROW(Lidar(c, 1), std::invalid_argument);
  c = lidar_preset("avia");
  c.points_per_frame = 0;
  EXPECT_THROW(Lidar(c, 1), std::invalid_argument);
}

TEST(Lidar, NoiseHashIsIndependentOfOrder) {
  double a[3], b[3], c[3];
  dynobs::sim::lidar_noise(5, 1000, a);
  dynobs::sim::lidar_noise(5, 999, c);
  dynobs::sim::lidar_noise(5, 1000, b);
  EXPECT_EQ(std::memcmp(a, b, sizeof a), 0);
  EXPECT_NE(a[0], c[0]);
  // moments of the standard normals over many counters
  double s[3] = {0, 0, 0}, s2[3] = {0, 0, 0}, cross = 0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    dynobs::sim::lidar_noise(11, k, a);
    for (int j = 0; j < 3; ++j) s[j] += a[j], s2[j] += a[j] * a[j];
    cross += a[0] * a[1];
  }
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(s[j] / n, 0.0, 0.01) << j;
    EXPECT_NEAR(s2[j] / n, 1.0, 0.015) << j;
  }
  EXPECT_NEAR(cross / n, 0.0, 0.01);
}

}  // namespace
