// The faults of dynobs faults (fault_injection.hpp): seeded, at the rate asked for, and never an
// input the perception must refuse (point times inside the poses, stamps in order).
#include <gtest/gtest.h>

#include <cmath>

#include "dynobs/app/fault_injection.hpp"

using namespace dynobs;
using app::FaultInjector;
using app::FaultKind;

namespace {

// Poses every 5 ms over [0, 2] s, moving along x at 1 m/s.
Trajectory straight_line() {
  Trajectory t;
  for (int i = 0; i <= 400; ++i) {
    Pose p;
    p.t = i * 0.005;
    p.p = Eigen::Vector3d(p.t, 0, 2);
    t.push(p);
  }
  return t;
}

// 1000 points spread over the field of view and over the frame's 0.1 s.
Scan frame(int index) {
  Scan s;
  s.index = index;
  s.stamp = 0.1 * index;
  for (int i = 0; i < 1000; ++i) {
    const double az = (-35.0 + 70.0 * i / 999.0) * 3.14159265358979 / 180.0;
    s.points.emplace_back(static_cast<float>(5 * std::cos(az)),
                          static_cast<float>(5 * std::sin(az)), 0.0f);
    s.time.push_back(static_cast<float>(0.1 * i / 1000.0));
    s.line.push_back(static_cast<std::uint8_t>(i % 6));
    s.label.push_back(0);
  }
  return s;
}

}  // namespace

TEST(AppFaultInjection, DropsTheShareOfFramesAskedForAndTheSameOnesForTheSameSeed) {
  const FaultInjector a({FaultKind::Drop, 0.2}, 7, 200), b({FaultKind::Drop, 0.2}, 7, 200),
      other({FaultKind::Drop, 0.2}, 8, 200);
  int dropped = 0, same = 0, same_other = 0;
  for (int k = 0; k < 2000; ++k) {
    dropped += !a.delivers(k);
    same += a.delivers(k) == b.delivers(k);
    same_other += a.delivers(k) == other.delivers(k);
  }
  EXPECT_NEAR(dropped / 2000.0, 0.2, 0.03);
  EXPECT_EQ(same, 2000);
  EXPECT_LT(same_other, 1900);
  const FaultInjector none({FaultKind::Drop, 0.0}, 7, 200), all({FaultKind::Drop, 1.0}, 7, 200);
  for (int k = 0; k < 100; ++k) {
    EXPECT_TRUE(none.delivers(k));
    EXPECT_FALSE(all.delivers(k));
  }
}

TEST(AppFaultInjection, BlindsWholeSecondsAndLosesSectors) {
  const Trajectory poses = straight_line();
  // 20 % of 10 s: two whole seconds without a point, the other frames untouched.
  const FaultInjector blind({FaultKind::Blinded, 0.2}, 3, 10);
  int empty = 0;
  for (int k = 0; k < 100; ++k) {
    Scan s = frame(k);
    blind.apply(s, poses, -1);
    EXPECT_TRUE(s.points.empty() || s.points.size() == 1000u);
    EXPECT_EQ(s.time.size(), s.points.size());
    EXPECT_EQ(s.label.size(), s.points.size());
    empty += s.points.empty();
  }
  EXPECT_EQ(empty, 20);
  // Each of 8 sectors lost with probability 0.5: about half the points, whole sectors at a time.
  const FaultInjector sectors({FaultKind::SectorDropout, 0.5}, 3, 10);
  long kept = 0;
  for (int k = 0; k < 50; ++k) {
    Scan s = frame(k);
    sectors.apply(s, poses, -1);
    EXPECT_EQ(s.line.size(), s.points.size());
    kept += static_cast<long>(s.points.size());
  }
  EXPECT_NEAR(kept / 50000.0, 0.5, 0.1);
}

TEST(AppFaultInjection, JitteredTimesStayInsideThePosesAndStampsInOrder) {
  const Trajectory line = straight_line();
  Trajectory fed;  // poses known up to the end of frame 10
  for (const Pose& p : line.poses())
    if (p.t <= 1.1 + 1e-9) fed.push(p);
  for (FaultKind kind : {FaultKind::FrameTimeJitter, FaultKind::PointTimeJitter}) {
    const FaultInjector jitter({kind, 30.0}, 5, 10);
    Scan s = frame(10);
    const Scan original = s;
    jitter.apply(s, fed, 0.95);
    EXPECT_GT(s.stamp, 0.95);
    int moved = 0;
    for (std::size_t i = 0; i < s.time.size(); ++i) {
      const double t = s.stamp + s.time[i];
      EXPECT_GE(t, fed.begin() - 1e-6);
      EXPECT_LE(t, fed.end() + 1e-6);
      moved += std::abs(t - (original.stamp + original.time[i])) > 1e-4;
    }
    EXPECT_GT(moved, 500) << app::to_string(kind);
  }
}

TEST(AppFaultInjection, PosesAreLateOrNoisyByTheRateAskedFor) {
  const Trajectory truth = straight_line();
  const Pose p = truth.at(1.0);
  const FaultInjector late({FaultKind::PoseDelay, 100}, 1, 2);
  EXPECT_NEAR(late.pose(p, 10, truth).p.x(), 0.9, 1e-9);
  EXPECT_EQ(late.pose(p, 10, truth).t, 1.0);
  EXPECT_NEAR(late.pose(truth.at(0.05), 0, truth).p.x(), 0.0, 1e-9);  // held at the first pose
  const FaultInjector noisy({FaultKind::PosePosition, 0.05}, 1, 2);
  double sq = 0;
  for (int k = 0; k < 400; ++k) sq += (noisy.pose(p, k, truth).p - p.p).squaredNorm();
  EXPECT_NEAR(std::sqrt(sq / (3 * 400)), 0.05, 0.005);
  // One draw per frame: every pose of a frame has the same error.
  const Pose q = truth.at(1.05);
  EXPECT_TRUE((noisy.pose(p, 3, truth).p - p.p).isApprox(noisy.pose(q, 3, truth).p - q.p));
  EXPECT_FALSE((noisy.pose(p, 3, truth).p - p.p).isApprox(noisy.pose(p, 4, truth).p - p.p));
  const FaultInjector turned({FaultKind::PoseOrientation, 1.0}, 1, 2);
  EXPECT_GT(turned.pose(p, 4, truth).q.angularDistance(p.q), 1e-4);
  EXPECT_THROW(FaultInjector({FaultKind::Drop, 1.5}, 1, 2), std::invalid_argument);
  EXPECT_THROW(FaultInjector({FaultKind::PoseDelay, -1}, 1, 2), std::invalid_argument);
}
