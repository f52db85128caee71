// Routes terminate and stay bounded whatever the geometry (issue 13, item 3): identical or
// nearly identical waypoints in a loop, any duration, regions too small for their legs.
#include <gtest/gtest.h>

#include "dynobs/sim/route.hpp"

using dynobs::sim::build_route;
using dynobs::sim::MotionSpec;
using dynobs::sim::Route;

namespace {

MotionSpec waypoints(std::vector<Eigen::Vector2d> points, const std::string& mode,
                     double speed = 1.0, double dwell = 0.0) {
  MotionSpec m;
  m.type = MotionSpec::Type::Waypoints;
  m.points = std::move(points);
  m.mode = mode;
  m.speed = speed;
  m.dwell = dwell;
  return m;
}

}  // namespace

TEST(RouteBounds, IdenticalWaypointsInALoopTerminateAndStandStill) {
  // This looped for ever: a cycle of zero length never advanced the route's end time.
  for (const char* mode : {"loop", "back_and_forth"}) {
    SCOPED_TRACE(mode);
    const Route r = build_route(waypoints({{1, 2}, {1, 2}}, mode), 36000, 1);
    const auto s = r.at(1234.5);
    EXPECT_EQ(s.position, Eigen::Vector2d(1, 2));
    EXPECT_EQ(s.velocity, Eigen::Vector2d::Zero());
  }
}

TEST(RouteBounds, ATinyLoopOverALongDurationStoresOneCycle) {
  // 1e-8 m apart at 50 m/s: a 4e-10 s cycle, 9e13 cycles in 36000 s.
  const Route r = build_route(waypoints({{0, 0}, {1e-8, 0}}, "loop", 50.0), 36000, 1);
  EXPECT_LE(r.legs(), 2u);
  EXPECT_LE(r.at(35999.9).position.x(), 1e-8);
  // Dwells of 1 µs at identical points: a cycle of 2 µs, stored once.
  const Route d = build_route(waypoints({{3, 3}, {3, 3}}, "loop", 1.0, 1e-6), 36000, 1);
  EXPECT_LE(d.legs(), 2u);
  EXPECT_EQ(d.at(30000.0).position, Eigen::Vector2d(3, 3));
}

TEST(RouteBounds, ARepeatedCycleMatchesTheUnrolledRoute) {
  const MotionSpec m = waypoints({{0, 0}, {4, 0}, {4, 3}}, "back_and_forth", 1.5, 0.5);
  const Route r = build_route(m, 200, 1);
  // The same motion written out leg by leg for 200 s.
  Route unrolled(m.points.front(), m.yaw);
  const std::vector<Eigen::Vector2d> cycle = {{4, 0}, {4, 3}, {4, 0}, {0, 0}};
  while (unrolled.end_time() <= 200) {
    for (const auto& p : cycle) {
      unrolled.move_to(p, m.speed);
      unrolled.wait(m.dwell);
    }
  }
  for (double t = 0; t < 200; t += 0.37) {
    SCOPED_TRACE(t);
    const auto a = r.at(t), b = unrolled.at(t);
    EXPECT_NEAR((a.position - b.position).norm(), 0.0, 1e-9);
    EXPECT_NEAR((a.velocity - b.velocity).norm(), 0.0, 1e-9);
    EXPECT_NEAR(a.distance, b.distance, 1e-7);  // the gait phase keeps counting
  }
}

TEST(RouteBounds, ARandomWalkInATinyRegionIsRefusedNotSilentlyStopped) {
  MotionSpec m;
  m.type = MotionSpec::Type::RandomWalk;
  m.region_min = {0, 0};
  m.region_max = {1e-6, 1e-6};
  m.speed_min = m.speed_max = 1.0;
  EXPECT_THROW(build_route(m, 36000, 1), std::invalid_argument);
  m.region_max = {5, 5};  // a normal region covers the same duration
  EXPECT_GT(build_route(m, 36000, 1).end_time(), 36000);
}

TEST(RouteBounds, ABouncingCuboidInATinyRegionIsRefused) {
  MotionSpec m;
  m.type = MotionSpec::Type::ConstantVelocity;
  m.velocity = {50, 0};
  m.start = {0, 0};
  m.region_min = {-1e-7, -1};
  m.region_max = {1e-7, 1};
  m.bounce = true;
  EXPECT_THROW(build_route(m, 36000, 1), std::invalid_argument);
}
