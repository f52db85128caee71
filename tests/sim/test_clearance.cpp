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

namespace {

/// A walker of `height` on `motion`.
ActorSpec walker(int id, const MotionSpec& motion, double height = 1.75) {
  ActorSpec a;
  a.id = id;
  a.kind = "pedestrian";
  a.height = height;
  a.motion = motion;
  return a;
}

/// Seeds of the random-walk test.
constexpr std::uint64_t kSeeds = 200;

MotionSpec line(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double speed) {
  MotionSpec m;
  m.type = MotionSpec::Type::Waypoints;
  m.points = {from, to};
  m.speed = speed;
  m.mode = "once";
  return m;
}

}  // namespace

TEST(Clearance, TheWorldRefusesTwoGivenRoutesThatRunThroughEachOther) {
  // cuboid_world.xml's open middle: two walkers at 1 m/s meeting head-on near (3, 0).
  SimConfig c = cuboid_on({{9.7, 8}, {9.7, 7}});
  c.actors.clear();
  c.actors.push_back(walker(1, line({1, 0}, {5, 0}, 1.0)));
  c.actors.push_back(walker(2, line({5.01, 0}, {1.01, 0}, 1.0)));
  const std::string e = world_error(c);
  // Their 0.30 m deep torsos first overlap by more than 2 cm once under 0.28 m apart: 4.01 - 2t <
  // 0.28 after t = 1.865 s, so at the 1.88 s sample (0.25 m apart, 0.05 m deep).
  EXPECT_NE(e.find("clear: actors[0] (id 1, pedestrian) and actors[1] (id 2, pedestrian)"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("at t = 1.88 s, with actors[0] centred at (2.88, 0.00), they overlap by 0.05 m"),
            std::string::npos)
      << e;
  // One of them 0.55 m to the side: they pass shoulder to shoulder, 5 cm apart. Accepted.
  c.actors[1].motion = line({5.01, 0.55}, {1.01, 0.55}, 1.0);
  EXPECT_EQ(world_error(c), "");
}

TEST(Clearance, ARandomWalkKeepsOutOfTheWayOfTheRoutesBuiltBeforeIt) {
  // A walker pacing to and fro across the middle of a small region, and a random walk in it.
  MotionSpec pace = line({0, 0}, {4, 0}, 1.2);
  pace.mode = "back_and_forth";
  const Route pacer = build_route(pace, 30.0, 1);
  MotionSpec walk;
  walk.type = MotionSpec::Type::RandomWalk;
  walk.region_min = {0, -2};
  walk.region_max = {4, 2};
  walk.speed_min = 0.8;
  walk.speed_max = 1.4;
  const double r = 0.25;  // both walkers' ground radius (1.75 m tall)
  int met_alone = 0, walking = 0;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const Route alone = build_route(walk, 30.0, seed);
    const Route apart = build_route(walk, 30.0, seed, {}, {MovingObstacle{&pacer, r}}, r);
    bool met = false;
    for (int k = 0; k <= 600; ++k) {
      const double t = 0.05 * k;
      met |= (alone.at(t).position - pacer.at(t).position).norm() < 2 * r;
      // On every leg the walk chose, its disc stays the separation clear of the pacer's (between
      // the leg's own samples, 0.05 s apart, the two close in by under 4 mm). Where it found no
      // open leg it stands, and the pacer, drawn first, may come closer: not checked here.
      const RouteState s = apart.at(t);
      if (s.velocity.norm() == 0.0) continue;
      ++walking;
      ASSERT_GE((s.position - pacer.at(t).position).norm(), 2 * r + kActorSeparation - 0.005)
          << "seed " << seed << " t " << t;
    }
    met_alone += met;
    // An actor far away changes nothing: the walk draws the same legs.
    const Route far = build_route(walk, 30.0, seed, {}, {MovingObstacle{&pacer, -100.0}}, r);
    for (double t = 0.0; t <= 30.0; t += 0.5)
      ASSERT_EQ(far.at(t).position, alone.at(t).position) << "seed " << seed << " t " << t;
  }
  EXPECT_GE(met_alone, kSeeds / 2);  // without the pacer as an obstacle, most walks run into it
  EXPECT_GE(walking, kSeeds * 300);  // most of the samples are on legs
}
