// The quadrotor really flies: MuJoCo integrates a free body driven only by its four rotor
// actuators, and the cascaded controller keeps it on the waypoint path at the commanded speed.
#include <gtest/gtest.h>

#include <cmath>

#include "dynobs/sim/world.hpp"

using namespace dynobs::sim;

namespace {
SimConfig flight(std::vector<Eigen::Vector3d> path, double duration) {
  SimConfig s;
  s.name = "flight";
  s.scene = std::string(DYNOBS_SOURCE_DIR) + "/scenes/table2_world.xml";
  s.duration = duration;
  s.drone.path = std::move(path);
  s.drone.speed = 1.0;
  return s;
}

double tilt_deg(const QuadState& s) {
  return std::acos(std::clamp(s.rotation(2, 2), -1.0, 1.0)) * 180 / M_PI;
}

/// Distance from p to the polyline.
double path_distance(const std::vector<Eigen::Vector3d>& path, const Eigen::Vector3d& p) {
  double best = 1e9;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector3d a = path[i - 1], d = path[i] - a;
    const double u = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + u * d - p).norm());
  }
  return best;
}
}  // namespace

TEST(WorldFlight, HoversInPlace) {
  World w(flight({{0, 0, 1.5}}, 5));
  for (int i = 0; i < 600; ++i) w.step();
  const auto s = w.drone_state();
  EXPECT_NEAR((s.position - Eigen::Vector3d(0, 0, 1.5)).norm(), 0.0, 0.05);
  EXPECT_LT(s.velocity.norm(), 0.05);
  EXPECT_NEAR(w.time(), 3.0, 1e-9);
}

TEST(WorldFlight, FollowsPathAtCommandedSpeedAndTiltsInTurns) {
  const std::vector<Eigen::Vector3d> path = {{-6, 0, 2}, {0, 0, 2}, {0, 5, 2}};
  World w(flight(path, 14));
  double max_dev = 0, speed_sum = 0, max_tilt_turn = 0, max_tilt_cruise = 0;
  int speed_n = 0;
  while (w.time() < 13.0) {
    w.step();
    const auto s = w.drone_state();
    const double t = w.time();
    if (t > 2.0) max_dev = std::max(max_dev, path_distance(path, s.position));
    if (t > 2.5 && t < 5.0) {  // cruising on the first straight leg
      speed_sum += s.velocity.norm();
      ++speed_n;
      max_tilt_cruise = std::max(max_tilt_cruise, tilt_deg(s));
    }
    if (t > 5.5 && t < 7.5)
      max_tilt_turn = std::max(max_tilt_turn, tilt_deg(s));  // the corner at t = 6
  }
  EXPECT_LT(max_dev, 0.35) << "cross-track error (m)";
  EXPECT_NEAR(speed_sum / speed_n, 1.0, 0.05) << "mean cruise speed (m/s)";
  EXPECT_GT(max_tilt_turn, 4.0) << "the turn must tilt the airframe (deg)";
  EXPECT_GT(max_tilt_turn, 2.0 * max_tilt_cruise);
  // After the turn it faces along the second leg (+y): the sensor looks where it flies.
  const Eigen::Vector3d fwd = w.drone_state().rotation.col(0);
  EXPECT_GT(fwd.y(), 0.9);
  // The tilt reaches the sensor: its pose is the drone body's pose composed with the mount.
  const auto pose = w.sensor_pose();
  const Eigen::Vector3d sensor_fwd = pose.q * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(sensor_fwd.dot(fwd), 1.0, 1e-9);
}

TEST(WorldFlight, AccelerationPitchesTheSensor) {
  World w(flight({{0, 0, 2}, {20, 0, 2}}, 5));
  double max_pitch = 0;
  for (int i = 0; i < 100; ++i) {
    w.step();
    const Eigen::Vector3d fwd = w.sensor_pose().q * Eigen::Vector3d::UnitX();
    max_pitch = std::max(max_pitch, -std::asin(fwd.z()) * 180 / M_PI);  // nose down accelerating
  }
  EXPECT_GT(max_pitch, 2.0);
}

TEST(WorldFlight, ActorsAreMocapBodiesWithGroundTruthLabels) {
  SimConfig s = flight({{0, 0, 2}}, 3);
  ActorSpec a;
  a.id = 4;
  a.kind = "pedestrian";
  a.motion.type = MotionSpec::Type::Waypoints;
  a.motion.points = {{2, 0}, {2, 5}};
  a.motion.speed = 1.0;
  s.actors.push_back(a);
  World w(s);
  int actor_geoms = 0, ground = 0;
  for (int g = 0; g < w.model()->ngeom; ++g) {
    if (w.geom_labels()[g] == 4) {
      ++actor_geoms;
      EXPECT_GE(w.model()->body_mocapid[w.model()->geom_bodyid[g]], 0);
    }
    if (w.geom_labels()[g] == dynobs::kGtGround) ++ground;
  }
  EXPECT_EQ(actor_geoms, 10);
  EXPECT_EQ(ground, 1);
  for (int i = 0; i < 200; ++i) w.step();
  const auto gt = w.ground_truth();
  ASSERT_EQ(gt.size(), 1u);
  EXPECT_NEAR(gt[0].center.y(), 1.0, 0.1);  // the box of the swinging limbs, not the hip
  EXPECT_TRUE(gt[0].moving);
}
