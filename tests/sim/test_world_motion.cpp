// Actor motion: routes, pauses, random walks, and the pedestrian's gait.
#include <gtest/gtest.h>

#include <cmath>

#include "dynobs/sim/actor.hpp"
#include "dynobs/sim/route.hpp"

using namespace dynobs::sim;

TEST(WorldMotion, BackAndForthWaypoints) {
  MotionSpec m;
  m.type = MotionSpec::Type::Waypoints;
  m.points = {{0, 0}, {3, 0}};
  m.speed = 1.5;
  m.mode = "back_and_forth";
  const Route r = build_route(m, 10, 1);
  EXPECT_NEAR(r.at(1.0).position.x(), 1.5, 1e-9);
  EXPECT_NEAR(r.at(2.0).position.x(), 3.0, 1e-9);
  EXPECT_NEAR(r.at(3.0).position.x(), 1.5, 1e-9);  // coming back
  EXPECT_NEAR(r.at(3.0).velocity.x(), -1.5, 1e-9);
  EXPECT_NEAR(std::fabs(r.at(3.0).heading), M_PI, 1e-9);  // faces where it walks
  EXPECT_NEAR(r.at(5.0).position.x(), 1.5, 1e-9);
}

TEST(WorldMotion, PauseStopsAndResumes) {
  MotionSpec m;
  m.type = MotionSpec::Type::Waypoints;
  m.points = {{0, 0}, {10, 0}};
  m.speed = 1.0;
  m.mode = "once";
  m.pauses = {{2.0, 1.5}};
  const Route r = build_route(m, 20, 1);
  EXPECT_NEAR(r.at(2.5).position.x(), 2.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.at(2.5).velocity.norm(), 0.0);
  EXPECT_NEAR(r.at(4.0).position.x(), 2.5, 1e-9);
  EXPECT_NEAR(r.at(4.0).velocity.x(), 1.0, 1e-9);
}

TEST(WorldMotion, RandomWalkStaysInRegionAtItsSpeeds) {
  MotionSpec m;
  m.type = MotionSpec::Type::RandomWalk;
  m.region_min = {-2, -1};
  m.region_max = {3, 4};
  m.speed_min = 0.8;
  m.speed_max = 1.2;
  const Route a = build_route(m, 60, 42), b = build_route(m, 60, 42), c = build_route(m, 60, 43);
  double moved = 0;
  for (double t = 0; t < 60; t += 0.05) {
    const auto s = a.at(t);
    ASSERT_GE(s.position.x(), -2 - 1e-9);
    ASSERT_LE(s.position.x(), 3 + 1e-9);
    ASSERT_GE(s.position.y(), -1 - 1e-9);
    ASSERT_LE(s.position.y(), 4 + 1e-9);
    const double v = s.velocity.norm();
    if (v > 0) {
      ASSERT_GE(v, 0.8 - 1e-9);
      ASSERT_LE(v, 1.2 + 1e-9);
    }
    ASSERT_EQ(s.position, b.at(t).position);  // same seed, same walk
    moved += (c.at(t).position - s.position).norm();
  }
  EXPECT_GT(moved, 1.0);  // another seed, another walk
}

TEST(WorldMotion, RandomWalkGoesRoundStaticObstacles) {
  MotionSpec m;
  m.type = MotionSpec::Type::RandomWalk;
  m.region_min = {-5, -5};
  m.region_max = {5, 5};
  m.speed_min = 1.0;
  m.speed_max = 1.5;
  Footprint box;  // a 2 x 1 m box turned by 30 degrees in the middle of the region
  box.center = {0.5, -0.5};
  box.half = {1.0, 0.5};
  box.yaw = M_PI / 6;
  Footprint pillar;
  pillar.disc = true;
  pillar.center = {-2.5, 2.0};
  pillar.half = {0.3, 0.0};
  const Route plain = build_route(m, 120, 7);
  const Route r = build_route(m, 120, 7, {box, pillar});
  double closest = 1e9, plain_closest = 1e9;
  for (double t = 0; t < 120; t += 0.02) {
    const Eigen::Vector2d p = r.at(t).position;
    closest = std::min({closest, box.distance(p), pillar.distance(p)});
    const Eigen::Vector2d q = plain.at(t).position;
    plain_closest = std::min({plain_closest, box.distance(q), pillar.distance(q)});
  }
  EXPECT_GE(closest, kWalkerClearance - 1e-3);
  EXPECT_EQ(plain_closest, 0.0) << "without obstacles the walk crosses the box: the test bites";
}

TEST(WorldMotion, FootprintDistancesAndBlockedLegs) {
  Footprint box;
  box.center = {0, 0};
  box.half = {1.0, 0.5};
  EXPECT_DOUBLE_EQ(box.distance({0.2, 0.1}), 0.0);
  EXPECT_NEAR(box.distance({3.0, 0.0}), 2.0, 1e-12);
  EXPECT_NEAR(box.distance({2.0, 1.5}), std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(box.blocks({-3, 0}, {3, 0}, 0.0));      // straight through
  EXPECT_TRUE(box.blocks({-3, 0.8}, {3, 0.8}, 0.5));  // passes 0.3 m above it
  EXPECT_FALSE(box.blocks({-3, 1.2}, {3, 1.2}, 0.5));
  Footprint disc;
  disc.disc = true;
  disc.half = {0.5, 0};
  EXPECT_NEAR(disc.distance({2, 0}), 1.5, 1e-12);
  EXPECT_FALSE(disc.blocks({-2, 1.1}, {2, 1.1}, 0.5));
  EXPECT_TRUE(disc.blocks({-2, 0.9}, {2, 0.9}, 0.5));
}

TEST(WorldMotion, ConstantVelocityBouncesInsideRegion) {
  MotionSpec m;
  m.type = MotionSpec::Type::ConstantVelocity;
  m.start = {0, 0};
  m.velocity = {1.0, 0.5};
  m.region_min = {-1, -1};
  m.region_max = {2, 1};
  m.bounce = true;
  const Route r = build_route(m, 30, 1);
  for (double t = 0; t < 30; t += 0.1) {
    const auto s = r.at(t);
    ASSERT_LE(s.position.x(), 2 + 1e-6);
    ASSERT_GE(s.position.x(), -1 - 1e-6);
    ASSERT_NEAR(s.velocity.norm(), std::hypot(1.0, 0.5), 1e-6);
  }
}

namespace {
ActorSpec walker(double speed, std::vector<std::pair<double, double>> pauses = {}) {
  ActorSpec a;
  a.kind = "pedestrian";
  a.height = 1.75;
  a.motion.type = MotionSpec::Type::Waypoints;
  a.motion.points = {{0, 0}, {30, 0}};
  a.motion.speed = speed;
  a.motion.mode = "once";
  a.motion.pauses = std::move(pauses);
  return a;
}
double limb_pitch_x(const Actor& a, double t, const std::string& part) {
  for (const auto& p : a.parts(t))
    if (p.name == part) return (p.quat * Eigen::Vector3d::UnitZ()).x();
  ADD_FAILURE() << "no part " << part;
  return 0;
}
}  // namespace

TEST(WorldMotion, PedestrianLimbsSwingWithGait) {
  const Actor a(walker(1.4), 30, 1);
  // Over a stride the thigh's forward tilt changes sign; the two legs are in opposite phase.
  double lo = 1, hi = -1;
  for (double t = 1.0; t < 2.0; t += 0.02) {
    const double l = limb_pitch_x(a, t, "thigh_l"), r = limb_pitch_x(a, t, "thigh_r");
    lo = std::min(lo, l);
    hi = std::max(hi, l);
    EXPECT_NEAR(l, -r, 1e-9);
  }
  EXPECT_LT(lo, -0.25);
  EXPECT_GT(hi, 0.25);
  const auto gt = a.ground_truth(1.0, 0.2);
  EXPECT_NEAR(gt.size.z(), 1.75, 0.05);  // head top to the lowest foot
  EXPECT_TRUE(gt.moving);
  EXPECT_NEAR(gt.velocity.x(), 1.4, 1e-9);
  // The gait reaches the ground-truth box: its depth grows with the stride.
  EXPECT_GT(a.ground_truth(1.0, 0.2).size.x() + a.ground_truth(1.25, 0.2).size.x(), 0.6);
}

TEST(WorldMotion, PausedPedestrianIsNotMovingAndStandsStill) {
  const Actor a(walker(1.2, {{2.0, 3.0}}), 30, 1);
  EXPECT_TRUE(a.ground_truth(1.5, 0.2).moving);
  const auto g1 = a.ground_truth(3.0, 0.2), g2 = a.ground_truth(4.5, 0.2);
  EXPECT_FALSE(g1.moving);
  EXPECT_FALSE(g2.moving);
  EXPECT_EQ(g1.velocity.norm(), 0.0);
  EXPECT_NEAR((g1.center - g2.center).norm(), 0.0, 1e-12);
  // Standing: the legs settle to vertical once the gait has faded out.
  EXPECT_NEAR(limb_pitch_x(a, 4.5, "thigh_l"), 0.0, 1e-6);
  EXPECT_TRUE(a.ground_truth(5.5, 0.2).moving);
}

TEST(WorldMotion, CuboidBoxIsItsGroundTruth) {
  ActorSpec c;
  c.kind = "cuboid";
  c.size = {1.0, 0.5, 2.0};
  c.face_motion = false;
  c.motion.type = MotionSpec::Type::ConstantVelocity;
  c.motion.start = {1, 2};
  c.motion.velocity = {0, 1};
  const Actor a(c, 10, 1);
  const auto g = a.ground_truth(2.0, 0.2);
  EXPECT_NEAR((g.size - c.size).norm(), 0.0, 1e-9);
  EXPECT_NEAR((g.center - Eigen::Vector3d(1, 4, 1.0)).norm(), 0.0, 1e-9);
}
