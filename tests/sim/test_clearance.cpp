// Actors against the scene's fixed geoms: the overlap measure, and the world refusing a route that
// goes through a pillar while accepting one that passes it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dynobs/sim/clearance.hpp"
#include "dynobs/sim/world.hpp"

using namespace dynobs::sim;

namespace {

Footprint rect(double x, double y, double hx, double hy, double yaw = 0.0) {
  Footprint f;
  f.center = {x, y};
  f.half = {hx, hy};
  f.yaw = yaw;
  return f;
}

Footprint disc(double x, double y, double r) {
  Footprint f;
  f.center = {x, y};
  f.half = {r, 0.0};
  f.disc = true;
  return f;
}

/// cuboid_world.xml (pillar1: a 0.25 m cylinder at (8.5, 2.5), 3 m tall; box2 at (6, -3)) with
/// one cuboid on `points`, flown past for `duration` s.
SimConfig cuboid_on(const std::vector<Eigen::Vector2d>& points, double duration = 12.0) {
  SimConfig c;
  c.name = "clear";
  c.scene = std::string(DYNOBS_SOURCE_DIR) + "/scenes/cuboid_world.xml";
  c.duration = duration;
  c.timestep = 0.005;
  c.drone.path = {{-11, 0, 2}, {8, 0, 2}};
  ActorSpec a;
  a.id = 3;
  a.kind = "cuboid";
  a.size = {1.5, 1.0, 0.9};
  a.motion.type = MotionSpec::Type::Waypoints;
  a.motion.points = points;
  a.motion.speed = 1.5;
  a.motion.mode = "once";
  c.actors.push_back(a);
  return c;
}

std::string world_error(const SimConfig& c) {
  try {
    World w(c);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Clearance, OverlapDepthIsTheLeastPushThatPartsTwoShapes) {
  // Side by side, 0.3 m into each other along x (a push of 0.3 parts them; along y it is 2.0).
  EXPECT_NEAR(overlap_depth(rect(0, 0, 1, 1), rect(1.7, 0, 1, 1)), 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(overlap_depth(rect(0, 0, 1, 1), rect(2.0, 0, 1, 1)), 0.0);  // touching
  EXPECT_DOUBLE_EQ(overlap_depth(rect(0, 0, 1, 1), rect(2.5, 0, 1, 1)), 0.0);
  // A square turned 45° whose corner reaches 0.1 m past the other's face: along its own axes it
  // overlaps by more, so the depth is the other square's face normal, 0.1.
  const double diag = std::sqrt(2.0);
  EXPECT_NEAR(overlap_depth(rect(0, 0, 1, 1), rect(0.9 + diag, 0, 1, 1, M_PI / 4)), 0.1, 1e-9);
  // The same square beside the first's corner: apart along the turned axis although the two
  // axis-aligned bounding boxes overlap.
  EXPECT_DOUBLE_EQ(overlap_depth(rect(0, 0, 1, 1), rect(2.3, 2.3, 1, 1, M_PI / 4)), 0.0);
  // Discs, and a disc at a rectangle's side, at its corner and with its centre inside.
  EXPECT_NEAR(overlap_depth(disc(0, 0, 1), disc(1.5, 0, 1)), 0.5, 1e-12);
  EXPECT_NEAR(overlap_depth(rect(0, 0, 1, 1), disc(1.2, 0, 0.25)), 0.05, 1e-12);
  EXPECT_NEAR(overlap_depth(disc(1.2, 1.2, 0.5), rect(0, 0, 1, 1)), 0.5 - 0.2 * diag, 1e-12);
  EXPECT_NEAR(overlap_depth(rect(0, 0, 1, 1), disc(0.9, 0, 0.25)), 0.35, 1e-12);
}

TEST(Clearance, TheWorldRefusesARouteThroughAPillarNamingWhereAndWhen) {
  // x = 9: the cuboid's 1 m wide body spans x 8.5..9.5 and meets the pillar (x 8.25..8.75).
  const std::string e = world_error(cuboid_on({{9, 8}, {9, -6}}));
  ASSERT_FALSE(e.empty());
  EXPECT_NE(e.find("clear: actors[0] (id 3, cuboid)"), std::string::npos) << e;
  EXPECT_NE(e.find("'pillar1'"), std::string::npos) << e;
  EXPECT_NE(e.find("cuboid_world.xml"), std::string::npos) << e;
  // It counts as inside once its leading face (0.75 m ahead of its centre) is more than 0.02 m
  // past the pillar's far side, y = 2.75: the centre below y = 3.48, after t = (8 - 3.48) / 1.5
  // = 3.013 s, so at the 3.02 s sample.
  EXPECT_NE(e.find("at t = 3.02 s, centred at (9.00, 3.47)"), std::string::npos) << e;
  // Its whole route inside the scene, 0.45 m clear of the pillar: accepted.
  EXPECT_EQ(world_error(cuboid_on({{9.7, 8}, {9.7, -6}})), "");
}

TEST(Clearance, OnlyWhatTheActorCanReachCounts) {
  // Over box2 (1.5 m tall): refused on the ground, accepted lifted clear of it.
  SimConfig low = cuboid_on({{6, 2}, {6, -6}});
  EXPECT_NE(world_error(low).find("'box2'"), std::string::npos);
  SimConfig high = low;
  high.actors[0].elevation = 1.6;
  EXPECT_EQ(world_error(high), "");
  // A route that would reach the pillar only after the scenario ends.
  EXPECT_EQ(world_error(cuboid_on({{9, 20}, {9, -6}}, 5.0)), "");
  // A walker passing the pillar with its shoulders 0.1 m clear is accepted, 0.1 m into it not.
  for (const double x : {8.5 + 0.25 + 0.25 + 0.1, 8.5 + 0.25 + 0.25 - 0.1}) {
    SimConfig walk = cuboid_on({{x, 8}, {x, -6}});
    walk.actors[0].kind = "pedestrian";
    walk.actors[0].height = 1.75;
    EXPECT_EQ(world_error(walk).empty(), x > 9.0) << x;
  }
}
