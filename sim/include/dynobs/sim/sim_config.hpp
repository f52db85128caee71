// What the simulator takes, as typed values: the scene, the actors and their motion, the drone's
// flight, the sensor, the time step, the duration and the seed. Reading these from a scenario
// file is not the simulator's business (see dynobs/io/scenario.hpp).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dynobs/sim/lidar_config.hpp"
#include "dynobs/sim/route.hpp"
#include "dynobs/sim/scan_pattern.hpp"

namespace dynobs::sim {

/// One moving (or standing) obstacle.
struct ActorSpec {
  int id = 1;                       ///< ground-truth id (>= 1), also the point label of its hits
  std::string kind = "pedestrian";  ///< pedestrian | cuboid
  double height = 1.75;             ///< pedestrian height (m)
  Eigen::Vector3d size{1.0, 1.0, 1.0};  ///< cuboid full size (m)
  double elevation = 0.0;               ///< cuboid: height of its bottom face above the ground (m)
  bool face_motion = true;              ///< turn to face the direction of travel
  Eigen::Vector3d rgb{0.8, 0.6, 0.4};
  MotionSpec motion;
};

/// The quadrotor, its flight and its LiDAR mount.
struct DroneSpec {
  double mass = 1.4;                  ///< kg (330 mm class)
  double arm = 0.165;                 ///< m, centre to rotor (330 mm motor-to-motor diagonal)
  double speed = 1.0;                 ///< commanded cruise speed along the path (m/s)
  double altitude = 1.5;              ///< m, used for waypoints given as [x, y]
  std::vector<Eigen::Vector3d> path;  ///< waypoints (world, m)
  bool loop = false;                  ///< fly the path in a loop instead of hovering at its end
  double start_delay = 0.0;           ///< s of hovering before the flight starts
  Eigen::Vector3d mount_xyz{0.08, 0.0, 0.03};    ///< LiDAR position in the body frame (m)
  Eigen::Vector3d mount_rpy_deg{0.0, 0.0, 0.0};  ///< LiDAR roll, pitch, yaw in the body frame
};

/// A whole simulation.
struct SimConfig {
  std::string name;               ///< shown in messages and videos
  std::string scene;              ///< MJCF scene file
  double duration = 20.0;         ///< simulated seconds
  double timestep = 0.005;        ///< physics step (s); the LiDAR frame period must be a multiple
  std::uint64_t seed = 1;         ///< drives the random walks and the sensor noise
  double moving_threshold = 0.2;  ///< m/s: an actor slower than this is not a moving obstacle
  DroneSpec drone;
  std::vector<ActorSpec> actors;
  LidarConfig lidar = lidar_preset("paper");  ///< the sensor, every field set
  std::optional<ScanPattern> pattern;  ///< replaces lidar's rosette (e.g. a Livox CSV read by io)
};

/// The most physics steps one simulation may take (10 h at a 2 ms step is 18 million): the
/// sensor poses of every step are written to poses.txt.
constexpr long kMaxPhysicsSteps = 20000000;

/// Throws std::invalid_argument("FIELD: what is wrong") for a configuration the simulator cannot
/// run: the sensor's own checks, more than kMaxPhysicsSteps steps, or a LiDAR frame period that
/// is no whole number of time steps.
void validate(const SimConfig& config);

}  // namespace dynobs::sim
