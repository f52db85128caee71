// Trajectory: interpolation against analytic poses, ordering errors, coverage and trimming.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "dynobs/perception/trajectory.hpp"

namespace dynobs {
namespace {

Pose yaw_pose(double t, double yaw, const Eigen::Vector3d& p) {
  Pose out;
  out.t = t;
  out.q = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  out.p = p;
  return out;
}

TEST(PerceptionTrajectory, InterpolatesPositionLinearlyAndRotationBySlerp) {
  Trajectory tr;
  tr.push(yaw_pose(1.0, 0.0, {0, 0, 0}));
  tr.push(yaw_pose(2.0, 1.2, {2, -4, 6}));
  const Pose mid = tr.at(1.25);
  EXPECT_NEAR((mid.p - Eigen::Vector3d(0.5, -1.0, 1.5)).norm(), 0.0, 1e-12);
  // Slerp about a fixed axis is linear in angle: yaw 0.3 at a quarter.
  const Eigen::AngleAxisd aa(mid.q);
  EXPECT_NEAR(aa.angle(), 0.3, 1e-9);
  EXPECT_NEAR(aa.axis().z(), 1.0, 1e-9);
  EXPECT_NEAR(tr.at(2.0).p.x(), 2.0, 1e-12);
  EXPECT_NEAR(tr.at(1.0).p.x(), 0.0, 1e-12);
}

TEST(PerceptionTrajectory, RejectsNonIncreasingTimesNamingBoth) {
  Trajectory tr;
  tr.push(yaw_pose(1.0, 0, {0, 0, 0}));
  try {
    tr.push(yaw_pose(0.5, 0, {0, 0, 0}));
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("0.5"), std::string::npos) << msg;
    EXPECT_NE(msg.find("1"), std::string::npos) << msg;
  }
  EXPECT_THROW(tr.push(yaw_pose(1.0, 0, {0, 0, 0})), std::invalid_argument);
  EXPECT_EQ(tr.size(), 1u);
}

TEST(PerceptionTrajectory, OutOfRangeAndCoverage) {
  Trajectory tr;
  EXPECT_THROW(tr.at(0.0), std::out_of_range);
  EXPECT_FALSE(tr.covers(0.0, 0.0));
  tr.push(yaw_pose(0.0, 0, {0, 0, 0}));
  tr.push(yaw_pose(1.0, 0, {1, 0, 0}));
  EXPECT_THROW(tr.at(-0.001), std::out_of_range);
  EXPECT_THROW(tr.at(1.001), std::out_of_range);
  EXPECT_TRUE(tr.covers(0.0, 1.0));
  EXPECT_TRUE(tr.covers(0.2, 0.3));
  EXPECT_FALSE(tr.covers(0.5, 1.1));
  EXPECT_FALSE(tr.covers(-0.1, 0.5));
}

TEST(PerceptionTrajectory, TimesWithinTheToleranceOfTheEndsTakeTheEndPose) {
  // A point time rounds a few ns past the last pose (a float32 offset on a 1200 s stamp): a
  // long run was lost for it.
  Trajectory tr;
  tr.push(yaw_pose(1199.9, 0, {0, 0, 0}));
  tr.push(yaw_pose(1200.0, 0, {1, 0, 0}));
  const double late = 1199.9 + static_cast<double>(0.1f);  // 1200.0000000015
  ASSERT_GT(late, tr.end());
  EXPECT_TRUE(tr.covers(1199.9, late));
  EXPECT_EQ(tr.at(late).p, Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(tr.at(late).t, late);
  EXPECT_EQ(tr.at(1199.9 - 5e-7).p, Eigen::Vector3d(0, 0, 0));
  // Beyond the tolerance it is still an error.
  EXPECT_THROW(tr.at(1200.0 + 2 * Trajectory::kTimeTolerance), std::out_of_range);
  EXPECT_FALSE(tr.covers(1199.9, 1200.0 + 2 * Trajectory::kTimeTolerance));
  // Inside the range nothing changes.
  EXPECT_NEAR(tr.at(1199.95).p.x(), 0.5, 1e-9);
}

TEST(PerceptionTrajectory, TrimKeepsOneSampleAtOrBeforeTime) {
  Trajectory tr;
  for (int i = 0; i <= 10; ++i) tr.push(yaw_pose(0.1 * i, 0, {0.1 * i, 0, 0}));
  tr.trim_before(0.55);
  EXPECT_EQ(tr.size(), 6u);  // 0.5 .. 1.0
  EXPECT_NEAR(tr.begin(), 0.5, 1e-12);
  EXPECT_NEAR(tr.at(0.55).p.x(), 0.55, 1e-12);
  tr.trim_before(0.0);  // nothing older: unchanged
  EXPECT_EQ(tr.size(), 6u);
  tr.trim_before(5.0);  // keeps the last sample
  EXPECT_EQ(tr.size(), 1u);
  EXPECT_NEAR(tr.begin(), 1.0, 1e-12);
}

}  // namespace
}  // namespace dynobs
